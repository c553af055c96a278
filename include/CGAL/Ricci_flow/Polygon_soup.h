// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_POLYGON_SOUP_H
#define CGAL_RICCI_FLOW_POLYGON_SOUP_H

/// \file Polygon_soup.h
/// The plain indexed representation that input checks and the intrinsic triangulation are built from.

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef

An indexed polygon soup with double coordinates: what a mesh file holds, before any check.

Indices are kept as read, so that out-of-range indices, polygons and repeated vertices reach the
input checks (`check_polygon_soup()`) and are reported with their own `Status`, never repaired
silently.
*/
struct Polygon_soup
{
  /// vertex coordinates, in file order (unreferenced vertices included)
  std::vector<std::array<double, 3> > points;
  /// faces as lists of indices into `points`, in file order
  std::vector<std::vector<std::size_t> > polygons;
};

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_POLYGON_SOUP_H
