// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_UNIFORMIZE_TORUS_H
#define CGAL_RICCI_FLOW_UNIFORMIZE_TORUS_H

/// \file uniformize_torus.h
/// Discrete uniformization of a closed genus-1 surface: the flat metric, a fundamental domain cut
/// along a shortest homotopy basis, the periods, the conformal modulus tau and its reduction to the
/// modular fundamental domain.

#include <CGAL/Ricci_flow/compute_ricci_flow.h>
#include <CGAL/Ricci_flow/layout_planar.h>
#include <CGAL/Ricci_flow/surface_topology.h>

#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cmath>
#include <complex>
#include <new>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
The flat torus of a closed genus-1 surface (`uniformize_torus()`).
*/
struct Torus_uniformization_result
{
  typedef Intrinsic_triangulation::Index Index;
  typedef std::complex<double> Complex;
  Status status = Status::OK;   ///< the first failing stage's status, or OK
  std::string message;          ///< its message
  Flow_result flow;             ///< the flow to the flat metric
  std::vector<double> u;        ///< conformal factors, per vertex
  Intrinsic_triangulation triangulation; ///< the flow's final triangulation (`Flow_geometry`)
  std::vector<double> lengths;  ///< the flat metric, per edge of `triangulation`
  std::vector<Index> input_edge; ///< per edge of `triangulation`: the input edge it is, or null (flipped)
  std::vector<Index> flip_sequence; ///< with `Flow_settings::record_flips`: `Flow_geometry::flip_sequence`
  std::size_t euclidean_flips = 0;  ///< `Flow_geometry::euclidean_flips`
  Homotopy_basis basis;         ///< the greedy homotopy basis of `triangulation` in the flat metric; `basis.cut` is the cut
  Layout_result layout;         ///< the layout of the cut surface (a fundamental domain)
  std::vector<std::array<double, 2> > corner_uv; ///< per corner of `triangulation`
  /// the periods: the translations across the two generator edges (the side pairings of the
  /// fundamental domain), oriented so that Im(periods[1] / periods[0]) > 0
  std::array<Complex, 2> periods;
  Complex tau;                  ///< periods[1] / periods[0]
  Complex tau_reduced;          ///< tau in the modular fundamental domain: |tau| >= 1, |Re tau| <= 1/2
  /// the SL(2, Z) matrix [[a, b], [c, d]] with tau_reduced = (a tau + b) / (c tau + d)
  std::array<std::array<long, 2>, 2> tau_reduction{{{{1, 0}}, {{0, 1}}}};
  /// the periods of `tau_reduced`: (c w2 + d w1, a w2 + b w1), a basis of the same lattice
  std::array<Complex, 2> reduced_periods;
  /// max over the cut edges of the distance from their side-pairing translation (measured at both
  /// end points) to the nearest lattice vector, over |periods[0]|: the seams match up to the periods
  double seam_error = 0;
  /// per corner of the input triangulation: its position in the layout (corners of one input face
  /// on one sheet; across a seam, positions differ by a lattice vector)
  std::vector<std::array<double, 2> > input_corner_uv;
  std::size_t input_faces_flipped = 0; ///< input faces not positively oriented with `input_corner_uv` (exact)
  explicit operator bool() const { return status == Status::OK; } ///< `status == Status::OK`
};

namespace internal {

/// reduces tau (Im tau > 0) to the modular fundamental domain; `m` receives the SL(2, Z) matrix
inline std::complex<double> reduce_modulus(std::complex<double> tau, std::array<std::array<long, 2>, 2>& m)
{
  m = {{{{1, 0}}, {{0, 1}}}};
  auto apply = [&m](long a, long b, long c, long d) { // m = [[a, b], [c, d]] m
    const std::array<std::array<long, 2>, 2> o = m;
    for(int j = 0; j < 2; ++j) { m[0][j] = a * o[0][j] + b * o[1][j]; m[1][j] = c * o[0][j] + d * o[1][j]; }
  };
  for(int step = 0; step < 200; ++step) {
    const long n = std::lround(tau.real());
    tau -= double(n);
    apply(1, -n, 0, 1);
    if(std::norm(tau) < 1 - 1e-14) { tau = -1.0 / tau; apply(0, -1, 1, 0); }
    else break;
  }
  return tau;
}

/// the translation that takes the side of face(h) of the cut edge of h to the side of its twin,
/// measured at the origin and at the target of h
inline std::array<std::complex<double>, 2> side_pairing(const Intrinsic_triangulation& T, const std::vector<std::array<double, 2> >& uv,
                                                         Intrinsic_triangulation::Index h)
{
  const Intrinsic_triangulation::Index t = T.twin(h);
  auto z = [&](Intrinsic_triangulation::Index c) { return std::complex<double>(uv[c][0], uv[c][1]); };
  return {{z(Intrinsic_triangulation::next(t)) - z(h), z(t) - z(Intrinsic_triangulation::next(h))}};
}

/// the lattice vector m w1 + n w2 nearest to d (searched around the rounded coordinates)
inline std::complex<double> nearest_lattice_vector(std::complex<double> d, std::complex<double> w1, std::complex<double> w2)
{
  const double det = w1.real() * w2.imag() - w1.imag() * w2.real();
  const double s = (d.real() * w2.imag() - d.imag() * w2.real()) / det, t = (w1.real() * d.imag() - w1.imag() * d.real()) / det;
  std::complex<double> best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for(long m = std::lround(s) - 1; m <= std::lround(s) + 1; ++m)
    for(long n = std::lround(t) - 1; n <= std::lround(t) + 1; ++n) {
      const std::complex<double> v = double(m) * w1 + double(n) * w2;
      if(std::abs(d - v) < best_d) { best_d = std::abs(d - v); best = v; }
    }
  return best;
}

} // namespace internal

/*!
\ingroup PkgRicciFlowRef

uniformizes the closed genus-1 surface `itr`: runs `compute_ricci_flow()` to curvature 0 at every
vertex (the gauge: the first vertex keeps u = 0; flips as `settings.edge_flips` says,
recommended), computes the greedy homotopy basis of the final triangulation in the flat metric
through `base_vertex` (`compute_homotopy_basis()`), lays out the surface cut along its cut graph
(`layout_planar()`: for a flat torus the cut disk develops into a fundamental domain of the
lattice, and the exact checks decide its injectivity), and reads the periods as the side pairings of
the two generator edges (a lattice basis: crossing generator edge 1 is homologous to loop 2 and
conversely). tau = w2/w1 with Im tau > 0, and its reduction to the modular fundamental domain with
its SL(2, Z) matrix (`Torus_uniformization_result`).

Fails with `WRONG_TOPOLOGY` (not a closed genus-1 surface), the flow's statuses, or the layout's
(`LAYOUT_NOT_INJECTIVE`, `LAYOUT_BOUNDARY_NOT_SIMPLE`; the result then holds the layout and the periods).
*/
inline Torus_uniformization_result uniformize_torus(const Intrinsic_triangulation& itr, const Flow_settings& settings = Flow_settings(),
                                                    const Flow_callbacks& callbacks = Flow_callbacks(),
                                                    Intrinsic_triangulation::Index base_vertex = 0)
{
  typedef Intrinsic_triangulation::Index Index;
  typedef std::complex<double> Complex;
  Torus_uniformization_result r;
  auto fail = [&r](Status s, const std::string& message) { r.status = s; r.message = message; return r; };
  const Surface_topology top = surface_topology(itr);
  if(top.faces == 0) return fail(Status::EMPTY_MESH, status_message(Status::EMPTY_MESH));
  if(!top.closed() || top.genus != 1)
    return fail(Status::WRONG_TOPOLOGY, std::string(status_message(Status::WRONG_TOPOLOGY)) + " (the torus map needs a closed genus-1 surface; found genus " +
                                        std::to_string(top.genus) + " and " + std::to_string(top.boundary_loops) + " boundary loops)");
  if(base_vertex >= itr.number_of_vertices()) return fail(Status::INVALID_PARAMETER, std::string(status_message(Status::INVALID_PARAMETER)) + " (base vertex)");
  try {
    Flow_geometry g;
    r.flow = compute_ricci_flow(itr, make_curvature_target(itr, std::vector<double>(itr.number_of_vertices(), 0.0)), r.u, settings, callbacks,
                                nullptr, &g);
    if(!r.flow) return fail(r.flow.status, r.flow.message);
    r.triangulation = std::move(g.triangulation);
    r.lengths = std::move(g.lengths);
    r.input_edge = std::move(g.input_edge);
    r.flip_sequence = std::move(g.flip_sequence);
    r.euclidean_flips = g.euclidean_flips;
    const Intrinsic_triangulation& T = r.triangulation;
    const Status bs = compute_homotopy_basis(T, r.lengths, base_vertex, r.basis);
    if(bs != Status::OK || r.basis.generator.size() != 2)
      return fail(Status::CONSISTENCY_CHECK_FAILED, std::string(status_message(Status::CONSISTENCY_CHECK_FAILED)) + " (homotopy basis of the torus)");
    r.layout = layout_planar(T, r.lengths, r.corner_uv, r.basis.cut);
    if(r.layout.status != Status::OK && r.layout.status != Status::LAYOUT_NOT_INJECTIVE && r.layout.status != Status::LAYOUT_BOUNDARY_NOT_SIMPLE)
      return fail(r.layout.status, r.layout.message);
    // periods, tau and its reduction
    r.periods[0] = internal::side_pairing(T, r.corner_uv, r.basis.generator[0])[0];
    r.periods[1] = internal::side_pairing(T, r.corner_uv, r.basis.generator[1])[0];
    if((r.periods[1] / r.periods[0]).imag() < 0) r.periods[1] = -r.periods[1];
    r.tau = r.periods[1] / r.periods[0];
    r.tau_reduced = internal::reduce_modulus(r.tau, r.tau_reduction);
    const auto& m = r.tau_reduction;
    r.reduced_periods = {{double(m[1][0]) * r.periods[1] + double(m[1][1]) * r.periods[0],
                          double(m[0][0]) * r.periods[1] + double(m[0][1]) * r.periods[0]}};
    // the seams: every cut edge's side pairing is a lattice vector
    for(Index e = 0; e < Index(T.number_of_edges()); ++e) {
      if(!r.basis.cut[e]) continue;
      for(const Complex& d : internal::side_pairing(T, r.corner_uv, T.edge_halfedge(e)))
        r.seam_error = (std::max)(r.seam_error, std::abs(d - internal::nearest_lattice_vector(d, r.reduced_periods[0], r.reduced_periods[1])) /
                                                    std::abs(r.periods[0]));
    }
    // input corners: one sheet per input face (after flips, the lift of each corner nearest to the first)
    if(!T.has_flips()) r.input_corner_uv = r.corner_uv;
    else {
      std::vector<Complex> pos(T.number_of_vertices());
      for(Index c = Index(T.number_of_halfedges()); c-- > 0;) pos[T.origin(c)] = Complex(r.corner_uv[c][0], r.corner_uv[c][1]);
      r.input_corner_uv.resize(itr.number_of_halfedges());
      for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
        const Complex z0 = pos[itr.origin(3 * f)];
        for(int k = 0; k < 3; ++k) {
          Complex z = pos[itr.origin(3 * f + Index(k))];
          if(k > 0) z += internal::nearest_lattice_vector(z0 - z, r.reduced_periods[0], r.reduced_periods[1]);
          r.input_corner_uv[3 * f + Index(k)] = {{z.real(), z.imag()}};
        }
      }
    }
    r.input_faces_flipped = internal::count_non_positive_faces(r.input_corner_uv, itr.number_of_faces());
  } catch(const std::bad_alloc&) {
    r.corner_uv.clear();
    return fail(Status::OUT_OF_MEMORY, status_message(Status::OUT_OF_MEMORY));
  }
  if(!r.layout) return fail(r.layout.status, r.layout.message);
  r.status = Status::OK;
  r.message = status_message(Status::OK);
  return r;
}

/*!
\ingroup PkgRicciFlowRef
checks `tm` (a closed genus-1 triangle mesh, any `FaceGraph`), uniformizes it with
`uniformize_torus()` and writes the per-corner layout into `halfedge_uv_map` (a writable halfedge
map to a 2D point type constructible from two doubles: the position of `target(h)` in `face(h)`,
as in `CGAL::Seam_mesh`); nothing is written unless the status is `OK`. Named parameters: those of
`compute_ricci_flow(const TriangleMesh&, const NamedParameters&)` that set the flow.
*/
template <class TriangleMesh, class HalfedgeUVMap, class NamedParameters = parameters::Default_named_parameters>
Torus_uniformization_result uniformize_torus(const TriangleMesh& tm, HalfedgeUVMap halfedge_uv_map,
                                             const NamedParameters& np = CGAL::parameters::default_values())
{
  Torus_uniformization_result r;
  Intrinsic_triangulation itr;
  Mesh_correspondence<TriangleMesh> corr;
  const Input_report in = make_intrinsic_triangulation(tm, itr, corr, np);
  if(!in) { r.status = in.status; r.message = in.message; return r; }
  auto visitor = internal::visitor_from(np);
  r = uniformize_torus(itr, internal::flow_settings_from(np), internal::make_callbacks(visitor));
  if(!r) return r;
  typedef typename boost::property_traits<HalfedgeUVMap>::value_type Point_2;
  for(Intrinsic_triangulation::Index c = 0; c < Intrinsic_triangulation::Index(itr.number_of_halfedges()); ++c)
    put(halfedge_uv_map, corr.corner_halfedges[c], Point_2(r.input_corner_uv[c][0], r.input_corner_uv[c][1]));
  return r;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_UNIFORMIZE_TORUS_H
