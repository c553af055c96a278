// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_CHECK_POLYGON_SOUP_H
#define CGAL_RICCI_FLOW_CHECK_POLYGON_SOUP_H

/// \file check_polygon_soup.h
/// The input checks of the package, on an indexed soup (files and meshes go through the same code).

#include <CGAL/Ricci_flow/Polygon_soup.h>
#include <CGAL/Ricci_flow/Deprecated_setting.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/internal/exact_predicates.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
What the input checks may tolerate. Everything else is always checked.
*/
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif
struct Input_check_options
{
  /// accept vertices that no face uses (they are ignored by all computations); named parameter
  /// `allow_isolated_vertices`
  bool allow_isolated_vertices = false;
  /// accept several connected components
  bool allow_multiple_components = false;
  /// accept zero-length edges and collinear triangles (`ZERO_LENGTH_EDGE`, `DEGENERATE_TRIANGLE`),
  /// for a flow with intrinsic mollification (`Flow_settings::mollification`), which makes them
  /// strict triangles; without it the flow refuses them (`TRIANGLE_INEQUALITY_VIOLATED`)
  bool allow_degenerate_triangles = false;
  /// deprecated alias of `allow_isolated_vertices` (one release): set, it wins
  [[deprecated("use allow_isolated_vertices")]] Deprecated_setting<bool> allow_unreferenced_vertices{allow_isolated_vertices};
  /// `allow_isolated_vertices`, or the deprecated alias where it was set
  bool isolated_vertices_allowed() const
  { return allow_unreferenced_vertices.is_set() ? allow_unreferenced_vertices.value() : allow_isolated_vertices; }
};
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

/*!
\ingroup PkgRicciFlowRef
The result of the input checks: the first failing check, a message naming the offending element,
and the topology of the surface (filled as far as the checks got).
*/
struct Input_report
{
  Status status = Status::OK;        ///< `Status::OK` if every check passed
  std::string message;               ///< `status_message(status)` plus the offending element
  std::size_t vertices = 0;          ///< vertices in the input (unreferenced ones included)
  std::size_t referenced_vertices = 0; ///< vertices used by at least one face
  std::size_t unreferenced_vertices = 0; ///< vertices used by no face
  std::size_t faces = 0;             ///< faces in the input
  std::size_t edges = 0;             ///< distinct undirected edges (once the faces are triangles)
  std::size_t boundary_edges = 0;    ///< edges with one face
  std::size_t boundary_loops = 0;    ///< boundary components (manifold meshes)
  std::size_t components = 0;        ///< connected components (manifold meshes)
  long euler_characteristic = 0;     ///< referenced vertices - edges + faces
  int genus = -1;                    ///< (2 - chi - b)/2 for a connected orientable manifold, else -1
  std::size_t offending_element = std::size_t(-1); ///< face or vertex index named in `message`
  explicit operator bool() const { return status == Status::OK; } ///< `status == Status::OK`
};

namespace internal {

inline Input_report& fail(Input_report& r, Status s, const std::string& what, std::size_t element)
{
  r.status = s;
  r.offending_element = element;
  r.message = std::string(status_message(s)) + " (" + what + " " + std::to_string(element) + ")";
  return r;
}

struct Union_find
{
  std::vector<std::size_t> p;
  explicit Union_find(std::size_t n) : p(n) { for(std::size_t i = 0; i < n; ++i) p[i] = i; }
  std::size_t find(std::size_t x) { while(p[x] != x) { p[x] = p[p[x]]; x = p[x]; } return x; }
  void unite(std::size_t a, std::size_t b) { a = find(a); b = find(b); if(a != b) p[(std::max)(a, b)] = (std::min)(a, b); }
};

} // namespace internal

/*!
\ingroup PkgRicciFlowRef

runs every input check of the package on `soup`, in this order, and stops at the first failure:
empty soup; face indices in range; triangles only; no triangle repeating a vertex; finite
coordinates; no edge with more than two faces; orientability and consistent orientation; manifold
vertices; unreferenced vertices (unless allowed); one connected component (unless allowed);
no zero-length edge (coinciding points); no degenerate triangle, decided exactly: the sign of
16A^2 = 2(ab + bc + ca) - (a^2 + b^2 + c^2) on the squared lengths a, b, c computed exactly from
the double coordinates (interval filter, then exact rationals).

The soup is not modified. Runs in O(n log n) for n faces.
*/
inline Input_report check_polygon_soup(const Polygon_soup& soup,
                                       const Input_check_options& options = Input_check_options())
{
  using internal::fail;
  Input_report r;
  const std::size_t nv = soup.points.size(), nf = soup.polygons.size();
  r.vertices = nv;
  r.faces = nf;
  if(nf == 0) { r.status = Status::EMPTY_MESH; r.message = status_message(r.status); return r; }

  for(std::size_t f = 0; f < nf; ++f)
    for(std::size_t v : soup.polygons[f])
      if(v >= nv) return fail(r, Status::INVALID_FACE_INDEX, "face", f);
  for(std::size_t f = 0; f < nf; ++f)
    if(soup.polygons[f].size() != 3) return fail(r, Status::NOT_TRIANGLE_MESH, "face", f);
  for(std::size_t f = 0; f < nf; ++f) {
    const auto& t = soup.polygons[f];
    if(t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return fail(r, Status::REPEATED_FACE_VERTEX, "face", f);
  }
  std::vector<char> used(nv, 0);
  for(const auto& t : soup.polygons) for(std::size_t v : t) used[v] = 1;
  for(std::size_t v = 0; v < nv; ++v) {
    const auto& p = soup.points[v];
    if(!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
      return fail(r, Status::NON_FINITE_COORDINATES, "vertex", v);
  }
  for(std::size_t v = 0; v < nv; ++v) if(used[v]) ++r.referenced_vertices;
  r.unreferenced_vertices = nv - r.referenced_vertices;

  // undirected edges: (min, max, face, corner)
  std::vector<std::tuple<std::size_t, std::size_t, std::size_t, int> > he;
  he.reserve(3 * nf);
  for(std::size_t f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = soup.polygons[f][k], b = soup.polygons[f][(k + 1) % 3];
      he.emplace_back((std::min)(a, b), (std::max)(a, b), f, k);
    }
  std::sort(he.begin(), he.end());
  // face adjacency with "same direction" flags for the orientation check
  std::vector<std::vector<std::pair<std::size_t, bool> > > adj(nf);
  for(std::size_t i = 0; i < he.size();) {
    std::size_t j = i + 1;
    while(j < he.size() && std::get<0>(he[j]) == std::get<0>(he[i]) && std::get<1>(he[j]) == std::get<1>(he[i])) ++j;
    ++r.edges;
    if(j - i > 2) return fail(r, Status::NOT_MANIFOLD_EDGE, "face", std::get<2>(he[i]));
    if(j - i == 1) ++r.boundary_edges;
    else {
      const std::size_t f0 = std::get<2>(he[i]), f1 = std::get<2>(he[i + 1]);
      const bool same = soup.polygons[f0][std::get<3>(he[i])] == soup.polygons[f1][std::get<3>(he[i + 1])];
      adj[f0].emplace_back(f1, same);
      adj[f1].emplace_back(f0, same);
    }
    i = j;
  }
  // orientation: propagate a flip bit over the dual graph
  {
    std::vector<signed char> flip(nf, -1);
    bool inconsistent = false;
    std::size_t first_inconsistent = 0;
    std::vector<std::size_t> stack;
    for(std::size_t s = 0; s < nf; ++s) {
      if(flip[s] >= 0) continue;
      ++r.components;
      flip[s] = 0; stack.push_back(s);
      while(!stack.empty()) {
        const std::size_t f = stack.back(); stack.pop_back();
        for(const auto& n : adj[f]) {
          const signed char want = static_cast<signed char>(n.second ? 1 - flip[f] : flip[f]);
          if(flip[n.first] < 0) { flip[n.first] = want; stack.push_back(n.first); }
          else if(flip[n.first] != want) return fail(r, Status::NOT_ORIENTABLE, "face", n.first);
          if(n.second && !inconsistent) { inconsistent = true; first_inconsistent = f; }
        }
      }
    }
    if(inconsistent) return fail(r, Status::INCONSISTENT_ORIENTATION, "face", first_inconsistent);
  }
  // manifold vertices: the faces around v, glued along shared edges through v, form one fan
  {
    internal::Union_find uf(3 * nf); // corner (f, k) ids
    for(std::size_t i = 0; i < he.size();) {
      std::size_t j = i + 1;
      while(j < he.size() && std::get<0>(he[j]) == std::get<0>(he[i]) && std::get<1>(he[j]) == std::get<1>(he[i])) ++j;
      if(j - i == 2) {
        const std::size_t f0 = std::get<2>(he[i]), f1 = std::get<2>(he[i + 1]);
        const int k0 = std::get<3>(he[i]), k1 = std::get<3>(he[i + 1]);
        // edge from corner k0 to k0+1 in f0; consistently oriented, so reversed in f1
        uf.unite(3 * f0 + k0, 3 * f1 + (k1 + 1) % 3);
        uf.unite(3 * f0 + (k0 + 1) % 3, 3 * f1 + k1);
      }
      i = j;
    }
    std::vector<std::size_t> fan_of_vertex(nv, std::size_t(-1));
    for(std::size_t f = 0; f < nf; ++f)
      for(int k = 0; k < 3; ++k) {
        const std::size_t v = soup.polygons[f][k], root = uf.find(3 * f + k);
        if(fan_of_vertex[v] == std::size_t(-1)) fan_of_vertex[v] = root;
        else if(fan_of_vertex[v] != root) return fail(r, Status::NOT_MANIFOLD_VERTEX, "vertex", v);
      }
  }
  // boundary loops: on a manifold, boundary edges form disjoint cycles; count with union-find
  {
    internal::Union_find uf(nv);
    std::vector<char> on_boundary(nv, 0);
    for(std::size_t i = 0; i < he.size();) {
      std::size_t j = i + 1;
      while(j < he.size() && std::get<0>(he[j]) == std::get<0>(he[i]) && std::get<1>(he[j]) == std::get<1>(he[i])) ++j;
      if(j - i == 1) {
        uf.unite(std::get<0>(he[i]), std::get<1>(he[i]));
        on_boundary[std::get<0>(he[i])] = on_boundary[std::get<1>(he[i])] = 1;
      }
      i = j;
    }
    for(std::size_t v = 0; v < nv; ++v) if(on_boundary[v] && uf.find(v) == v) ++r.boundary_loops;
  }
  r.euler_characteristic = long(r.referenced_vertices) - long(r.edges) + long(nf);
  if(r.components == 1 && (2 - r.euler_characteristic - long(r.boundary_loops)) % 2 == 0)
    r.genus = int((2 - r.euler_characteristic - long(r.boundary_loops)) / 2);

  if(!options.isolated_vertices_allowed())
    for(std::size_t v = 0; v < nv; ++v) if(!used[v]) return fail(r, Status::UNREFERENCED_VERTICES, "vertex", v);
  if(!options.allow_multiple_components && r.components > 1)
  { r.status = Status::MULTIPLE_COMPONENTS; r.message = std::string(status_message(r.status)) + " (" + std::to_string(r.components) + " components)"; return r; }

  if(options.allow_degenerate_triangles) { r.message = status_message(Status::OK); return r; }
  for(std::size_t f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k) {
      const auto& p = soup.points[soup.polygons[f][k]];
      const auto& q = soup.points[soup.polygons[f][(k + 1) % 3]];
      if(p == q) return fail(r, Status::ZERO_LENGTH_EDGE, "face", f);
    }
  for(std::size_t f = 0; f < nf; ++f) {
    const auto& t = soup.polygons[f];
    if(internal::sign_of_sixteen_area_squared(soup.points[t[0]], soup.points[t[1]], soup.points[t[2]]) != CGAL::POSITIVE)
      return fail(r, Status::DEGENERATE_TRIANGLE, "face", f);
  }
  r.message = status_message(Status::OK);
  return r;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_CHECK_POLYGON_SOUP_H
