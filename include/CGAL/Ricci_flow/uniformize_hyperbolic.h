// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_UNIFORMIZE_HYPERBOLIC_H
#define CGAL_RICCI_FLOW_UNIFORMIZE_HYPERBOLIC_H

/// \file uniformize_hyperbolic.h
/// Discrete uniformization of a closed surface of genus g >= 2: the hyperbolic metric (curvature
/// -1) by the hyperbolic vertex-scaling flow, a fundamental domain in the Poincare disk cut along
/// a shortest homotopy basis, the side pairings as SU(1,1) matrices (the deck group's
/// generators), their translation lengths, and the relations at the cut's vertices.

#include <CGAL/Ricci_flow/compute_ricci_flow.h>
#include <CGAL/Ricci_flow/layout_poincare_disk.h>
#include <CGAL/Ricci_flow/surface_topology.h>
#include <CGAL/Ricci_flow/internal/geometry/disk_frames.h>
#include <CGAL/Ricci_flow/internal/layout/disk_layout_checks.h>
#include <CGAL/Ricci_flow/internal/layout/face_growing.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <new>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
An orientation-preserving isometry of the Poincare disk, z -> (a z + b) / (c z + d) with the
SU(1,1) matrix [[a, b], [c, d]], c = conj(b), d = conj(a), |a|^2 - |b|^2 = 1 (the matrix and its
negative act alike).
*/
struct Disk_isometry
{
  std::complex<double> a = 1.0, b = 0.0; ///< the first row; the second is (conj(b), conj(a))
  /// the translation length 2 arccosh(|tr|/2) = 2 arccosh(|Re a|) (0 for an elliptic element)
  double translation_length() const { return 2 * std::acosh((std::max)(1.0, std::abs(a.real()))); }
};

/*!
\ingroup PkgRicciFlowRef
A side pairing of the fundamental domain of `uniformize_hyperbolic()`: the deck transformation
that maps the copy of a cut edge on the side of its twin halfedge onto the copy on the side of
`halfedge`.
*/
struct Side_pairing
{
  Intrinsic_triangulation::Index halfedge = Intrinsic_triangulation::null(); ///< the cut halfedge (in the flow's final triangulation)
  Disk_isometry isometry;         ///< maps the twin's copy onto this halfedge's copy
};

/*!
\ingroup PkgRicciFlowRef
The hyperbolic structure of a closed surface of genus g >= 2 (`uniformize_hyperbolic()`).
*/
struct Hyperbolic_uniformization_result
{
  typedef Intrinsic_triangulation::Index Index;
  typedef std::complex<double> Complex;
  Status status = Status::OK;   ///< the first failing stage's status, or OK
  std::string message;          ///< its message
  int genus = 0;                ///< the genus
  Flow_result flow;             ///< the hyperbolic flow to curvature 0 at every vertex
  std::vector<double> u;        ///< conformal factors, per vertex
  Intrinsic_triangulation triangulation; ///< the flow's final triangulation
  std::vector<double> lengths;  ///< the hyperbolic metric, per edge of `triangulation`
  std::vector<Index> input_edge; ///< per edge of `triangulation`: the input edge it is, or null (flipped)
  double area = 0;              ///< the hyperbolic area of the metric (4 pi (g - 1) at the solution)
  Homotopy_basis basis;         ///< the greedy homotopy basis in the hyperbolic metric; `basis.cut` is the cut
  /// the fundamental domain's boundary as a word in the generator loops (`boundary_word()`: letter
  /// j + 1 for loop j forwards, -(j + 1) backwards; 4g letters)
  std::vector<int> word;
  Disk_layout_result layout;    ///< the layout of the cut surface in the Poincare disk (`corner_z` per corner of `triangulation`)
  /// per generator loop j: the side pairing across its generator edge `basis.generator[j]` (a
  /// hyperbolic element of the deck group; the 2g of them generate it)
  std::vector<Side_pairing> generators;
  std::vector<double> translation_lengths; ///< per generator: `isometry.translation_length()`
  /// the relations at the cut's vertices: for every vertex of the cut graph, the product M of the
  /// side pairings around its copies on the boundary of the domain, a rotation about the first
  /// copy p by the vertex's angle sum (2 pi: the identity); the largest distance from +-I (max
  /// entry) of T_p^-1 M T_p (T_p: 0 -> p), about half the angle-sum defect plus the translation
  /// part, independent of the depth of p in the disk
  double relation_error = 0;
  std::size_t relations = 0;    ///< the vertex cycles checked
  /// the largest relative difference of the hyperbolic lengths of the two copies of a cut edge
  double side_length_error = 0;
  /// per corner of the input triangulation: its position in the Poincare disk (the corners of one
  /// input face on one sheet)
  std::vector<Complex> input_corner_z;
  std::size_t input_faces_flipped = 0; ///< input faces not positively oriented as geodesic triangles with `input_corner_z` (exact)
  explicit operator bool() const { return status == Status::OK; } ///< `status == Status::OK`
};

namespace internal {

inline Disk_isometry isometry_of(const Disk_frame<double>& f) { Disk_isometry m; m.a = f.a; m.b = f.b; return m; }
inline Disk_frame<double> frame_of(const Disk_isometry& m) { Disk_frame<double> f; f.a = m.a; f.b = m.b; return f; }

/// the frame at `p` whose direction points along the geodesic to `q`
inline Disk_frame<double> frame_towards(const std::complex<double>& p, const std::complex<double>& q)
{
  const double s = std::sqrt(1 - squared_modulus(p));
  Disk_frame<double> t;
  t.a = 1 / s;
  t.b = p / s;                                  // 0 -> p
  const std::complex<double> w = apply_frame(frame_inverse(t), q);
  return renormalised(frame_product(t, rotation_frame(std::arg(w))));
}

/// the isometry that takes the copy of the edge of `h` on its twin's side onto its copy on the
/// side of `h` (positions per corner)
inline Disk_isometry side_pairing_isometry(const Intrinsic_triangulation& T, const std::vector<std::complex<double> >& z,
                                           Intrinsic_triangulation::Index h)
{
  typedef Intrinsic_triangulation Itr;
  const Itr::Index t = T.twin(h);
  const Disk_frame<double> on_h = frame_towards(z[h], z[Itr::next(h)]);
  const Disk_frame<double> on_t = frame_towards(z[Itr::next(t)], z[t]);
  return isometry_of(renormalised(frame_product(on_h, frame_inverse(on_t))));
}

/// the distance of the SU(1,1) matrix `m` from +-I (max entry)
inline double distance_from_identity(const Disk_isometry& m)
{
  const double plus = (std::max)(std::abs(m.a - 1.0), std::abs(m.b)), minus = (std::max)(std::abs(m.a + 1.0), std::abs(m.b));
  return (std::min)(plus, minus);
}

} // namespace internal

/*!
\ingroup PkgRicciFlowRef

uniformizes the closed surface `itr` of genus g >= 2: runs the hyperbolic vertex-scaling flow
(`compute_ricci_flow()` with `Flow_settings::geometry` = `Geometry::HYPERBOLIC`, the input
lengths read as hyperbolic lengths; flips as `settings.edge_flips` says, recommended) to curvature
0 at every vertex, that is the metric of curvature -1 of the conformal class, of area 4 pi (g - 1);
computes the greedy homotopy basis of the final triangulation in that metric through
`base_vertex`, lays out the surface cut along its cut graph in the Poincare disk
(`layout_poincare_disk()`: a fundamental domain, whose injectivity the exact checks decide), and
reads the side pairing across every cut edge as an SU(1,1) matrix from the frames of its two
copies. The pairings of the 2g generator edges are the generators (`Hyperbolic_uniformization_result`).
Checks that the result records: the relation at every vertex of the cut graph (the product of the
pairings around its copies is +-I: the angle sum there is 2 pi), and the two copies of every cut
edge of equal hyperbolic length.

Fails with `WRONG_TOPOLOGY` (not a closed surface of genus >= 2), `INVALID_PARAMETER` (a setting
the hyperbolic flow does not run), the flow's statuses, or the layout's (`LAYOUT_NOT_INJECTIVE`,
`LAYOUT_BOUNDARY_NOT_SIMPLE`; the result then holds the layout and the pairings).
*/
inline Hyperbolic_uniformization_result uniformize_hyperbolic(const Intrinsic_triangulation& itr,
                                                              const Flow_settings& settings_in = Flow_settings(),
                                                              const Flow_callbacks& callbacks = Flow_callbacks(),
                                                              Intrinsic_triangulation::Index base_vertex = 0)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef std::complex<double> Complex;
  Hyperbolic_uniformization_result r;
  auto fail = [&r](Status s, const std::string& message) { r.status = s; r.message = message; return r; };
  const Surface_topology top = surface_topology(itr);
  if(top.faces == 0) return fail(Status::EMPTY_MESH, status_message(Status::EMPTY_MESH));
  r.genus = int(top.genus);
  if(!top.closed() || top.genus < 2)
    return fail(Status::WRONG_TOPOLOGY, std::string(status_message(Status::WRONG_TOPOLOGY)) + " (the hyperbolic map needs a closed surface of genus >= 2; found genus " +
                                        std::to_string(top.genus) + " and " + std::to_string(top.boundary_loops) + " boundary loops)");
  if(base_vertex >= itr.number_of_vertices()) return fail(Status::INVALID_PARAMETER, std::string(status_message(Status::INVALID_PARAMETER)) + " (base vertex)");
  Flow_settings settings = settings_in;
  settings.geometry = Geometry::HYPERBOLIC;
  try {
    Flow_geometry g;
    r.flow = compute_ricci_flow(itr, make_curvature_target(itr, std::vector<double>(itr.number_of_vertices(), 0.0)), r.u, settings,
                                callbacks, nullptr, &g);
    if(!r.flow) return fail(r.flow.status, r.flow.message);
    r.triangulation = std::move(g.triangulation);
    r.lengths = std::move(g.lengths);
    r.input_edge = std::move(g.input_edge);
    const Itr& T = r.triangulation;
    for(Index f = 0; f < Index(T.number_of_faces()); ++f) {
      double l[3];
      for(int m = 0; m < 3; ++m) l[m] = r.lengths[T.edge(Itr::next(3 * f + Index(m)))];
      r.area += Hyperbolic_geometry::area(l);
    }
    const Status bs = compute_homotopy_basis(T, r.lengths, base_vertex, r.basis);
    if(bs != Status::OK || r.basis.generator.size() != std::size_t(2 * r.genus))
      return fail(Status::CONSISTENCY_CHECK_FAILED, std::string(status_message(Status::CONSISTENCY_CHECK_FAILED)) + " (homotopy basis)");
    r.word = boundary_word(T, r.basis);
    r.layout = layout_poincare_disk(T, r.lengths, r.basis.cut);
    if(r.layout.status != Status::OK && r.layout.status != Status::LAYOUT_NOT_INJECTIVE && r.layout.status != Status::LAYOUT_BOUNDARY_NOT_SIMPLE)
      return fail(r.layout.status, r.layout.message);
    const std::vector<Complex>& z = r.layout.corner_z;
    // the generators and their translation lengths
    for(Index h : r.basis.generator) {
      Side_pairing p;
      p.halfedge = h;
      p.isometry = internal::side_pairing_isometry(T, z, h);
      r.generators.push_back(p);
      r.translation_lengths.push_back(p.isometry.translation_length());
    }
    // the cut's boundary loop, its pairings, the equal lengths of the copies, and the vertex cycles
    std::vector<Index> loop;
    internal::cut_boundary_loop(T, r.basis.cut, loop);
    std::vector<std::size_t> position(T.number_of_halfedges(), std::size_t(-1));
    for(std::size_t i = 0; i < loop.size(); ++i) position[loop[i]] = i;
    std::vector<Disk_isometry> pairing(loop.size());
    for(std::size_t i = 0; i < loop.size(); ++i) {
      const Index h = loop[i], t = T.twin(h);
      pairing[i] = internal::side_pairing_isometry(T, z, h);
      const double lh = internal::disk_distance(z[h], z[Itr::next(h)]), lt = internal::disk_distance(z[t], z[Itr::next(t)]);
      r.side_length_error = (std::max)(r.side_length_error, std::abs(lh - lt) / r.lengths[T.edge(h)]);
    }
    // corner i of the domain is the start of loop[i]; crossing loop[i]'s seam backwards (the
    // inverse pairing) takes it to the start of the halfedge after the twin's copy, a copy of the
    // same vertex; the cycle closes at corner i, and the product is a rotation by the angle sum
    std::vector<char> visited(loop.size(), 0);
    for(std::size_t i0 = 0; i0 < loop.size(); ++i0) {
      if(visited[i0]) continue;
      internal::Disk_frame<double> product;
      std::size_t i = i0, steps = 0;
      do {
        visited[i] = 1;
        product = internal::renormalised(internal::frame_product(internal::frame_inverse(internal::frame_of(pairing[i])), product));
        const std::size_t j = position[T.twin(loop[i])];
        i = (j + 1) % loop.size();
      } while(i != i0 && ++steps <= loop.size());
      ++r.relations;
      // seen from the corner it fixes: T_p^-1 M T_p, a rotation about 0 by the angle-sum defect
      // (|b| its translation part), whatever the depth of the corner in the disk
      const std::complex<double> p = z[loop[i0]];
      internal::Disk_frame<double> tp;
      tp.a = 1 / std::sqrt(1 - internal::squared_modulus(p));
      tp.b = p * tp.a.real();
      const internal::Disk_frame<double> seen = internal::frame_product(internal::frame_inverse(tp), internal::frame_product(product, tp));
      r.relation_error = (std::max)(r.relation_error, internal::distance_from_identity(internal::isometry_of(seen)));
    }
    // input corners: one sheet per input face (the copy of each corner, moved by the pairings of
    // the cut edges where needed, nearest to the first corner)
    if(!T.has_flips()) r.input_corner_z = z;
    else {
      std::vector<std::vector<Complex> > copies(T.number_of_vertices());
      for(Index c = 0; c < Index(T.number_of_halfedges()); ++c) {
        std::vector<Complex>& cs = copies[T.origin(c)];
        bool seen = false;
        for(const Complex& w : cs) seen = seen || w == z[c];
        if(!seen) cs.push_back(z[c]);
      }
      r.input_corner_z.resize(itr.number_of_halfedges());
      for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
        const Complex z0 = copies[itr.origin(3 * f)].front();
        r.input_corner_z[3 * f] = z0;
        for(int k = 1; k < 3; ++k) {
          Complex best = 0;
          double best_d = std::numeric_limits<double>::infinity();
          auto consider = [&](const Complex& w) { const double d = internal::disk_distance(z0, w); if(d < best_d) { best_d = d; best = w; } };
          for(const Complex& w : copies[itr.origin(3 * f + Index(k))]) {
            consider(w);
            for(const Disk_isometry& m : pairing) {
              const internal::Disk_frame<double> fm = internal::frame_of(m);
              consider(internal::apply_frame(fm, w));
              consider(internal::apply_frame(internal::frame_inverse(fm), w));
            }
          }
          r.input_corner_z[3 * f + Index(k)] = best;
        }
      }
    }
    r.input_faces_flipped = internal::count_non_positive_disk_faces(r.input_corner_z, itr.number_of_faces());
  } catch(const std::bad_alloc&) {
    r.layout.corner_z.clear();
    return fail(Status::OUT_OF_MEMORY, status_message(Status::OUT_OF_MEMORY));
  }
  if(!r.layout) return fail(r.layout.status, r.layout.message);
  r.status = Status::OK;
  r.message = status_message(Status::OK);
  return r;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_UNIFORMIZE_HYPERBOLIC_H
