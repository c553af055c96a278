// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_LAYOUT_PACKING_DISK_LAYOUT_H
#define CGAL_RICCI_FLOW_INTERNAL_LAYOUT_PACKING_DISK_LAYOUT_H

// The layout in the Poincare disk of a hyperbolic (eps = +1, eta) circle packing whose boundary
// circles may be horocycles (the maximal packing): the centres of the finite circles, the ideal
// points of the horocycles, and the Euclidean circles that draw them.
//
// Frames live at finite vertices only (a horocycle's centre is on the unit circle and has no
// frame). A seed frame is the identity at a finite vertex (so that vertex is exactly 0), pointing
// at its first neighbour; around a finite vertex the frames of its outgoing halfedges follow one
// another by turns through its corner angles (counter-clockwise: from halfedge h to twin(prev(h))
// by the angle of h's corner); across an edge to a finite neighbour the frame is advanced by the
// edge's length and turned by pi. The centre of a finite vertex is its frame's point; a horocycle
// adjacent to a finite vertex v is the end of v's ray towards it, and its Euclidean radius is that
// of the horocycle at zeta through the point of the ray at distance D from v, e^D = P_vk = cosh g_v
// + eta_vk sinh g_v (the nearest point of the horocycle; D = g_v when tangent):
// rho = |zeta - p|^2 / (2 (1 - Re(conj(zeta) p))). A horocycle with no finite neighbour (the apex
// of an ear, a face with three ideal corners entered through an edge of two placed horocycles a,
// b) is placed in the upper half-plane where the horocycle at a is the line y = 1:
// w = C(z/zeta_a)/h, C(z) = i(1 + z)/(1 - z), h = (1 - rho_a)/rho_a; the horocycle at b touches
// the real axis at x_b = Re C(zeta_b/zeta_a)/h, the new one at x_c = x_b + sqrt(d_b d_c (1 +
// eta_bc)/2) with the diameters d = 2/(1 + eta_a.) (the counter-clockwise order on the unit circle
// after zeta_a is the increasing order on the real axis), zeta_c = zeta_a C^{-1}(h x_c),
// C^{-1}(w) = (w - i)/(w + i).

#include <CGAL/Ricci_flow/Hyperbolic_geometry.h>
#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/internal/geometry/disk_frames.h>
#include <CGAL/Ricci_flow/internal/geometry/circle_packing_laws.h>
#include <CGAL/Ricci_flow/internal/layout/disk_layout_checks.h>

#include <complex>
#include <deque>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// the layout of a packing in the Poincare disk
struct Packing_disk_layout
{
  Status status = Status::OK;
  std::string message;
  std::vector<std::complex<double> > centre;           ///< per vertex: the hyperbolic centre, or the ideal point of a horocycle
  std::vector<std::complex<double> > drawn_centre;     ///< per vertex: the centre of the Euclidean circle that draws it
  std::vector<double> drawn_radius;                    ///< per vertex: its radius
  std::vector<std::complex<double> > corner_z;         ///< per corner: the centre of its vertex
  std::vector<double> corner_angle;                    ///< per corner: the angle of the face there (0 at ideal corners)
  std::size_t ears = 0;                                ///< horocycles placed through ears
  std::size_t flipped_faces = 0;                       ///< faces not positively oriented (exact, ideal corners included)
};

/// the angles of every corner of an (eps = +1, eta) packing: u per vertex (< 0 at finite
/// vertices, ignored at ideal ones), eta per edge; false if a face does not exist
inline bool packing_corner_angles(const Intrinsic_triangulation& itr, const std::vector<double>& u,
                                  const std::vector<double>& eta, const std::vector<char>& ideal,
                                  std::vector<double>& angle, std::vector<double>* finite_length = nullptr)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  angle.assign(itr.number_of_halfedges(), 0.0);
  if(finite_length) finite_length->assign(itr.number_of_edges(), -1.0);
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    double uf[3], ef[3];
    bool id[3];
    int n_ideal = 0;
    for(int m = 0; m < 3; ++m) {
      const Index v = itr.origin(3 * f + Index(m));
      uf[m] = u[v];
      id[m] = ideal[v] != 0;
      n_ideal += id[m];
      ef[m] = eta[itr.edge(Itr::next(3 * f + Index(m)))];
    }
    Triangle<double> t;
    if(n_ideal == 0) {
      const int eps[3] = {1, 1, 1};
      double l[3];
      Length_derivatives<double> d;
      if(!hyperbolic_packing_face_lengths(uf, eps, ef, l, d)) return false;
      if(!Hyperbolic_geometry::is_valid_triangle(l[0], l[1], l[2]) || !Hyperbolic_geometry::triangle(l, t)) return false;
      if(finite_length) for(int m = 0; m < 3; ++m) (*finite_length)[itr.edge(Itr::next(3 * f + Index(m)))] = l[m];
    } else {
      Face_block<double> b;
      if(!horocyclic_face(uf, ef, id, t, b)) return false;
      if(finite_length && n_ideal == 1) {
        // the finite side is side k (opposite the ideal corner k)
        int k = 0;
        while(!id[k]) ++k;
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        double l, di, dj;
        if(!hyperbolic_packing_length(uf[i], uf[j], 1, 1, ef[k], l, di, dj)) return false;
        (*finite_length)[itr.edge(Itr::next(3 * f + Index(k)))] = l;
      }
    }
    for(int m = 0; m < 3; ++m) angle[3 * f + Index(m)] = t.angle[m];
  }
  return true;
}

/// lays the packing out (see the header comment); `seed` is a finite vertex (placed at 0)
inline Packing_disk_layout layout_packing_in_disk(const Intrinsic_triangulation& itr, const std::vector<double>& u,
                                                  const std::vector<double>& eta, const std::vector<char>& ideal,
                                                  Intrinsic_triangulation::Index seed)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef std::complex<double> C;
  typedef Disk_frame<double> Frame;
  const Index null = Itr::null();
  Packing_disk_layout r;
  const std::size_t nv = itr.number_of_vertices(), nh = itr.number_of_halfedges();
  auto fail = [&r](Status s, const std::string& d) { r.status = s; r.message = std::string(status_message(s)) + d; return r; };
  std::vector<double> length;
  if(!packing_corner_angles(itr, u, eta, ideal, r.corner_angle, &length))
    return fail(Status::TRIANGLE_INEQUALITY_VIOLATED, " (a face of the packing does not exist)");
  if(seed >= nv || ideal[seed]) return fail(Status::INVALID_PARAMETER, " (the seed must be a finite vertex)");
  std::vector<Frame> F(nh);
  std::vector<char> has_frame(nh, 0), placed(nv, 0);
  r.centre.assign(nv, C(0, 0));
  r.drawn_centre.assign(nv, C(0, 0));
  r.drawn_radius.assign(nv, 0.0);
  std::vector<Index> out(nv, null); // an outgoing halfedge per vertex
  for(Index h = 0; h < Index(nh); ++h) if(out[itr.origin(h)] == null) out[itr.origin(h)] = h;
  auto place_horocycle = [&](Index v, Index h) { // h: from the finite v towards the ideal target
    const Index k = itr.target(h);
    if(placed[k]) return;
    C zeta = frame_ideal_point(F[h]);
    zeta /= std::abs(zeta);
    double ch, sh;
    circle_of(u[v], ch, sh);
    const double D = std::log(ch + eta[itr.edge(h)] * sh);
    const C p = frame_point_at(F[h], D);
    const double rho = horocycle_radius_through(zeta, p);
    r.centre[k] = zeta;
    r.drawn_radius[k] = rho;
    r.drawn_centre[k] = (1 - rho) * zeta;
    placed[k] = 1;
  };
  // breadth-first over the finite vertices
  std::deque<Index> queue;
  F[out[seed]] = Frame();
  has_frame[out[seed]] = 1;
  queue.push_back(seed);
  placed[seed] = 1;
  std::vector<char> done(nv, 0);
  while(!queue.empty()) {
    const Index a = queue.front();
    queue.pop_front();
    if(done[a]) continue;
    done[a] = 1;
    // a known outgoing frame of a
    Index h0 = null;
    itr.for_each_outgoing(a, [&](Index h) { if(h0 == null && has_frame[h]) h0 = h; });
    if(h0 == null) continue;
    r.centre[a] = frame_origin(F[h0]);
    // the Euclidean circle of the hyperbolic circle of radius g, tanh(g/2) = e^u
    hyperbolic_circle_to_euclidean(r.centre[a], 2 * std::atanh(std::exp(u[a])), r.drawn_centre[a], r.drawn_radius[a]);
    // around a, counter-clockwise from h0 (a is interior: a full star)
    Index h = h0;
    std::size_t guard = 0;
    do {
      const Index next = itr.twin(Itr::prev(h));
      if(next == null) break; // (a finite vertex on the boundary: not part of a maximal packing)
      if(!has_frame[next]) { F[next] = frame_turn(F[h], r.corner_angle[h]); has_frame[next] = 1; }
      h = next;
    } while(h != h0 && ++guard <= nh);
    // across the edges
    h = h0;
    guard = 0;
    do {
      const Index b = itr.target(h);
      if(ideal[b]) place_horocycle(a, h);
      else {
        const Index t = itr.twin(h);
        if(t != null && !has_frame[t]) {
          F[t] = frame_turn(frame_advance(F[h], length[itr.edge(h)]), pi_of<double>());
          has_frame[t] = 1;
        }
        placed[b] = 1;
        if(!done[b]) queue.push_back(b);
      }
      const Index next = itr.twin(Itr::prev(h));
      if(next == null) break;
      h = next;
    } while(h != h0 && ++guard <= nh);
  }
  // ears: faces with three ideal corners, two of them placed
  for(bool progress = true; progress;) {
    progress = false;
    for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
      int n_placed = 0, missing = -1;
      bool all_ideal = true;
      for(int m = 0; m < 3; ++m) {
        const Index v = itr.origin(3 * f + Index(m));
        all_ideal = all_ideal && ideal[v];
        if(placed[v]) ++n_placed; else missing = m;
      }
      if(!all_ideal || n_placed != 2) continue;
      // ccw: a = corner missing+1, b = missing+2 (placed), c = missing
      const Index ha = 3 * f + Index((missing + 1) % 3), hb = 3 * f + Index((missing + 2) % 3), hc = 3 * f + Index(missing);
      const Index a = itr.origin(ha), b = itr.origin(hb), c = itr.origin(hc);
      const double eta_ab = eta[itr.edge(ha)], eta_bc = eta[itr.edge(hb)], eta_ca = eta[itr.edge(hc)];
      const C za = r.centre[a], zb = r.centre[b];
      const double hs = (1 - r.drawn_radius[a]) / r.drawn_radius[a];
      auto Cay = [](const C& z) { return C(0, 1) * (1.0 + z) / (1.0 - z); };
      const double xb = Cay(zb / za).real() / hs;
      const double db = 2 / (1 + eta_ab), dc = 2 / (1 + eta_ca);
      const double xc = xb + std::sqrt(db * dc * (1 + eta_bc) / 2);
      const C wc(hs * xc, 0);
      C zc = za * (wc - C(0, 1)) / (wc + C(0, 1));
      zc /= std::abs(zc);
      // its Euclidean radius: through the image of the top (x_c, d_c) of its half-plane circle
      const C top(hs * xc, hs * dc);
      const C p = za * (top - C(0, 1)) / (top + C(0, 1));
      const double rho = horocycle_radius_through(zc, p);
      r.centre[c] = zc;
      r.drawn_radius[c] = rho;
      r.drawn_centre[c] = (1 - rho) * zc;
      placed[c] = 1;
      ++r.ears;
      progress = true;
    }
  }
  for(Index v = 0; v < Index(nv); ++v)
    if(!placed[v]) return fail(Status::WRONG_TOPOLOGY, " (vertex " + std::to_string(itr.input_vertex(v)) + " not reached)");
  r.corner_z.resize(nh);
  for(Index c = 0; c < Index(nh); ++c) r.corner_z[c] = r.centre[itr.origin(c)];
  r.flipped_faces = count_non_positive_disk_faces(r.corner_z, itr.number_of_faces());
  if(r.flipped_faces > 0)
    return fail(Status::LAYOUT_NOT_INJECTIVE, " (" + std::to_string(r.flipped_faces) + " faces not positively oriented)");
  r.status = Status::OK;
  r.message = status_message(Status::OK);
  return r;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_LAYOUT_PACKING_DISK_LAYOUT_H
