// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The conformance test of a background geometry (a model of BackgroundGeometry: Hyperbolic_geometry,
// Spherical_geometry, and Euclidean_geometry when it exists) together with a conformal scheme,
// given to the checks as a per-face length law (`Face_law`: the three lengths of a face from the
// conformal factors of its corners, and their derivatives). Every check compares the model with
// something computed here by other means:
//
// - the per-face block d theta / d u against fourth-order central differences of the model's own
//   angles, in double (h = 2e-3 delta) and in binary128 (h = 1e-7 delta: truncation ~1e-28,
//   rounding ~1e-27), so that the double block is checked to its own rounding; delta is the
//   distance in u over which the face changes shape (difference_scale());
// - its symmetry: J_{m,m+1} of the face against J_{m+1,m} read from the mirrored face (corners
//   (0, 2, 1)), which the model computes by the other branch of its formula;
// - the sign of -J per face: eigenvalues of the symmetric 3x3 matrix (Jacobi, long double);
// - Gauss-Bonnet with area, sum K = 2 pi chi - curvature * A, on whole triangulations;
// - the vertex-scaling Hessian of a triangulation, assembled from the blocks (H_ij = -sum J^f_ij),
//   for the mesh-level checks (kernel, definiteness) of the test programs.
//
// A scheme is plugged in by a `Face_law` type with
//   void lengths(const FT u[3], FT l[3]) const;                       // l[m]: side m (opposite corner m)
//   void derivatives(const FT u[3], const FT l[3], Length_derivatives<FT>& d) const;
// `Vertex_scaling_law<G, FT>` below is the law of vertex scaling in the geometry G (p = the
// Ptolemy coordinate, p(l) = e^{(u_i + u_j)/2} p(l0)); circle packings add their own.

#ifndef RICCI_FLOW_GEOMETRY_CONFORMANCE_H
#define RICCI_FLOW_GEOMETRY_CONFORMANCE_H

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/internal/extended_precision.h>
#include <CGAL/Ricci_flow/internal/geometry/geometry_types.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace geometry_conformance {

namespace RF = CGAL::Ricci_flow;
namespace RFI = CGAL::Ricci_flow::internal;
typedef RFI::Quad Quad;
typedef RF::Intrinsic_triangulation Itr;
typedef Itr::Index Index;

inline double dbl(double x) { return x; }
inline double dbl(const Quad& x) { return x.convert_to<double>(); }
inline long double ldbl(double x) { return x; }
inline long double ldbl(const Quad& x) { return x.convert_to<long double>(); }

/// vertex scaling in the geometry G: the Ptolemy coordinate of side m scales with
/// e^{(u_p + u_q)/2} (p, q the corners at its ends); d l / d u at either end is l/2 (E),
/// tanh(l/2) (H), tan(l/2) (S)
template <class G, class FT>
struct Vertex_scaling_law
{
  FT p0[3]; // Ptolemy coordinates of the base lengths

  Vertex_scaling_law() {}
  explicit Vertex_scaling_law(const FT l0[3]) { for(int m = 0; m < 3; ++m) p0[m] = G::ptolemy_coordinate(l0[m]); }
  template <class FT2>
  explicit Vertex_scaling_law(const Vertex_scaling_law<G, FT2>& o) { for(int m = 0; m < 3; ++m) p0[m] = FT(o.p0[m]); }

  void lengths(const FT u[3], FT l[3]) const
  {
    using std::exp;
    for(int m = 0; m < 3; ++m) l[m] = G::length_from_ptolemy(FT(exp((u[(m + 1) % 3] + u[(m + 2) % 3]) / FT(2)) * p0[m]));
  }
  static FT derivative(const FT& l)
  {
    using std::tanh;
    using std::tan;
    if(G::curvature < 0) return tanh(l / FT(2));
    if(G::curvature > 0) return tan(l / FT(2));
    return l / FT(2);
  }
  void derivatives(const FT /*u*/[3], const FT l[3], RF::Length_derivatives<FT>& d) const
  {
    for(int m = 0; m < 3; ++m) d.d[m][0] = d.d[m][1] = derivative(l[m]);
  }
  /// the law of the mirrored face (corners 0, 2, 1; sides 0, 2, 1)
  Vertex_scaling_law mirrored() const { Vertex_scaling_law r; r.p0[0] = p0[0]; r.p0[1] = p0[2]; r.p0[2] = p0[1]; return r; }
};

/// the model's angles of the face of `law` at `u`; false if the face is not valid
template <class G, class Law, class FT>
bool angles_at(const Law& law, const FT u[3], FT theta[3])
{
  FT l[3];
  law.lengths(u, l);
  if(!G::is_valid_triangle(l[0], l[1], l[2])) return false;
  RF::Triangle<FT> t;
  if(!G::triangle(l, t)) return false;
  for(int m = 0; m < 3; ++m) theta[m] = t.angle[m];
  return true;
}

/// the model's block at `u` as a full 3x3 matrix J[a][b] = d theta_a / d u_b (the lower triangle
/// from the symmetry the model asserts)
template <class G, class Law, class FT>
bool model_block(const Law& law, const FT u[3], FT J[3][3])
{
  FT l[3];
  law.lengths(u, l);
  if(!G::is_valid_triangle(l[0], l[1], l[2])) return false;
  RF::Triangle<FT> t;
  if(!G::triangle(l, t)) return false;
  RF::Length_derivatives<FT> d;
  law.derivatives(u, l, d);
  RF::Face_block<FT> b;
  G::angle_block(l, t, d, b);
  for(int m = 0; m < 3; ++m) {
    J[m][m] = b.diag[m];
    J[m][(m + 1) % 3] = b.off[m];
    J[(m + 1) % 3][m] = b.off[m];
  }
  return true;
}

/// fourth-order central differences of the model's angles: D[a][b] = d theta_a / d u_b
template <class G, class Law, class FT>
bool difference_block(const Law& law, const FT u[3], const FT& h, FT D[3][3])
{
  for(int b = 0; b < 3; ++b) {
    FT th[4][3];
    const int steps[4] = {2, 1, -1, -2};
    for(int s = 0; s < 4; ++s) {
      FT v[3] = {u[0], u[1], u[2]};
      v[b] += FT(steps[s]) * h;
      if(!angles_at<G>(law, v, th[s])) return false;
    }
    for(int a = 0; a < 3; ++a) D[a][b] = (-th[0][a] + FT(8) * th[1][a] - FT(8) * th[2][a] + th[3][a]) / (FT(12) * h);
  }
  return true;
}

/// max_ab |A_ab - B_ab| / max_ab |B_ab|
template <class FT, class FT2>
double block_relative_error(const FT A[3][3], const FT2 B[3][3])
{
  long double num = 0, den = 0;
  for(int a = 0; a < 3; ++a)
    for(int b = 0; b < 3; ++b) {
      num = (std::max)(num, std::abs(ldbl(A[a][b]) - ldbl(B[a][b])));
      den = (std::max)(den, std::abs(ldbl(B[a][b])));
    }
  return double(num / den);
}

/// the same in binary128 (for errors below long double's resolution)
template <class FT>
Quad block_relative_error_quad(const FT A[3][3], const Quad B[3][3])
{
  Quad num = 0, den = 0;
  for(int a = 0; a < 3; ++a)
    for(int b = 0; b < 3; ++b) {
      num = (std::max)(num, Quad(abs(Quad(A[a][b]) - B[a][b])));
      den = (std::max)(den, Quad(abs(B[a][b])));
    }
  return num / den;
}

/// eigenvalues of a symmetric 3x3 matrix (cyclic Jacobi), ascending
inline std::array<long double, 3> symmetric_eigenvalues(long double M[3][3])
{
  long double A[3][3];
  for(int i = 0; i < 3; ++i) for(int j = 0; j < 3; ++j) A[i][j] = M[i][j];
  for(int sweep = 0; sweep < 60; ++sweep) {
    long double off = 0;
    for(int i = 0; i < 3; ++i) for(int j = i + 1; j < 3; ++j) off += A[i][j] * A[i][j];
    if(off < 1e-60L) break;
    for(int p = 0; p < 3; ++p)
      for(int q = p + 1; q < 3; ++q) {
        if(A[p][q] == 0) continue;
        const long double th = (A[q][q] - A[p][p]) / (2 * A[p][q]);
        const long double t = (th >= 0 ? 1 : -1) / (std::abs(th) + std::sqrt(th * th + 1));
        const long double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for(int k = 0; k < 3; ++k) { // columns p, q
          const long double akp = A[k][p], akq = A[k][q];
          A[k][p] = c * akp - s * akq; A[k][q] = s * akp + c * akq;
        }
        for(int k = 0; k < 3; ++k) { // rows p, q
          const long double apk = A[p][k], aqk = A[q][k];
          A[p][k] = c * apk - s * aqk; A[q][k] = s * apk + c * aqk;
        }
      }
  }
  std::array<long double, 3> e = {{A[0][0], A[1][1], A[2][2]}};
  std::sort(e.begin(), e.end());
  return e;
}

/// the scale of the difference steps of a face: delta = min_a min(theta_a, pi - theta_a) /
/// sum_b |J_ab|, at most 1 (see check_face_block)
template <class G, class Law, class FT>
double difference_scale(const Law& law, const FT u[3], const FT J[3][3])
{
  FT theta[3];
  if(!angles_at<G>(law, u, theta)) return 1;
  const long double pi = 3.14159265358979323846264338327950288L;
  long double delta = 1;
  for(int a = 0; a < 3; ++a) {
    long double rate = 0;
    for(int b = 0; b < 3; ++b) rate += std::abs(ldbl(J[a][b]));
    const long double room = (std::min)(ldbl(theta[a]), pi - ldbl(theta[a]));
    if(rate > 0) delta = (std::min)(delta, room / rate);
  }
  return double(delta);
}

/// the relative error of the model's block against double fourth-order differences with the
/// step 2e-3 delta; false if a face is not valid
template <class G, class Law>
bool double_difference_error(const Law& law, const double u[3], double& err)
{
  double J[3][3], D[3][3];
  if(!model_block<G>(law, u, J)) return false;
  if(!difference_block<G>(law, u, 2e-3 * difference_scale<G>(law, u, J), D)) return false;
  err = block_relative_error(J, D);
  return true;
}

/// what the block checks of one face measured
struct Block_figures
{
  double fd_double = 0;      ///< block vs double fourth-order differences (h = 2e-3 delta)
  double fd_quad = 0;        ///< block vs binary128 fourth-order differences (h = 1e-7 delta)
  double symmetry = 0;       ///< |J_{m,m+1} - J_{m+1,m} (mirrored face)| / max |J|
  long double min_eigen = 0; ///< smallest eigenvalue of -J, relative to the largest |eigenvalue|
  long double max_eigen = 0; ///< largest eigenvalue of -J, relative likewise
  long double scale_mode = 0;///< 1^T (-J) 1 relative to the largest |eigenvalue|
};

/// the block checks of one face: `law` in the model's number type FT, `law_d` the same law in
/// double (for the double differences) and `oracle` in binary128; false if the face (or a
/// shifted one of the differences) is not valid
template <class G, class Law, class DoubleLaw, class OracleLaw, class FT>
bool check_face_block(const Law& law, const DoubleLaw& law_d, const OracleLaw& oracle, const FT u[3], Block_figures& fig)
{
  FT J[3][3];
  if(!model_block<G>(law, u, J)) return false;
  // the steps scale with the distance in u at which the face changes shape: the smallest angle
  // (or angle deficit to pi) over the rate at which the block moves it, delta = min_a
  // min(theta_a, pi - theta_a) / sum_b |J_ab| (at most 1); the truncation error is (h/delta)^4
  // times a moderate constant, the rounding error eps/h
  const double delta = difference_scale<G>(law, u, J);
  {
    const double ud[3] = {dbl(u[0]), dbl(u[1]), dbl(u[2])};
    double D[3][3];
    if(!difference_block<G>(law_d, ud, 2e-3 * delta, D)) return false;
    fig.fd_double = block_relative_error(J, D);
  }
  {
    const Quad uq[3] = {Quad(u[0]), Quad(u[1]), Quad(u[2])};
    Quad D[3][3];
    if(!difference_block<G>(oracle, uq, Quad(1e-7 * delta), D)) return false;
    fig.fd_quad = dbl(block_relative_error_quad(J, D));
  }
  {
    // the mirrored face: corners (0, 2, 1); its off[0] = J_{0,2}, off[1] = J_{2,1}, off[2] = J_{1,0}
    const Law mir = law.mirrored();
    const FT um[3] = {u[0], u[2], u[1]};
    FT M[3][3];
    if(!model_block<G>(mir, um, M)) return false;
    // M[a][b] in mirrored labels; mirrored label k is original corner perm[k]
    const int perm[3] = {0, 2, 1};
    long double num = 0, den = 0;
    for(int a = 0; a < 3; ++a)
      for(int b = 0; b < 3; ++b) {
        num = (std::max)(num, std::abs(ldbl(M[a][b]) - ldbl(J[perm[a]][perm[b]])));
        den = (std::max)(den, std::abs(ldbl(J[a][b])));
      }
    fig.symmetry = double(num / den);
  }
  {
    long double N[3][3];
    for(int a = 0; a < 3; ++a) for(int b = 0; b < 3; ++b) N[a][b] = -ldbl(J[a][b]);
    const std::array<long double, 3> e = symmetric_eigenvalues(N);
    const long double big = (std::max)(std::abs(e[0]), std::abs(e[2]));
    fig.min_eigen = e[0] / big;
    fig.max_eigen = e[2] / big;
    long double s = 0;
    for(int a = 0; a < 3; ++a) for(int b = 0; b < 3; ++b) s += N[a][b];
    fig.scale_mode = s / big;
  }
  return true;
}

/// side lengths of face f (side m = the edge of halfedge next(3f + m), opposite corner m)
template <class FT>
void face_lengths(const Itr& itr, const std::vector<FT>& lengths, Index f, FT l[3])
{
  for(int m = 0; m < 3; ++m) l[m] = lengths[itr.edge(Itr::next(3 * f + Index(m)))];
}

/// curvatures (2 pi or pi minus the angle sums) and the total area (the model's area of every
/// face); false if a face is not valid
template <class G, class FT>
bool curvatures_and_area(const Itr& itr, const std::vector<FT>& lengths, std::vector<FT>& K, FT& area)
{
  const FT pi = RFI::pi_of<FT>();
  K.assign(itr.number_of_vertices(), FT(0));
  area = 0;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) K[v] = itr.is_boundary_vertex(v) ? pi : FT(2) * pi;
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    FT l[3];
    face_lengths(itr, lengths, f, l);
    if(!G::is_valid_triangle(l[0], l[1], l[2])) return false;
    RF::Triangle<FT> t;
    if(!G::triangle(l, t)) return false;
    for(int m = 0; m < 3; ++m) K[itr.origin(3 * f + Index(m))] -= t.angle[m];
    area += t.area;
  }
  return true;
}

/// the Euler characteristic V - E + F
inline long euler_characteristic(const Itr& itr)
{
  return long(itr.number_of_vertices()) - long(itr.number_of_edges()) + long(itr.number_of_faces());
}

/// Gauss-Bonnet with area: |sum K - (2 pi chi - curvature A)| relative to 2 pi F (the scale of
/// the angle sums); negative if a face is not valid
template <class G, class FT>
double gauss_bonnet_residual(const Itr& itr, const std::vector<FT>& lengths, FT* area_out = nullptr)
{
  std::vector<FT> K;
  FT area;
  if(!curvatures_and_area<G>(itr, lengths, K, area)) return -1;
  FT sum = 0;
  for(const FT& k : K) sum += k;
  const FT pi = RFI::pi_of<FT>();
  const FT expected = FT(2) * pi * FT(euler_characteristic(itr)) - FT(G::curvature) * area;
  if(area_out) *area_out = area;
  using std::abs;
  return dbl(FT(abs(FT(sum - expected)) / (FT(2) * pi * FT(itr.number_of_faces()))));
}

/// the vertex-scaling Hessian H = dK/du = -sum_f J^f of the metric `lengths` (at u = 0), from the
/// model's blocks; false if a face is not valid
template <class G>
bool vertex_scaling_hessian(const Itr& itr, const std::vector<double>& lengths, Eigen::SparseMatrix<double>& H)
{
  std::vector<Eigen::Triplet<double> > trip;
  trip.reserve(9 * itr.number_of_faces());
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    double l[3];
    face_lengths(itr, lengths, f, l);
    const Vertex_scaling_law<G, double> law(l);
    const double u[3] = {0, 0, 0};
    double J[3][3];
    if(!model_block<G>(law, u, J)) return false;
    for(int a = 0; a < 3; ++a)
      for(int b = 0; b < 3; ++b)
        trip.emplace_back(int(itr.origin(3 * f + Index(a))), int(itr.origin(3 * f + Index(b))), -J[a][b]);
  }
  const int n = int(itr.number_of_vertices());
  H.resize(n, n);
  H.setFromTriplets(trip.begin(), trip.end());
  return true;
}

} // namespace geometry_conformance

#endif // RICCI_FLOW_GEOMETRY_CONFORMANCE_H
