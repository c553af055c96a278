// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// test_visualization: the quantities the pictures show and the writers that make the files.
// Mathematics: the curvature that flows along the edges between two states of a flow adds up to
// the curvature change of every vertex (conservation); the equipotential and gradient lines of a
// conformal map cross at right angles, better and better under refinement; the checkerboard of a
// conformal map keeps its squares, a skewed one does not. Files: PNG decodes through libpng and
// is not blank, SVG parses as XML (python3), PLY/OBJ/MTL have their declared contents, every .glb
// passes the Khronos glTF validator (node + npm gltf-validator; a visible skip where absent).
// `--part corpus`: the conservation on five corpus disks, from the input metric to the flat disk.

#include "ricci_flow_test.h"

#include <CGAL/Ricci_flow/Flow_target.h>
#include <CGAL/Ricci_flow/compute_ricci_flow.h>
#include <CGAL/Ricci_flow/conformal_deformation.h>
#include <CGAL/Ricci_flow/make_intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/ricci_flow_parameterization.h>

#include <CGAL/Ricci_flow/checkerboard.h>
#include <CGAL/Ricci_flow/ibfv.h>
#include <CGAL/Ricci_flow/potential_lines.h>
#include <CGAL/Ricci_flow/visual_quantities.h>

#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>
#include <CGAL/Ricci_flow/IO/write_glb.h>
#include <CGAL/Ricci_flow/IO/write_ply.h>
#include <CGAL/Ricci_flow/IO/write_png.h>
#include <CGAL/Ricci_flow/IO/write_poincare_disk_svg.h>
#include <CGAL/Ricci_flow/IO/write_svg.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace RF = CGAL::Ricci_flow;
typedef RF::Intrinsic_triangulation Itr;
typedef Itr::Index Index;
using ricci_flow_test::Section;
using ricci_flow_test::Needs;

const double pi = 3.14159265358979323846;

// ------------------------------------------------------------------------------------------------
// meshes made here

/// a disk of `n` rings around a centre (ring i has 6 i vertices, radius i / n), lifted onto
/// z = height(x, y)
template <class Height>
RF::Polygon_soup ring_disk(int n, Height height)
{
  RF::Polygon_soup s;
  std::vector<std::vector<std::size_t> > ring(std::size_t(n) + 1);
  s.points.push_back({{0.0, 0.0, height(0.0, 0.0)}});
  ring[0].push_back(0);
  for(int i = 1; i <= n; ++i)
    for(int k = 0; k < 6 * i; ++k) {
      const double r = double(i) / n, a = 2 * pi * k / (6 * i);
      const double x = r * std::cos(a), y = r * std::sin(a);
      ring[std::size_t(i)].push_back(s.points.size());
      s.points.push_back({{x, y, height(x, y)}});
    }
  for(int i = 0; i < n; ++i) {
    const std::vector<std::size_t>& A = ring[std::size_t(i)];
    const std::vector<std::size_t>& B = ring[std::size_t(i) + 1];
    const std::size_t a = A.size(), b = B.size();
    if(a == 1) {
      for(std::size_t ib = 0; ib < b; ++ib) s.polygons.push_back({A[0], B[ib], B[(ib + 1) % b]});
      continue;
    }
    std::size_t ia = 0, ib = 0;
    while(ia < a || ib < b) {
      // advance along the ring whose next vertex comes first in angle (the inner ring's on ties)
      const double ta = double(ia + 1) / double(a), tb = double(ib + 1) / double(b);
      if(ib < b && (ia >= a || tb < ta)) {
        s.polygons.push_back({A[ia % a], B[ib % b], B[(ib + 1) % b]});
        ++ib;
      } else {
        s.polygons.push_back({A[ia % a], B[ib % b], A[(ia + 1) % a]});
        ++ia;
      }
    }
  }
  return s;
}

double saddle(double x, double y) { return 0.4 * (x * x - y * y); }
double bump(double x, double y) { return 0.6 * std::exp(-2 * (x * x + y * y)); }

struct Disk
{
  RF::Polygon_soup soup;
  Itr itr;
  std::vector<std::array<double, 3> > positions; // per intrinsic vertex
};

bool make_disk(const RF::Polygon_soup& soup, Disk& d)
{
  d.soup = soup;
  RF::Input_report r = RF::make_intrinsic_triangulation(soup, d.itr);
  if(!r) { std::fprintf(stderr, "input refused: %s\n", r.message.c_str()); return false; }
  d.positions.resize(d.itr.number_of_vertices());
  for(Index v = 0; v < Index(d.itr.number_of_vertices()); ++v) d.positions[v] = soup.points[d.itr.input_vertex(v)];
  return true;
}

// ------------------------------------------------------------------------------------------------
// files

std::string temp_dir()
{
  static std::string dir;
  if(dir.empty()) {
    char tmpl[] = "/tmp/test_visualization_XXXXXX";
    const char* d = mkdtemp(tmpl);
    dir = d ? d : "/tmp";
  }
  return dir;
}

std::string read_file(const std::string& path)
{
  std::ifstream in(path.c_str(), std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// runs a shell command; its exit code (-1 if it could not run)
int run(const std::string& command)
{
  const int s = std::system(command.c_str());
  if(s == -1 || !WIFEXITED(s)) return -1;
  return WEXITSTATUS(s);
}

bool have_python() { return run("python3 -c 'import xml.etree.ElementTree' >/dev/null 2>&1") == 0; }

/// every .glb written by the sections, validated at the end in one run of the validator
std::vector<std::string>& glb_files() { static std::vector<std::string> f; return f; }

/// true if the image has at least two clearly different colours over a tenth of its pixels
bool not_blank(const RF::Image& im)
{
  if(im.empty()) return false;
  const std::size_t n = im.width * im.height;
  double mean = 0, var = 0;
  for(std::size_t i = 0; i < n; ++i) mean += double(im.pixels[3 * i] + im.pixels[3 * i + 1] + im.pixels[3 * i + 2]) / 3.0 / double(n);
  for(std::size_t i = 0; i < n; ++i) {
    const double g = double(im.pixels[3 * i] + im.pixels[3 * i + 1] + im.pixels[3 * i + 2]) / 3.0 - mean;
    var += g * g / double(n);
  }
  return std::sqrt(var) > 10;
}

// ------------------------------------------------------------------------------------------------
// sections

void colour_map()
{
  const RF::Rgb8 grey = RF::diverging_color(0, 1), red = RF::diverging_color(1, 1), blue = RF::diverging_color(-2, 1);
  RF_CHECK(grey[0] == grey[1] && grey[1] == grey[2]);
  RF_CHECK(red[0] > 150 && red[1] < 60 && red[2] < 60);
  RF_CHECK(blue[2] > 150 && blue[0] < 60);
  RF_CHECK(RF::diverging_color(std::nan(""), 1) == grey);
  // monotone towards red and towards blue
  int prev_r = -1, prev_b = -1;
  bool mono = true;
  for(int i = 0; i <= 10; ++i) {
    const RF::Rgb8 r = RF::diverging_color(i / 10.0, 1), b = RF::diverging_color(-i / 10.0, 1);
    mono = mono && int(r[0]) >= prev_r && int(b[2]) >= prev_b;
    prev_r = r[0]; prev_b = b[2];
  }
  RF_CHECK(mono);
  const std::vector<RF::Rgb8> c = RF::diverging_colors({-3, 0, 1.5});
  RF_CHECK(c[0] == RF::diverging_color(-1, 1) && c[1] == grey && c[2] == RF::diverging_color(0.5, 1));
}

/// between consecutive states of a gradient flow (and from the start to Newton's solution) the
/// edge flows' net inflow at every vertex is its curvature change
void conservation()
{
  Disk d;
  RF_CHECK(make_disk(ring_disk(10, bump), d));
  const Itr& itr = d.itr;
  const std::vector<double> l0 = itr.lengths();
  const std::vector<double> k0 = RF::vertex_curvatures(itr, l0);
  RF_CHECK(k0.size() == itr.number_of_vertices());
  // the Euler characteristic in the curvature (Gauss-Bonnet, a check of vertex_curvatures)
  double total = 0;
  for(double k : k0) total += k;
  RF_CHECK_NEAR(total, 2 * pi, 1e-12);
  // the conductances: cot weights; for the flat regular hexagon ring they are 1/sqrt(3)
  {
    Disk flat;
    RF_CHECK(make_disk(ring_disk(1, [](double, double) { return 0.0; }), flat));
    const std::vector<double> w = RF::edge_conductances(flat.itr, flat.itr.lengths());
    double spoke = 0; int spokes = 0;
    for(Index e = 0; e < Index(w.size()); ++e)
      if(!flat.itr.is_boundary_edge(e)) { spoke = (std::max)(spoke, std::abs(w[e] - 1 / std::sqrt(3.0))); ++spokes; }
    RF_CHECK(spokes == 6);
    RF_CHECK_LE(spoke, 1e-15);
  }
  // record u along the gradient flow (no flips: the path stays on the input triangulation)
  RF::Flow_settings settings;
  settings.flow_method = RF::Flow_method::GRADIENT_FLOW;
  settings.edge_flips = false;
  settings.time_step = 0.1;
  settings.number_of_iterations = 40;
  settings.accuracy = 1e-6;
  std::vector<std::vector<double> > states;
  RF::Flow_callbacks cb;
  cb.on_start = [&](const RF::Flow_state& s) { states.push_back(*s.u); };
  cb.on_iteration = [&](const RF::Flow_state& s) { states.push_back(*s.u); return true; };
  std::vector<double> u;
  RF::compute_ricci_flow(itr, RF::make_curvature_target(itr, RF::flat_disk_curvature(itr)), u, settings, cb);
  RF_CHECK(states.size() >= 10);
  auto curvature_at = [&](const std::vector<double>& uu) {
    std::vector<double> l(l0.size());
    for(Index e = 0; e < Index(l.size()); ++e) {
      const Index h = itr.edge_halfedge(e);
      l[e] = std::exp(0.5 * (uu[itr.origin(h)] + uu[itr.target(h)])) * l0[e];
    }
    return RF::vertex_curvatures(itr, l);
  };
  double worst = 0, worst_total = 0, largest_change = 0;
  for(std::size_t s = 0; s + 1 < states.size(); ++s) {
    std::vector<double> flow;
    RF_CHECK(RF::curvature_flow_between(itr, l0, states[s], states[s + 1], flow) == RF::Status::OK);
    const std::vector<double> in = RF::edge_flow_inflow(itr, flow);
    const std::vector<double> ka = curvature_at(states[s]), kb = curvature_at(states[s + 1]);
    double sum = 0;
    for(std::size_t v = 0; v < in.size(); ++v) {
      worst = (std::max)(worst, std::abs(in[v] - (kb[v] - ka[v])));
      largest_change = (std::max)(largest_change, std::abs(kb[v] - ka[v]));
      sum += in[v];
    }
    worst_total = (std::max)(worst_total, std::abs(sum));
  }
  std::printf("   conservation over %zu gradient-flow steps: max |inflow - dk| = %.2e (largest dk %.2e), max |sum of inflows| = %.2e\n",
              states.size() - 1, worst, largest_change, worst_total);
  RF_CHECK(largest_change > 1e-3);
  RF_CHECK_LE(worst, 1e-12);
  RF_CHECK_LE(worst_total, 1e-12);
  // one big step: from the input metric to the flat disk (Newton's solution) in one path
  {
    RF::Flow_settings newton;
    newton.edge_flips = false;
    std::vector<double> un;
    const RF::Flow_result r = RF::compute_ricci_flow(itr, RF::make_curvature_target(itr, RF::flat_disk_curvature(itr)), un, newton);
    RF_CHECK(r.status == RF::Status::OK);
    const std::vector<double> zero(un.size(), 0.0);
    std::vector<double> flow;
    RF_CHECK(RF::curvature_flow_between(itr, l0, zero, un, flow, 16) == RF::Status::OK);
    const std::vector<double> in = RF::edge_flow_inflow(itr, flow);
    const std::vector<double> kb = curvature_at(un);
    double err = 0;
    for(std::size_t v = 0; v < in.size(); ++v) err = (std::max)(err, std::abs(in[v] - (kb[v] - k0[v])));
    std::printf("   conservation from the input to the flat disk in one path: max |inflow - dk| = %.2e\n", err);
    RF_CHECK_LE(err, 1e-12);
    // the instantaneous flow of the paper, w_ij (dk_j - dk_i) with dk = k_target - k: it leaves
    // the vertices whose curvature is above target (the first step of the gradient flow)
    std::vector<double> dk(k0.size());
    const std::vector<double> kt = RF::flat_disk_curvature(itr);
    for(std::size_t v = 0; v < dk.size(); ++v) dk[v] = kt[v] - k0[v];
    const std::vector<double> q = RF::curvature_edge_flow(itr, RF::edge_conductances(itr, l0), dk);
    const std::vector<double> in0 = RF::edge_flow_inflow(itr, q);
    // net inflow = -(L dk) = the curvature's rate of change; its sum is 0
    double s = 0; for(double x : in0) s += x;
    RF_CHECK_LE(std::abs(s), 1e-12);
  }
  // gradients: of a linear function on a layout, exact
  {
    std::vector<std::array<double, 2> > corner(itr.number_of_halfedges());
    std::vector<double> f(itr.number_of_vertices());
    for(Index v = 0; v < Index(f.size()); ++v) f[v] = 2 * d.positions[v][0] - 3 * d.positions[v][1];
    for(Index h = 0; h < Index(corner.size()); ++h) corner[h] = {{d.positions[itr.origin(h)][0], d.positions[itr.origin(h)][1]}};
    const std::vector<std::array<double, 2> > g = RF::face_gradients<2>(itr, corner, f);
    double e = 0;
    for(const auto& x : g) e = (std::max)(e, std::abs(x[0] - 2) + std::abs(x[1] + 3));
    RF_CHECK_LE(e, 1e-12);
  }
}

/// (corpus) the conservation on the corpus disks that flatten without flips (devil and camelhead
/// need flips, test_flow): the curvature that flows along the edges from the input metric to the
/// flat disk (Newton's solution, one path of 16 steps) adds up to every vertex's curvature change,
/// and the inflows sum to 0
void conservation_corpus()
{
  for(const char* name : {"disk/bff_face.obj", "disk/bff_hemisphere.obj", "disk/cgal_lion-head.off", "disk/cgal_mushroom.off",
                          "disk/cgal_nefertiti.off"}) {
    const std::string path = ricci_flow_test::corpus_path(name);
    RF::Polygon_soup soup;
    std::string detail;
    const RF::Status read = RF::IO::read_polygon_soup(path, soup, &detail);
    RF_CHECK_MSG(read == RF::Status::OK, path + ": " + detail);
    Disk d;
    if(read != RF::Status::OK || !make_disk(soup, d)) { RF_CHECK_MSG(false, path + ": not a disk"); continue; }
    const Itr& itr = d.itr;
    const std::vector<double> l0 = itr.lengths();
    const std::vector<double> k0 = RF::vertex_curvatures(itr, l0);
    RF::Flow_settings newton;
    newton.edge_flips = false;
    std::vector<double> un;
    const RF::Flow_result r = RF::compute_ricci_flow(itr, RF::make_curvature_target(itr, RF::flat_disk_curvature(itr)), un, newton);
    RF_CHECK_MSG(r.status == RF::Status::OK, std::string(name) + ": " + r.message);
    if(r.status != RF::Status::OK) continue;
    const std::vector<double> zero(un.size(), 0.0);
    std::vector<double> flow;
    RF_CHECK(RF::curvature_flow_between(itr, l0, zero, un, flow, 16) == RF::Status::OK);
    const std::vector<double> in = RF::edge_flow_inflow(itr, flow);
    std::vector<double> l(l0.size());
    for(Index e = 0; e < Index(l.size()); ++e) {
      const Index h = itr.edge_halfedge(e);
      l[e] = std::exp(0.5 * (un[itr.origin(h)] + un[itr.target(h)])) * l0[e];
    }
    const std::vector<double> kb = RF::vertex_curvatures(itr, l);
    double err = 0, sum = 0, largest = 0;
    for(std::size_t v = 0; v < in.size(); ++v) {
      err = (std::max)(err, std::abs(in[v] - (kb[v] - k0[v])));
      largest = (std::max)(largest, std::abs(kb[v] - k0[v]));
      sum += in[v];
    }
    std::printf("   %s (%zu faces): max |inflow - dk| = %.2e (largest dk %.2e), |sum of inflows| = %.2e\n", name, itr.number_of_faces(), err,
                largest, std::abs(sum));
    RF_CHECK(largest > 1e-3);
    RF_CHECK_LE(err, 1e-12);
    RF_CHECK_LE(std::abs(sum), 1e-10); // (a sum over up to 10^5 vertices)
  }
}

/// the mean |crossing angle - 90 degrees| of the level lines of `f` and `g` (3D, on the surface):
/// every pair of segments of the two families that cross inside one face
double mean_crossing_error(const Itr& itr, const std::vector<std::array<double, 3> >& corner_points, const std::vector<double>& f,
                           const std::vector<double>& g, std::size_t levels, std::size_t& crossings)
{
  const auto A = RF::level_lines<3>(itr, corner_points, f, RF::evenly_spaced_levels(f, levels));
  const auto B = RF::level_lines<3>(itr, corner_points, g, RF::evenly_spaced_levels(g, levels));
  // segments per face
  std::vector<std::vector<std::array<std::array<double, 3>, 2> > > segA(itr.number_of_faces()), segB(itr.number_of_faces());
  for(const auto& l : A) for(std::size_t i = 0; i < l.faces.size(); ++i) segA[l.faces[i]].push_back({{l.points[i], l.points[i + 1]}});
  for(const auto& l : B) for(std::size_t i = 0; i < l.faces.size(); ++i) segB[l.faces[i]].push_back({{l.points[i], l.points[i + 1]}});
  double sum = 0;
  crossings = 0;
  for(std::size_t fc = 0; fc < segA.size(); ++fc)
    for(const auto& a : segA[fc])
      for(const auto& b : segB[fc]) {
        // do they cross? (coplanar segments: solve a + s (a1 - a0) = b + t (b1 - b0) in the least-squares sense)
        double da[3], db[3], r[3];
        for(int k = 0; k < 3; ++k) { da[k] = a[1][k] - a[0][k]; db[k] = b[1][k] - b[0][k]; r[k] = b[0][k] - a[0][k]; }
        const double aa = da[0] * da[0] + da[1] * da[1] + da[2] * da[2], bb = db[0] * db[0] + db[1] * db[1] + db[2] * db[2];
        const double ab = da[0] * db[0] + da[1] * db[1] + da[2] * db[2];
        const double ra = r[0] * da[0] + r[1] * da[1] + r[2] * da[2], rb = r[0] * db[0] + r[1] * db[1] + r[2] * db[2];
        const double det = aa * bb - ab * ab;
        if(!(det > 0)) continue;
        const double s = (ra * bb - rb * ab) / det, t = (ra * ab - rb * aa) / det;
        if(s < 0 || s > 1 || t < 0 || t > 1) continue;
        const double angle = std::acos((std::min)(1.0, std::abs(ab) / std::sqrt(aa * bb))) * 180 / pi;
        sum += 90 - angle;
        ++crossings;
      }
  return crossings ? sum / double(crossings) : 90;
}

/// the Riemann map of a disk of `n` rings on the saddle: the conformal coordinate per vertex
bool riemann_map(int n, Disk& d, std::vector<double>& x, std::vector<double>& y, RF::Parameterization_result& pr)
{
  if(!make_disk(ring_disk(n, saddle), d)) return false;
  pr = RF::ricci_flow_parameterization(d.itr, RF::make_riemann_map_target(d.itr));
  if(!pr || !pr.layout.per_vertex) return false;
  x.assign(d.itr.number_of_vertices(), 0.0);
  y.assign(d.itr.number_of_vertices(), 0.0);
  for(Index c = 0; c < Index(d.itr.number_of_halfedges()); ++c) {
    x[d.itr.origin(c)] = pr.input_corner_uv[c][0];
    y[d.itr.origin(c)] = pr.input_corner_uv[c][1];
  }
  return true;
}

void right_angles()
{
  std::printf("   %6s %8s | %-30s | %-30s | %-30s\n", "rings", "vertices", "Re z, Im z (the map)", "Re z and its conjugate",
              "Dirichlet potential, conjugate");
  std::vector<double> err_map, err_conj, err_dir;
  for(int n : {6, 12, 24}) {
    Disk d;
    std::vector<double> x, y;
    RF::Parameterization_result pr;
    RF_CHECK(riemann_map(n, d, x, y, pr));
    if(x.empty()) return;
    const Itr& itr = d.itr;
    const std::vector<std::array<double, 3> > corners = RF::corner_points_of<3>(itr, d.positions);
    std::size_t c1 = 0, c2 = 0, c3 = 0;
    const double e1 = mean_crossing_error(itr, corners, x, y, 12, c1);
    std::vector<double> psi;
    RF_CHECK(RF::harmonic_conjugate(itr, itr.lengths(), x, psi) == RF::Status::OK);
    // the conjugate of Re z is Im z up to a constant and the discretisation
    double shift = y[0] - psi[0], dev = 0;
    for(std::size_t v = 0; v < psi.size(); ++v) dev = (std::max)(dev, std::abs(psi[v] + shift - y[v]));
    const double e2 = mean_crossing_error(itr, corners, x, psi, 12, c2);
    // a potential between two boundary arcs (|angle| < 45 degrees and |angle - 180| < 45 degrees)
    std::vector<Index> zero, one;
    for(Index v = 0; v < Index(itr.number_of_vertices()); ++v)
      if(itr.is_boundary_vertex(v)) {
        const double a = std::atan2(d.positions[v][1], d.positions[v][0]) * 180 / pi;
        if(std::abs(a) < 45) zero.push_back(v);
        else if(std::abs(a) > 135) one.push_back(v);
      }
    std::vector<double> phi, conj;
    RF_CHECK(RF::dirichlet_potential(itr, itr.lengths(), zero, one, phi) == RF::Status::OK);
    RF_CHECK(RF::harmonic_conjugate(itr, itr.lengths(), phi, conj) == RF::Status::OK);
    bool in_range = true;
    for(double p : phi) in_range = in_range && p >= -1e-12 && p <= 1 + 1e-12; // the maximum principle (Delaunay mesh)
    RF_CHECK(in_range);
    const double e3 = mean_crossing_error(itr, corners, phi, conj, 12, c3);
    std::printf("   %6d %8zu | %7.3f deg at %5zu crossings | %7.3f deg at %5zu (|dIm| %.1e) | %7.3f deg at %5zu crossings\n", n,
                itr.number_of_vertices(), e1, c1, e2, c2, dev, e3, c3);
    RF_CHECK(c1 > 100 && c2 > 100 && c3 > 100);
    err_map.push_back(e1); err_conj.push_back(e2); err_dir.push_back(e3);
  }
  if(err_map.size() != 3) return;
  // small, and shrinking under refinement (about linearly in the edge length)
  // (the Dirichlet potential's gradient is singular where the electrodes end, which slows its
  // convergence; the conformal coordinate's is not)
  for(const std::vector<double>* e : {&err_map, &err_conj, &err_dir}) {
    RF_CHECK((*e)[1] < (*e)[0] && (*e)[2] < (*e)[1]);
    RF_CHECK_LE((*e)[2], e == &err_dir ? 3.0 : 0.6);
    RF_CHECK_LE((*e)[2], 0.5 * (*e)[0]);
  }
  // the lines are polylines through crossed edges: each segment's ends lie on its face's edges
  Disk d;
  std::vector<double> x, y;
  RF::Parameterization_result pr;
  RF_CHECK(riemann_map(6, d, x, y, pr));
  const auto lines = RF::level_lines<2>(d.itr, pr.input_corner_uv, x, {0.0});
  RF_CHECK(lines.size() == 1);
  if(lines.size() == 1) {
    bool on_level = true;
    for(const auto& p : lines[0].points) on_level = on_level && std::abs(p[0]) < 1e-12;
    RF_CHECK(on_level);
    RF_CHECK(!lines[0].closed);
    RF_CHECK(lines[0].points.size() == lines[0].faces.size() + 1);
  }
  // a closed level line: a circle of the bump's height
  Disk b;
  RF_CHECK(make_disk(ring_disk(8, bump), b));
  std::vector<double> z(b.itr.number_of_vertices());
  for(Index v = 0; v < Index(z.size()); ++v) z[v] = b.positions[v][2];
  const auto loops = RF::level_lines<3>(b.itr, RF::corner_points_of<3>(b.itr, b.positions), z, {0.4});
  RF_CHECK(loops.size() == 1 && loops[0].closed);
}

void squares()
{
  std::printf("   %6s | %-38s | %-38s\n", "rings", "conformal: median, mean aspect, angle", "skewed (shear 0.5)");
  double last_conformal = 10;
  for(int n : {6, 12, 24}) {
    Disk d;
    std::vector<double> x, y;
    RF::Parameterization_result pr;
    RF_CHECK(riemann_map(n, d, x, y, pr));
    if(x.empty()) return;
    const auto uv = RF::checkerboard_uv(pr.input_corner_uv);
    const auto skew = RF::checkerboard_uv(pr.input_corner_uv, 0.5);
    bool unit = true;
    for(const auto& t : uv) unit = unit && t[0] >= -1e-12 && t[0] <= 1 + 1e-12 && t[1] >= -1e-12 && t[1] <= 1 + 1e-12;
    RF_CHECK(unit);
    const RF::Texture_distortion c = RF::texture_distortion(d.itr, d.positions, uv);
    const RF::Texture_distortion s = RF::texture_distortion(d.itr, d.positions, skew);
    std::printf("   %6d | %8.4f %8.4f %8.3f deg          | %8.4f %8.4f %8.3f deg\n", n, c.median_aspect_ratio, c.mean_aspect_ratio,
                c.mean_angle_error, s.median_aspect_ratio, s.mean_aspect_ratio, s.mean_angle_error);
    RF_CHECK(c.degenerate_faces == 0);
    RF_CHECK(c.mean_aspect_ratio < last_conformal);
    last_conformal = c.mean_aspect_ratio;
    // the shear's own ratio on a flat surface: ((sqrt(s^2 + 4) + s) / 2)^2 = 1.64 for s = 0.5
    RF_CHECK(s.median_aspect_ratio > 1.45);
    RF_CHECK(s.mean_angle_error > 10);
    if(n == 24) {
      RF_CHECK_LE(c.median_aspect_ratio, 1.06);
      RF_CHECK_LE(c.mean_angle_error, 2.0);
    }
  }
  // the flat plane: a shear's exact ratio
  Disk flat;
  RF_CHECK(make_disk(ring_disk(3, [](double, double) { return 0.0; }), flat));
  std::vector<std::array<double, 2> > plane(flat.itr.number_of_halfedges());
  for(Index h = 0; h < Index(plane.size()); ++h) plane[h] = {{flat.positions[flat.itr.origin(h)][0], flat.positions[flat.itr.origin(h)][1]}};
  const RF::Texture_distortion s = RF::texture_distortion(flat.itr, flat.positions, RF::checkerboard_uv(plane, 0.5));
  const double expected = std::pow((std::sqrt(0.25 + 4) + 0.5) / 2, 2);
  RF_CHECK_NEAR(s.median_aspect_ratio, expected, 1e-9);
  RF_CHECK_NEAR(s.max_aspect_ratio, expected, 1e-9);
  const RF::Texture_distortion c = RF::texture_distortion(flat.itr, flat.positions, RF::checkerboard_uv(plane));
  RF_CHECK_NEAR(c.max_aspect_ratio, 1, 1e-9);
  // the image: 16 x 16 squares alternating
  const RF::Image im = RF::checkerboard_image(256, 8);
  RF_CHECK(im.width == 256 && im.height == 256);
  RF_CHECK(im.at(16, 240) != im.at(48, 240)); // neighbours in a row
  RF_CHECK(im.at(16, 240) == im.at(48, 208)); // diagonal
  RF_CHECK(not_blank(im));
}

void ibfv()
{
  Disk d;
  std::vector<double> x, y;
  RF::Parameterization_result pr;
  RF_CHECK(riemann_map(8, d, x, y, pr));
  if(x.empty()) return;
  const auto uv = RF::checkerboard_uv(pr.input_corner_uv, 0, 0.96);
  // a rotation field in the texture and a potential's gradient
  std::vector<double> f(d.itr.number_of_vertices());
  for(Index v = 0; v < Index(f.size()); ++v) f[v] = x[v] * x[v] - y[v];
  const auto g = RF::face_gradients<2>(d.itr, uv, f);
  RF::Ibfv_settings s;
  s.resolution = 256;
  s.noise_resolution = 32;
  s.iterations = 60;
  const RF::Image a = RF::ibfv_texture(d.itr, uv, g, &f, s);
  const RF::Image b = RF::ibfv_texture(d.itr, uv, g, &f, s);
  RF_CHECK(a.width == 256 && a.height == 256);
  RF_CHECK(a.pixels == b.pixels); // deterministic
  RF_CHECK(not_blank(a));
  // outside the layout: the background
  RF_CHECK(a.at(0, 0) == s.background);
  // along the field the texture is smoother than across it (streaks)
  const RF::Texture_raster r = RF::rasterize_texture(d.itr, uv, 256, 256);
  double along = 0, across = 0;
  std::size_t n = 0;
  for(std::size_t py = 20; py + 20 < 256; py += 3)
    for(std::size_t px = 20; px + 20 < 256; px += 3) {
      const Index fc = r.face[py * 256 + px];
      if(fc == Itr::null()) continue;
      const double vx = g[fc][0], vy = -g[fc][1], len = std::hypot(vx, vy);
      if(!(len > 0)) continue;
      const double ax = vx / len, ay = vy / len;
      auto grey = [&](double X, double Y) {
        const RF::Rgb8 c = a.at(std::size_t(std::lround(X)), std::size_t(std::lround(Y)));
        return double(c[0] + c[1] + c[2]) / 3;
      };
      const double c0 = grey(double(px), double(py));
      along += std::abs(grey(px + 3 * ax, py + 3 * ay) - c0);
      across += std::abs(grey(px - 3 * ay, py + 3 * ax) - c0);
      ++n;
    }
  std::printf("   IBFV: mean grey difference 3 px along the field %.1f, across %.1f (%zu samples)\n", along / double(n), across / double(n), n);
  RF_CHECK(n > 500);
  RF_CHECK(along < 0.8 * across);
  const RF::Image pic = RF::layout_picture(d.itr, uv, a, true);
  RF_CHECK(not_blank(pic));
}

void png_files()
{
  const RF::Image im = RF::checkerboard_image(64, 4);
  const std::string path = temp_dir() + "/checker.png";
  RF_CHECK(RF::IO::write_png(path, im) == RF::Status::OK);
  RF::Image back;
  RF_CHECK(RF::IO::read_png(path, back) == RF::Status::OK);
  RF_CHECK(back.width == 64 && back.height == 64 && back.pixels == im.pixels);
  RF_CHECK(not_blank(back));
  // the signature and the IHDR of a real PNG
  const std::string bytes = read_file(path);
  RF_CHECK(bytes.size() > 33 && bytes.compare(1, 3, "PNG") == 0 && bytes.compare(12, 4, "IHDR") == 0);
  // truncated and not PNG at all: refused
  std::vector<unsigned char> cut(bytes.begin(), bytes.begin() + std::ptrdiff_t(bytes.size() / 2));
  RF::Image bad;
  RF_CHECK(!RF::IO::decode_png(cut, bad) && bad.empty());
  RF_CHECK(!RF::IO::decode_png(std::vector<unsigned char>(100, 7), bad));
  RF_CHECK(RF::IO::read_png(temp_dir() + "/absent.png", bad) == RF::Status::FILE_NOT_READABLE);
  RF_CHECK(RF::IO::write_png(temp_dir() + "/no/such/dir/x.png", im) == RF::Status::FILE_NOT_WRITABLE);
  RF_CHECK(RF::IO::write_png(temp_dir() + "/empty.png", RF::Image()) == RF::Status::INVALID_PARAMETER);
}

void svg_files()
{
  Disk d;
  std::vector<double> x, y;
  RF::Parameterization_result pr;
  RF_CHECK(riemann_map(6, d, x, y, pr));
  if(x.empty()) return;
  RF::IO::Layout_svg_options o;
  o.unit_circle = true;
  o.title = "Riemann map <saddle> & \"rings\"";
  o.face_colors = std::vector<RF::Rgb8>(d.itr.number_of_faces(), RF::Rgb8{{200, 220, 240}});
  for(const auto& l : RF::level_lines<2>(d.itr, pr.input_corner_uv, x, RF::evenly_spaced_levels(x, 8))) {
    RF::IO::Svg_style s; s.stroke = "#d02020"; s.stroke_width = 1.2;
    o.polylines.emplace_back(l.points, s);
  }
  const std::string layout = temp_dir() + "/layout.svg", packing = temp_dir() + "/packing.svg", disk = temp_dir() + "/poincare.svg";
  RF_CHECK(RF::IO::write_layout_svg(layout, d.itr, pr.input_corner_uv, o) == RF::Status::OK);
  // a circle packing: the hexagonal flower of unit circles
  std::vector<std::array<double, 2> > c = {{{0, 0}}};
  for(int k = 0; k < 6; ++k) c.push_back({{2 * std::cos(k * pi / 3), 2 * std::sin(k * pi / 3)}});
  RF_CHECK(RF::IO::write_circle_packing_svg(packing, c, std::vector<double>(7, 1.0)) == RF::Status::OK);
  // a Poincare-disk layout: the corners scaled into the disk (any points of the disk draw)
  std::vector<std::complex<double> > z(pr.input_corner_uv.size());
  for(std::size_t i = 0; i < z.size(); ++i) z[i] = 0.9 * std::complex<double>(pr.input_corner_uv[i][0], pr.input_corner_uv[i][1]);
  RF_CHECK(RF::IO::write_poincare_disk_svg(disk, d.itr, z) == RF::Status::OK);
  const std::string text = read_file(disk);
  RF_CHECK(text.find(" A ") != std::string::npos); // geodesic arcs, not only chords
  RF_CHECK(read_file(layout).find("&lt;saddle&gt; &amp; &quot;rings&quot;") != std::string::npos);
  // the geodesic through two points is orthogonal to the unit circle: |c|^2 = 1 + r^2
  const RF::Geodesic_arc a = RF::geodesic_arc({0.3, 0.1}, {-0.2, 0.5});
  RF_CHECK(!a.straight);
  RF_CHECK_NEAR(std::norm(a.centre), 1 + a.radius * a.radius, 1e-12);
  RF_CHECK_NEAR(std::abs(std::complex<double>(0.3, 0.1) - a.centre), a.radius, 1e-12);
  if(!have_python()) { ricci_flow_test::skip("the SVG files are not parsed: python3 with xml.etree is absent"); return; }
  for(const std::string& f : {layout, packing, disk})
    RF_CHECK_MSG(run("python3 -c 'import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); "
                     "sys.exit(0 if r.tag.endswith(\"svg\") and len(list(r.iter())) > 5 else 1)' " + f) == 0, f);
}

void ply_obj_files()
{
  Disk d;
  RF_CHECK(make_disk(ring_disk(3, bump), d));
  const std::vector<double> k = RF::vertex_curvatures(d.itr, d.itr.lengths());
  std::vector<std::array<std::size_t, 3> > tri(d.itr.number_of_faces());
  for(Index f = 0; f < Index(tri.size()); ++f)
    for(int c = 0; c < 3; ++c) tri[f][std::size_t(c)] = d.itr.origin(3 * f + Index(c));
  const std::vector<RF::IO::Ply_vertex_property> props = {{"curvature", k}, {"height", std::vector<double>(k.size(), 0.5)}};
  const std::string ascii = temp_dir() + "/c.ply", binary = temp_dir() + "/cb.ply";
  RF_CHECK(RF::IO::write_ply(ascii, d.positions, tri, RF::diverging_colors(k), props, false, "curvature of a bump") == RF::Status::OK);
  RF_CHECK(RF::IO::write_ply(binary, d.positions, tri, RF::diverging_colors(k), props, true) == RF::Status::OK);
  const std::string a = read_file(ascii), b = read_file(binary);
  RF_CHECK(a.compare(0, 4, "ply\n") == 0 && a.find("format ascii 1.0") != std::string::npos);
  RF_CHECK(a.find("element vertex " + std::to_string(k.size()) + "\n") != std::string::npos);
  RF_CHECK(a.find("property uchar red\n") != std::string::npos && a.find("property double curvature\n") != std::string::npos);
  RF_CHECK(a.find("comment curvature of a bump\n") != std::string::npos);
  // ascii body: one line per vertex with 3 + 3 + 2 fields, one per face with 4
  {
    std::istringstream in(a.substr(a.find("end_header\n") + 11));
    std::string line;
    std::size_t vlines = 0, flines = 0;
    bool ok = true;
    while(std::getline(in, line)) {
      std::istringstream f(line);
      std::vector<std::string> tok; std::string t;
      while(f >> t) tok.push_back(t);
      if(vlines < k.size()) { ok = ok && tok.size() == 8; ++vlines; }
      else { ok = ok && tok.size() == 4 && tok[0] == "3"; ++flines; }
    }
    RF_CHECK(ok && vlines == k.size() && flines == tri.size());
  }
  // binary: the size the header declares
  const std::size_t header = b.find("end_header\n") + 11;
  RF_CHECK(b.size() == header + k.size() * (24 + 3 + 16) + tri.size() * 13);
  RF_CHECK(RF::IO::write_ply(ascii, d.positions, tri, std::vector<RF::Rgb8>(2), props) == RF::Status::INVALID_PARAMETER);
  // OBJ with its material and texture
  std::vector<std::array<double, 2> > uv(d.positions.size());
  for(std::size_t v = 0; v < uv.size(); ++v) uv[v] = {{0.5 + 0.5 * d.positions[v][0], 0.5 + 0.5 * d.positions[v][1]}};
  const RF::IO::Obj_material m{"bump.mtl", "checker"};
  RF_CHECK(RF::IO::write_textured_obj(temp_dir() + "/bump.obj", d.positions, tri, uv, "a bump", nullptr, &m) == RF::Status::OK);
  RF_CHECK(RF::IO::write_mtl(temp_dir() + "/bump.mtl", "checker", "bump_checker.png") == RF::Status::OK);
  const std::string obj = read_file(temp_dir() + "/bump.obj"), mtl = read_file(temp_dir() + "/bump.mtl");
  RF_CHECK(obj.find("# a bump\nmtllib bump.mtl\nusemtl checker\nv ") != std::string::npos);
  RF_CHECK(mtl.find("newmtl checker\n") != std::string::npos && mtl.find("map_Kd bump_checker.png\n") != std::string::npos);
}

void glb_files_section()
{
  Disk d;
  RF_CHECK(make_disk(ring_disk(5, bump), d));
  RF::IO::Glb_mesh m;
  m.name = "bump \"flow\"";
  m.positions = d.positions;
  for(Index f = 0; f < Index(d.itr.number_of_faces()); ++f)
    m.triangles.push_back({{d.itr.origin(3 * f), d.itr.origin(3 * f + 1), d.itr.origin(3 * f + 2)}});
  for(const auto& p : d.positions) m.uvs.push_back({{0.5 + 0.5 * p[0], 0.5 + 0.5 * p[1]}});
  const std::vector<double> k = RF::vertex_curvatures(d.itr, d.itr.lengths());
  m.colors = RF::diverging_colors(k);
  // static, textured
  RF_CHECK(RF::IO::encode_png(RF::checkerboard_image(64, 8), m.texture_png));
  const std::string still = temp_dir() + "/still.glb", shape = temp_dir() + "/shape.glb", colours = temp_dir() + "/colours.glb";
  {
    std::vector<double> z(d.positions.size());
    for(std::size_t v = 0; v < z.size(); ++v) z[v] = d.positions[v][2];
    for(const auto& l : RF::level_lines<3>(d.itr, RF::corner_points_of<3>(d.itr, d.positions), z, RF::evenly_spaced_levels(z, 5)))
      m.polylines.emplace_back(l.points, RF::Rgb8{{220, 30, 30}});
    RF_CHECK(m.polylines.size() == 5);
  }
  RF_CHECK(RF::IO::write_glb(still, m) == RF::Status::OK);
  m.polylines.clear();
  // the bump flattening in 5 frames (shape and colours)
  for(int i = 0; i < 5; ++i) {
    std::vector<std::array<double, 3> > p = d.positions;
    std::vector<double> kk = k;
    for(std::size_t v = 0; v < p.size(); ++v) { p[v][2] *= 1 - i / 4.0; kk[v] *= 1 - i / 4.0; }
    m.frame_positions.push_back(p);
    m.frame_colors.push_back(RF::diverging_colors(kk, 1.0));
  }
  RF_CHECK(RF::IO::write_glb(shape, m) == RF::Status::OK);
  m.frame_positions.clear();
  RF_CHECK(RF::IO::write_glb(colours, m) == RF::Status::OK);
  const std::string g = read_file(shape);
  RF_CHECK(g.size() > 20 && g.compare(0, 4, "glTF") == 0);
  const unsigned char* u = reinterpret_cast<const unsigned char*>(g.data());
  const std::size_t length = std::size_t(u[8]) | std::size_t(u[9]) << 8 | std::size_t(u[10]) << 16 | std::size_t(u[11]) << 24;
  RF_CHECK(length == g.size() && length % 4 == 0);
  RF_CHECK(g.find("\"animations\"") != std::string::npos && g.find("\"targets\"") != std::string::npos);
  m.frame_colors.pop_back();
  m.frame_positions.push_back(d.positions);
  RF_CHECK(RF::IO::write_glb(temp_dir() + "/bad.glb", m) == RF::Status::INVALID_PARAMETER); // 4 colour frames, 1 shape frame
  for(const std::string& f : {still, shape, colours}) glb_files().push_back(f);
}

/// after the sections: every .glb through the Khronos validator
void validate_glb()
{
  if(glb_files().empty()) return;
  const std::string script = std::string(RICCI_FLOW_SOURCE_DIR) + "/scripts/visualization/validate_gltf.js";
  if(run("node --version >/dev/null 2>&1") != 0) { ricci_flow_test::skip("glTF validation: node is absent"); return; }
  std::string cmd = "node " + script;
  for(const std::string& f : glb_files()) cmd += " " + f;
  const int code = run(cmd);
  if(code == 77) { ricci_flow_test::skip("glTF validation: npm gltf-validator is not installed (npm ci)"); return; }
  RF_CHECK_MSG(code == 0, "the Khronos glTF validator found errors (see above)");
}

} // namespace


int main(int argc, char** argv)
{
  const std::vector<Section> sections = {
    {"colour_map", colour_map, Needs::NOTHING},
    {"conservation", conservation, Needs::NOTHING},
    {"right_angles", right_angles, Needs::NOTHING},
    {"squares", squares, Needs::NOTHING},
    {"ibfv", ibfv, Needs::NOTHING},
    {"png", png_files, Needs::NOTHING},
    {"svg", svg_files, Needs::NOTHING},
    {"ply_obj", ply_obj_files, Needs::NOTHING},
    {"glb", glb_files_section, Needs::NOTHING},
    {"conservation corpus", conservation_corpus, Needs::CORPUS},
  };
  return ricci_flow_test::run_sections(argc, argv, sections, validate_glb);
}
