// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers
//
// gallery.cpp: `ricci_flow gallery -o DIR [--corpus DIR] [--quick]`, the paper's figures that the
// package can make, regenerated from the bundled meshes (and corpus meshes where present): each
// figure's files in DIR/<figure>/ and one page, DIR/index.html, with the 2D figures inline and
// the 3D ones in an interactive viewer (three.js copied from node_modules/three into DIR/vendor/,
// nothing loaded from the network at view time) that plays their animations.

#include "cap_common.h"
#include "gallery_page.h"

#include <CGAL/Ricci_flow/checkerboard.h>
#include <CGAL/Ricci_flow/ibfv.h>
#include <CGAL/Ricci_flow/potential_lines.h>
#include <CGAL/Ricci_flow/visual_quantities.h>
#include <CGAL/Ricci_flow/IO/write_glb.h>
#include <CGAL/Ricci_flow/IO/write_png.h>
#include <CGAL/Ricci_flow/IO/write_svg.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

#ifndef RICCI_FLOW_SOURCE_DIR
#define RICCI_FLOW_SOURCE_DIR "."
#endif

namespace ricci_flow_cli {
namespace {

using namespace cap_common;
typedef std::array<double, 3> P3;
typedef std::array<double, 2> P2;

const char* const gallery_description =
  "Regenerates the figures of the paper (Visualization of 2-Dimensional Ricci Flow) that the\n"
  "package can make: 4 (curvature diffusion along the flow to the flat disk), 5 and 9d (the\n"
  "curvature flow as an image-based flow visualization texture), 8 and 9a-b (equipotential and\n"
  "gradient lines), 10-13 (a conformal deformation to a convex cap with the checkerboard), from\n"
  "the bundled meshes (and, without --quick, a corpus face where ../shared/meshes or --corpus\n"
  "holds it). Each figure's files go to DIR/<figure>/; DIR/index.html shows them all: the 2D\n"
  "figures inline, the 3D ones (glTF binary files) in a viewer that plays their animations, with\n"
  "three.js copied from node_modules/three into DIR/vendor/. Figures 1, 3, 6 and 7 (closed\n"
  "surfaces) are listed as not yet available.";

const char* const gallery_footer =
  "The page loads its files as ES modules and glTF files, which browsers refuse from file://:\n"
  "serve DIR over HTTP (python3 -m http.server -d DIR) and open http://localhost:8000/.\n"
  "exit codes: 0 every figure made, 1 a figure failed (the others are still written), 2 usage error";

struct Gallery_options
{
  std::string output;
  std::string corpus;  // empty: ../shared/meshes where it exists
  std::string data;    // empty: the bundled meshes of the source tree
  std::string three;   // empty: node_modules/three of the working directory or the source tree
  bool quick = false;
  bool quiet = false;
};

/// one picture of a figure on the page
struct Panel
{
  std::string id;       // unique on the page (the snapshot's name)
  std::string kind;     // "3d" (a .glb in the viewer) or "image" (an SVG or PNG)
  std::string file;     // relative to DIR
  std::string caption;
  double still = 0;     // 3D: the animation time (seconds) of the still picture
  std::string view;     // 3D: "" (along the mean normal) or "oblique" (45 degrees off it)
  Panel(const std::string& i, const std::string& k, const std::string& f, const std::string& c, double s)
    : id(i), kind(k), file(f), caption(c), still(s) {}
};

struct Figure
{
  std::string id, paper, title, text, mesh;
  std::vector<Panel> panels;
  std::vector<std::string> files;  // relative to DIR
  bool ok = false;
  std::string message;
  double seconds = 0;
};

bool file_exists(const std::string& p)
{
  struct stat st;
  return ::stat(p.c_str(), &st) == 0;
}

bool copy_file(const std::string& from, const std::string& to)
{
  std::ifstream in(from.c_str(), std::ios::binary);
  if(!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  std::string error;
  return make_parent_directories(to, error) && write_text_file(to, s.str(), error);
}

std::string number(double x, int digits = 3)
{
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, x);
  return b;
}

// ------------------------------------------------------------------------------------------------
// a disk, its surface and its maps

struct Disk
{
  std::string path, name;
  Disk_input in;
  std::vector<P3> positions;      // per intrinsic vertex
  std::vector<P3> file_positions; // per file vertex
  Triangle_list triangles;        // the file's faces
  RF::Parameterization_result map;     // the free-boundary flat map (Newton)
  std::vector<P2> vertex_uv;      // per intrinsic vertex: the flat map
};

RF::Status load_disk(const std::string& path, Disk& d, std::string& message)
{
  d.path = path;
  d.name = stem_of(path);
  const RF::Status s = read_disk(path, d.in, message);
  if(s != RF::Status::OK) return s;
  const Itr& itr = d.in.itr;
  d.positions.resize(itr.number_of_vertices());
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) {
    const auto& p = d.in.mesh.soup.points[itr.input_vertex(v)];
    d.positions[v] = P3{{double(p[0]), double(p[1]), double(p[2])}};
  }
  d.file_positions = input_order(itr, d.in.mesh, d.positions);
  d.triangles = file_triangles(d.in.mesh);
  RF::Flow_settings st;
  st.edge_flips = true;
  d.map = RF::ricci_flow_parameterization(itr, RF::make_free_boundary_target(itr), st);
  if(!d.map || d.map.input_corner_uv.size() != itr.number_of_halfedges()) {
    message = "the flat map failed: " + d.map.message;
    return d.map.status == RF::Status::OK ? RF::Status::LAYOUT_NOT_INJECTIVE : d.map.status;
  }
  d.vertex_uv.assign(itr.number_of_vertices(), P2{{0.0, 0.0}});
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) d.vertex_uv[itr.origin(c)] = d.map.input_corner_uv[c];
  return RF::Status::OK;
}

/// per file vertex, the values `per_vertex` of the intrinsic vertices
template <class T>
std::vector<T> file_order(const Disk& d, const std::vector<T>& per_vertex, const T& missing)
{
  const Itr& itr = d.in.itr;
  std::vector<T> soup(d.in.mesh.soup.points.size(), missing);
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) soup[itr.input_vertex(v)] = per_vertex[v];
  std::vector<T> out(d.in.mesh.output_soup().points.size());
  for(std::size_t i = 0; i < out.size(); ++i) out[i] = soup[d.in.mesh.soup_vertex_of(i)];
  return out;
}

/// the unit normal of the surface's best plane (the sum of the area vectors of its faces)
P3 mean_normal(const Disk& d)
{
  P3 n{{0.0, 0.0, 0.0}};
  const Itr& itr = d.in.itr;
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    const P3& a = d.positions[itr.origin(3 * f)];
    const P3& b = d.positions[itr.origin(3 * f + 1)];
    const P3& c = d.positions[itr.origin(3 * f + 2)];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    n[0] += u[1] * v[2] - u[2] * v[1];
    n[1] += u[2] * v[0] - u[0] * v[2];
    n[2] += u[0] * v[1] - u[1] * v[0];
  }
  const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if(!(l > 0)) return P3{{0.0, 0.0, 1.0}};
  for(double& x : n) x /= l;
  return n;
}

/// the planar points `uv` (per intrinsic vertex) placed in space in the surface's best plane,
/// rotated and moved to fit the surface (so that a morph from the surface to them unfolds it)
std::vector<P3> flat_in_space(const Disk& d, const std::vector<P2>& uv)
{
  const P3 n = mean_normal(d);
  P3 e1 = std::abs(n[0]) < 0.9 ? P3{{1.0, 0.0, 0.0}} : P3{{0.0, 1.0, 0.0}};
  const double dot = e1[0] * n[0] + e1[1] * n[1] + e1[2] * n[2];
  for(int k = 0; k < 3; ++k) e1[k] -= dot * n[k];
  const double l = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for(double& x : e1) x /= l;
  const P3 e2{{n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2], n[0] * e1[1] - n[1] * e1[0]}};
  const std::size_t m = uv.size();
  P3 c{{0.0, 0.0, 0.0}};
  for(const P3& p : d.positions) for(int k = 0; k < 3; ++k) c[k] += p[k] / double(m);
  std::vector<P2> q(m);
  P2 cu{{0.0, 0.0}};
  for(std::size_t i = 0; i < m; ++i) {
    const double x[3] = {d.positions[i][0] - c[0], d.positions[i][1] - c[1], d.positions[i][2] - c[2]};
    q[i] = P2{{x[0] * e1[0] + x[1] * e1[1] + x[2] * e1[2], x[0] * e2[0] + x[1] * e2[1] + x[2] * e2[2]}};
    cu[0] += uv[i][0] / double(m);
    cu[1] += uv[i][1] / double(m);
  }
  double sc = 0, ss = 0;
  for(std::size_t i = 0; i < m; ++i) {
    const double x = uv[i][0] - cu[0], y = uv[i][1] - cu[1];
    sc += x * q[i][0] + y * q[i][1];
    ss += x * q[i][1] - y * q[i][0];
  }
  const double r = std::hypot(sc, ss), cs = r > 0 ? sc / r : 1, sn = r > 0 ? ss / r : 0;
  std::vector<P3> out(m);
  for(std::size_t i = 0; i < m; ++i) {
    const double x = uv[i][0] - cu[0], y = uv[i][1] - cu[1];
    const double a = cs * x - sn * y, b = sn * x + cs * y;
    for(int k = 0; k < 3; ++k) out[i][k] = c[k] + a * e1[k] + b * e2[k];
  }
  return out;
}

/// a picture of the scalar `values` (per intrinsic vertex) over the texture triangles
/// `corner_uv` (unit square), in the diverging colour map with `scale`
RF::Image scalar_picture(const Itr& itr, const std::vector<P2>& corner_uv, const std::vector<double>& values, double scale,
                         std::size_t size)
{
  RF::Image im(size, size);
  const RF::Texture_raster r = RF::rasterize_texture(itr, corner_uv, size, size);
  for(std::size_t i = 0; i < r.face.size(); ++i) {
    if(r.face[i] == Itr::null()) continue;
    double s = 0;
    for(int k = 0; k < 3; ++k) s += r.barycentric[i][std::size_t(k)] * values[itr.origin(3 * r.face[i] + Index(k))];
    im.set(i % size, i / size, RF::diverging_color(s, scale));
  }
  return im;
}

/// the images side by side, with a white gap
RF::Image side_by_side(const std::vector<RF::Image>& images, std::size_t gap = 8)
{
  std::size_t w = 0, h = 0;
  for(const RF::Image& im : images) { w += im.width + gap; h = (std::max)(h, im.height); }
  RF::Image out(w > gap ? w - gap : 1, h > 0 ? h : 1);
  std::size_t x0 = 0;
  for(const RF::Image& im : images) {
    for(std::size_t y = 0; y < im.height; ++y)
      for(std::size_t x = 0; x < im.width; ++x) out.set(x0 + x, y, im.at(x, y));
    x0 += im.width + gap;
  }
  return out;
}

// ------------------------------------------------------------------------------------------------
// the gallery

struct Gallery
{
  Gallery_options options;
  std::string dir;
  std::vector<Figure> figures;
  std::size_t number = 0, total = 0;

  std::string path(const std::string& rel) const { return dir + "/" + rel; }

  bool write_png(Figure& f, const std::string& rel, const RF::Image& im)
  {
    const RF::Status s = write_atomically(path(rel), [&](const std::string& p) { return RF::IO::write_png(p, im); });
    if(s != RF::Status::OK) { f.message = not_writable(path(rel)); return false; }
    f.files.push_back(rel);
    return true;
  }
  bool write_svg(Figure& f, const std::string& rel, const RF::IO::Svg_drawing& d, double width = 600)
  {
    const RF::Status s = write_atomically(path(rel), [&](const std::string& p) { return d.write(p, width); });
    if(s != RF::Status::OK) { f.message = not_writable(path(rel)); return false; }
    f.files.push_back(rel);
    return true;
  }
  bool write_glb(Figure& f, const std::string& rel, const RF::IO::Glb_mesh& m)
  {
    const RF::Status s = write_atomically(path(rel), [&](const std::string& p) { return RF::IO::write_glb(p, m); });
    if(s != RF::Status::OK) { f.message = std::string(RF::status_message(s)) + " (" + path(rel) + ")"; return false; }
    f.files.push_back(rel);
    return true;
  }
};

// figure 4: curvature diffusion ------------------------------------------------------------------

bool figure_4(Gallery& g, Figure& f, Disk& d)
{
  const Itr& itr = d.in.itr;
  const std::size_t n = itr.number_of_vertices();
  // the gradient flow u' = k* - k to the flat metric (free boundary): the curvature diffuses
  // over the surface (the paper's equation (3)) and leaves through the boundary; frames at
  // iterations 0, 1, 2, 3, 4, 6, 8, 11, 16, ... (about geometric: diffusion is slow at the end)
  struct Snapshot { std::size_t iteration; std::vector<double> density; };
  std::vector<Snapshot> frames;
  std::size_t next = 0;
  RF::Flow_callbacks cb;
  cb.on_iteration = [&](const RF::Flow_state& st) {
    if(st.iteration < next || st.curvature == nullptr || st.triangulation == nullptr || st.lengths == nullptr) return !interrupt_requested();
    const std::vector<double> area = RF::barycentric_vertex_areas(*st.triangulation, *st.lengths);
    Snapshot s;
    s.iteration = st.iteration;
    s.density.assign(n, 0.0);
    for(Index v = 0; v < Index(n); ++v)
      if(!itr.is_boundary_vertex(v) && area[v] > 0) s.density[v] = (*st.curvature)[v] / area[v];
    frames.push_back(s);
    next = (std::max)(next + 1, std::size_t(std::ceil(double(next) * 1.45)));
    return !interrupt_requested();
  };
  RF::Flow_settings st;
  st.flow_method = RF::Flow_method::GRADIENT_FLOW;
  st.edge_flips = true;
  st.accuracy = 1e-7;
  st.number_of_iterations = g.options.quick ? 5000 : 40000;
  const RF::Parameterization_result gr = RF::ricci_flow_parameterization(itr, RF::make_free_boundary_target(itr), st, cb);
  if(interrupt_requested()) { f.message = interrupt_message(); return false; }
  if(frames.size() < 2) { f.message = "the gradient flow recorded no frames (" + gr.message + ")"; return false; }
  const std::size_t iterations = gr.flow.iterations;

  // the scale of the colour map: the 75% quantile of |density| at the start (so that most of the
  // surface shows its sign; the few sharp vertices saturate)
  std::vector<double> a;
  for(Index v = 0; v < Index(n); ++v) if(!itr.is_boundary_vertex(v)) a.push_back(std::abs(frames.front().density[v]));
  std::sort(a.begin(), a.end());
  const double scale = a.empty() ? 1 : (std::max)(1e-12, a[std::size_t(0.75 * double(a.size() - 1))]);

  // the animation: the colours of the frames on the surface, then the surface unfolds to the
  // flat disk (the final metric's layout, grey: no curvature left)
  const std::vector<P3> flat = flat_in_space(d, d.vertex_uv);
  RF::IO::Glb_mesh m;
  m.name = d.name + " curvature flow";
  m.positions = d.file_positions;
  m.triangles = d.triangles;
  const std::vector<RF::Rgb8> grey(m.positions.size(), RF::diverging_color(0, 1));
  for(const Snapshot& s : frames) {
    m.frame_positions.push_back(d.file_positions);
    m.frame_colors.push_back(file_order(d, RF::diverging_colors(s.density, scale), RF::diverging_color(0, 1)));
  }
  for(int k = 0; k < 2; ++k) { // hold, then unfold
    m.frame_positions.push_back(k == 0 ? d.file_positions : input_order(itr, d.in.mesh, flat));
    m.frame_colors.push_back(grey);
  }
  m.colors = m.frame_colors.front();
  m.seconds_per_frame = 0.4;
  if(!g.write_glb(f, "fig4/curvature_flow.glb", m)) return false;

  // stills over the flat disk: four frames of the flow, as SVG files and one PNG strip
  const std::vector<P2> unit = unit_square_uv(d.map.input_corner_uv);
  std::vector<std::size_t> pick;
  for(double x : {0.0, 0.15, 0.35, 1.0}) pick.push_back(std::size_t(std::lround(x * double(frames.size() - 1))));
  std::vector<RF::Image> stills;
  for(std::size_t i = 0; i < pick.size(); ++i) {
    const Snapshot& s = frames[pick[i]];
    stills.push_back(scalar_picture(itr, unit, s.density, scale, 256));
    RF::IO::Layout_svg_options o;
    std::vector<double> face(itr.number_of_faces());
    for(Index t = 0; t < Index(itr.number_of_faces()); ++t)
      face[t] = (s.density[itr.origin(3 * t)] + s.density[itr.origin(3 * t + 1)] + s.density[itr.origin(3 * t + 2)]) / 3;
    o.face_colors = RF::diverging_colors(face, scale);
    o.edge_color.clear();
    RF::IO::Svg_drawing svg;
    svg.set_title("figure 4: curvature density at iteration " + std::to_string(s.iteration) + " of the flow (" + d.name + ")");
    RF::IO::draw_layout(svg, itr, d.map.input_corner_uv, o);
    char name[64];
    std::snprintf(name, sizeof name, "fig4/frame_%02zu.svg", i);
    if(!g.write_svg(f, name, svg, 400)) return false;
  }
  if(!g.write_png(f, "fig4/curvature_frames.png", side_by_side(stills))) return false;

  f.panels.push_back(Panel{"fig4_flow", "3d", "fig4/curvature_flow.glb",
                           "the curvature density k/A of every vertex along the gradient flow (red positive, blue negative, "
                           "grey zero; " + std::to_string(frames.size()) + " frames up to iteration " + std::to_string(frames.back().iteration) +
                           "), then the surface unfolds to its flat disk", 0.4 * 2});
  f.panels.push_back(Panel{"fig4_frames", "image", "fig4/curvature_frames.png",
                           "iterations " + std::to_string(frames[pick[0]].iteration) + ", " + std::to_string(frames[pick[1]].iteration) + ", " +
                           std::to_string(frames[pick[2]].iteration) + " and " + std::to_string(frames[pick[3]].iteration) +
                           " drawn over the final flat disk", 0});
  f.text = "Vertex-scaling gradient flow of " + d.name + " (" + std::to_string(n) + " vertices) to the flat metric with the "
           "boundary lengths kept (u = 0 on the boundary), " + std::to_string(iterations) + " iterations (" +
           RF::status_name(gr.flow.status) + ", max |k| = " + number(gr.flow.max_curvature_error) + "). Colour scale: |k/A| = " +
           number(scale) + " (the 75% quantile at the start).";
  return true;
}

// figures 5 and 9d: the curvature flow as an IBFV texture ----------------------------------------

bool figure_5(Gallery& g, Figure& f, Disk& d)
{
  const Itr& itr = d.in.itr;
  const std::vector<P2> unit = unit_square_uv(d.map.input_corner_uv);
  const RF::Image im = curvature_flow_image(itr, unit, d.map.u, 512);
  if(!g.write_png(f, "fig5/curvature_flow_texture.png", im)) return false;
  RF::IO::Glb_mesh m;
  m.name = d.name + " curvature flow texture";
  m.positions = d.file_positions;
  m.triangles = d.triangles;
  std::vector<P2> vuv(itr.number_of_vertices());
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) vuv[itr.origin(c)] = unit[c];
  m.uvs = file_order(d, vuv, P2{{0.0, 0.0}});
  if(!RF::IO::encode_png(im, m.texture_png)) { f.message = "the texture could not be encoded"; return false; }
  if(!g.write_glb(f, "fig5/curvature_flow_texture.glb", m)) return false;
  f.panels.push_back(Panel{"fig5_surface", "3d", "fig5/curvature_flow_texture.glb",
                           "the texture on the surface: streaks along grad u, where curvature flows", 0});
  f.panels.push_back(Panel{"fig5_texture", "image", "fig5/curvature_flow_texture.png",
                           "the texture over the flat map (red where curvature comes from, blue where it goes)", 0});
  f.text = "Image-based flow visualization (van Wijk 2002: noise advected along the field and blended, " +
           std::to_string(im.width) + "^2 texture) of the curvature flow grad u of the flat map of " + d.name +
           ", computed in the texture domain and mapped back onto the surface.";
  return true;
}

// figures 8 and 9a-b: potential lines -------------------------------------------------------------

/// the mean |angle - 90 degrees| between grad phi and grad psi on the surface, weighted by area
double mean_right_angle_error(const Disk& d, const std::vector<double>& phi, const std::vector<double>& psi)
{
  const Itr& itr = d.in.itr;
  const std::vector<P3> corners = RF::corner_points_of<3>(itr, d.positions);
  const auto ga = RF::face_gradients<3>(itr, corners, phi), gb = RF::face_gradients<3>(itr, corners, psi);
  double sum = 0, weight = 0;
  for(std::size_t t = 0; t < ga.size(); ++t) {
    const double dot = ga[t][0] * gb[t][0] + ga[t][1] * gb[t][1] + ga[t][2] * gb[t][2];
    const double na = std::sqrt(ga[t][0] * ga[t][0] + ga[t][1] * ga[t][1] + ga[t][2] * ga[t][2]);
    const double nb = std::sqrt(gb[t][0] * gb[t][0] + gb[t][1] * gb[t][1] + gb[t][2] * gb[t][2]);
    if(!(na > 0) || !(nb > 0)) continue;
    const double w = na * nb;
    sum += w * std::abs(std::acos((std::max)(-1.0, (std::min)(1.0, dot / (na * nb)))) * 180 / 3.14159265358979323846 - 90);
    weight += w;
  }
  return weight > 0 ? sum / weight : 0;
}

/// writes the equipotential lines of `phi` (red) and the gradient lines, the level lines of its
/// conjugate `psi` (blue), over the layout `corner_uv` (SVG) and on the surface (.glb)
bool potential_lines_figure(Gallery& g, Figure& f, const Disk& d, const std::string& stem, const std::vector<P2>& corner_uv,
                            const std::vector<double>& phi, const std::vector<double>& psi, bool unit_circle,
                            const std::vector<std::vector<Index> >& electrodes, std::size_t count)
{
  const Itr& itr = d.in.itr;
  const RF::Rgb8 red{{190, 30, 30}}, blue{{30, 70, 190}};
  RF::IO::Layout_svg_options o;
  o.edge_color = "#d0d0d0";
  o.edge_width = 0.3;
  o.unit_circle = unit_circle;
  o.title = f.title + " (" + d.name + ")";
  const std::vector<double> lp = RF::evenly_spaced_levels(phi, count), ls = RF::evenly_spaced_levels(psi, count);
  for(int which = 0; which < 2; ++which)
    for(const auto& line : RF::level_lines<2>(itr, corner_uv, which == 0 ? phi : psi, which == 0 ? lp : ls)) {
      RF::IO::Svg_style s;
      s.stroke = RF::IO::svg_color(which == 0 ? red : blue);
      s.stroke_width = 1.6;
      o.polylines.push_back(std::make_pair(line.points, s));
    }
  // the electrodes: thick along the boundary
  std::vector<P2> vuv(itr.number_of_vertices());
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) vuv[itr.origin(c)] = corner_uv[c];
  for(std::size_t e = 0; e < electrodes.size(); ++e) {
    std::vector<P2> pts;
    for(Index v : electrodes[e]) pts.push_back(vuv[v]);
    RF::IO::Svg_style s;
    s.stroke = e == 0 ? "#202020" : "#e08000";
    s.stroke_width = 5;
    o.polylines.push_back(std::make_pair(pts, s));
  }
  RF::IO::Svg_drawing svg;
  svg.set_title(o.title);
  RF::IO::draw_layout(svg, itr, corner_uv, o);
  if(!g.write_svg(f, stem + "_layout.svg", svg)) return false;

  // on the surface: the lines lifted a little off their faces (so that they are not hidden in it)
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for(const P3& p : d.positions) for(int k = 0; k < 3; ++k) { lo[k] = (std::min)(lo[k], p[k]); hi[k] = (std::max)(hi[k], p[k]); }
  const double lift = 0.002 * std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  std::vector<P3> normal(itr.number_of_faces());
  for(Index t = 0; t < Index(itr.number_of_faces()); ++t) {
    const P3& a = d.positions[itr.origin(3 * t)];
    const P3& b = d.positions[itr.origin(3 * t + 1)];
    const P3& c = d.positions[itr.origin(3 * t + 2)];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    P3 n{{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]}};
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for(double& x : n) x = l > 0 ? x / l : 0;
    normal[t] = n;
  }
  RF::IO::Glb_mesh m;
  m.name = d.name + " " + stem;
  m.positions = d.file_positions;
  m.triangles = d.triangles;
  m.colors.assign(m.positions.size(), RF::Rgb8{{225, 225, 220}});
  const std::vector<P3> corners = RF::corner_points_of<3>(itr, d.positions);
  for(int which = 0; which < 2; ++which)
    for(const auto& line : RF::level_lines<3>(itr, corners, which == 0 ? phi : psi, which == 0 ? lp : ls)) {
      std::vector<P3> pts = line.points;
      for(std::size_t i = 0; i < pts.size(); ++i) {
        const P3& nn = normal[line.faces[(std::min)(i, line.faces.size() - 1)]];
        for(int k = 0; k < 3; ++k) pts[i][k] += lift * nn[k];
      }
      m.polylines.push_back(std::make_pair(pts, which == 0 ? red : blue));
    }
  return g.write_glb(f, stem + "_surface.glb", m);
}

bool figure_8(Gallery& g, Figure& f, Disk& d)
{
  const Itr& itr = d.in.itr;
  // two electrodes: opposite quarters of the boundary loop at 0 and 1, the rest insulated
  const std::vector<std::vector<Index> > loops = itr.boundary_loops(); // (each loop's halfedges, in order)
  std::vector<Index> loop;
  for(Index h : loops.front()) loop.push_back(itr.origin(h));
  const std::size_t q = loop.size() / 4;
  if(q < 2) { f.message = "the boundary is too short for two electrodes"; return false; }
  const std::vector<Index> zero(loop.begin(), loop.begin() + long(q)), one(loop.begin() + long(2 * q), loop.begin() + long(3 * q));
  std::vector<double> phi, psi;
  RF::Status s = RF::dirichlet_potential(itr, itr.lengths(), zero, one, phi);
  if(s == RF::Status::OK) s = RF::harmonic_conjugate(itr, itr.lengths(), phi, psi, zero.front());
  if(s != RF::Status::OK) { f.message = std::string("the potential: ") + RF::status_message(s); return false; }
  if(!potential_lines_figure(g, f, d, "fig8/potential", d.map.input_corner_uv, phi, psi, false, {zero, one}, g.options.quick ? 12 : 20))
    return false;
  f.panels.push_back(Panel{"fig8_layout", "image", "fig8/potential_layout.svg",
                           "over the flat map: equipotential lines (red) and gradient lines (blue) between the electrodes (black at 0, orange at 1)", 0});
  f.panels.push_back(Panel{"fig8_surface", "3d", "fig8/potential_surface.glb", "the same lines on the surface", 0});
  f.text = "The harmonic potential of " + d.name + " (cotangent Laplacian of the input metric) with two opposite quarters of the "
           "boundary held at 0 and 1 and the rest insulated, and its least-squares harmonic conjugate; their level lines cross "
           "at right angles: mean |angle - 90 deg| on the surface = " + number(mean_right_angle_error(d, phi, psi), 2) + " deg.";
  return true;
}

bool figure_9(Gallery& g, Figure& f, Disk& d)
{
  const Itr& itr = d.in.itr;
  // the discrete Riemann map onto the unit disk: its coordinates x and y are conjugate harmonic
  // functions; their level lines are the equipotential and gradient lines of the conformal map
  RF::Flow_settings st;
  st.edge_flips = true;
  const RF::Parameterization_result pr = RF::ricci_flow_parameterization(itr, RF::make_riemann_map_target(itr), st);
  if(!pr || pr.input_corner_uv.size() != itr.number_of_halfedges()) { f.message = "the Riemann map failed: " + pr.message; return false; }
  std::vector<double> x(itr.number_of_vertices()), y(itr.number_of_vertices());
  for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) { x[itr.origin(c)] = pr.input_corner_uv[c][0]; y[itr.origin(c)] = pr.input_corner_uv[c][1]; }
  if(!potential_lines_figure(g, f, d, "fig9/conformal_lines", pr.input_corner_uv, x, y, true, {}, g.options.quick ? 12 : 20)) return false;
  f.panels.push_back(Panel{"fig9_layout", "image", "fig9/conformal_lines_layout.svg",
                           "the lines x = const (red) and y = const (blue) of the Riemann map onto the unit disk", 0});
  f.panels.push_back(Panel{"fig9_surface", "3d", "fig9/conformal_lines_surface.glb",
                           "the same lines on the surface: a net of curves crossing at right angles", 0});
  f.text = "The coordinates of the discrete Riemann map of " + d.name + " (vertex-scaling flow with flips, the boundary on the unit "
           "circle) are a potential and its conjugate; mean |angle - 90 deg| on the surface = " +
           number(mean_right_angle_error(d, x, y), 2) + " deg.";
  return true;
}

// figures 10-13: a conformal deformation to a convex cap ------------------------------------------

bool figure_10(Gallery& g, Figure& f, const std::string& mesh)
{
  // the deform command itself (its frames, checkerboard texture, .glb and report)
  std::unique_ptr<Command> c = make_deform_command();
  CLI::App app;
  c->add_options(app, false);
  const std::string frames = g.options.quick ? "5" : "12";
  std::vector<std::string> args = {"--frames", frames, "--texture", "checker", "--glb", g.path("fig10/deformation.glb")};
  std::reverse(args.begin(), args.end());
  try { app.parse(args); } catch(const CLI::ParseError& e) { f.message = std::string("deform options: ") + e.what(); return false; }
  Run_paths p;
  p.input = mesh;
  p.output = g.path("fig10/frames");
  p.report = g.path("fig10/deform_report.json");
  if(c->run(p, true) != 0) { f.message = "ricci_flow deform failed (see " + p.report + ")"; return false; }
  f.files.push_back("fig10/deformation.glb");
  f.files.push_back("fig10/deform_report.json");
  f.files.push_back("fig10/frames/texture_checker.png");
  f.panels.push_back(Panel{"fig10_deformation", "3d", "fig10/deformation.glb",
                           "from the flat disk (frame 0) to the convex cap (the last frame): the checkerboard of the flat map stays "
                           "square on every frame, the colours are the curvature density of each frame's target", 0.5 * (std::stod(frames) - 1)});
  f.panels.back().view = "oblique";
  f.text = "ricci_flow deform " + stem_of(mesh) + " --frames " + frames + ": curvature targets k(t) = (1 - t) k0 + t k1 from the "
           "flat disk to the convex target, each frame flowed (vertex scaling with flips) and embedded as a convex cap (Alexandrov); "
           "the frames are morph targets of one glTF mesh. The last frame is the convex cap of figure 10.";
  return true;
}

// ------------------------------------------------------------------------------------------------
// the page

std::string html_escape(const std::string& s)
{
  std::string o;
  for(char c : s) {
    if(c == '&') o += "&amp;"; else if(c == '<') o += "&lt;"; else if(c == '>') o += "&gt;"; else if(c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string page(const Gallery& g, bool have_three)
{
  std::string h = gallery_page_head();
  h += "<h1>Ricci_flow gallery</h1>\n<p>The figures of <i>Visualization of 2-Dimensional Ricci Flow</i> that the package makes, "
       "regenerated by <code>ricci_flow gallery" + std::string(g.options.quick ? " --quick" : "") + "</code> (ricci_flow " +
       program_version() + "). Drag to turn a 3D figure, scroll to zoom; animations loop.</p>\n";
  if(!have_three)
    h += "<p class=\"warning\">three.js was not found (run <code>npm ci</code> in the repository and regenerate): the 3D figures "
         "cannot be shown; their files are linked below.</p>\n";
  h += "<p class=\"file-warning\" hidden>This page was opened from a file: browsers load its modules and glTF files only over "
       "HTTP. Serve its folder: <code>python3 -m http.server -d DIR</code>, then open <code>http://localhost:8000/</code>.</p>\n";
  for(const Figure& f : g.figures) {
    h += "<section class=\"figure\" id=\"" + f.id + "\" data-status=\"" + (f.ok ? "ok" : "failed") + "\">\n";
    h += "<h2>Figure " + html_escape(f.paper) + ": " + html_escape(f.title) + "</h2>\n";
    if(!f.ok) h += "<p class=\"warning\">Not made: " + html_escape(f.message) + "</p>\n";
    else {
      h += "<p>" + html_escape(f.text) + "</p>\n<div class=\"panels\">\n";
      for(const Panel& p : f.panels) {
        h += "<figure class=\"panel\" id=\"" + p.id + "\" data-kind=\"" + p.kind + "\">";
        if(p.kind == "3d")
          h += "<div class=\"viewer\" data-glb=\"" + p.file + "\" data-still=\"" + number(p.still, 6) + "\" data-view=\"" + p.view + "\"></div>";
        else
          h += "<img src=\"" + p.file + "\" alt=\"" + html_escape(p.caption) + "\">";
        h += "<figcaption>" + html_escape(p.caption) + "</figcaption></figure>\n";
      }
      h += "</div>\n<p class=\"files\">Files:";
      for(const std::string& file : f.files) h += " <a href=\"" + file + "\">" + html_escape(file) + "</a>";
      h += " (mesh: " + html_escape(f.mesh) + ", " + number(f.seconds, 2) + " s)</p>\n";
    }
    h += "</section>\n";
  }
  h += "<section class=\"figure\" id=\"not-yet\">\n<h2>Not yet available</h2>\n<ul>\n"
       "<li>Figure 1: a genus 2 surface in the hyperbolic disk with its fundamental domain (closed surfaces of genus &gt; 1)</li>\n"
       "<li>Figure 3: a genus 0 surface mapped to the sphere with its shading carried over (closed surfaces of genus 0)</li>\n"
       "<li>Figure 6: a torus in its flat fundamental domain (closed surfaces of genus 1)</li>\n"
       "<li>Figure 7: the torus, conformal against skewed checkerboard (closed surfaces of genus 1)</li>\n"
       "</ul>\n<p>They need the flows of closed surfaces, which this version does not have.</p>\n</section>\n";
  h += gallery_page_tail(have_three);
  return h;
}

/// copies three.js's module build, GLTFLoader, OrbitControls and their helper into DIR/vendor/three
bool copy_three(const std::string& from, const std::string& dir)
{
  const char* files[] = {"build/three.module.js", "build/three.core.js", "examples/jsm/loaders/GLTFLoader.js",
                         "examples/jsm/controls/OrbitControls.js", "examples/jsm/utils/BufferGeometryUtils.js", "LICENSE"};
  for(const char* f : files)
    if(!copy_file(from + "/" + f, dir + "/vendor/three/" + f)) return false;
  return true;
}

std::string find_three(const Gallery_options& o)
{
  std::vector<std::string> candidates;
  if(!o.three.empty()) candidates.push_back(o.three);
  candidates.push_back("node_modules/three");
  candidates.push_back(std::string(RICCI_FLOW_SOURCE_DIR) + "/node_modules/three");
  for(const std::string& c : candidates)
    if(file_exists(c + "/build/three.module.js")) return c;
  return std::string();
}

int run_gallery(const Gallery_options& o)
{
  Gallery g;
  g.options = o;
  g.dir = o.output;
  while(g.dir.size() > 1 && g.dir.back() == '/') g.dir.pop_back();
  std::string error;
  if(!make_directories(g.dir, error)) {
    print_failure("FILE_NOT_WRITABLE", not_writable("output directory '" + g.dir + "': " + error));
    return 1;
  }
  for(const char* sub : {"fig4", "fig5", "fig8", "fig9", "fig10"})
    if(!make_directories(g.path(sub), error)) {
      print_failure("FILE_NOT_WRITABLE", not_writable(g.path(sub) + ": " + error));
      return 1;
    }
  const std::string data = !o.data.empty() ? o.data : std::string(RICCI_FLOW_SOURCE_DIR) + "/examples/Ricci_flow/data";
  std::string corpus = o.corpus;
  if(corpus.empty() && is_directory("../shared/meshes")) corpus = "../shared/meshes";
  // the meshes: the bundled nefertiti (quick) or mushroom, or the corpus face (the paper's figures
  // are of faces); the paraboloid cap for the deformation
  std::string surface = data + (o.quick ? "/nefertiti.off" : "/mushroom.off");
  std::string face = surface;
  if(!o.quick && !corpus.empty() && file_exists(corpus + "/disk/bff_face.obj")) face = corpus + "/disk/bff_face.obj";
  const std::string cap = data + "/paraboloid_cap.off";
  if(!o.quiet) {
    std::printf("ricci_flow gallery: %s figures into %s (meshes from %s%s)\n", o.quick ? "quick" : "full", g.dir.c_str(), data.c_str(),
                face != surface ? (", " + corpus).c_str() : "");
    std::fflush(stdout);
  }

  struct Job { const char* id; const char* paper; const char* title; int which; std::string mesh; };
  const std::vector<Job> jobs = {
    {"fig4", "4", "curvature diffusion", 4, surface},
    {"fig5", "5, 9d", "the curvature flow as a texture (image-based flow visualization)", 5, face},
    {"fig8", "8", "equipotential and gradient lines of a potential", 8, face},
    {"fig9", "9a-b", "equipotential and gradient lines of a conformal map", 9, face},
    {"fig10", "10-13", "a conformal deformation to a convex cap, with the checkerboard", 10, cap}};
  std::vector<std::unique_ptr<Disk> > disks;
  auto disk_of = [&](const std::string& mesh, std::string& message) -> Disk* {
    for(auto& d : disks) if(d->path == mesh) return d.get();
    std::unique_ptr<Disk> d(new Disk());
    if(load_disk(mesh, *d, message) != RF::Status::OK) return nullptr;
    disks.push_back(std::move(d));
    return disks.back().get();
  };
  int code = 0;
  for(std::size_t i = 0; i < jobs.size(); ++i) {
    const Job& j = jobs[i];
    Figure f;
    f.id = j.id;
    f.paper = j.paper;
    f.title = j.title;
    f.mesh = j.mesh;
    const Clock::time_point t0 = Clock::now();
    if(!o.quiet) {
      std::fprintf(stderr, "figure %zu/%zu: %s (%s) ...\n", i + 1, jobs.size(), j.paper, stem_of(j.mesh).c_str());
      std::fflush(stderr);
    }
    if(interrupt_requested()) f.message = interrupt_message();
    else if(j.which == 10) f.ok = figure_10(g, f, j.mesh);
    else {
      std::string message;
      Disk* d = disk_of(j.mesh, message);
      if(d == nullptr) f.message = stem_of(j.mesh) + ": " + message;
      else if(j.which == 4) f.ok = figure_4(g, f, *d);
      else if(j.which == 5) f.ok = figure_5(g, f, *d);
      else if(j.which == 8) f.ok = figure_8(g, f, *d);
      else f.ok = figure_9(g, f, *d);
    }
    f.seconds = seconds_since(t0);
    if(!o.quiet) {
      if(f.ok) std::printf("figure %s: %zu files in %s/%s (%.1f s)\n", j.paper, f.files.size(), g.dir.c_str(), j.id, f.seconds);
      std::fflush(stdout);
    }
    if(!f.ok) {
      print_failure("FIGURE_FAILED", "figure " + std::string(j.paper) + ": " + f.message);
      code = 1;
    }
    g.figures.push_back(f);
  }

  const std::string three = find_three(o);
  const bool have_three = !three.empty() && copy_three(three, g.dir);
  if(!have_three)
    std::fprintf(stderr, "ricci_flow gallery: three.js not found (node_modules/three; run 'npm ci' or give --three DIR): "
                         "the page cannot show the 3D figures\n");
  if(!write_text_file(g.path("index.html"), page(g, have_three), error) ||
     !write_text_file(g.path("viewer.js"), gallery_viewer_script(), error)) {
    print_failure("FILE_NOT_WRITABLE", not_writable(error));
    return 1;
  }
  if(!o.quiet) {
    std::printf("serve it with: python3 -m http.server -d %s  (then open http://localhost:8000/)\n", g.dir.c_str());
  }
  std::printf("%s\n", g.path("index.html").c_str());
  return code;
}

} // namespace

std::function<int()> add_gallery_command(CLI::App& app)
{
  CLI::App* sub = app.add_subcommand("gallery", "regenerate the paper's figures into a folder with a web page");
  sub->footer(std::string(gallery_description) + "\n\n" + gallery_footer);
  auto o = std::make_shared<Gallery_options>();
  sub->add_option("-o,--output", o->output, "the output folder (created if missing)")->required()->type_name("DIR");
  sub->add_option("--corpus", o->corpus, "the mesh corpus (default ../shared/meshes where it exists)")->type_name("DIR");
  sub->add_option("--data", o->data, "the bundled meshes (default the source tree's examples/Ricci_flow/data)")->type_name("DIR");
  sub->add_option("--three", o->three, "the three.js package (default node_modules/three)")->type_name("DIR");
  sub->add_flag("--quick", o->quick, "small meshes and few frames (seconds; what the tests run)");
  sub->add_flag("--quiet", o->quiet, "no progress; the page's path is still printed");
  return [o, sub]() -> int {
    if(o->output.empty()) throw CLI::ValidationError("-o needs a non-empty name");
    return run_gallery(*o);
  };
}

} // namespace ricci_flow_cli
