// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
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
};

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_FLOW_GEOMETRY_H
