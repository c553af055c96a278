// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_VISUAL_QUANTITIES_H
#define CGAL_RICCI_FLOW_VISUAL_QUANTITIES_H

/// \file visual_quantities.h
/// What the pictures of a flow show (the paper's section 4): the curvature of every vertex in a
/// diverging colour map, the curvature flow on the edges as an electric network, and its gradient
/// field per face. No IO: the writers of IO/ turn these into files.

#include <CGAL/Ricci_flow/Image.h>
#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/euclidean_triangle.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
returns the colour of `value` in the diverging map of the paper's figure 4: grey (191, 191, 191)
at 0, red (200, 30, 30) at `+scale` and above, blue (30, 60, 200) at `-scale` and below, linear in
between. A non-finite value or a `scale` that is not positive gives grey.
*/
inline Rgb8 diverging_color(double value, double scale)
{
  const double grey[3] = {191, 191, 191}, red[3] = {200, 30, 30}, blue[3] = {30, 60, 200};
  double t = (scale > 0 && std::isfinite(value) && std::isfinite(scale)) ? value / scale : 0.0;
  t = (std::max)(-1.0, (std::min)(1.0, t));
  const double* end = t >= 0 ? red : blue;
  const double a = std::abs(t);
  Rgb8 c;
  for(int k = 0; k < 3; ++k) c[std::size_t(k)] = static_cast<unsigned char>(std::lround((1 - a) * grey[k] + a * end[k]));
  return c;
}

/*!
\ingroup PkgRicciFlowRef
returns `diverging_color(values[i], scale)` for every value; with `scale <= 0` the scale is the
largest finite |value| (so that the extreme values are pure red or blue).
*/
inline std::vector<Rgb8> diverging_colors(const std::vector<double>& values, double scale = 0)
{
  if(!(scale > 0)) {
    scale = 0;
    for(double x : values) if(std::isfinite(x)) scale = (std::max)(scale, std::abs(x));
  }
  std::vector<Rgb8> c(values.size());
  for(std::size_t i = 0; i < values.size(); ++i) c[i] = diverging_color(values[i], scale);
  return c;
}

/*!
\ingroup PkgRicciFlowRef
returns the discrete Gaussian curvature of every vertex of `tri` in the Euclidean metric `lengths`
(one per edge): 2 pi minus the angle sum at an interior vertex, pi minus the angle sum at a
boundary vertex (the geodesic curvature of the boundary). The angles are Kahan's stable
half-angle formulas; a face that violates the triangle inequality contributes nothing, and the
function then returns an empty vector.
*/
inline std::vector<double> vertex_curvatures(const Intrinsic_triangulation& tri, const std::vector<double>& lengths)
{
  typedef Intrinsic_triangulation::Index Index;
  std::vector<double> k(tri.number_of_vertices(), 0.0);
  for(Index v = 0; v < Index(k.size()); ++v) k[v] = tri.is_boundary_vertex(v) ? internal::pi : 2 * internal::pi;
  for(Index f = 0; f < Index(tri.number_of_faces()); ++f) {
    double l[3];
    for(int c = 0; c < 3; ++c) l[c] = lengths[tri.edge(Intrinsic_triangulation::next(3 * f + Index(c)))];
    internal::Euclidean_triangle_angles a;
    if(!internal::euclidean_triangle_angles(l, a)) return std::vector<double>();
    for(int c = 0; c < 3; ++c) k[tri.origin(3 * f + Index(c))] -= a.angle[c];
  }
  return k;
}

/*!
\ingroup PkgRicciFlowRef
returns the conductance w_ij of every edge of `tri` in the Euclidean metric `lengths`: the
paper's (h_ij^k + h_ji^l) / l_ij, the signed distances from the circumcentres of the two faces
at the edge to the edge over its length, which is (cot alpha + cot beta) / 2 with alpha, beta the
angles opposite the edge (one of them on the boundary). These are the weights of the cotangent
Laplacian, and d theta / d u of vertex scaling: a change du of the conformal factors changes the
curvature by dk_i = sum_j w_ij (du_i - du_j). A weight is negative where the edge is not
Delaunay. Empty if a face violates the triangle inequality.
*/
inline std::vector<double> edge_conductances(const Intrinsic_triangulation& tri, const std::vector<double>& lengths)
{
  typedef Intrinsic_triangulation::Index Index;
  std::vector<double> w(tri.number_of_edges(), 0.0);
  for(Index f = 0; f < Index(tri.number_of_faces()); ++f) {
    double l[3];
    for(int c = 0; c < 3; ++c) l[c] = lengths[tri.edge(Intrinsic_triangulation::next(3 * f + Index(c)))];
    internal::Euclidean_triangle_angles a;
    if(!internal::euclidean_triangle_angles(l, a)) return std::vector<double>();
    // the edge of halfedge next(c) is opposite corner c
    for(int c = 0; c < 3; ++c) w[tri.edge(Intrinsic_triangulation::next(3 * f + Index(c)))] += 0.5 * a.cot[c];
  }
  return w;
}

/*!
\ingroup PkgRicciFlowRef
returns the curvature flow of the paper's equation (3) on every edge of `tri`: with the edge's
halfedge `tri.edge_halfedge(e)` from vertex i to vertex j, the flow from i to j is
w_ij (p_j - p_i), `w` the conductances (`edge_conductances()`) and `p` the potential, one value
per vertex. With p = dk = k_target - k, the velocity of the gradient flow du/dt = dk, it is the
rate at which curvature moves along the edge: dk_i/dt = -sum_j (flow from i to j).
*/
inline std::vector<double> curvature_edge_flow(const Intrinsic_triangulation& tri, const std::vector<double>& conductances,
                                               const std::vector<double>& potential)
{
  typedef Intrinsic_triangulation::Index Index;
  std::vector<double> q(tri.number_of_edges(), 0.0);
  for(Index e = 0; e < Index(q.size()); ++e) {
    const Index h = tri.edge_halfedge(e);
    q[e] = conductances[e] * (potential[tri.target(h)] - potential[tri.origin(h)]);
  }
  return q;
}

/*!
\ingroup PkgRicciFlowRef
returns the curvature that flowed along every edge of `tri` while the vertex-scaling metric
l_ij = exp((u_i + u_j) / 2) l0_ij went from `u_from` to `u_to` along the straight path
u(t) = u_from + t (u_to - u_from): the flow from i to j (the edge's halfedge from i to j) is
W_ij (du_j - du_i) with du = u_to - u_from and W_ij the mean of the conductance w_ij(u(t)) over
t in [0, 1]. Since dk_i/dt = sum_j w_ij(t) (du_i - du_j) along the path, the net inflow at every
vertex is exactly its curvature change k(u_to) - k(u_from) (a discrete conservation law), up to
the quadrature of W: `subintervals` pieces of 8-point Gauss-Legendre, whose error falls like the
16th power of the piece length while the triangles along the path stay away from degeneracy.

`l0` holds the lengths at u = 0, one per edge. Returns `Status::TRIANGLE_INEQUALITY_VIOLATED` if
a face violates the triangle inequality at a quadrature point (the path leaves the valid
metrics of `tri`: flips are needed, and the flow is not defined on this triangulation).
*/
inline Status curvature_flow_between(const Intrinsic_triangulation& tri, const std::vector<double>& l0,
                                     const std::vector<double>& u_from, const std::vector<double>& u_to,
                                     std::vector<double>& flow, std::size_t subintervals = 4)
{
  typedef Intrinsic_triangulation::Index Index;
  // 8-point Gauss-Legendre on [-1, 1]: nodes +-x_k, weights c_k
  static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static const double c[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const std::size_t ne = tri.number_of_edges();
  std::vector<double> mean_w(ne, 0.0), u(u_from.size()), l(ne);
  if(subintervals == 0) subintervals = 1;
  const double piece = 1.0 / double(subintervals);
  for(std::size_t s = 0; s < subintervals; ++s)
    for(int k = 0; k < 8; ++k) {
      const double node = k < 4 ? -x[k] : x[k - 4], weight = c[k % 4];
      const double t = piece * (double(s) + 0.5 * (node + 1));
      for(std::size_t v = 0; v < u.size(); ++v) u[v] = u_from[v] + t * (u_to[v] - u_from[v]);
      for(Index e = 0; e < Index(ne); ++e) {
        const Index h = tri.edge_halfedge(e);
        l[e] = std::exp(0.5 * (u[tri.origin(h)] + u[tri.target(h)])) * l0[e];
      }
      const std::vector<double> w = edge_conductances(tri, l);
      if(w.empty()) return Status::TRIANGLE_INEQUALITY_VIOLATED;
      for(std::size_t e = 0; e < ne; ++e) mean_w[e] += 0.5 * piece * weight * w[e];
    }
  std::vector<double> du(u_from.size());
  for(std::size_t v = 0; v < du.size(); ++v) du[v] = u_to[v] - u_from[v];
  flow = curvature_edge_flow(tri, mean_w, du);
  return Status::OK;
}

/*!
\ingroup PkgRicciFlowRef
returns the net inflow of the edge flow `flow` (one value per edge, positive from the origin of
`tri.edge_halfedge(e)` to its target) at every vertex: what arrives minus what leaves. For the
flows of `curvature_flow_between()` this is the curvature change of every vertex.
*/
inline std::vector<double> edge_flow_inflow(const Intrinsic_triangulation& tri, const std::vector<double>& flow)
{
  typedef Intrinsic_triangulation::Index Index;
  std::vector<double> in(tri.number_of_vertices(), 0.0);
  for(Index e = 0; e < Index(tri.number_of_edges()); ++e) {
    const Index h = tri.edge_halfedge(e);
    in[tri.target(h)] += flow[e];
    in[tri.origin(h)] -= flow[e];
  }
  return in;
}

/*!
\ingroup PkgRicciFlowRef
returns the gradient of the piecewise-linear function `f` (one value per vertex of `tri`) on
every face, in the coordinates of `corner_points` (one point per corner, that is per halfedge, of
`tri`: a planar layout or texture coordinates, `D` = 2, or vertex positions in space, `D` = 3).
The field points where `f` grows; the curvature flow of potential `f` runs along it. A degenerate
face gets the zero vector.
*/
template <std::size_t D>
std::vector<std::array<double, D> > face_gradients(const Intrinsic_triangulation& tri,
                                                   const std::vector<std::array<double, D> >& corner_points,
                                                   const std::vector<double>& f)
{
  typedef Intrinsic_triangulation::Index Index;
  std::vector<std::array<double, D> > g(tri.number_of_faces());
  for(Index t = 0; t < Index(g.size()); ++t) {
    const std::array<double, D>& p0 = corner_points[3 * t];
    std::array<double, D> a, b;
    for(std::size_t d = 0; d < D; ++d) { a[d] = corner_points[3 * t + 1][d] - p0[d]; b[d] = corner_points[3 * t + 2][d] - p0[d]; }
    const double fa = f[tri.origin(3 * t + 1)] - f[tri.origin(3 * t)], fb = f[tri.origin(3 * t + 2)] - f[tri.origin(3 * t)];
    // grad = alpha a + beta b with grad . a = fa, grad . b = fb (the Gram system)
    double aa = 0, ab = 0, bb = 0;
    for(std::size_t d = 0; d < D; ++d) { aa += a[d] * a[d]; ab += a[d] * b[d]; bb += b[d] * b[d]; }
    const double det = aa * bb - ab * ab;
    g[t].fill(0.0);
    if(!(det > 0) || !std::isfinite(det)) continue;
    const double alpha = (fa * bb - fb * ab) / det, beta = (fb * aa - fa * ab) / det;
    for(std::size_t d = 0; d < D; ++d) g[t][d] = alpha * a[d] + beta * b[d];
  }
  return g;
}

/*!
\ingroup PkgRicciFlowRef
returns, per corner (halfedge) of `tri`, the point of its vertex in `vertex_points` (one per
vertex): the corner form that `face_gradients()` and `level_lines()` take.
*/
template <std::size_t D>
std::vector<std::array<double, D> > corner_points_of(const Intrinsic_triangulation& tri,
                                                     const std::vector<std::array<double, D> >& vertex_points)
{
  std::vector<std::array<double, D> > c(tri.number_of_halfedges());
  for(Intrinsic_triangulation::Index h = 0; h < c.size(); ++h) c[h] = vertex_points[tri.origin(h)];
  return c;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_VISUAL_QUANTITIES_H
