// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

// Tests of the flow on the symmetric double (Flow_settings::symmetric_double):
//  (a) Intrinsic_triangulation::assign() reproduces build()'s triangulation and rejects broken arrays;
//  (b) the double of a disk: closed, Euler characteristic 2, an orientation-reversing involution
//      fixing exactly the boundary vertices, mirror edges = the boundary, equal angle sums of the copies;
//  (c) a planar disk with a vertex close to the middle of a boundary edge and a cone that pulls it
//      over the edge: without the double the flow stops (TRIANGLE_INEQUALITY_VIOLATED), with it it
//      converges, and the cut surface is checked (vertices, boundary, curvature recomputed from the
//      cut lengths, Gauss-Bonnet, boundary lengths);
//  (d) the corpus disks (free boundary, flips on), with and without the double: convergence, an
//      injective layout of the cut surface, the same checks; the default (off) is unchanged;
//  (e) the common subdivision of a flow on the double: the needles, a flow that never doubles
//      (the same subdivision as compute_common_subdivision()), and the corpus disks, with the
//      Riemann map's Euclidean suffix where stuck edges are left.
// The corpus disks are the corpus part (`--part corpus`); the rest needs nothing.

#include <CGAL/Ricci_flow/ricci_flow_parameterization.h>
#include <CGAL/Ricci_flow/make_intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>
#include <CGAL/Ricci_flow/internal/Symmetric_double.h>
#include <CGAL/Ricci_flow/common_subdivision.h>
#include <CGAL/Ricci_flow/internal/layout_checks.h>

#include "ricci_flow_test.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace RF = CGAL::Ricci_flow;
using RF::Status;
typedef RF::Intrinsic_triangulation Itr;
typedef Itr::Index Index;
static const double PI = 3.14159265358979323846;

static std::string sci(double x) { char b[32]; std::snprintf(b, sizeof b, "%.2e", x); return b; }

// ---------------------------------------------------------------------------------------------
// helpers

typedef std::array<double, 2> P2;

static Itr planar(const std::vector<P2>& pts, const std::vector<std::array<std::size_t, 3> >& tris)
{
  std::vector<double> l(3 * tris.size());
  for(std::size_t f = 0; f < tris.size(); ++f)
    for(int k = 0; k < 3; ++k) {
      const P2& a = pts[tris[f][k]];
      const P2& b = pts[tris[f][(k + 1) % 3]];
      l[3 * f + k] = std::hypot(a[0] - b[0], a[1] - b[1]);
    }
  Itr t;
  const Status s = t.build(pts.size(), tris, l);
  RF_CHECK(s == Status::OK);
  return t;
}

/// angle sums per vertex in long double from the lengths (law of cosines); false if a face is not a strict triangle
static bool angle_sums(const Itr& t, const std::vector<double>& l, std::vector<long double>& sum)
{
  sum.assign(t.number_of_vertices(), 0.0L);
  for(Index f = 0; f < Index(t.number_of_faces()); ++f) {
    long double e[3];
    for(int k = 0; k < 3; ++k) e[k] = l[t.edge(Itr::next(Itr::halfedge(f, k)))]; // opposite corner k
    for(int k = 0; k < 3; ++k) {
      const long double a = e[k], b = e[(k + 1) % 3], c = e[(k + 2) % 3];
      if(!(a < b + c && b < a + c && c < a + b)) return false;
      sum[t.origin(Itr::halfedge(f, k))] += std::acos(std::max(-1.0L, std::min(1.0L, (b * b + c * c - a * a) / (2 * b * c))));
    }
  }
  return true;
}

/// the checks of a cut surface against its input: vertices, boundary, curvature, Gauss-Bonnet
struct Cut_report { double max_k_err = 0, gauss_bonnet = 0, boundary_rel = 0; std::size_t boundary_changed = 0; bool ok = false; };

static Cut_report check_cut(const Itr& in, const RF::Flow_target& target, const Itr& T, const std::vector<double>& l,
                            const std::vector<Index>& input_edge, const std::string& tag)
{
  Cut_report rep;
  bool ok = T.number_of_vertices() == in.number_of_vertices() && T.number_of_boundary_loops() == in.number_of_boundary_loops() &&
            T.euler_characteristic() == in.euler_characteristic() && l.size() == T.number_of_edges() &&
            input_edge.size() == T.number_of_edges();
  RF_CHECK_MSG(ok, tag + ": cut surface has the input's vertices, boundary loops and Euler characteristic");
  if(!ok) return rep;
  for(Index v = 0; v < Index(T.number_of_vertices()); ++v)
    ok = ok && T.input_vertex(v) == in.input_vertex(v) && T.is_boundary_vertex(v) == in.is_boundary_vertex(v);
  RF_CHECK_MSG(ok, tag + ": vertex numbering and boundary vertices kept");
  // boundary edges as vertex pairs, with lengths; input_edge valid and consistent
  std::map<std::pair<Index, Index>, Index> in_b;
  for(Index h = 0; h < Index(in.number_of_halfedges()); ++h)
    if(in.is_boundary_halfedge(h)) in_b[{ in.origin(h), in.target(h) }] = in.edge(h);
  std::size_t nb = 0;
  bool edges_ok = true;
  for(Index h = 0; h < Index(T.number_of_halfedges()); ++h) {
    const Index e = T.edge(h), ie = input_edge[e];
    if(ie != Itr::null()) { // never flipped: the same end points as the input edge
      const Index g = in.edge_halfedge(ie);
      const bool same = (T.origin(h) == in.origin(g) && T.target(h) == in.target(g)) || (T.origin(h) == in.target(g) && T.target(h) == in.origin(g));
      edges_ok = edges_ok && same;
    }
    if(!T.is_boundary_halfedge(h)) continue;
    ++nb;
    auto it = in_b.find({ T.origin(h), T.target(h) });
    if(it == in_b.end()) { edges_ok = false; continue; }
    const double l0 = in.length(it->second), rel = std::abs(l[e] - l0) / l0;
    if(ie == Itr::null()) ++rep.boundary_changed; else edges_ok = edges_ok && ie == it->second;
    rep.boundary_rel = std::max(rep.boundary_rel, rel);
  }
  RF_CHECK_MSG(edges_ok && nb == in_b.size(), tag + ": boundary edges are the input's (same oriented vertex pairs), input_edge consistent");
  std::vector<long double> s;
  const bool tri = angle_sums(T, l, s);
  RF_CHECK_MSG(tri, tag + ": every face of the cut surface is a strict triangle");
  if(!tri) return rep;
  long double total = 0;
  for(Index v = 0; v < Index(T.number_of_vertices()); ++v) {
    const long double k = (T.is_boundary_vertex(v) ? PI : 2 * PI) - s[v];
    total += k;
    if(target.kind[v] == RF::Flow_target::Kind::CURVATURE) rep.max_k_err = std::max(rep.max_k_err, double(std::fabs(k - target.value[v])));
  }
  rep.gauss_bonnet = double(std::fabs(total - 2 * PI * in.euler_characteristic()));
  // at the flow's default accuracy 1e-10
  RF_CHECK_MSG(rep.max_k_err <= 1e-10, tag + ": curvature recomputed from the cut lengths meets the target, error " + std::to_string(rep.max_k_err));
  RF_CHECK_MSG(rep.gauss_bonnet <= 1e-9, tag + ": Gauss-Bonnet");
  rep.ok = true;
  return rep;
}

// ---------------------------------------------------------------------------------------------
// (a) assign

static void test_assign()
{
  const std::vector<P2> pts = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }, { 0.5, 0.4 } };
  const Itr a = planar(pts, { { 0, 1, 4 }, { 1, 2, 4 }, { 2, 3, 4 }, { 3, 0, 4 } });
  std::vector<Index> origin, twin, iv, ifc;
  std::vector<double> hl;
  for(Index h = 0; h < Index(a.number_of_halfedges()); ++h) { origin.push_back(a.origin(h)); twin.push_back(a.twin(h)); hl.push_back(a.length(a.edge(h))); }
  for(Index v = 0; v < Index(a.number_of_vertices()); ++v) iv.push_back(a.input_vertex(v));
  for(Index f = 0; f < Index(a.number_of_faces()); ++f) ifc.push_back(a.input_face(f));
  Itr b;
  RF_CHECK(b.assign(origin, twin, hl, iv, ifc, false) == Status::OK);
  bool same = b.number_of_edges() == a.number_of_edges() && b.number_of_vertices() == a.number_of_vertices() && !b.has_flips();
  for(Index h = 0; same && h < Index(a.number_of_halfedges()); ++h)
    same = b.origin(h) == a.origin(h) && b.twin(h) == a.twin(h) && b.length(b.edge(h)) == a.length(a.edge(h)) &&
           (b.twin(h) == Itr::null() || b.edge(b.twin(h)) == b.edge(h));
  for(Index v = 0; same && v < Index(a.number_of_vertices()); ++v)
    same = b.is_boundary_vertex(v) == a.is_boundary_vertex(v) && b.origin(b.vertex_halfedge(v)) == v &&
           (!b.is_boundary_vertex(v) || b.is_boundary_halfedge(b.vertex_halfedge(v)));
  RF_CHECK(same);
  RF_CHECK(b.assign(origin, twin, hl, iv, ifc, true) == Status::OK && b.has_flips());
  // broken arrays
  std::vector<Index> t2 = twin;
  Index inner = 0;
  while(twin[inner] == Itr::null()) ++inner;
  t2[inner] = Itr::null(); // no longer an involution
  RF_CHECK(b.assign(origin, t2, hl, iv, ifc, false) == Status::INVALID_PARAMETER && b.number_of_faces() == 0);
  std::vector<double> h2 = hl;
  h2[inner] *= 1.5;
  RF_CHECK(b.assign(origin, twin, h2, iv, ifc, false) == Status::INVALID_PARAMETER);
  std::vector<Index> iv2 = iv;
  iv2.push_back(99); // an unused vertex
  RF_CHECK(b.assign(origin, twin, hl, iv2, ifc, false) == Status::INVALID_PARAMETER);
  std::vector<Index> o2 = origin;
  std::swap(o2[0], o2[1]); // twins no longer run backwards
  RF_CHECK(b.assign(o2, twin, hl, iv, ifc, false) == Status::INVALID_PARAMETER);
}

// ---------------------------------------------------------------------------------------------
// (b) the double

/// a planar disk: a strip of rows of points, row r at height h_r, odd rows offset by half a step
static void strip(int cols, int rows, std::vector<P2>& pts, std::vector<std::array<std::size_t, 3> >& tris)
{
  pts.clear(); tris.clear();
  for(int r = 0; r < rows; ++r)
    for(int c = 0; c <= cols; ++c) pts.push_back({ { c + (r % 2 ? 0.5 : 0.0) - (r % 2 && c == cols ? 0.5 : 0.0), 0.8 * r } });
  auto id = [cols](int r, int c) { return std::size_t(r * (cols + 1) + c); };
  for(int r = 0; r + 1 < rows; ++r)
    for(int c = 0; c < cols; ++c) {
      if(r % 2 == 0) { tris.push_back({ { id(r, c), id(r, c + 1), id(r + 1, c) } }); tris.push_back({ { id(r, c + 1), id(r + 1, c + 1), id(r + 1, c) } }); }
      else { tris.push_back({ { id(r, c), id(r + 1, c + 1), id(r + 1, c) } }); tris.push_back({ { id(r, c), id(r, c + 1), id(r + 1, c + 1) } }); }
    }
}

static void test_double()
{
  std::vector<P2> pts;
  std::vector<std::array<std::size_t, 3> > tris;
  strip(6, 5, pts, tris);
  const Itr s = planar(pts, tris);
  RF_CHECK(s.number_of_boundary_loops() == 1 && s.euler_characteristic() == 1);
  RF::internal::Symmetric_double sd;
  RF_CHECK(RF::internal::make_symmetric_double(s, sd) == Status::OK);
  const Itr& D = sd.D;
  std::size_t nb = 0;
  for(Index v = 0; v < Index(s.number_of_vertices()); ++v) nb += s.is_boundary_vertex(v);
  RF_CHECK(D.number_of_boundary_loops() == 0 && D.euler_characteristic() == 2);
  RF_CHECK(D.number_of_vertices() == 2 * s.number_of_vertices() - nb && D.number_of_faces() == 2 * s.number_of_faces());
  std::vector<Index> sigma;
  RF_CHECK(RF::internal::find_halfedge_symmetry(D, sd.mirror_vertex, sigma));
  std::size_t fixed_vertices = 0, mirror_edges = 0;
  for(Index v = 0; v < Index(D.number_of_vertices()); ++v) fixed_vertices += sd.mirror_vertex[v] == v;
  bool inv = sigma.size() == D.number_of_halfedges();
  for(Index h = 0; inv && h < Index(D.number_of_halfedges()); ++h) {
    inv = sigma[sigma[h]] == h && sigma[h] != h && sd.sigma_edge[D.edge(h)] == D.edge(sigma[h]);
    mirror_edges += sigma[h] == D.twin(h);
  }
  RF_CHECK(inv && fixed_vertices == nb && mirror_edges == 2 * nb); // each mirror edge: two halfedges
  std::vector<long double> sd_sum, s_sum;
  RF_CHECK(angle_sums(D, D.lengths(), sd_sum) && angle_sums(s, s.lengths(), s_sum));
  double dev = 0;
  for(Index v = 0; v < Index(D.number_of_vertices()); ++v) {
    const Index c = sd.vertex_class[v];
    dev = std::max(dev, double(std::fabs(sd_sum[v] - (s.is_boundary_vertex(c) ? 2 : 1) * s_sum[c])));
  }
  RF_CHECK_MSG(dev <= 1e-13, "angle sums of the double: twice the surface's on the mirror, the surface's elsewhere");
  // no boundary: refused
  RF::internal::Symmetric_double sd2;
  RF_CHECK(RF::internal::make_symmetric_double(D, sd2) == Status::INVALID_PARAMETER);
  // lengths a flow's trial step overflowed: the symmetric flips refuse them (as flip_to_delaunay
  // does) instead of handing infinities to the exact Delaunay predicate (which asserted)
  for(double bad : {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(), 0.0}) {
    Itr D2 = sd.D;
    std::vector<double> l = D2.lengths();
    l[l.size() / 2] = bad;
    std::size_t flipped = 0;
    const RF::internal::Symmetric_flip_result fr = RF::internal::flip_symmetric_to_delaunay(
        D2, l, sd.sigma_edge, RF::Flip_rule::PTOLEMY, [](Index) { return false; }, [&](Index) { ++flipped; });
    RF_CHECK_MSG(fr.flip.status == Status::INVALID_PARAMETER && flipped == 0, "non-finite length: " + fr.flip.message);
  }
}

// ---------------------------------------------------------------------------------------------
// (c) the needle: a vertex 2% of the edge length above the middle of a boundary edge

/// `height`: of the vertex above the middle of the boundary edge (edge length 1); `at_input`: the
/// angle opposite the edge is obtuse in the input (the flow doubles at once) or acute (the flow
/// doubles when the cone has made it obtuse)
static void test_needle(double height, double cone_value, bool at_input)
{
  std::vector<P2> pts;
  std::vector<std::array<std::size_t, 3> > tris;
  strip(8, 6, pts, tris);
  // row 1, column 3 sits at (3.5, 0.8) above the bottom edge (3, 0)-(4, 0): lower it
  const std::size_t k = 1 * 9 + 3;
  pts[k][1] = height;
  const Itr itr = planar(pts, tris);
  const std::string tag = "needle (height " + std::to_string(height) + ")";
  RF_CHECK_MSG((2 * std::atan(0.5 / height) > PI / 2) == at_input, tag); // the angle opposite the edge
  std::vector<double> cone(itr.number_of_vertices(), 0.0);
  cone[k] = cone_value;
  const RF::Flow_target target = RF::make_free_boundary_target(itr, cone);
  RF::Flow_settings st;
  st.edge_flips = true;
  std::vector<double> u;
  RF::Flow_geometry g0;
  const RF::Flow_result off = RF::compute_ricci_flow(itr, target, u, st, RF::Flow_callbacks(), nullptr, &g0);
  std::cout << tag << ", double off: " << status_name(off.status) << " (" << off.message << "), " << off.iterations << " steps, " << off.flips << " flips\n";
  RF_CHECK_MSG(off.status == Status::TRIANGLE_INEQUALITY_VIOLATED, off.message);
  RF_CHECK(!g0.symmetric_double);
  st.symmetric_double = true;
  st.record_flips = true;
  u.clear();
  RF::Flow_geometry g;
  std::size_t events = 0;
  RF::Flow_callbacks cb;
  cb.on_flip = [&](const RF::Flip_event&) { ++events; };
  const RF::Flow_result on = RF::compute_ricci_flow(itr, target, u, st, cb, nullptr, &g);
  std::cout << tag << ", double on: " << status_name(on.status) << " (" << on.message << "), " << on.iterations << " steps, " << on.flips
            << " flips, error " << on.max_curvature_error << ", restoring " << g.restoring_flips << ", stuck " << g.stuck_edges << "\n";
  RF_CHECK_MSG(on.status == Status::OK && on.max_curvature_error <= 1e-10, on.message);
  RF_CHECK(g.symmetric_double && g.restoring_flips >= 1 && events == on.flips && g.flip_sequence.empty());
  // flips before the doubling are recorded on both copies, the others once
  RF_CHECK(g.double_flip_sequence.size() >= on.flips && g.double_flip_sequence.size() <= 2 * on.flips &&
           g.double_euclidean_flips <= g.double_flip_sequence.size());
  RF_CHECK(at_input == (g.double_euclidean_flips > 0)); // the kite's Euclidean flip, or Ptolemy flips only
  if(on.status != Status::OK) return;
  bool scale_kept = true; // free boundary: u = 0 there
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) if(itr.is_boundary_vertex(v)) scale_kept = scale_kept && u[v] == 0.0;
  RF_CHECK(scale_kept);
  const Cut_report c = check_cut(itr, target, g.triangulation, g.lengths, g.input_edge, tag);
  std::cout << tag << " cut: curvature error " << c.max_k_err << ", Gauss-Bonnet " << c.gauss_bonnet << ", boundary edges changed "
            << c.boundary_changed << ", max relative boundary length change " << c.boundary_rel << "\n";
  // the restored boundary edge is the geodesic between its end points in the final metric: shorter
  // than the broken path i -> k -> j it replaces, and no longer the input length
  RF_CHECK(c.boundary_changed >= 1 && c.boundary_rel > 1e-6);
  // replaying the recorded flips on the double reproduces the final connectivity (before the cut)
  RF::internal::Symmetric_double sd;
  RF_CHECK(RF::internal::make_symmetric_double(itr, sd) == Status::OK);
  bool replay = true;
  for(Index e : g.double_flip_sequence) replay = replay && sd.D.flip_edge(e);
  RF_CHECK(replay);
  std::vector<Index> sigma;
  RF_CHECK(RF::internal::find_halfedge_symmetry(sd.D, sd.mirror_vertex, sigma)); // the restored double is symmetric
  // the gradient flow on the double reaches the same solution
  RF::Flow_settings gs = st;
  gs.flow_method = RF::Flow_method::GRADIENT_FLOW;
  gs.accuracy = 1e-9;
  std::vector<double> ug;
  RF::Flow_geometry gg;
  const RF::Flow_result gr = RF::compute_ricci_flow(itr, target, ug, gs, RF::Flow_callbacks(), nullptr, &gg);
  RF_CHECK_MSG(gr.status == Status::OK && gg.symmetric_double, gr.message);
  double du = 0;
  for(std::size_t v = 0; v < u.size() && v < ug.size(); ++v) du = std::max(du, std::abs(u[v] - ug[v]));
  RF_CHECK_MSG(ug.size() == u.size() && du <= 1e-7, "gradient flow vs Newton on the double: " + std::to_string(du));
  // (the Riemann map on the double is tested in test_riemann_map: the oracles and the corpus; its
  // subdivision below, with the corpus disks)
}

// ---------------------------------------------------------------------------------------------
// (d) corpus

/// a corpus disk (`disk/<name>`) as an intrinsic triangulation; inside a present corpus a mesh
/// that cannot be read or does not pass the input checks is a failure
static bool load_corpus_disk(const std::string& name, Itr& itr)
{
  const std::string path = ricci_flow_test::corpus_path("disk/" + name);
  RF::Polygon_soup soup;
  std::string detail;
  const Status rs = RF::IO::read_polygon_soup(path, soup, &detail);
  RF_CHECK_MSG(rs == Status::OK, "read " + path + ": " + std::string(status_name(rs)) + ", " + detail);
  if(rs != Status::OK) return false;
  const RF::Input_report rep = RF::make_intrinsic_triangulation(soup, itr);
  RF_CHECK_MSG(bool(rep), path + ": " + rep.message);
  return bool(rep);
}

static void test_corpus()
{
  const char* names[] = { "bff_face.obj", "bff_face_loop1.off.gz", "bff_hemisphere.obj", "cgal_lion-head.off", "cgal_mannequin-devil.off",
                          "cgal_mushroom.off", "cgal_nefertiti.off", "igl_camelhead.off" };
  for(const char* name : names) {
    Itr itr;
    if(!load_corpus_disk(name, itr)) continue;
    const RF::Flow_target target = RF::make_free_boundary_target(itr);
    for(int on = 0; on < 2; ++on) {
      RF::Flow_settings st;
      st.edge_flips = true;
      st.symmetric_double = on != 0;
      const std::string tag = std::string(name) + (on ? " double" : " plain");
      const auto t0 = std::chrono::steady_clock::now();
      const RF::Parameterization_result r = RF::ricci_flow_parameterization(itr, target, st);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      RF_CHECK_MSG(r.status == Status::OK, tag + ": " + r.message);
      RF_CHECK_MSG(r.flow.max_curvature_error <= 1e-10, tag);
      RF_CHECK_MSG(r.layout.injective, tag + ": injective layout");
      std::printf("%-28s %-6s %-28s steps %3zu flips %6zu error %.1e time %.2f s", name, on ? "double" : "plain",
                  status_name(r.status), r.flow.iterations, r.flow.flips, r.flow.max_curvature_error, secs);
      if(r.status == Status::OK) {
        const Cut_report c = check_cut(itr, target, r.triangulation, r.lengths, r.input_edge, tag);
        std::printf(" | bnd changed %zu (max rel %.1e) input faces flipped %zu", c.boundary_changed, c.boundary_rel, r.input_faces_flipped);
        if(!on) RF_CHECK(c.boundary_changed == 0 && c.boundary_rel == 0);
      }
      std::printf("\n");
    }
    // the flow's own report on the double
    RF::Flow_settings st;
    st.edge_flips = true;
    st.symmetric_double = true;
    std::vector<double> u;
    RF::Flow_geometry g;
    const RF::Flow_result fr = RF::compute_ricci_flow(itr, target, u, st, RF::Flow_callbacks(), nullptr, &g);
    std::printf("%-28s double: doubled %d, restoring %zu, stuck %zu, resolutions %zu\n", name, int(g.symmetric_double), g.restoring_flips,
                g.stuck_edges, g.resolutions);
    RF_CHECK(fr.status == Status::OK);
  }
}

// ---------------------------------------------------------------------------------------------
// (e) the common subdivision of a flow on the double (compute_common_subdivision_of_double)

/// the corners of face f of `t` laid out from per-edge lengths (corner 0 at the origin, corner 1 on +x)
static std::array<P2, 3> face_chart(const Itr& t, const std::vector<double>& l, Index f)
{
  const double a = l[t.edge(3 * f)], b = l[t.edge(3 * f + 1)], c = l[t.edge(3 * f + 2)];
  const double x = (a * a + c * c - b * b) / (2 * a);
  return { { P2{ { 0, 0 } }, P2{ { a, 0 } }, P2{ { x, std::sqrt(std::max(0.0, c * c - x * x)) } } } };
}
/// twice the signed area of a polygon given by barycentric corners in the triangle q, relative to q[0]
static double polygon_area2(const std::array<P2, 3>& q, const std::vector<std::array<double, 3> >& b)
{
  const P2 u = { { q[1][0] - q[0][0], q[1][1] - q[0][1] } }, w = { { q[2][0] - q[0][0], q[2][1] - q[0][1] } };
  std::vector<P2> x(b.size());
  for(std::size_t c = 0; c < b.size(); ++c) x[c] = { { b[c][1] * u[0] + b[c][2] * w[0], b[c][1] * u[1] + b[c][2] * w[1] } };
  double s = 0;
  for(std::size_t c = 0; c < x.size(); ++c) s += x[c][0] * x[(c + 1) % x.size()][1] - x[(c + 1) % x.size()][0] * x[c][1];
  return s;
}

struct Subdivision_report
{
  double t0_area = 0, t_area = 0, uv_area = 0; // max relative tiling errors per face
  std::size_t triangles = 0, folded = 0, boundary_crossings = 0, vertex_uv_mismatch = 0, polygons = 0, vertices = 0;
  long chi = 0;
};

/// the checks of a subdivision of the input `itr` and the parameterization's triangulation: the
/// polygons tile every input face (input metric), every face of T (final metric) and every layout
/// triangle; input vertices at their layout positions (exactly); no fan triangle folds in the
/// layout (exact orientation); Euler characteristic; crossings of T edges with the boundary lie
/// on boundary edges of T
static Subdivision_report check_subdivision(const std::string& tag, const Itr& itr, const RF::Parameterization_result& pr,
                                            const RF::Common_subdivision& cs)
{
  Subdivision_report rep;
  const Itr& T = pr.triangulation;
  const std::size_t nf = itr.number_of_faces();
  RF_CHECK_MSG(cs.t.number_of_faces() == T.number_of_faces() && cs.t0_vertex_map.size() == itr.number_of_vertices(), tag);
  std::vector<double> a0(nf, 0.0), a1(T.number_of_faces(), 0.0), auv(T.number_of_faces(), 0.0);
  std::map<std::pair<Index, Index>, int> dir;
  const std::vector<std::vector<P2> > puv = RF::subdivision_polygon_uv(cs, pr.corner_uv);
  std::vector<P2> fan;
  for(std::size_t p = 0; p < cs.polygons.size(); ++p) {
    const RF::Common_subdivision::Polygon& P = cs.polygons[p];
    a0[P.t0_face] += polygon_area2(face_chart(itr, itr.lengths(), P.t0_face), P.t0_barycentric);
    a1[P.t_face] += polygon_area2(face_chart(T, pr.lengths, P.t_face), P.t_barycentric);
    const std::array<P2, 3> q = { { pr.corner_uv[3 * P.t_face], pr.corner_uv[3 * P.t_face + 1], pr.corner_uv[3 * P.t_face + 2] } };
    auv[P.t_face] += polygon_area2(q, P.t_barycentric);
    const std::size_t m = P.vertices.size();
    for(std::size_t c = 0; c < m; ++c) {
      ++dir[{ P.vertices[c], P.vertices[(c + 1) % m] }];
      const Index v = P.vertices[c];
      if(v < Index(itr.number_of_vertices())) { // an input vertex: at its corner's layout position, exactly
        bool found = false;
        for(int k = 0; k < 3; ++k)
          if(T.origin(Itr::halfedge(P.t_face, k)) == v) found = found || (puv[p][c] == pr.corner_uv[3 * P.t_face + k]);
        if(!found) ++rep.vertex_uv_mismatch;
      }
    }
    for(std::size_t c = 1; c + 1 < m; ++c) { fan.push_back(puv[p][0]); fan.push_back(puv[p][c]); fan.push_back(puv[p][c + 1]); }
  }
  for(Index f = 0; f < Index(nf); ++f) {
    const std::array<P2, 3> q = face_chart(itr, itr.lengths(), f);
    const double A = q[1][0] * q[2][1];
    rep.t0_area = std::max(rep.t0_area, std::fabs(a0[f] - A) / A);
  }
  for(Index f = 0; f < Index(T.number_of_faces()); ++f) {
    const std::array<P2, 3> q = face_chart(T, pr.lengths, f);
    const double A = q[1][0] * q[2][1];
    rep.t_area = std::max(rep.t_area, std::fabs(a1[f] - A) / A);
    const P2 &x = pr.corner_uv[3 * f], &y = pr.corner_uv[3 * f + 1], &z = pr.corner_uv[3 * f + 2];
    const double B = (y[0] - x[0]) * (z[1] - x[1]) - (y[1] - x[1]) * (z[0] - x[0]);
    rep.uv_area = std::max(rep.uv_area, std::fabs(auv[f] - B) / B);
  }
  rep.triangles = fan.size() / 3;
  rep.folded = RF::internal::count_non_positive_faces(fan, rep.triangles);
  std::size_t unmatched = 0, duplicate = 0;
  for(const auto& d : dir) { unmatched += !dir.count({ d.first.second, d.first.first }); duplicate += d.second > 1; }
  const long E = long(dir.size() + unmatched) / 2;
  rep.chi = long(cs.vertices.size()) - E + long(cs.polygons.size());
  bool on_boundary = true;
  for(const RF::Common_subdivision::Vertex& x : cs.vertices) {
    if(x.t0_vertex != Itr::null()) continue;
    const bool b0 = x.t0_edge != Itr::null() && itr.is_boundary_edge(x.t0_edge);
    const bool b1 = x.t_edge != Itr::null() && T.is_boundary_edge(x.t_edge);
    if(b0 && x.t_edge != Itr::null()) { ++rep.boundary_crossings; on_boundary = on_boundary && b1; }
    if(b1) { // exactly on the edge in its face
      const Index h = T.edge_halfedge(x.t_edge);
      on_boundary = on_boundary && b0 && Itr::face(h) == x.t_face && x.t_barycentric[(h + 2) % 3] == 0.0;
    }
  }
  rep.polygons = cs.polygons.size(); rep.vertices = cs.vertices.size();
  // the manual's figure (RFSubdivision): 6e-15, twice the largest measured error (2.9e-15, lion-head
  // and mannequin-devil) rounded up
  const double tiling = 6e-15;
  RF_CHECK_MSG(rep.t0_area <= tiling, tag + ": the polygons tile every input face (input metric), rel. error " + sci(rep.t0_area));
  RF_CHECK_MSG(rep.t_area <= tiling, tag + ": the polygons tile every face of T (final metric), rel. error " + sci(rep.t_area));
  RF_CHECK_MSG(rep.uv_area <= tiling, tag + ": the polygons tile every layout triangle, rel. error " + sci(rep.uv_area));
  RF_CHECK_MSG(rep.vertex_uv_mismatch == 0, tag + ": input vertices at their layout positions");
  RF_CHECK_MSG(rep.folded == 0, tag + ": no subdivision triangle folds in the layout (exact), " + std::to_string(rep.folded));
  RF_CHECK_MSG(rep.chi == itr.euler_characteristic() && duplicate == 0, tag + ": Euler characteristic " + std::to_string(rep.chi));
  RF_CHECK_MSG(on_boundary, tag + ": crossings with the boundary lie on boundary edges of T, exactly");
  RF_CHECK_MSG(cs.max_scale_factor_spread <= 1e-9, tag + ": the final metric is a vertex scaling of the replayed flips, spread " +
               std::to_string(cs.max_scale_factor_spread));
  return rep;
}

/// a flow that converged and a layout whose triangles are all positively oriented (exact test;
/// its boundary may overlap itself around a cone with excess angle)
static bool layout_done(const RF::Parameterization_result& pr)
{
  return pr.flow.status == Status::OK && (pr.status == Status::OK || pr.status == Status::LAYOUT_BOUNDARY_NOT_SIMPLE) &&
         pr.layout.flipped_faces == 0 && pr.corner_uv.size() == pr.triangulation.number_of_halfedges();
}

static RF::Status subdivision_of(const Itr& itr, const RF::Parameterization_result& pr, RF::Common_subdivision& cs, std::string& msg)
{
  return RF::compute_common_subdivision(itr, pr, cs, &msg);
}

/// the needle of (c), parameterized on the double, and its subdivision
/// (`skew`: the top rows are sheared so that the input is not Delaunay there, far from the needle:
/// the flow flips the input (Euclidean) before it doubles, and the double replays these flips)
static void test_subdivision_needle(double height, double cone_value, bool skew = false)
{
  std::vector<P2> pts;
  std::vector<std::array<std::size_t, 3> > tris;
  strip(8, 6, pts, tris);
  const std::size_t k = 1 * 9 + 3;
  pts[k][1] = height;
  if(skew)
    for(std::size_t v = 3 * 9; v < 5 * 9; ++v) if(v % 9 != 0 && v % 9 != 8) pts[v][0] += v % 2 ? 0.4 : -0.4; // interior rows 3, 4
  const Itr itr = planar(pts, tris);
  const std::string tag = "subdivision of the needle (height " + std::to_string(height) + (skew ? ", skewed" : "") + ")";
  std::vector<double> cone(itr.number_of_vertices(), 0.0);
  cone[k] = cone_value;
  RF::Flow_settings st;
  st.edge_flips = true;
  st.symmetric_double = true;
  st.record_flips = true;
  const RF::Parameterization_result pr = RF::ricci_flow_parameterization(itr, RF::make_free_boundary_target(itr, cone), st);
  // the cone's excess angle makes the two sides of its cut overlap in the plane (a layout whose
  // boundary is not simple): the layout is still there, with every triangle positively oriented
  RF_CHECK_MSG(layout_done(pr) && pr.symmetric_double && pr.restoring_flips >= 1, tag + ": " + pr.message);
  if(!layout_done(pr)) return;
  RF::Common_subdivision cs;
  std::string msg;
  const Status s = subdivision_of(itr, pr, cs, msg);
  RF_CHECK_MSG(s == Status::OK, tag + ": " + msg);
  if(s != Status::OK) return;
  const Subdivision_report r = check_subdivision(tag, itr, pr, cs);
  std::cout << tag << ": " << pr.double_euclidean_flips << " Euclidean + " << pr.double_flip_sequence.size() - pr.double_euclidean_flips - pr.restoring_flips
            << " Ptolemy + " << pr.restoring_flips << " restoring flips; " << r.polygons << " polygons, " << r.vertices << " vertices, "
            << r.boundary_crossings << " boundary crossings; tiling errors " << r.t0_area << " / " << r.t_area << " / " << r.uv_area
            << "; scale spread " << cs.max_scale_factor_spread << ", map error " << cs.max_projective_map_error << "\n";
  RF_CHECK_MSG(r.boundary_crossings >= 1, tag + ": an intrinsic edge crossed the boundary");
  // an acute apex (height 0.6): the flow flips the input to its Delaunay triangulation by
  // Euclidean flips before it doubles, and the double replays each on both copies: the Euclidean
  // prefix is flip_to_delaunay()'s Euclidean flips of the input (none on the strip as given, some
  // with the skew), each followed by its mirror image
  if(2 * std::atan(0.5 / height) < PI / 2) {
    Itr e = itr;
    std::vector<double> le = itr.lengths();
    const RF::Flip_result ef = RF::flip_to_delaunay(e, le, 0, RF::Flip_rule::EUCLIDEAN);
    RF::internal::Symmetric_double sd;
    RF_CHECK(RF::internal::make_symmetric_double(itr, sd) == Status::OK);
    bool pairs = ef.status == Status::OK && pr.double_euclidean_flips == 2 * ef.flips && (ef.flips > 0) == skew;
    for(std::size_t m = 0; pairs && m < ef.flips; ++m) {
      const Index a = pr.double_flip_sequence[2 * m], b = pr.double_flip_sequence[2 * m + 1];
      pairs = a != b && sd.sigma_edge[a] == b;
    }
    RF_CHECK_MSG(pairs, tag + ": the input's " + std::to_string(ef.flips) + " Euclidean flips, each on both copies: " +
                 std::to_string(pr.double_euclidean_flips) + " recorded");
  }
  // 3D: input vertices at their input points, every point on its input face
  std::vector<std::array<double, 3> > points(itr.number_of_vertices());
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) points[v] = { { pts[v][0], pts[v][1], 0.0 } };
  const std::vector<std::array<double, 3> > x = RF::subdivision_vertex_points(itr, cs, points);
  bool same = true;
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) same = same && x[v] == points[v];
  RF_CHECK_MSG(same, tag + ": input vertices at their 3D points");
  // refusals: sizes, maps that are not the cut's, flips of another surface
  RF::Common_subdivision bad;
  std::vector<double> short_lengths(pr.double_lengths.begin(), pr.double_lengths.end() - 1);
  RF_CHECK(RF::compute_common_subdivision_of_double(itr, pr.triangulation, pr.double_flip_sequence, pr.double_euclidean_flips, pr.restoring_flips,
                                                     short_lengths, pr.double_edge, pr.double_face, bad, &msg) == Status::INVALID_PARAMETER &&
           bad.polygons.empty());
  std::vector<Index> swapped = pr.double_face;
  std::swap(swapped[0], swapped[1]);
  RF_CHECK(RF::compute_common_subdivision_of_double(itr, pr.triangulation, pr.double_flip_sequence, pr.double_euclidean_flips, pr.restoring_flips,
                                                     pr.double_lengths, pr.double_edge, swapped, bad, &msg) == Status::INVALID_PARAMETER);
  RF_CHECK(RF::compute_common_subdivision_of_double(pr.triangulation, pr.triangulation, pr.double_flip_sequence, pr.double_euclidean_flips,
                                                     pr.restoring_flips, pr.double_lengths, pr.double_edge, pr.double_face, bad, &msg) ==
           Status::INVALID_PARAMETER); // not the flips of this surface
  // the same flow without its flip record: refused by the parameterization's overload, which names it
  st.record_flips = false;
  const RF::Parameterization_result unrecorded = RF::ricci_flow_parameterization(itr, RF::make_free_boundary_target(itr, cone), st);
  RF_CHECK_MSG(unrecorded.flow.flips > 0 && RF::compute_common_subdivision(itr, unrecorded, bad, &msg) == Status::INVALID_PARAMETER &&
               msg.find("record_flips") != std::string::npos && bad.polygons.empty(),
               tag + ": a flow that flipped without recording its flips has no subdivision: " + msg);
}

/// the double path on a flow that never crossed the boundary: its flips mirrored on both copies of
/// the double, no restoring flips; the subdivision is the one of compute_common_subdivision()
static void test_subdivision_same_without_boundary_flips(const Itr& itr, const RF::Flow_target& target, const std::string& tag)
{
  RF::Flow_settings st;
  st.edge_flips = true;
  st.record_flips = true;
  const RF::Parameterization_result pr = RF::ricci_flow_parameterization(itr, target, st);
  RF_CHECK_MSG(layout_done(pr) && !pr.symmetric_double, tag + ": " + pr.message);
  if(!layout_done(pr)) return;
  RF::Common_subdivision old_cs, new_cs;
  std::string msg;
  RF_CHECK_MSG(RF::compute_common_subdivision(itr, pr.flip_sequence, pr.lengths, old_cs, &msg, pr.euclidean_flips) == Status::OK, msg);
  RF::internal::Symmetric_double sd;
  RF_CHECK(RF::internal::make_symmetric_double(itr, sd) == Status::OK);
  std::vector<Index> seq;
  for(Index e : pr.flip_sequence) { seq.push_back(sd.copy0[e]); seq.push_back(sd.copy1[e]); }
  std::vector<double> dl(sd.D.number_of_edges(), 0.0);
  std::vector<Index> de(pr.triangulation.number_of_edges()), df(pr.triangulation.number_of_faces());
  for(Index e = 0; e < Index(de.size()); ++e) { dl[sd.copy0[e]] = dl[sd.copy1[e]] = pr.lengths[e]; de[e] = sd.copy0[e]; }
  for(Index f = 0; f < Index(df.size()); ++f) df[f] = f;
  const Status s = RF::compute_common_subdivision_of_double(itr, pr.triangulation, seq, 2 * pr.euclidean_flips, 0, dl, de, df, new_cs, &msg);
  RF_CHECK_MSG(s == Status::OK, tag + ": " + msg);
  if(s != Status::OK) return;
  check_subdivision(tag + " (double path)", itr, pr, new_cs);
  // the same polygons: sorted by (input face, face of T, centroid in the input chart), corner by corner
  struct Key { Index f0, f; double cx, cy; std::size_t p; };
  auto keys = [&](const RF::Common_subdivision& cs) {
    std::vector<Key> k;
    for(std::size_t p = 0; p < cs.polygons.size(); ++p) {
      const RF::Common_subdivision::Polygon& P = cs.polygons[p];
      const std::array<P2, 3> q = face_chart(itr, itr.lengths(), P.t0_face);
      double cx = 0, cy = 0;
      for(const auto& b : P.t0_barycentric) for(int j = 0; j < 3; ++j) { cx += b[j] * q[j][0]; cy += b[j] * q[j][1]; }
      k.push_back({ P.t0_face, P.t_face, cx / double(P.vertices.size()), cy / double(P.vertices.size()), p });
    }
    std::sort(k.begin(), k.end(), [](const Key& a, const Key& b) { return std::tie(a.f0, a.f, a.cx, a.cy) < std::tie(b.f0, b.f, b.cx, b.cy); });
    return k;
  };
  const std::vector<Key> ko = keys(old_cs), kn = keys(new_cs);
  bool same = ko.size() == kn.size() && old_cs.vertices.size() == new_cs.vertices.size();
  double dev = 0;
  for(std::size_t i = 0; same && i < ko.size(); ++i) {
    const RF::Common_subdivision::Polygon &A = old_cs.polygons[ko[i].p], &B = new_cs.polygons[kn[i].p];
    same = ko[i].f0 == kn[i].f0 && ko[i].f == kn[i].f && A.vertices.size() == B.vertices.size();
    const std::size_t m = A.vertices.size();
    double best = 1e300;
    for(std::size_t shift = 0; same && shift < m; ++shift) { // the same corners up to a cyclic shift
      double d = 0;
      for(std::size_t c = 0; c < m; ++c)
        for(int j = 0; j < 3; ++j)
          d = std::max(d, std::max(std::fabs(A.t0_barycentric[c][j] - B.t0_barycentric[(c + shift) % m][j]),
                                   std::fabs(A.t_barycentric[c][j] - B.t_barycentric[(c + shift) % m][j])));
      best = std::min(best, d);
    }
    dev = std::max(dev, best);
  }
  std::cout << tag << ": " << pr.euclidean_flips << " Euclidean + " << pr.flip_sequence.size() - pr.euclidean_flips << " Ptolemy flips, " << ko.size() << " / " << kn.size() << " polygons, " << old_cs.vertices.size() << " / " << new_cs.vertices.size()
            << " vertices (direct / through the double), max corner deviation " << dev << "\n";
  RF_CHECK_MSG(same && dev <= 1e-12, tag + ": the double path gives the same subdivision, deviation " + std::to_string(dev));
}

static void test_subdivision_same()
{
  // a jittered planar strip with a cone: Euclidean flips of the input, Ptolemy flips of the flow
  std::vector<P2> pts;
  std::vector<std::array<std::size_t, 3> > tris;
  strip(8, 7, pts, tris);
  for(std::size_t v = 0; v < pts.size(); ++v) {
    const bool interior = v >= 9 && v < pts.size() - 9 && v % 9 != 0 && v % 9 != 8;
    pts[v][0] += (interior ? 0.4 : 0.05) * std::sin(3.1 * double(v)); pts[v][1] += (interior ? 0.3 : 0.05) * std::cos(2.3 * double(v));
  }
  const Itr itr = planar(pts, tris);
  std::vector<double> cone(itr.number_of_vertices(), 0.0);
  cone[3 * 9 + 4] = -2.5;
  test_subdivision_same_without_boundary_flips(itr, RF::make_free_boundary_target(itr, cone), "jittered strip");
}

/// corpus disks parameterized on the double: the subdivision's checks
/// the subdivision of a Riemann map whose double kept stuck edges (its Delaunay metric put on the
/// symmetric triangulation by the Euclidean suffix): the suffix's diagnostics, and the refusal
/// of the same data without the suffix
static void check_stuck_subdivision(const std::string& name, const Itr& itr, const RF::Parameterization_result& rm,
                                    const RF::Common_subdivision& rs)
{
  std::size_t bends = 0, t_bends = 0;
  for(const auto& v : rs.vertices) {
    if(v.t0_vertex != Itr::null()) continue;
    if(v.t0_edge != Itr::null() && v.t_edge == Itr::null() && v.intermediate_edge == Itr::null()) ++bends;
    if(v.t0_edge == Itr::null() && v.t_edge != Itr::null() && v.intermediate_edge == Itr::null()) ++t_bends;
  }
  std::printf("%-26s Riemann map with %zu stuck edges: %zu suffix flips, %zu polygons, %zu vertices (%zu input edges bent on removed "
              "Delaunay edges, %zu edges of T crossing them); map deviation across sides %.1e\n",
              name.c_str(), rm.stuck_edges, rm.double_euclidean_suffix, rs.polygons.size(), rs.vertices.size(), bends, t_bends,
              rs.max_suffix_map_error);
  // the suffix is the undo of the plain Ptolemy flips just before it (Flow_geometry): each undo is
  // three flips of one edge (four flips of an edge restore the arrays), in reverse order. Derived
  // from the sequence: runs of three, each the edge of the plain flip it mirrors, and the
  // connectivity after the suffix is the connectivity before the plain flips (replayed here)
  const std::vector<Index>& seq = rm.double_flip_sequence;
  const std::size_t R = rm.restoring_flips, S = rm.double_euclidean_suffix, n = seq.size();
  bool undos = rs.euclidean_suffix == S && S > 0 && S % 3 == 0 && S + S / 3 + R <= n;
  const std::size_t begin = n - R - S; // the first suffix flip; the S / 3 plain flips end there
  for(std::size_t m = 0; undos && m < S / 3; ++m) {
    const Index e = seq[begin + 3 * m];
    undos = seq[begin + 3 * m + 1] == e && seq[begin + 3 * m + 2] == e && seq[begin - 1 - m] == e;
  }
  if(undos) {
    RF::internal::Symmetric_double before, after;
    RF_CHECK(RF::internal::make_symmetric_double(itr, before) == Status::OK && RF::internal::make_symmetric_double(itr, after) == Status::OK);
    for(std::size_t i = 0; undos && i < begin - S / 3; ++i) undos = before.D.flip_edge(seq[i]);
    for(std::size_t i = 0; undos && i < begin + S; ++i) undos = after.D.flip_edge(seq[i]);
    for(Index h = 0; undos && h < Index(before.D.number_of_halfedges()); ++h)
      undos = before.D.origin(h) == after.D.origin(h) && before.D.twin(h) == after.D.twin(h) && before.D.edge(h) == after.D.edge(h);
  }
  RF_CHECK_MSG(undos, name + ": the suffix undoes the " + std::to_string(S / 3) + " plain flips before it, three flips each, in reverse order");
  // the manual's figure (RFSubdivision): 7e-15, twice the measured 3.3e-15 (mannequin-devil) rounded up
  RF_CHECK_MSG(rs.max_suffix_map_error <= 7e-15, name + ": both sides of a cut give the same input point, " + sci(rs.max_suffix_map_error));
  RF_CHECK_MSG(bends + t_bends > 0, name + ": the suffix cut the polygons");
  // without the suffix, the same flips are not a vertex scaling: refused, with a message naming it
  RF::Common_subdivision bad;
  std::string msg;
  const Status s = RF::compute_common_subdivision_of_double(itr, rm.triangulation, rm.double_flip_sequence, rm.double_euclidean_flips,
                                                             rm.restoring_flips, rm.double_lengths, rm.double_edge, rm.double_face, bad, &msg);
  RF_CHECK_MSG(s == Status::INVALID_PARAMETER && bad.polygons.empty() && msg.find("double_euclidean_suffix") != std::string::npos,
               name + ": without its suffix the subdivision is refused: " + msg);
}

static void test_subdivision_corpus()
{
  // the Riemann map on the double keeps stuck edges at the end on nefertiti and mannequin-devil
  // (the manual's examples of the Euclidean suffix, RFSubdivision), none on lion-head
  const std::pair<const char*, bool> meshes[] = { { "cgal_nefertiti.off", true }, { "cgal_lion-head.off", false },
                                                  { "cgal_mannequin-devil.off", true } };
  for(const auto& mesh : meshes) {
    const char* name = mesh.first;
    Itr itr;
    if(!load_corpus_disk(name, itr)) continue;
    RF::Flow_settings st;
    st.edge_flips = true;
    st.symmetric_double = true;
    st.record_flips = true;
    const RF::Parameterization_result pr = RF::ricci_flow_parameterization(itr, RF::make_free_boundary_target(itr), st);
    RF_CHECK_MSG(pr.status == Status::OK, std::string(name) + ": " + pr.message);
    if(!pr) continue;
    RF::Common_subdivision cs;
    std::string msg;
    const auto c0 = std::chrono::steady_clock::now();
    const Status s = subdivision_of(itr, pr, cs, msg);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    RF_CHECK_MSG(s == Status::OK, std::string(name) + ": " + msg);
    if(s != Status::OK) continue;
    const std::string tag = std::string(name) + " subdivision on the double";
    const Subdivision_report r = check_subdivision(tag, itr, pr, cs);
    std::printf("%-26s doubled %d: %zu Euclidean + %zu Ptolemy + %zu restoring flips; %zu polygons, %zu triangles, %zu folded, %zu boundary "
                "crossings; tiling %.1e / %.1e / %.1e; spread %.1e, map error %.1e; %.2f s\n",
                name, int(pr.symmetric_double), pr.double_euclidean_flips,
                pr.double_flip_sequence.size() - pr.double_euclidean_flips - pr.restoring_flips, pr.restoring_flips, r.polygons, r.triangles,
                r.folded, r.boundary_crossings, r.t0_area, r.t_area, r.uv_area, cs.max_scale_factor_spread, cs.max_projective_map_error, secs);
    if(std::string(name) == "cgal_nefertiti.off") test_subdivision_same_without_boundary_flips(itr, RF::make_free_boundary_target(itr), name);
    // the Riemann map on the double: its subdivision when the symmetric triangulation is Delaunay
    // at the end, a clear refusal when stuck edges made the flow correct its metric
    const RF::Parameterization_result rm = RF::ricci_flow_parameterization(itr, RF::make_riemann_map_target(itr), st);
    RF_CHECK_MSG(rm.status == Status::OK && rm.symmetric_double, std::string(name) + ", Riemann map on the double: " + rm.message);
    if(!rm) continue;
    RF::Common_subdivision rs;
    const Status ss = subdivision_of(itr, rm, rs, msg);
    std::printf("%-26s Riemann map: %zu restoring flips, %zu stuck edges; subdivision %s\n", name, rm.restoring_flips, rm.stuck_edges,
                ss == Status::OK ? "OK" : msg.c_str());
    RF_CHECK_MSG(ss == Status::OK, std::string(name) + ", Riemann map subdivision: " + msg);
    if(ss == Status::OK) {
      const Subdivision_report rr = check_subdivision(std::string(name) + " Riemann map subdivision on the double", itr, rm, rs);
      std::printf("%-26s Riemann map subdivision: %zu polygons, %zu folded; tiling %.1e / %.1e / %.1e\n", name, rr.polygons, rr.folded,
                  rr.t0_area, rr.t_area, rr.uv_area);
    }
    RF_CHECK_MSG((rm.stuck_edges > 0) == mesh.second, std::string(name) + (mesh.second ? ": stuck edges at the end, " : ": no stuck edge, ") +
                 std::to_string(rm.stuck_edges));
    RF_CHECK_MSG(rm.stuck_edges == 0 ? rm.double_euclidean_suffix == 0 : rm.double_euclidean_suffix > 0,
                 std::string(name) + ": a Euclidean suffix exactly with stuck edges");
    if(rm.stuck_edges > 0) check_stuck_subdivision(name, itr, rm, rs);
  }
}

static void test_needles() { test_needle(0.02, -0.4, true); test_needle(0.6, -4.5, false); }
static void test_subdivision_needles()
{
  test_subdivision_needle(0.02, -0.4);
  test_subdivision_needle(0.6, -4.5);
  test_subdivision_needle(0.6, -4.5, true);
}

int main(int argc, char** argv)
{
  using ricci_flow_test::Needs;
  return ricci_flow_test::run_sections(argc, argv, {
    { "assign", test_assign, Needs::NOTHING },
    { "the double", test_double, Needs::NOTHING },
    { "needles", test_needles, Needs::NOTHING },
    { "subdivision of the needles", test_subdivision_needles, Needs::NOTHING },
    { "subdivision without boundary flips", test_subdivision_same, Needs::NOTHING },
    { "corpus disks", test_corpus, Needs::CORPUS },
    { "corpus subdivisions", test_subdivision_corpus, Needs::CORPUS },
  });
}
