// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_FLOW_GEOMETRY_H
#define CGAL_RICCI_FLOW_FLOW_GEOMETRY_H

/// \file Flow_geometry.h
/// The triangulation and metric a flow ends with (after intrinsic edge flips).

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>

#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
The final triangulation and metric of a flow. Without flips it is the input triangulation with
the final lengths. With flips it is the intrinsic Delaunay triangulation of the final metric on
the same vertices (input vertices keep their indices) and the same boundary edges.
*/
struct Flow_geometry
{
  typedef Intrinsic_triangulation::Index Index;
  Intrinsic_triangulation triangulation; ///< the final intrinsic triangulation of the surface
  std::vector<double> lengths;           ///< final edge lengths, per edge of `triangulation`
  /// per edge of `triangulation`: the edge of the input triangulation it is (never flipped: same
  /// end points, same curve on the surface), or `Intrinsic_triangulation::null()`
  std::vector<Index> input_edge;
  /// with `Flow_settings::record_flips`: the flips of the flow in order, as edge indices of the
  /// input triangulation (`Intrinsic_triangulation::flip_edge()` replays them): first the
  /// Euclidean flips to the intrinsic Delaunay triangulation of the input metric, then the Ptolemy
  /// flips of the flow (`euclidean_flips` tells where the first part ends)
  std::vector<Index> flip_sequence;
  std::size_t euclidean_flips = 0; ///< the length of the Euclidean prefix of `flip_sequence`
  /// true if the flow ran on the symmetric double of the surface (`Flow_settings::symmetric_double`)
  /// and `triangulation` is its cut: the input's vertices and boundary vertices, the input's
  /// boundary edges as vertex pairs (a boundary edge that a flip crossed has its length in the final
  /// metric, found by the Euclidean flip that restored it), interior edges that may be any curves
  /// of the surface. `flip_sequence` is then empty (the flips do not live on the input).
  bool symmetric_double = false;
  /// with `symmetric_double` and `Flow_settings::record_flips`: the flips in the edge numbering
  /// of the double built from the input (`internal::make_symmetric_double()`): the flips done
  /// before the flow doubled the surface (each on both copies), the double's own flips (Euclidean
  /// first, `double_euclidean_flips` of them counted from the start, then Ptolemy; with stuck
  /// edges at the end of a cyclic boundary's flow, the plain Ptolemy flips to the Delaunay
  /// triangulation and then their undo, the `double_euclidean_suffix` Euclidean flips), and at
  /// the end the `restoring_flips` Euclidean flips that put the boundary edges back
  std::vector<Index> double_flip_sequence;
  std::size_t double_euclidean_flips = 0; ///< the length of the Euclidean prefix of `double_flip_sequence`
  /// with `symmetric_double`: the final metric of the double on the triangulation its flips ended
  /// with, before the restoring flips (per edge of the double: `double_flip_sequence` without its
  /// last `restoring_flips` flips, replayed on `internal::make_symmetric_double()` of the input);
  /// the flat metric `lengths` is cut from (for `compute_common_subdivision_of_double()`)
  std::vector<double> double_lengths;
  /// with `symmetric_double`: per edge of `triangulation`, its edge in the double (after all of
  /// `double_flip_sequence`: flips keep edge indices)
  std::vector<Index> double_edge;
  /// with `symmetric_double`: per face of `triangulation`, its face in the double (after all of
  /// `double_flip_sequence`), corner k of the one being corner k of the other
  std::vector<Index> double_face;
  std::size_t restoring_flips = 0;  ///< with `symmetric_double`: edges crossing the boundary, flipped back onto it
  /// with `symmetric_double`: non-Delaunay edges of the double at the final metric (mirror pairs
  /// that no symmetric flip could resolve; 0 when the double's triangulation is Delaunay). A
  /// Delaunay cell that the mirror crosses through two of its sides (an isosceles trapezoid
  /// (x, p, p', x')) has no symmetric triangulation. A free boundary keeps the vertex-scaling
  /// metric of the symmetric triangulation there. A cyclic boundary (the Riemann map, whose
  /// Newton iteration would stall at the jumps of that metric) evaluates the double's Delaunay
  /// metric, found by plain Ptolemy flips, and `lengths` and `double_lengths` are that metric on
  /// the symmetric triangulation (Euclidean flips back): then `double_lengths` is no longer a
  /// vertex scaling of `double_flip_sequence`, but `double_delaunay_lengths` is, and the
  /// flips that lead from it to `double_lengths` are the `double_euclidean_suffix` last flips of
  /// `double_flip_sequence` before the restoring ones (for `compute_common_subdivision_of_double()`).
  std::size_t stuck_edges = 0;
  /// with `symmetric_double`, `Flow_settings::record_flips` and stuck edges at the end of a cyclic
  /// boundary's flow: the number of Euclidean flips of the final metric that `double_flip_sequence`
  /// has before its `restoring_flips` (the undo, three flips each, of the plain Ptolemy flips to the
  /// Delaunay triangulation that precede them in the sequence); 0 otherwise
  std::size_t double_euclidean_suffix = 0;
  /// with `double_euclidean_suffix`: the final metric of the double on its Delaunay triangulation
  /// (after the plain Ptolemy flips, before the Euclidean suffix), a vertex scaling of the replayed
  /// Ptolemy flips; empty otherwise
  std::vector<double> double_delaunay_lengths;
  std::size_t resolutions = 0;      ///< with `symmetric_double`: self-symmetric edges flipped to free a mirror pair
};

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_FLOW_GEOMETRY_H
