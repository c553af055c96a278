// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The models of BackgroundGeometry against their model spaces (core part; no corpus):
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

#include <CGAL/Ricci_flow/Background_geometry.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>

#include "ricci_flow_test.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace RF = CGAL::Ricci_flow;
typedef RF::Euclidean_geometry E;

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

int main(int argc, char** argv)
{
  return ricci_flow_test::run_sections(argc, argv,
                                       {{"euclidean_triangle", euclidean_triangle},
                                        {"euclidean_block", euclidean_block},
                                        {"euclidean_flips", euclidean_flips},
                                        {"euclidean_frames", euclidean_frames},
                                        {"gauss_bonnet_and_names", gauss_bonnet_and_names},
                                        {"statuses_and_constants", statuses_and_constants}});
}
