// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

// Tests of the discrete Riemann map (make_riemann_map_target, Flow_target::Kind::CYCLIC,
// Boundary_condition::CIRCLE) and its normalisation, with oracles that do not depend on the flow:
//  1. exactness: an irregular Delaunay disk moved by the automorphism z -> (z - a)/(1 - a z),
//     a = 0.6, and lifted onto a spherical cap by inverse stereographic projection. Vertex scaling
//     is Moebius invariant, so its Riemann map is the planar moved mesh up to a disk automorphism,
//     exactly: cross-ratios and positions. Equal boundary curvatures 2 pi / m fail it by O(1);
//  2. a planar disk whose boundary is already on the unit circle: the identity up to automorphism;
//  3. convergence to the continuous Riemann map f^{-1} of f(D), f(z) = z + z^2/4, at three
//     resolutions, with the observed rate;
//  4. the mesh-level call on Surface_mesh and Polyhedron_3 (named parameters, bit-identical,
//     user centre and anchor, INVALID_PARAMETER and WRONG_TOPOLOGY, nothing written on failure);
//  5. the disk corpus (../shared/meshes/disk: the corpus part, `--part corpus`), one table line
//     per mesh, plain and on the symmetric double;
//  6. the first-order boundary rule k_i ~ l_{i-1,i} + l_{i,i+1} is only an approximation: its
//     layout is not concyclic, the Riemann map's is;
//  7. elongated disks on which Newton from u = 0 fails and the warm start's fixed-point rounds
//     converge;
//  8. the limit: zigzag strips whose Riemann map (an ideal polygon, developed in 100-digit
//     arithmetic from the input's length cross-ratios; the same class with flips across the
//     boundary where the input's double is Delaunay) puts a whole face within 1e-7 on the unit
//     circle in every normalisation; the flow must fail on them with a clear status (expected
//     limitations, each with its status); the bounds are the manual's;
//  9. the same strips in binary128, checked in 100-digit arithmetic on the delivered pairs.
// The corpus part also runs sections 8 and 9 on robustness/synthetic_sliver_strip.off.
// Every Riemann map is verified here independently of the flow: boundary on the unit circle,
// every face positively oriented (exact), boundary winding once, the length cross-ratios of the
// layout equal those of the input (discrete conformal equivalence), the cyclic curvature rule
// recomputed from the final lengths, and the centre / anchor normalisation.

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>
#include <CGAL/Ricci_flow/internal/Symmetric_double.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/property_map/property_map.hpp>

#include "ricci_flow_test.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <deque>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace RF = CGAL::Ricci_flow;
using RF::Status;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef RF::Intrinsic_triangulation Itr;
typedef Itr::Index Index;
typedef std::complex<double> Cx;

static const double PI = 3.14159265358979323846;
static const double EPS = 2.220446049250313e-16;
static const double SENTINEL = -12345.0;

static std::string sci(double x) { char b[32]; std::snprintf(b, sizeof b, "%.3e", x); return b; }

static double seconds_since(std::chrono::steady_clock::time_point t0)
{ return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }

// =============================================================================================
// planar disk meshes, generated here

struct Planar_disk
{
  std::vector<Cx> z;                               // vertex positions in the closed unit disk
  std::vector<std::array<std::size_t, 3> > tris;   // counterclockwise triangles
};

/// the Delaunay triangulation of `z` (all points are vertices; the convex hull is the boundary)
static std::vector<std::array<std::size_t, 3> > delaunay(const std::vector<Cx>& z)
{
  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vb;
  typedef CGAL::Triangulation_data_structure_2<Vb> Tds;
  typedef CGAL::Delaunay_triangulation_2<K, Tds> Delaunay;
  std::vector<std::pair<Point_2, std::size_t> > in;
  for(std::size_t i = 0; i < z.size(); ++i) in.emplace_back(Point_2(z[i].real(), z[i].imag()), i);
  Delaunay dt(in.begin(), in.end());
  std::vector<std::array<std::size_t, 3> > tris;
  for(auto f : dt.finite_face_handles())
    tris.push_back({{ f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info() }});
  std::sort(tris.begin(), tris.end()); // independent of CGAL's internal face order
  return tris;
}

/// an irregular disk: about 2 pi / h boundary vertices on the unit circle at irregular angles, and
/// a jittered hexagonal grid of spacing h inside (at least 0.6 h from the circle), Delaunay
static Planar_disk make_irregular_disk(double h, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  Planar_disk d;
  const int m = int(std::ceil(2 * PI / h));
  for(int k = 0; k < m; ++k) {
    // irregular in a way no automorphism undoes: the density has two bumps (and jitter)
    const double t = 2 * PI * (k + jitter(rng)) / m;
    d.z.push_back(std::polar(1.0, t + 0.35 * std::sin(2 * t)));
  }
  const int n = int(std::ceil(1.0 / h)) + 1;
  const double dy = h * std::sqrt(3.0) / 2;
  for(int j = -2 * n; j <= 2 * n; ++j)
    for(int i = -n - 1; i <= n + 1; ++i) {
      const Cx p((i + 0.5 * (j & 1) + jitter(rng)) * h, (j + jitter(rng)) * dy);
      if(std::abs(p) < 1 - 0.6 * h) d.z.push_back(p);
    }
  d.tris = delaunay(d.z);
  return d;
}

/// a quasi-regular disk: the centre 0 (vertex 0), rings of radius j/N with 6j vertices (staggered),
/// the boundary ring j = N through z = 1; Delaunay
static Planar_disk make_ring_disk(int N, std::size_t* one_vertex)
{
  Planar_disk d;
  d.z.push_back(Cx(0, 0));
  for(int j = 1; j <= N; ++j)
    for(int k = 0; k < 6 * j; ++k) {
      if(j == N && k == 0) *one_vertex = d.z.size();
      const double offset = 0.5 * ((N - j) % 2);
      d.z.push_back(j == N && k == 0 ? Cx(1, 0) : std::polar(double(j) / N, 2 * PI * (k + offset) / (6 * j)));
    }
  d.tris = delaunay(d.z);
  return d;
}

static RF::Polygon_soup planar_soup(const std::vector<Cx>& z, const std::vector<std::array<std::size_t, 3> >& tris)
{
  RF::Polygon_soup s;
  for(const Cx& p : z) s.points.push_back({{ p.real(), p.imag(), 0.0 }});
  for(const auto& t : tris) s.polygons.push_back({ t[0], t[1], t[2] });
  return s;
}

/// inverse stereographic projection from the north pole of the unit sphere, of the points r z
static RF::Polygon_soup cap_soup(const std::vector<Cx>& z, const std::vector<std::array<std::size_t, 3> >& tris, double r)
{
  RF::Polygon_soup s = planar_soup(z, tris);
  for(std::size_t i = 0; i < z.size(); ++i) {
    const Cx p = r * z[i];
    const double q = std::norm(p);
    s.points[i] = {{ 2 * p.real() / (1 + q), 2 * p.imag() / (1 + q), (q - 1) / (1 + q) }};
  }
  return s;
}

/// the disk automorphism z -> (z - a) / (1 - conj(a) z)
static Cx automorphism(Cx z, Cx a) { return (z - a) / (1.0 - std::conj(a) * z); }

static Itr soup_to_itr(const RF::Polygon_soup& soup)
{
  Itr itr;
  const RF::Input_report r = RF::make_intrinsic_triangulation(soup, itr);
  RF_CHECK_MSG(bool(r), r.message);
  return itr;
}

/// number of triangles of `z` that are not positively oriented (exact)
static std::size_t non_positive_triangles(const std::vector<Cx>& z, const std::vector<std::array<std::size_t, 3> >& tris)
{
  std::size_t bad = 0;
  for(const auto& t : tris)
    if(CGAL::orientation(Point_2(z[t[0]].real(), z[t[0]].imag()), Point_2(z[t[1]].real(), z[t[1]].imag()),
                         Point_2(z[t[2]].real(), z[t[2]].imag())) != CGAL::LEFT_TURN) ++bad;
  return bad;
}

// =============================================================================================
// independent checks of a Riemann map

static bool triangle_angles(double a, double b, double c, double out[3]) // out[k] opposite side k
{
  const double l[3] = { a, b, c };
  double s[3] = { a, b, c };
  std::sort(s, s + 3);
  const double x = s[2], y = s[1], zz = s[0];
  const double f = (x + (y + zz)) * (zz - (x - y)) * (zz + (x - y)) * (x + (y - zz)); // Kahan's Heron
  if(!(f > 0) || !std::isfinite(f)) return false;
  const double four_area = std::sqrt(f);
  for(int k = 0; k < 3; ++k) {
    const double p = l[(k + 1) % 3], q = l[(k + 2) % 3], o = l[k];
    out[k] = std::atan2(four_area, p * p + q * q - o * o);
  }
  return true;
}

/// max over vertices of |k_v - rule_v| with rule 0 inside and the cyclic rule on the boundary,
/// all recomputed from `lengths`; R solves sum 2 asin(l_e / 2R) = 2 pi (bisection). NaN on failure.
static double cyclic_residual(const Itr& itr, const std::vector<double>& lengths, double* radius = nullptr)
{
  const std::size_t nv = itr.number_of_vertices();
  std::vector<long double> sum(nv, 0.0L);
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    double l[3], ang[3];
    for(int c = 0; c < 3; ++c) l[c] = lengths[itr.edge(Itr::next(3 * f + Index(c)))];
    if(!triangle_angles(l[0], l[1], l[2], ang)) return std::numeric_limits<double>::quiet_NaN();
    for(int c = 0; c < 3; ++c) sum[itr.origin(3 * f + Index(c))] += ang[c];
  }
  const std::vector<std::vector<Index> > loops = itr.boundary_loops();
  if(loops.size() != 1) return std::numeric_limits<double>::quiet_NaN();
  const std::vector<Index>& loop = loops[0];
  double lmax = 0, L = 0;
  for(Index h : loop) { lmax = (std::max)(lmax, lengths[itr.edge(h)]); L += lengths[itr.edge(h)]; }
  auto central = [&](double R) { long double s = 0; for(Index h : loop) s += 2 * std::asin((std::min)(1.0, lengths[itr.edge(h)] / (2 * R))); return double(s); };
  double lo = lmax / 2, hi = L / 4; // central(lo) >= 2 pi for a centre inside the polygon; central(L/4) <= 2 pi
  if(!(central(lo) >= 2 * PI)) return std::numeric_limits<double>::quiet_NaN();
  for(int it = 0; it < 200; ++it) { const double mid = 0.5 * (lo + hi); (central(mid) > 2 * PI ? lo : hi) = mid; }
  const double R = 0.5 * (lo + hi);
  if(radius) *radius = R;
  double worst = 0;
  for(Index v = 0; v < Index(nv); ++v)
    if(!itr.is_boundary_vertex(v)) worst = (std::max)(worst, double(std::abs(2 * PI - sum[v])));
  for(std::size_t i = 0; i < loop.size(); ++i) {
    const Index h = loop[i], g = loop[(i + loop.size() - 1) % loop.size()]; // g ends where h starts
    const Index v = itr.origin(h);
    const double rule = std::asin(lengths[itr.edge(g)] / (2 * R)) + std::asin(lengths[itr.edge(h)] / (2 * R));
    worst = (std::max)(worst, std::abs(double(PI - sum[v]) - rule));
  }
  return worst;
}

/// the default centre: the interior vertex farthest from the boundary in edge hops, smallest index on ties
static Index default_center(const Itr& itr)
{
  const std::size_t nv = itr.number_of_vertices();
  std::vector<int> dist(nv, -1);
  std::deque<Index> q;
  for(Index v = 0; v < Index(nv); ++v) if(itr.is_boundary_vertex(v)) { dist[v] = 0; q.push_back(v); }
  while(!q.empty()) {
    const Index v = q.front(); q.pop_front();
    itr.for_each_outgoing(v, [&](Index h) {
      const Index w = itr.target(h);
      if(dist[w] < 0) { dist[w] = dist[v] + 1; q.push_back(w); }
    });
  }
  Index best = Itr::null();
  for(Index v = 0; v < Index(nv); ++v)
    if(!itr.is_boundary_vertex(v) && (best == Itr::null() || dist[v] > dist[best])) best = v;
  return best;
}

/// the default anchor: the boundary vertex of smallest input index
static Index default_anchor(const Itr& itr)
{
  Index best = Itr::null();
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v)
    if(itr.is_boundary_vertex(v) && (best == Itr::null() || itr.input_vertex(v) < itr.input_vertex(best))) best = v;
  return best;
}

struct Map_run
{
  RF::Parameterization_result p;
  std::vector<double> errors; // max |k - goal| after each Newton step
  std::vector<Cx> uv; // per intrinsic vertex (empty if the layout is not per vertex)
  double seconds = 0;
};

static Map_run run_map(const Itr& itr, const RF::Flow_target& target, bool flips = false, bool boundary_flips = false)
{
  Map_run m;
  const auto t0 = std::chrono::steady_clock::now();
  RF::Flow_settings settings;
  settings.edge_flips = flips || boundary_flips;
  settings.symmetric_double = boundary_flips;
  RF::Flow_callbacks cb;
  cb.on_start = [&m](const RF::Flow_state&) { m.errors.clear(); }; // a warm start restarts the Riemann map
  cb.on_iteration = [&m](const RF::Flow_state& st) { m.errors.push_back(st.max_curvature_error); return true; };
  m.p = RF::ricci_flow_parameterization(itr, target, settings, cb);
  m.seconds = seconds_since(t0);
  // per vertex of the result's triangulation (the input's vertices; its faces differ after flips)
  const Itr& T = m.p.triangulation;
  if(m.p.corner_uv.size() == T.number_of_halfedges() && m.p.layout.per_vertex && T.number_of_vertices() == itr.number_of_vertices()) {
    m.uv.assign(itr.number_of_vertices(), Cx(std::numeric_limits<double>::quiet_NaN(), 0));
    for(Index c = 0; c < Index(T.number_of_halfedges()); ++c) m.uv[T.origin(c)] = Cx(m.p.corner_uv[c][0], m.p.corner_uv[c][1]);
  }
  return m;
}

/// a Riemann map computed with flips (its triangulation is not the input's; on the double, its
/// boundary edges have the lengths of the final metric): the cyclic rule recomputed on the final
/// triangulation and lengths, the unit circle, injectivity, at most 20 Newton steps; returns the
/// recomputed residual (NaN if the map failed)
static double check_flipped_riemann_map(const std::string& name, const Map_run& m)
{
  RF_CHECK_MSG(m.p.status == Status::OK, name + ": " + m.p.message);
  if(m.p.status != Status::OK) return std::numeric_limits<double>::quiet_NaN();
  const Itr& T = m.p.triangulation;
  RF_CHECK_MSG(m.p.flow.max_curvature_error <= 1e-10, name + ": flow error " + sci(m.p.flow.max_curvature_error));
  RF_CHECK_MSG(m.p.flow.iterations <= 20, name + ": at most 20 Newton steps, took " + std::to_string(m.p.flow.iterations));
  // Newton's convergence is superlinear near the solution (an exact Jacobian, the kites' and
  // the Delaunay metric's included): once e_k <= 1e-3, and above the accuracy, each contraction
  // ratio e_{k+1}/e_k is at most half the previous one (a Jacobian off by a few percent, as the
  // kites' gradient was before it followed the Euclidean flips of stuck edges, gave a constant
  // rate of 0.02 to 0.03 on nefertiti and the needles)
  double previous = 0;
  for(std::size_t k = 0; k + 1 < m.errors.size(); ++k) {
    if(!(m.errors[k] <= 1e-3 && m.errors[k + 1] >= 1e-10)) continue;
    const double ratio = m.errors[k + 1] / m.errors[k];
    if(previous > 0)
      RF_CHECK_MSG(ratio <= 0.5 * previous, name + ": superlinear Newton steps, contraction " + sci(previous) + " then " + sci(ratio) +
                                                " (" + sci(m.errors[k]) + " -> " + sci(m.errors[k + 1]) + ")");
    previous = ratio;
  }
  double radius = 0;
  const double res = cyclic_residual(T, m.p.lengths, &radius);
  // at the flow's default accuracy (the manual: "below 1e-10" on every corpus disk, RFFlipsRiemann)
  RF_CHECK_MSG(res <= 1e-10, name + ": recomputed |k - cyclic rule| on the final triangulation " + sci(res));
  // (the cut of the double restores its boundary edges by Euclidean flips, whose rounding the
  // recomputed residual sees: on needles a few 1e-11)
  RF_CHECK_MSG(std::abs(res - m.p.flow.max_curvature_error) <= 5e-11,
               name + ": the reported error " + sci(m.p.flow.max_curvature_error) + " is the recomputed one " + sci(res));
  RF_CHECK_MSG(std::abs(radius - 1) <= 1e-9, name + ": the final boundary lengths are inscribed in the unit circle, R = " + std::to_string(radius));
  double circle = 0;
  for(Index h = 0; h < Index(T.number_of_halfedges()); ++h)
    if(T.is_boundary_halfedge(h)) circle = (std::max)(circle, std::abs(std::hypot(m.p.corner_uv[h][0], m.p.corner_uv[h][1]) - 1));
  RF_CHECK_MSG(circle <= 1e-9, name + ": boundary on the unit circle to " + sci(circle));
  RF_CHECK_MSG(m.p.layout.injective && m.p.layout.flipped_faces == 0, name + ": the intrinsic layout is injective (exact)");
  // (a layout accumulates the angle defects, up to 1e-10 each, along its spanning tree)
  RF_CHECK_MSG(m.p.layout.max_relative_length_error <= 1e-8,
               name + ": the layout has the final lengths, " + sci(m.p.layout.max_relative_length_error));
  return res;
}

struct Map_stats { double circle = 0, lcr = 0, length = 0, residual = 0, center = 0, anchor = 0; std::size_t flipped = 0; };

/// everything that makes `m` the normalised discrete Riemann map of `itr`, checked independently
static Map_stats check_riemann_map(const std::string& name, const Itr& itr, const Map_run& m,
                                   Index center, Index anchor, double circle_tol)
{
  Map_stats s;
  RF_CHECK_MSG(m.p.status == Status::OK, name + ": " + m.p.message);
  if(m.p.status != Status::OK) return s;
  RF_CHECK_MSG(m.p.layout.per_vertex && m.uv.size() == itr.number_of_vertices(), name + ": one uv per vertex (no cut)");
  if(m.uv.size() != itr.number_of_vertices()) return s;
  RF_CHECK_MSG(m.p.flow.max_curvature_error <= 1e-10, name + ": flow error " + sci(m.p.flow.max_curvature_error));
  // the cyclic rule and flatness, recomputed from the final (normalised) lengths: the circle
  // through the boundary has radius 1, and the reported error is the true one
  double radius = 0;
  s.residual = cyclic_residual(itr, m.p.lengths, &radius);
  RF_CHECK_MSG(s.residual <= 1e-10, name + ": recomputed |k - cyclic rule| (the flow's default accuracy) " + sci(s.residual));
  RF_CHECK_MSG(std::abs(s.residual - m.p.flow.max_curvature_error) <= 1e-11,
               name + ": the reported error " + sci(m.p.flow.max_curvature_error) + " is the recomputed one " + sci(s.residual));
  RF_CHECK_MSG(std::abs(radius - 1) <= 1e-9, name + ": the final lengths are inscribed in the unit circle, R = " + std::to_string(radius));
  RF_CHECK_MSG(std::isfinite(m.p.flow.circle_radius) && m.p.flow.circle_radius > 0, name + ": the flow reports its circle radius");
  // u and the lengths match each other: l_e = exp((u_i + u_j) / 2) l0_e
  double ul = 0;
  for(Index e = 0; e < Index(itr.number_of_edges()); ++e) {
    const Index h = itr.edge_halfedge(e);
    const double l = std::exp(0.5 * (m.p.u[itr.origin(h)] + m.p.u[itr.target(h)])) * itr.length(e);
    ul = (std::max)(ul, std::abs(l / m.p.lengths[e] - 1));
  }
  RF_CHECK_MSG(ul <= 1e-12, name + ": lengths = exp((u_i + u_j)/2) l0 to " + sci(ul));
  // boundary on the unit circle, winding once counterclockwise with increasing angles
  const std::vector<Index> loop = itr.boundary_loops().at(0);
  double winding = 0;
  bool increasing = true;
  for(std::size_t i = 0; i < loop.size(); ++i) {
    const Cx a = m.uv[itr.origin(loop[i])], b = m.uv[itr.target(loop[i])];
    s.circle = (std::max)(s.circle, std::abs(std::abs(a) - 1.0));
    const double d = std::arg(b / a);
    increasing = increasing && d > 0;
    winding += d;
  }
  RF_CHECK_MSG(s.circle <= circle_tol, name + ": boundary on the unit circle to " + sci(s.circle));
  RF_CHECK_MSG(increasing && std::abs(winding - 2 * PI) <= 1e-9, name + ": boundary angles increase, winding once");
  // every face positively oriented (exact): with the simple boundary, the layout is injective
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    const Cx a = m.uv[itr.origin(3 * f)], b = m.uv[itr.origin(3 * f + 1)], c = m.uv[itr.origin(3 * f + 2)];
    if(CGAL::orientation(Point_2(a.real(), a.imag()), Point_2(b.real(), b.imag()), Point_2(c.real(), c.imag())) != CGAL::LEFT_TURN) ++s.flipped;
  }
  RF_CHECK_MSG(s.flipped == 0 && m.p.layout.injective, name + ": injective (" + std::to_string(s.flipped) + " faces not positive)");
  // discrete conformal equivalence to the input: length cross-ratios of every interior edge,
  // l_jk l_il / (l_ki l_lj) around the quadrilateral i j k | j i l. A flow stopped at curvature
  // error 1e-10 fixes the positions only to about `delta` (the layout accumulates the angle
  // defects), so the tolerance grows with 1 / (uv edge length); a normalisation that is not a
  // Moebius map changes these ratios by O(1)
  const double delta = 1e-9;
  double worst_excess = 0, worst_length_excess = 0;
  for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h) {
    const Index t = itr.twin(h);
    if(t == Itr::null() || t < h) continue;
    const Index e[4] = { itr.edge(Itr::next(h)), itr.edge(Itr::prev(h)), itr.edge(Itr::next(t)), itr.edge(Itr::prev(t)) };
    const Index i = itr.origin(h), j = itr.target(h), k = itr.apex(h), l = itr.apex(t);
    const double luv[4] = { std::abs(m.uv[j] - m.uv[k]), std::abs(m.uv[k] - m.uv[i]), std::abs(m.uv[i] - m.uv[l]), std::abs(m.uv[l] - m.uv[j]) };
    const double in = (itr.length(e[0]) * itr.length(e[2])) / (itr.length(e[1]) * itr.length(e[3]));
    const double out = (luv[0] * luv[2]) / (luv[1] * luv[3]);
    const double rel = std::abs(out / in - 1);
    // the layout reproduces the final lengths (same tolerance model)
    for(int q = 0; q < 2; ++q) {
      const double lr = std::abs(luv[q] / m.p.lengths[e[q]] - 1);
      s.length = (std::max)(s.length, lr);
      worst_length_excess = (std::max)(worst_length_excess, lr - (16 * EPS + delta) / luv[q]);
    }
    const double rounding = (16 * EPS + delta) * (1 / luv[0] + 1 / luv[1] + 1 / luv[2] + 1 / luv[3]);
    s.lcr = (std::max)(s.lcr, rel);
    worst_excess = (std::max)(worst_excess, rel - rounding);
  }
  RF_CHECK_MSG(worst_excess <= 1e-8, name + ": length cross-ratios of the input kept (max rel " + sci(s.lcr) + ")");
  RF_CHECK_MSG(worst_length_excess <= 1e-8, name + ": the layout has the final lengths (max rel " + sci(s.length) + ")");
  // normalisation
  s.center = std::abs(m.uv[center]);
  s.anchor = std::abs(std::arg(m.uv[anchor]));
  RF_CHECK_MSG(s.center <= 1e-12, name + ": centre vertex at 0, |uv| = " + sci(s.center));
  RF_CHECK_MSG(s.anchor <= 1e-12 && m.uv[anchor].real() > 0, name + ": anchor at angle 0, angle " + sci(s.anchor));
  return s;
}

static Cx complex_cross_ratio(Cx z1, Cx z2, Cx z3, Cx z4) { return (z1 - z3) * (z2 - z4) / ((z2 - z3) * (z1 - z4)); }

/// max relative difference of the complex cross-ratios of `a` and `b` over 400 quadruples of
/// vertices at pairwise distance >= `sep` in both
static double max_cross_ratio_error(const std::vector<Cx>& a, const std::vector<Cx>& b, double sep, unsigned seed, int* count = nullptr)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, a.size() - 1);
  double worst = 0;
  int found = 0;
  for(int attempt = 0; attempt < 200000 && found < 400; ++attempt) {
    std::size_t q[4];
    for(auto& x : q) x = pick(rng);
    bool ok = true;
    for(int i = 0; i < 4 && ok; ++i)
      for(int j = i + 1; j < 4 && ok; ++j)
        ok = std::abs(a[q[i]] - a[q[j]]) >= sep && std::abs(b[q[i]] - b[q[j]]) >= sep;
    if(!ok) continue;
    ++found;
    const Cx ca = complex_cross_ratio(a[q[0]], a[q[1]], a[q[2]], a[q[3]]);
    const Cx cb = complex_cross_ratio(b[q[0]], b[q[1]], b[q[2]], b[q[3]]);
    worst = (std::max)(worst, std::abs(ca - cb) / std::abs(cb));
  }
  if(count) *count = found;
  return worst;
}

/// the automorphism of the disk sending w[center] to 0 and w[anchor] to the positive real axis
static std::vector<Cx> normalised(const std::vector<Cx>& w, std::size_t center, std::size_t anchor)
{
  const Cx c = w[center];
  const Cx rot = std::polar(1.0, -std::arg(automorphism(w[anchor], c)));
  std::vector<Cx> out(w.size());
  for(std::size_t i = 0; i < w.size(); ++i) out[i] = rot * automorphism(w[i], c);
  return out;
}

static double max_distance(const std::vector<Cx>& a, const std::vector<Cx>& b)
{
  double d = 0;
  for(std::size_t i = 0; i < a.size(); ++i) d = (std::max)(d, std::abs(a[i] - b[i]));
  return d;
}

/// per intrinsic vertex, the planar point of its input vertex
static std::vector<Cx> by_intrinsic(const Itr& itr, const std::vector<Cx>& z)
{
  std::vector<Cx> out(itr.number_of_vertices());
  for(Index v = 0; v < Index(out.size()); ++v) out[v] = z[itr.input_vertex(v)];
  return out;
}

/// the least-squares circle (algebraic fit) through the boundary uvs: (max r - min r) / mean r
static double boundary_radius_spread(const Itr& itr, const std::vector<Cx>& uv)
{
  std::vector<Cx> p;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) if(itr.is_boundary_vertex(v)) p.push_back(uv[v]);
  // minimise sum (x^2 + y^2 + D x + E y + F)^2: normal equations, solved by Cramer's rule
  double M[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, r[3] = {0, 0, 0};
  for(const Cx& q : p) {
    const double row[3] = { q.real(), q.imag(), 1.0 }, rhs = -std::norm(q);
    for(int i = 0; i < 3; ++i) { r[i] += row[i] * rhs; for(int j = 0; j < 3; ++j) M[i][j] += row[i] * row[j]; }
  }
  auto det = [](double A[3][3]) {
    return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
           A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  };
  double sol[3];
  const double d = det(M);
  for(int k = 0; k < 3; ++k) {
    double A[3][3];
    for(int i = 0; i < 3; ++i) for(int j = 0; j < 3; ++j) A[i][j] = (j == k) ? r[i] : M[i][j];
    sol[k] = det(A) / d;
  }
  const Cx c(-sol[0] / 2, -sol[1] / 2);
  double lo = std::numeric_limits<double>::infinity(), hi = 0, mean = 0;
  for(const Cx& q : p) { const double rr = std::abs(q - c); lo = (std::min)(lo, rr); hi = (std::max)(hi, rr); mean += rr; }
  mean /= double(p.size());
  return (hi - lo) / mean;
}

// =============================================================================================
// 1. exactness oracle: an automorphism-moved disk on a spherical cap

static void test_exactness()
{
  std::printf("1. exactness: disk moved by z -> (z - 0.6)/(1 - 0.6 z), lifted on a spherical cap\n");
  const Planar_disk d = make_irregular_disk(0.08, 7);
  std::vector<Cx> w(d.z.size());
  for(std::size_t i = 0; i < w.size(); ++i) w[i] = automorphism(d.z[i], Cx(0.6, 0));
  RF_CHECK_MSG(non_positive_triangles(d.z, d.tris) == 0 && non_positive_triangles(w, d.tris) == 0,
               "the moved planar mesh is a valid flat disk (the oracle's premise)");
  // the boundary sampling becomes very uneven: ratio of the longest to the shortest boundary edge
  const Itr itr = soup_to_itr(cap_soup(w, d.tris, 0.8));
  {
    const std::vector<Index> loop = itr.boundary_loops().at(0);
    double lo = 1e300, hi = 0;
    for(Index h : loop) { lo = (std::min)(lo, itr.length(itr.edge(h))); hi = (std::max)(hi, itr.length(itr.edge(h))); }
    std::printf("  %zu vertices, %zu faces, %zu boundary vertices, boundary edge lengths %.3g .. %.3g (ratio %.1f)\n",
                itr.number_of_vertices(), itr.number_of_faces(), loop.size(), lo, hi, hi / lo);
    RF_CHECK_MSG(hi / lo > 10, "the boundary sampling is very uneven");
  }
  const Index center = default_center(itr), anchor = default_anchor(itr);
  const Map_run m = run_map(itr, RF::make_riemann_map_target(itr));
  const Map_stats s = check_riemann_map("cap", itr, m, center, anchor, 1e-10);
  if(m.uv.size() != itr.number_of_vertices()) return;
  const std::vector<Cx> wi = by_intrinsic(itr, w);
  int quads = 0;
  const double cr = max_cross_ratio_error(m.uv, wi, 0.2, 11, &quads);
  const double pos = max_distance(m.uv, normalised(wi, center, anchor));
  std::printf("  Riemann map: %zu iterations, %zu factorizations, error %s, %.3f s; %d cross-ratios: max rel error %s;"
              " max |uv - automorphism(w)| = %s; circle %s, length cross-ratios %s\n",
              m.p.flow.iterations, m.p.flow.factorizations, sci(m.p.flow.max_curvature_error).c_str(), m.seconds, quads,
              sci(cr).c_str(), sci(pos).c_str(), sci(s.circle).c_str(), sci(s.lcr).c_str());
  RF_CHECK_MSG(quads >= 100, "enough well-separated quadruples");
  RF_CHECK_MSG(cr <= 1e-8, "cap: cross-ratios equal the planar ones to " + sci(cr));
  RF_CHECK_MSG(pos <= 1e-8, "cap: the layout is the normalising automorphism of the planar mesh, to " + sci(pos));

  // negative control: equal boundary curvature 2 pi / m is not the Riemann map. (It fails by
  // O(1) only because the base sampling is not an automorphism image of a uniform one: the
  // vertex-scaling class of the cap is that of the unmoved planar disk, so with a jittered
  // uniform base the equal-spacing solution is nearly that disk and misses by ~1e-2 only.)
  const std::size_t nb = itr.boundary_loops().at(0).size();
  std::vector<double> k(itr.number_of_vertices(), 0.0);
  for(Index v = 0; v < Index(k.size()); ++v) if(itr.is_boundary_vertex(v)) k[v] = 2 * PI / double(nb);
  const Map_run e = run_map(itr, RF::make_curvature_target(itr, k));
  RF_CHECK_MSG(e.p.status == Status::OK && e.uv.size() == itr.number_of_vertices(), "equal spacing 2 pi/m: " + e.p.message);
  if(e.uv.size() == itr.number_of_vertices()) {
    const double cre = max_cross_ratio_error(e.uv, wi, 0.2, 11);
    std::printf("  equal spacing 2 pi/m: max cross-ratio rel error %s (fails the oracle)\n", sci(cre).c_str());
    RF_CHECK_MSG(cre > 1e-2, "equal spacing fails the cross-ratio test by O(1): " + sci(cre));
  }
}


/// the exactness oracle with needles: vertices of a few rings of the planar disk moved to within
/// 1e-5 of a neighbour, Delaunay triangulated again, then the same automorphism and lift. The
/// planar mesh is Delaunay, and so is its automorphism image (a disk automorphism maps circles
/// inside the disk to circles inside it), the solution: the flow reaches the exact map with the
/// fixed triangulation and with interior flips (none needed there); with flips across the
/// boundary it reaches another discrete map (below)
static void test_exactness_with_needles()
{
  std::printf("1b. exactness with needles\n");
  Planar_disk d = make_irregular_disk(0.08, 7);
  // neighbours from the triangles
  std::vector<std::vector<std::size_t> > nb(d.z.size());
  for(const auto& t : d.tris) for(int k = 0; k < 3; ++k) nb[t[std::size_t(k)]].push_back(t[std::size_t((k + 1) % 3)]);
  std::size_t moved = 0;
  double closest = 1e300;
  for(std::size_t v = 0; v < d.z.size(); ++v) {
    const double r = std::abs(d.z[v]);
    const bool ring = (r > 0.25 && r < 0.33) || (r > 0.55 && r < 0.62) || (r > 0.8 && r < 0.86);
    if(!ring || nb[v].empty()) continue;
    const Cx old = d.z[v];
    const Cx target = d.z[nb[v][0]];
    if(std::abs(target) >= 1 - 1e-9) continue; // not onto the boundary
    d.z[v] = target + 1e-5 * (old - target) / std::abs(old - target);
    if(non_positive_triangles(d.z, d.tris) != 0) { d.z[v] = old; continue; }
    ++moved;
    closest = (std::min)(closest, std::abs(d.z[v] - target));
  }
  // the Delaunay triangulation of the moved points: needles and slivers where vertices nearly
  // coincide (the oracle needs a triangulation that is Delaunay for the planar points: the
  // discrete conformal class of vertex scaling with flips is that of the Delaunay triangulation)
  d.tris = delaunay(d.z);
  double aspect = 0; // longest over shortest edge
  for(const auto& t : d.tris) {
    double lo = 1e300, hi = 0;
    for(int k = 0; k < 3; ++k) {
      const double l = std::abs(d.z[t[std::size_t(k)]] - d.z[t[std::size_t((k + 1) % 3)]]);
      lo = (std::min)(lo, l); hi = (std::max)(hi, l);
    }
    aspect = (std::max)(aspect, hi / lo);
  }
  std::printf("  %zu vertices moved to within %.1e of a neighbour; needles of edge ratio up to %.0f\n", moved, closest, aspect);
  RF_CHECK_MSG(aspect > 1e3, "needles: triangles with edge ratio above 1000");
  RF_CHECK_MSG(moved >= 20, "needles: enough vertices moved, " + std::to_string(moved));
  std::vector<Cx> w(d.z.size());
  for(std::size_t i = 0; i < w.size(); ++i) w[i] = automorphism(d.z[i], Cx(0.6, 0));
  RF_CHECK_MSG(non_positive_triangles(w, d.tris) == 0, "needles: the moved planar mesh is a valid flat disk");
  const Itr itr = soup_to_itr(cap_soup(w, d.tris, 0.8));
  RF_CHECK_MSG(itr.number_of_faces() == d.tris.size(), "needles: the cap passes the input checks");
  if(itr.number_of_faces() != d.tris.size()) return;
  const Index center = default_center(itr), anchor = default_anchor(itr);
  const std::vector<Cx> wi = by_intrinsic(itr, w);
  for(int flips = 0; flips < 3; ++flips) {
    const Map_run m = run_map(itr, RF::make_riemann_map_target(itr), flips >= 1, flips == 2);
    const std::string tag = flips == 2 ? "needles, boundary flips on" : flips ? "needles, flips on" : "needles";
    RF_CHECK_MSG(m.p.status == Status::OK && m.uv.size() == itr.number_of_vertices(), tag + ": converges, " + m.p.message);
    if(m.uv.size() != itr.number_of_vertices()) continue;
    const double cr = max_cross_ratio_error(m.uv, wi, 0.2, 11);
    const double pos = max_distance(m.uv, normalised(wi, center, anchor));
    std::printf("  %s: %zu iterations, %zu flips, error %s; max cross-ratio rel error %s, max |uv - automorphism(w)| %s\n",
                tag.c_str(), m.p.flow.iterations, m.p.flow.flips, sci(m.p.flow.max_curvature_error).c_str(), sci(cr).c_str(),
                sci(pos).c_str());
    RF_CHECK_MSG(m.p.flow.max_curvature_error <= 1e-10 && m.p.layout.injective, tag + ": converged, injective");
    if(flips == 2) {
      // boundary faces of the planar disk are obtuse at their apex: at the solution the double's
      // Delaunay triangulation crosses the boundary, and its metric is not the planar one on the
      // input's boundary faces (another discrete structure, exact in test 1c): the map agrees
      // with the planar one to discretisation accuracy only
      check_flipped_riemann_map(tag, m);
      // the manual's figure (RFFlipsRiemann): 1e-2, twice the measured 4.7e-3 rounded up
      RF_CHECK_MSG(m.p.symmetric_double && pos <= 1e-2, tag + ": within discretisation accuracy of the planar map, " + sci(pos));
      continue;
    }
    RF_CHECK_MSG(cr <= 1e-8, tag + ": cross-ratios equal the planar ones to " + sci(cr));
    RF_CHECK_MSG(pos <= 1e-8, tag + ": the layout is the normalising automorphism, to " + sci(pos));
  }
}

/// the exactness oracle across the boundary: a planar disk (boundary on the unit circle) with
/// points near the middle of boundary chords, so that boundary faces are obtuse at their apex
/// (in the symmetric double the chord is not Delaunay: an edge kk' crosses it in the solution).
/// The input metric is the planar one times exp(-u), u a bump inside |z| < 0.6 (not flat there)
/// and 0 near the boundary, where the input's Euclidean flips of the double are then those of the
/// planar disk. With boundary flips the Riemann map is the planar disk itself, exactly: the
/// boundary rule has to measure the chords through the kites
static void test_exactness_across_the_boundary()
{
  std::printf("1c. exactness across the boundary: obtuse boundary faces, the double's kites in the solution\n");
  // the input must be Delaunay for its own metric (no Euclidean flip of the input inside, which
  // would change its conformal class): the first seed whose jittered disk has no near-tie that
  // the bump breaks
  Planar_disk d;
  Itr itr;
  std::size_t obtuse = 0, planar_crossings = 0;
  bool premises = false;
  unsigned seed = 1;
  for(; seed <= 20 && !premises; ++seed) {
    d = make_irregular_disk(0.1, seed);
    std::vector<Cx> ring;
    for(const Cx& p : d.z) if(std::abs(std::abs(p) - 1) < 1e-12) ring.push_back(p);
    std::sort(ring.begin(), ring.end(), [](const Cx& a, const Cx& b) { return std::arg(a) < std::arg(b); });
    for(std::size_t k = 0; k < ring.size(); k += 2) {
      const Cx a = ring[k], b = ring[(k + 1) % ring.size()];
      const Cx mid = 0.5 * (a + b);
      d.z.push_back(mid * (1 - 0.25 * 0.5 * std::abs(b - a) / std::abs(mid))); // apex angle 2 atan(4) = 152 degrees
    }
    d.tris = delaunay(d.z);
    obtuse = 0;
    for(const auto& t : d.tris)
      for(int c = 0; c < 3; ++c) {
        const Cx p = d.z[t[std::size_t(c)]], q = d.z[t[std::size_t((c + 1) % 3)]], r = d.z[t[std::size_t((c + 2) % 3)]];
        if(std::abs(std::abs(q) - 1) < 1e-12 && std::abs(std::abs(r) - 1) < 1e-12 && std::abs(std::abs(p) - 1) > 1e-12 &&
           std::real((q - p) * std::conj(r - p)) < 0) ++obtuse;
      }
    std::vector<double> u(d.z.size(), 0.0);
    for(std::size_t i = 0; i < u.size(); ++i) {
      const double r2 = std::norm(d.z[i]) / 0.36;
      if(r2 < 1) u[i] = 0.3 * (1 - r2) * (1 - r2) * std::cos(2 * std::arg(d.z[i]) + 1);
    }
    itr = soup_to_itr(planar_soup(d.z, d.tris));
    for(Index e = 0; e < Index(itr.number_of_edges()); ++e) {
      const Index h = itr.edge_halfedge(e);
      const std::size_t a = itr.input_vertex(itr.origin(h)), b = itr.input_vertex(itr.target(h));
      itr.set_length(e, std::abs(d.z[a] - d.z[b]) * std::exp(-0.5 * (u[a] + u[b])));
    }
    bool delaunay_input = true, curved = false;
    for(Index e = 0; e < Index(itr.number_of_edges()); ++e) delaunay_input = delaunay_input && RF::is_delaunay_edge(itr, itr.lengths(), e);
    std::vector<long double> sum(itr.number_of_vertices(), 0.0L);
    for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
      double l[3], ang[3];
      for(int c = 0; c < 3; ++c) l[c] = itr.length(itr.edge(Itr::next(3 * f + Index(c))));
      if(triangle_angles(l[0], l[1], l[2], ang)) for(int c = 0; c < 3; ++c) sum[itr.origin(3 * f + Index(c))] += ang[c];
    }
    for(Index v = 0; v < Index(itr.number_of_vertices()); ++v)
      curved = curved || (!itr.is_boundary_vertex(v) && std::abs(double(sum[v]) - 2 * PI) > 1e-3);
    // the planar disk's double has a symmetric Delaunay triangulation (no stuck edges: no Delaunay
    // cell that the boundary crosses through two of its sides), so that the solution's metric is
    // the planar one on a symmetric triangulation
    RF::internal::Symmetric_double sd;
    const Itr flat = soup_to_itr(planar_soup(d.z, d.tris));
    bool symmetric_delaunay = RF::internal::make_symmetric_double(flat, sd) == Status::OK;
    if(symmetric_delaunay) {
      std::vector<double> dl = sd.D.lengths();
      const RF::internal::Symmetric_flip_result fr = RF::internal::flip_symmetric_to_delaunay(
        sd.D, dl, sd.sigma_edge, RF::Flip_rule::EUCLIDEAN, [](Index) { return false; }, [](Index) {});
      symmetric_delaunay = fr.flip.status == Status::OK && fr.stuck_edges.empty() && fr.flip.flips > 0;
      // the edges of that triangulation that cross the mirror (a vertex to its mirror image)
      planar_crossings = 0;
      for(Index e = 0; e < Index(sd.D.number_of_edges()); ++e) {
        const Index h = sd.D.edge_halfedge(e);
        const Index a = sd.D.origin(h), b = sd.D.target(h);
        planar_crossings += a != b && sd.mirror_vertex[a] == b;
      }
    }
    premises = obtuse >= 10 && delaunay_input && curved && symmetric_delaunay;
  }
  std::printf("  seed %u: %zu vertices, %zu obtuse boundary faces, the input is Delaunay for its metric and not flat inside, the planar"
              " double has a symmetric Delaunay triangulation\n", seed - 1,
              itr.number_of_vertices(), obtuse);
  RF_CHECK_MSG(premises, "the oracle's premises: obtuse boundary faces, a Delaunay input, curved inside, a symmetric Delaunay double");
  if(!premises) return;
  const Index center = default_center(itr), anchor = default_anchor(itr);
  const std::vector<Cx> wi = by_intrinsic(itr, d.z);
  const Map_run m = run_map(itr, RF::make_riemann_map_target(itr), true, true);
  check_flipped_riemann_map("across the boundary", m);
  if(m.uv.size() != itr.number_of_vertices()) return;
  const double pos = max_distance(m.uv, normalised(wi, center, anchor));
  const double cr = max_cross_ratio_error(m.uv, wi, 0.2, 11);
  std::printf("  %zu Newton steps, %zu flips, error %s, doubled %d, %zu edges cross the boundary at the end; max |uv - automorphism(z)| %s,"
              " cross-ratios %s\n", m.p.flow.iterations, m.p.flow.flips, sci(m.p.flow.max_curvature_error).c_str(), int(m.p.symmetric_double),
              m.p.restoring_flips, sci(pos).c_str(), sci(cr).c_str());
  // the solution's metric is the planar disk's: its edges across the boundary at the end are those
  // of the planar double's symmetric Delaunay triangulation (counted in the premises)
  RF_CHECK_MSG(m.p.symmetric_double && m.p.restoring_flips == planar_crossings && planar_crossings > 0,
               "across the boundary: the solution has the planar double's " + std::to_string(planar_crossings) + " kites across the boundary, " +
               std::to_string(m.p.restoring_flips));
  RF_CHECK_MSG(m.p.flow.iterations >= 3, "across the boundary: the flow moved (the input is not flat)");
  // the manual's figure (RFFlipsRiemann): 3e-14, twice the measured 1.1e-14 rounded up
  RF_CHECK_MSG(pos <= 3e-14, "across the boundary: the map is the planar disk up to its normalising automorphism, to " + sci(pos));
  RF_CHECK_MSG(cr <= 1e-8, "across the boundary: cross-ratios of the planar disk to " + sci(cr));
  // the same input with the boundary edges kept: its metric is a vertex scaling of the planar one
  // on the input triangulation, which is Delaunay for the planar points, so the planar disk is
  // the Riemann map of that class too. Exact as well, to the accuracy of the other exactness
  // oracles (a flow stopped at 1e-10 fixes positions to about 1e-9; 1e-8 as in section 1)
  const Map_run k = run_map(itr, RF::make_riemann_map_target(itr), true, false);
  RF_CHECK_MSG(k.p.status == Status::OK && k.uv.size() == itr.number_of_vertices(), "boundary edges kept: " + k.p.message);
  if(k.uv.size() == itr.number_of_vertices()) {
    const double pk = max_distance(k.uv, normalised(wi, center, anchor));
    std::printf("  boundary edges kept: %zu Newton steps, error %s, max |uv - automorphism(z)| %s\n", k.p.flow.iterations,
                sci(k.p.flow.max_curvature_error).c_str(), sci(pk).c_str());
    RF_CHECK_MSG(pk <= 1e-8, "boundary edges kept: the map is the planar disk too, to " + sci(pk));
  }
}

// =============================================================================================
// 2. a planar disk whose boundary is the unit circle: the identity up to automorphism

static void test_identity()
{
  std::printf("2. planar disk with its boundary on the unit circle\n");
  const Planar_disk d = make_irregular_disk(0.07, 3);
  const Itr itr = soup_to_itr(planar_soup(d.z, d.tris));
  const Index center = default_center(itr), anchor = default_anchor(itr);
  const Map_run m = run_map(itr, RF::make_riemann_map_target(itr));
  check_riemann_map("planar disk", itr, m, center, anchor, 1e-10);
  if(m.uv.size() != itr.number_of_vertices()) return;
  const std::vector<Cx> zi = by_intrinsic(itr, d.z);
  int quads = 0;
  const double cr = max_cross_ratio_error(m.uv, zi, 0.2, 5, &quads);
  const double pos = max_distance(m.uv, normalised(zi, center, anchor));
  std::printf("  %zu vertices: %zu iterations, %d cross-ratios: max rel error %s; max |uv - automorphism(z)| = %s\n",
              itr.number_of_vertices(), m.p.flow.iterations, quads, sci(cr).c_str(), sci(pos).c_str());
  RF_CHECK_MSG(quads >= 100 && cr <= 1e-9, "planar disk: cross-ratios equal to " + sci(cr));
  RF_CHECK_MSG(pos <= 1e-9, "planar disk: the layout is the normalising automorphism of the input, to " + sci(pos));
  RF_CHECK_MSG(m.p.flow.iterations <= 15, "planar disk: at most 15 Newton steps");
}

// =============================================================================================
// 3. convergence to the continuous Riemann map of f(D), f(z) = z + z^2/4

static void test_convergence()
{
  std::printf("3. convergence: f(D), f(z) = z + z^2/4, exact map f^{-1} (f(0) -> 0, f(1) -> 1)\n");
  const int rings[3] = { 12, 25, 50 };
  double err[3] = { 0, 0, 0 }, hs[3] = { 0, 0, 0 };
  bool ok = true;
  for(int r = 0; r < 3; ++r) {
    std::size_t one = 0;
    const Planar_disk d = make_ring_disk(rings[r], &one);
    std::vector<Cx> fz(d.z.size());
    for(std::size_t i = 0; i < fz.size(); ++i) fz[i] = d.z[i] + d.z[i] * d.z[i] / 4.0;
    RF_CHECK_MSG(non_positive_triangles(fz, d.tris) == 0, "f maps the disk mesh to a valid planar mesh");
    const Itr itr = soup_to_itr(planar_soup(fz, d.tris));
    // intrinsic indices of input vertices 0 (z = 0) and `one` (z = 1)
    Index center = Itr::null(), anchor = Itr::null();
    for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) {
      if(itr.input_vertex(v) == 0) center = v;
      if(itr.input_vertex(v) == one) anchor = v;
    }
    RF::Flow_target t = RF::make_riemann_map_target(itr);
    t.center_vertex = center;
    t.anchor_vertex = anchor;
    const Map_run m = run_map(itr, t);
    const std::string name = "f(D), " + std::to_string(itr.number_of_vertices()) + " vertices";
    check_riemann_map(name, itr, m, center, anchor, 1e-10);
    if(m.uv.size() != itr.number_of_vertices()) { ok = false; continue; }
    err[r] = max_distance(m.uv, by_intrinsic(itr, d.z));
    hs[r] = 1.0 / rings[r];
    std::printf("  %zu vertices, h = %.4f: %zu iterations, %.3f s, max |uv - f^{-1}| = %s\n", itr.number_of_vertices(), hs[r],
                m.p.flow.iterations, m.seconds, sci(err[r]).c_str());
  }
  if(!ok) return;
  const double rate1 = std::log(err[0] / err[1]) / std::log(hs[0] / hs[1]);
  const double rate2 = std::log(err[1] / err[2]) / std::log(hs[1] / hs[2]);
  std::printf("  observed rates: %.2f, %.2f (error ~ h^rate)\n", rate1, rate2);
  RF_CHECK_MSG(err[1] < err[0] && err[2] < err[1], "the error decreases with refinement");
  // the theory proves convergence on such meshes, without a sharp general rate; require > 0.5
  RF_CHECK_MSG(rate1 > 0.5 && rate2 > 0.5, "convergence rate above 0.5: " + std::to_string(rate1) + ", " + std::to_string(rate2));
  RF_CHECK_MSG(err[2] < 1e-2, "the finest mesh is close to f^{-1}: " + sci(err[2]));
}

// =============================================================================================
// 4. mesh level: named parameters, Surface_mesh and Polyhedron_3

template <class Mesh>
struct Mesh_run
{
  Status status = Status::OK;
  std::vector<std::array<double, 2> > uv; // by soup index
  bool untouched = true;                  // no uv written
  std::size_t iterations = 0;
};

template <class Mesh>
static Mesh_run<Mesh> mesh_run(const RF::Polygon_soup& soup, int which, std::size_t center, std::size_t anchor)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  Mesh mesh;
  std::vector<Point_3> points;
  for(const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t> > polygons = soup.polygons;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  std::map<std::array<double, 3>, std::size_t> index_of;
  for(std::size_t i = 0; i < soup.points.size(); ++i) index_of[soup.points[i]] = i;
  std::vector<vertex_descriptor> vd(soup.points.size());
  std::map<vertex_descriptor, std::size_t> idx;
  for(vertex_descriptor v : vertices(mesh)) {
    const Point_3& p = get(CGAL::vertex_point, mesh, v);
    const std::size_t i = index_of.at({{ p.x(), p.y(), p.z() }});
    vd[i] = v; idx[v] = i;
  }
  std::map<vertex_descriptor, Point_2> storage;
  for(vertex_descriptor v : vertices(mesh)) storage[v] = Point_2(SENTINEL, SENTINEL);
  boost::associative_property_map<std::map<vertex_descriptor, Point_2> > uvmap(storage);
  const auto circle = RF::parameters::boundary_condition(RF::Boundary_condition::CIRCLE);
  RF::Parameterization_result p;
  if(which == 0) p = RF::ricci_flow_parameterization(mesh, circle.vertex_uv_map(uvmap));
  else if(which == 1) p = RF::ricci_flow_parameterization(mesh, circle.center_vertex(vd[center]).anchor_vertex(vd[anchor]).vertex_uv_map(uvmap));
  else if(which == 2) p = RF::ricci_flow_parameterization(mesh, circle.center_vertex(vd[center]).vertex_uv_map(uvmap));
  else p = RF::ricci_flow_parameterization(mesh, circle.anchor_vertex(vd[anchor]).vertex_uv_map(uvmap));
  Mesh_run<Mesh> r;
  r.status = p.status;
  r.iterations = p.flow.iterations;
  r.uv.resize(soup.points.size());
  for(const auto& e : storage) {
    r.uv[idx[e.first]] = {{ e.second.x(), e.second.y() }};
    if(e.second.x() != SENTINEL || e.second.y() != SENTINEL) r.untouched = false;
  }
  return r;
}

static RF::Polygon_soup octahedron()
{
  RF::Polygon_soup s;
  s.points = { {{1, 0, 0}}, {{-1, 0, 0}}, {{0, 1, 0}}, {{0, -1, 0}}, {{0, 0, 1}}, {{0, 0, -1}} };
  s.polygons = { {0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5} };
  return s;
}

static RF::Polygon_soup annulus()
{
  std::size_t one = 0;
  const Planar_disk d = make_ring_disk(8, &one);
  std::vector<std::array<std::size_t, 3> > kept;
  for(const auto& t : d.tris)
    if(std::abs(d.z[t[0]]) > 0.3 && std::abs(d.z[t[1]]) > 0.3 && std::abs(d.z[t[2]]) > 0.3) kept.push_back(t);
  // drop the vertices no face uses (vertices inside the hole)
  std::vector<std::size_t> renum(d.z.size(), std::size_t(-1));
  std::vector<Cx> z;
  for(auto& t : kept) for(auto& v : t) { if(renum[v] == std::size_t(-1)) { renum[v] = z.size(); z.push_back(d.z[v]); } v = renum[v]; }
  return planar_soup(z, kept);
}

static void test_mesh_level()
{
  std::printf("4. mesh level: boundary_condition(CIRCLE), center_vertex, anchor_vertex\n");
  const Planar_disk d = make_irregular_disk(0.12, 5);
  std::vector<Cx> w(d.z.size());
  for(std::size_t i = 0; i < w.size(); ++i) w[i] = automorphism(d.z[i], Cx(0.3, -0.2));
  const RF::Polygon_soup soup = cap_soup(w, d.tris, 0.9);
  const Itr itr = soup_to_itr(soup);
  bool identity_numbering = true;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) identity_numbering = identity_numbering && itr.input_vertex(v) == v;
  RF_CHECK_MSG(identity_numbering && itr.number_of_vertices() == soup.points.size(), "intrinsic numbering = soup numbering");
  // a user centre (the interior vertex nearest w = 0.4 + 0.3i) and anchor (the boundary vertex nearest angle 2)
  std::size_t center = 0, anchor = 0, interior = 0;
  double bc = 1e300, ba = 1e300;
  for(std::size_t i = 0; i < w.size(); ++i) {
    if(itr.is_boundary_vertex(Index(i))) { const double a = std::abs(std::arg(w[i]) - 2.0); if(a < ba) { ba = a; anchor = i; } }
    else { interior = i; const double c = std::abs(w[i] - Cx(0.4, 0.3)); if(c < bc) { bc = c; center = i; } }
  }
  const std::size_t dc = default_center(itr), da = default_anchor(itr);
  RF_CHECK_MSG(center != dc && anchor != da, "the user centre and anchor are not the defaults");

  // reference: the mesh-independent call, default and user normalisation
  const Map_run ref_default = run_map(itr, RF::make_riemann_map_target(itr));
  RF::Flow_target t = RF::make_riemann_map_target(itr);
  t.center_vertex = Index(center); t.anchor_vertex = Index(anchor);
  const Map_run ref_user = run_map(itr, t);
  check_riemann_map("mesh-independent, default normalisation", itr, ref_default, Index(dc), Index(da), 1e-10);
  check_riemann_map("mesh-independent, user normalisation", itr, ref_user, Index(center), Index(anchor), 1e-10);
  if(ref_default.uv.empty() || ref_user.uv.empty()) return;
  // the two normalisations differ by the automorphism that moves the centre and the anchor
  RF_CHECK_MSG(max_distance(ref_user.uv, normalised(ref_default.uv, center, anchor)) <= 1e-10,
               "user normalisation = default one composed with the normalising automorphism");
  // user centre only / anchor only: the other one keeps its default
  {
    RF::Flow_target tc = RF::make_riemann_map_target(itr);
    tc.center_vertex = Index(center);
    const Map_run rc = run_map(itr, tc);
    RF_CHECK_MSG(rc.p.status == Status::OK && rc.uv.size() == itr.number_of_vertices(), "centre only: " + rc.p.message);
    if(rc.uv.size() == itr.number_of_vertices())
      RF_CHECK_MSG(std::abs(rc.uv[center]) <= 1e-12 && std::abs(std::arg(rc.uv[da])) <= 1e-12, "centre only: default anchor at angle 0");
  }

  auto max_diff = [](const std::vector<std::array<double, 2> >& a, const std::vector<Cx>& b) {
    double m = 0;
    for(std::size_t i = 0; i < a.size(); ++i) m = (std::max)(m, std::abs(Cx(a[i][0], a[i][1]) - b[i]));
    return m;
  };
  for(int which = 0; which < 4; ++which) {
    const Mesh_run<Surface_mesh> a = mesh_run<Surface_mesh>(soup, which, center, anchor);
    const Mesh_run<Polyhedron> b = mesh_run<Polyhedron>(soup, which, center, anchor);
    const std::string tag = which == 0 ? "defaults" : which == 1 ? "center_vertex + anchor_vertex" : which == 2 ? "center_vertex" : "anchor_vertex";
    RF_CHECK_MSG(a.status == Status::OK && b.status == Status::OK, tag + ": both mesh types succeed");
    RF_CHECK_MSG(!a.untouched && a.uv == b.uv && a.iterations == b.iterations, tag + ": Surface_mesh and Polyhedron_3 bit-identical");
    const std::size_t c = (which == 1 || which == 2) ? center : dc, an = (which == 1 || which == 3) ? anchor : da;
    RF_CHECK_MSG(std::hypot(a.uv[c][0], a.uv[c][1]) <= 1e-12, tag + ": the centre vertex at (0,0)");
    RF_CHECK_MSG(std::abs(a.uv[an][1]) <= 1e-12 && std::abs(a.uv[an][0] - 1) <= 1e-10, tag + ": the anchor at (1,0)");
    const std::vector<Cx> expected = which == 1 ? ref_user.uv : normalised(ref_default.uv, c, an);
    const double diff = max_diff(a.uv, expected);
    RF_CHECK_MSG(diff <= 1e-10, tag + ": the mesh-independent map, to " + sci(diff));
  }
  // a second run gives the same bits
  RF_CHECK_MSG(mesh_run<Surface_mesh>(soup, 1, center, anchor).uv == mesh_run<Surface_mesh>(soup, 1, center, anchor).uv, "two runs bit-identical");

  // INVALID_PARAMETER: centre on the boundary, anchor inside; nothing written
  {
    const Mesh_run<Surface_mesh> a = mesh_run<Surface_mesh>(soup, 2, anchor, anchor); // boundary vertex as centre
    const Mesh_run<Polyhedron> b = mesh_run<Polyhedron>(soup, 3, center, interior);   // interior vertex as anchor
    RF_CHECK_MSG(a.status == Status::INVALID_PARAMETER && a.untouched, std::string("boundary centre: ") + RF::status_name(a.status));
    RF_CHECK_MSG(b.status == Status::INVALID_PARAMETER && b.untouched, std::string("interior anchor: ") + RF::status_name(b.status));
    RF::Flow_target t1 = RF::make_riemann_map_target(itr), t2 = t1, t3 = t1;
    t1.center_vertex = Index(anchor);
    t2.anchor_vertex = Index(interior);
    t3.center_vertex = Index(itr.number_of_vertices());
    RF_CHECK_MSG(RF::ricci_flow_parameterization(itr, t1).status == Status::INVALID_PARAMETER, "mesh-independent: boundary centre refused");
    RF_CHECK_MSG(RF::ricci_flow_parameterization(itr, t2).status == Status::INVALID_PARAMETER, "mesh-independent: interior anchor refused");
    RF_CHECK_MSG(RF::ricci_flow_parameterization(itr, t3).status == Status::INVALID_PARAMETER, "mesh-independent: centre out of range refused");
  }
  // WRONG_TOPOLOGY: an annulus and a closed mesh
  for(int k = 0; k < 2; ++k) {
    const RF::Polygon_soup s = k == 0 ? annulus() : octahedron();
    const std::string tag = k == 0 ? "annulus" : "closed octahedron";
    const Mesh_run<Surface_mesh> a = mesh_run<Surface_mesh>(s, 0, 0, 0);
    const Mesh_run<Polyhedron> b = mesh_run<Polyhedron>(s, 0, 0, 0);
    RF_CHECK_MSG(a.status == Status::WRONG_TOPOLOGY && a.untouched, tag + ", Surface_mesh: " + RF::status_name(a.status));
    RF_CHECK_MSG(b.status == Status::WRONG_TOPOLOGY && b.untouched, tag + ", Polyhedron_3: " + RF::status_name(b.status));
    const Itr it = soup_to_itr(s);
    RF_CHECK_MSG(RF::ricci_flow_parameterization(it, RF::make_riemann_map_target(it)).status == Status::WRONG_TOPOLOGY,
                 tag + ": mesh-independent WRONG_TOPOLOGY");
  }
}

// =============================================================================================
// 5. the disk corpus

/// the disk `file` of the corpus as an intrinsic triangulation; inside a present corpus a mesh
/// that cannot be read or does not pass the input checks is a failure
static bool load_corpus_disk(const std::string& file, Itr& itr)
{
  const std::string path = ricci_flow_test::corpus_path("disk/" + file);
  RF::Polygon_soup soup;
  std::string detail;
  const Status rs = RF::IO::read_polygon_soup(path, soup, &detail);
  RF_CHECK_MSG(rs == Status::OK, "read " + path + ": " + std::string(RF::status_name(rs)) + ", " + detail);
  if(rs != Status::OK) return false;
  const RF::Input_report r = RF::make_intrinsic_triangulation(soup, itr);
  RF_CHECK_MSG(bool(r), path + ": " + r.message);
  return bool(r);
}

static void test_corpus()
{
  std::printf("5. corpus disks\n");
  const char* files[] = { "cgal_nefertiti.off", "cgal_mushroom.off", "bff_hemisphere.obj", "cgal_lion-head.off",
                          "bff_face.obj", "bff_face_loop1.off.gz" };
  std::printf("  %-22s %7s %5s %5s %10s %10s %10s %7s\n", "mesh", "faces", "iter", "fact", "error", "circle", "lcr", "seconds");
  for(const char* file : files) {
    Itr itr;
    if(!load_corpus_disk(file, itr)) continue;
    const Map_run m = run_map(itr, RF::make_riemann_map_target(itr));
    const std::string name = std::string("disk/") + file;
    const Map_stats s = check_riemann_map(name, itr, m, default_center(itr), default_anchor(itr), 1e-9);
    std::printf("  %-22s %7zu %5zu %5zu %10s %10s %10s %7.3f\n", file, itr.number_of_faces(), m.p.flow.iterations,
                m.p.flow.factorizations, sci(m.p.flow.max_curvature_error).c_str(), sci(s.circle).c_str(), sci(s.lcr).c_str(), m.seconds);
    RF_CHECK_MSG(m.p.flow.iterations <= 15, name + ": at most 15 Newton steps, took " + std::to_string(m.p.flow.iterations));
  }
}

/// on the symmetric double (flips may cross the boundary): every corpus disk
static void test_corpus_double()
{
  std::printf("5. corpus disks on the symmetric double\n  %-26s %7s %5s %7s %9s %6s %10s %10s %7s\n", "mesh", "faces", "iter", "flips",
              "restoring", "stuck", "error", "recomputed", "seconds");
  for(const char* file : { "bff_face.obj", "bff_face_loop1.off.gz", "bff_hemisphere.obj", "cgal_lion-head.off", "cgal_mannequin-devil.off",
                           "cgal_mushroom.off", "cgal_nefertiti.off", "igl_camelhead.off" }) {
    Itr itr;
    if(!load_corpus_disk(file, itr)) continue;
    const Map_run m = run_map(itr, RF::make_riemann_map_target(itr), true, true);
    const double res = check_flipped_riemann_map(std::string("disk/") + file + " (double)", m);
    std::printf("  %-26s %7zu %5zu %7zu %9zu %6zu %10s %10s %7.3f\n", file, itr.number_of_faces(), m.p.flow.iterations, m.p.flow.flips,
                m.p.restoring_flips, m.p.stuck_edges, sci(m.p.flow.max_curvature_error).c_str(), sci(res).c_str(), m.seconds);
  }
}

// =============================================================================================
// 6. the first-order boundary rule is an approximation, not the Riemann map

static void test_first_order_rule()
{
  std::printf("6. first-order boundary rule k_i = 2 pi (l_{i-1,i} + l_{i,i+1}) / 2L vs the Riemann map\n");
  std::vector<std::pair<std::string, RF::Polygon_soup> > meshes;
  {
    const Planar_disk d = make_irregular_disk(0.08, 7);
    std::vector<Cx> w(d.z.size());
    for(std::size_t i = 0; i < w.size(); ++i) w[i] = automorphism(d.z[i], Cx(0.6, 0));
    meshes.emplace_back("cap (test 1)", cap_soup(w, d.tris, 0.8));
    std::vector<Cx> fz(d.z.size());
    for(std::size_t i = 0; i < fz.size(); ++i) fz[i] = d.z[i] + d.z[i] * d.z[i] / 4.0;
    meshes.emplace_back("f(D) irregular", planar_soup(fz, d.tris));
  }
  RF::Polygon_soup nefertiti;
  std::string detail;
  if(RF::IO::read_polygon_soup(std::string(RICCI_FLOW_DATA_DIR) + "/nefertiti.off", nefertiti, &detail) == Status::OK)
    meshes.emplace_back("nefertiti", nefertiti);
  else RF_CHECK_MSG(false, "bundled nefertiti.off: " + detail);
  for(const auto& entry : meshes) {
    const Itr itr = soup_to_itr(entry.second);
    const std::vector<Index> loop = itr.boundary_loops().at(0);
    double L = 0;
    for(Index h : loop) L += itr.length(itr.edge(h));
    std::vector<double> k(itr.number_of_vertices(), 0.0);
    for(std::size_t i = 0; i < loop.size(); ++i) {
      const Index h = loop[i], g = loop[(i + loop.size() - 1) % loop.size()];
      k[itr.origin(h)] = 2 * PI * (itr.length(itr.edge(g)) + itr.length(itr.edge(h))) / (2 * L);
    }
    const Map_run a = run_map(itr, RF::make_curvature_target(itr, k));
    const Map_run r = run_map(itr, RF::make_riemann_map_target(itr));
    RF_CHECK_MSG(a.p.status == Status::OK && a.uv.size() == itr.number_of_vertices(), entry.first + ", first-order rule: " + a.p.message);
    RF_CHECK_MSG(r.p.status == Status::OK && r.uv.size() == itr.number_of_vertices(), entry.first + ", Riemann map: " + r.p.message);
    if(a.uv.empty() || r.uv.empty()) continue;
    const double sa = boundary_radius_spread(itr, a.uv), sr = boundary_radius_spread(itr, r.uv);
    const double ca = cyclic_residual(itr, a.p.lengths);
    std::printf("  %-16s boundary radius spread (max - min)/mean: first-order %s, Riemann map %s; first-order |k - cyclic rule| %s\n",
                entry.first.c_str(), sci(sa).c_str(), sci(sr).c_str(), sci(ca).c_str());
    RF_CHECK_MSG(sr <= 1e-10, entry.first + ": the Riemann map is concyclic, spread " + sci(sr));
    RF_CHECK_MSG(sa > 1e-6, entry.first + ": the first-order rule is not concyclic, spread " + sci(sa));
    RF_CHECK_MSG(ca > 1e-6, entry.first + ": the first-order rule misses the cyclic rule by " + sci(ca));
  }
}

// =============================================================================================
// 7. elongated disks: the warm start from the map with equal boundary curvature

/// a zigzag strip without interior vertices: 42 boundary vertices, 20 quads of 0.05 x `height`
/// (the odd vertices on the top side; `robustness/synthetic_sliver_strip` has height 1e-7)
static RF::Polygon_soup zigzag_strip(double height)
{
  RF::Polygon_soup z;
  for(int i = 0; i < 42; ++i) z.points.push_back({{ 0.025 * i, i % 2 ? height : 0.0, 0.0 }});
  for(std::size_t i = 0; i < 40; ++i)
    z.polygons.push_back(i % 2 == 0 ? std::vector<std::size_t>{ i, i + 2, i + 1 } : std::vector<std::size_t>{ i, i + 1, i + 2 });
  return z;
}

static void test_warm_start()
{
  std::printf("7. elongated disks: Newton from u = 0 fails, the warm start converges\n");
  const RF::Polygon_soup zigzag = zigzag_strip(0.3), thin = zigzag_strip(0.1);
  // a rectangle 8 x 4 of rows of points (odd rows offset by half a step), 54 vertices
  RF::Polygon_soup rect;
  const int cols = 8, rows = 6;
  for(int r = 0; r < rows; ++r)
    for(int c = 0; c <= cols; ++c) rect.points.push_back({{ c + (r % 2 ? 0.5 : 0.0) - (r % 2 && c == cols ? 0.5 : 0.0), 0.8 * r, 0.0 }});
  auto id = [cols](int r, int c) { return std::size_t(r * (cols + 1) + c); };
  for(int r = 0; r + 1 < rows; ++r)
    for(int c = 0; c < cols; ++c) {
      if(r % 2 == 0) { rect.polygons.push_back({ id(r, c), id(r, c + 1), id(r + 1, c) }); rect.polygons.push_back({ id(r, c + 1), id(r + 1, c + 1), id(r + 1, c) }); }
      else { rect.polygons.push_back({ id(r, c), id(r + 1, c + 1), id(r + 1, c) }); rect.polygons.push_back({ id(r, c), id(r, c + 1), id(r + 1, c + 1) }); }
    }
  struct Case { const char* name; const RF::Polygon_soup* soup; bool boundary_flips; };
  // (the equal-curvature restart alone, the first round, failed on the 0.1 strip and on the
  // rectangle with interior flips: its Newton diverged from there)
  const Case cases[] = { { "zigzag strip 0.3, interior flips", &zigzag, false }, { "zigzag strip 0.3, flips across the boundary", &zigzag, true },
                         { "zigzag strip 0.1, interior flips", &thin, false }, { "zigzag strip 0.1, flips across the boundary", &thin, true },
                         { "rectangle 8 x 4, interior flips", &rect, false }, { "rectangle 8 x 4, flips across the boundary", &rect, true } };
  for(const Case& c : cases) {
    const Itr itr = soup_to_itr(*c.soup);
    const Map_run m = run_map(itr, RF::make_riemann_map_target(itr), true, c.boundary_flips);
    std::printf("  %-44s %s: warm start %d (%zu rounds, %zu steps before), %zu Newton steps, error %s\n", c.name, RF::status_name(m.p.status),
                int(m.p.flow.warm_start), m.p.flow.warm_start_rounds, m.p.flow.warm_start_iterations, m.p.flow.iterations,
                sci(m.p.flow.max_curvature_error).c_str());
    RF_CHECK_MSG(m.p.flow.warm_start && m.p.flow.warm_start_iterations > 0 && m.p.flow.warm_start_rounds >= 1,
                 std::string(c.name) + ": Newton from u = 0 failed, the warm start ran");
    check_flipped_riemann_map(c.name, m);
  }
  // the visitor can stop the warm start: the run ends INTERRUPTED (not with the first failure)
  {
    const Itr itr = soup_to_itr(rect);
    RF::Flow_settings settings;
    settings.edge_flips = true;
    std::size_t previous = 0;
    bool stopped = false;
    RF::Flow_callbacks cb;
    cb.on_iteration = [&](const RF::Flow_state& st) { // a new run starts: the first round
      if(st.iteration < previous) stopped = true;
      previous = st.iteration;
      return !stopped;
    };
    const RF::Parameterization_result p = RF::ricci_flow_parameterization(itr, RF::make_riemann_map_target(itr), settings, cb);
    std::printf("  rectangle 8 x 4, stopped in the warm start: %s (%s...)\n", RF::status_name(p.status), p.message.substr(0, 70).c_str());
    RF_CHECK_MSG(stopped && p.status == Status::INTERRUPTED && p.flow.warm_start, "the visitor stops the warm start: " + p.message);
  }
}

// =============================================================================================
// 8. The limit: a Riemann map that double precision cannot hold. On a disk whose vertices all lie
// on the boundary, the discrete Riemann map (fixed triangulation, or interior flips from an input
// whose interior edges are Delaunay) is an ideal polygon: each interior edge ij, with opposite
// vertices k and l, keeps its length cross-ratio l_ik l_jl / (l_il l_jk) (vertex scaling does not
// change it), and for points on a circle that is the modulus of their complex cross-ratio. So the
// map's boundary points are found, up to a Moebius map, by developing the faces on the real line,
// without any flow. For two faces F and G, and sides ab of F and cd of G, |a - b| |c - d| =
// cr |a - c| |b - d| <= 4 cr on the unit circle, whatever the normalisation: one of F and G has
// all its sides below 2 sqrt(max cr). Such a face is a triangle inscribed in the unit circle with
// sides s <= S, its height below S^2 / 2: once S^2 / 2 is far below the rounding of a coordinate
// (1.1e-16 at |x| ~ 1), no layout in double precision can give it its orientation, and the flow
// cannot give its angles either (its triangle inequality has a margin of order S^2). The flow
// must then fail with a clear status, fast. Independent of the library: 100-digit arithmetic.

typedef boost::multiprecision::cpp_bin_float_100 Big;

struct Crowding
{
  bool all_on_boundary = false;   ///< no interior vertex
  bool interior_delaunay = true;  ///< every interior edge is Delaunay (the flips keep the class)
  bool boundary_order = false;    ///< the developed points lie on the line in the order of the boundary loop (an ideal polygon)
  std::vector<Big> x;             ///< the developed points, per vertex (a Moebius image of the map's boundary points)
  double bound = std::numeric_limits<double>::infinity(); ///< some face has all sides <= bound on the unit circle
};

static Crowding riemann_map_crowding(const RF::Polygon_soup& soup)
{
  Crowding c;
  const std::size_t n = soup.points.size(), nf = soup.polygons.size();
  std::vector<std::array<Big, 3> > P(n);
  for(std::size_t v = 0; v < n; ++v)
    for(int k = 0; k < 3; ++k) P[v][k] = Big(soup.points[v][k]);
  auto len = [&P](std::size_t a, std::size_t b) {
    Big s = 0;
    for(int k = 0; k < 3; ++k) { const Big d = P[a][k] - P[b][k]; s += d * d; }
    return Big(sqrt(s));
  };
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t> > faces_of;
  for(std::size_t f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = soup.polygons[f][k], b = soup.polygons[f][(k + 1) % 3];
      faces_of[std::make_pair((std::min)(a, b), (std::max)(a, b))].push_back(f);
    }
  std::vector<char> boundary(n, 0);
  for(const auto& e : faces_of)
    if(e.second.size() == 1) boundary[e.first.first] = boundary[e.first.second] = 1;
  c.all_on_boundary = std::all_of(boundary.begin(), boundary.end(), [](char b) { return b != 0; });
  if(!c.all_on_boundary) return c;
  auto third = [&soup](std::size_t f, std::size_t a, std::size_t b) {
    for(std::size_t v : soup.polygons[f]) if(v != a && v != b) return v;
    return std::size_t(-1);
  };
  // develop on the real line: the first face at 0, 1, -1, then across interior edges (the dual
  // graph of a disk without interior vertices is a tree: each face brings one new vertex)
  std::vector<Big> x(n, Big(0));
  std::vector<char> placed(n, 0), done(nf, 0);
  const std::vector<std::size_t>& f0 = soup.polygons[0];
  x[f0[0]] = 0; x[f0[1]] = 1; x[f0[2]] = -1;
  placed[f0[0]] = placed[f0[1]] = placed[f0[2]] = 1;
  std::deque<std::size_t> queue(1, 0);
  done[0] = 1;
  while(!queue.empty()) {
    const std::size_t f = queue.front();
    queue.pop_front();
    for(int k = 0; k < 3; ++k) {
      const std::size_t i = soup.polygons[f][k], j = soup.polygons[f][(k + 1) % 3];
      const std::vector<std::size_t>& fs = faces_of[std::make_pair((std::min)(i, j), (std::max)(i, j))];
      if(fs.size() != 2) continue;
      const std::size_t g = fs[0] == f ? fs[1] : fs[0];
      const std::size_t a = third(f, i, j), b = third(g, i, j);
      // the Delaunay test in lambda-length form: 2 cos(alpha) + 2 cos(beta) >= 0
      const Big lij = len(i, j), lia = len(i, a), lja = len(j, a), lib = len(i, b), ljb = len(j, b);
      if((lia * lia + lja * lja - lij * lij) / (lia * lja) + (lib * lib + ljb * ljb - lij * lij) / (lib * ljb) < 0) c.interior_delaunay = false;
      if(done[g]) continue;
      done[g] = 1;
      queue.push_back(g);
      if(placed[b]) continue;
      // (x_i - x_a)(x_j - x_b) / ((x_i - x_b)(x_j - x_a)) = -lcr: a and b lie on either side of ij
      const Big r = -(lia * ljb) / (lib * lja), A = x[i] - x[a], B = x[j] - x[a];
      x[b] = (r * B * x[i] - A * x[j]) / (r * B - A);
      placed[b] = 1;
    }
  }
  // an ideal polygon: its points along the real line follow the boundary loop (consecutive
  // points, the first and last included, are the ends of a boundary edge)
  std::vector<std::size_t> order(n);
  for(std::size_t v = 0; v < n; ++v) order[v] = v;
  std::sort(order.begin(), order.end(), [&x](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  c.boundary_order = std::all_of(placed.begin(), placed.end(), [](char p) { return p != 0; });
  for(std::size_t k = 0; c.boundary_order && k < n; ++k) {
    const std::size_t a = order[k], b = order[(k + 1) % n];
    const auto it = faces_of.find(std::make_pair((std::min)(a, b), (std::max)(a, b)));
    c.boundary_order = it != faces_of.end() && it->second.size() == 1;
  }
  Big best = -1;
  for(std::size_t f = 0; f < nf; ++f)
    for(std::size_t g = f + 1; g < nf; ++g) {
      const std::vector<std::size_t>& F = soup.polygons[f];
      const std::vector<std::size_t>& G = soup.polygons[g];
      bool disjoint = true;
      for(std::size_t v : F) disjoint = disjoint && std::find(G.begin(), G.end(), v) == G.end();
      if(!disjoint) continue;
      Big worst = 0; // max over the side pairs of the cross-ratio modulus
      for(int s = 0; s < 3; ++s)
        for(int t = 0; t < 3; ++t) {
          const std::size_t a = F[s], b = F[(s + 1) % 3], cc = G[t], d = G[(t + 1) % 3];
          const Big cr = abs(x[a] - x[b]) * abs(x[cc] - x[d]) / (abs(x[a] - x[cc]) * abs(x[b] - x[d]));
          worst = (std::max)(worst, cr);
        }
      if(best < 0 || worst < best) best = worst;
    }
  if(best >= 0) c.bound = static_cast<double>(Big(2 * sqrt(best)));
  c.x.swap(x);
  return c;
}

/// the class that flips across the boundary give the Riemann map is that of the Delaunay
/// triangulation of the double's metric (Euclidean flips): the input's own class if the double is
/// Delaunay already, none that an intrinsic triangulation holds if a flip is refused (a non-Delaunay
/// edge has a convex quad, so the refusal is an end point of degree 2: the Delaunay triangulation
/// needs a self-folded triangle), another class otherwise
enum class Double_class { SAME, SELF_FOLDED, OTHER };

static Double_class double_class(const Itr& itr)
{
  RF::internal::Symmetric_double sd;
  if(RF::internal::make_symmetric_double(itr, sd) != Status::OK) return Double_class::OTHER;
  Itr D = sd.D;
  std::vector<double> l(D.number_of_edges());
  for(Index e = 0; e < Index(l.size()); ++e) l[e] = D.length(e);
  const RF::Flip_result r = RF::flip_to_delaunay(D, l, 0, RF::Flip_rule::EUCLIDEAN);
  if(r.status != Status::OK) return Double_class::SELF_FOLDED;
  return r.flips == 0 ? Double_class::SAME : Double_class::OTHER;
}

/// one strip of section 8: the crowding bound of its Riemann map (100 digits, against the manual's
/// figure `manual_bound`, RFWarmStart), and the flow in three modes. Where the bound says the map
/// can be held (above 1e-7) every mode must converge to the developed ideal polygon (the warm
/// start of section 7 brings these strips in); where it cannot, the mode is an expected
/// limitation with its status. With flips across the boundary the class is the input's where the
/// double is Delaunay; where the double's Delaunay triangulation needs self-folded triangles at
/// mirror vertices (obtuse apices), the symmetric double cannot make it, and that mode, and a
/// convex problem on the double (equal boundary curvatures), are expected limitations too
/// (RFLimits, "Self-folded triangles on the symmetric double"; that class crowds to 3.8e-200:
/// scripts/analysis/zigzag_strip_crowding.py).
/// `expected`: the status of each mode (fixed triangulation, interior flips, flips across the
/// boundary) where the map cannot be held, and of equal curvature on the double (SELF_FOLDED class)
static void limit_case(const std::string& name, const RF::Polygon_soup& soup, const std::string& manual_bound,
                       const std::array<Status, 4>& expected)
{
  const Crowding c = riemann_map_crowding(soup);
  RF_CHECK_MSG(c.all_on_boundary && c.interior_delaunay, name + ": every vertex on the boundary, interior edges Delaunay");
  RF_CHECK_MSG(c.boundary_order, name + ": the development is an ideal polygon (its points in the boundary's order)");
  const bool representable = !(c.bound < 1e-7); // S^2 / 2 below 5e-15: within 50 ulps of a coordinate
  std::printf("  %-30s some face has all sides <= %s on the unit circle, in every normalisation%s\n", name.c_str(), sci(c.bound).c_str(),
              representable ? "" : ": cannot be held");
  char rounded[16];
  std::snprintf(rounded, sizeof rounded, "%.1e", c.bound);
  RF_CHECK_MSG(manual_bound == rounded, name + ": the bound is the manual's " + manual_bound + " (two digits), got " + rounded);
  const Itr itr = soup_to_itr(soup);
  // the class of flips across the boundary: the input's own where the double is Delaunay
  const Double_class dc = double_class(itr);
  const bool boundary_representable = dc == Double_class::SAME && representable;
  RF_CHECK_MSG(dc != Double_class::OTHER, name + ": the double is Delaunay or needs self-folded triangles (no other class is developed)");
  std::printf("  %-30s with flips across the boundary: %s\n", "",
              dc == Double_class::SAME ? "the same class (the double is Delaunay)"
              : dc == Double_class::SELF_FOLDED ? "the double's Delaunay triangulation needs self-folded triangles "
                                                  "(developed by scripts/analysis/zigzag_strip_crowding.py: it crowds further)"
                                                : "another class (not developed)");
  struct Mode { const char* name; bool flips, boundary_flips; };
  const Mode modes[] = { { "fixed triangulation", false, false }, { "interior flips", true, false }, { "flips across the boundary", true, true } };
  for(int k = 0; k < 3; ++k) {
    const Mode& mode = modes[k];
    RF::Flow_settings settings;
    settings.edge_flips = mode.flips;
    settings.symmetric_double = mode.boundary_flips;
    settings.maximum_running_time = 10;
    const RF::Parameterization_result p = RF::ricci_flow_parameterization(itr, RF::make_riemann_map_target(itr), settings);
    const bool finite = std::all_of(p.u.begin(), p.u.end(), [](double v) { return std::isfinite(v); });
    std::printf("    %-26s %s%s\n", mode.name, RF::status_name(p.status), p.status == Status::OK ? "" : (": " + p.message.substr(0, 90) + "...").c_str());
    RF_CHECK_MSG(finite, name + ", " + mode.name + ": finite conformal factors");
    const bool held = mode.boundary_flips ? boundary_representable : representable;
    if(held) {
      RF_CHECK_MSG(p.status == Status::OK && p.layout.per_vertex, name + ", " + mode.name + ": converges (the warm start), " + p.message);
      if(p.status != Status::OK || !p.layout.per_vertex || mode.boundary_flips) continue;
      // the flow's map and the development agree: the cross-ratios of boundary points
      // (0, a, a + 1, b) in the layout are those on the line
      std::vector<Cx> z(itr.number_of_vertices());
      for(Index h = 0; h < Index(p.triangulation.number_of_halfedges()); ++h)
        z[p.triangulation.origin(h)] = Cx(p.corner_uv[h][0], p.corner_uv[h][1]);
      const std::size_t n = z.size();
      double worst = 0;
      for(std::size_t a = 1; a + 2 < n; ++a)
        for(std::size_t b = a + 2; b < n; ++b) {
          const double layout = std::abs((z[0] - z[a]) * (z[a + 1] - z[b]) / ((z[0] - z[a + 1]) * (z[a] - z[b])));
          const Big& X0 = c.x[0]; const Big& Xa = c.x[a]; const Big& Xa1 = c.x[a + 1]; const Big& Xb = c.x[b];
          const double line = static_cast<double>(Big(abs((X0 - Xa) * (Xa1 - Xb) / ((X0 - Xa1) * (Xa - Xb)))));
          worst = (std::max)(worst, std::abs(layout - line) / line);
        }
      std::printf("    %-26s cross-ratios of the layout vs the development: max rel. difference %s\n", "", sci(worst).c_str());
      RF_CHECK_MSG(worst <= 1e-9, name + ", " + mode.name + ": the flow's map is the developed ideal polygon, " + sci(worst));
      continue;
    }
    // the map cannot be held: a clear failure, never a layout claimed injective
    const std::string reason = mode.boundary_flips && dc == Double_class::SELF_FOLDED
        ? "the double's Delaunay triangulation needs self-folded triangles at mirror vertices, which the symmetric double does not "
          "make (its class crowds to 3.8e-200, zigzag_strip_crowding.py)"
        : "its Riemann map puts a whole face within " + sci(c.bound) + " of the unit circle in every normalisation: no layout in "
          "double precision orients it";
    RF_EXPECT_LIMITATION(name + ", " + mode.name, reason, RF::status_name(expected[std::size_t(k)]), RF::status_name(p.status));
    RF_CHECK_MSG(!p.message.empty() && !p.layout.injective, name + ", " + mode.name + ": a message, and no injective layout claimed");
    if(mode.flips && !mode.boundary_flips)
      RF_CHECK_MSG(p.message.find("crowded") != std::string::npos, name + ", " + mode.name + ": the message names the crowding");
    if(mode.boundary_flips && dc == Double_class::SELF_FOLDED) {
      RF_CHECK_MSG(p.message.find("self-folded") != std::string::npos,
                   name + ", flips across the boundary: the message names the self-folded triangle: " + p.message);
      // a convex problem there too (equal boundary curvature on the double): the manual's limit
      // (RFLimits): it converges at h = 1e-3, and fails from h = 1e-4 on, with the edge that needs
      // the loop kept and an indefinite Newton matrix
      std::vector<double> kk(itr.number_of_vertices(), 2 * PI / double(itr.number_of_vertices()));
      const RF::Parameterization_result q = RF::ricci_flow_parameterization(itr, RF::make_curvature_target(itr, kk), settings);
      std::printf("    %-26s %s%s\n", "equal curvature, double", RF::status_name(q.status), q.status == Status::OK ? "" : (": " + q.message.substr(0, 90) + "...").c_str());
      RF_EXPECT_LIMITATION(name + ", equal boundary curvature on the double",
                           "the symmetric double keeps the edge whose flip would make a self-folded triangle at a mirror vertex: "
                           "the class is not the Delaunay one and the Newton matrix is not positive definite",
                           RF::status_name(expected[3]), RF::status_name(q.status));
      RF_CHECK_MSG(q.message.find("self-folded") != std::string::npos, name + ", equal boundary curvature on the double: the message "
                   "names the self-folded triangle: " + q.message);
    }
  }
}

static void test_limit_of_double_precision()
{
  std::printf("8. the limit: Riemann maps that double precision cannot hold (the zigzag strips)\n");
  // heights 0.3 and 0.1 converge (section 7); 0.03 and 1e-7 (robustness/synthetic_sliver_strip
  // rebuilt; the file itself is the corpus section) cannot be held. The bounds are the manual's
  // (RFWarmStart, the table of the zigzag strips)
  const Status TIV = Status::TRIANGLE_INEQUALITY_VIOLATED, OK = Status::OK, SF = Status::SOLVER_FAILED;
  limit_case("zigzag strip " + sci(0.3), zigzag_strip(0.3), "1.7e-01", {{ OK, OK, OK, OK }});
  limit_case("zigzag strip " + sci(0.1), zigzag_strip(0.1), "4.5e-04", {{ OK, OK, OK, OK }});
  limit_case("zigzag strip " + sci(0.03), zigzag_strip(0.03), "5.3e-10", {{ TIV, TIV, TIV, OK }});
  limit_case("zigzag strip " + sci(1e-7), zigzag_strip(1e-7), "1.6e-14", {{ TIV, TIV, SF, SF }});
}

/// robustness/synthetic_sliver_strip.off of the corpus (the strip of height 1e-7)
static void test_limit_of_double_precision_corpus()
{
  std::printf("8. the limit: robustness/synthetic_sliver_strip.off\n");
  RF::Polygon_soup s;
  std::string detail;
  const std::string sliver = ricci_flow_test::corpus_path("robustness/synthetic_sliver_strip.off");
  const Status rs = RF::IO::read_polygon_soup(sliver, s, &detail);
  RF_CHECK_MSG(rs == Status::OK, "read " + sliver + ": " + detail);
  if(rs != Status::OK) return;
  limit_case("synthetic_sliver_strip.off", s, "1.6e-14",
             {{ Status::TRIANGLE_INEQUALITY_VIOLATED, Status::TRIANGLE_INEQUALITY_VIOLATED, Status::SOLVER_FAILED, Status::SOLVER_FAILED }});
}

// 9. Past the limit: the same maps in binary128 (Flow_settings::precision = Precision::QUAD). The
// flow, the layout and the checks run in binary128 and the layout comes as pairs of doubles
// (corner_uv + corner_uv_low, 106 bits). Checked independently of the library, in 100-digit
// arithmetic on the delivered pairs (exact for sums of two doubles and their 2x2 determinants):
// every face positively oriented, every vertex on the unit circle, and the layout's cross-ratios
// equal to those of the development on the real line (section 8). The rounded doubles alone fold
// (a mutation check of the pairs), and where double precision holds the map, binary128 gives
// the double flow's map.

/// 100-digit position of corner h of a binary128 result
static std::array<Big, 2> delivered(const RF::Parameterization_result& p, Index h)
{
  return {{Big(p.corner_uv[h][0]) + Big(p.corner_uv_low[h][0]), Big(p.corner_uv[h][1]) + Big(p.corner_uv_low[h][1])}};
}

#if defined(__SANITIZE_ADDRESS__)
// binary128 in software under the sanitizers is slow: the sliver strip's height, fixed triangulation
static const bool sanitized = true;
#else
static const bool sanitized = false;
#endif

/// one strip of section 9 (`named`: its name and soup)
static void binary128_case(const std::pair<std::string, RF::Polygon_soup>& named)
{
  {
    const Crowding c = riemann_map_crowding(named.second);
    const bool representable = !(c.bound < 1e-7);
    const Itr itr = soup_to_itr(named.second);
    const RF::Flow_target target = RF::make_riemann_map_target(itr);
    for(int flips = 0; flips < (sanitized ? 1 : 2); ++flips) {
      RF::Flow_settings settings;
      settings.edge_flips = flips != 0;
      settings.maximum_running_time = sanitized ? 600 : 10;
      settings.precision = RF::Precision::QUAD;
      const RF::Parameterization_result p = RF::ricci_flow_parameterization(itr, target, settings);
      const std::string what = named.first + (flips ? ", interior flips" : ", fixed triangulation") + ", binary128";
      RF_CHECK_MSG(p.status == Status::OK, what + ": " + p.message);
      if(p.status != Status::OK) continue;
      RF_CHECK_MSG(p.flow.max_curvature_error <= 1e-10, what + ": max |k - psi| " + sci(p.flow.max_curvature_error));
      RF_CHECK_MSG(p.layout.injective && p.corner_uv_low.size() == p.corner_uv.size(), what + ": the library's exact checks");
      const Itr& T = p.triangulation;
      // the independent checks, on the delivered pairs
      std::size_t folded = 0, folded_rounded = 0;
      Big min_height = -1;
      for(Index f = 0; f < Index(T.number_of_faces()); ++f) {
        std::array<Big, 2> q[3];
        for(int k = 0; k < 3; ++k) q[k] = delivered(p, 3 * f + Index(k));
        const Big det = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]);
        if(!(det > 0)) ++folded;
        Big longest = 0;
        for(int k = 0; k < 3; ++k) {
          const Big dx = q[(k + 1) % 3][0] - q[k][0], dy = q[(k + 1) % 3][1] - q[k][1];
          longest = (std::max)(longest, Big(sqrt(dx * dx + dy * dy)));
        }
        const Big height = det / longest;
        if(min_height < 0 || height < min_height) min_height = height;
        const auto& a = p.corner_uv[3 * f]; const auto& b = p.corner_uv[3 * f + 1]; const auto& cc = p.corner_uv[3 * f + 2];
        if(CGAL::orientation(Point_2(a[0], a[1]), Point_2(b[0], b[1]), Point_2(cc[0], cc[1])) != CGAL::LEFT_TURN) ++folded_rounded;
      }
      Big off_circle = 0;
      std::vector<std::array<Big, 2> > z(itr.number_of_vertices());
      for(Index h = 0; h < Index(T.number_of_halfedges()); ++h) {
        z[T.origin(h)] = delivered(p, h);
        off_circle = (std::max)(off_circle, Big(abs(Big(sqrt(z[T.origin(h)][0] * z[T.origin(h)][0] + z[T.origin(h)][1] * z[T.origin(h)][1])) - 1)));
      }
      auto dist = [&z](std::size_t a, std::size_t b) {
        const Big dx = z[a][0] - z[b][0], dy = z[a][1] - z[b][1];
        return Big(sqrt(dx * dx + dy * dy));
      };
      const std::size_t n = z.size();
      Big worst = 0;
      for(std::size_t a = 1; a + 2 < n; ++a)
        for(std::size_t b = a + 2; b < n; ++b) {
          const Big layout = dist(0, a) * dist(a + 1, b) / (dist(0, a + 1) * dist(a, b));
          const Big line = abs((c.x[0] - c.x[a]) * (c.x[a + 1] - c.x[b]) / ((c.x[0] - c.x[a + 1]) * (c.x[a] - c.x[b])));
          worst = (std::max)(worst, Big(abs(layout - line) / line));
        }
      std::printf("  %-50s %s, %zu Newton steps (warm start: %zu rounds, %zu steps), %zu flips, max |k - psi| %s, %.2f s\n"
                  "  %-50s min face height %s, off the circle %s, cross-ratios vs the development %s; rounded to doubles: %zu folded faces\n",
                  what.c_str(), RF::status_name(p.status), p.flow.iterations, p.flow.warm_start_rounds, p.flow.warm_start_iterations,
                  p.flow.flips, sci(p.flow.max_curvature_error).c_str(), p.flow.seconds, "",
                  sci(static_cast<double>(min_height)).c_str(), sci(static_cast<double>(off_circle)).c_str(),
                  sci(static_cast<double>(worst)).c_str(), folded_rounded);
      RF_CHECK_MSG(folded == 0 && min_height > 0, what + ": every face positively oriented (100 digits, delivered pairs)");
      // on the circle up to the flow's accuracy 1e-10 (the boundary is concyclic when k = psi;
      // measured 5.5e-12 at most): the manual's figure (RFPrecision)
      RF_CHECK_MSG(off_circle <= Big(1e-10), what + ": every vertex on the unit circle, " + sci(static_cast<double>(off_circle)));
      // vertex scaling keeps the cross-ratios whatever the accuracy: the manual's 6e-16 (RFPrecision),
      // twice the measured 3.0e-16 rounded up
      RF_CHECK_MSG(worst <= Big(6e-16), what + ": the map is the developed ideal polygon, " + sci(static_cast<double>(worst)));
      RF_CHECK_MSG(p.flow.iterations <= 20, what + ": Newton in at most 20 steps");
      RF_CHECK_MSG(sanitized || p.flow.seconds < 10, what + ": within 10 s");
      if(!representable) {
        // the map needs the second double: rounded to the first, faces fold
        RF_CHECK_MSG(folded_rounded > 0, what + ": the rounded doubles alone fold (the pairs are needed)");
        RF_CHECK_MSG(min_height < Big(1e-17), what + ": a face is thinner than double precision resolves");
      } else {
        // binary128 gives the double flow's map
        RF::Flow_settings ds = settings;
        ds.precision = RF::Precision::DOUBLE;
        const RF::Parameterization_result d = RF::ricci_flow_parameterization(itr, target, ds);
        RF_CHECK_MSG(d.status == Status::OK, what + ", in double: " + d.message);
        // up to a disk automorphism (the two runs pin other vertices, and without an interior
        // vertex the normalisation is a similarity): the cross-ratios of the two layouts
        std::vector<Cx> w(itr.number_of_vertices());
        for(Index h = 0; d.status == Status::OK && h < Index(d.triangulation.number_of_halfedges()); ++h)
          w[d.triangulation.origin(h)] = Cx(d.corner_uv[h][0], d.corner_uv[h][1]);
        double dcr = 0;
        for(std::size_t a = 1; d.status == Status::OK && a + 2 < n; ++a)
          for(std::size_t b = a + 2; b < n; ++b) {
            const double in_double = std::abs((w[0] - w[a]) * (w[a + 1] - w[b]) / ((w[0] - w[a + 1]) * (w[a] - w[b])));
            const double in_quad = static_cast<double>(Big(dist(0, a) * dist(a + 1, b) / (dist(0, a + 1) * dist(a, b))));
            dcr = (std::max)(dcr, std::abs(in_double - in_quad) / in_quad);
          }
        std::printf("  %-50s the double flow's map: cross-ratios within %s\n", "", sci(dcr).c_str());
        RF_CHECK_MSG(d.status == Status::OK && d.layout.per_vertex && p.layout.per_vertex && dcr < 1e-8,
                     what + ": the same map as in double, " + sci(dcr));
      }
    }
  }
}

static void test_binary128()
{
  std::printf("9. past the limit: the same Riemann maps in binary128 (Precision::QUAD)\n");
  const std::vector<double> heights = sanitized ? std::vector<double>{ 1e-7 } : std::vector<double>{ 0.1, 0.03, 1e-7 };
  for(double h : heights) binary128_case(std::make_pair("zigzag strip " + sci(h), zigzag_strip(h)));
  // what binary128 refuses, with a clear status
  const Itr itr = soup_to_itr(zigzag_strip(0.3));
  struct Refusal { const char* name; RF::Flow_settings s; };
  std::vector<Refusal> refusals(5);
  refusals[0].name = "the gradient flow"; refusals[0].s.flow_method = RF::Flow_method::GRADIENT_FLOW;
  refusals[1].name = "a circle packing"; refusals[1].s.conformal_scheme = RF::Conformal_scheme::INVERSIVE_DISTANCE;
  refusals[2].name = "the symmetric double"; refusals[2].s.edge_flips = refusals[2].s.symmetric_double = true;
  refusals[3].name = "the mollification"; refusals[3].s.mollification = 1e-3;
  refusals[4].name = "an unknown precision";
  for(Refusal& r : refusals) {
    r.s.precision = r.name == std::string("an unknown precision") ? RF::Precision(7) : RF::Precision::QUAD;
    const RF::Parameterization_result p = RF::ricci_flow_parameterization(itr, RF::make_riemann_map_target(itr), r.s);
    RF_CHECK_MSG(p.status == Status::INVALID_PARAMETER && p.message.find(r.s.precision == RF::Precision::QUAD ? "Precision::QUAD" : "precision") != std::string::npos,
                 std::string("binary128 refuses ") + r.name + ": " + p.message);
  }
}

/// robustness/synthetic_sliver_strip.off of the corpus in binary128
static void test_binary128_corpus()
{
  std::printf("9. past the limit: robustness/synthetic_sliver_strip.off in binary128\n");
  RF::Polygon_soup s;
  std::string detail;
  const std::string sliver = ricci_flow_test::corpus_path("robustness/synthetic_sliver_strip.off");
  const Status rs = RF::IO::read_polygon_soup(sliver, s, &detail);
  RF_CHECK_MSG(rs == Status::OK, "read " + sliver + ": " + detail);
  if(rs == Status::OK) binary128_case(std::make_pair(std::string("synthetic_sliver_strip.off"), s));
}

// =============================================================================================

int main(int argc, char** argv)
{
  using ricci_flow_test::Needs;
  return ricci_flow_test::run_sections(argc, argv, {
    { "exactness", test_exactness, Needs::NOTHING },
    { "exactness with needles", test_exactness_with_needles, Needs::NOTHING },
    { "exactness across the boundary", test_exactness_across_the_boundary, Needs::NOTHING },
    { "identity", test_identity, Needs::NOTHING },
    { "convergence", test_convergence, Needs::NOTHING },
    { "mesh level", test_mesh_level, Needs::NOTHING },
    { "first-order rule", test_first_order_rule, Needs::NOTHING },
    { "warm start", test_warm_start, Needs::NOTHING },
    { "limit of double precision", test_limit_of_double_precision, Needs::NOTHING },
    { "binary128", test_binary128, Needs::NOTHING },
    { "corpus disks", test_corpus, Needs::CORPUS },
    { "corpus disks on the double", test_corpus_double, Needs::CORPUS },
    { "limit of double precision: the sliver strip file", test_limit_of_double_precision_corpus, Needs::CORPUS },
    { "binary128: the sliver strip file", test_binary128_corpus, Needs::CORPUS },
  });
}
