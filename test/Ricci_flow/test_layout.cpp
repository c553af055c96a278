// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

// Tests of layout_planar() and ricci_flow_parameterization(), mesh-independent and on
// Surface_mesh / Polyhedron_3: the layout reproduces the metric, the free boundary keeps its
// lengths, cones are cut to the boundary with consistent corners and the right cone angles,
// per-vertex uvs, the reported injectivity against an independent check written here (CGAL
// orientation on every face, brute-force segment intersection on the boundary), layouts that
// are not injective (an overlapping spiral strip, a flipped face, a cone of angle 3 pi), the
// layout_checks internals, and the Moebius oracle: the flow from a planar disk to the curvature
// of its image under a disk automorphism gives u = log|f'| + c and a layout similar to the image.
// Curvature recomputed from the final lengths is checked at the flow's accuracy (1e-10 by default,
// 1e-12 or 1e-13 where a run asks for it). `--part corpus` lays out the corpus disks with the free
// boundary (camelhead and mannequin-devil with flips: they need them, see test_flow).

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>
#include <CGAL/Ricci_flow/internal/layout_checks.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include "ricci_flow_test.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace RF = CGAL::Ricci_flow;
using RF::Status;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef K::Segment_2 Segment_2;
typedef CGAL::Surface_mesh<Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef RF::Intrinsic_triangulation Itr;
typedef Itr::Index Index;
typedef std::vector<std::array<double, 2> > UV;

static const double PI = 3.14159265358979323846;

static std::string sci(double x) { char b[32]; std::snprintf(b, sizeof b, "%.3g", x); return b; }

// ---------------------------------------------------------------------------------------------
// independent checks

/// faces (corners 3f..3f+2) that are not strictly counter-clockwise, with CGAL::orientation
static std::size_t my_flipped_faces(const UV& uv)
{
  std::size_t bad = 0;
  for(std::size_t f = 0; 3 * f + 2 < uv.size(); ++f) {
    const Point_2 a(uv[3 * f][0], uv[3 * f][1]), b(uv[3 * f + 1][0], uv[3 * f + 1][1]), c(uv[3 * f + 2][0], uv[3 * f + 2][1]);
    if(CGAL::orientation(a, b, c) != CGAL::LEFT_TURN) ++bad;
  }
  return bad;
}

/// brute force: pairs of segments of the closed polygon that meet improperly
static std::size_t my_polygon_intersections(const std::vector<Point_2>& poly)
{
  const std::size_t n = poly.size();
  std::size_t bad = 0;
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = i + 1; j < n; ++j) {
      const Segment_2 si(poly[i], poly[(i + 1) % n]), sj(poly[j], poly[(j + 1) % n]);
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      if(!adjacent) { if(CGAL::do_intersect(si, sj)) ++bad; continue; }
      // adjacent: they share one end point m; improper iff they overlap beyond it
      const Point_2 m = (j == i + 1) ? poly[j] : poly[i];
      const Point_2 a = (j == i + 1) ? poly[i] : poly[j];
      const Point_2 c = (j == i + 1) ? poly[(j + 1) % n] : poly[i + 1];
      if(CGAL::collinear(a, m, c) && (Segment_2(a, m).has_on(c) || Segment_2(m, c).has_on(a))) ++bad;
    }
  return bad;
}

/// the boundary loop of the cut layout (corner positions), walked independently; checks that
/// consecutive cut halfedges share their end point exactly and that every cut halfedge is visited
static std::vector<Point_2> boundary_polygon(const Itr& itr, const UV& uv, const std::vector<char>& cut, bool& ok)
{
  auto is_cut = [&](Index h) { return itr.is_boundary_halfedge(h) || (!cut.empty() && cut[itr.edge(h)]); };
  std::size_t total = 0;
  Index start = Itr::null();
  for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h) if(is_cut(h)) { ++total; if(start == Itr::null()) start = h; }
  std::vector<Point_2> poly;
  ok = start != Itr::null();
  if(!ok) return poly;
  Index h = start;
  do {
    poly.emplace_back(uv[h][0], uv[h][1]);
    Index g = Itr::next(h);
    while(!is_cut(g)) g = Itr::next(itr.twin(g));
    ok = ok && uv[Itr::next(h)] == uv[g]; // the end of h is the start of g, in one wedge
    h = g;
  } while(h != start && poly.size() <= total);
  ok = ok && poly.size() == total;
  return poly;
}

struct Injectivity { std::size_t flipped = 0, crossings = 0; bool loop_ok = false; bool injective() const { return flipped == 0 && crossings == 0 && loop_ok; } };

static Injectivity my_injectivity(const Itr& itr, const UV& uv, const std::vector<char>& cut)
{
  Injectivity r;
  r.flipped = my_flipped_faces(uv);
  const std::vector<Point_2> poly = boundary_polygon(itr, uv, cut, r.loop_ok);
  r.crossings = my_polygon_intersections(poly);
  return r;
}

/// max over halfedges of | |uv(next h) - uv(h)| - l | / l
static double length_error(const Itr& itr, const UV& uv, const std::vector<double>& lengths)
{
  double e = 0;
  for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h) {
    const auto& p = uv[h]; const auto& q = uv[Itr::next(h)];
    const long double dx = (long double)q[0] - p[0], dy = (long double)q[1] - p[1];
    const double l = lengths[itr.edge(h)];
    e = (std::max)(e, double(std::abs(std::sqrt(dx * dx + dy * dy) - l) / l));
  }
  return e;
}

/// angle sums per vertex from edge lengths (law of cosines in long double)
static std::vector<double> angle_sums(const Itr& itr, const std::vector<double>& lengths)
{
  std::vector<long double> s(itr.number_of_vertices(), 0);
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) {
    const long double a = lengths[itr.edge(c)], b = lengths[itr.edge(Itr::prev(c))], o = lengths[itr.edge(Itr::next(c))];
    long double x = (a * a + b * b - o * o) / (2 * a * b);
    x = (std::max)((long double)-1, (std::min)((long double)1, x));
    s[itr.origin(c)] += std::acos(x);
  }
  return std::vector<double>(s.begin(), s.end());
}

/// checks the layout against the metric on every halfedge: the absolute error of a laid-out
/// length is bounded by the holonomy of the residual curvature (a face-growing layout closes
/// loops around the vertices it encloses with a rotation of at most the sum of their curvature
/// residuals) times the size D of the layout, plus 64 ulps of D for round-off; and, when
/// rel_tol > 0, the relative error of every edge is at most rel_tol
static void check_layout_lengths(const Itr& itr, const UV& uv, const std::vector<double>& lengths,
                                 const std::vector<double>& interior_target, const std::string& name, double rel_tol)
{
  const std::vector<double> sums = angle_sums(itr, lengths);
  double residual = 0;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v)
    if(!itr.is_boundary_vertex(v))
      residual += std::abs(2 * PI - (interior_target.empty() ? 0.0 : interior_target[v]) - sums[v]);
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for(const auto& p : uv) for(int i = 0; i < 2; ++i) { lo[i] = (std::min)(lo[i], p[i]); hi[i] = (std::max)(hi[i], p[i]); }
  const double D = std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
  double abs_err = 0;
  for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h) {
    const auto& p = uv[h]; const auto& q = uv[Itr::next(h)];
    abs_err = (std::max)(abs_err, std::abs(std::hypot(q[0] - p[0], q[1] - p[1]) - lengths[itr.edge(h)]));
  }
  const double bound = (residual + 64 * 2.220446049250313e-16) * D;
  RF_CHECK_MSG(abs_err <= bound, name + ": absolute length error " + sci(abs_err) + " above the holonomy bound " + sci(bound));
  if(rel_tol > 0) {
    const double le = length_error(itr, uv, lengths);
    RF_CHECK_MSG(le <= rel_tol, name + ": relative length error " + sci(le));
  }
}

/// angle sums per vertex from corner uvs
static std::vector<double> uv_angle_sums(const Itr& itr, const UV& uv)
{
  std::vector<double> s(itr.number_of_vertices(), 0);
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) {
    const auto& p = uv[c]; const auto& q = uv[Itr::next(c)]; const auto& r = uv[Itr::prev(c)];
    const double ax = q[0] - p[0], ay = q[1] - p[1], bx = r[0] - p[0], by = r[1] - p[1];
    s[itr.origin(c)] += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// meshes

template <class Mesh> void build(const RF::Polygon_soup& s, Mesh& m)
{
  std::vector<Point_3> pts;
  for(const auto& p : s.points) pts.emplace_back(p[0], p[1], p[2]);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, s.polygons, m);
}

static bool load(const std::string& file, RF::Polygon_soup& s)
{
  std::string detail;
  const Status st = RF::IO::read_polygon_soup(file, s, &detail);
  RF_CHECK_MSG(st == Status::OK, file + ": " + detail);
  return st == Status::OK;
}

static double dist3(const std::array<double, 3>& p, const std::array<double, 3>& q)
{ return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2])); }

/// a helical ramp strip: two rows of vertices (every vertex on the boundary), inner radius
/// growing by 0.15 per turn, width 0.5, slope 0.02 per radian, over `turning` radians
static RF::Polygon_soup helical_strip(double turning, int n)
{
  RF::Polygon_soup s;
  for(int i = 0; i <= n; ++i) {
    const double t = turning * i / n, r = 1 + 0.15 * t / (2 * PI);
    s.points.push_back({{r * std::cos(t), r * std::sin(t), 0.02 * t}});
    s.points.push_back({{(r + 0.5) * std::cos(t), (r + 0.5) * std::sin(t), 0.02 * t}});
  }
  for(int i = 0; i < n; ++i) {
    const std::size_t in0 = 2 * i, out0 = in0 + 1, in1 = in0 + 2, out1 = in0 + 3;
    s.polygons.push_back({in0, out0, out1});
    s.polygons.push_back({in0, out1, in1});
  }
  return s;
}

/// a fan of 8 unit equilateral triangles around vertex 0 (a saddle: angle sum 8 pi / 3)
static RF::Polygon_soup saddle_fan()
{
  RF::Polygon_soup s;
  const int n = 8;
  const double rho = std::sqrt(3.0) / (2 * std::cos(PI / n)), h = std::sqrt(1 - rho * rho);
  s.points.push_back({{0, 0, 0}});
  for(int i = 0; i < n; ++i) s.points.push_back({{rho * std::cos(2 * PI * i / n), rho * std::sin(2 * PI * i / n), (i % 2 ? -h : h)}});
  for(int i = 0; i < n; ++i) s.polygons.push_back({0, std::size_t(1 + i), std::size_t(1 + (i + 1) % n)});
  return s;
}

// ---------------------------------------------------------------------------------------------
// free boundary, no cones

struct Disk_run { std::vector<std::array<double, 2> > vertex_uv; std::vector<double> u; bool ok = false; };

/// the mesh-level parameterization; per-vertex uv and u in vertex order, with the checks that
/// the vertex uvs equal the corner uvs
template <class Mesh>
Disk_run mesh_level_disk(const RF::Polygon_soup& s, const std::string& name)
{
  Disk_run out;
  Mesh m;
  build(s, m);
  auto vuv = get(CGAL::dynamic_vertex_property_t<Point_2>(), m);
  auto huv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), m);
  auto umap = get(CGAL::dynamic_vertex_property_t<double>(), m);
  const RF::Parameterization_result r =
    RF::ricci_flow_parameterization(m, RF::parameters::vertex_uv_map(vuv).halfedge_uv_map(huv).vertex_conformal_factor_map(umap));
  RF_CHECK_MSG(r.status == Status::OK, name + ": " + r.message);
  if(!r) return out;
  RF_CHECK_MSG(r.layout.per_vertex && r.layout.injective, name);
  bool same = true;
  for(auto h : halfedges(m)) if(!is_border(h, m)) same = same && get(huv, h) == get(vuv, target(h, m));
  RF_CHECK_MSG(same, name + ": vertex uv differs from a corner uv");
  for(auto v : vertices(m)) {
    out.vertex_uv.push_back({{get(vuv, v).x(), get(vuv, v).y()}});
    out.u.push_back(get(umap, v));
  }
  out.ok = true;
  return out;
}

/// the free-boundary map of a disk, checked on the flow's final triangulation (the input's without
/// flips, the Delaunay triangulation of the final metric with `flips`): the layout reproduces the
/// metric (holonomy bound, and relative `tol` per edge when positive), the boundary keeps its 3D
/// lengths and u = 0 there, the interior is flat (recomputed angle sums, at the flow's accuracy),
/// corners agree across interior edges, and the reported injectivity is the independent one
static void check_free_boundary_disk(const RF::Polygon_soup& s, const std::string& name, bool mesh_level, double tol = 1e-12,
                                     double accuracy = 1e-10, bool flips = false)
{
  Itr input;
  const RF::Input_report in = RF::make_intrinsic_triangulation(s, input);
  RF_CHECK_MSG(in, name + ": " + in.message);
  if(!in) return;
  const RF::Flow_target target = RF::make_free_boundary_target(input);
  RF::Flow_settings settings;
  settings.accuracy = accuracy;
  settings.edge_flips = flips;
  const RF::Parameterization_result r = RF::ricci_flow_parameterization(input, target, settings);
  RF_CHECK_MSG(r.status == Status::OK, name + ": " + RF::status_name(r.status) + " " + r.message);
  if(!r) return;
  const Itr& itr = r.triangulation;
  RF_CHECK_MSG(itr.number_of_vertices() == input.number_of_vertices() && itr.number_of_faces() == input.number_of_faces(),
               name + ": the final triangulation has the input's vertices and face count");
  RF_CHECK_MSG(flips || !itr.has_flips(), name + ": no flips without flips");
  RF_CHECK_MSG(r.cones.empty() && r.layout.cut_edges == 0 && r.layout.per_vertex && r.layout.injective, name);
  RF_CHECK(r.corner_uv.size() == itr.number_of_halfedges() && r.lengths.size() == itr.number_of_edges());
  if(r.corner_uv.size() != itr.number_of_halfedges() || r.lengths.size() != itr.number_of_edges()) return;
  // the layout reproduces the metric
  check_layout_lengths(itr, r.corner_uv, r.lengths, std::vector<double>(), name, tol);
  const double le = length_error(itr, r.corner_uv, r.lengths);
  RF_CHECK_MSG(std::abs(le - r.layout.max_relative_length_error) <= 1e-15 + 1e-3 * le, name + ": reported error " + sci(r.layout.max_relative_length_error));
  // the free boundary keeps its lengths (u = 0 there: l = exp(0) l0 exactly), in the uv too; a
  // boundary edge is never flipped, so its 3D length is the distance of its end points' input points
  double be = 0;
  bool exact = true, u_zero = true;
  for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h) {
    if(!itr.is_boundary_halfedge(h)) continue;
    const double l3 = dist3(s.points[itr.input_vertex(itr.origin(h))], s.points[itr.input_vertex(itr.target(h))]);
    exact = exact && r.lengths[itr.edge(h)] == itr.length(itr.edge(h));
    const auto& p = r.corner_uv[h]; const auto& q = r.corner_uv[Itr::next(h)];
    be = (std::max)(be, std::abs(std::hypot(q[0] - p[0], q[1] - p[1]) - l3) / l3);
    u_zero = u_zero && r.u[itr.origin(h)] == 0.0;
  }
  RF_CHECK_MSG(exact && u_zero, name + ": boundary lengths / u changed");
  if(tol > 0) RF_CHECK_MSG(be <= tol, name + ": boundary uv length error " + sci(be));
  // flat inside (angle sums recomputed from the final lengths, at the flow's accuracy),
  // consistent corners across every interior edge
  const std::vector<double> sums = angle_sums(itr, r.lengths);
  double flat = 0;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) if(!itr.is_boundary_vertex(v)) flat = (std::max)(flat, std::abs(sums[v] - 2 * PI));
  std::printf("  %s: %s%zu flow iterations, %zu flips, recomputed flatness %.2e (accuracy %.0e), layout relative length error %.2e\n",
              name.c_str(), flips ? "with flips, " : "", r.flow.iterations, r.flow.flips, flat, accuracy, le);
  // the flow stops once its own error is at most the accuracy; the recomputed sums round
  // differently, by up to a few ulps of 2 pi per corner (1e-14 allowed: camelhead with flips stops
  // at 9.9e-14 for the accuracy 1e-13)
  RF_CHECK_MSG(flat <= accuracy + 1e-14, name + ": flatness " + sci(flat) + " above the accuracy " + sci(accuracy));
  bool consistent = true;
  for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h)
    if(!itr.is_boundary_halfedge(h))
      consistent = consistent && r.corner_uv[h] == r.corner_uv[Itr::next(itr.twin(h))];
  RF_CHECK_MSG(consistent, name);
  // the reported injectivity agrees with the independent one
  std::size_t boundary = 0;
  for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h) boundary += itr.is_boundary_halfedge(h);
  if(boundary <= 3000) {
    const Injectivity mine = my_injectivity(itr, r.corner_uv, std::vector<char>());
    RF_CHECK_MSG(mine.loop_ok && mine.injective() == r.layout.injective, name);
    RF_CHECK(mine.flipped == r.layout.flipped_faces && mine.crossings == r.layout.boundary_intersections);
  } else RF_CHECK(my_flipped_faces(r.corner_uv) == 0);
  if(!mesh_level) return;
  // the mesh-level functions on both mesh types: bit-identical to each other and to the
  // mesh-independent result
  const Disk_run a = mesh_level_disk<Surface_mesh>(s, name + " Surface_mesh");
  const Disk_run b = mesh_level_disk<Polyhedron>(s, name + " Polyhedron_3");
  if(!a.ok || !b.ok) return;
  std::vector<std::array<double, 2> > mine(s.points.size());
  std::vector<double> mine_u(s.points.size());
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) mine[itr.input_vertex(itr.origin(c))] = r.corner_uv[c];
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) mine_u[itr.input_vertex(v)] = r.u[v];
  RF_CHECK_MSG(a.vertex_uv == b.vertex_uv && a.u == b.u, name + ": Surface_mesh and Polyhedron_3 differ");
  RF_CHECK_MSG(a.vertex_uv == mine && a.u == mine_u, name + ": mesh-level and mesh-independent results differ");
}

static void test_free_boundary()
{
  for(const char* f : {"nefertiti.off", "mushroom.off"}) {
    RF::Polygon_soup s;
    if(load(std::string(RICCI_FLOW_DATA_DIR) + "/" + f, s)) check_free_boundary_disk(s, f, true);
  }
  // a planar disk keeps its shape: the layout is congruent to it (checked through the lengths)
  {
    RF::Polygon_soup s = saddle_fan();
    for(auto& p : s.points) p[2] = 0;
    check_free_boundary_disk(s, "planar fan", true);
  }
}

static void test_free_boundary_corpus()
{
  // relative tolerance per edge (0: only the holonomy bound). On the larger disks the sum of the
  // curvature residuals left by the flow (each ~1e-14) rotates the growing layout by ~1e-11 and
  // the shortest edges' relative errors reach ~1e-9: the bound is what is guaranteed there.
  // camelhead and mannequin-devil need flips (test_flow: TRIANGLE_INEQUALITY_VIOLATED on their
  // fixed triangulations), so they are flowed and laid out with flips
  struct Disk { const char* file; double rel_tol; bool flips; };
  const Disk disks[] = {{"disk/cgal_nefertiti.off", 1e-12, false}, {"disk/cgal_mushroom.off", 1e-12, false},
                        {"disk/bff_hemisphere.obj", 1e-12, false}, {"disk/cgal_lion-head.off", 0, false}, {"disk/bff_face.obj", 0, false},
                        {"disk/igl_camelhead.off", 0, true}, {"disk/cgal_mannequin-devil.off", 0, true},
                        {"robustness/synthetic_needle_fan.off", 0, false}, {"robustness/synthetic_sliver_strip.off", 0, false}};
  for(const Disk& d : disks) {
    RF::Polygon_soup s;
    if(!load(ricci_flow_test::corpus_path(d.file), s)) continue;
    check_free_boundary_disk(s, d.file, false, d.rel_tol, 1e-13, d.flips);
  }
}

// ---------------------------------------------------------------------------------------------
// interior cones

static void test_cones()
{
  RF::Polygon_soup s;
  if(!load(std::string(RICCI_FLOW_DATA_DIR) + "/nefertiti.off", s)) return;
  Itr itr;
  RF_CHECK(RF::make_intrinsic_triangulation(s, itr));
  // four interior vertices near the points at 30 % / 70 % of the bounding box in x and y
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for(const auto& p : s.points) for(int i = 0; i < 3; ++i) { lo[i] = (std::min)(lo[i], p[i]); hi[i] = (std::max)(hi[i], p[i]); }
  std::vector<Index> cones;
  for(double fx : {0.3, 0.7}) for(double fy : {0.3, 0.7}) {
    const std::array<double, 3> a = {{lo[0] + fx * (hi[0] - lo[0]), lo[1] + fy * (hi[1] - lo[1]), 0.5 * (lo[2] + hi[2])}};
    Index best = Itr::null();
    double bd = 1e300;
    for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) {
      if(itr.is_boundary_vertex(v) || std::find(cones.begin(), cones.end(), v) != cones.end()) continue;
      const double d = dist3(s.points[itr.input_vertex(v)], a);
      if(d < bd) { bd = d; best = v; }
    }
    cones.push_back(best);
  }
  std::vector<double> k(itr.number_of_vertices(), 0.0);
  for(Index c : cones) k[c] = PI / 2;
  RF::Flow_settings settings;
  settings.accuracy = 1e-13;
  const RF::Parameterization_result r = RF::ricci_flow_parameterization(itr, RF::make_free_boundary_target(itr, k), settings);
  RF_CHECK_MSG(r.status == Status::OK, r.message);
  if(!r) return;
  std::vector<Index> sorted = cones;
  std::sort(sorted.begin(), sorted.end());
  RF_CHECK(r.cones == sorted);
  RF_CHECK(!r.layout.per_vertex && r.layout.injective && r.layout.cut_edges > 0);
  // the cut: the library's function on the final lengths, as the parameterization used it
  const std::vector<char> cut = RF::cut_cones_to_boundary(itr, r.lengths, r.cones);
  std::size_t ncut = 0;
  for(char c : cut) ncut += c ? 1 : 0;
  RF_CHECK(ncut == r.layout.cut_edges);
  {
    // each cone on the cut, each cut component reaches the boundary, and the cut is a forest
    // once the boundary is contracted to one node (so the cut surface is a disk)
    const std::size_t nv = itr.number_of_vertices();
    std::vector<std::size_t> uf(nv + 1);
    for(std::size_t i = 0; i <= nv; ++i) uf[i] = i;
    auto node = [&](Index v) { return itr.is_boundary_vertex(v) ? nv : std::size_t(v); };
    std::function<std::size_t(std::size_t)> find = [&](std::size_t x) { return uf[x] == x ? x : uf[x] = find(uf[x]); };
    bool forest = true;
    std::vector<char> on_cut(nv, 0);
    for(Index e = 0; e < Index(itr.number_of_edges()); ++e) {
      if(!cut[e]) continue;
      RF_CHECK(!itr.is_boundary_edge(e));
      const Index h = itr.edge_halfedge(e);
      on_cut[itr.origin(h)] = on_cut[itr.target(h)] = 1;
      const std::size_t a = find(node(itr.origin(h))), b = find(node(itr.target(h)));
      if(a == b) forest = false; else uf[a] = b;
    }
    RF_CHECK_MSG(forest, "the cut has a cycle");
    bool reach = true;
    for(Index c : cones) reach = reach && on_cut[c] && find(node(c)) == find(nv);
    RF_CHECK_MSG(reach, "a cone is not connected to the boundary by the cut");
    // every cut vertex that is not a cone and not on the boundary has cut degree >= 2 (no dangling paths)
    std::vector<int> deg(nv, 0);
    for(Index e = 0; e < Index(itr.number_of_edges()); ++e) if(cut[e]) { const Index h = itr.edge_halfedge(e); ++deg[itr.origin(h)]; ++deg[itr.target(h)]; }
    bool no_dangling = true;
    for(Index v = 0; v < Index(nv); ++v)
      if(deg[v] == 1 && !itr.is_boundary_vertex(v)) no_dangling = no_dangling && std::find(cones.begin(), cones.end(), v) != cones.end();
    RF_CHECK(no_dangling);
  }
  // corners: equal across uncut edges, different across cut edges (at the non-cone end)
  bool consistent = true, separated = true;
  for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h) {
    if(itr.is_boundary_halfedge(h)) continue;
    const Index t = itr.twin(h);
    const bool same_start = r.corner_uv[h] == r.corner_uv[Itr::next(t)], same_end = r.corner_uv[Itr::next(h)] == r.corner_uv[t];
    if(!cut[itr.edge(h)]) consistent = consistent && same_start && same_end;
    else separated = separated && !(same_start && same_end);
  }
  RF_CHECK(consistent);
  RF_CHECK(separated);
  // the uv lengths reproduce the metric (both copies of the cut edges included)
  check_layout_lengths(itr, r.corner_uv, r.lengths, k, "cones", 1e-12);
  // angle sums: 2 pi - k at the cones, 2 pi elsewhere inside; the same in the uv
  const std::vector<double> sums = angle_sums(itr, r.lengths), uvs = uv_angle_sums(itr, r.corner_uv);
  double err = 0, uverr = 0;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) {
    if(itr.is_boundary_vertex(v)) continue;
    err = (std::max)(err, std::abs(sums[v] - (2 * PI - k[v])));
    uverr = (std::max)(uverr, std::abs(uvs[v] - (2 * PI - k[v])));
  }
  std::printf("  cones: recomputed cone angles off by %.2e (accuracy 1e-13), in the uv by %.2e\n", err, uverr);
  // recomputed from the final lengths: at the flow's accuracy 1e-13; from the uv: the layout's
  // relative length error (1e-12, checked above) moves a corner angle by about as much
  RF_CHECK_MSG(err <= 1e-13, "cone angles " + sci(err));
  RF_CHECK_MSG(uverr <= 1e-11, "cone angles in the uv " + sci(uverr));
  const Injectivity mine = my_injectivity(itr, r.corner_uv, cut);
  RF_CHECK(mine.loop_ok && mine.injective());
  // the boundary of the cut layout has 2 x (cut edges) + (boundary edges) segments
  bool ok = false;
  std::size_t boundary = 0;
  for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h) boundary += itr.is_boundary_halfedge(h);
  RF_CHECK(boundary_polygon(itr, r.corner_uv, cut, ok).size() == 2 * ncut + boundary && ok);

  // mesh level, both mesh types: corner uvs bit-identical to the mesh-independent ones; the
  // vertex uv map is not written (a cut was needed)
  auto mesh_level = [&](auto& m, const std::string& name) {
    auto kmap = get(CGAL::dynamic_vertex_property_t<double>(), m);
    auto vuv = get(CGAL::dynamic_vertex_property_t<Point_2>(), m);
    auto huv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), m);
    std::vector<typename boost::graph_traits<std::decay_t<decltype(m)> >::vertex_descriptor> vs;
    for(auto v : vertices(m)) { vs.push_back(v); put(kmap, v, 0.0); put(vuv, v, Point_2(-9, -9)); }
    for(Index c : cones) put(kmap, vs[itr.input_vertex(c)], PI / 2);
    const RF::Parameterization_result mr =
      RF::ricci_flow_parameterization(m, RF::parameters::target_curvature_map(kmap).accuracy(1e-13).vertex_uv_map(vuv).halfedge_uv_map(huv));
    RF_CHECK_MSG(mr.status == Status::OK, name + ": " + mr.message);
    RF_CHECK(!mr.layout.per_vertex);
    bool untouched = true;
    for(auto v : vertices(m)) untouched = untouched && get(vuv, v) == Point_2(-9, -9);
    RF_CHECK_MSG(untouched, name + ": vertex uv map written although a cut was needed");
    // corner (f, target(h)) -> uv; compare with the mesh-independent corner of the same vertex in the same face
    std::map<std::pair<std::size_t, std::size_t>, std::array<double, 2> > mine_by_corner, theirs;
    for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c)
      mine_by_corner[{std::size_t(itr.input_face(Itr::face(c))), std::size_t(itr.input_vertex(itr.origin(c)))}] = r.corner_uv[c];
    std::map<typename boost::graph_traits<std::decay_t<decltype(m)> >::vertex_descriptor, std::size_t> vid;
    for(std::size_t i = 0; i < vs.size(); ++i) vid[vs[i]] = i;
    std::size_t fi = 0;
    for(auto f : faces(m)) {
      for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m))
        theirs[{fi, vid[target(h, m)]}] = {{get(huv, h).x(), get(huv, h).y()}};
      ++fi;
    }
    RF_CHECK_MSG(theirs == mine_by_corner, name + ": corner uvs differ from the mesh-independent ones");
    return theirs;
  };
  Surface_mesh sm; build(s, sm);
  Polyhedron ph; build(s, ph);
  const auto a = mesh_level(sm, "cones Surface_mesh");
  const auto b = mesh_level(ph, "cones Polyhedron_3");
  RF_CHECK(a == b);
}

// ---------------------------------------------------------------------------------------------
// layouts that are not injective

static void test_non_injective()
{
  // a helical ramp over 1.5 turns: every vertex is on the boundary, the metric is its own flat
  // metric, and its layout is a spiral strip that overlaps itself
  {
    const RF::Polygon_soup s = helical_strip(3 * PI, 90);
    Itr itr;
    RF_CHECK(RF::make_intrinsic_triangulation(s, itr));
    const RF::Parameterization_result r = RF::ricci_flow_parameterization(itr, RF::make_free_boundary_target(itr));
    RF_CHECK_MSG(r.status == Status::LAYOUT_BOUNDARY_NOT_SIMPLE, RF::status_name(r.status));
    RF_CHECK(!r.layout.injective && r.layout.flipped_faces == 0 && r.layout.boundary_intersections > 0);
    RF_CHECK(r.corner_uv.size() == itr.number_of_halfedges()); // the layout is kept
    const Injectivity mine = my_injectivity(itr, r.corner_uv, std::vector<char>());
    RF_CHECK(mine.loop_ok && mine.flipped == 0 && mine.crossings > 0);
    RF_CHECK(mine.crossings == r.layout.boundary_intersections);
    check_layout_lengths(itr, r.corner_uv, r.lengths, std::vector<double>(), "spiral", 1e-12);
    // its uv angle sums are the 3D ones (rigid unfolding)
    const std::vector<double> a = angle_sums(itr, itr.lengths()), b = uv_angle_sums(itr, r.corner_uv);
    double e = 0;
    for(std::size_t v = 0; v < a.size(); ++v) e = (std::max)(e, std::abs(a[v] - b[v]));
    RF_CHECK(e <= 1e-10);
    // mesh level: refused, nothing written, mesh unchanged
    Surface_mesh m;
    build(s, m);
    auto vuv = get(CGAL::dynamic_vertex_property_t<Point_2>(), m);
    auto huv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), m);
    auto umap = get(CGAL::dynamic_vertex_property_t<double>(), m);
    for(auto v : vertices(m)) { put(vuv, v, Point_2(7, 7)); put(umap, v, 7.0); }
    for(auto h : halfedges(m)) put(huv, h, Point_2(7, 7));
    std::vector<Point_3> before;
    for(auto v : vertices(m)) before.push_back(m.point(v));
    const RF::Parameterization_result mr =
      RF::ricci_flow_parameterization(m, RF::parameters::vertex_uv_map(vuv).halfedge_uv_map(huv).vertex_conformal_factor_map(umap));
    RF_CHECK(mr.status == Status::LAYOUT_BOUNDARY_NOT_SIMPLE);
    bool untouched = true;
    for(auto v : vertices(m)) untouched = untouched && get(vuv, v) == Point_2(7, 7) && get(umap, v) == 7.0;
    for(auto h : halfedges(m)) untouched = untouched && get(huv, h) == Point_2(7, 7);
    RF_CHECK(untouched);
    std::vector<Point_3> after;
    for(auto v : vertices(m)) after.push_back(m.point(v));
    RF_CHECK(before == after && num_faces(m) == s.polygons.size());
  }
  // the same ramp over 3/4 of a turn is injective
  {
    const RF::Polygon_soup s = helical_strip(1.5 * PI, 45);
    Itr itr;
    RF_CHECK(RF::make_intrinsic_triangulation(s, itr));
    const RF::Parameterization_result r = RF::ricci_flow_parameterization(itr, RF::make_free_boundary_target(itr));
    RF_CHECK_MSG(r.status == Status::OK, r.message);
    const Injectivity mine = my_injectivity(itr, r.corner_uv, std::vector<char>());
    RF_CHECK(mine.loop_ok && mine.injective() && r.layout.injective);
  }
  // a saddle fan (angle sum 8 pi / 3 at its centre) laid out without flattening and without a
  // cut: the face that closes the fan comes out clockwise
  {
    const RF::Polygon_soup s = saddle_fan();
    Itr itr;
    RF_CHECK(RF::make_intrinsic_triangulation(s, itr));
    RF_CHECK_NEAR(angle_sums(itr, itr.lengths())[0], 8 * PI / 3, 1e-12);
    UV uv;
    const RF::Layout_result r = RF::layout_planar(itr, itr.lengths(), uv);
    RF_CHECK_MSG(r.status == Status::LAYOUT_NOT_INJECTIVE, RF::status_name(r.status));
    RF_CHECK(!r.injective && r.flipped_faces >= 1);
    RF_CHECK(my_flipped_faces(uv) == r.flipped_faces);
    RF_CHECK(!r.message.empty());
    // flattened with the free boundary it lays out injectively, one uv per vertex
    const RF::Parameterization_result flat = RF::ricci_flow_parameterization(itr, RF::make_free_boundary_target(itr));
    RF_CHECK_MSG(flat.status == Status::OK, flat.message);
    RF_CHECK(flat.layout.per_vertex && my_injectivity(itr, flat.corner_uv, std::vector<char>()).injective());
    RF_CHECK_NEAR(uv_angle_sums(itr, flat.corner_uv)[0], 2 * PI, 1e-10);
    // a cone of angle 3 pi (k = -pi) at the centre: cut to the boundary, the layout winds 1.5
    // times and its boundary crosses itself
    std::vector<double> k(itr.number_of_vertices(), 0.0);
    k[0] = -PI;
    const RF::Parameterization_result big = RF::ricci_flow_parameterization(itr, RF::make_free_boundary_target(itr, k));
    RF_CHECK_MSG(big.status == Status::LAYOUT_BOUNDARY_NOT_SIMPLE, RF::status_name(big.status));
    RF_CHECK(big.cones.size() == 1 && big.layout.cut_edges == 1 && !big.layout.per_vertex && big.layout.flipped_faces == 0);
    RF_CHECK_NEAR(angle_sums(itr, big.lengths)[0], 3 * PI, 1e-10); // the default accuracy
    const std::vector<char> cut = RF::cut_cones_to_boundary(itr, big.lengths, big.cones);
    const Injectivity mine = my_injectivity(itr, big.corner_uv, cut);
    RF_CHECK(mine.loop_ok && mine.flipped == 0 && mine.crossings > 0 && mine.crossings == big.layout.boundary_intersections);
    check_layout_lengths(itr, big.corner_uv, big.lengths, k, "cone 3 pi", 1e-12);
    // the same flat cone metric laid out without its cut: the closing face flips
    UV nocut;
    const RF::Layout_result f = RF::layout_planar(itr, big.lengths, nocut);
    RF_CHECK_MSG(f.status == Status::LAYOUT_NOT_INJECTIVE, RF::status_name(f.status));
    RF_CHECK(my_flipped_faces(nocut) == f.flipped_faces && f.flipped_faces >= 1);
    // a cone of angle 3 pi / 2 (k = pi / 2) is fine
    k[0] = PI / 2;
    const RF::Parameterization_result small = RF::ricci_flow_parameterization(itr, RF::make_free_boundary_target(itr, k));
    RF_CHECK_MSG(small.status == Status::OK, small.message);
    RF_CHECK(small.layout.cut_edges == 1 && !small.layout.per_vertex && small.layout.injective);
    RF_CHECK_NEAR(angle_sums(itr, small.lengths)[0], 1.5 * PI, 1e-10); // the default accuracy
    RF_CHECK_NEAR(uv_angle_sums(itr, small.corner_uv)[0], 1.5 * PI, 1e-10);
    RF_CHECK(my_injectivity(itr, small.corner_uv, RF::cut_cones_to_boundary(itr, small.lengths, small.cones)).injective());
  }
  // layout_planar on lengths that break a triangle inequality
  {
    const RF::Polygon_soup s = saddle_fan();
    Itr itr;
    RF_CHECK(RF::make_intrinsic_triangulation(s, itr));
    std::vector<double> l = itr.lengths();
    l[itr.edge(0)] = 3.0;
    UV uv;
    RF_CHECK(RF::layout_planar(itr, l, uv).status == Status::TRIANGLE_INEQUALITY_VIOLATED);
    // a cut that disconnects the disk is not a disk any more
    std::vector<char> cut(itr.number_of_edges(), 1);
    RF_CHECK(RF::layout_planar(itr, itr.lengths(), uv, cut).status == Status::WRONG_TOPOLOGY);
  }
}

// ---------------------------------------------------------------------------------------------
// the exact layout checks themselves

static void test_layout_checks_internals()
{
  using RF::internal::count_non_positive_faces;
  using RF::internal::count_boundary_self_intersections;
  const UV ccw = {{{0, 0}}, {{1, 0}}, {{0, 1}}}, cw = {{{0, 0}}, {{0, 1}}, {{1, 0}}}, flat = {{{0, 0}}, {{1, 1}}, {{3, 3}}};
  RF_CHECK(count_non_positive_faces(ccw, 1) == 0);
  RF_CHECK(count_non_positive_faces(cw, 1) == 1);
  RF_CHECK(count_non_positive_faces(flat, 1) == 1);
  // exactly collinear in binary, but not with a naive double cross product near 1e17
  {
    const double b = std::ldexp(1.0, 52);
    const UV near = {{{b, b}}, {{b + 1, b + 1}}, {{b + 2, b + 2}}};
    RF_CHECK(count_non_positive_faces(near, 1) == 1);
    const UV tiny = {{{0, 0}}, {{1, 0}}, {{0.5, 1e-300}}};
    RF_CHECK(count_non_positive_faces(tiny, 1) == 0);
  }
  auto poly = [](const UV& u) { std::vector<Point_2> p; for(const auto& x : u) p.emplace_back(x[0], x[1]); return p; };
  const UV square = {{{0, 0}}, {{1, 0}}, {{1, 1}}, {{0, 1}}};
  const UV bowtie = {{{0, 0}}, {{1, 1}}, {{1, 0}}, {{0, 1}}};
  const UV fold = {{{0, 0}}, {{2, 0}}, {{1, 0}}, {{1, 1}}};            // the second side runs back over the first
  const UV pinch = {{{0, 0}}, {{2, 0}}, {{1, 1}}, {{2, 2}}, {{0, 2}}, {{1, 1}}}; // touches itself at (1, 1)
  for(const UV* u : {&square, &bowtie, &fold, &pinch}) {
    const std::size_t lib = count_boundary_self_intersections(*u), mine = my_polygon_intersections(poly(*u));
    RF_CHECK_MSG((lib == 0) == (mine == 0), std::to_string(lib) + " vs " + std::to_string(mine));
  }
  RF_CHECK(count_boundary_self_intersections(square) == 0);
  RF_CHECK(count_boundary_self_intersections(bowtie) > 0);
  RF_CHECK(count_boundary_self_intersections(fold) > 0);
  RF_CHECK(count_boundary_self_intersections(pinch) > 0);
  // random polygons against the brute force (the sweep must miss nothing)
  std::uint64_t seed = 12345;
  auto rnd = [&seed]() { seed = seed * 6364136223846793005ULL + 1442695040888963407ULL; return double(seed >> 11) / 9007199254740992.0; };
  std::size_t agree = 0, total = 0, kernel_polygons = 0, kernel_simple = 0, random_crossing = 0;
  for(int t = 0; t < 300; ++t) {
    const int n = 4 + t % 20;
    UV u;
    bool kernel = false;
    if(t % 2 == 0) { // star-shaped: sorted angles, random radii
      std::vector<double> ang;
      for(int i = 0; i < n; ++i) ang.push_back(2 * PI * rnd());
      std::sort(ang.begin(), ang.end());
      double gap = ang.front() + 2 * PI - ang.back();
      for(std::size_t i = 1; i < ang.size(); ++i) gap = (std::max)(gap, ang[i] - ang[i - 1]);
      kernel = gap < PI; // every angular gap below pi: the origin is in the kernel, the polygon is simple
      for(double a : ang) { const double r = 0.5 + rnd(); u.push_back({{r * std::cos(a), r * std::sin(a)}}); }
    } else {
      for(int i = 0; i < n; ++i) u.push_back({{rnd(), rnd()}});
    }
    const std::size_t lib = count_boundary_self_intersections(u), mine = my_polygon_intersections(poly(u));
    ++total;
    agree += (lib == mine);
    kernel_polygons += kernel;
    kernel_simple += (kernel && mine == 0);
    random_crossing += (t % 2 == 1 && mine > 0);
  }
  RF_CHECK_MSG(agree == total, std::to_string(agree) + " of " + std::to_string(total));
  // both kinds occur: a polygon whose vertices go around the origin with every angular gap below
  // pi has the origin in its kernel, so it is simple by construction (the brute force must say so),
  // and random polygons of 5 or more vertices cross themselves in most draws
  RF_CHECK_MSG(kernel_polygons > 0 && kernel_simple == kernel_polygons,
               std::to_string(kernel_simple) + " of " + std::to_string(kernel_polygons) + " polygons with the origin in their kernel simple");
  RF_CHECK_MSG(random_crossing > 0, std::to_string(random_crossing) + " of 150 random polygons cross themselves");
}

// ---------------------------------------------------------------------------------------------
// the Moebius oracle

typedef std::complex<double> C;

static void test_moebius_oracle()
{
  // an irregular planar disk: jittered rings, Delaunay triangulated (the outer ring is on a
  // circle of radius 0.9, so the convex hull is the boundary)
  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vb;
  typedef CGAL::Triangulation_data_structure_2<Vb> Tds;
  typedef CGAL::Delaunay_triangulation_2<K, Tds> DT;
  std::uint64_t seed = 2026;
  auto rnd = [&seed]() { seed = seed * 6364136223846793005ULL + 1442695040888963407ULL; return double(seed >> 11) / 9007199254740992.0; };
  std::vector<std::pair<Point_2, std::size_t> > pts;
  pts.emplace_back(Point_2(0.01, -0.02), 0);
  const int rings = 8;
  for(int j = 1; j <= rings; ++j) {
    const int n = 6 * j;
    for(int i = 0; i < n; ++i) {
      const double a = 2 * PI * (i + 0.35 * (rnd() - 0.5)) / n;
      const double r = j == rings ? 0.9 : 0.9 * (j + 0.3 * (rnd() - 0.5)) / rings;
      pts.emplace_back(Point_2(r * std::cos(a), r * std::sin(a)), pts.size());
    }
  }
  DT dt;
  dt.insert(pts.begin(), pts.end());
  RF::Polygon_soup m;
  for(const auto& p : pts) m.points.push_back({{p.first.x(), p.first.y(), 0}});
  for(auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    m.polygons.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  Itr itr;
  const RF::Input_report in = RF::make_intrinsic_triangulation(m, itr);
  RF_CHECK_MSG(in && in.genus == 0 && in.boundary_loops == 1, in.message);
  if(!in) return;
  // the disk automorphism f(z) = (z - a) / (1 - conj(a) z), a = 0.5
  const C a(0.5, 0);
  auto f = [&](C z) { return (z - a) / (1.0 - std::conj(a) * z); };
  auto log_df = [&](C z) { return std::log((1 - std::norm(a)) / std::norm(1.0 - std::conj(a) * z)); };
  std::vector<C> z(m.points.size()), w(m.points.size());
  for(std::size_t i = 0; i < z.size(); ++i) { z[i] = C(m.points[i][0], m.points[i][1]); w[i] = f(z[i]); }
  // sanity of the oracle: |f(z) - f(y)| = |z - y| sqrt(|f'(z)| |f'(y)|)
  {
    double e = 0;
    for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h) {
      const std::size_t i = itr.input_vertex(itr.origin(h)), j = itr.input_vertex(itr.target(h));
      const double lhs = std::abs(w[i] - w[j]), rhs = std::abs(z[i] - z[j]) * std::exp(0.5 * (log_df(z[i]) + log_df(z[j])));
      e = (std::max)(e, std::abs(lhs - rhs) / rhs);
    }
    RF_CHECK_MSG(e <= 1e-13, "Moebius length identity " + sci(e));
  }
  // the target: the curvature of the image (0 inside, pi - angle sum on the boundary)
  std::vector<double> k(itr.number_of_vertices(), 0.0), theta(itr.number_of_vertices(), 0.0);
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) {
    const C p = w[itr.input_vertex(itr.origin(c))], q = w[itr.input_vertex(itr.target(c))], r = w[itr.input_vertex(itr.apex(c))];
    const double ang = std::arg((r - p) / (q - p));
    RF_CHECK(ang > 0); // the image triangles are positively oriented
    theta[itr.origin(c)] += ang;
  }
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) if(itr.is_boundary_vertex(v)) k[v] = PI - theta[v];
  RF::Flow_settings settings;
  settings.accuracy = 1e-12;
  const RF::Parameterization_result r =
    RF::ricci_flow_parameterization(itr, RF::make_curvature_target(itr, k), settings);
  RF_CHECK_MSG(r.status == Status::OK, r.message);
  if(!r) return;
  RF_CHECK(r.layout.per_vertex && r.layout.injective && r.cones.empty());
  // u = log|f'| + c
  double mean = 0;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) mean += r.u[v] - log_df(z[itr.input_vertex(v)]);
  mean /= double(itr.number_of_vertices());
  double ue = 0;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) ue = (std::max)(ue, std::abs(r.u[v] - log_df(z[itr.input_vertex(v)]) - mean));
  RF_CHECK_MSG(ue <= 1e-9, "u - log|f'| - c: " + sci(ue));
  // the layout is a similarity image of f(M): least squares fit uv ~ alpha w + beta
  auto similarity_residual = [&](const std::vector<C>& uv_of_vertex) {
    C cu(0), cw(0);
    const double n = double(uv_of_vertex.size());
    for(std::size_t i = 0; i < uv_of_vertex.size(); ++i) { cu += uv_of_vertex[i]; cw += w[i]; }
    cu /= n; cw /= n;
    C num(0); double den = 0, scale = 0;
    for(std::size_t i = 0; i < uv_of_vertex.size(); ++i) {
      const C x = w[i] - cw, y = uv_of_vertex[i] - cu;
      num += std::conj(x) * y; den += std::norm(x); scale += std::norm(y);
    }
    const C alpha = num / den;
    double res = 0;
    for(std::size_t i = 0; i < uv_of_vertex.size(); ++i) res += std::norm(alpha * (w[i] - cw) - (uv_of_vertex[i] - cu));
    return std::sqrt(res / scale);
  };
  std::vector<C> uv(m.points.size());
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) uv[itr.input_vertex(itr.origin(c))] = C(r.corner_uv[c][0], r.corner_uv[c][1]);
  const double res = similarity_residual(uv);
  RF_CHECK_MSG(res <= 1e-9, "layout vs f(M) up to a similarity: " + sci(res));
  check_layout_lengths(itr, r.corner_uv, r.lengths, std::vector<double>(), "Moebius", 1e-12);
  // a control: the residual against M itself (not a similarity of f(M)) is large
  {
    std::vector<C> zz(z);
    std::swap(w, zz);
    RF_CHECK(similarity_residual(uv) > 1e-3);
    std::swap(w, zz);
  }
  // mesh level, both mesh types, with the target map and the prescribed boundary
  auto mesh_level = [&](auto& mesh, const std::string& name) {
    auto kmap = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
    auto vuv = get(CGAL::dynamic_vertex_property_t<Point_2>(), mesh);
    auto umap = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
    std::size_t i = 0;
    for(auto v : vertices(mesh)) put(kmap, v, k[i++]); // no unreferenced vertices: intrinsic = input order
    const RF::Parameterization_result mr = RF::ricci_flow_parameterization(mesh,
      RF::parameters::target_curvature_map(kmap).boundary_condition(RF::Boundary_condition::PRESCRIBED_CURVATURE)
                     .accuracy(1e-12).vertex_uv_map(vuv).vertex_conformal_factor_map(umap));
    RF_CHECK_MSG(mr.status == Status::OK, name + ": " + mr.message);
    std::vector<C> out;
    std::vector<double> u;
    for(auto v : vertices(mesh)) { out.emplace_back(get(vuv, v).x(), get(vuv, v).y()); u.push_back(get(umap, v)); }
    RF_CHECK_MSG(out == uv && u == r.u, name + ": differs from the mesh-independent result");
    RF_CHECK(similarity_residual(out) <= 1e-9);
    return out;
  };
  Surface_mesh sm; build(m, sm);
  Polyhedron ph; build(m, ph);
  RF_CHECK(mesh_level(sm, "Moebius Surface_mesh") == mesh_level(ph, "Moebius Polyhedron_3"));
}

// ---------------------------------------------------------------------------------------------
// polygons, rectangles and mixed boundary conditions

typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Info_vb;
typedef CGAL::Triangulation_data_structure_2<Info_vb> Info_tds;
typedef CGAL::Delaunay_triangulation_2<K, Info_tds> Info_dt;

/// the Delaunay triangulation of planar points as a soup (the convex hull is the boundary)
static RF::Polygon_soup planar_delaunay(const std::vector<Point_2>& pts)
{
  std::vector<std::pair<Point_2, std::size_t> > with_info;
  for(std::size_t i = 0; i < pts.size(); ++i) with_info.emplace_back(pts[i], i);
  Info_dt dt;
  dt.insert(with_info.begin(), with_info.end());
  RF::Polygon_soup s;
  for(const Point_2& p : pts) s.points.push_back({{p.x(), p.y(), 0}});
  for(auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    s.polygons.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return s;
}

/// a jittered planar disk of `rings` rings (6 j points on ring j); the outer ring is on the unit
/// circle with its points 0, n/4, n/2, 3n/4 exactly at the angles pi/4 + m pi/2 (rings even),
/// the other boundary points jittered in angle, the interior jittered in angle and radius
static RF::Polygon_soup jittered_disk(int rings, std::uint64_t seed)
{
  auto rnd = [&seed]() { seed = seed * 6364136223846793005ULL + 1442695040888963407ULL; return double(seed >> 11) / 9007199254740992.0; };
  std::vector<Point_2> pts;
  pts.emplace_back(0.013, -0.021);
  for(int j = 1; j <= rings; ++j) {
    const int n = 6 * j;
    for(int i = 0; i < n; ++i) {
      const bool exact = j == rings && i % (n / 4) == 0;
      const double a = PI / 4 + 2 * PI * (i + (exact ? 0.0 : 0.35 * (rnd() - 0.5))) / n;
      const double r = j == rings ? 1.0 : (j + 0.3 * (rnd() - 0.5)) / rings;
      pts.emplace_back(r * std::cos(a), r * std::sin(a));
    }
  }
  return planar_delaunay(pts);
}

/// the rectangle [0, w] x [0, h] meshed by a jittered nx x ny grid (corners and sides exact)
static RF::Polygon_soup jittered_rectangle(double w, double h, int nx, int ny, std::uint64_t seed)
{
  auto rnd = [&seed]() { seed = seed * 6364136223846793005ULL + 1442695040888963407ULL; return double(seed >> 11) / 9007199254740992.0; };
  std::vector<Point_2> pts;
  for(int j = 0; j <= ny; ++j)
    for(int i = 0; i <= nx; ++i) {
      double x = w * i / nx, y = h * j / ny;
      if(i > 0 && i < nx) x += 0.3 * (rnd() - 0.5) * w / nx; // along the bottom and top sides too
      if(j > 0 && j < ny) y += 0.3 * (rnd() - 0.5) * h / ny;
      if(j == 0 || j == ny) y = h * j / ny;                  // the sides stay straight
      if(i == 0 || i == nx) x = w * i / nx;
      pts.emplace_back(x, y);
    }
  return planar_delaunay(pts);
}

/// the boundary vertices in loop order (interior to the left)
static std::vector<Index> boundary_cycle(const Itr& itr)
{
  std::vector<Index> cycle;
  const std::vector<std::vector<Index> > loops = itr.boundary_loops();
  if(loops.size() == 1) for(Index h : loops[0]) cycle.push_back(itr.origin(h));
  return cycle;
}

/// the boundary vertex of `cycle` nearest to the input point p (planar soups)
static std::size_t nearest_in_cycle(const Itr& itr, const RF::Polygon_soup& s, const std::vector<Index>& cycle, double x, double y)
{
  std::size_t best = 0;
  double bd = 1e300;
  for(std::size_t i = 0; i < cycle.size(); ++i) {
    const auto& p = s.points[itr.input_vertex(cycle[i])];
    const double d = std::hypot(p[0] - x, p[1] - y);
    if(d < bd) { bd = d; best = i; }
  }
  return best;
}

/// per-vertex uv of a layout without cut
static std::vector<std::array<double, 2> > vertex_uvs(const Itr& itr, const UV& corner_uv)
{
  std::vector<std::array<double, 2> > uv(itr.number_of_vertices());
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) uv[itr.origin(c)] = corner_uv[c];
  return uv;
}

/// checks a polygon map: reached, injective (library and independent check), the corner angles
/// of the uv layout are the prescribed ones, every other boundary vertex is straight (pi) and
/// every interior one flat (2 pi), and the boundary vertices between consecutive corners lie on
/// the line of the two corners (distance / side length). `corners` are positions in `cycle`, in
/// loop order. Returns the corner positions in the uv plane (empty on failure).
static std::vector<C> check_polygon_map(const Itr& itr, const RF::Parameterization_result& r, const std::vector<Index>& cycle,
                                        const std::vector<std::size_t>& corners, const std::vector<double>& angles,
                                        const std::string& name)
{
  std::vector<C> out;
  RF_CHECK_MSG(r.status == Status::OK, name + ": " + r.message);
  if(!r) return out;
  RF_CHECK_MSG(r.flow.max_curvature_error <= 1e-10, name + ": flow error " + sci(r.flow.max_curvature_error));
  RF_CHECK_MSG(r.layout.injective && r.layout.per_vertex && r.cones.empty(), name);
  const Injectivity mine = my_injectivity(itr, r.corner_uv, std::vector<char>());
  RF_CHECK_MSG(mine.loop_ok && mine.injective(), name + ": not injective (independent check)");
  // angle sums of the uv layout
  const std::vector<double> sums = uv_angle_sums(itr, r.corner_uv);
  std::vector<double> expected(itr.number_of_vertices(), 2 * PI);
  for(Index v : cycle) expected[v] = PI;
  for(std::size_t i = 0; i < corners.size(); ++i) expected[cycle[corners[i]]] = angles[i];
  double worst_corner = 0, worst_side = 0, worst_inside = 0;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) {
    const double e = std::abs(sums[v] - expected[v]);
    if(!itr.is_boundary_vertex(v)) worst_inside = (std::max)(worst_inside, e);
    else if(expected[v] == PI) worst_side = (std::max)(worst_side, e);
  }
  for(std::size_t i = 0; i < corners.size(); ++i) worst_corner = (std::max)(worst_corner, std::abs(sums[cycle[corners[i]]] - angles[i]));
  // the curvature recomputed from the final lengths, at the flow's accuracy (the maps here use 1e-12)
  const std::vector<double> lsums = angle_sums(itr, r.lengths);
  double worst_lengths = 0;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) worst_lengths = (std::max)(worst_lengths, std::abs(lsums[v] - expected[v]));
  std::printf("  %s: recomputed curvature off by %.2e (flow accuracy 1e-12); uv angles: corners %.2e, sides %.2e, inside %.2e\n",
              name.c_str(), worst_lengths, worst_corner, worst_side, worst_inside);
  RF_CHECK_MSG(worst_lengths <= 1e-12, name + ": recomputed curvature off by " + sci(worst_lengths));
  // the uv angles add the layout's rounding (relative length errors of 1e-12 at most on these disks)
  RF_CHECK_MSG(worst_corner <= 1e-10, name + ": corner angles off by " + sci(worst_corner));
  RF_CHECK_MSG(worst_side <= 1e-10, name + ": side vertices not straight, off by " + sci(worst_side));
  RF_CHECK_MSG(worst_inside <= 1e-10, name + ": not flat inside, off by " + sci(worst_inside));
  // straight sides
  const std::vector<std::array<double, 2> > uv = vertex_uvs(itr, r.corner_uv);
  auto at = [&](std::size_t i) { const auto& p = uv[cycle[i % cycle.size()]]; return C(p[0], p[1]); };
  double worst_line = 0;
  for(std::size_t c = 0; c < corners.size(); ++c) {
    const std::size_t a = corners[c], b = corners[(c + 1) % corners.size()];
    const std::size_t end = b > a ? b : b + cycle.size();
    const C pa = at(a), pb = at(end), d = pb - pa;
    for(std::size_t i = a + 1; i < end; ++i) {
      const C q = at(i) - pa;
      worst_line = (std::max)(worst_line, std::abs(std::imag(std::conj(d) * q)) / std::norm(d)); // distance / |d|
    }
  }
  RF_CHECK_MSG(worst_line <= 1e-9, name + ": boundary vertices off the sides by " + sci(worst_line) + " of a side length");
  for(std::size_t c : corners) out.push_back(at(c));
  return out;
}

/// the checks of a rectangle (corner positions in loop order): opposite sides parallel and of
/// equal length, right angles between consecutive sides; returns the modulus |side 01| / |side 12|
static double rectangle_modulus(const std::vector<C>& q, const std::string& name)
{
  if(q.size() != 4) return std::nan("");
  const C d[4] = {q[1] - q[0], q[2] - q[1], q[3] - q[2], q[0] - q[3]};
  auto sin_between = [](C a, C b) { return std::imag(std::conj(a) * b) / (std::abs(a) * std::abs(b)); };
  auto cos_between = [](C a, C b) { return std::real(std::conj(a) * b) / (std::abs(a) * std::abs(b)); };
  RF_CHECK_MSG(std::abs(sin_between(d[0], d[2])) <= 1e-9 && std::abs(sin_between(d[1], d[3])) <= 1e-9, name + ": opposite sides not parallel");
  RF_CHECK_MSG(std::abs(std::abs(d[0]) - std::abs(d[2])) <= 1e-9 * std::abs(d[0]) &&
               std::abs(std::abs(d[1]) - std::abs(d[3])) <= 1e-9 * std::abs(d[1]), name + ": opposite sides of different lengths");
  double worst = 0;
  for(int i = 0; i < 4; ++i) worst = (std::max)(worst, std::abs(cos_between(d[i], d[(i + 1) % 4])));
  RF_CHECK_MSG(worst <= 1e-9, name + ": sides not perpendicular, cos " + sci(worst));
  for(int i = 0; i < 4; ++i) RF_CHECK_MSG(sin_between(d[i], d[(i + 1) % 4]) > 0, name + ": the rectangle turns clockwise");
  return std::abs(d[0]) / std::abs(d[1]);
}

/// four corners spread along the boundary loop (positions 0, n/4, n/2, 3n/4) of a disk, mapped
/// onto a rectangle; the rectangle checks; returns the modulus
static double rectangle_of(const RF::Polygon_soup& s, const std::vector<std::size_t>* given_corners, const std::string& name,
                           bool mesh_level)
{
  Itr itr;
  const RF::Input_report in = RF::make_intrinsic_triangulation(s, itr);
  RF_CHECK_MSG(in, name + ": " + in.message);
  if(!in) return std::nan("");
  const std::vector<Index> cycle = boundary_cycle(itr);
  std::vector<std::size_t> corners;
  if(given_corners) corners = *given_corners;
  else for(int i = 0; i < 4; ++i) corners.push_back(i * cycle.size() / 4);
  const std::array<Index, 4> cv = {{cycle[corners[0]], cycle[corners[1]], cycle[corners[2]], cycle[corners[3]]}};
  const RF::Flow_target target = RF::make_rectangle_target(itr, cv);
  // the target itself: pi/2 at the corners, 0 elsewhere, curvature everywhere
  {
    bool ok = target.kind.size() == itr.number_of_vertices() && target.value.size() == itr.number_of_vertices();
    for(std::size_t v = 0; ok && v < target.kind.size(); ++v) {
      const bool corner = std::find(cv.begin(), cv.end(), Index(v)) != cv.end();
      ok = target.kind[v] == RF::Flow_target::Kind::CURVATURE && target.value[v] == (corner ? PI - PI / 2 : 0.0);
    }
    RF_CHECK_MSG(ok, name + ": rectangle target values");
    RF_CHECK(RF::check_target(itr, target, 1e-12) == Status::OK);
  }
  RF::Flow_settings settings;
  settings.accuracy = 1e-12;
  const RF::Parameterization_result r = RF::ricci_flow_parameterization(itr, target, settings);
  const std::vector<C> q = check_polygon_map(itr, r, cycle, corners, std::vector<double>(4, PI / 2), name);
  const double modulus = rectangle_modulus(q, name);
  if(r) check_layout_lengths(itr, r.corner_uv, r.lengths, std::vector<double>(), name, 0);
  if(mesh_level && r) {
    // the same target through the mesh-level function (prescribed curvature), both mesh types:
    // bit-identical to the mesh-independent layout
    const std::vector<std::array<double, 2> > mine = vertex_uvs(itr, r.corner_uv);
    auto run = [&](auto& mesh, const std::string& what) {
      auto kmap = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
      auto vuv = get(CGAL::dynamic_vertex_property_t<Point_2>(), mesh);
      std::size_t i = 0;
      for(auto v : vertices(mesh)) put(kmap, v, target.value[i++]); // every vertex used: intrinsic = input order
      const RF::Parameterization_result mr = RF::ricci_flow_parameterization(mesh,
        RF::parameters::target_curvature_map(kmap).boundary_condition(RF::Boundary_condition::PRESCRIBED_CURVATURE).accuracy(1e-12).vertex_uv_map(vuv));
      RF_CHECK_MSG(mr.status == Status::OK, what + ": " + mr.message);
      std::vector<std::array<double, 2> > got;
      for(auto v : vertices(mesh)) got.push_back({{get(vuv, v).x(), get(vuv, v).y()}});
      RF_CHECK_MSG(got == mine, what + ": differs from the mesh-independent rectangle");
    };
    Surface_mesh sm; build(s, sm);
    Polyhedron ph; build(s, ph);
    run(sm, name + " Surface_mesh");
    run(ph, name + " Polyhedron_3");
  }
  return modulus;
}

static void test_rectangles()
{
  for(const char* f : {"nefertiti.off", "mushroom.off"}) {
    RF::Polygon_soup s;
    if(!load(std::string(RICCI_FLOW_DATA_DIR) + "/" + f, s)) continue;
    const double m = rectangle_of(s, nullptr, std::string(f) + " rectangle", std::string(f) == "nefertiti.off");
    std::printf("%s rectangle: modulus %.12f\n", f, m);
    RF_CHECK_MSG(m > 0 && std::isfinite(m), std::string(f) + ": modulus " + sci(m));
  }
  // a jittered disk with corners at pi/4 + m pi/2: the rotation by pi/2 maps the domain with its
  // corners onto itself and swaps the sides, so the modulus of the smooth problem is 1; the
  // discrete one is 1 up to the discretisation error, at two resolutions
  double moduli[2] = {0, 0};
  for(int level = 0; level < 2; ++level) {
    const int rings = level == 0 ? 8 : 16;
    const RF::Polygon_soup s = jittered_disk(rings, 77 + level);
    Itr itr;
    RF_CHECK(RF::make_intrinsic_triangulation(s, itr));
    const std::vector<Index> cycle = boundary_cycle(itr);
    std::vector<std::size_t> corners;
    for(int m = 0; m < 4; ++m) corners.push_back(nearest_in_cycle(itr, s, cycle, std::cos(PI / 4 + m * PI / 2), std::sin(PI / 4 + m * PI / 2)));
    std::sort(corners.begin(), corners.end());
    const std::string name = "jittered disk " + std::to_string(rings) + " rings";
    moduli[level] = rectangle_of(s, &corners, name, level == 0);
    std::printf("%s: modulus %.12f (1 for the smooth domain)\n", name.c_str(), moduli[level]);
    RF_CHECK_MSG(std::abs(moduli[level] - 1) <= (level == 0 ? 5e-3 : 1e-3), name + ": modulus " + std::to_string(moduli[level]) + ", expected 1");
    // the modulus is a conformal invariant, and vertex scaling is exactly Moebius invariant: the
    // image of the mesh under the disk automorphism z -> (z - a) / (1 - conj(a) z) (same
    // triangulation, same corners, discretely conformally equivalent) has the same modulus
    if(level == 0) {
      RF::Polygon_soup t = s;
      const C a(0.3, 0.2);
      for(auto& p : t.points) { const C z(p[0], p[1]), w = (z - a) / (1.0 - std::conj(a) * z); p[0] = w.real(); p[1] = w.imag(); }
      const double mt = rectangle_of(t, &corners, name + " Moebius image", false);
      std::printf("%s: Moebius image modulus %.15f, relative difference %.2e\n", name.c_str(), mt, std::abs(mt - moduli[level]) / moduli[level]);
      // exact in exact arithmetic; both flows stop at 1e-12 (corner and side angles), which moves
      // the modulus by at most a few times that: 1e-11, the figure the manual gives
      RF_CHECK_MSG(std::abs(mt - moduli[level]) <= 1e-11 * moduli[level], name + ": Moebius image modulus " + std::to_string(mt) +
                   " vs " + std::to_string(moduli[level]));
    }
  }
  // the finer mesh is closer to the smooth modulus
  RF_CHECK_MSG(std::abs(moduli[1] - 1) < std::abs(moduli[0] - 1), "jittered disk: moduli at two resolutions " + std::to_string(moduli[0]) + ", " + std::to_string(moduli[1]));
  // a planar 2 x 1 rectangle with the corners at its corners is already a solution: the flow
  // leaves it (u = 0 up to round-off) and the modulus is 2, at two resolutions
  for(int level = 0; level < 2; ++level) {
    const int nx = level == 0 ? 12 : 24;
    const RF::Polygon_soup s = jittered_rectangle(2, 1, nx, nx / 2, 5 + level);
    Itr itr;
    RF_CHECK(RF::make_intrinsic_triangulation(s, itr));
    const std::vector<Index> cycle = boundary_cycle(itr);
    std::vector<std::size_t> corners = {nearest_in_cycle(itr, s, cycle, 0, 0), nearest_in_cycle(itr, s, cycle, 2, 0),
                                        nearest_in_cycle(itr, s, cycle, 2, 1), nearest_in_cycle(itr, s, cycle, 0, 1)};
    RF_CHECK(cycle.size() == std::size_t(2 * (nx + nx / 2)));
    std::sort(corners.begin(), corners.end()); // loop order
    const std::string name = "2 x 1 rectangle " + std::to_string(nx) + " x " + std::to_string(nx / 2);
    const double m = rectangle_of(s, &corners, name, false);
    // the planar input is its own solution: the modulus is the ratio of the input's sides from the
    // first corner in loop order to the second and from the second to the third (2 or 1/2)
    auto input_point = [&](std::size_t i) { const auto& p = s.points[itr.input_vertex(cycle[corners[i]])]; return C(p[0], p[1]); };
    const double expected = std::abs(input_point(1) - input_point(0)) / std::abs(input_point(2) - input_point(1));
    RF_CHECK_MSG(std::abs(expected - 2) <= 1e-15 || std::abs(expected - 0.5) <= 1e-15, name + ": input sides " + std::to_string(expected));
    RF_CHECK_MSG(std::abs(m - expected) <= 1e-9 * expected, name + ": modulus " + std::to_string(m) + ", the input's " + std::to_string(expected));
    const RF::Parameterization_result r = RF::ricci_flow_parameterization(itr, RF::make_rectangle_target(itr,
      {{cycle[corners[0]], cycle[corners[1]], cycle[corners[2]], cycle[corners[3]]}}));
    double umax = 0;
    for(double u : r.u) umax = (std::max)(umax, std::abs(u));
    RF_CHECK_MSG(r && umax <= 1e-9, name + ": the planar input moved, max |u| " + sci(umax));
  }
}

static void test_polygon_triangle()
{
  const double angles[3] = {PI / 2, PI / 3, PI / 6}; // sum of (pi - angle) = 2 pi
  auto run = [&](const RF::Polygon_soup& s, const std::string& name) {
    Itr itr;
    RF_CHECK(RF::make_intrinsic_triangulation(s, itr));
    const std::vector<Index> cycle = boundary_cycle(itr);
    const std::vector<std::size_t> corners = {0, cycle.size() / 3, 2 * cycle.size() / 3};
    std::vector<std::pair<Index, double> > c;
    for(int i = 0; i < 3; ++i) c.emplace_back(cycle[corners[i]], angles[i]);
    RF::Flow_settings settings;
    settings.accuracy = 1e-12;
    const RF::Parameterization_result r = RF::ricci_flow_parameterization(itr, RF::make_polygon_target(itr, c), settings);
    const std::vector<C> q = check_polygon_map(itr, r, cycle, corners, std::vector<double>(angles, angles + 3), name);
    if(q.size() != 3) return;
    // the law of sines: the side opposite each corner is proportional to the sine of its angle
    const double ratio[3] = {std::abs(q[2] - q[1]) / std::sin(angles[0]), std::abs(q[0] - q[2]) / std::sin(angles[1]),
                             std::abs(q[1] - q[0]) / std::sin(angles[2])};
    RF_CHECK_MSG(std::abs(ratio[0] - ratio[1]) <= 1e-9 * ratio[0] && std::abs(ratio[0] - ratio[2]) <= 1e-9 * ratio[0],
                 name + ": side lengths do not follow the law of sines");
  };
  RF::Polygon_soup s;
  if(load(std::string(RICCI_FLOW_DATA_DIR) + "/nefertiti.off", s)) run(s, "nefertiti triangle");
  run(jittered_disk(8, 99), "jittered disk triangle");
}

/// polygon targets that cannot be honoured are refused before any flow
static void test_polygon_refusals()
{
  RF::Polygon_soup s;
  if(!load(std::string(RICCI_FLOW_DATA_DIR) + "/nefertiti.off", s)) return;
  Itr itr;
  RF_CHECK(RF::make_intrinsic_triangulation(s, itr));
  const std::vector<Index> cycle = boundary_cycle(itr);
  Index inside = 0;
  while(itr.is_boundary_vertex(inside)) ++inside;
  const std::size_t n = cycle.size();
  const Index a = cycle[0], b = cycle[n / 4], c = cycle[n / 2], d = cycle[3 * n / 4];
  typedef std::vector<std::pair<Index, double> > Corners;
  struct Bad { Corners corners; Status status; const char* what; };
  const Bad bad[] = {
    {{{a, PI / 2}, {b, PI / 2}, {c, PI / 2}}, Status::GAUSS_BONNET_VIOLATED, "three right angles"},
    {{{a, PI / 2}, {b, PI / 2}, {c, PI / 2}, {d, PI / 2}, {cycle[n / 8], PI / 2}}, Status::GAUSS_BONNET_VIOLATED, "five right angles"},
    {{{a, PI / 2}, {b, PI / 2}, {c, PI / 2}, {inside, PI / 2}}, Status::TARGET_CURVATURE_OUT_OF_BOUNDS, "an interior corner"},
    {{{a, 0.0}, {b, PI}, {c, PI / 2}, {d, PI / 2}}, Status::TARGET_CURVATURE_OUT_OF_BOUNDS, "angle 0"},
    {{{a, -PI / 2}, {b, PI / 2}, {c, PI / 2}, {d, 2 * PI}}, Status::TARGET_CURVATURE_OUT_OF_BOUNDS, "negative angle"},
    {{{a, 2 * PI}, {b, PI / 2}, {c, PI / 2}, {d, -PI / 2}}, Status::TARGET_CURVATURE_OUT_OF_BOUNDS, "angle 2 pi"},
    {{{a, std::nan("")}, {b, PI / 2}, {c, PI / 2}, {d, PI / 2}}, Status::TARGET_CURVATURE_OUT_OF_BOUNDS, "angle NaN"},
    {{{a, PI / 2}, {a, PI / 2}, {c, PI / 2}, {d, PI / 2}}, Status::TARGET_CURVATURE_OUT_OF_BOUNDS, "a corner given twice"},
    {{{a, PI / 2}, {b, PI / 2}, {c, PI / 2}, {Index(itr.number_of_vertices()), PI / 2}}, Status::INVALID_PARAMETER, "index out of range"},
  };
  for(const Bad& x : bad) {
    const RF::Flow_target t = RF::make_polygon_target(itr, x.corners);
    std::string msg;
    const Status st = RF::check_target(itr, t, 1e-12, &msg);
    RF_CHECK_MSG(st == x.status, std::string(x.what) + ": " + RF::status_name(st));
    const RF::Parameterization_result r = RF::ricci_flow_parameterization(itr, t);
    RF_CHECK_MSG(r.status == x.status && r.u.empty() && r.corner_uv.empty() && r.flow.iterations == 0, std::string(x.what) + ": " + RF::status_name(r.status));
  }
  // an angle of 3 pi / 2 (a reflex corner) is admissible: a hexagon-shaped L (5 x pi/2 + 3 pi / 2)
  const Corners l_shape = {{cycle[0], PI / 2}, {cycle[n / 6], PI / 2}, {cycle[2 * n / 6], PI / 2}, {cycle[3 * n / 6], 1.5 * PI},
                           {cycle[4 * n / 6], PI / 2}, {cycle[5 * n / 6], PI / 2}};
  RF_CHECK(RF::check_target(itr, RF::make_polygon_target(itr, l_shape), 1e-12) == Status::OK);
}

/// u prescribed on half of the boundary, straight (curvature 0) on the other half
static void test_mixed()
{
  RF::Polygon_soup s;
  if(!load(std::string(RICCI_FLOW_DATA_DIR) + "/nefertiti.off", s)) return;
  Itr itr;
  RF_CHECK(RF::make_intrinsic_triangulation(s, itr));
  const std::size_t nv = itr.number_of_vertices();
  RF_CHECK(nv == s.points.size()); // every vertex used: intrinsic = input order
  const std::vector<Index> cycle = boundary_cycle(itr);
  const std::size_t n = cycle.size(), half = n / 2;
  std::vector<char> constrained(nv, 0);
  for(std::size_t i = 0; i <= half; ++i) constrained[cycle[i]] = 1;
  // prescribed values: 0, or a non-constant function of the position
  double lo = 1e300, hi = -1e300;
  for(const auto& p : s.points) { lo = (std::min)(lo, p[0]); hi = (std::max)(hi, p[0]); }
  auto g = [&](Index v) { return 0.2 * (s.points[v][0] - lo) / (hi - lo) - 0.1; };
  for(int variant = 0; variant < 2; ++variant) {
    const std::string name = variant == 0 ? "mixed, u = 0" : "mixed, u = g(x)";
    RF::Flow_target t = RF::make_curvature_target(itr, std::vector<double>(nv, 0.0));
    for(Index v = 0; v < Index(nv); ++v)
      if(constrained[v]) { t.kind[v] = RF::Flow_target::Kind::SCALE; t.value[v] = variant == 0 ? 0.0 : g(v); }
    RF::Flow_settings settings;
    settings.accuracy = 1e-12;
    const RF::Parameterization_result r = RF::ricci_flow_parameterization(itr, t, settings);
    RF_CHECK_MSG(r.status == Status::OK, name + ": " + r.message);
    if(!r) continue;
    RF_CHECK(r.layout.injective && r.layout.per_vertex && my_injectivity(itr, r.corner_uv, std::vector<char>()).injective());
    // u is exactly the prescribed value where constrained
    bool exact = true;
    for(Index v = 0; v < Index(nv); ++v) if(constrained[v]) exact = exact && r.u[v] == t.value[v];
    RF_CHECK_MSG(exact, name + ": a prescribed u moved");
    // the metric is the vertex scaling of the input by u (edge by edge, relative 1e-14)
    double scaling = 0;
    for(Index h = 0; h < Index(itr.number_of_halfedges()); ++h) {
      const Index e = itr.edge(h);
      const double l = itr.length(e) * std::exp(0.5 * (r.u[itr.origin(h)] + r.u[itr.target(h)]));
      scaling = (std::max)(scaling, std::abs(r.lengths[e] - l) / l);
    }
    RF_CHECK_MSG(scaling <= 1e-14, name + ": not the vertex scaling by u: " + sci(scaling));
    // curvature (independent angles): 0 wherever it is the target
    const std::vector<double> sums = angle_sums(itr, r.lengths);
    double worst = 0, total = 0;
    for(Index v = 0; v < Index(nv); ++v) {
      const double k = (itr.is_boundary_vertex(v) ? PI : 2 * PI) - sums[v];
      total += k;
      if(!constrained[v]) worst = (std::max)(worst, std::abs(k));
    }
    double constrained_turning = 0;
    for(Index v = 0; v < Index(nv); ++v) if(constrained[v]) constrained_turning += PI - sums[v];
    std::printf("  %s: recomputed curvature off by %.2e (accuracy 1e-12), Gauss-Bonnet %.2e, constrained turning - 2 pi %.2e\n",
                name.c_str(), worst, total - 2 * PI, constrained_turning - 2 * PI);
    RF_CHECK_MSG(worst <= 1e-12, name + ": curvature targets missed by " + sci(worst) + " (flow accuracy 1e-12)");
    // Gauss-Bonnet of the result: the constrained half carries all of the turning, 2 pi; the sums
    // of 299 angle sums in double: 1e-12 is a few hundred ulps of 2 pi
    RF_CHECK_NEAR(total, 2 * PI, 1e-12);
    RF_CHECK_NEAR(constrained_turning, 2 * PI, 1e-12);
    // the free half of the boundary is one straight segment in the layout, from the last
    // constrained vertex (position half) to the first (position 0)
    const std::vector<std::array<double, 2> > uv = vertex_uvs(itr, r.corner_uv);
    auto at = [&](std::size_t i) { const auto& p = uv[cycle[i % n]]; return C(p[0], p[1]); };
    const C pa = at(half), d = at(n) - pa;
    double worst_line = 0, progress = 0;
    bool monotone = true;
    for(std::size_t i = half + 1; i < n; ++i) {
      const C q = at(i) - pa;
      worst_line = (std::max)(worst_line, std::abs(std::imag(std::conj(d) * q)) / std::norm(d));
      const double tpar = std::real(std::conj(d) * q) / std::norm(d);
      monotone = monotone && tpar > progress && tpar < 1;
      progress = tpar;
    }
    RF_CHECK_MSG(worst_line <= 1e-9, name + ": the straight half is off its line by " + sci(worst_line));
    RF_CHECK_MSG(monotone, name + ": the straight half does not run monotonically along its segment");
    check_layout_lengths(itr, r.corner_uv, r.lengths, std::vector<double>(), name, 1e-12);

    // mesh level: boundary_condition(MIXED), both mesh types, bit-identical to the above
    auto mesh_level = [&](auto& mesh, const std::string& what) {
      auto cmap = get(CGAL::dynamic_vertex_property_t<bool>(), mesh);
      auto smap = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
      auto vuv = get(CGAL::dynamic_vertex_property_t<Point_2>(), mesh);
      auto umap = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
      std::size_t i = 0;
      for(auto v : vertices(mesh)) { put(cmap, v, constrained[i] != 0); put(smap, v, variant == 0 ? 0.0 : g(Index(i))); ++i; }
      const auto np = RF::parameters::boundary_condition(RF::Boundary_condition::MIXED).scale_constraint_map(cmap)
                        .accuracy(1e-12).vertex_uv_map(vuv).vertex_conformal_factor_map(umap);
      const RF::Parameterization_result mr = variant == 0 ? RF::ricci_flow_parameterization(mesh, np)
                                                          : RF::ricci_flow_parameterization(mesh, np.target_scale_map(smap));
      RF_CHECK_MSG(mr.status == Status::OK, what + ": " + mr.message);
      std::vector<std::array<double, 2> > got;
      std::vector<double> u;
      for(auto v : vertices(mesh)) { got.push_back({{get(vuv, v).x(), get(vuv, v).y()}}); u.push_back(get(umap, v)); }
      RF_CHECK_MSG(got == uv && u == r.u, what + ": differs from the mesh-independent result");
      // compute_ricci_flow alone gives the same u
      auto umap2 = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
      const RF::Flow_result fr = variant == 0
        ? RF::compute_ricci_flow(mesh, RF::parameters::boundary_condition(RF::Boundary_condition::MIXED).scale_constraint_map(cmap).accuracy(1e-12).vertex_conformal_factor_map(umap2))
        : RF::compute_ricci_flow(mesh, RF::parameters::boundary_condition(RF::Boundary_condition::MIXED).scale_constraint_map(cmap).target_scale_map(smap).accuracy(1e-12).vertex_conformal_factor_map(umap2));
      RF_CHECK_MSG(fr.status == Status::OK, what + " compute_ricci_flow: " + fr.message);
      std::vector<double> u2;
      for(auto v : vertices(mesh)) u2.push_back(get(umap2, v));
      RF_CHECK_MSG(u2 == r.u, what + ": compute_ricci_flow differs");
      return got;
    };
    Surface_mesh sm; build(s, sm);
    Polyhedron ph; build(s, ph);
    RF_CHECK(mesh_level(sm, name + " Surface_mesh") == mesh_level(ph, name + " Polyhedron_3"));
  }
  // mesh-level failures leave the output maps unwritten
  auto refused = [&](auto& mesh, const std::string& what) {
    auto vuv = get(CGAL::dynamic_vertex_property_t<Point_2>(), mesh);
    auto umap = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
    auto none = get(CGAL::dynamic_vertex_property_t<bool>(), mesh);
    auto kmap = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
    for(auto v : vertices(mesh)) { put(vuv, v, Point_2(7, 7)); put(umap, v, 7.0); put(none, v, false); put(kmap, v, 0.0); }
    auto untouched = [&]() {
      bool ok = true;
      for(auto v : vertices(mesh)) ok = ok && get(vuv, v) == Point_2(7, 7) && get(umap, v) == 7.0;
      return ok;
    };
    // MIXED without a scale_constraint_map
    const RF::Parameterization_result a = RF::ricci_flow_parameterization(mesh,
      RF::parameters::boundary_condition(RF::Boundary_condition::MIXED).vertex_uv_map(vuv).vertex_conformal_factor_map(umap));
    RF_CHECK_MSG(a.status == Status::INVALID_PARAMETER && !a.message.empty(), what + ": " + RF::status_name(a.status));
    const RF::Flow_result fa = RF::compute_ricci_flow(mesh,
      RF::parameters::boundary_condition(RF::Boundary_condition::MIXED).target_scale_map(kmap).vertex_conformal_factor_map(umap));
    RF_CHECK_MSG(fa.status == Status::INVALID_PARAMETER, what + ": " + RF::status_name(fa.status));
    RF_CHECK_MSG(untouched(), what + ": maps written on INVALID_PARAMETER");
    // MIXED with no vertex constrained: curvature 0 everywhere violates Gauss-Bonnet (2 pi)
    const RF::Parameterization_result b = RF::ricci_flow_parameterization(mesh,
      RF::parameters::boundary_condition(RF::Boundary_condition::MIXED).scale_constraint_map(none).target_curvature_map(kmap)
                     .vertex_uv_map(vuv).vertex_conformal_factor_map(umap));
    RF_CHECK_MSG(b.status == Status::GAUSS_BONNET_VIOLATED, what + ": " + RF::status_name(b.status));
    RF_CHECK_MSG(untouched(), what + ": maps written on GAUSS_BONNET_VIOLATED");
  };
  Surface_mesh sm; build(s, sm);
  Polyhedron ph; build(s, ph);
  refused(sm, "refused Surface_mesh");
  refused(ph, "refused Polyhedron_3");
}

int main(int argc, char** argv)
{
  using ricci_flow_test::Needs;
  return ricci_flow_test::run_sections(argc, argv, {
    { "layout checks internals", test_layout_checks_internals, Needs::NOTHING },
    { "free boundary", test_free_boundary, Needs::NOTHING },
    { "cones", test_cones, Needs::NOTHING },
    { "non-injective", test_non_injective, Needs::NOTHING },
    { "moebius oracle", test_moebius_oracle, Needs::NOTHING },
    { "rectangles", test_rectangles, Needs::NOTHING },
    { "polygon triangle", test_polygon_triangle, Needs::NOTHING },
    { "polygon refusals", test_polygon_refusals, Needs::NOTHING },
    { "mixed", test_mixed, Needs::NOTHING },
    { "corpus disks", test_free_boundary_corpus, Needs::CORPUS },
  });
}
