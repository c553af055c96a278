// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_STATUS_H
#define CGAL_RICCI_FLOW_STATUS_H

/// \file Status.h
/// The one status type of the package and its messages.

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef

The outcome of every function of the package that can fail on legitimate input.

Input checks are always on (also with `NDEBUG`); a function that returns anything but
`Status::OK` has written nothing into its output property maps and has not modified the input.
Caller bugs (for example a null property map) are `CGAL_precondition`s instead.
*/
enum class Status
{
  OK,                              ///< success
  // ---- input (item 3 of the foundation) ----
  EMPTY_MESH,                      ///< no faces
  INVALID_FACE_INDEX,              ///< a polygon soup refers to a vertex that does not exist
  NOT_TRIANGLE_MESH,               ///< a face does not have exactly three vertices
  REPEATED_FACE_VERTEX,            ///< a triangle uses the same vertex twice
  NON_FINITE_COORDINATES,          ///< a vertex coordinate is NaN or infinite
  NOT_MANIFOLD_EDGE,               ///< an edge has more than two faces (duplicate faces included)
  NOT_MANIFOLD_VERTEX,             ///< the faces around a vertex do not form one fan or one cycle
  INCONSISTENT_ORIENTATION,        ///< orientable, but neighbouring faces are oriented oppositely
  NOT_ORIENTABLE,                  ///< the surface is not orientable (Moebius strip, Klein bottle)
  MULTIPLE_COMPONENTS,             ///< several connected components where the function needs one
  UNREFERENCED_VERTICES,           ///< a vertex belongs to no face
  ZERO_LENGTH_EDGE,                ///< the two end points of an edge coincide
  DEGENERATE_TRIANGLE,             ///< three distinct but collinear points (16A^2 = 0, decided exactly)
  WRONG_TOPOLOGY,                  ///< the topology does not fit the requested map (closed mesh for a disk map)
  GAUSS_BONNET_VIOLATED,           ///< the target curvatures do not sum to 2 pi chi
  TARGET_CURVATURE_OUT_OF_BOUNDS,  ///< a target violates k < 2 pi inside or k < pi on the boundary, or is not finite
  INVALID_PARAMETER,               ///< a named parameter has a value out of its documented range
  METRIC_NOT_CONVEX,               ///< convex cap: an interior vertex has negative curvature (angle sum above 2 pi)
  BOUNDARY_NOT_STRICTLY_CONVEX,    ///< convex cap: a boundary vertex has angle sum pi or more (the cap would need vertical walls)
  CAP_OVERHANGS,                   ///< convex cap: the metric is convex, but its cap leans out over its base at a boundary face (not a graph over the base, which the height method needs)
  TARGET_NOT_FEASIBLE,             ///< circle packing (Thurston, tangential): a target violates Thurston's single-vertex conditions, or the (strictly convex) flow of such a packing does not converge
  // ---- numerics ----
  TRIANGLE_INEQUALITY_VIOLATED,    ///< the flow reached the boundary of the set of valid metrics (needs flips)
  LINE_SEARCH_FAILED,              ///< no acceptable step along the Newton direction
  SOLVER_FAILED,                   ///< the sparse factorization failed or produced non-finite values
  NOT_CONVERGED,                   ///< the iteration cap was reached before the accuracy
  TIME_LIMIT_REACHED,              ///< the `maximum_running_time` was reached before the accuracy
  INTERRUPTED,                     ///< the visitor asked to stop
  OUT_OF_MEMORY,                   ///< memory could not be allocated (`std::bad_alloc` was caught)
  // ---- layouts ----
  LAYOUT_NOT_INJECTIVE,            ///< a laid-out face is not positively oriented (exact test)
  LAYOUT_BOUNDARY_NOT_SIMPLE,      ///< the boundary polygon of the layout self-intersects (exact test)
  // ---- files (IO headers and programs only) ----
  FILE_NOT_READABLE,               ///< the file does not exist or cannot be opened
  FILE_PARSE_ERROR,                ///< the file is not a valid mesh file of its format (truncated, corrupt)
  UNSUPPORTED_FILE_FORMAT,         ///< the file extension names no supported format
  FILE_NOT_WRITABLE,               ///< an output file cannot be written
  INTERNAL_ERROR,                  ///< an unexpected exception was caught: a bug, please report it
  /// an internal consistency check failed (a result that the algorithm's own invariants exclude):
  /// a bug, please report it with the input
  CONSISTENCY_CHECK_FAILED
};

/*!
\ingroup PkgRicciFlowRef
The enumerator's name, for example `"NOT_MANIFOLD_EDGE"`; `"OK"` for `Status::OK`.
These names are part of the report format of the programs.
*/
inline const char* status_name(Status s)
{
  switch(s)
  {
    case Status::OK: return "OK";
    case Status::EMPTY_MESH: return "EMPTY_MESH";
    case Status::INVALID_FACE_INDEX: return "INVALID_FACE_INDEX";
    case Status::NOT_TRIANGLE_MESH: return "NOT_TRIANGLE_MESH";
    case Status::REPEATED_FACE_VERTEX: return "REPEATED_FACE_VERTEX";
    case Status::NON_FINITE_COORDINATES: return "NON_FINITE_COORDINATES";
    case Status::NOT_MANIFOLD_EDGE: return "NOT_MANIFOLD_EDGE";
    case Status::NOT_MANIFOLD_VERTEX: return "NOT_MANIFOLD_VERTEX";
    case Status::INCONSISTENT_ORIENTATION: return "INCONSISTENT_ORIENTATION";
    case Status::NOT_ORIENTABLE: return "NOT_ORIENTABLE";
    case Status::MULTIPLE_COMPONENTS: return "MULTIPLE_COMPONENTS";
    case Status::UNREFERENCED_VERTICES: return "UNREFERENCED_VERTICES";
    case Status::ZERO_LENGTH_EDGE: return "ZERO_LENGTH_EDGE";
    case Status::DEGENERATE_TRIANGLE: return "DEGENERATE_TRIANGLE";
    case Status::WRONG_TOPOLOGY: return "WRONG_TOPOLOGY";
    case Status::GAUSS_BONNET_VIOLATED: return "GAUSS_BONNET_VIOLATED";
    case Status::TARGET_CURVATURE_OUT_OF_BOUNDS: return "TARGET_CURVATURE_OUT_OF_BOUNDS";
    case Status::INVALID_PARAMETER: return "INVALID_PARAMETER";
    case Status::METRIC_NOT_CONVEX: return "METRIC_NOT_CONVEX";
    case Status::BOUNDARY_NOT_STRICTLY_CONVEX: return "BOUNDARY_NOT_STRICTLY_CONVEX";
    case Status::CAP_OVERHANGS: return "CAP_OVERHANGS";
    case Status::TARGET_NOT_FEASIBLE: return "TARGET_NOT_FEASIBLE";
    case Status::TRIANGLE_INEQUALITY_VIOLATED: return "TRIANGLE_INEQUALITY_VIOLATED";
    case Status::LINE_SEARCH_FAILED: return "LINE_SEARCH_FAILED";
    case Status::SOLVER_FAILED: return "SOLVER_FAILED";
    case Status::NOT_CONVERGED: return "NOT_CONVERGED";
    case Status::TIME_LIMIT_REACHED: return "TIME_LIMIT_REACHED";
    case Status::INTERRUPTED: return "INTERRUPTED";
    case Status::OUT_OF_MEMORY: return "OUT_OF_MEMORY";
    case Status::LAYOUT_NOT_INJECTIVE: return "LAYOUT_NOT_INJECTIVE";
    case Status::LAYOUT_BOUNDARY_NOT_SIMPLE: return "LAYOUT_BOUNDARY_NOT_SIMPLE";
    case Status::FILE_NOT_READABLE: return "FILE_NOT_READABLE";
    case Status::FILE_PARSE_ERROR: return "FILE_PARSE_ERROR";
    case Status::UNSUPPORTED_FILE_FORMAT: return "UNSUPPORTED_FILE_FORMAT";
    case Status::FILE_NOT_WRITABLE: return "FILE_NOT_WRITABLE";
    case Status::INTERNAL_ERROR: return "INTERNAL_ERROR";
    case Status::CONSISTENCY_CHECK_FAILED: return "CONSISTENCY_CHECK_FAILED";
  }
  return "UNKNOWN_STATUS"; // not reached for valid enumerators
}

/*!
\ingroup PkgRicciFlowRef
A one-sentence English description of `s`.
*/
inline const char* status_message(Status s)
{
  switch(s)
  {
    case Status::OK: return "success";
    case Status::EMPTY_MESH: return "the mesh has no faces";
    case Status::INVALID_FACE_INDEX: return "a face refers to a vertex index that does not exist";
    case Status::NOT_TRIANGLE_MESH: return "a face is not a triangle (triangulate the mesh first)";
    case Status::REPEATED_FACE_VERTEX: return "a triangle uses the same vertex twice";
    case Status::NON_FINITE_COORDINATES: return "a vertex coordinate is NaN or infinite";
    case Status::NOT_MANIFOLD_EDGE: return "an edge is shared by more than two faces (non-manifold edge or duplicate face)";
    case Status::NOT_MANIFOLD_VERTEX: return "the faces around a vertex do not form a single fan (non-manifold vertex)";
    case Status::INCONSISTENT_ORIENTATION: return "the surface is orientable but its faces are not consistently oriented";
    case Status::NOT_ORIENTABLE: return "the surface is not orientable";
    case Status::MULTIPLE_COMPONENTS: return "the mesh has several connected components; this function needs one";
    case Status::UNREFERENCED_VERTICES: return "a vertex is not used by any face";
    case Status::ZERO_LENGTH_EDGE: return "an edge has zero length (its end points coincide)";
    case Status::DEGENERATE_TRIANGLE: return "a triangle is degenerate (zero area, decided exactly)";
    case Status::WRONG_TOPOLOGY: return "the topology of the mesh does not fit the requested map";
    case Status::GAUSS_BONNET_VIOLATED: return "the target curvatures do not satisfy Gauss-Bonnet (sum must be 2 pi chi)";
    case Status::TARGET_CURVATURE_OUT_OF_BOUNDS: return "a target curvature is not finite, or not below 2 pi (interior) or pi (boundary)";
    case Status::INVALID_PARAMETER: return "a parameter has a value outside its documented range";
    case Status::METRIC_NOT_CONVEX: return "the metric is not convex: an interior vertex has negative curvature (angle sum above 2 pi)";
    case Status::BOUNDARY_NOT_STRICTLY_CONVEX: return "the boundary is not strictly convex: a boundary vertex has angle sum pi or more (a convex cap would need vertical walls)";
    case Status::CAP_OVERHANGS: return "the convex cap of this metric overhangs its base: a face at the boundary reaches the vertical and would have to lean outward, so no cap over the base (heights above a convex polygon) exists";
    case Status::TARGET_NOT_FEASIBLE: return "no circle packing of this conformal structure reaches the target curvature (Thurston's conditions fail)";
    case Status::TRIANGLE_INEQUALITY_VIOLATED: return "the flow cannot proceed without breaking a triangle inequality (the mesh needs edge flips)";
    case Status::LINE_SEARCH_FAILED: return "the line search found no acceptable step";
    case Status::SOLVER_FAILED: return "the sparse linear solver failed";
    case Status::NOT_CONVERGED: return "the iteration limit was reached before the requested accuracy";
    case Status::TIME_LIMIT_REACHED: return "the time limit was reached before the requested accuracy";
    case Status::INTERRUPTED: return "the visitor interrupted the computation";
    case Status::OUT_OF_MEMORY: return "not enough memory";
    case Status::LAYOUT_NOT_INJECTIVE: return "a face of the layout is flipped or degenerate (exact orientation test)";
    case Status::LAYOUT_BOUNDARY_NOT_SIMPLE: return "the boundary of the layout intersects itself (exact test)";
    case Status::FILE_NOT_READABLE: return "the file cannot be opened for reading";
    case Status::FILE_PARSE_ERROR: return "the file is not a valid mesh file (corrupt or truncated)";
    case Status::UNSUPPORTED_FILE_FORMAT: return "the file format is not supported (use OFF, OBJ, PLY, STL, optionally .gz)";
    case Status::FILE_NOT_WRITABLE: return "an output file cannot be written";
    case Status::INTERNAL_ERROR: return "internal error (an unexpected exception; please report it)";
    case Status::CONSISTENCY_CHECK_FAILED: return "an internal consistency check failed (a bug; please report it with the input)";
  }
  return "unknown status"; // not reached for valid enumerators
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_STATUS_H
