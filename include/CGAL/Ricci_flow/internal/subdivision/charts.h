// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_CHARTS_H
#define CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_CHARTS_H

/// \file internal/subdivision/charts.h
/// The Euclidean charts of the common subdivision (`common_subdivision.h`): signed areas,
/// triangles laid out from their lengths, barycentric coordinates in a face's chart, the 3 x 3
/// projective maps between barycentric coordinates, and a point's coordinates moved onto an edge.

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// twice the signed area of the triangle (a, b, c) in a chart (positive: counterclockwise)
inline double orient2(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c)
{ return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]); }

/// the apex of the triangle on the left of p->q whose sides from p and q have the lengths d_pa, d_qa
inline std::array<double, 2> apex_position(const std::array<double, 2>& p, const std::array<double, 2>& q, double d_pa, double d_qa)
{
  const double dx = q[0] - p[0], dy = q[1] - p[1], d = std::sqrt(dx * dx + dy * dy);
  const double x = (d_pa * d_pa - d_qa * d_qa + d * d) / (2 * d);
  const double y = std::sqrt((std::max)(0.0, d_pa * d_pa - x * x));
  return { { p[0] + (x * dx - y * dy) / d, p[1] + (x * dy + y * dx) / d } };
}

/// the chart of face f of `t`: corner 0 at the origin, corner 1 on the positive x axis
inline std::array<std::array<double, 2>, 3> face_chart(const Intrinsic_triangulation& t, Intrinsic_triangulation::Index f)
{
  const double a = t.length(t.edge(3 * f)), b = t.length(t.edge(3 * f + 1)), c = t.length(t.edge(3 * f + 2));
  const double x = (a * a + c * c - b * b) / (2 * a);
  const double y = std::sqrt((std::max)(0.0, c * c - x * x));
  return { { { { 0, 0 } }, { { a, 0 } }, { { x, y } } } };
}
inline std::array<double, 2> chart_point(const std::array<std::array<double, 2>, 3>& q, const std::array<double, 3>& b)
{ return { { b[0] * q[0][0] + b[1] * q[1][0] + b[2] * q[2][0], b[0] * q[0][1] + b[1] * q[1][1] + b[2] * q[2][1] } }; }

/// 3 x 3 matrices, row-major: the projective maps between barycentric coordinates (homogeneous)
typedef std::array<double, 9> Mat3;
inline Mat3 mat3_mul(const Mat3& a, const Mat3& b)
{
  Mat3 r;
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j) r[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
  return r;
}
/// the adjugate: the inverse up to a factor (enough for a projective map)
inline Mat3 mat3_adjugate(const Mat3& m)
{
  return { { m[4] * m[8] - m[5] * m[7], m[2] * m[7] - m[1] * m[8], m[1] * m[5] - m[2] * m[4],
             m[5] * m[6] - m[3] * m[8], m[0] * m[8] - m[2] * m[6], m[2] * m[3] - m[0] * m[5],
             m[3] * m[7] - m[4] * m[6], m[1] * m[6] - m[0] * m[7], m[0] * m[4] - m[1] * m[3] } };
}
/// the barycentric coordinates m b, normalised to sum 1
inline std::array<double, 3> apply_projective(const Mat3& m, const std::array<double, 3>& b)
{
  std::array<double, 3> r;
  double s = 0;
  for(int j = 0; j < 3; ++j) { r[j] = m[3 * j] * b[0] + m[3 * j + 1] * b[1] + m[3 * j + 2] * b[2]; s += r[j]; }
  for(int j = 0; j < 3; ++j) r[j] /= s;
  return r;
}
/// barycentric coordinates -> homogeneous chart coordinates (x, y, 1) of a triangle's corners q
inline Mat3 chart_matrix(const std::array<std::array<double, 2>, 3>& q)
{ return { { q[0][0], q[1][0], q[2][0], q[0][1], q[1][1], q[2][1], 1, 1, 1 } }; }

/// the coordinates `b` in face `f` of `tr` of a point of edge `e` (a side of f), rewritten in
/// face(tr.edge_halfedge(e)) exactly on e (the side's opposite coordinate 0); false if e is not a side of f
inline bool onto_edge(const Intrinsic_triangulation& tr, Intrinsic_triangulation::Index& f, std::array<double, 3>& b,
                      Intrinsic_triangulation::Index e)
{
  typedef Intrinsic_triangulation Itr;
  int side = -1;
  for(int k = 0; k < 3; ++k)
    if(tr.edge(Itr::halfedge(f, k)) == e && (side < 0 || b[(k + 2) % 3] < b[(side + 2) % 3])) side = k;
  if(side < 0) return false;
  const Itr::Index S = Itr::halfedge(f, side), H = tr.edge_halfedge(e);
  double wo = (std::max)(0.0, b[S % 3]), wt = (std::max)(0.0, b[(S + 1) % 3]); // origin(S), target(S)
  const double sum = wo + wt;
  wo /= sum; wt /= sum;
  b = { { 0, 0, 0 } };
  if(S == H) { b[H % 3] = wo; b[(H + 1) % 3] = wt; }
  else { b[H % 3] = wt; b[(H + 1) % 3] = wo; } // S = twin(H) runs backwards
  f = Itr::face(H);
  return true;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_CHARTS_H
