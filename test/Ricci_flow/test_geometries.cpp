// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The models of BackgroundGeometry against their model spaces. The Euclidean model:
//  - euclidean_triangle: triangle() reproduces Kahan's angles, cotangents and 4A bit for bit
//    (internal::euclidean_triangle_angles, the flow's arithmetic), the angles of a triangle laid
//    out by coordinates to 1e-14, cos and g against their definitions, the area against Heron's
//    formula in long double;
//  - euclidean_block: angle_block() against fourth-order central differences of the angles in u
//    (vertex scaling, l = exp((u_i + u_j)/2) l0) to 1e-6 relative, its symmetry, rows summing to 0 (the
//    scale gauge), and the half-cotangent form that the flow assembles;
//  - euclidean_flips: ptolemy_coordinate() is the identity, isometric_flip_length() equals the
//    distance of the two apexes laid out by coordinates and is bit-identical to
//    internal::euclidean_flip_length(), refuses non-convex quads;
//  - euclidean_frames: root_frame/advance/turn reproduce a triangle's side lengths and the
//    orientation predicate agrees with the sign of the coordinates' determinant;
//  - gauss_bonnet and geometry_name;
//  - statuses: every Status from OK to the last (CONSISTENCY_CHECK_FAILED, appended after
//    INTERNAL_ERROR) has its own name and message, and pi in its three forms is the double nearest
//    to pi (and its exact double and half).
//
// Tests of the background geometries Hyperbolic_geometry and Spherical_geometry (models of
// BackgroundGeometry), the exact predicates of the Poincare disk and of the sphere, the SU(1,1)
// and SO(3) frames, and the Poincare-disk layout. Each fact is checked against an oracle
// computed here by other means:
// - faces: validity decided exactly at the borderline (the triangle inequalities and, for the
//   sphere, the perimeter 2 pi), angles and areas against triangles placed in the model spaces;
// - the conformance header (include/geometry_conformance.h) for vertex scaling in H and S, in
//   double and binary128: the per-face blocks against fourth-order differences (double and
//   binary128), their symmetry, the sign of -J (H: positive definite; S: the scale mode negative);
// - Gauss-Bonnet with area on closed triangulations (chi = 2, 0) and disks; the round sphere (K =
//   0, area 4 pi, the Hessian kernel x, y, z); gauss_bonnet() on admissible and inadmissible targets;
// - Ptolemy's relation on quadrilaterals inscribed in circles and horocycles (H) and in circles of
//   the sphere (S), and the isometric flip against the distance of the model-space points;
// - frames: triangles and regular polygons closed by advancing and turning, long chains undone;
// - the orientation predicate of the disk against an exact rational oracle (a Moebius map of the
//   disk with rational coefficients sending one vertex to 0, where geodesics are diameters), on
//   random, near-degenerate, collinear, ideal and rational on-circle triples, the counterexample
//   to "positive iff the Euclidean triangle is", and the count of disagreements with it; the
//   sphere's against the gnomonic projection; geodesic segment intersections against CGAL's exact
//   segment intersection of the Klein chords;
// - the layout: a Klein-grid geodesic triangulation of a region of H^2, laid out again from its
//   lengths, reproduces the positions up to a disk automorphism (normalised here independently)
//   in double and binary128, with and without a cut; folded layouts (cone angle above 2 pi, a
//   spiral strip) are detected; geodesic_arc() against the circle's defining properties.
// - hyperbolic circle packings (internal/geometry/circle_packing_laws.h): the unified
//   (eps, eta) law against MATH_flow's cosh form in binary128, conformance of H x {Thurston,
//   tangential, inversive distance, virtual radius} and S x {Thurston, tangential} (the spherical
//   law against cos l = cos g_i cos g_j - eta sin g_i sin g_j), the tangential closed forms, faces with one
//   or two ideal (horocyclic) corners against finite faces whose ideal circles have radius 60 and
//   against differences; flowers and hexagonal disks (with two ears) packed maximally by a
//   Newton iteration written here, laid out in the disk (internal/layout/packing_disk_layout.h):
//   area (m - 2) pi, the inversive distance eta between every two adjacent drawn circles.
// `--part corpus`: the genus >= 2 meshes of ../shared/meshes/genus2plus with the hyperbolic
// metric of their Euclidean class (sinh(l/2) = c l_E/2) and a spherical one (sin(l/2) = c l_E/2):
// every face valid, Gauss-Bonnet with area, the blocks on every face, and the vertex-scaling
// Hessian positive definite (H); a Newton flow to K = 0 written here on the model's angles and
// blocks (no flips) converges quadratically on four of them, with the L'Huilier area 4 pi (g - 1)
// to 5e-12; the three that need flips are expected limitations.

#include <CGAL/Ricci_flow/Background_geometry.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/Hyperbolic_geometry.h>
#include <CGAL/Ricci_flow/Spherical_geometry.h>
#include <CGAL/Ricci_flow/layout_poincare_disk.h>
#include <CGAL/Ricci_flow/internal/geometry/circle_packing_laws.h>
#include <CGAL/Ricci_flow/internal/layout/packing_disk_layout.h>
#include <CGAL/Ricci_flow/make_intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>

#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/Eigenvalues>

#include "geometry_conformance.h"
#include "ricci_flow_test.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace RF = CGAL::Ricci_flow;
typedef RF::Euclidean_geometry E;

// ---------------------------------------------------------------------------------------------
// The Euclidean model
// ---------------------------------------------------------------------------------------------


namespace {

// a random triangle by its coordinates (corner m at p[m]); side m opposite corner m
struct Planar_triangle
{
  double p[3][2];
  double l[3];
};

Planar_triangle random_triangle(std::mt19937& g, double thinness, double min_det = 1e-3)
{
  std::uniform_real_distribution<double> u(-1, 1);
  Planar_triangle t;
  for(;;) {
    for(int m = 0; m < 3; ++m) { t.p[m][0] = u(g); t.p[m][1] = thinness * u(g); }
    const double det = (t.p[1][0] - t.p[0][0]) * (t.p[2][1] - t.p[0][1]) - (t.p[1][1] - t.p[0][1]) * (t.p[2][0] - t.p[0][0]);
    if(det > min_det * thinness) break;
  }
  for(int m = 0; m < 3; ++m) {
    const int a = (m + 1) % 3, b = (m + 2) % 3;
    t.l[m] = std::hypot(t.p[a][0] - t.p[b][0], t.p[a][1] - t.p[b][1]);
  }
  return t;
}

double corner_angle(const Planar_triangle& t, int m)
{
  const int a = (m + 1) % 3, b = (m + 2) % 3;
  const long double ax = t.p[a][0] - t.p[m][0], ay = t.p[a][1] - t.p[m][1], bx = t.p[b][0] - t.p[m][0], by = t.p[b][1] - t.p[m][1];
  return double(std::atan2(std::abs(ax * by - ay * bx), ax * bx + ay * by));
}

void euclidean_triangle()
{
  std::mt19937 g(7);
  double worst_angle = 0, worst_area = 0, worst_cos = 0, worst_g = 0;
  bool identical = true;
  for(int n = 0; n < 2000; ++n) {
    const Planar_triangle p = random_triangle(g, n % 2 ? 1.0 : 0.05);
    RF::Triangle<double> t = {};
    RF_CHECK(E::triangle(p.l, t));
    RF::internal::Euclidean_triangle_angles k;
    RF::internal::euclidean_triangle_angles(p.l, k);
    for(int m = 0; m < 3; ++m) identical = identical && t.angle[m] == k.angle[m] && t.cot[m] == k.cot[m];
    identical = identical && t.four_area == k.four_area;
    const long double s = 0.5L * ((long double)p.l[0] + p.l[1] + p.l[2]);
    const long double heron = std::sqrt(s * (s - p.l[0]) * (s - p.l[1]) * (s - p.l[2]));
    worst_area = std::max(worst_area, double(std::abs(t.area - heron) / heron));
    for(int m = 0; m < 3; ++m) {
      const int a = (m + 1) % 3, b = (m + 2) % 3;
      worst_angle = std::max(worst_angle, std::abs(t.angle[m] - corner_angle(p, m)));
      worst_cos = std::max(worst_cos, std::abs(t.cos[m] - std::cos(t.angle[m])));
      const double gm = p.l[m] / (p.l[a] * p.l[b] * std::sin(t.angle[m]));
      worst_g = std::max(worst_g, std::abs(t.g[m] - gm) / gm);
    }
  }
  RF_CHECK_MSG(identical, "triangle() must reproduce euclidean_triangle_angles() bit for bit");
  // (the lengths are the coordinates' distances rounded to double; near-degenerate faces amplify
  // that rounding in the angles: the bound is the conditioning, not the formula)
  RF_CHECK_LE(worst_angle, 1e-11);
  RF_CHECK_LE(worst_area, 1e-12);
  RF_CHECK_LE(worst_cos, 0.0);
  RF_CHECK_LE(worst_g, 1e-12);
  std::printf("   angles %.2g rad, area %.2g, g %.2g relative\n", worst_angle, worst_area, worst_g);
  // not a triangle
  const double bad[3] = {1.0, 2.0, 3.0};
  RF::Triangle<double> t = {};
  RF_CHECK(!E::triangle(bad, t));
  RF_CHECK(!E::is_valid_triangle(1.0, 2.0, 3.0));
  RF_CHECK(E::is_valid_triangle(1.0, 2.0, 2.999999999999));
  RF_CHECK(E::is_valid_triangle(RF::internal::Quad(1), RF::internal::Quad(2), RF::internal::Quad("2.9999999999999999999999999")));
}

// the angles of the face with vertex scaling u at its corners
void vs_angles(const double l0[3], const double u[3], double theta[3])
{
  double l[3];
  for(int m = 0; m < 3; ++m) l[m] = std::exp(0.5 * (u[(m + 1) % 3] + u[(m + 2) % 3])) * l0[m];
  RF::Triangle<double> t = {};
  E::triangle(l, t);
  for(int m = 0; m < 3; ++m) theta[m] = t.angle[m];
}

void euclidean_block()
{
  std::mt19937 g(11);
  double worst_fd = 0, worst_sym = 0, worst_row = 0, worst_cot = 0;
  for(int n = 0; n < 500; ++n) {
    const Planar_triangle p = random_triangle(g, n % 2 ? 1.0 : 0.5, 0.2); // (central differences need a margin)
    RF::Triangle<double> t = {};
    E::triangle(p.l, t);
    RF::Length_derivatives<double> dl = {};
    for(int m = 0; m < 3; ++m) dl.d[m][0] = dl.d[m][1] = 0.5 * p.l[m];
    RF::Face_block<double> b = {};
    E::angle_block(p.l, t, dl, b);
    // J[a][c] = d theta_a / du_c by fourth-order central differences
    double J[3][3];
    const double h = 1e-5;
    for(int c = 0; c < 3; ++c) {
      double t2[4][3];
      const double steps[4] = {2 * h, h, -h, -2 * h};
      for(int s = 0; s < 4; ++s) {
        double uc[3] = {0, 0, 0};
        uc[c] = steps[s];
        vs_angles(p.l, uc, t2[s]);
      }
      for(int a = 0; a < 3; ++a) J[a][c] = (-t2[0][a] + 8 * t2[1][a] - 8 * t2[2][a] + t2[3][a]) / (12 * h);
    }
    double scale = 0;
    for(int a = 0; a < 3; ++a) for(int c = 0; c < 3; ++c) scale = std::max(scale, std::abs(J[a][c]));
    for(int m = 0; m < 3; ++m) {
      const int a = (m + 1) % 3, c = (m + 2) % 3;
      worst_fd = std::max(worst_fd, std::abs(b.off[m] - J[m][a]) / scale);
      worst_fd = std::max(worst_fd, std::abs(b.off[m] - J[a][m]) / scale);
      worst_fd = std::max(worst_fd, std::abs(b.diag[m] - J[m][m]) / scale);
      worst_sym = std::max(worst_sym, std::abs(J[m][a] - J[a][m]) / scale);
      // rows sum to 0: d theta_m/du_m + d theta_m/du_{m+1} + d theta_m/du_{m+2} (= off[m] and off[m+2])
      worst_row = std::max(worst_row, std::abs(b.diag[m] + b.off[m] + b.off[c]) / scale);
      // the half-cotangent form: d theta_m / du_{m+1} = cot(theta_{m+2}) / 2
      worst_cot = std::max(worst_cot, std::abs(b.off[m] - 0.5 * t.cot[c]) / scale);
    }
  }
  RF_CHECK_LE(worst_fd, 1e-6);
  RF_CHECK_LE(worst_sym, 1e-6);
  RF_CHECK_LE(worst_row, 1e-13);
  RF_CHECK_LE(worst_cot, 1e-13);
  std::printf("   block vs central differences %.2g, rows %.2g, half-cotangent %.2g (relative to the block)\n", worst_fd, worst_row,
              worst_cot);
}

void euclidean_flips()
{
  std::mt19937 g(3);
  std::uniform_real_distribution<double> u(-1, 1);
  RF_CHECK(E::ptolemy_coordinate(0.375) == 0.375 && E::length_from_ptolemy(0.375) == 0.375);
  double worst = 0;
  int convex = 0, refused = 0;
  bool identical = true;
  for(int n = 0; n < 2000; ++n) {
    // i = (0, 0), j = (1, 0), k above, l below
    const double k[2] = {0.5 + u(g), 0.05 + std::abs(u(g))}, l[2] = {0.5 + u(g), -0.05 - std::abs(u(g))};
    const double q[5] = {std::hypot(k[0], k[1]), std::hypot(k[0] - 1, k[1]), std::hypot(l[0], l[1]), std::hypot(l[0] - 1, l[1]), 1.0};
    const double d = E::isometric_flip_length(q);
    identical = identical && d == RF::internal::euclidean_flip_length(q);
    const double cross = (k[0] * (-l[1]) + l[0] * k[1]) / (k[1] - l[1]);
    if(cross > 1e-9 && cross < 1 - 1e-9) {
      ++convex;
      worst = std::max(worst, std::abs(d - std::hypot(k[0] - l[0], k[1] - l[1])) / d);
    } else if(cross < -1e-9 || cross > 1 + 1e-9) {
      ++refused;
      RF_CHECK(d < 0);
    }
  }
  RF_CHECK_MSG(identical, "isometric_flip_length() must be euclidean_flip_length() bit for bit");
  RF_CHECK(convex > 100 && refused > 100);
  RF_CHECK_LE(worst, 1e-13);
  std::printf("   %d convex quads (flip length to %.2g relative), %d refused\n", convex, worst, refused);
}

void euclidean_frames()
{
  std::mt19937 g(5);
  double worst = 0;
  int agree = 0;
  for(int n = 0; n < 500; ++n) {
    const Planar_triangle p = random_triangle(g, 1.0);
    RF::Triangle<double> t = {};
    E::triangle(p.l, t);
    // corner 0 at the root, side 2 (corner 0 to 1) along +x, side 1 (corner 0 to 2) turned by angle 0
    const E::Frame<double> f0 = E::root_frame<double>();
    const E::Point<double> a = E::origin(f0), b = E::origin(E::advance(f0, p.l[2])),
                           c = E::origin(E::advance(E::turn(f0, t.angle[0]), p.l[1]));
    worst = std::max(worst, std::abs(E::distance(b, c) - p.l[0]) / p.l[0]);
    worst = std::max(worst, std::abs(E::distance(a, b) - p.l[2]) / p.l[2]);
    agree += E::orientation(a, b, c) == CGAL::LEFT_TURN && E::orientation(a, c, b) == CGAL::RIGHT_TURN;
  }
  RF_CHECK_LE(worst, 1e-14);
  RF_CHECK(agree == 500);
  const E::Point<double> x = {{0.0, 0.0}}, y = {{1.0, 1.0}}, z = {{3.0, 3.0}};
  RF_CHECK(E::orientation(x, y, z) == CGAL::COLLINEAR);
  const E::Point<RF::internal::Quad> qx = {{0, 0}}, qy = {{1, 0}}, qz = {{0, RF::internal::Quad("1e-30")}};
  RF_CHECK(E::orientation(qx, qy, qz) == CGAL::LEFT_TURN);
  const E::Frame<double> turned = E::turn(E::root_frame<double>(), 7.0);
  RF_CHECK(turned.direction >= -RF::internal::pi_of<double>() && turned.direction <= RF::internal::pi_of<double>());
}

void gauss_bonnet_and_names()
{
  const double two_pi = RF::internal::two_pi_of<double>();
  RF_CHECK(E::gauss_bonnet(two_pi, 1, 1e-12).ok);
  RF_CHECK(!E::gauss_bonnet(two_pi + 1e-9, 1, 1e-12).ok);
  RF_CHECK(E::gauss_bonnet(2 * two_pi, 2, 1e-12).ok && E::gauss_bonnet(2 * two_pi, 2, 1e-12).implied_area == 0);
  RF_CHECK(RF::internal::pi_of<double>() == 3.141592653589793);
  RF_CHECK(RF::internal::half_pi_of<double>() == 0.5 * 3.141592653589793);
  RF_CHECK(std::string(RF::geometry_name(RF::Geometry::EUCLIDEAN)) == "euclidean");
  RF_CHECK(std::string(RF::geometry_name(RF::Geometry::HYPERBOLIC)) == "hyperbolic");
  RF_CHECK(std::string(RF::geometry_name(RF::Geometry::SPHERICAL)) == "spherical");
  static_assert(E::kind == RF::Geometry::EUCLIDEAN && E::curvature == 0 && E::scale_gauge, "the Euclidean constants");
  static_assert(E::supports<double> && E::supports<RF::internal::Quad> && !E::supports<float>, "the number types");
}

void statuses_and_constants()
{
  typedef RF::Status S;
  std::set<std::string> names, messages;
  const int last = int(S::CONSISTENCY_CHECK_FAILED);
  RF_CHECK(last == int(S::INTERNAL_ERROR) + 1); // appended: every older value keeps its number
  for(int i = 0; i <= last; ++i) {
    names.insert(RF::status_name(S(i)));
    messages.insert(RF::status_message(S(i)));
  }
  RF_CHECK(int(names.size()) == last + 1 && int(messages.size()) == last + 1);
  RF_CHECK(names.count("UNKNOWN_STATUS") == 0 && messages.count("unknown status") == 0);
  RF_CHECK(std::string(RF::status_name(S::CONSISTENCY_CHECK_FAILED)) == "CONSISTENCY_CHECK_FAILED");
  RF_CHECK(std::string(RF::status_message(S::CONSISTENCY_CHECK_FAILED)).find("report") != std::string::npos);
  RF_CHECK(RF::internal::pi == 3.14159265358979323846 && RF::internal::pi_of<double>() == RF::internal::pi);
  RF_CHECK(RF::internal::two_pi_of<double>() == 6.28318530717958647692 && RF::internal::half_pi_of<double>() == 1.57079632679489661923);
  RF_CHECK(RF::internal::pi_of<RF::internal::Quad>() > RF::internal::Quad(RF::internal::pi)); // (the double is below pi)
}

} // namespace


// ---------------------------------------------------------------------------------------------
// The hyperbolic and spherical models
// ---------------------------------------------------------------------------------------------

namespace RFI = CGAL::Ricci_flow::internal;
namespace GC = geometry_conformance;
using RF::Status;
typedef RF::Hyperbolic_geometry H;
typedef RF::Spherical_geometry S;
typedef RFI::Quad Quad;
typedef RF::Intrinsic_triangulation Itr;
typedef Itr::Index Index;
typedef std::complex<double> C;
typedef CGAL::Gmpq Q;

static const double PI = 3.14159265358979323846;

static void print_figure(const char* what, double value) { std::printf("   %s: %.3g\n", what, value); }

// ---------------------------------------------------------------------------------------------
// Exact rational oracles of the disk
// ---------------------------------------------------------------------------------------------

/// a Gaussian rational
struct Qc
{
  Q re, im;
  Qc() : re(0), im(0) {}
  Qc(const Q& a, const Q& b) : re(a), im(b) {}
  explicit Qc(const C& z) : re(z.real()), im(z.imag()) {}
};
static Qc operator-(const Qc& a, const Qc& b) { return Qc(a.re - b.re, a.im - b.im); }
static Qc operator*(const Qc& a, const Qc& b) { return Qc(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re); }
static Qc conj(const Qc& a) { return Qc(a.re, -a.im); }
static Qc operator/(const Qc& a, const Qc& b)
{
  const Q n = b.re * b.re + b.im * b.im;
  const Qc t = a * conj(b);
  return Qc(t.re / n, t.im / n);
}
static Q norm(const Qc& a) { return a.re * a.re + a.im * a.im; }
static int sign(const Q& q) { return q > 0 ? 1 : (q < 0 ? -1 : 0); }

/// the orientation of the geodesic triangle (a, b, c) of the closed disk by the Moebius map
/// T(z) = (z - v)/(1 - conj(v) z) with v an interior vertex (exact rational arithmetic): T sends v
/// to 0, where the geodesics to the other two are diameters, so the orientation is the sign of
/// Im(conj(T(p)) T(q)) for the other two in their cyclic order. With three ideal vertices the
/// geodesics are the chords of the points themselves (K(z) = z on the circle).
static int oracle_disk_orientation(const Qc& a, const Qc& b, const Qc& c)
{
  const Qc v[3] = {a, b, c};
  for(int k = 0; k < 3; ++k) {
    if(!(norm(v[k]) < Q(1))) continue;
    const Qc& o = v[k];
    const Qc& p = v[(k + 1) % 3];
    const Qc& q = v[(k + 2) % 3];
    const Qc one(Q(1), Q(0));
    const Qc tp = (p - o) / (one - conj(o) * p), tq = (q - o) / (one - conj(o) * q);
    return sign(tp.re * tq.im - tp.im * tq.re);
  }
  return sign((b.re - a.re) * (c.im - a.im) - (b.im - a.im) * (c.re - a.re));
}
static int oracle_disk_orientation(const C& a, const C& b, const C& c) { return oracle_disk_orientation(Qc(a), Qc(b), Qc(c)); }

/// the exact orientation of the Euclidean triangle of three points (what the issue claimed)
static int euclidean_orientation(const C& a, const C& b, const C& c)
{
  const Qc A(a), B(b), Cc(c);
  return sign((B.re - A.re) * (Cc.im - A.im) - (B.im - A.im) * (Cc.re - A.re));
}

/// the hyperbolic distance written independently of the model: 2 atanh |z - w| / |1 - conj(w) z|
static double test_disk_distance(const C& z, const C& w) { return 2 * std::atanh(std::abs(z - w) / std::abs(1.0 - std::conj(w) * z)); }
static long double test_disk_distance_ld(const std::complex<long double>& z, const std::complex<long double>& w)
{
  return 2 * std::atanh(std::abs(z - w) / std::abs(1.0L - std::conj(w) * z));
}

/// the angle at a of the geodesic triangle (a, b, c), from the tangent directions of the geodesics
/// (the Moebius map sending a to 0 makes them diameters)
static double test_disk_angle(const C& a, const C& b, const C& c)
{
  const C tb = (b - a) / (1.0 - std::conj(a) * b), tc = (c - a) / (1.0 - std::conj(a) * c);
  return std::abs(std::arg(tc / tb));
}

static C random_disk_point(std::mt19937_64& rng, double R)
{
  std::uniform_real_distribution<double> U(-1, 1);
  for(;;) {
    const C z(R * U(rng), R * U(rng));
    if(std::abs(z) < R) return z;
  }
}

/// a random automorphism of the disk z -> e^{i phi}(z - c)/(1 - conj(c) z)
struct Disk_automorphism
{
  C c, rot;
  C operator()(const C& z) const { return rot * (z - c) / (1.0 - std::conj(c) * z); }
};

// ---------------------------------------------------------------------------------------------
// Faces
// ---------------------------------------------------------------------------------------------

/// a random valid face: sides l1, l2 in [lo, hi], l0 a fraction t of the way from |l1 - l2| to
/// l1 + l2 (t near 0 or 1: needles and caps); for the sphere also below 2 pi - l1 - l2
static void random_face(std::mt19937_64& rng, double lo, double hi, double t, bool spherical, double l[3])
{
  std::uniform_real_distribution<double> U(lo, hi);
  for(;;) {
    l[1] = U(rng); l[2] = U(rng);
    double top = l[1] + l[2];
    if(spherical) top = (std::min)(top, 2 * PI - l[1] - l[2]);
    const double bottom = std::abs(l[1] - l[2]);
    if(!(top > bottom)) continue;
    l[0] = bottom + t * (top - bottom);
    return;
  }
}

/// the angles of the triangle with sides l by the cosine law in binary128 (written here: cosh and
/// sinh, or cos and sin, and atan2 of the sine and the cosine), a reference for the half-angle
/// forms of the models at double resolution
template <int curvature>
static void reference_angles(const double l[3], double theta[3])
{
  for(int m = 0; m < 3; ++m) {
    const Quad a(l[m]), b(l[(m + 1) % 3]), c(l[(m + 2) % 3]);
    Quad cs;
    if(curvature < 0) cs = (cosh(b) * cosh(c) - cosh(a)) / (sinh(b) * sinh(c));
    else cs = (cos(a) - cos(b) * cos(c)) / (sin(b) * sin(c));
    theta[m] = GC::dbl(Quad(atan2(Quad(sqrt(Quad(1 - cs * cs))), cs)));
  }
}

static void test_hyperbolic_faces()
{
  // exact validity at the borderline: a = b + c exactly in doubles is degenerate; one ulp less valid
  RF_CHECK(!H::is_valid_triangle(3.0, 1.0, 2.0));
  RF_CHECK(H::is_valid_triangle(std::nextafter(3.0, 0.0), 1.0, 2.0));
  RF_CHECK(!H::is_valid_triangle(0.75, 0.25, 0.5) && H::is_valid_triangle(0.75, 0.25, std::nextafter(0.5, 1.0)));
  RF_CHECK(!H::is_valid_triangle(1.0, 1.0, 0.0) && !H::is_valid_triangle(1.0, 1.0, std::nan("")));
  RF_CHECK(!H::is_valid_triangle(Quad(3), Quad(1), Quad(2)));
  RF_CHECK(H::is_valid_triangle(Quad(3) - Quad(2) * std::numeric_limits<Quad>::epsilon(), Quad(1), Quad(2))); // one ulp of 3
  // angles and area against geodesic triangles of the disk
  std::mt19937_64 rng(11);
  double angle_err = 0, area_err = 0, quad_err = 0, ref_err = 0;
  for(int s = 0; s < 2000; ++s) {
    const double R = s < 1000 ? 0.6 : 0.97;
    const C p[3] = {random_disk_point(rng, R), random_disk_point(rng, R), random_disk_point(rng, R)};
    double l[3];
    for(int m = 0; m < 3; ++m) l[m] = test_disk_distance(p[(m + 1) % 3], p[(m + 2) % 3]);
    if(!H::is_valid_triangle(l[0], l[1], l[2])) continue;
    RF::Triangle<double> t;
    if(!H::triangle(l, t)) continue;
    double ref[3];
    reference_angles<-1>(l, ref);
    for(int m = 0; m < 3; ++m) {
      // the model space: the angle between the tangents of the geodesics (its inputs, the points
      // near the circle, make it a weaker reference than the cosine law in binary128)
      const double a = test_disk_angle(p[m], p[(m + 1) % 3], p[(m + 2) % 3]);
      angle_err = (std::max)(angle_err, std::abs(t.angle[m] - a));
      ref_err = (std::max)(ref_err, std::abs(t.angle[m] - ref[m]) / (std::max)(ref[m], 1e-3));
    }
    const double sum = t.angle[0] + t.angle[1] + t.angle[2];
    area_err = (std::max)(area_err, std::abs((PI - sum) - t.area) / (std::max)(t.area, 1e-3));
    // binary128 agrees to double rounding
    const Quad lq[3] = {Quad(l[0]), Quad(l[1]), Quad(l[2])};
    RF::Triangle<Quad> tq;
    RF_CHECK(H::triangle(lq, tq));
    for(int m = 0; m < 3; ++m) quad_err = (std::max)(quad_err, std::abs(t.angle[m] - GC::dbl(tq.angle[m])));
  }
  print_figure("H angles vs geodesic triangles of the disk (rad)", angle_err);
  print_figure("H angles vs the cosine law in binary128 (relative)", ref_err);
  print_figure("H area vs angle defect (relative)", area_err);
  print_figure("H double vs binary128 angles", quad_err);
  RF_CHECK_LE(angle_err, 1e-11);
  RF_CHECK_LE(ref_err, 1e-14);
  RF_CHECK_LE(area_err, 1e-12);
  RF_CHECK_LE(quad_err, 1e-14);
  // long sides (no overflow: sinh(900) is not a double; the angles are 4 e^{-450}-ish) and tiny
  // ones (the Euclidean limit)
  for(const std::array<double, 3>& L : {std::array<double, 3>{{900.0, 900.0, 900.0}}, std::array<double, 3>{{40.0, 35.0, 10.0}},
                                        std::array<double, 3>{{700.0, 650.0, 60.0}}}) {
    const double l[3] = {L[0], L[1], L[2]};
    RF::Triangle<double> t;
    RF_CHECK(H::triangle(l, t));
    const Quad lq[3] = {Quad(L[0]), Quad(L[1]), Quad(L[2])};
    RF::Triangle<Quad> tq;
    RF_CHECK(H::triangle(lq, tq));
    double e = 0;
    for(int m = 0; m < 3; ++m) {
      e = (std::max)(e, std::abs(t.angle[m] - GC::dbl(tq.angle[m])) / GC::dbl(tq.angle[m]));
      e = (std::max)(e, std::abs(t.g[m] - GC::dbl(tq.g[m])) / GC::dbl(tq.g[m]));
    }
    std::printf("   H sides (%g, %g, %g): angles %.3g %.3g %.3g, angles and g relative to binary128 %.2g\n", L[0], L[1], L[2],
                t.angle[0], t.angle[1], t.angle[2], e);
    RF_CHECK_LE(e, 1e-12);
    RF_CHECK_LE(std::abs(t.area - (PI - t.angle[0] - t.angle[1] - t.angle[2])), 1e-13);
  }
  {
    const double s[3] = {3e-9, 4e-9, 5e-9};
    RF::Triangle<double> ts;
    RF_CHECK(H::triangle(s, ts));
    RF_CHECK_LE(std::abs(ts.angle[2] - PI / 2), 1e-15);
    RF_CHECK_LE(std::abs(ts.area / 6e-18 - 1), 1e-12); // the Euclidean area 6e-18
  }
}

/// a random unit vector
static std::array<double, 3> random_unit(std::mt19937_64& rng)
{
  std::normal_distribution<double> N(0, 1);
  std::array<double, 3> v = {{N(rng), N(rng), N(rng)}};
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for(double& x : v) x /= n;
  return v;
}

/// the angle at p of the spherical triangle (p, q, r) from the tangent directions at p
static double test_sphere_angle(const std::array<double, 3>& p, const std::array<double, 3>& q, const std::array<double, 3>& r)
{
  std::array<double, 3> tq, tr;
  const double pq = RFI::dot_3(p, q), pr = RFI::dot_3(p, r);
  for(int k = 0; k < 3; ++k) { tq[k] = q[k] - pq * p[k]; tr[k] = r[k] - pr * p[k]; }
  const std::array<double, 3> c = RFI::cross_3(tq, tr);
  return std::atan2(std::sqrt(RFI::dot_3(c, c)), RFI::dot_3(tq, tr));
}

static void test_spherical_faces()
{
  // the triangle inequalities, exactly
  RF_CHECK(!S::is_valid_triangle(0.75, 0.25, 0.5) && S::is_valid_triangle(0.75, 0.25, std::nextafter(0.5, 1.0)));
  // the perimeter against 2 pi, exactly: the double below 2 pi and its successor above it
  const double two_pi_down = 6.283185307179586; // 2 pi = 6.28318530717958647692...; this double is below
  const double two_pi_up = std::nextafter(two_pi_down, 10.0);
  {
    // a + b + c = two_pi_down exactly (4.5 + (two_pi_down - 4.5): the difference is exact)
    const double c_below = two_pi_down - 4.5, c_above = two_pi_up - 4.5;
    RF_CHECK(Q(2.5) + Q(2.0) + Q(c_below) == Q(two_pi_down));
    RF_CHECK(S::is_valid_triangle(2.5, 2.0, c_below));
    RF_CHECK(!S::is_valid_triangle(2.5, 2.0, c_above));
    // one ulp of the third side more (2.2e-16) is still below 2 pi (which exceeds two_pi_down by
    // 2.45e-16), two ulps are above; the rounded sums cannot tell (both round to two_pi_down or
    // its tie), so the exact stage decides
    const double c1 = std::nextafter(c_below, 10.0), c2 = std::nextafter(c1, 10.0);
    RF_CHECK((2.5 + 2.0) + c1 == two_pi_down);
    RF_CHECK(S::is_valid_triangle(2.5, 2.0, c1));
    RF_CHECK(!S::is_valid_triangle(2.5, 2.0, c2));
    RF_CHECK(!S::is_valid_triangle(2.5, c2, 2.0) && S::is_valid_triangle(c1, 2.0, 2.5)); // any order
    // binary128: the value nearest 2 pi and its neighbours, split into three sides
    const Quad tq = Quad(2) * RFI::pi_of<Quad>();
    const Quad eps = std::numeric_limits<Quad>::epsilon() * Quad(4);
    const bool below = RFI::compare_with_two_pi(RFI::to_gmpq(tq)) == CGAL::SMALLER;
    RF_CHECK(S::is_valid_triangle(Quad(2.5), Quad(2), Quad(tq - Quad(4.5) - eps)));
    RF_CHECK(!S::is_valid_triangle(Quad(2.5), Quad(2), Quad(tq - Quad(4.5) + eps)));
    RF_CHECK(S::is_valid_triangle(Quad(2.5), Quad(2), Quad(tq - Quad(4.5))) == below);
  }
  // angles and area against triangles of the sphere
  std::mt19937_64 rng(12);
  double angle_err = 0, area_err = 0, ref_err = 0, ref_err_near_great_circle = 0;
  int valid = 0;
  for(int s = 0; s < 2000; ++s) {
    const std::array<double, 3> p[3] = {random_unit(rng), random_unit(rng), random_unit(rng)};
    double l[3];
    for(int m = 0; m < 3; ++m) l[m] = RFI::sphere_distance(p[(m + 1) % 3], p[(m + 2) % 3]);
    // every geodesic triangle of three points of the sphere has perimeter below 2 pi
    RF_CHECK(S::is_valid_triangle(l[0], l[1], l[2]));
    RF::Triangle<double> t;
    if(!S::triangle(l, t)) continue;
    ++valid;
    double ref[3];
    reference_angles<1>(l, ref);
    for(int m = 0; m < 3; ++m) {
      const double a = test_sphere_angle(p[m], p[(m + 1) % 3], p[(m + 2) % 3]);
      angle_err = (std::max)(angle_err, std::abs(t.angle[m] - a));
      // faces near a great circle (perimeter near 2 pi) are ill-conditioned: sin(s) for s near pi
      // has the absolute error of s, so their angles carry u pi / (pi - s)
      const double e = std::abs(t.angle[m] - ref[m]) / (std::max)(ref[m], 1e-3);
      if(l[0] + l[1] + l[2] < 2 * PI - 0.1) ref_err = (std::max)(ref_err, e);
      else ref_err_near_great_circle = (std::max)(ref_err_near_great_circle, e);
    }
    const double sum = t.angle[0] + t.angle[1] + t.angle[2];
    area_err = (std::max)(area_err, std::abs((sum - PI) - t.area) / (std::max)(t.area, 1e-3));
  }
  print_figure("S angles vs geodesic triangles of the sphere (rad)", angle_err);
  print_figure("S angles vs the cosine law in binary128 (relative), perimeter below 2 pi - 0.1", ref_err);
  print_figure("S angles vs the cosine law in binary128 (relative), perimeter above 2 pi - 0.1", ref_err_near_great_circle);
  print_figure("S area vs angle excess (relative)", area_err);
  RF_CHECK(valid > 1990);
  RF_CHECK_LE(angle_err, 1e-10);
  RF_CHECK_LE(ref_err, 1e-14);
  RF_CHECK_LE(ref_err_near_great_circle, 1e-12);
  RF_CHECK_LE(area_err, 1e-12);
  // the octant: sides pi/2, angles pi/2, area pi/2
  {
    const double l[3] = {PI / 2, PI / 2, PI / 2};
    RF::Triangle<double> t;
    RF_CHECK(S::triangle(l, t));
    RF_CHECK_LE(std::abs(t.angle[0] - PI / 2) + std::abs(t.area - PI / 2), 1e-15);
  }
}

// ---------------------------------------------------------------------------------------------
// Conformance of vertex scaling (geometry_conformance.h)
// ---------------------------------------------------------------------------------------------

struct Conformance_summary
{
  double fd_double = 0, fd_quad = 0, symmetry = 0;
  long double min_eigen = 1e300L, max_eigen = -1e300L, max_scale_mode = -1e300L, min_scale_mode = 1e300L;
  int faces = 0, refused = 0, positive_scale_modes = 0;
  void add(const GC::Block_figures& f)
  {
    positive_scale_modes += f.scale_mode > 0;
    fd_double = (std::max)(fd_double, f.fd_double);
    fd_quad = (std::max)(fd_quad, f.fd_quad);
    symmetry = (std::max)(symmetry, f.symmetry);
    min_eigen = (std::min)(min_eigen, f.min_eigen);
    max_eigen = (std::max)(max_eigen, f.max_eigen);
    max_scale_mode = (std::max)(max_scale_mode, f.scale_mode);
    min_scale_mode = (std::min)(min_scale_mode, f.scale_mode);
    ++faces;
  }
};

/// the conformance of G x vertex scaling in the number type FT on random faces of sides in
/// [lo, hi], shapes t (the third side's place between |l1 - l2| and l1 + l2), conformal factors in
/// [-u_range, u_range]
template <class G, class FT>
Conformance_summary vertex_scaling_conformance(std::uint64_t seed, double lo, double hi, std::vector<double> shapes, int per_shape,
                                               double u_range = 0.1)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> Uu(-u_range, u_range);
  Conformance_summary sum;
  for(double t : shapes)
    for(int s = 0; s < per_shape; ++s) {
      double l0[3];
      random_face(rng, lo, hi, t, G::curvature > 0, l0);
      const FT l0f[3] = {FT(l0[0]), FT(l0[1]), FT(l0[2])};
      const Quad l0q[3] = {Quad(l0[0]), Quad(l0[1]), Quad(l0[2])};
      const GC::Vertex_scaling_law<G, FT> law(l0f);
      const GC::Vertex_scaling_law<G, double> law_d(l0);
      const GC::Vertex_scaling_law<G, Quad> oracle(l0q);
      const FT u[3] = {FT(Uu(rng)), FT(Uu(rng)), FT(Uu(rng))};
      GC::Block_figures fig;
      if(GC::check_face_block<G>(law, law_d, oracle, u, fig)) sum.add(fig);
      else ++sum.refused;
    }
  return sum;
}

static void print_summary(const char* name, const Conformance_summary& s)
{
  std::printf("   %s: %d faces (%d not valid after the scaling), block vs double FD %.2g, vs binary128 FD %.2g, "
              "mirror symmetry %.2g, eig(-J)/max |eig| in [%.3Lg, %.3Lg], 1'(-J)1/max |eig| in [%.3Lg, %.3Lg]\n",
              name, s.faces, s.refused, s.fd_double, s.fd_quad, s.symmetry, s.min_eigen, s.max_eigen, s.min_scale_mode, s.max_scale_mode);
}

static void test_conformance_euclidean()
{
  // the Euclidean model through the same header: -J positive semi-definite with the constants as
  // kernel (the scale gauge: the scale mode is 0 to rounding)
  const std::vector<double> regular = {0.1, 0.3, 0.5, 0.7, 0.9};
  const Conformance_summary s = vertex_scaling_conformance<E, double>(300, 0.1, 2.0, regular, 40);
  print_summary("E x VS double, sides 0.1..2", s);
  RF_CHECK(s.faces >= 190);
  RF_CHECK_LE(s.fd_double, 1e-9);
  RF_CHECK_LE(s.fd_quad, 3e-13);
  RF_CHECK_LE(s.symmetry, 1e-14);
  RF_CHECK(s.min_eigen > -1e-13L);
  RF_CHECK_LE(std::abs(double(s.max_scale_mode)) + std::abs(double(s.min_scale_mode)), 1e-13);
  const Conformance_summary q = vertex_scaling_conformance<E, Quad>(301, 0.1, 2.0, regular, 8);
  print_summary("E x VS binary128, sides 0.1..2", q);
  RF_CHECK(q.faces >= 36);
  RF_CHECK_LE(q.fd_quad, 1e-24);
}

static void test_conformance_hyperbolic()
{
  const std::vector<double> regular = {0.1, 0.3, 0.5, 0.7, 0.9}, thin = {1e-4, 1 - 1e-4};
  // double: small (near-Euclidean), medium and long sides; then needles and caps
  for(int range = 0; range < 3; ++range) {
    const double lo[3] = {1e-3, 0.1, 2.0}, hi[3] = {0.05, 2.0, 12.0};
    const Conformance_summary s = vertex_scaling_conformance<H, double>(100 + range, lo[range], hi[range], regular, 40);
    print_summary(range == 0 ? "H x VS double, sides 1e-3..0.05" : range == 1 ? "H x VS double, sides 0.1..2" : "H x VS double, sides 2..12", s);
    RF_CHECK(s.faces >= 190);
    RF_CHECK_LE(s.fd_double, 1e-9);
    RF_CHECK_LE(s.fd_quad, 3e-13);
    RF_CHECK_LE(s.symmetry, 1e-14);
    RF_CHECK(s.min_eigen > 0);           // -J positive definite on every face: strictly convex
    RF_CHECK(s.min_scale_mode > 0);      // no scale gauge
  }
  {
    const Conformance_summary s = vertex_scaling_conformance<H, double>(110, 0.1, 2.0, thin, 100, 0.0);
    print_summary("H x VS double, needles and caps (t = 1e-4, 1 - 1e-4)", s);
    RF_CHECK(s.faces == 200);
    RF_CHECK_LE(s.fd_double, 2e-8);
    RF_CHECK_LE(s.fd_quad, 3e-11);
    RF_CHECK(s.min_eigen > -1e-12L);
  }
  {
    const Conformance_summary s = vertex_scaling_conformance<H, Quad>(120, 0.1, 2.0, regular, 8);
    print_summary("H x VS binary128, sides 0.1..2", s);
    RF_CHECK(s.faces >= 38);
    RF_CHECK_LE(s.fd_quad, 1e-24);
    RF_CHECK_LE(s.symmetry, 1e-31);
    RF_CHECK(s.min_eigen > 0);
  }
}

static void test_conformance_spherical()
{
  const std::vector<double> regular = {0.1, 0.3, 0.5, 0.7, 0.9}, thin = {1e-4, 1 - 1e-4};
  for(int range = 0; range < 3; ++range) {
    const double lo[3] = {1e-3, 0.1, 0.8}, hi[3] = {0.05, 1.0, 2.0};
    const Conformance_summary s = vertex_scaling_conformance<S, double>(200 + range, lo[range], hi[range], regular, 40);
    print_summary(range == 0 ? "S x VS double, sides 1e-3..0.05" : range == 1 ? "S x VS double, sides 0.1..1" : "S x VS double, sides 0.8..2", s);
    RF_CHECK(s.faces >= 185);
    RF_CHECK_LE(s.fd_double, 1e-9);
    RF_CHECK_LE(s.fd_quad, 3e-13);
    RF_CHECK_LE(s.symmetry, 1e-14);
    // not convex: -J has a negative eigenvalue on faces of every size; the scale mode 1'(-J)1 =
    // -d(area)/dt is negative on near-Euclidean faces (scaling grows the area), but positive on
    // caps: the longest side's sin(l/2) grows by the same factor as the others while asin is
    // convex, so the face flattens and loses area
    RF_CHECK(s.min_eigen < 0);
    if(range == 0) RF_CHECK(s.max_scale_mode < 0);
    std::printf("   (%d of %d faces with a positive scale mode)\n", s.positive_scale_modes, s.faces);
  }
  {
    const Conformance_summary s = vertex_scaling_conformance<S, double>(210, 0.1, 1.0, thin, 100, 0.0);
    print_summary("S x VS double, needles and caps", s);
    RF_CHECK(s.faces == 200);
    RF_CHECK_LE(s.fd_double, 2e-8);
    RF_CHECK_LE(s.fd_quad, 3e-11);
  }
  {
    const Conformance_summary s = vertex_scaling_conformance<S, Quad>(220, 0.1, 1.0, regular, 8);
    print_summary("S x VS binary128, sides 0.1..1", s);
    RF_CHECK(s.faces >= 38);
    RF_CHECK_LE(s.fd_quad, 1e-24);
    RF_CHECK_LE(s.symmetry, 1e-31);
  }
}

// ---------------------------------------------------------------------------------------------
// Triangulations
// ---------------------------------------------------------------------------------------------

struct Mesh
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::array<std::size_t, 3> > triangles;
};

/// the octahedron subdivided `levels` times, vertices projected to the unit sphere (faces
/// counter-clockwise seen from outside)
static Mesh subdivided_octahedron(int levels)
{
  Mesh m;
  m.points = {{{1, 0, 0}}, {{-1, 0, 0}}, {{0, 1, 0}}, {{0, -1, 0}}, {{0, 0, 1}}, {{0, 0, -1}}};
  m.triangles = {{{0, 2, 4}}, {{2, 1, 4}}, {{1, 3, 4}}, {{3, 0, 4}}, {{2, 0, 5}}, {{1, 2, 5}}, {{3, 1, 5}}, {{0, 3, 5}}};
  for(int l = 0; l < levels; ++l) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const auto key = std::make_pair((std::min)(a, b), (std::max)(a, b));
      auto it = mid.find(key);
      if(it != mid.end()) return it->second;
      std::array<double, 3> p;
      for(int k = 0; k < 3; ++k) p[k] = m.points[a][k] + m.points[b][k];
      const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      for(double& x : p) x /= n;
      m.points.push_back(p);
      mid[key] = m.points.size() - 1;
      return m.points.size() - 1;
    };
    std::vector<std::array<std::size_t, 3> > next;
    for(const auto& t : m.triangles) {
      const std::size_t a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      next.push_back({{t[0], a, c}}); next.push_back({{a, t[1], b}}); next.push_back({{c, b, t[2]}}); next.push_back({{a, b, c}});
    }
    m.triangles = next;
  }
  return m;
}

/// an n x n grid on the torus (chi = 0), or on the square (a disk, chi = 1), split by diagonals
static Mesh grid(int n, bool torus)
{
  Mesh m;
  const int nv = torus ? n : n + 1;
  for(int j = 0; j < nv; ++j) for(int i = 0; i < nv; ++i) m.points.push_back({{double(i), double(j), 0.0}});
  auto id = [&](int i, int j) { return std::size_t((j % nv) * nv + (i % nv)); };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      m.triangles.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      m.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  return m;
}

/// the triangulation of `m` with the length `len(a, b)` on the edge of input vertices a, b
template <class Length>
static bool build(const Mesh& m, Itr& itr, Length len)
{
  std::vector<double> l(3 * m.triangles.size());
  for(std::size_t f = 0; f < m.triangles.size(); ++f)
    for(int k = 0; k < 3; ++k) l[3 * f + k] = len(m.triangles[f][k], m.triangles[f][(k + 1) % 3]);
  return itr.build(m.points.size(), m.triangles, l) == Status::OK;
}

/// a deterministic pseudo-random number in [0, 1) of an unordered pair
static double pair_random(std::size_t a, std::size_t b, std::uint64_t seed)
{
  std::uint64_t x = (std::uint64_t((std::min)(a, b)) << 32) ^ std::uint64_t((std::max)(a, b)) ^ (seed * 0x9E3779B97F4A7C15ull);
  x ^= x >> 33; x *= 0xff51afd7ed558ccdull; x ^= x >> 33; x *= 0xc4ceb9fe1a85ec53ull; x ^= x >> 33;
  return double(x >> 11) * 0x1p-53;
}

static std::vector<Quad> to_quad(const std::vector<double>& v) { return std::vector<Quad>(v.begin(), v.end()); }

static void test_gauss_bonnet()
{
  struct Case { const char* name; Mesh mesh; long chi; };
  const Case cases[] = {{"octahedron x2 (chi 2)", subdivided_octahedron(2), 2}, {"torus 8x8 (chi 0)", grid(8, true), 0},
                        {"square 6x6 (chi 1)", grid(6, false), 1}};
  for(const Case& c : cases) {
    for(int g = 0; g < 2; ++g) {
      // jittered lengths: base (1 +- 0.3): max/min < 2, so every face satisfies the triangle inequalities
      const double base = g == 0 ? 0.4 : 0.15;
      Itr itr;
      RF_CHECK(build(c.mesh, itr, [&](std::size_t a, std::size_t b) { return base * (0.7 + 0.6 * pair_random(a, b, 7)); }));
      RF_CHECK(GC::euler_characteristic(itr) == c.chi);
      const std::vector<double> l = itr.lengths();
      double area = 0;
      const double r = g == 0 ? GC::gauss_bonnet_residual<H>(itr, l, &area) : GC::gauss_bonnet_residual<S>(itr, l, &area);
      Quad area_q = 0;
      const double rq = g == 0 ? GC::gauss_bonnet_residual<H>(itr, to_quad(l), &area_q) : GC::gauss_bonnet_residual<S>(itr, to_quad(l), &area_q);
      std::printf("   %s %s: sum K - (2 pi chi - curvature A) = %.2g (double), %.2g (binary128), relative to 2 pi F; A = %.6g\n",
                  g == 0 ? "H" : "S", c.name, r, rq, area);
      RF_CHECK(r >= 0 && rq >= 0);
      RF_CHECK_LE(r, 1e-15);
      RF_CHECK_LE(rq, 1e-32);
      RF_CHECK(area > 0);
    }
  }
  // the admissibility of targets prescribing every curvature
  {
    const RF::Gauss_bonnet h_ok = H::gauss_bonnet(-4 * PI + 0.5, -2, 1e-9);   // genus 2: area 0.5
    const RF::Gauss_bonnet h_bad = H::gauss_bonnet(-4 * PI, -2, 1e-9);        // area 0
    const RF::Gauss_bonnet h_zero = H::gauss_bonnet(0.0, -2, 1e-9);           // K = 0: area 4 pi
    RF_CHECK(h_ok.ok && std::abs(h_ok.implied_area - 0.5) < 1e-14 && h_ok.residual == h_ok.implied_area);
    RF_CHECK(!h_bad.ok && std::abs(h_bad.residual) < 1e-14);
    RF_CHECK(h_zero.ok && std::abs(h_zero.implied_area - 4 * PI) < 1e-13);
    const RF::Gauss_bonnet s_ok = S::gauss_bonnet(0.0, 2, 1e-9);              // K = 0 on a sphere: area 4 pi
    const RF::Gauss_bonnet s_bad = S::gauss_bonnet(4 * PI + 0.1, 2, 1e-9);
    RF_CHECK(s_ok.ok && std::abs(s_ok.implied_area - 4 * PI) < 1e-13);
    RF_CHECK(!s_bad.ok && std::abs(s_bad.residual + 0.1) < 1e-12 && s_bad.implied_area == s_bad.residual);
    RF_CHECK(!S::gauss_bonnet(0.0, 0, 1e-9).ok && !H::gauss_bonnet(0.0, 0, 1e-9).ok); // a torus: area 0 either way
    RF_CHECK(H::gauss_bonnet(Quad(0), -2, Quad(1e-20)).ok);
  static_assert(H::kind == RF::Geometry::HYPERBOLIC && H::curvature == -1 && !H::scale_gauge && H::vertex_scaling_is_convex, "H");
  static_assert(S::kind == RF::Geometry::SPHERICAL && S::curvature == 1 && !S::scale_gauge && !S::vertex_scaling_is_convex, "S");
  static_assert(H::supports<double> && H::supports<Quad> && !H::supports<float> && S::supports<Quad> && !S::supports<float>, "types");
  }
}

static void test_round_sphere()
{
  const Mesh m = subdivided_octahedron(2);
  Itr itr;
  RF_CHECK(build(m, itr, [&](std::size_t a, std::size_t b) { return RFI::sphere_distance(m.points[a], m.points[b]); }));
  const std::vector<double> l = itr.lengths();
  std::vector<double> K;
  double area = 0;
  RF_CHECK(GC::curvatures_and_area<S>(itr, l, K, area));
  double kmax = 0;
  for(double k : K) kmax = (std::max)(kmax, std::abs(k));
  print_figure("round sphere: max |K|", kmax);
  print_figure("round sphere: |area - 4 pi|", std::abs(area - 4 * PI));
  RF_CHECK_LE(kmax, 1e-13);
  RF_CHECK_LE(std::abs(area - 4 * PI), 1e-13);
  // the Hessian kernel: the coordinate functions x, y, z of the vertices (Moebius maps of the sphere)
  Eigen::SparseMatrix<double> Hs;
  RF_CHECK(GC::vertex_scaling_hessian<S>(itr, l, Hs));
  const int n = int(itr.number_of_vertices());
  double kernel = 0;
  for(int c = 0; c < 3; ++c) {
    Eigen::VectorXd x(n);
    for(int v = 0; v < n; ++v) x[v] = m.points[itr.input_vertex(Index(v))][c];
    kernel = (std::max)(kernel, (Hs * x).norm() / (Hs.norm() * x.norm()));
  }
  print_figure("round sphere: |H x| / (|H| |x|) for x, y, z", kernel);
  RF_CHECK_LE(kernel, 1e-14);
  const Eigen::MatrixXd Hd(Hs);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Hd);
  const Eigen::VectorXd ev = es.eigenvalues();
  const double big = ev.cwiseAbs().maxCoeff();
  int negative = 0, zero = 0, positive = 0;
  for(int k = 0; k < n; ++k) {
    if(ev[k] < -1e-10 * big) ++negative;
    else if(ev[k] > 1e-10 * big) ++positive;
    else ++zero;
  }
  std::printf("   round sphere (%d vertices): Hessian inertia %d negative, %d zero, %d positive\n", n, negative, zero, positive);
  RF_CHECK(negative == 1 && zero == 3 && positive == n - 4);
}

// ---------------------------------------------------------------------------------------------
// Ptolemy and isometric flips against the model spaces
// ---------------------------------------------------------------------------------------------

/// the five lengths (l_ik, l_jk, l_il, l_jl, l_ij) of the quadrilateral i, l, j, k and the
/// diagonal kl, from a distance function
template <class P, class Dist>
static void quad_of(const P& i, const P& j, const P& k, const P& l, Dist d, double q[5], double& kl)
{
  q[0] = d(i, k); q[1] = d(j, k); q[2] = d(i, l); q[3] = d(j, l); q[4] = d(i, j);
  kl = d(k, l);
}

template <class G>
static void ptolemy_figures(const double q[5], double kl, double& relation, double& ptolemy_flip, double& isometric_flip)
{
  double p[5];
  for(int m = 0; m < 5; ++m) p[m] = G::ptolemy_coordinate(q[m]);
  const double pkl = G::ptolemy_coordinate(kl);
  relation = std::abs(p[4] * pkl - (p[0] * p[3] + p[2] * p[1])) / (p[4] * pkl);
  ptolemy_flip = std::abs(G::length_from_ptolemy((p[0] * p[3] + p[2] * p[1]) / p[4]) - kl) / kl;
  isometric_flip = std::abs(G::isometric_flip_length(q) - kl) / kl;
}

static void test_ptolemy()
{
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> U(0, 1);
  auto sorted_angles = [&](double lo, double width) {
    std::array<double, 4> a;
    for(double& x : a) x = lo + width * U(rng);
    std::sort(a.begin(), a.end());
    return a;
  };
  double rel[3] = {0, 0, 0}, pf[3] = {0, 0, 0}, iso[3] = {0, 0, 0};
  for(int s = 0; s < 600; ++s) {
    const int kind = s % 3; // 0: H circle, 1: H horocycle, 2: S circle
    double q[5], kl;
    if(kind < 2) {
      Disk_automorphism M;
      M.c = random_disk_point(rng, 0.6);
      M.rot = std::polar(1.0, 2 * PI * U(rng));
      C z[4];
      if(kind == 0) {
        const double rho = 0.2 + 0.7 * U(rng);
        const std::array<double, 4> a = sorted_angles(0, 2 * PI);
        for(int m = 0; m < 4; ++m) z[m] = M(std::polar(rho, a[m]));
      } else {
        const double rho = 0.1 + 0.8 * U(rng), alpha = 2 * PI * U(rng);
        const C zeta = std::polar(1.0, alpha);
        const std::array<double, 4> a = sorted_angles(alpha + PI - 2.5, 5.0); // away from the tangency point
        for(int m = 0; m < 4; ++m) z[m] = M((1 - rho) * zeta + std::polar(rho, a[m]));
      }
      // counter-clockwise order i, l, j, k: faces (i, j, k) and (j, i, l)
      quad_of(z[0], z[2], z[3], z[1], test_disk_distance, q, kl);
      double r, p, f;
      ptolemy_figures<H>(q, kl, r, p, f);
      rel[kind] = (std::max)(rel[kind], r); pf[kind] = (std::max)(pf[kind], p); iso[kind] = (std::max)(iso[kind], f);
    } else {
      const std::array<double, 3> a = random_unit(rng);
      std::array<double, 3> e1 = RFI::cross_3(a, std::array<double, 3>{{0.3, -0.5, 0.8}});
      e1 = RFI::normalised_3(e1);
      const std::array<double, 3> e2 = RFI::cross_3(a, e1);
      const double beta = 0.2 + 1.1 * U(rng);
      const std::array<double, 4> t = sorted_angles(0, 2 * PI);
      std::array<double, 3> p[4];
      for(int m = 0; m < 4; ++m)
        for(int k = 0; k < 3; ++k) p[m][k] = std::cos(beta) * a[k] + std::sin(beta) * (std::cos(t[m]) * e1[k] + std::sin(t[m]) * e2[k]);
      quad_of(p[0], p[2], p[3], p[1], RFI::sphere_distance<double>, q, kl);
      double r, pp, f;
      ptolemy_figures<S>(q, kl, r, pp, f);
      rel[2] = (std::max)(rel[2], r); pf[2] = (std::max)(pf[2], pp); iso[2] = (std::max)(iso[2], f);
    }
  }
  const char* names[3] = {"H circle", "H horocycle", "S circle"};
  for(int k = 0; k < 3; ++k) {
    std::printf("   %s: Ptolemy relation %.2g, Ptolemy flip vs model distance %.2g, isometric flip vs model distance %.2g (relative)\n",
                names[k], rel[k], pf[k], iso[k]);
    RF_CHECK_LE(rel[k], 1e-12);
    RF_CHECK_LE(pf[k], 1e-11);
    RF_CHECK_LE(iso[k], 1e-11);
  }
}

static void test_isometric_flips()
{
  std::mt19937_64 rng(22);
  double err_h = 0, err_s = 0;
  int convex_h = 0, refused_h = 0, convex_s = 0, refused_s = 0, wrong = 0;
  double first_convex[5] = {0, 0, 0, 0, 0};
  for(int s = 0; s < 4000; ++s) {
    const C i = random_disk_point(rng, 0.8), j = random_disk_point(rng, 0.8), k = random_disk_point(rng, 0.8), l = random_disk_point(rng, 0.8);
    if(RFI::disk_orientation(i, j, k) != CGAL::POSITIVE || RFI::disk_orientation(j, i, l) != CGAL::POSITIVE) continue;
    double q[5], kl;
    quad_of(i, j, k, l, test_disk_distance, q, kl);
    const bool convex = RFI::disk_orientation(k, l, i) != RFI::disk_orientation(k, l, j); // kl crosses ij
    const double f = H::isometric_flip_length(q);
    if(convex && first_convex[4] == 0) std::copy(q, q + 5, first_convex);
    if(convex) { ++convex_h; if(f > 0) err_h = (std::max)(err_h, std::abs(f - kl) / kl); else ++wrong; }
    else { ++refused_h; if(!(f < 0)) ++wrong; }
  }
  for(int s = 0; s < 4000; ++s) {
    // points of a cap of angular radius 1.2 around the north pole
    std::array<double, 3> p[4];
    for(auto& x : p) { do x = random_unit(rng); while(x[2] < std::cos(1.2)); }
    if(S::orientation(p[0], p[1], p[2]) != CGAL::POSITIVE || S::orientation(p[1], p[0], p[3]) != CGAL::POSITIVE) continue;
    double q[5], kl;
    quad_of(p[0], p[1], p[2], p[3], RFI::sphere_distance<double>, q, kl);
    const bool convex = S::orientation(p[2], p[3], p[0]) != S::orientation(p[2], p[3], p[1]);
    const double f = S::isometric_flip_length(q);
    if(convex) { ++convex_s; if(f > 0) err_s = (std::max)(err_s, std::abs(f - kl) / kl); else ++wrong; }
    else { ++refused_s; if(!(f < 0)) ++wrong; }
  }
  std::printf("   H: %d convex quadrilaterals, isometric flip vs the model distance %.2g (relative); %d not convex, refused\n",
              convex_h, err_h, refused_h);
  std::printf("   S: %d convex, %.2g; %d not convex, refused; wrong decisions %d\n", convex_s, err_s, refused_s, wrong);
  RF_CHECK(convex_h > 200 && refused_h > 200 && convex_s > 200 && refused_s > 200);
  RF_CHECK(wrong == 0);
  RF_CHECK_LE(err_h, 1e-11);
  RF_CHECK_LE(err_s, 1e-11);
  // binary128 agrees on the first convex quadrilateral
  RF_CHECK(first_convex[4] > 0);
  {
    const Quad qq[5] = {Quad(first_convex[0]), Quad(first_convex[1]), Quad(first_convex[2]), Quad(first_convex[3]), Quad(first_convex[4])};
    const double fd = H::isometric_flip_length(first_convex), fq = GC::dbl(H::isometric_flip_length(qq));
    RF_CHECK_LE(std::abs(fd - fq), 1e-14 * fq);
  }
}

// ---------------------------------------------------------------------------------------------
// Frames
// ---------------------------------------------------------------------------------------------

static void test_frames()
{
  std::mt19937_64 rng(31);
  // triangles placed by frames reproduce their lengths (H: distances written here; S: angles of vectors)
  double err_h = 0, err_s = 0, err_hq = 0;
  int neg = 0;
  for(int s = 0; s < 1000; ++s) {
    double l[3];
    random_face(rng, 0.05, 3.0, 0.05 + 0.9 * std::uniform_real_distribution<double>(0, 1)(rng), false, l);
    RF::Triangle<double> t;
    if(!H::triangle(l, t)) continue;
    // corner 0 at the root, side 2 (corner 0 -> 1) along the frame, side 1 (0 -> 2) turned by angle 0
    const H::Frame<double> f0 = H::root_frame<double>();
    const C A = H::origin(f0), B = H::point_at(f0, l[2]), Cc = H::point_at(H::turn(f0, t.angle[0]), l[1]);
    const C BB = H::origin(H::advance(f0, l[2]));
    err_h = (std::max)(err_h, std::abs(test_disk_distance(A, B) - l[2]) / l[2]);
    err_h = (std::max)(err_h, std::abs(test_disk_distance(B, Cc) - l[0]) / l[0]);
    err_h = (std::max)(err_h, std::abs(test_disk_distance(Cc, A) - l[1]) / l[1]);
    err_h = (std::max)(err_h, std::abs(BB - B));
    if(H::orientation(A, B, Cc) != CGAL::POSITIVE) ++neg;
    // binary128
    const Quad lq[3] = {Quad(l[0]), Quad(l[1]), Quad(l[2])};
    RF::Triangle<Quad> tq;
    RF_CHECK(H::triangle(lq, tq));
    const H::Frame<Quad> g0 = H::root_frame<Quad>();
    const std::complex<Quad> Bq = H::point_at(g0, lq[2]), Cq = H::point_at(H::turn(g0, tq.angle[0]), lq[1]);
    err_hq = (std::max)(err_hq, GC::dbl(Quad(abs(Quad(H::distance(Bq, Cq) - lq[0])) / lq[0])));
    // the sphere
    double m[3];
    random_face(rng, 0.05, 2.0, 0.05 + 0.9 * std::uniform_real_distribution<double>(0, 1)(rng), true, m);
    RF::Triangle<double> ts;
    if(!S::triangle(m, ts)) continue;
    const S::Frame<double> s0 = S::root_frame<double>();
    const std::array<double, 3> P = S::origin(s0), Qp = S::point_at(s0, m[2]), R = S::point_at(S::turn(s0, ts.angle[0]), m[1]);
    err_s = (std::max)(err_s, std::abs(RFI::sphere_distance(Qp, R) - m[0]) / m[0]);
    err_s = (std::max)(err_s, std::abs(RFI::sphere_distance(P, R) - m[1]) / m[1]);
    if(S::orientation(P, Qp, R) != CGAL::POSITIVE) ++neg;
  }
  print_figure("H triangles by frames: length error (relative)", err_h);
  print_figure("H triangles by frames in binary128: length error", err_hq);
  print_figure("S triangles by frames: length error (relative)", err_s);
  RF_CHECK_LE(err_h, 1e-14);
  RF_CHECK_LE(err_hq, 1e-31);
  RF_CHECK_LE(err_s, 1e-14);
  RF_CHECK(neg == 0);
  // regular polygons close: n sides of length s with interior angle alpha, cosh(s/2) =
  // cos(pi/n)/sin(alpha/2) in H and cos(s/2) = cos(pi/n)/sin(alpha/2) in S; walked 1000 times
  double close_h = 0, close_s = 0, det_drift = 0;
  for(int n = 3; n <= 9; ++n) {
    const double euclid = (n - 2) * PI / n;
    const double ah = 0.6 * euclid, as = (std::min)(1.25 * euclid, 0.5 * (euclid + PI));
    const double sh = 2 * std::acosh(std::cos(PI / n) / std::sin(ah / 2)), ss = 2 * std::acos(std::cos(PI / n) / std::sin(as / 2));
    H::Frame<double> f = H::root_frame<double>();
    S::Frame<double> g = S::root_frame<double>();
    for(int lap = 0; lap < 1000; ++lap) {
      for(int k = 0; k < n; ++k) {
        f = H::turn(H::advance(f, sh), PI - ah);
        g = S::turn(S::advance(g, ss), PI - as);
        det_drift = (std::max)(det_drift, std::abs(std::norm(f.a) - std::norm(f.b) - 1));
      }
      if(lap == 0) {
        close_h = (std::max)(close_h, std::abs(H::origin(f)));
        close_s = (std::max)(close_s, RFI::sphere_distance(S::origin(g), S::origin(S::root_frame<double>())));
      }
    }
    // after 1000 laps: the point and the direction are back (the frame is +-identity)
    const double lap_h = std::abs(H::origin(f)) + std::abs(std::abs(f.a.real()) - 1);
    const double lap_s = RFI::sphere_distance(S::origin(g), S::origin(S::root_frame<double>())) + std::abs(g.d[0] - 1);
    std::printf("   regular %d-gon: H one lap %.2g, 1000 laps %.2g; S one lap %.2g, 1000 laps %.2g\n", n, close_h, lap_h, close_s, lap_s);
    RF_CHECK_LE(lap_h, 1e-10);
    RF_CHECK_LE(lap_s, 1e-10);
  }
  RF_CHECK_LE(close_h, 1e-14);
  RF_CHECK_LE(close_s, 1e-14);
  RF_CHECK_LE(det_drift, 1e-14);
  // frame_towards: the frame at z pointing to w reaches w at their distance
  double tow = 0;
  for(int s = 0; s < 500; ++s) {
    const C z = random_disk_point(rng, 0.9), w = random_disk_point(rng, 0.9);
    const RFI::Disk_frame<double> f = RFI::frame_towards(z, w);
    tow = (std::max)(tow, std::abs(H::origin(f) - z) + std::abs(H::point_at(f, test_disk_distance(z, w)) - w));
  }
  print_figure("frame_towards: |origin - z| + |point at d(z, w) - w|", tow);
  RF_CHECK_LE(tow, 1e-13);
  // ideal points: the end of the ray of the root frame is 1, of a turned frame e^{i phi}
  RF_CHECK_LE(std::abs(H::ideal_point(H::root_frame<double>()) - 1.0), 1e-16);
  RF_CHECK_LE(std::abs(H::ideal_point(H::turn(H::root_frame<double>(), 1.0)) - std::polar(1.0, 1.0)), 1e-15);
  {
    const RFI::Disk_frame<double> f = RFI::frame_towards(C(0.3, 0.2), C(-0.1, 0.5));
    const C zeta = H::ideal_point(f), far = H::point_at(f, 30.0);
    RF_CHECK_LE(std::abs(std::abs(zeta) - 1), 1e-15);
    RF_CHECK_LE(std::abs(far - zeta), 1e-12);
  }
}

// ---------------------------------------------------------------------------------------------
// The orientation predicates
// ---------------------------------------------------------------------------------------------

static void test_disk_orientation()
{
  // the counterexample to "positive iff the Euclidean triangle of the vertices is"
  {
    const C a(0.6, 0), b(0.285, 0.285), c(0, 0.6);
    RF_CHECK(euclidean_orientation(a, b, c) < 0);
    RF_CHECK(oracle_disk_orientation(a, b, c) > 0);
    RF_CHECK(H::orientation(a, b, c) == CGAL::POSITIVE);
    RF_CHECK(H::orientation(a, c, b) == CGAL::NEGATIVE);
    // the geodesic from 0.6 to 0.6i passes between b and the origin: its hyperbolic midpoint
    const RFI::Disk_frame<double> f = RFI::frame_towards(a, c);
    const C mid = H::point_at(f, 0.5 * test_disk_distance(a, c));
    std::printf("   counterexample (0.6, 0.285+0.285i, 0.6i): Euclidean clockwise, geodesic counter-clockwise; geodesic midpoint %.4f%+.4fi\n",
                mid.real(), mid.imag());
    RF_CHECK(std::abs(mid) < std::abs(b));
  }
  std::mt19937_64 rng(41);
  // random triples in disks of radius 0.95 and 1 - 1e-6, clusters of size 1e-6 and 1e-12
  int mismatches = 0, euclid_differs = 0, total = 0;
  const double radii[2] = {0.95, 1 - 1e-6};
  for(double R : radii)
    for(int s = 0; s < 20000; ++s) {
      const C a = random_disk_point(rng, R), b = random_disk_point(rng, R), c = random_disk_point(rng, R);
      const int o = int(H::orientation(a, b, c));
      mismatches += o != oracle_disk_orientation(a, b, c);
      euclid_differs += o != euclidean_orientation(a, b, c);
      ++total;
    }
  std::printf("   %d random triples: %d disagree with the oracle; the Euclidean orientation differs on %d\n", total, mismatches, euclid_differs);
  RF_CHECK(mismatches == 0);
  RF_CHECK(euclid_differs > 100);
  for(double size : {1e-6, 1e-12}) {
    int bad = 0;
    for(int s = 0; s < 2000; ++s) {
      const C o = random_disk_point(rng, 0.99);
      const C a = o + size * random_disk_point(rng, 1), b = o + size * random_disk_point(rng, 1), c = o + size * random_disk_point(rng, 1);
      bad += int(H::orientation(a, b, c)) != oracle_disk_orientation(a, b, c);
    }
    RF_CHECK(bad == 0);
  }
  // near-degenerate: a third point computed on the geodesic through a and b (rounded), and its
  // neighbours by a few ulps
  {
    int bad = 0, zeros = 0, checked = 0;
    for(int s = 0; s < 3000; ++s) {
      const C a = random_disk_point(rng, 0.9), b = random_disk_point(rng, 0.9);
      const RFI::Disk_frame<double> f = RFI::frame_towards(a, b);
      const double t = std::uniform_real_distribution<double>(-1, 2)(rng) * test_disk_distance(a, b);
      const C c0 = H::point_at(f, t);
      for(int dx = -2; dx <= 2; ++dx)
        for(int dy = -2; dy <= 2; ++dy) {
          double x = c0.real(), y = c0.imag();
          for(int k = 0; k < std::abs(dx); ++k) x = std::nextafter(x, dx > 0 ? 2.0 : -2.0);
          for(int k = 0; k < std::abs(dy); ++k) y = std::nextafter(y, dy > 0 ? 2.0 : -2.0);
          const C c(x, y);
          const int o = int(H::orientation(a, b, c));
          bad += o != oracle_disk_orientation(a, b, c);
          zeros += o == 0;
          ++checked;
        }
    }
    std::printf("   %d near-degenerate triples (points within 2 ulps of a geodesic): %d disagree with the oracle, %d exactly on it\n",
                checked, bad, zeros);
    RF_CHECK(bad == 0);
  }
  // exactly collinear: on a diameter (dyadic points of the direction (3, 4)), and rational
  // points of circles orthogonal to the unit circle (the exact template on CGAL::Gmpq)
  {
    const C a(0.375, 0.5), b(-0.1875, -0.25), c(0.09375, 0.125);
    RF_CHECK(H::orientation(a, b, c) == CGAL::ZERO && oracle_disk_orientation(a, b, c) == 0);
    RF_CHECK(RFI::collinear_strictly_between(a, c, b) && !RFI::collinear_strictly_between(c, a, b));
    RF_CHECK(H::orientation(a, b, C(0.09375, std::nextafter(0.125, 1.0))) == CGAL::NEGATIVE); // right of a -> b
    RF_CHECK(oracle_disk_orientation(a, b, C(0.09375, std::nextafter(0.125, 1.0))) == -1);
    // circles with centre c = (cx, 0), radius r, cx^2 = 1 + r^2: (5/4, 3/4), (13/12, 5/12), (17/15, 8/15),
    // rotated by (3/5, 4/5); points c + r ((1 - t^2)/(1 + t^2), 2t/(1 + t^2)) for rational t
    const Q circles[3][2] = {{Q(5, 4), Q(3, 4)}, {Q(13, 12), Q(5, 12)}, {Q(17, 15), Q(8, 15)}};
    int on_circle = 0, zero = 0, inside = 0, ideal = 0;
    for(const auto& cr : circles)
      for(int rot = 0; rot < 2; ++rot) {
        std::vector<Qc> pts;
        // t = 1/2, 2/3, 3/5 give the ideal end points of the three circles
        std::vector<Q> ts = {Q(1, 2), Q(-1, 2), Q(2, 3), Q(-2, 3), Q(3, 5), Q(-3, 5)};
        for(int num = -60; num <= 60; ++num) ts.push_back(Q(num, 61));
        std::sort(ts.begin(), ts.end());
        for(const Q& t : ts) {
          const Q den = Q(1) + t * t;
          Qc p(cr[0] - cr[1] * (Q(1) - t * t) / den, cr[1] * Q(2) * t / den); // the side facing the origin
          if(rot) p = Qc(Q(3, 5), Q(4, 5)) * p;
          const Q n2 = norm(p);
          if(n2 < Q(1)) { pts.push_back(p); ++inside; }
          else if(n2 == Q(1)) { pts.push_back(p); ++ideal; }
        }
        for(std::size_t i = 0; i + 2 < pts.size(); i += 1) {
          const Qc &a = pts[i], &b = pts[i + 1], &c = pts[i + 2];
          ++on_circle;
          const CGAL::Orientation o = RFI::disk_orientation_exact(a.re, a.im, b.re, b.im, c.re, c.im);
          zero += o == CGAL::ZERO && oracle_disk_orientation(a, b, c) == 0;
        }
      }
    std::printf("   %d rational triples on circles orthogonal to the unit circle (%d points inside, %d ideal): %d found collinear\n",
                on_circle, inside, ideal, zero);
    RF_CHECK(on_circle > 200 && zero == on_circle && ideal == 12);
  }
  // ideal points: the four exact doubles of the unit circle with interior points, all-ideal
  // triples, and rational ideal points (3/5, 4/5) with the exact template
  {
    const C ideal[4] = {C(1, 0), C(0, 1), C(-1, 0), C(0, -1)};
    int bad = 0;
    for(int s = 0; s < 2000; ++s) {
      const C a = ideal[s % 4], b = random_disk_point(rng, 0.999), c = (s % 3 == 0) ? ideal[(s + 1) % 4] : random_disk_point(rng, 0.9);
      bad += int(H::orientation(a, b, c)) != oracle_disk_orientation(a, b, c);
      bad += int(H::orientation(c, a, b)) != oracle_disk_orientation(c, a, b);
    }
    RF_CHECK(bad == 0);
    RF_CHECK(H::orientation(ideal[0], ideal[1], ideal[2]) == CGAL::POSITIVE && H::orientation(ideal[0], ideal[2], ideal[1]) == CGAL::NEGATIVE);
    RF_CHECK(H::orientation(ideal[0], C(0, 0), ideal[2]) == CGAL::ZERO); // the diameter [-1, 1]
    const Qc u(Q(3, 5), Q(4, 5)), v(Q(-4, 5), Q(3, 5)), w(Q(0), Q(-1)), in(Q(1, 10), Q(1, 3));
    const Qc tri[4] = {u, v, w, in};
    for(int i = 0; i < 4; ++i)
      for(int j = 0; j < 4; ++j)
        for(int k = 0; k < 4; ++k) {
          if(i == j || j == k || i == k) continue;
          RF_CHECK(int(RFI::disk_orientation_exact(tri[i].re, tri[i].im, tri[j].re, tri[j].im, tri[k].re, tri[k].im)) ==
                   oracle_disk_orientation(tri[i], tri[j], tri[k]));
        }
  }
  // binary128 coordinates: points within a few binary128 ulps of a geodesic
  {
    int bad = 0, zeros = 0;
    for(int s = 0; s < 300; ++s) {
      const C ad = random_disk_point(rng, 0.9), bd = random_disk_point(rng, 0.9);
      const std::complex<Quad> a(ad.real(), ad.imag()), b(bd.real(), bd.imag());
      const RFI::Disk_frame<Quad> f = RFI::frame_towards(a, b);
      const std::complex<Quad> c0 = H::point_at(f, Quad(0.37));
      for(int d = -2; d <= 2; ++d) {
        const std::complex<Quad> c(c0.real() + Quad(d) * std::numeric_limits<Quad>::epsilon() * Quad(0.25), c0.imag());
        const Qc A(RFI::exact_of(a.real()), RFI::exact_of(a.imag())), B(RFI::exact_of(b.real()), RFI::exact_of(b.imag())),
                 Cc(RFI::exact_of(c.real()), RFI::exact_of(c.imag()));
        const int o = int(H::orientation(a, b, c));
        bad += o != oracle_disk_orientation(A, B, Cc);
        zeros += o == 0;
      }
    }
    std::printf("   1500 binary128 triples near a geodesic: %d disagree with the oracle (%d exactly on it)\n", bad, zeros);
    RF_CHECK(bad == 0);
  }
}

/// the orientation of (p, q, r) of a cap by the gnomonic projection from p (great circles become
/// lines): with a rational basis (e, p x e) of the tangent plane at p, the 2D orientation of the
/// images q/(p.q) - p, r/(p.r) - p (exact rationals; needs p.q > 0 and p.r > 0)
static int oracle_sphere_orientation(const std::array<double, 3>& p, const std::array<double, 3>& q, const std::array<double, 3>& r)
{
  const std::array<Q, 3> P = {{Q(p[0]), Q(p[1]), Q(p[2])}}, Qv = {{Q(q[0]), Q(q[1]), Q(q[2])}}, R = {{Q(r[0]), Q(r[1]), Q(r[2])}};
  auto dot = [](const std::array<Q, 3>& a, const std::array<Q, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  auto cross = [](const std::array<Q, 3>& a, const std::array<Q, 3>& b) {
    return std::array<Q, 3>{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
  };
  // e: a rational vector orthogonal to p
  std::array<Q, 3> e = cross(P, std::array<Q, 3>{{Q(1), Q(0), Q(0)}});
  if(dot(e, e) == 0) e = cross(P, std::array<Q, 3>{{Q(0), Q(1), Q(0)}});
  const std::array<Q, 3> f = cross(P, e);
  auto image = [&](const std::array<Q, 3>& x) {
    const Q t = dot(P, x);
    std::array<Q, 3> g;
    for(int k = 0; k < 3; ++k) g[k] = x[k] / t - P[k];
    return std::array<Q, 2>{{dot(g, e), dot(g, f)}};
  };
  const std::array<Q, 2> a = image(Qv), b = image(R);
  return sign(a[0] * b[1] - a[1] * b[0]);
}

static void test_sphere_orientation()
{
  std::mt19937_64 rng(42);
  int bad = 0, zeros = 0, total = 0;
  for(int s = 0; s < 5000; ++s) {
    // triples of a cap (the oracle needs p.q, p.r > 0): random, and near a great circle
    std::array<double, 3> p, q;
    do p = random_unit(rng); while(p[2] < 0.2);
    do q = random_unit(rng); while(RFI::dot_3(p, q) < 0.2);
    std::array<double, 3> r;
    if(s % 2) {
      do r = random_unit(rng); while(RFI::dot_3(p, r) < 0.2);
    } else {
      const double t = std::uniform_real_distribution<double>(-0.3, 1.3)(rng);
      r = RFI::normalised_3(RFI::combine_3(1 - t, p, t, q));
      r[s % 3] = std::nextafter(r[s % 3], (s % 4) < 2 ? 2.0 : -2.0);
    }
    const int o = int(S::orientation(p, q, r));
    bad += o != oracle_sphere_orientation(p, q, r);
    zeros += o == 0;
    ++total;
  }
  std::printf("   sphere: %d triples (half within an ulp of a great circle): %d disagree with the gnomonic oracle\n", total, bad);
  RF_CHECK(bad == 0);
  const std::array<double, 3> x = {{1, 0, 0}}, y = {{0, 1, 0}}, z = {{0, 0, 1}}, xy = {{0.5, 0.5, 0}};
  RF_CHECK(S::orientation(x, y, z) == CGAL::POSITIVE && S::orientation(y, x, z) == CGAL::NEGATIVE);
  RF_CHECK(S::orientation(x, y, xy) == CGAL::ZERO);
  const std::array<Quad, 3> xq = {{Quad(1), Quad(0), Quad(0)}}, yq = {{Quad(0), Quad(1), Quad(0)}};
  const std::array<Quad, 3> eq = {{Quad(0.5), Quad(0.5), std::numeric_limits<Quad>::epsilon()}};
  RF_CHECK(S::orientation(xq, yq, eq) == CGAL::POSITIVE);
}

static void test_geodesic_segments()
{
  // against CGAL's exact segment intersection of the Klein chords
  typedef CGAL::Simple_cartesian<Q> EK;
  auto klein = [](const C& z) { const std::array<Q, 2> k = RFI::exact_klein_point(z); return EK::Point_2(k[0], k[1]); };
  std::mt19937_64 rng(43);
  int bad = 0, hits = 0, total = 0;
  for(int s = 0; s < 20000; ++s) {
    C p = random_disk_point(rng, 0.9), q = random_disk_point(rng, 0.9), r = random_disk_point(rng, 0.9), t = random_disk_point(rng, 0.9);
    if(s % 5 == 0) r = q;                                              // a common end point
    if(s % 7 == 0) { r = 0.5 * p; t = -0.25 * p; q = 2.0 * t; }       // one diameter: overlaps
    const bool mine = RFI::geodesic_segments_intersect(p, q, r, t);
    const bool ref = CGAL::do_intersect(EK::Segment_2(klein(p), klein(q)), EK::Segment_2(klein(r), klein(t)));
    bad += mine != ref;
    hits += mine;
    ++total;
  }
  std::printf("   %d pairs of geodesic segments (%d meeting): %d disagree with CGAL on the exact Klein chords\n", total, hits, bad);
  RF_CHECK(bad == 0);
  RF_CHECK(hits > 1000);
}

// ---------------------------------------------------------------------------------------------
// The Poincare-disk layout
// ---------------------------------------------------------------------------------------------

/// a geodesic triangulation of a region of H^2: the squares of a grid of spacing 2R/n in Klein
/// coordinates that lie in the Klein disk of radius R, split by a diagonal (Klein chords are
/// geodesics, so these are geodesic triangles), mapped to the Poincare disk z = k/(1 + sqrt(1 - |k|^2))
struct Region
{
  std::vector<C> z;                                  // per input vertex (used ones)
  std::vector<std::array<std::size_t, 3> > triangles;
};

static Region klein_grid_region(int n, double R)
{
  Region g;
  const int nv = n + 1;
  std::vector<C> all(nv * nv);
  std::vector<char> inside(nv * nv);
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nv; ++i) {
      const C k(-R + 2 * R * i / n, -R + 2 * R * j / n);
      inside[j * nv + i] = std::abs(k) < R;
      all[j * nv + i] = k / (1.0 + std::sqrt(1.0 - std::norm(k)));
    }
  g.z = all;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const std::size_t a = j * nv + i, b = a + 1, c = a + nv + 1, d = a + nv;
      if(!(inside[a] && inside[b] && inside[c] && inside[d])) continue;
      if((i + j) % 2) { g.triangles.push_back({{a, b, c}}); g.triangles.push_back({{a, c, d}}); }
      else { g.triangles.push_back({{a, b, d}}); g.triangles.push_back({{b, c, d}}); }
    }
  return g;
}

/// the disk automorphism sending z0 to 0 and z1 to the positive real axis
static Disk_automorphism normaliser(const C& z0, const C& z1)
{
  Disk_automorphism M;
  M.c = z0;
  M.rot = 1.0;
  const C w = M(z1);
  M.rot = std::conj(w) / std::abs(w);
  return M;
}

/// max over vertices of |N(layout) - N(truth)| with N the normaliser of the vertex nearest 0 and
/// its first neighbour, each computed from its own positions
static double compare_up_to_automorphism(const Itr& itr, const std::vector<C>& corner_z, const std::vector<C>& truth_of_vertex)
{
  Index c0 = 0;
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c)
    if(std::abs(truth_of_vertex[itr.origin(c)]) < std::abs(truth_of_vertex[itr.origin(c0)])) c0 = c;
  const Index c1 = Itr::next(c0);
  const Disk_automorphism Nl = normaliser(corner_z[c0], corner_z[c1]);
  const Disk_automorphism Nt = normaliser(truth_of_vertex[itr.origin(c0)], truth_of_vertex[itr.origin(c1)]);
  double e = 0;
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) e = (std::max)(e, std::abs(Nl(corner_z[c]) - Nt(truth_of_vertex[itr.origin(c)])));
  return e;
}

static void test_disk_layout_region()
{
  for(const double R : {0.6, 0.95, 0.999, 0.99999}) {
    const Region g = klein_grid_region(R < 0.9999 ? 24 : 80, R);
    Itr itr;
    std::vector<double> hl(3 * g.triangles.size());
    for(std::size_t f = 0; f < g.triangles.size(); ++f)
      for(int k = 0; k < 3; ++k) {
        // long double distances, so that the metric is exact to double rounding
        const std::complex<long double> a(g.z[g.triangles[f][k]].real(), g.z[g.triangles[f][k]].imag());
        const std::complex<long double> b(g.z[g.triangles[f][(k + 1) % 3]].real(), g.z[g.triangles[f][(k + 1) % 3]].imag());
        hl[3 * f + k] = double(test_disk_distance_ld(a, b));
      }
    RF_CHECK(itr.build(g.z.size(), g.triangles, hl) == Status::OK);
    std::vector<C> truth(itr.number_of_vertices());
    for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) truth[v] = g.z[itr.input_vertex(v)];
    // the region's positions are geodesic triangles, positively oriented
    std::size_t truth_bad = 0;
    for(Index f = 0; f < Index(itr.number_of_faces()); ++f)
      truth_bad += H::orientation(truth[itr.origin(3 * f)], truth[itr.origin(3 * f + 1)], truth[itr.origin(3 * f + 2)]) != CGAL::POSITIVE;
    RF_CHECK(truth_bad == 0);
    // interior vertices are flat: angle sums 2 pi
    std::vector<double> K;
    double area = 0;
    RF_CHECK(GC::curvatures_and_area<H>(itr, itr.lengths(), K, area));
    double kmax = 0;
    for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) if(!itr.is_boundary_vertex(v)) kmax = (std::max)(kmax, std::abs(K[v]));
    const RF::Disk_layout_result r = RF::layout_poincare_disk(itr, itr.lengths());
    RF_CHECK_MSG(r.status == Status::OK, r.message);
    RF_CHECK(r.injective && r.per_vertex && r.flipped_faces == 0 && r.boundary_intersections == 0);
    const double e = compare_up_to_automorphism(itr, r.corner_z, truth);
    // the diameter of the region
    double dmax = 0;
    for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) dmax = (std::max)(dmax, 2 * std::atanh(std::abs(truth[v])));
    std::printf("   Klein grid R = %g (%zu faces, up to distance %.1f from 0): interior max |K| %.2g; layout %s, positions %.2g after "
                "normalisation, length error %.2g\n", R, itr.number_of_faces(), dmax, kmax, RF::status_name(r.status), e,
                r.max_relative_length_error);
    RF_CHECK_LE(e, 1e-12);
    RF_CHECK_LE(r.max_relative_length_error, 1e-12);
    // the Hessian of vertex scaling is positive definite (strict convexity)
    Eigen::SparseMatrix<double> Hs;
    RF_CHECK(GC::vertex_scaling_hessian<H>(itr, itr.lengths(), Hs));
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > ldlt(Hs);
    RF_CHECK(ldlt.info() == Eigen::Success && ldlt.vectorD().minCoeff() > 0);
    if(R == 0.95) {
      // binary128: the same metric, positions to binary128 rounding of the input
      std::vector<std::complex<Quad> > zq;
      std::vector<Quad> lq(itr.number_of_edges());
      for(Index e2 = 0; e2 < Index(itr.number_of_edges()); ++e2) {
        const Index h = itr.edge_halfedge(e2);
        const C a = truth[itr.origin(h)], b = truth[itr.origin(Itr::next(h))];
        lq[e2] = H::distance(std::complex<Quad>(a.real(), a.imag()), std::complex<Quad>(b.real(), b.imag()));
      }
      const RF::Layout_result rq = RFI::layout_poincare_disk_t<Quad>(itr, lq, zq, std::vector<char>());
      RF_CHECK(rq.status == Status::OK);
      std::vector<C> zd(zq.size());
      for(std::size_t c = 0; c < zq.size(); ++c) zd[c] = C(GC::dbl(zq[c].real()), GC::dbl(zq[c].imag()));
      const double eq = compare_up_to_automorphism(itr, zd, truth);
      std::printf("   binary128 layout of R = 0.95: positions %.2g (the double rounding of the normalisation), length error %.2g\n", eq,
                  rq.max_relative_length_error);
      RF_CHECK_LE(eq, 1e-14);
      RF_CHECK_LE(rq.max_relative_length_error, 1e-28);
    }
  }
  // a closed surface without a cut and an empty one
  {
    const Mesh m = subdivided_octahedron(1);
    Itr itr;
    RF_CHECK(build(m, itr, [](std::size_t, std::size_t) { return 0.5; }));
    RF_CHECK(RF::layout_poincare_disk(itr, itr.lengths()).status == Status::WRONG_TOPOLOGY);
    RF_CHECK(RF::layout_poincare_disk(Itr(), std::vector<double>()).status == Status::EMPTY_MESH);
    std::vector<double> bad = itr.lengths();
    bad[0] = 5;
    RF_CHECK(RF::layout_poincare_disk(itr, bad).status == Status::TRIANGLE_INEQUALITY_VIOLATED);
  }
}

/// a disk with a cone point, cut open: the sector 0.25 < arg z < 2 pi - 0.25 of a polar grid
/// around 0 (rings at hyperbolic radii 0.3 k), its two bounding rays glued (the centre becomes a
/// cone of angle 2 pi - 0.5); laid out with the seam as the cut, it must reproduce the sector
static void test_disk_layout_cone_cut()
{
  const int rings = 6, rays = 24;
  const double gap = 0.5;
  auto sector = [&](int k, int j) { return k == 0 ? C(0, 0) : std::polar(std::tanh(0.15 * k), gap / 2 + j * (2 * PI - gap) / rays); };
  auto glued = [&](int k, int j) { return k == 0 ? std::size_t(0) : std::size_t(1 + (k - 1) * rays + (j % rays)); };
  std::vector<std::array<std::size_t, 3> > tris;
  std::vector<std::array<C, 3> > corner_truth;
  auto add = [&](int k0, int j0, int k1, int j1, int k2, int j2) {
    tris.push_back({{glued(k0, j0), glued(k1, j1), glued(k2, j2)}});
    corner_truth.push_back({{sector(k0, j0), sector(k1, j1), sector(k2, j2)}});
  };
  for(int j = 0; j < rays; ++j) {
    add(0, 0, 1, j, 1, j + 1);
    for(int k = 1; k < rings; ++k) { add(k, j, k + 1, j, k + 1, j + 1); add(k, j, k + 1, j + 1, k, j + 1); }
  }
  std::vector<double> l(3 * tris.size());
  for(std::size_t f = 0; f < tris.size(); ++f)
    for(int k = 0; k < 3; ++k) l[3 * f + k] = test_disk_distance(corner_truth[f][k], corner_truth[f][(k + 1) % 3]);
  Itr itr;
  RF_CHECK(itr.build(1 + rings * rays, tris, l) == Status::OK);
  std::vector<char> cut(itr.number_of_edges(), 0);
  std::size_t seam = 0;
  for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h) {
    const std::size_t a = itr.input_vertex(itr.origin(h)), b = itr.input_vertex(itr.target(h));
    const bool on_ray0 = [&](std::size_t v) { return v == 0 || (v - 1) % rays == 0; }(a) && (b == 0 || (b - 1) % rays == 0);
    if(on_ray0 && !itr.is_boundary_halfedge(h) && !cut[itr.edge(h)]) { cut[itr.edge(h)] = 1; ++seam; }
  }
  const RF::Disk_layout_result r = RF::layout_poincare_disk(itr, itr.lengths(), cut);
  RF_CHECK_MSG(r.status == Status::OK, r.message);
  RF_CHECK(!r.per_vertex && r.cut_edges == std::size_t(rings) && seam == std::size_t(rings));
  // compare per corner up to the automorphism fixed by the centre corner of face 0 and its next
  std::vector<C> truth(itr.number_of_halfedges());
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) truth[c] = corner_truth[itr.input_face(Itr::face(c))][c % 3];
  const Disk_automorphism Nl = normaliser(r.corner_z[0], r.corner_z[1]), Nt = normaliser(truth[0], truth[1]);
  double e = 0;
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) e = (std::max)(e, std::abs(Nl(r.corner_z[c]) - Nt(truth[c])));
  std::printf("   cone of angle 2 pi - 0.5 cut along its seam (%zu edges): %s, corners %.2g after normalisation, length error %.2g\n",
              seam, RF::status_name(r.status), e, r.max_relative_length_error);
  RF_CHECK_LE(e, 1e-12);
}

/// a fan of n isosceles hyperbolic triangles with legs L and apex angle alpha around one vertex
static void fan(int n, double L, double alpha, Itr& itr)
{
  std::vector<std::array<std::size_t, 3> > tris;
  std::vector<double> l;
  // the base from the cosine law in the stable form sinh(b/2) = sinh(L) sin(alpha/2)
  const double base = 2 * std::asinh(std::sinh(L) * std::sin(alpha / 2));
  for(int k = 0; k < n; ++k) {
    tris.push_back({{0, std::size_t(1 + k), std::size_t(1 + (k + 1) % n)}});
    l.push_back(L); l.push_back(base); l.push_back(L);
  }
  RF_CHECK(itr.build(n + 1, tris, l) == Status::OK);
}

static void test_disk_layout_folded()
{
  {
    // 6 faces with apex 2 pi / 6: flat, injective
    Itr itr;
    fan(6, 0.7, 2 * PI / 6, itr);
    const RF::Disk_layout_result r = RF::layout_poincare_disk(itr, itr.lengths());
    RF_CHECK_MSG(r.status == Status::OK, r.message);
  }
  {
    // 7 faces of apex 1.1: the cone angle 7.7 exceeds 2 pi by 1.42 > 1.1, so the face that closes
    // the fan is reversed
    Itr itr;
    fan(7, 0.7, 1.1, itr);
    const RF::Disk_layout_result r = RF::layout_poincare_disk(itr, itr.lengths());
    std::printf("   cone of angle 7.7: %s, %zu flipped faces, %zu boundary intersections\n", RF::status_name(r.status), r.flipped_faces,
                r.boundary_intersections);
    RF_CHECK(r.status == Status::LAYOUT_NOT_INJECTIVE && r.flipped_faces >= 1 && !r.injective);
  }
  {
    // a spiral strip of 1.5 turns in the disk, every face positive: the layout reproduces it and
    // its boundary crosses itself
    std::vector<C> z;
    std::vector<std::array<std::size_t, 3> > tris;
    const int steps = 90;
    for(int i = 0; i <= steps; ++i) {
      const double phi = 3 * PI * i / steps, a = 0.3 + 0.05 * phi / (2 * PI);
      z.push_back(std::polar(a, phi));          // inner, 2i
      z.push_back(std::polar(a + 0.15, phi));   // outer, 2i + 1
    }
    for(int i = 0; i < steps; ++i) {
      const std::size_t in0 = 2 * i, out0 = 2 * i + 1, in1 = 2 * i + 2, out1 = 2 * i + 3;
      tris.push_back({{in0, out0, out1}});
      tris.push_back({{in0, out1, in1}});
    }
    std::vector<double> l(3 * tris.size());
    for(std::size_t f = 0; f < tris.size(); ++f)
      for(int k = 0; k < 3; ++k) l[3 * f + k] = test_disk_distance(z[tris[f][k]], z[tris[f][(k + 1) % 3]]);
    Itr itr;
    RF_CHECK(itr.build(z.size(), tris, l) == Status::OK);
    std::size_t neg = 0;
    for(const auto& t : tris) neg += H::orientation(z[t[0]], z[t[1]], z[t[2]]) != CGAL::POSITIVE;
    RF_CHECK(neg == 0);
    const RF::Disk_layout_result r = RF::layout_poincare_disk(itr, itr.lengths());
    std::printf("   spiral strip of 1.5 turns: %s, %zu flipped faces, %zu boundary intersections\n", RF::status_name(r.status),
                r.flipped_faces, r.boundary_intersections);
    RF_CHECK(r.status == Status::LAYOUT_BOUNDARY_NOT_SIMPLE && r.flipped_faces == 0 && r.boundary_intersections > 0);
  }
  // the face check itself: the counterexample triangle is positive, its reverse is not
  {
    const std::vector<C> corners = {C(0.6, 0), C(0.285, 0.285), C(0, 0.6), C(0.6, 0), C(0, 0.6), C(0.285, 0.285)};
    RF_CHECK(RFI::count_non_positive_disk_faces(corners, 2) == 1);
    // a quadrilateral that is simple as a Euclidean polygon but not as a geodesic one: the side
    // from 0.6 to 0.6i bows past 0.285+0.285i, which is therefore on the far side of it from
    // -0.1-0.1i, so the geodesic side to -0.1-0.1i crosses it
    const std::vector<C> poly = {C(0.6, 0), C(0, 0.6), C(0.285, 0.285), C(-0.1, -0.1)};
    const std::vector<C> poly_ok = {C(0.6, 0), C(0.285, 0.285), C(0, 0.6), C(-0.1, -0.1)};
    std::vector<std::array<double, 2> > euclid;
    for(const C& z : poly) euclid.push_back({{z.real(), z.imag()}});
    std::printf("   quadrilateral (0.6, 0.6i, 0.285+0.285i, -0.1-0.1i): %zu Euclidean, %zu geodesic boundary intersections\n",
                RFI::count_boundary_self_intersections(euclid), RFI::count_disk_boundary_self_intersections(poly));
    RF_CHECK(RFI::count_boundary_self_intersections(euclid) == 0);
    RF_CHECK(RFI::count_disk_boundary_self_intersections(poly) == 1);
    RF_CHECK(RFI::count_disk_boundary_self_intersections(poly_ok) == 0);
  }
}

static void test_geodesic_arc()
{
  std::mt19937_64 rng(51);
  double on = 0, orth = 0, mid_on = 0;
  int sweep_bad = 0;
  for(int s = 0; s < 2000; ++s) {
    const C z1 = random_disk_point(rng, 0.95), z2 = random_disk_point(rng, 0.95);
    const RF::Geodesic_arc a = RF::geodesic_arc(z1, z2);
    if(a.straight) continue;
    on = (std::max)(on, (std::abs(std::abs(z1 - a.centre) - a.radius) + std::abs(std::abs(z2 - a.centre) - a.radius)) / a.radius);
    orth = (std::max)(orth, std::abs(std::norm(a.centre) - 1 - a.radius * a.radius) / std::norm(a.centre));
    // the hyperbolic midpoint lies on the circle, on the arc the flag says
    const C m = H::point_at(RFI::frame_towards(z1, z2), 0.5 * test_disk_distance(z1, z2));
    mid_on = (std::max)(mid_on, std::abs(std::abs(m - a.centre) - a.radius) / a.radius);
    const C p = z1 - a.centre, q = m - a.centre;
    sweep_bad += (p.real() * q.imag() - p.imag() * q.real() > 0) != a.counterclockwise;
  }
  print_figure("geodesic_arc: end points on the circle (relative)", on);
  print_figure("geodesic_arc: |c|^2 - 1 - r^2 (orthogonality)", orth);
  print_figure("geodesic_arc: hyperbolic midpoint on the circle", mid_on);
  RF_CHECK_LE(on, 1e-12);
  RF_CHECK_LE(orth, 1e-12);
  RF_CHECK_LE(mid_on, 1e-10);
  RF_CHECK(sweep_bad == 0);
  RF_CHECK(RF::geodesic_arc(C(0.3, 0.4), C(-0.15, -0.2)).straight);
  RF_CHECK(RF::geodesic_arc(C(0, 0), C(-0.15, 0.7)).straight);
  RF_CHECK(!RF::geodesic_arc(C(0.6, 0), C(0, 0.6)).straight);
}


// ---------------------------------------------------------------------------------------------
// Hyperbolic circle packings (internal/geometry/circle_packing_laws.h)
// ---------------------------------------------------------------------------------------------

/// the (eps, eta) length law of a face as a Face_law of geometry_conformance.h (H, or S when
/// `spherical`)
template <class FT>
struct Packing_law
{
  int eps[3];
  FT eta[3];
  bool spherical = false;
  bool face_lengths(const FT u[3], FT l[3], RF::Length_derivatives<FT>& d) const
  {
    return spherical ? RFI::spherical_packing_face_lengths(u, eps, eta, l, d) : RFI::hyperbolic_packing_face_lengths(u, eps, eta, l, d);
  }
  void lengths(const FT u[3], FT l[3]) const
  {
    RF::Length_derivatives<FT> d;
    if(!face_lengths(u, l, d)) for(int m = 0; m < 3; ++m) l[m] = FT(-1);
  }
  void derivatives(const FT u[3], const FT /*l*/[3], RF::Length_derivatives<FT>& d) const
  {
    FT l[3];
    face_lengths(u, l, d);
  }
  Packing_law mirrored() const
  {
    Packing_law r = *this;
    std::swap(r.eps[1], r.eps[2]);
    std::swap(r.eta[1], r.eta[2]);
    return r;
  }
  template <class FT2>
  Packing_law<FT2> as() const
  {
    Packing_law<FT2> r;
    for(int m = 0; m < 3; ++m) { r.eps[m] = eps[m]; r.eta[m] = FT2(eta[m]); }
    r.spherical = spherical;
    return r;
  }
};

static void test_packing_law()
{
  // the unified law against the cosine law written as in MATH_flow, in binary128, and its
  // derivative against differences
  std::mt19937_64 rng(61);
  std::uniform_real_distribution<double> U(0, 1);
  double law_err = 0, d_err = 0;
  for(int s = 0; s < 3000; ++s) {
    const int ei = int(s % 3) - 1, ej = int((s / 3) % 3) - 1;
    const double ui = ei > 0 || ei < 0 ? -0.05 - 2 * U(rng) : 2 * U(rng) - 1, uj = ej != 0 ? -0.05 - 2 * U(rng) : 2 * U(rng) - 1;
    const double eta = ei == 0 && ej == 0 ? 0.05 + U(rng) : (s % 2 ? U(rng) : 1.0 + 2 * U(rng));
    double l, di, dj;
    if(!RFI::hyperbolic_packing_length(ui, uj, ei, ej, eta, l, di, dj)) continue;
    const Quad ri = exp(Quad(ui)), rj = exp(Quad(uj)), ai = Quad(ei) * ri * ri, aj = Quad(ej) * rj * rj;
    const Quad ch = (Quad(4) * Quad(eta) * ri * rj + (1 + ai) * (1 + aj)) / ((1 - ai) * (1 - aj));
    const Quad lq = log(Quad(ch + sqrt(Quad(ch * ch - 1))));
    law_err = (std::max)(law_err, std::abs(l - GC::dbl(lq)) / l);
    // MATH_flow's derivative (c_i cosh l - c_j)/sinh l in binary128
    const Quad ci = (1 + ai) / (1 - ai), cj = (1 + aj) / (1 - aj), sh = sqrt(Quad(ch * ch - 1));
    const Quad Di = (ci * ch - cj) / sh, Dj = (cj * ch - ci) / sh;
    d_err = (std::max)(d_err, std::abs(di - GC::dbl(Di)) / std::abs(GC::dbl(Di)) + std::abs(dj - GC::dbl(Dj)) / std::abs(GC::dbl(Dj)));
  }
  print_figure("unified law vs MATH_flow's cosh form in binary128 (relative)", law_err);
  print_figure("dl/du vs MATH_flow's (c_i cosh l - c_j)/sinh l in binary128 (relative)", d_err);
  RF_CHECK_LE(law_err, 1e-13);
  RF_CHECK_LE(d_err, 1e-12);
  // eps = 0 is vertex scaling: eta = sinh^2(l0/2)/2 reproduces l0 at u = 0 and D = tanh(l/2)
  {
    double l, di, dj;
    const double l0 = 0.7;
    RF_CHECK(RFI::hyperbolic_packing_length(0.0, 0.0, 0, 0, 0.5 * std::pow(std::sinh(0.35), 2), l, di, dj));
    RF_CHECK_LE(std::abs(l - l0), 1e-15);
    RF_CHECK_LE(std::abs(di - std::tanh(0.35)) + std::abs(dj - std::tanh(0.35)), 1e-15);
  }
  // tangential: l = g_i + g_j
  {
    double l, di, dj;
    const double gi = 0.3, gj = 1.7;
    RF_CHECK(RFI::hyperbolic_packing_length(std::log(std::tanh(gi / 2)), std::log(std::tanh(gj / 2)), 1, 1, 1.0, l, di, dj));
    RF_CHECK_LE(std::abs(l - (gi + gj)), 1e-14);
    RF_CHECK_LE(std::abs(di - std::sinh(gi)) + std::abs(dj - std::sinh(gj)), 1e-13);
  }
}

static void test_packing_conformance()
{
  std::mt19937_64 rng(62);
  std::uniform_real_distribution<double> U(0, 1);
  struct Kind { const char* name; int eps; double eta_lo, eta_hi; bool convex; };
  const Kind kinds[] = {{"Thurston (eta = cos Phi in [0, 1])", 1, 0.0, 1.0, true}, {"tangential (eta = 1)", 1, 1.0, 1.0, true},
                        {"inversive distance (eta in [1, 3])", 1, 1.0, 3.0, false}, {"virtual radius (eps = -1)", -1, 1.0, 3.0, false}};
  for(const Kind& k : kinds) {
    Conformance_summary sum;
    for(int s = 0; s < 300; ++s) {
      Packing_law<double> law;
      for(int m = 0; m < 3; ++m) { law.eps[m] = k.eps; law.eta[m] = k.eta_lo + (k.eta_hi - k.eta_lo) * U(rng); }
      double u[3];
      for(double& x : u) x = k.eps > 0 ? -0.05 - 2.5 * U(rng) : -0.3 - 2 * U(rng);
      GC::Block_figures fig;
      if(GC::check_face_block<H>(law, law, law.as<Quad>(), u, fig)) sum.add(fig);
      else ++sum.refused;
    }
    print_summary((std::string("H x ") + k.name).c_str(), sum);
    RF_CHECK(sum.faces >= (k.eps > 0 ? 290 : 100)); // (eps = -1 needs a_i + a_j + 2 eta r_i r_j > 0)
    RF_CHECK_LE(sum.fd_double, 1e-8);
    RF_CHECK_LE(sum.fd_quad, 1e-11);
    RF_CHECK_LE(sum.symmetry, 5e-14);
    if(k.convex) RF_CHECK(sum.min_eigen > 0); // Chow-Luo: strictly convex per face
  }
  // the spherical law: cos l = cos g_i cos g_j - eta sin g_i sin g_j against binary128, and the
  // conformance of S x {Thurston, tangential} (circles of radii below pi/4: valid faces)
  {
    double law_err = 0;
    for(int s = 0; s < 1000; ++s) {
      const double gi = 0.01 + 1.2 * U(rng), gj = 0.01 + 1.2 * U(rng), eta = U(rng);
      double l, di, dj;
      if(!RFI::spherical_packing_length(std::log(std::tan(gi / 2)), std::log(std::tan(gj / 2)), 1, 1, eta, l, di, dj)) continue;
      const Quad c = cos(Quad(gi)) * cos(Quad(gj)) - Quad(eta) * sin(Quad(gi)) * sin(Quad(gj));
      const Quad lq = atan2(Quad(sqrt(Quad(1 - c * c))), c);
      law_err = (std::max)(law_err, std::abs(l - GC::dbl(lq)) / l);
    }
    print_figure("spherical law vs cos g_i cos g_j - eta sin g_i sin g_j in binary128 (relative)", law_err);
    RF_CHECK_LE(law_err, 1e-13);
    for(const double eta_lo : {0.0, 1.0}) {
      Conformance_summary sum;
      for(int s = 0; s < 300; ++s) {
        Packing_law<double> law;
        law.spherical = true;
        for(int m = 0; m < 3; ++m) { law.eps[m] = 1; law.eta[m] = eta_lo + (1 - eta_lo) * U(rng); }
        double u[3];
        for(double& x : u) x = std::log(std::tan(0.5 * (0.02 + 0.75 * U(rng))));
        GC::Block_figures fig;
        if(GC::check_face_block<S>(law, law, law.as<Quad>(), u, fig)) sum.add(fig);
        else ++sum.refused;
      }
      print_summary(eta_lo == 0 ? "S x Thurston" : "S x tangential", sum);
      RF_CHECK(sum.faces >= 290);
      RF_CHECK_LE(sum.fd_double, 1e-8);
      RF_CHECK_LE(sum.fd_quad, 1e-11);
      RF_CHECK_LE(sum.symmetry, 5e-14);
    }
  }
  // the tangential closed forms against the law and the geometry
  double angle_err = 0, block_err = 0;
  for(int s = 0; s < 500; ++s) {
    double u[3];
    for(double& x : u) x = -0.01 - 4 * U(rng);
    RF::Triangle<double> t;
    RF::Face_block<double> b;
    double l[3];
    RF_CHECK(RFI::tangential_face(u, t, b, l));
    Packing_law<double> law;
    for(int m = 0; m < 3; ++m) { law.eps[m] = 1; law.eta[m] = 1.0; }
    double J[3][3];
    if(!GC::model_block<H>(law, u, J)) continue;
    double th[3];
    GC::angles_at<H>(law, u, th);
    double big = 0;
    for(int a = 0; a < 3; ++a) for(int c = 0; c < 3; ++c) big = (std::max)(big, std::abs(J[a][c]));
    for(int m = 0; m < 3; ++m) {
      angle_err = (std::max)(angle_err, std::abs(t.angle[m] - th[m]) / th[m]);
      block_err = (std::max)(block_err, (std::abs(b.off[m] - J[m][(m + 1) % 3]) + std::abs(b.diag[m] - J[m][m])) / big);
    }
  }
  print_figure("tangential closed forms vs the law and the geometry: angles (relative)", angle_err);
  print_figure("tangential closed forms vs the law and the geometry: blocks (relative)", block_err);
  RF_CHECK_LE(angle_err, 1e-12);
  RF_CHECK_LE(block_err, 1e-12);
}

/// angles of a face with ideal corners as a function of u (for differences)
template <class FT>
static bool horocyclic_angles(const FT u[3], const FT eta[3], const bool ideal[3], FT th[3])
{
  RF::Triangle<FT> t;
  RF::Face_block<FT> b;
  if(!RFI::horocyclic_face(u, eta, ideal, t, b)) return false;
  for(int m = 0; m < 3; ++m) th[m] = t.angle[m];
  return true;
}

static void test_horocyclic_faces()
{
  std::mt19937_64 rng(63);
  std::uniform_real_distribution<double> U(0, 1);
  double limit_err = 0, limit_err_30 = 0, fd_err = 0, sym_err = 0, closed_err = 0;
  int faces = 0;
  for(int s = 0; s < 600; ++s) {
    const int n_ideal = 1 + s % 2;
    const bool tangential = (s / 2) % 2 == 0;
    bool ideal[3] = {false, false, false};
    const int first = int(s / 4) % 3;
    for(int k = 0; k < n_ideal; ++k) ideal[(first + k) % 3] = true;
    double u[3], eta[3];
    for(int m = 0; m < 3; ++m) { u[m] = ideal[m] ? 0.0 : -0.05 - 2.5 * U(rng); eta[m] = tangential ? 1.0 : U(rng); }
    RF::Triangle<double> t;
    RF::Face_block<double> b;
    if(!RFI::horocyclic_face(u, eta, ideal, t, b)) continue;
    ++faces;
    // the limit of the finite face: the ideal corners as circles of radius 30 and 60 (binary128;
    // 1 - tanh(30) = 1.8e-26 is still far above its resolution)
    for(const int radius : {30, 60}) {
      Quad uq[3], etaq[3], l[3];
      RF::Length_derivatives<Quad> d;
      const int eps[3] = {1, 1, 1};
      for(int m = 0; m < 3; ++m) { uq[m] = ideal[m] ? Quad(log(tanh(Quad(radius / 2)))) : Quad(u[m]); etaq[m] = Quad(eta[m]); }
      RF_CHECK(RFI::hyperbolic_packing_face_lengths(uq, eps, etaq, l, d));
      RF::Triangle<Quad> tq;
      RF_CHECK(H::triangle(l, tq));
      double& e = radius == 30 ? limit_err_30 : limit_err;
      for(int m = 0; m < 3; ++m) e = (std::max)(e, std::abs(t.angle[m] - GC::dbl(tq.angle[m])) / (std::max)(t.angle[m], 1e-3));
    }
    // the block against binary128 differences of the closed form's angles, both orders of the
    // off-diagonal entry
    {
      const Quad etaq[3] = {Quad(eta[0]), Quad(eta[1]), Quad(eta[2])};
      Quad D[3][3];
      for(int c = 0; c < 3; ++c) {
        for(int a = 0; a < 3; ++a) D[a][c] = 0;
        if(ideal[c]) continue;
        Quad th[4][3];
        const int steps[4] = {2, 1, -1, -2};
        const Quad h("1e-8");
        bool ok = true;
        for(int st = 0; st < 4; ++st) {
          Quad v[3] = {Quad(u[0]), Quad(u[1]), Quad(u[2])};
          v[c] += Quad(steps[st]) * h;
          ok = ok && horocyclic_angles(v, etaq, ideal, th[st]);
        }
        RF_CHECK(ok);
        for(int a = 0; a < 3; ++a) D[a][c] = (-th[0][a] + 8 * th[1][a] - 8 * th[2][a] + th[3][a]) / (12 * h);
      }
      double big = 1e-300;
      for(int a = 0; a < 3; ++a) for(int c = 0; c < 3; ++c) big = (std::max)(big, std::abs(GC::dbl(D[a][c])));
      for(int m = 0; m < 3; ++m) {
        const int p = (m + 1) % 3;
        fd_err = (std::max)(fd_err, std::abs(b.diag[m] - GC::dbl(D[m][m])) / big);
        fd_err = (std::max)(fd_err, std::abs(b.off[m] - GC::dbl(D[m][p])) / big);
        sym_err = (std::max)(sym_err, std::abs(GC::dbl(Quad(D[m][p] - D[p][m]))) / big);
      }
    }
    // the tangential closed forms (plan 4.4.2, written here in t = e^u)
    if(tangential) {
      if(n_ideal == 1) {
        int k = 0;
        while(!ideal[k]) ++k;
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        const double ti = std::exp(u[i]), tj = std::exp(u[j]);
        const double thi = 2 * std::atan(std::sqrt(tj / ti) * (1 - ti) / (1 + tj));
        const double Jii = -std::sin(thi) * (1 + ti) / (2 * (1 - ti)), Jij = std::sin(thi) * (1 - tj) / (2 * (1 + tj));
        closed_err = (std::max)(closed_err, std::abs(t.angle[i] - thi) + std::abs(b.diag[i] - Jii) + std::abs(b.off[i] - Jij));
      } else {
        int i = 0;
        while(ideal[i]) ++i;
        const double ti = std::exp(u[i]);
        const double thi = 2 * std::atan((1 - ti) / (2 * std::sqrt(ti)));
        const double Jii = -std::sin(thi) * (1 + ti) / (2 * (1 - ti));
        closed_err = (std::max)(closed_err, std::abs(t.angle[i] - thi) + std::abs(b.diag[i] - Jii));
      }
    }
  }
  std::printf("   %d faces with one or two ideal corners (tangential and Thurston)\n", faces);
  print_figure("angles vs finite faces whose ideal corners are circles of radius 30 (binary128)", limit_err_30);
  print_figure("angles vs finite faces whose ideal corners are circles of radius 60 (binary128)", limit_err);
  print_figure("block vs binary128 differences (relative to the block)", fd_err);
  print_figure("symmetry of the differences", sym_err);
  print_figure("tangential closed forms in t", closed_err);
  RF_CHECK(faces > 400);
  RF_CHECK_LE(limit_err, 1e-12);
  RF_CHECK_LE(fd_err, 1e-12);
  RF_CHECK_LE(sym_err, 1e-12);
  RF_CHECK_LE(closed_err, 1e-13);
  // the maximal packing of a flower: one interior circle, n horocycles around it; Newton on its
  // single unknown (the faces' blocks) makes the angle sum 2 pi, and the ideal n-gon has area (n - 2) pi
  for(int n = 4; n <= 9; ++n) {
    double u = -1;
    std::vector<double> err;
    double area = 0;
    for(int it = 0; it < 30; ++it) {
      double sum = 0, J = 0;
      area = 0;
      const double uu[3] = {u, 0, 0}, eta[3] = {1, 1, 1};
      const bool ideal[3] = {false, true, true};
      RF::Triangle<double> t;
      RF::Face_block<double> b;
      RF_CHECK(RFI::horocyclic_face(uu, eta, ideal, t, b));
      sum = n * t.angle[0];
      J = n * b.diag[0];
      area = n * t.area;
      err.push_back(std::abs(2 * PI - sum));
      if(err.back() < 1e-14) break;
      u -= (sum - 2 * PI) / J; // d(sum)/du = J
    }
    std::printf("   flower of %d horocycles: angle sum error by Newton step", n);
    for(double e : err) std::printf(" %.1e", e);
    std::printf("; area %.15g, (n - 2) pi = %.15g\n", area, (n - 2) * PI);
    RF_CHECK(err.back() < 1e-14 && err.size() <= 8);
    RF_CHECK_LE(std::abs(area - (n - 2) * PI), 1e-13);
  }
}


/// the triangular lattice of spacing 1 inside the disk of radius R, triangulated (a disk)
static Mesh hexagonal_disk(double R)
{
  Mesh m;
  std::map<std::pair<int, int>, std::size_t> id;
  const int n = int(R) + 2;
  auto pos = [](int i, int j) { return std::array<double, 3>{{i + 0.5 * j, 0.5 * std::sqrt(3.0) * j, 0.0}}; };
  auto inside = [&](int i, int j) { const auto p = pos(i, j); return p[0] * p[0] + p[1] * p[1] <= R * R; };
  auto vertex = [&](int i, int j) {
    const auto key = std::make_pair(i, j);
    auto it = id.find(key);
    if(it != id.end()) return it->second;
    m.points.push_back(pos(i, j));
    return id[key] = m.points.size() - 1;
  };
  for(int j = -n; j <= n; ++j)
    for(int i = -2 * n; i <= 2 * n; ++i) {
      if(inside(i, j) && inside(i + 1, j) && inside(i, j + 1)) m.triangles.push_back({{vertex(i, j), vertex(i + 1, j), vertex(i, j + 1)}});
      if(inside(i + 1, j) && inside(i + 1, j + 1) && inside(i, j + 1)) m.triangles.push_back({{vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)}});
    }
  return m;
}

/// the maximal packing of a disk triangulation with the coefficient eta on every edge, by
/// Newton's method written here on the models (finite faces: the unified law and the geometry;
/// faces with ideal corners: horocyclic_face); u per vertex (0 at the horocycles); returns the
/// max |K| of every iterate
static std::vector<double> maximal_packing_newton(const Itr& itr, double eta0, std::vector<double>& u)
{
  const int nv = int(itr.number_of_vertices());
  std::vector<int> index(nv, -1);
  int n = 0;
  for(int v = 0; v < nv; ++v) if(!itr.is_boundary_vertex(Index(v))) index[v] = n++;
  u.assign(nv, 0.0);
  for(int v = 0; v < nv; ++v) if(index[v] >= 0) u[v] = -1.0;
  const std::vector<double> eta(itr.number_of_edges(), eta0);
  auto evaluate = [&](const std::vector<double>& w, Eigen::VectorXd& K, Eigen::SparseMatrix<double>* Hm) {
    K = Eigen::VectorXd::Constant(n, 2 * PI);
    std::vector<Eigen::Triplet<double> > trip;
    for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
      double uf[3], ef[3];
      bool id[3];
      int n_ideal = 0;
      for(int m = 0; m < 3; ++m) {
        const Index v = itr.origin(3 * f + Index(m));
        uf[m] = w[v]; id[m] = index[v] < 0; n_ideal += id[m]; ef[m] = eta0;
      }
      double th[3], J[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
      if(n_ideal == 0) {
        Packing_law<double> law;
        for(int m = 0; m < 3; ++m) { law.eps[m] = 1; law.eta[m] = eta0; }
        if(!GC::model_block<H>(law, uf, J) || !GC::angles_at<H>(law, uf, th)) return false;
      } else {
        RF::Triangle<double> t;
        RF::Face_block<double> b;
        if(!RFI::horocyclic_face(uf, ef, id, t, b)) return false;
        for(int m = 0; m < 3; ++m) {
          th[m] = t.angle[m];
          J[m][m] = b.diag[m];
          J[m][(m + 1) % 3] = J[(m + 1) % 3][m] = b.off[m];
        }
      }
      for(int a = 0; a < 3; ++a) {
        const int ia = index[itr.origin(3 * f + Index(a))];
        if(ia < 0) continue;
        K[ia] -= th[a];
        for(int c = 0; c < 3; ++c) {
          const int ic = index[itr.origin(3 * f + Index(c))];
          if(ic >= 0 && Hm) trip.emplace_back(ia, ic, -J[a][c]);
        }
      }
    }
    if(Hm) { Hm->resize(n, n); Hm->setFromTriplets(trip.begin(), trip.end()); }
    return true;
  };
  std::vector<double> errors;
  Eigen::VectorXd K;
  Eigen::SparseMatrix<double> Hm;
  if(!evaluate(u, K, &Hm)) return errors;
  errors.push_back(K.cwiseAbs().maxCoeff());
  for(int it = 0; it < 30 && errors.back() > 1e-13; ++it) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > ldlt(Hm);
    const Eigen::VectorXd du = ldlt.solve(-K);
    bool stepped = false;
    for(double t = 1; t > 1e-8 && !stepped; t *= 0.5) {
      std::vector<double> w(u);
      bool negative = true;
      for(int v = 0; v < nv; ++v) if(index[v] >= 0) { w[v] += t * du[index[v]]; negative = negative && w[v] < 0; }
      Eigen::VectorXd Kw;
      Eigen::SparseMatrix<double> Hw;
      if(!negative || !evaluate(w, Kw, &Hw) || !(Kw.cwiseAbs().maxCoeff() < errors.back())) continue;
      u = w; K = Kw; Hm = Hw;
      errors.push_back(K.cwiseAbs().maxCoeff());
      stepped = true;
    }
    if(!stepped) break;
  }
  return errors;
}

static void test_maximal_packing_layout()
{
  for(const double R : {3.0, 6.5}) {
    for(const double eta0 : {1.0, 0.8}) {
      Mesh m = hexagonal_disk(R);
      Itr itr;
      RF_CHECK(build(m, itr, [](std::size_t, std::size_t) { return 1.0; }));
      if(R > 5) {
        // two ears: a face on a boundary edge (b, a, x) and one on its new edge (x, a, y); x and y
        // have no finite neighbour, so they are placed through the ears
        Index h = 0;
        while(!itr.is_boundary_halfedge(h)) ++h;
        const std::size_t a = itr.input_vertex(itr.origin(h)), b = itr.input_vertex(itr.target(h));
        const std::size_t x = m.points.size(), y = x + 1;
        m.points.push_back({{0, 0, 0}});
        m.points.push_back({{0, 0, 0}});
        m.triangles.push_back({{b, a, x}});
        m.triangles.push_back({{x, a, y}});
        RF_CHECK(build(m, itr, [](std::size_t, std::size_t) { return 1.0; }));
      }
      RF_CHECK(GC::euler_characteristic(itr) == 1);
      std::vector<double> u;
      const std::vector<double> errors = maximal_packing_newton(itr, eta0, u);
      RF_CHECK(!errors.empty() && errors.back() <= 1e-13);
      std::vector<char> ideal(itr.number_of_vertices());
      std::size_t nb = 0;
      Index seed = 0;
      double far = -1;
      for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) {
        ideal[v] = itr.is_boundary_vertex(v);
        nb += ideal[v];
        const auto& p = m.points[itr.input_vertex(v)];
        if(!ideal[v] && (far < 0 || p[0] * p[0] + p[1] * p[1] < far)) { far = p[0] * p[0] + p[1] * p[1]; seed = v; }
      }
      const std::vector<double> eta(itr.number_of_edges(), eta0);
      const RFI::Packing_disk_layout L = RFI::layout_packing_in_disk(itr, u, eta, ideal, seed);
      RF_CHECK_MSG(L.status == Status::OK, L.message);
      // the total area of the faces: an ideal polygon of nb vertices, (nb - 2) pi
      double area = 0;
      for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
        bool any = false;
        for(int k = 0; k < 3; ++k) any = any || ideal[itr.origin(3 * f + Index(k))];
        if(any) area += PI - L.corner_angle[3 * f] - L.corner_angle[3 * f + 1] - L.corner_angle[3 * f + 2];
        else {
          double l[3];
          for(int k = 0; k < 3; ++k) {
            const Index a = itr.origin(Itr::next(3 * f + Index(k))), b = itr.origin(Itr::prev(3 * f + Index(k)));
            l[k] = test_disk_distance(L.centre[a], L.centre[b]);
          }
          area += H::area(l);
        }
      }
      // every pair of adjacent circles (finite or horocycles) has the inversive distance eta:
      // (d^2 - r1^2 - r2^2)/(2 r1 r2) of the drawn Euclidean circles (Moebius-invariant)
      double inv = 0;
      for(Index e = 0; e < Index(itr.number_of_edges()); ++e) {
        const Index h = itr.edge_halfedge(e), a = itr.origin(h), b = itr.target(h);
        const double d = std::abs(L.drawn_centre[a] - L.drawn_centre[b]), r1 = L.drawn_radius[a], r2 = L.drawn_radius[b];
        inv = (std::max)(inv, std::abs((d * d - r1 * r1 - r2 * r2) / (2 * r1 * r2) - eta0));
      }
      std::string trail;
      for(double e : errors) { char b[32]; std::snprintf(b, sizeof b, " %.1e", e); trail += b; }
      std::printf("   hexagonal disk R = %g, eta = %g (%zu interior, %zu horocycles): Newton%s; layout %s, %zu ears; area %.15g vs (m - 2) pi "
                  "%.15g; inversive distances of adjacent circles to %.2g\n", R, eta0, itr.number_of_vertices() - nb, nb, trail.c_str(),
                  RF::status_name(L.status), L.ears, area, (nb - 2) * PI, inv);
      RF_CHECK_LE(std::abs(area - (nb - 2) * PI) / ((nb - 2) * PI), 1e-12);
      RF_CHECK_LE(inv, 1e-9);
      RF_CHECK(std::abs(L.centre[seed]) == 0);
      RF_CHECK(L.ears == (R > 5 ? 2u : 0u));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Corpus: genus >= 2 meshes
// ---------------------------------------------------------------------------------------------

static void test_corpus_genus2plus()
{
  const char* names[] = {"cgal_eight.off", "igl_3holes.off", "cgal_elephant.off", "igl_fertility.off", "cgal_femur.off",
                         "cgal_turbine.off", "cgal_cheese.off"};
  for(const char* name : names) {
    const std::string path = ricci_flow_test::corpus_path(std::string("genus2plus/") + name);
    RF::Polygon_soup soup;
    std::string detail;
    const Status rs = RF::IO::read_polygon_soup(path, soup, &detail);
    RF_CHECK_MSG(rs == Status::OK, "read " + path + ": " + detail);
    if(rs != Status::OK) continue;
    Itr itr;
    const RF::Input_report rep = RF::make_intrinsic_triangulation(soup, itr);
    RF_CHECK_MSG(bool(rep), rep.message);
    if(!rep) continue;
    const long chi = GC::euler_characteristic(itr);
    RF_CHECK(chi <= -2);
    const std::vector<double> lE = itr.lengths();
    const double lmax = *std::max_element(lE.begin(), lE.end());
    // the hyperbolic metric of the Euclidean class: sinh(l/2) = c l_E / 2, c = 1/max l_E; every
    // Euclidean-valid face is hyperbolic-valid (2 asinh is subadditive)
    std::vector<double> lH(lE.size()), lS(lE.size());
    for(std::size_t e = 0; e < lE.size(); ++e) lH[e] = 2 * std::asinh(0.5 * lE[e] / lmax);
    std::size_t invalid_h = 0;
    for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
      double l[3];
      GC::face_lengths(itr, lH, f, l);
      invalid_h += !H::is_valid_triangle(l[0], l[1], l[2]);
    }
    // a spherical one: sin(l/2) = c l_E / 2, c halved from 1/max l_E until every face is valid
    double c = 1 / lmax;
    std::size_t invalid_s = 0;
    int halvings = 0;
    for(;; c /= 2, ++halvings) {
      for(std::size_t e = 0; e < lE.size(); ++e) lS[e] = 2 * std::asin(0.5 * c * lE[e]);
      invalid_s = 0;
      for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
        double l[3];
        GC::face_lengths(itr, lS, f, l);
        invalid_s += !S::is_valid_triangle(l[0], l[1], l[2]);
      }
      if(invalid_s == 0 || halvings > 10) break;
    }
    double area_h = 0, area_s = 0;
    const double gb_h = GC::gauss_bonnet_residual<H>(itr, lH, &area_h), gb_s = GC::gauss_bonnet_residual<S>(itr, lS, &area_s);
    // the blocks of every face against double differences, of every 16th against binary128 ones
    Conformance_summary sum_h, sum_s;
    for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
      for(int g = 0; g < 2; ++g) {
        double l[3];
        GC::face_lengths(itr, g == 0 ? lH : lS, f, l);
        const double u[3] = {0, 0, 0};
        GC::Block_figures fig;
        bool ok;
        const Quad lq[3] = {Quad(l[0]), Quad(l[1]), Quad(l[2])};
        if(g == 0) {
          const GC::Vertex_scaling_law<H, double> law(l);
          if(f % 16 == 0) ok = GC::check_face_block<H>(law, law, GC::Vertex_scaling_law<H, Quad>(lq), u, fig);
          else {
            ok = GC::double_difference_error<H>(law, u, fig.fd_double);
            fig.min_eigen = 1;
          }
          if(ok) sum_h.add(fig); else ++sum_h.refused;
        } else {
          const GC::Vertex_scaling_law<S, double> law(l);
          ok = GC::double_difference_error<S>(law, u, fig.fd_double);
          if(ok) sum_s.add(fig); else ++sum_s.refused;
        }
      }
    }
    // the vertex-scaling Hessian of the hyperbolic metric: positive definite
    Eigen::SparseMatrix<double> Hs;
    const bool assembled = GC::vertex_scaling_hessian<H>(itr, lH, Hs);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > ldlt;
    double dmin = 0;
    if(assembled) { ldlt.compute(Hs); dmin = ldlt.info() == Eigen::Success ? ldlt.vectorD().minCoeff() / ldlt.vectorD().maxCoeff() : -1; }
    std::printf("   %s (V %zu, F %zu, chi %ld): invalid faces H %zu, S %zu (c = 2^-%d/max l); Gauss-Bonnet with area H %.2g (A %.4g), "
                "S %.2g (A %.4g); blocks vs FD: H %.2g (binary128 on 1/16: %.2g), S %.2g, refused %d + %d; "
                "Hessian LDL' min D/max D %.2g\n",
                name, itr.number_of_vertices(), itr.number_of_faces(), chi, invalid_h, invalid_s, halvings, gb_h, area_h, gb_s, area_s,
                sum_h.fd_double, sum_h.fd_quad, sum_s.fd_double, sum_h.refused, sum_s.refused, dmin);
    RF_CHECK(invalid_h == 0 && invalid_s == 0);
    RF_CHECK(gb_h >= 0 && gb_s >= 0);
    RF_CHECK_LE(gb_h, 1e-14);
    RF_CHECK_LE(gb_s, 1e-14);
    RF_CHECK(sum_h.refused == 0 && sum_s.refused == 0);
    RF_CHECK_LE(sum_h.fd_double, 2e-8);
    RF_CHECK_LE(sum_s.fd_double, 2e-8);
    RF_CHECK_LE(sum_h.fd_quad, 1e-10);
    RF_CHECK(sum_h.min_eigen > 0);
    RF_CHECK(assembled && dmin > 0);
  }
}

/// the area of a hyperbolic metric by L'Huilier's formula written here in long double,
/// tan(A/4) = sqrt(tanh(s/2) tanh((s - a)/2) tanh((s - b)/2) tanh((s - c)/2)) (independent of the
/// angle sums that the flow drives)
static long double lhuilier_area(const Itr& itr, const std::vector<double>& l)
{
  long double A = 0;
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    double x[3];
    GC::face_lengths(itr, l, f, x);
    const long double s = 0.5L * ((long double)x[0] + x[1] + x[2]);
    A += 4 * std::atan(std::sqrt(std::tanh(s / 2) * std::tanh((s - x[0]) / 2) * std::tanh((s - x[1]) / 2) * std::tanh((s - x[2]) / 2)));
  }
  return A;
}

/// Newton's method for the hyperbolic metric of curvature 0 in the vertex-scaling class of the
/// Ptolemy coordinates `p0` (per edge), written here on the model's angles and blocks only (no
/// flips: a face that degenerates stops it): du = -H^{-1} K, halved until every face is valid and
/// max |K| decreases. Returns "CONVERGED" (max |K| <= 1e-13), "STUCK" (no step found) or
/// "NOT_CONVERGED" (after `max_iterations`); `errors` the max |K| of every iterate.
static std::string hyperbolic_newton_without_flips(const Itr& itr, const std::vector<double>& p0, int max_iterations,
                                                   std::vector<double>& l, std::vector<double>& errors)
{
  const int n = int(itr.number_of_vertices());
  std::vector<double> u(n, 0.0);
  auto lengths = [&](const std::vector<double>& w) {
    std::vector<double> x(p0.size());
    for(Index e = 0; e < Index(p0.size()); ++e) {
      const Index h = itr.edge_halfedge(e);
      x[e] = H::length_from_ptolemy(std::exp(0.5 * (w[itr.origin(h)] + w[itr.target(h)])) * p0[e]);
    }
    return x;
  };
  auto max_abs = [](const std::vector<double>& K) { double m = 0; for(double k : K) m = (std::max)(m, std::abs(k)); return m; };
  l = lengths(u);
  std::vector<double> K;
  double area;
  if(!GC::curvatures_and_area<H>(itr, l, K, area)) return "STUCK";
  errors.assign(1, max_abs(K));
  for(int it = 0; it < max_iterations; ++it) {
    if(errors.back() <= 1e-13) return "CONVERGED";
    Eigen::SparseMatrix<double> Hs;
    GC::vertex_scaling_hessian<H>(itr, l, Hs);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > ldlt(Hs);
    if(ldlt.info() != Eigen::Success) return "STUCK";
    Eigen::VectorXd k(n);
    for(int v = 0; v < n; ++v) k[v] = K[v];
    const Eigen::VectorXd du = ldlt.solve(-k);
    bool stepped = false;
    for(double t = 1; t > 1e-6 && !stepped; t *= 0.5) {
      std::vector<double> w(u);
      for(int v = 0; v < n; ++v) w[v] += t * du[v];
      const std::vector<double> lw = lengths(w);
      std::vector<double> Kw;
      if(!GC::curvatures_and_area<H>(itr, lw, Kw, area) || !(max_abs(Kw) < errors.back())) continue;
      u = w; l = lw; K = Kw;
      errors.push_back(max_abs(K));
      stepped = true;
    }
    if(!stepped) return "STUCK";
  }
  return errors.back() <= 1e-13 ? "CONVERGED" : "NOT_CONVERGED";
}

static void test_corpus_hyperbolic_newton()
{
  // the Euclidean class in H (sinh(l0/2) = l_E/(2 max l_E)) flowed to K = 0: the area is
  // 4 pi (g - 1) = -2 pi chi by Gauss-Bonnet; the meshes whose flow needs flips are expected
  // limitations of this flip-free driver (the engine's flow flips)
  struct Case { const char* name; const char* outcome; };
  const Case cases[] = {{"cgal_eight.off", "CONVERGED"}, {"igl_3holes.off", "CONVERGED"}, {"cgal_elephant.off", "CONVERGED"},
                        {"igl_fertility.off", "CONVERGED"}, {"cgal_femur.off", "NOT_CONVERGED"}, {"cgal_turbine.off", "NOT_CONVERGED"},
                        {"cgal_cheese.off", "NOT_CONVERGED"}};
  for(const Case& c : cases) {
    const std::string path = ricci_flow_test::corpus_path(std::string("genus2plus/") + c.name);
    RF::Polygon_soup soup;
    std::string detail;
    const Status rs = RF::IO::read_polygon_soup(path, soup, &detail);
    RF_CHECK_MSG(rs == Status::OK, "read " + path + ": " + detail);
    if(rs != Status::OK) continue;
    Itr itr;
    RF_CHECK(bool(RF::make_intrinsic_triangulation(soup, itr)));
    const std::vector<double> lE = itr.lengths();
    const double lmax = *std::max_element(lE.begin(), lE.end());
    std::vector<double> p0(lE.size());
    for(std::size_t e = 0; e < lE.size(); ++e) p0[e] = 0.5 * lE[e] / lmax;
    std::vector<double> l, errors;
    const std::string outcome = hyperbolic_newton_without_flips(itr, p0, 12, l, errors);
    const double target = -2 * PI * GC::euler_characteristic(itr);
    std::string trail;
    for(double e : errors) { char b[32]; std::snprintf(b, sizeof b, " %.1e", e); trail += b; }
    if(std::string(c.outcome) == "CONVERGED") {
      RF_CHECK_MSG(outcome == "CONVERGED", std::string(c.name) + ": " + outcome);
      const long double A = lhuilier_area(itr, l);
      const double rel = double(std::abs(A - target) / target);
      // quadratic convergence: an error below 1e-4 followed by one below 100 times its square
      bool quadratic = false;
      for(std::size_t k = 0; k + 1 < errors.size(); ++k) quadratic = quadratic || (errors[k] < 1e-4 && errors[k + 1] <= 100 * errors[k] * errors[k]);
      std::printf("   %s: max |K| by iteration%s; area (L'Huilier) %.15Lg, 4 pi (g - 1) = %.15g, relative %.2g\n", c.name, trail.c_str(),
                  A, target, rel);
      // (|K| <= 1e-14 at each of up to 4.5k vertices moves the area by their sum)
      RF_CHECK_LE(rel, 5e-12);
      RF_CHECK(quadratic);
    } else {
      std::printf("   %s: max |K| by iteration%s\n", c.name, trail.c_str());
      RF_EXPECT_LIMITATION(std::string("hyperbolic Newton without flips on ") + c.name,
                           "its faces degenerate on the way to K = 0 (the flow needs Ptolemy flips: the engine's, M9)", c.outcome, outcome);
    }
  }
}

int main(int argc, char** argv)
{
  using ricci_flow_test::Needs;
  return ricci_flow_test::run_sections(argc, argv, {
    {"euclidean_triangle", euclidean_triangle, Needs::NOTHING},
    {"euclidean_block", euclidean_block, Needs::NOTHING},
    {"euclidean_flips", euclidean_flips, Needs::NOTHING},
    {"euclidean_frames", euclidean_frames, Needs::NOTHING},
    {"gauss_bonnet_and_names", gauss_bonnet_and_names, Needs::NOTHING},
    {"statuses_and_constants", statuses_and_constants, Needs::NOTHING},
    {"hyperbolic faces", test_hyperbolic_faces, Needs::NOTHING},
    {"spherical faces", test_spherical_faces, Needs::NOTHING},
    {"conformance E x vertex scaling", test_conformance_euclidean, Needs::NOTHING},
    {"conformance H x vertex scaling", test_conformance_hyperbolic, Needs::NOTHING},
    {"conformance S x vertex scaling", test_conformance_spherical, Needs::NOTHING},
    {"gauss-bonnet with area", test_gauss_bonnet, Needs::NOTHING},
    {"round sphere", test_round_sphere, Needs::NOTHING},
    {"ptolemy", test_ptolemy, Needs::NOTHING},
    {"isometric flips", test_isometric_flips, Needs::NOTHING},
    {"frames", test_frames, Needs::NOTHING},
    {"disk orientation", test_disk_orientation, Needs::NOTHING},
    {"sphere orientation", test_sphere_orientation, Needs::NOTHING},
    {"geodesic segments", test_geodesic_segments, Needs::NOTHING},
    {"disk layout of an H2 region", test_disk_layout_region, Needs::NOTHING},
    {"disk layout of a cut cone", test_disk_layout_cone_cut, Needs::NOTHING},
    {"folded disk layouts", test_disk_layout_folded, Needs::NOTHING},
    {"geodesic arcs", test_geodesic_arc, Needs::NOTHING},
    {"hyperbolic packing law", test_packing_law, Needs::NOTHING},
    {"conformance H x circle packings", test_packing_conformance, Needs::NOTHING},
    {"horocyclic faces", test_horocyclic_faces, Needs::NOTHING},
    {"maximal packing layout", test_maximal_packing_layout, Needs::NOTHING},
    {"corpus genus >= 2", test_corpus_genus2plus, Needs::CORPUS},
    {"corpus hyperbolic Newton to K = 0", test_corpus_hyperbolic_newton, Needs::CORPUS},
  });
}
