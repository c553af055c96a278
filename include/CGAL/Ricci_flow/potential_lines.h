// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_POTENTIAL_LINES_H
#define CGAL_RICCI_FLOW_POTENTIAL_LINES_H

/// \file potential_lines.h
/// Potential fields on a surface (the paper's section 5): harmonic functions with Dirichlet data
/// on two boundary sets, their harmonic conjugates, and their level lines as polylines on the
/// surface (marching triangles). The level lines of a function and of its conjugate are the
/// equipotential and the gradient lines: they cross at right angles where the pair is conformal.

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/visual_quantities.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

namespace internal {

/// the cotangent stiffness matrix (sum_f area |grad f|^2 = x^T L x) of the metric `lengths`;
/// false if a face violates the triangle inequality
inline bool cotangent_stiffness(const Intrinsic_triangulation& tri, const std::vector<double>& lengths,
                                std::vector<Eigen::Triplet<double> >& entries)
{
  typedef Intrinsic_triangulation::Index Index;
  const std::vector<double> w = edge_conductances(tri, lengths);
  if(w.empty() && tri.number_of_edges() != 0) return false;
  entries.clear();
  for(Index e = 0; e < Index(tri.number_of_edges()); ++e) {
    const Index h = tri.edge_halfedge(e), i = tri.origin(h), j = tri.target(h);
    if(i == j) continue; // a self-loop adds nothing to the energy
    entries.emplace_back(int(i), int(i), w[e]);
    entries.emplace_back(int(j), int(j), w[e]);
    entries.emplace_back(int(i), int(j), -w[e]);
    entries.emplace_back(int(j), int(i), -w[e]);
  }
  return true;
}

/// solves L x = b with x fixed where `fixed[v]` (x[v] given on entry), free elsewhere
inline Status solve_with_fixed_values(const Intrinsic_triangulation& tri, const std::vector<double>& lengths,
                                      const std::vector<char>& fixed, const std::vector<double>& b, std::vector<double>& x)
{
  const std::size_t n = tri.number_of_vertices();
  std::vector<Eigen::Triplet<double> > all;
  if(!cotangent_stiffness(tri, lengths, all)) return Status::TRIANGLE_INEQUALITY_VIOLATED;
  std::vector<int> slot(n, -1);
  int m = 0;
  for(std::size_t v = 0; v < n; ++v) if(!fixed[v]) slot[v] = m++;
  if(m == 0) return Status::OK;
  Eigen::VectorXd rhs(m);
  for(std::size_t v = 0; v < n; ++v) if(!fixed[v]) rhs[slot[v]] = b[v];
  std::vector<Eigen::Triplet<double> > free;
  for(const Eigen::Triplet<double>& t : all) {
    const int r = slot[std::size_t(t.row())], c = slot[std::size_t(t.col())];
    if(r < 0) continue;
    if(c >= 0) free.emplace_back(r, c, t.value());
    else rhs[r] -= t.value() * x[std::size_t(t.col())];
  }
  Eigen::SparseMatrix<double> A(m, m);
  A.setFromTriplets(free.begin(), free.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > ldlt(A);
  if(ldlt.info() != Eigen::Success) return Status::SOLVER_FAILED;
  const Eigen::VectorXd y = ldlt.solve(rhs);
  if(ldlt.info() != Eigen::Success || !y.allFinite()) return Status::SOLVER_FAILED;
  for(std::size_t v = 0; v < n; ++v) if(!fixed[v]) x[v] = y[slot[v]];
  return Status::OK;
}

} // namespace internal

/*!
\ingroup PkgRicciFlowRef
computes the discrete harmonic function `phi` (cotangent Laplacian of the metric `lengths`, one
length per edge of `tri`) that is 0 on the vertices of `zero_set`, 1 on those of `one_set`, and
free elsewhere (natural, zero-flux boundary conditions on the rest of the boundary): the
potential of an electric field between two electrodes. The solution minimises the Dirichlet
energy, so it exists for any triangulation (the stiffness matrix is positive semi-definite; the
electrodes make it definite on a connected surface).

\returns `Status::OK`, `Status::INVALID_PARAMETER` if a set is empty, a vertex is out of range or in
both sets, `Status::TRIANGLE_INEQUALITY_VIOLATED`, or `Status::SOLVER_FAILED` (a component of the
surface touches neither set).
*/
inline Status dirichlet_potential(const Intrinsic_triangulation& tri, const std::vector<double>& lengths,
                                  const std::vector<Intrinsic_triangulation::Index>& zero_set,
                                  const std::vector<Intrinsic_triangulation::Index>& one_set, std::vector<double>& phi)
{
  const std::size_t n = tri.number_of_vertices();
  if(zero_set.empty() || one_set.empty()) return Status::INVALID_PARAMETER;
  std::vector<char> fixed(n, 0);
  phi.assign(n, 0.0);
  for(auto v : zero_set) { if(v >= n) return Status::INVALID_PARAMETER; fixed[v] = 1; }
  for(auto v : one_set) { if(v >= n || (fixed[v] && phi[v] == 0)) return Status::INVALID_PARAMETER; fixed[v] = 1; phi[v] = 1; }
  return internal::solve_with_fixed_values(tri, lengths, fixed, std::vector<double>(n, 0.0), phi);
}

/*!
\ingroup PkgRicciFlowRef
computes a harmonic conjugate `psi` of the function `phi` (one value per vertex of `tri`), the
imaginary part of a holomorphic phi + i psi: the piecewise-linear function whose gradient is
closest to the gradient of `phi` turned by +90 degrees, J grad phi, in the least-squares sense
sum_f area_f |grad psi - J grad phi|^2 (the metric `lengths`), with psi = 0 at the vertex
`gauge_vertex`. The normal equations need no geometry on their right-hand side: area_f grad B_k .
J grad phi = (phi_{k+2} - phi_{k+1}) / 2 for the barycentric function B_k of corner k. On a disk
the conjugate of a harmonic function is single-valued, and the level lines of `psi` are the
gradient lines of `phi`: where `phi` is the real part of a conformal coordinate, `psi` is its
imaginary part (up to a constant), up to the discretisation error.

\returns `Status::OK`, `Status::TRIANGLE_INEQUALITY_VIOLATED` or `Status::SOLVER_FAILED`.
*/
inline Status harmonic_conjugate(const Intrinsic_triangulation& tri, const std::vector<double>& lengths,
                                 const std::vector<double>& phi, std::vector<double>& psi,
                                 Intrinsic_triangulation::Index gauge_vertex = 0)
{
  typedef Intrinsic_triangulation::Index Index;
  const std::size_t n = tri.number_of_vertices();
  if(gauge_vertex >= n) return Status::INVALID_PARAMETER;
  std::vector<double> b(n, 0.0);
  for(Index f = 0; f < Index(tri.number_of_faces()); ++f)
    for(int k = 0; k < 3; ++k) {
      const Index v = tri.origin(3 * f + Index(k)), v1 = tri.origin(3 * f + Index((k + 1) % 3)),
                  v2 = tri.origin(3 * f + Index((k + 2) % 3));
      b[v] += 0.5 * (phi[v2] - phi[v1]);
    }
  std::vector<char> fixed(n, 0);
  fixed[gauge_vertex] = 1;
  psi.assign(n, 0.0);
  return internal::solve_with_fixed_values(tri, lengths, fixed, b, psi);
}

/*!
\ingroup PkgRicciFlowRef
A level line of a function on a triangulated surface: a polyline whose segment `i` (from
`points[i]` to `points[i+1]`) crosses face `faces[i]`.
*/
template <std::size_t D>
struct Level_line
{
  double value = 0;                           ///< the level
  std::vector<std::array<double, D> > points; ///< the crossings of the edges, in order
  std::vector<Intrinsic_triangulation::Index> faces; ///< per segment, the face it crosses
  bool closed = false;                        ///< the last point is the first (a loop)
};

/*!
\ingroup PkgRicciFlowRef
extracts the level lines f = c of the piecewise-linear function `f` (one value per vertex of
`tri`) for every c in `values`, by marching triangles: a vertex is above the level when
f >= c, an edge whose ends differ is crossed where the linear interpolation reaches c, and every
face with a crossed edge holds one segment between its two crossed edges. Segments are chained
through the edges they share into maximal polylines, open ones from a boundary (or a cut) to a
boundary, closed ones as loops. The points are interpolated in `corner_points` (one per corner of
`tri`: vertex positions in space through `corner_points_of()`, or a layout); two faces are
chained across an edge only where their corner points agree on it (not across a cut of a
layout).
*/
template <std::size_t D>
std::vector<Level_line<D> > level_lines(const Intrinsic_triangulation& tri,
                                        const std::vector<std::array<double, D> >& corner_points,
                                        const std::vector<double>& f, const std::vector<double>& values)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const Index nf = Index(tri.number_of_faces());
  std::vector<Level_line<D> > lines;
  for(double c : values) {
    auto crossed = [&](Index h) { return (f[tri.origin(h)] >= c) != (f[tri.target(h)] >= c); };
    auto point = [&](Index h) {
      const double a = f[tri.origin(h)], b = f[tri.target(h)];
      const double t = (c - a) / (b - a);
      const std::array<double, D>& p = corner_points[h];
      const std::array<double, D>& q = corner_points[Itr::next(h)];
      std::array<double, D> r;
      for(std::size_t d = 0; d < D; ++d) r[d] = p[d] + t * (q[d] - p[d]);
      return r;
    };
    // across halfedge h into the twin's face, where the layout agrees
    auto across = [&](Index h) -> Index {
      const Index t = tri.twin(h);
      if(t == Itr::null()) return Itr::null();
      if(corner_points[h] != corner_points[Itr::next(t)] || corner_points[Itr::next(h)] != corner_points[t]) return Itr::null();
      return t;
    };
    // the other crossed halfedge of the face of h
    auto other = [&](Index h) -> Index {
      for(Index g : {Itr::next(h), Itr::prev(h)}) if(crossed(g)) return g;
      return Itr::null();
    };
    std::vector<char> used(nf, 0);
    auto trace = [&](Index start_face, Index entry) {
      Level_line<D> line;
      line.value = c;
      line.points.push_back(point(entry));
      Index h = entry, face = start_face;
      for(;;) {
        used[face] = 1;
        const Index exit = other(h);
        if(exit == Itr::null()) break;
        line.points.push_back(point(exit));
        line.faces.push_back(face);
        const Index t = across(exit);
        if(t == Itr::null()) break;
        if(used[Itr::face(t)]) { line.closed = Itr::face(t) == start_face; break; }
        h = t;
        face = Itr::face(t);
      }
      if(line.closed) line.points.back() = line.points.front();
      if(line.faces.size() > 0) lines.push_back(line);
    };
    // open lines start at a crossed edge with no face (or no agreeing face) beyond it
    for(Index fc = 0; fc < nf; ++fc) {
      if(used[fc]) continue;
      for(int k = 0; k < 3; ++k) {
        const Index h = 3 * fc + Index(k);
        if(crossed(h) && across(h) == Itr::null() && !used[fc]) trace(fc, h);
      }
    }
    // the rest are loops
    for(Index fc = 0; fc < nf; ++fc) {
      if(used[fc]) continue;
      for(int k = 0; k < 3; ++k) {
        const Index h = 3 * fc + Index(k);
        if(crossed(h) && !used[fc]) {
          // enter through h's twin side: start the loop at h
          trace(fc, h);
        }
      }
    }
  }
  return lines;
}

/*!
\ingroup PkgRicciFlowRef
returns `count` levels evenly spaced strictly inside the range of `f`: min + (i + 1/2) (max -
min) / count for i = 0 .. count-1 (no level through an extreme vertex).
*/
inline std::vector<double> evenly_spaced_levels(const std::vector<double>& f, std::size_t count)
{
  double lo = 0, hi = 0;
  bool first = true;
  for(double x : f) if(std::isfinite(x)) { if(first) { lo = hi = x; first = false; } else { lo = (std::min)(lo, x); hi = (std::max)(hi, x); } }
  std::vector<double> v;
  for(std::size_t i = 0; i < count && hi > lo; ++i) v.push_back(lo + (double(i) + 0.5) * (hi - lo) / double(count));
  return v;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_POTENTIAL_LINES_H
