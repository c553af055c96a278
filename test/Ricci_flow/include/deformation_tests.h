// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

// Tests of conformal_deformation.h (included by test_convex_cap.cpp, which instantiates the cap
// embedding already: one executable for the cap layer).
// - max_dihedral_excess(): exactly 0 on a flat layout, negative on a strictly convex pyramid, and
//   the dihedral defect of a reflex one (analytic values);
// - compute_conformal_deformation() on the bundled nefertiti.off, 6 frames, EPS = 0.2: every frame
//   reaches its target (curvature recomputed here from the frame's lengths, at the flow's accuracy
//   1e-10), frame 0 is flat (z = 0, every dihedral pi), every later frame is a convex cap (max
//   |kappa| <= 5e-13, every interior dihedral <= pi - 1e-5, both recomputed here from the
//   positions, boundary on z = 0, interior above), its positions reproduce the lengths of the
//   frame's metric on the cap's triangulation (2.5e-13 relative), the metric's area (Heron, here)
//   is the input's, Gauss-Bonnet holds for k(t), and the top height grows with t. The figures are
//   the manual's (RFCapsDeformation), about twice the largest measured values;
// - the visitor stops the sequence (INTERRUPTED, frames_done), bad settings are refused.

#ifndef RICCI_FLOW_TEST_DEFORMATION_TESTS_H
#define RICCI_FLOW_TEST_DEFORMATION_TESTS_H

#include <CGAL/Ricci_flow/conformal_deformation.h>
#include <CGAL/Ricci_flow/make_intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>

#include "ricci_flow_test.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#ifndef RICCI_FLOW_DATA_DIR
#define RICCI_FLOW_DATA_DIR "examples/Ricci_flow/data"
#endif

namespace deformation_tests {

namespace RF = CGAL::Ricci_flow;
typedef RF::Intrinsic_triangulation Itr;
typedef Itr::Index Index;
typedef std::array<double, 3> P3;

/// the largest theta_e - pi over the interior edges of `tri` drawn at `positions`, computed here in
/// long double, independently of max_dihedral_excess(): theta_e is the angle inside the cap (below
/// the surface) between the two faces at e; the faces are counter-clockwise seen from above, so
/// their normals point up, and theta_e - pi is minus the angle between the normals where the edge
/// folds down (the far apex below the near face's plane) and plus it where it folds up (reflex)
inline double independent_dihedral_excess(const Itr& tri, const std::vector<P3>& positions)
{
  typedef long double L;
  typedef std::array<L, 3> V;
  auto at = [&](Index v) { return V{{L(positions[v][0]), L(positions[v][1]), L(positions[v][2])}}; };
  auto sub = [](const V& a, const V& b) { return V{{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; };
  auto cross = [](const V& a, const V& b) { return V{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}}; };
  auto dot = [](const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  L worst = -HUGE_VALL;
  for(Index e = 0; e < Index(tri.number_of_edges()); ++e) {
    if(tri.is_boundary_edge(e)) continue;
    const Index h = tri.edge_halfedge(e), t = tri.twin(h);
    const V a = at(tri.origin(h)), b = at(tri.target(h)), c = at(tri.apex(h)), d = at(tri.apex(t));
    const V n1 = cross(sub(b, a), sub(c, a)), n2 = cross(sub(a, b), sub(d, b));
    const V n12 = cross(n1, n2);
    const L between = std::atan2(std::sqrt(dot(n12, n12)), dot(n1, n2));
    const L side = dot(n1, sub(d, a)); // > 0: d above the plane of (a, b, c), a reflex edge
    worst = (std::max)(worst, side > 0 ? between : -between);
  }
  return double(worst);
}

/// the curvature per vertex of the lengths on `tri` (2 pi, pi on the boundary, minus the angle
/// sum), computed here: law of cosines in long double
inline std::vector<double> independent_curvature(const Itr& tri, const std::vector<double>& l)
{
  const long double pi = 3.141592653589793238462643383279502884L;
  std::vector<long double> sum(tri.number_of_vertices(), 0.0L);
  for(Index c = 0; c < Index(tri.number_of_halfedges()); ++c) {
    const long double a = l[tri.edge(c)], b = l[tri.edge(Itr::prev(c))], o = l[tri.edge(Itr::next(c))];
    const long double x = (a * a + b * b - o * o) / (2 * a * b);
    sum[tri.origin(c)] += std::acos((std::max)(-1.0L, (std::min)(1.0L, x)));
  }
  std::vector<double> k(sum.size());
  for(Index v = 0; v < Index(k.size()); ++v) k[v] = double((tri.is_boundary_vertex(v) ? pi : 2 * pi) - sum[v]);
  return k;
}

/// the total area of the lengths on `tri` (Heron, Kahan's ordering, long double)
inline double independent_area(const Itr& tri, const std::vector<double>& l)
{
  long double total = 0;
  for(Index f = 0; f < Index(tri.number_of_faces()); ++f) {
    long double s[3] = {l[tri.edge(3 * f)], l[tri.edge(3 * f + 1)], l[tri.edge(3 * f + 2)]};
    std::sort(s, s + 3);
    const long double x = s[2], y = s[1], z = s[0];
    total += 0.25L * std::sqrt((x + (y + z)) * (z - (x - y)) * (z + (x - y)) * (x + (y - z)));
  }
  return double(total);
}

/// a pyramid over the unit square with apex (0.5, 0.5, z), as a 4-face fan (boundary: the square)
inline void pyramid(double z, Itr& itr, std::vector<P3>& positions)
{
  RF::Polygon_soup soup;
  soup.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}, {{0.5, 0.5, z}}};
  soup.polygons = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  RF_CHECK(RF::make_intrinsic_triangulation(soup, itr));
  positions.assign(itr.number_of_vertices(), P3{{0, 0, 0}});
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) positions[v] = soup.points[itr.input_vertex(v)];
}

inline void test_max_dihedral_excess()
{
  const double pi = 3.14159265358979323846;
  Itr itr;
  std::vector<P3> p;
  pyramid(0.0, itr, p);
  RF_CHECK_MSG(RF::max_dihedral_excess(itr, p) == 0, "flat fan: every dihedral is pi");
  for(double z : {0.3, -0.3}) {
    pyramid(z, itr, p);
    // the edge from a corner to the apex: faces with normals (0, -z, 1/2) and (z, 0, 1/2) (up to
    // scale) for the apex at height z; the dihedral is pi - angle(n1, n2) for z > 0
    const double c = 0.25 / (z * z + 0.25);
    const double expected = -std::acos(c); // theta - pi, theta = pi - acos(c) below the edge
    const double got = RF::max_dihedral_excess(itr, p);
    const double want = z > 0 ? expected : -expected;
    RF_CHECK_MSG(std::abs(got - want) <= 1e-14, "pyramid z = " + std::to_string(z) + ": excess " + std::to_string(got) +
                                                 ", expected " + std::to_string(want));
    // the independent computation used on the frames below agrees with the analytic value
    RF_CHECK_MSG(std::abs(independent_dihedral_excess(itr, p) - want) <= 1e-15, "pyramid z = " + std::to_string(z) +
                 ": independent excess " + std::to_string(independent_dihedral_excess(itr, p)));
    (void)pi;
  }
  p.pop_back();
  RF_CHECK_MSG(std::isnan(RF::max_dihedral_excess(itr, p)), "a wrong number of positions gives NaN");
}

inline double edge_length(const P3& a, const P3& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

inline void test_deformation_sequence()
{
  const double pi = 3.14159265358979323846;
  const std::string path = std::string(RICCI_FLOW_DATA_DIR) + "/nefertiti.off";
  RF::Polygon_soup soup;
  if(RF::IO::read_polygon_soup(path, soup) != RF::Status::OK) { RF_CHECK_MSG(false, "cannot read " + path); return; }
  Itr itr;
  RF_CHECK(RF::make_intrinsic_triangulation(soup, itr));
  const std::size_t nv = itr.number_of_vertices();
  const std::vector<double> k0 = RF::flat_disk_curvature(itr), k1 = RF::convex_cap_curvature(itr, 0.2);
  double s0 = 0, s1 = 0;
  for(std::size_t v = 0; v < nv; ++v) { s0 += k0[v]; s1 += k1[v]; }
  RF_CHECK_MSG(std::abs(s0 - 2 * pi) <= 1e-12 && std::abs(s1 - 2 * pi) <= 1e-12, "Gauss-Bonnet of k0 and k1");
  const double a0 = independent_area(itr, itr.lengths());

  RF::Deformation_settings settings;
  settings.frames = 6;
  std::size_t seen = 0;
  double last_height = -1;
  auto visitor = [&](const RF::Deformation_frame& f) {
    const std::string ctx = "frame " + std::to_string(f.index);
    RF_CHECK_MSG(f.index == seen, ctx + ": in order");
    ++seen;
    const double x = double(f.index) / 5.0;
    RF_CHECK_MSG(std::abs(f.t - x * x) <= 1e-15, ctx + ": schedule t = (i / (N - 1))^2");
    RF_CHECK_MSG(f.flow.status == RF::Status::OK, ctx + ": the flow to k(t)");
    // k(t) reached: the curvature recomputed from the frame's (area-scaled) lengths on the flow's
    // final triangulation, at the flow's accuracy (the default 1e-10; scaling keeps the angles)
    const std::vector<double> kt = independent_curvature(f.geometry->triangulation, f.geometry->lengths);
    double kerr = 0;
    for(Index v = 0; v < Index(nv); ++v) kerr = (std::max)(kerr, std::abs(kt[v] - (*f.target)[v]));
    RF_CHECK_MSG(kerr <= settings.flow.accuracy, ctx + ": recomputed |k - k(t)| " + std::to_string(kerr));
    double gb = 0;
    for(double k : *f.target) gb += k;
    RF_CHECK_MSG(std::abs(gb - 2 * pi) <= 1e-12, ctx + ": Gauss-Bonnet of k(t)");
    const double a = independent_area(f.geometry->triangulation, f.geometry->lengths);
    RF_CHECK_MSG(std::abs(a - a0) <= 1e-12 * a0, ctx + ": area normalised to the input's");
    const std::vector<P3>& p = *f.positions;
    RF_CHECK_MSG(p.size() == nv, ctx + ": one position per vertex");
    if(p.size() != nv) return false;
    double height = 0, zmin_interior = HUGE_VAL, zmax_boundary = 0;
    for(Index v = 0; v < Index(nv); ++v) {
      height = (std::max)(height, p[v][2]);
      if(itr.is_boundary_vertex(v)) zmax_boundary = (std::max)(zmax_boundary, std::abs(p[v][2]));
      else zmin_interior = (std::min)(zmin_interior, p[v][2]);
    }
    RF_CHECK_MSG(zmax_boundary == 0, ctx + ": boundary on z = 0");
    // the positions reproduce the frame's metric on the triangulation they are drawn with
    const Itr& tri = *f.triangulation;
    const std::vector<double>& len = (f.index == 0) ? f.geometry->lengths : f.cap.lengths;
    double err = 0;
    for(Index e = 0; e < Index(tri.number_of_edges()); ++e) {
      const Index h = tri.edge_halfedge(e);
      err = (std::max)(err, std::abs(edge_length(p[tri.origin(h)], p[tri.target(h)]) - len[e]) / len[e]);
    }
    // the manual's figure: 2.5e-13 (measured up to 1.2e-13, frame 0)
    RF_CHECK_LE(err, 2.5e-13);
    // the frame's max_dihedral_excess against the one computed here from the same positions
    const double excess = independent_dihedral_excess(tri, p);
    RF_CHECK_MSG(std::abs(excess - f.max_dihedral_excess) <= 1e-13,
                 ctx + ": the frame's max_dihedral_excess " + std::to_string(f.max_dihedral_excess) + ", here " + std::to_string(excess));
    if(f.index == 0) {
      RF_CHECK_MSG(height == 0 && std::abs(excess) <= 1e-12, ctx + ": flat");
    } else {
      // the manual's figures: max |kappa| <= 5e-13 (measured up to 2.3e-13, frame 5), every
      // dihedral at most pi - 1e-5 (measured up to pi - 1.96e-5, frame 2)
      RF_CHECK_MSG(f.cap.status == RF::Status::OK, ctx + ": cap " + RF::status_name(f.cap.status));
      RF_CHECK_LE(f.cap.max_defect, 5e-13);
      // the defect recomputed here: kappa_i = 2 pi - the angle sum at i of the prisms' projected
      // triangles, sides lbar = sqrt(l^2 - (h_i - h_j)^2) from the cap's lengths and heights
      std::vector<double> lbar(tri.number_of_edges());
      for(Index e = 0; e < Index(tri.number_of_edges()); ++e) {
        const Index h = tri.edge_halfedge(e);
        const long double dh = (long double)f.cap.heights[tri.origin(h)] - f.cap.heights[tri.target(h)], l = f.cap.lengths[e];
        lbar[e] = double(std::sqrt(l * l - dh * dh));
      }
      const std::vector<double> kappa = independent_curvature(tri, lbar);
      double kmax = 0;
      for(Index v = 0; v < Index(nv); ++v) if(!tri.is_boundary_vertex(v)) kmax = (std::max)(kmax, std::abs(kappa[v]));
      std::printf("  %s: max |kappa| recomputed %.2e, reported %.2e\n", ctx.c_str(), kmax, f.cap.max_defect);
      RF_CHECK_LE(kmax, 5e-13);
      RF_CHECK_LE(excess, -1e-5);
      RF_CHECK_MSG(zmin_interior > 0, ctx + ": interior above the base");
      RF_CHECK_MSG(height > last_height, ctx + ": the cap grows with t");
    }
    std::printf("deformation %s: t = %.4f, flow %zu it, cap %zu it, max|kappa| %.1e, max dihedral - pi %.2e, height %.4f, "
                "length err %.1e\n", ctx.c_str(), f.t, f.flow.iterations, f.cap.iterations, f.cap.max_defect, excess, height, err);
    last_height = height;
    return true;
  };
  const RF::Deformation_result r = RF::compute_conformal_deformation(itr, k0, k1, settings, visitor);
  RF_CHECK_MSG(r.status == RF::Status::OK, std::string("sequence: ") + RF::status_name(r.status) + " " + r.message);
  RF_CHECK(r.frames_done == 6 && seen == 6);
  RF_CHECK_LE(r.max_defect, 5e-13);
  RF_CHECK_LE(r.max_dihedral_excess, -1e-5);

  // the visitor stops the sequence
  std::size_t calls = 0;
  const RF::Deformation_result stopped =
    RF::compute_conformal_deformation(itr, k0, k1, settings, [&](const RF::Deformation_frame&) { return ++calls < 2; });
  RF_CHECK(stopped.status == RF::Status::INTERRUPTED && stopped.frames_done == 2 && stopped.failed_frame == 1 && calls == 2);

  // refusals, before any flow
  RF::Deformation_settings one = settings;
  one.frames = 1;
  RF_CHECK(RF::compute_conformal_deformation(itr, k0, k1, one, nullptr).status == RF::Status::INVALID_PARAMETER);
  std::vector<double> short_k(k1.begin(), k1.end() - 1);
  RF_CHECK(RF::compute_conformal_deformation(itr, k0, short_k, settings, nullptr).status == RF::Status::INVALID_PARAMETER);
  std::vector<double> curved = k0;
  for(Index v = 0; v < Index(nv); ++v) if(!itr.is_boundary_vertex(v)) { curved[v] = 0.01; break; }
  RF_CHECK(RF::compute_conformal_deformation(itr, curved, k1, settings, nullptr).status == RF::Status::INVALID_PARAMETER);
}

/// a disk without interior vertices (a fan of a non-convex hexagon, all vertices on the boundary):
/// convex_cap_curvature() puts the whole 2 pi on the boundary by length (Gauss-Bonnet; with the
/// eps share only, it would sum to eps 2 pi), and the flowed metric is a flat convex polygon that
/// the cap embedding returns as it is (no Newton step, z = 0, lengths reproduced)
inline void test_disk_without_interior_vertices()
{
  const double pi = 3.14159265358979323846;
  RF::Polygon_soup soup;
  soup.points = {{{0, 0, 0}}, {{2, 0, 0}}, {{3, 1, 0.2}}, {{2, 0.4, 0}}, {{1, 1.5, 0.3}}, {{0, 1, 0}}};
  soup.polygons = {{0, 1, 3}, {1, 2, 3}, {0, 3, 4}, {0, 4, 5}};
  Itr itr;
  RF_CHECK(RF::make_intrinsic_triangulation(soup, itr));
  for(double eps : {0.05, 0.3}) {
    const std::vector<double> k = RF::convex_cap_curvature(itr, eps);
    double sum = 0;
    for(double x : k) sum += x;
    RF_CHECK_MSG(std::abs(sum - 2 * pi) <= 1e-12, "Gauss-Bonnet without interior vertices: " + std::to_string(sum));
    RF::Flow_settings fs;
    fs.edge_flips = true;
    std::vector<double> u;
    RF::Flow_geometry geo;
    const RF::Flow_result fr = RF::compute_ricci_flow(itr, RF::make_curvature_target(itr, k), u, fs, RF::Flow_callbacks(), nullptr, &geo);
    RF_CHECK_MSG(fr.status == RF::Status::OK, fr.message);
    if(fr.status != RF::Status::OK) continue;
    const RF::Cap_result r = RF::convex_cap_embedding(geo.triangulation, geo.lengths);
    RF_CHECK_MSG(r.status == RF::Status::OK && r.iterations == 0 && r.max_relative_length_error <= 1e-12, r.message);
    for(const auto& p : r.positions) RF_CHECK(p[2] == 0);
  }
}

} // namespace deformation_tests

#endif // RICCI_FLOW_TEST_DEFORMATION_TESTS_H
