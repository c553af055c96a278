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
#include <CGAL/Ricci_flow/uniformize_sphere.h>
#include <CGAL/Ricci_flow/uniformize_torus.h>
#include <CGAL/Ricci_flow/visual_quantities.h>
#include <CGAL/Ricci_flow/IO/write_glb.h>
#include <CGAL/Ricci_flow/IO/write_png.h>
#include <CGAL/Ricci_flow/IO/write_svg.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <map>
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
  "package can make: 3 and 6 (a genus-0 surface mapped onto the sphere, its shading carried over), 4\n"
  "(curvature diffusion along the flow to the flat disk), 5 and 9d (the curvature flow as an\n"
  "image-based flow visualization texture), 7 (a torus of revolution, conformal against skewed\n"
  "checkerboard, with tau), 8 and 9a-b (equipotential and gradient lines), 10-13 (a conformal\n"
  "deformation to a convex cap with the checkerboard), from the bundled meshes and meshes made\n"
  "here (and, without --quick, corpus meshes, a face and the brain, where ../shared/meshes or\n"
  "--corpus holds them). Each figure's files go to DIR/<figure>/; DIR/index.html shows them all:\n"
  "the 2D figures inline, the 3D ones (glTF binary files) in a viewer that plays their\n"
  "animations, with three.js copied from node_modules/three into DIR/vendor/. Figure 1\n"
  "(genus 2: the hyperbolic flow) is listed as not yet available.";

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
  std::string view;     // 3D: "" (along the mean normal), "oblique" (45 degrees off it), "front" (along +z, y up:
                        // closed surfaces, whose mean normal is 0) or "tilted" (50 degrees from +z towards -y)
  std::string lighting; // 3D: "" (the viewer's lights) or "none" (the colours as they are: baked shading)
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
  Run_paths input;
  input.input = path;
  const RF::Status s = read_disk(input, d.in, message);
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

// figures 3 and 6, and 7: closed surfaces ---------------------------------------------------------------

/// a closed surface, read from a file or made here, with its intrinsic triangulation
struct Closed
{
  std::string name;
  Mesh_input mesh;
  RF::Input_report check;
  Itr itr;
  std::vector<P3> positions; // per intrinsic vertex
};

/// checks `c.mesh` (one component, no boundary, unreferenced vertices allowed) and builds its
/// intrinsic triangulation and positions; `OK` or the refusal with its message
RF::Status check_closed(Closed& c, int genus, std::string& message)
{
  RF::Input_check_options options;
  options.allow_isolated_vertices = true;
  options.allow_multiple_components = false;
  c.check = RF::make_intrinsic_triangulation(c.mesh.soup, c.itr, options);
  if(!c.check) { message = c.check.message; return c.check.status; }
  if(c.check.boundary_loops != 0 || c.check.genus != genus) {
    message = std::string(RF::status_message(RF::Status::WRONG_TOPOLOGY)) + " (a closed surface of genus " + std::to_string(genus) +
              " is needed: " + std::to_string(c.check.boundary_loops) + " boundary loops, genus " + std::to_string(c.check.genus) + ")";
    return RF::Status::WRONG_TOPOLOGY;
  }
  c.positions.resize(c.itr.number_of_vertices());
  for(Index v = 0; v < Index(c.positions.size()); ++v) c.positions[v] = c.mesh.soup.points[c.itr.input_vertex(v)];
  return RF::Status::OK;
}

/// `c.mesh` from the points and triangles made here
void set_soup(Closed& c, const std::vector<P3>& points, const std::vector<std::array<std::size_t, 3> >& triangles)
{
  c.mesh.have_soup = true;
  c.mesh.soup.points = points;
  c.mesh.soup.polygons.clear();
  for(const auto& t : triangles) c.mesh.soup.polygons.push_back(std::vector<std::size_t>(t.begin(), t.end()));
  c.mesh.file_vertices = points.size();
  c.mesh.file_faces = triangles.size();
}

const double pi = 3.14159265358979323846;

/// a star-shaped bumpy sphere: the icosahedron subdivided `levels` times (its vertices on the unit
/// sphere, 20 4^levels faces), every vertex moved to the radius 1 + 0.2 sin(3 theta) cos(2 phi)
/// (theta the polar angle, phi the azimuth)
void bumpy_sphere(Closed& c, int levels)
{
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<P3> p = {{{-1, t, 0}}, {{1, t, 0}}, {{-1, -t, 0}}, {{1, -t, 0}}, {{0, -1, t}}, {{0, 1, t}},
                       {{0, -1, -t}}, {{0, 1, -t}}, {{t, 0, -1}}, {{t, 0, 1}}, {{-t, 0, -1}}, {{-t, 0, 1}}};
  std::vector<std::array<std::size_t, 3> > f = {{{0, 11, 5}}, {{0, 5, 1}}, {{0, 1, 7}}, {{0, 7, 10}}, {{0, 10, 11}}, {{1, 5, 9}}, {{5, 11, 4}},
                                                {{11, 10, 2}}, {{10, 7, 6}}, {{7, 1, 8}}, {{3, 9, 4}}, {{3, 4, 2}}, {{3, 2, 6}}, {{3, 6, 8}},
                                                {{3, 8, 9}}, {{4, 9, 5}}, {{2, 4, 11}}, {{6, 2, 10}}, {{8, 6, 7}}, {{9, 8, 1}}};
  auto unit = [](P3 q) { const double l = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]); for(double& x : q) x /= l; return q; };
  for(P3& q : p) q = unit(q);
  for(int level = 0; level < levels; ++level) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> middle;
    auto mid = [&](std::size_t a, std::size_t b) {
      const std::pair<std::size_t, std::size_t> key((std::min)(a, b), (std::max)(a, b));
      const auto it = middle.find(key);
      if(it != middle.end()) return it->second;
      p.push_back(unit(P3{{p[a][0] + p[b][0], p[a][1] + p[b][1], p[a][2] + p[b][2]}}));
      middle[key] = p.size() - 1;
      return p.size() - 1;
    };
    std::vector<std::array<std::size_t, 3> > g;
    for(const auto& x : f) {
      const std::size_t ab = mid(x[0], x[1]), bc = mid(x[1], x[2]), ca = mid(x[2], x[0]);
      g.push_back({{x[0], ab, ca}});
      g.push_back({{x[1], bc, ab}});
      g.push_back({{x[2], ca, bc}});
      g.push_back({{ab, bc, ca}});
    }
    f.swap(g);
  }
  for(P3& q : p) {
    const double theta = std::acos((std::max)(-1.0, (std::min)(1.0, q[2]))), phi = std::atan2(q[1], q[0]);
    const double r = 1 + 0.2 * std::sin(3 * theta) * std::cos(2 * phi);
    for(double& x : q) x *= r;
  }
  c.name = "bumpy sphere";
  set_soup(c, p, f);
}

/// a torus of revolution about the z axis (radii `R` and `r`): `nu` steps around the axis, `nv`
/// around the tube, 2 nu nv faces
void torus_of_revolution(Closed& c, double R, double r, std::size_t nu, std::size_t nv)
{
  std::vector<P3> p;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      const double a = 2 * pi * double(i) / double(nu), b = 2 * pi * double(j) / double(nv);
      p.push_back(P3{{(R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b)}});
    }
  auto id = [&](std::size_t i, std::size_t j) { return (i % nu) * nv + (j % nv); };
  std::vector<std::array<std::size_t, 3> > f;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      f.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      f.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  c.name = "torus (R, r) = (" + number(R) + ", " + number(r) + ")";
  set_soup(c, p, f);
}

/// per vertex, the unit normal (the sum of the area vectors of the incident faces)
std::vector<P3> vertex_normals(const Itr& itr, const std::vector<P3>& x)
{
  std::vector<P3> n(itr.number_of_vertices(), P3{{0.0, 0.0, 0.0}});
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f) {
    const P3& a = x[itr.origin(3 * f)];
    const P3& b = x[itr.origin(3 * f + 1)];
    const P3& c = x[itr.origin(3 * f + 2)];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double w[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    for(int k = 0; k < 3; ++k)
      for(int i = 0; i < 3; ++i) n[itr.origin(3 * f + Index(k))][std::size_t(i)] += w[i];
  }
  for(P3& m : n) {
    const double l = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    for(double& y : m) y = l > 0 ? y / l : 0;
  }
  return n;
}

/// an orthographic picture (`size` pixels high, the view along -z with y up, a depth buffer) of
/// the triangles `faces` over the points `x` with the vertex colours `colour` (interpolated), the
/// points' bounding square filling the picture
RF::Image orthographic_picture(const Itr& itr, const std::vector<P3>& x, const std::vector<RF::Rgb8>& colour, std::size_t size)
{
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for(const P3& p : x) for(int k = 0; k < 2; ++k) { lo[k] = (std::min)(lo[k], p[k]); hi[k] = (std::max)(hi[k], p[k]); }
  const double side = 1.06 * (std::max)(hi[0] - lo[0], hi[1] - lo[1]), s = side > 0 ? double(size) / side : 1;
  const double cx = 0.5 * (lo[0] + hi[0]), cy = 0.5 * (lo[1] + hi[1]);
  RF::Image im(size, size);
  std::vector<double> depth(size * size, -1e300);
  for(Index t = 0; t < Index(itr.number_of_faces()); ++t) {
    double px[3], py[3], pz[3];
    for(int k = 0; k < 3; ++k) {
      const P3& p = x[itr.origin(3 * t + Index(k))];
      px[k] = 0.5 * double(size) + s * (p[0] - cx);
      py[k] = 0.5 * double(size) - s * (p[1] - cy);
      pz[k] = p[2];
    }
    const double det = (px[1] - px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (py[1] - py[0]);
    if(!(std::abs(det) > 1e-12)) continue;
    const long x0 = (std::max)(0L, long(std::floor((std::min)({px[0], px[1], px[2]})))),
               x1 = (std::min)(long(size) - 1, long(std::ceil((std::max)({px[0], px[1], px[2]})))),
               y0 = (std::max)(0L, long(std::floor((std::min)({py[0], py[1], py[2]})))),
               y1 = (std::min)(long(size) - 1, long(std::ceil((std::max)({py[0], py[1], py[2]}))));
    for(long yy = y0; yy <= y1; ++yy)
      for(long xx = x0; xx <= x1; ++xx) {
        const double qx = double(xx) + 0.5, qy = double(yy) + 0.5;
        const double b1 = ((qx - px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (qy - py[0])) / det;
        const double b2 = ((px[1] - px[0]) * (qy - py[0]) - (qx - px[0]) * (py[1] - py[0])) / det, b0 = 1 - b1 - b2;
        if(b0 < 0 || b1 < 0 || b2 < 0) continue;
        const double z = b0 * pz[0] + b1 * pz[1] + b2 * pz[2];
        double& d = depth[std::size_t(yy) * size + std::size_t(xx)];
        if(z <= d) continue;
        d = z;
        RF::Rgb8 c;
        for(int k = 0; k < 3; ++k)
          c[std::size_t(k)] = (unsigned char)(std::lround(b0 * colour[itr.origin(3 * t)][std::size_t(k)] + b1 * colour[itr.origin(3 * t + 1)][std::size_t(k)] +
                                                          b2 * colour[itr.origin(3 * t + 2)][std::size_t(k)]));
        im.set(std::size_t(xx), std::size_t(yy), c);
      }
  }
  return im;
}

bool figure_3(Gallery& g, Figure& f, Closed& c)
{
  const Itr& itr = c.itr;
  const std::size_t n = itr.number_of_vertices();
  RF::Flow_settings st;
  st.edge_flips = true;
  const RF::Sphere_uniformization_result r = RF::uniformize_sphere(itr, st, RF::Flow_callbacks(), &c.positions);
  if(interrupt_requested()) { f.message = interrupt_message(); return false; }
  if(!r || r.positions.size() != n) { f.message = "the sphere map failed: " + r.message; return false; }
  if(!r.injective) { f.message = "the sphere map is not injective (" + std::to_string(r.inverted_faces) + " faces inverted)"; return false; }

  // the input's own shading: Lambert from its vertex normals under a light fixed in space (from
  // the upper left front), baked as vertex colours, which the sphere keeps
  const std::vector<P3> normal = vertex_normals(itr, c.positions);
  const double L[3] = {-0.45, 0.55, 0.70}, ll = std::sqrt(L[0] * L[0] + L[1] * L[1] + L[2] * L[2]);
  std::vector<RF::Rgb8> shade(n);
  for(Index v = 0; v < Index(n); ++v) {
    const double d = (normal[v][0] * L[0] + normal[v][1] * L[1] + normal[v][2] * L[2]) / ll;
    const double s = 0.12 + 0.88 * (std::max)(0.0, d);
    const double albedo[3] = {240, 205, 150};
    for(int k = 0; k < 3; ++k) shade[v][std::size_t(k)] = (unsigned char)(std::lround((std::min)(255.0, albedo[k] * s)));
  }
  // the input moved and scaled to its centroid and an RMS radius of 1, the size of the sphere
  P3 m{{0.0, 0.0, 0.0}};
  for(const P3& p : c.positions) for(int k = 0; k < 3; ++k) m[k] += p[k] / double(n);
  double rms = 0;
  for(const P3& p : c.positions) rms += ((p[0] - m[0]) * (p[0] - m[0]) + (p[1] - m[1]) * (p[1] - m[1]) + (p[2] - m[2]) * (p[2] - m[2])) / double(n);
  rms = std::sqrt(rms);
  std::vector<P3> surface(n);
  for(Index v = 0; v < Index(n); ++v)
    for(int k = 0; k < 3; ++k) surface[v][k] = (c.positions[v][k] - m[k]) / (rms > 0 ? rms : 1);

  // the sphere turned to fit the surface best (the rotation of least squares, Kabsch: the
  // principal axes leave their signs open, and the morph should not turn the surface inside out)
  std::vector<P3> sphere = r.positions;
  {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    for(Index v = 0; v < Index(n); ++v)
      for(int a = 0; a < 3; ++a)
        for(int b = 0; b < 3; ++b) H(a, b) += r.positions[v][a] * surface[v][b];
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
    const Eigen::Matrix3d Q = svd.matrixV() * D * svd.matrixU().transpose();
    for(Index v = 0; v < Index(n); ++v) {
      const Eigen::Vector3d y = Q * Eigen::Vector3d(r.positions[v][0], r.positions[v][1], r.positions[v][2]);
      sphere[v] = P3{{y[0], y[1], y[2]}};
    }
  }
  // one mesh over the intrinsic vertices and the input faces: the surface, held, then morphed
  // onto the unit sphere (the last frame)
  RF::IO::Glb_mesh glb;
  glb.name = c.name + " to the sphere";
  glb.positions = surface;
  for(Index t = 0; t < Index(itr.number_of_faces()); ++t)
    glb.triangles.push_back({{std::size_t(itr.origin(3 * t)), std::size_t(itr.origin(3 * t + 1)), std::size_t(itr.origin(3 * t + 2))}});
  glb.colors = shade;
  glb.frame_positions = {surface, surface, sphere};
  glb.seconds_per_frame = 1.5;
  if(!g.write_glb(f, "fig3/sphere_map.glb", glb)) return false;
  // the still: the surface and the sphere seen from +z, the colours as they are
  if(!g.write_png(f, "fig3/surface_and_sphere.png",
                  side_by_side({orthographic_picture(itr, surface, shade, 360), orthographic_picture(itr, sphere, shade, 360)}, 16)))
    return false;

  f.panels.push_back(Panel{"fig3_surface", "3d", "fig3/sphere_map.glb",
                           "the surface with its own shading (Lambert, a light fixed in space, baked into the vertex colours)", 0});
  f.panels.back().view = "front";
  f.panels.back().lighting = "none";
  f.panels.push_back(Panel{"fig3_sphere", "3d", "fig3/sphere_map.glb",
                           "the conformal map onto the unit sphere, the shading carried over (the end of the animation)", 2 * glb.seconds_per_frame});
  f.panels.back().view = "front";
  f.panels.back().lighting = "none";
  f.panels.push_back(Panel{"fig3_still", "image", "fig3/surface_and_sphere.png",
                           "the same, drawn by the program: the surface and the sphere seen from +z (orthographic)", 0});
  f.text = "uniformize_sphere() of " + c.name + " (" + std::to_string(n) + " vertices, " + std::to_string(itr.number_of_faces()) +
           " faces): a vertex sent to infinity, the rest flattened by the vertex-scaling flow with flips (" +
           std::to_string(r.flow.iterations) + " Newton steps, " + std::to_string(r.flow.flips) + " flips), the inverse stereographic "
           "projection, the Moebius normalisation (|centre| = " + number(r.mobius_residual, 2) + ") and the principal axes of the input, "
           "then the rotation that fits the sphere to the surface best; "
           "no face inverted, covering degree " + number(r.covering_degree, 12) + ". The colours are the input's Lambert shading, "
           "drawn without the viewer's lights: on the sphere they show where the bumps and hollows of the surface went. The "
           "animation morphs the surface (moved to its centroid, RMS radius 1) onto the sphere.";
  return true;
}

/// the nearest integers (a', b') to (a, b) with a' + b' even (a checkerboard's translations)
std::pair<long, long> nearest_even_pair(double a, double b, double& error)
{
  long ia = std::lround(a), ib = std::lround(b);
  if(((ia + ib) % 2 + 2) % 2 != 0) {
    const double ea = std::abs(a - double(ia)), eb = std::abs(b - double(ib));
    if(0.5 - ea < 0.5 - eb) ia += a > double(ia) ? 1 : -1; // (the one nearer its half moves)
    else ib += b > double(ib) ? 1 : -1;
  }
  error = std::abs(a - double(ia)) + std::abs(b - double(ib));
  return std::make_pair(ia, ib);
}

/// one checkerboard of the torus: texture coordinates per corner, its picture, its distortion
struct Torus_texture
{
  std::vector<P2> corner_uv;     // per corner of the triangulation, in the unit square
  std::size_t squares = 0;       // of the image, per side
  RF::Texture_distortion distortion;
};

bool figure_7(Gallery& g, Figure& f, Closed& c, double R, double r_tube)
{
  const Itr& itr = c.itr;
  RF::Flow_settings st;
  st.edge_flips = true;
  const RF::Torus_uniformization_result t = RF::uniformize_torus(itr, st);
  if(interrupt_requested()) { f.message = interrupt_message(); return false; }
  if(!t || t.input_corner_uv.size() != itr.number_of_halfedges()) { f.message = "the flat torus failed: " + t.message; return false; }

  // the layout turned so that the first period is along the u axis, and a square size that fits
  // both periods with whole squares (the first exactly, the second as nearly as an even number
  // of 6..24 squares along the first allows), so that the checkerboard meets itself across the
  // seams (a translation by (a, b) squares with a + b even keeps the colours)
  typedef std::complex<double> C;
  const C w1 = t.periods[0], w2 = t.periods[1], turn = std::conj(w1) / std::abs(w1), v2 = w2 * turn;
  std::size_t best_n = 0;
  double best = 1e300;
  std::pair<long, long> best_pair(0, 0);
  for(std::size_t n = 6; n <= 24; n += 2) {
    const double cell = std::abs(w1) / double(n);
    double e = 0;
    const std::pair<long, long> q = nearest_even_pair(v2.real() / cell, v2.imag() / cell, e);
    if(e < best - 1e-9) { best = e; best_n = n; best_pair = q; }
  }
  const double cell = std::abs(w1) / double(best_n);
  // the skewed map: the same layout sheared, (u, v) -> (u + s v, v), s near 0.6 and such that
  // the second period still takes whole squares
  const double k0 = (v2.real() + 0.6 * v2.imag()) / cell;
  long k = std::lround(k0);
  if(((k + best_pair.second) % 2 + 2) % 2 != 0) k += k0 > double(k) ? 1 : -1;
  const double shear = (double(k) * cell - v2.real()) / v2.imag();

  auto texture = [&](double s) {
    Torus_texture x;
    std::vector<P2> p(itr.number_of_halfedges());
    for(Index h = 0; h < Index(p.size()); ++h) {
      const C z = (C(t.input_corner_uv[h][0], t.input_corner_uv[h][1]) - C(t.input_corner_uv[0][0], t.input_corner_uv[0][1])) * turn;
      p[h] = P2{{z.real() + s * z.imag(), z.imag()}};
    }
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for(const P2& q : p) for(int i = 0; i < 2; ++i) { lo[i] = (std::min)(lo[i], q[i]); hi[i] = (std::max)(hi[i], q[i]); }
    for(int i = 0; i < 2; ++i) lo[i] = cell * std::floor(lo[i] / cell); // (a corner of a square)
    x.squares = std::size_t(std::ceil((std::max)(hi[0] - lo[0], hi[1] - lo[1]) / cell - 1e-9));
    if(x.squares % 2 == 1) ++x.squares; // (the image's bottom left square is dark: an even count keeps the parity)
    const double side = double(x.squares) * cell;
    x.corner_uv.resize(p.size());
    for(std::size_t h = 0; h < p.size(); ++h) x.corner_uv[h] = P2{{(p[h][0] - lo[0]) / side, (p[h][1] - lo[1]) / side}};
    x.distortion = RF::texture_distortion(itr, c.positions, x.corner_uv);
    return x;
  };
  const Torus_texture tex[2] = {texture(0), texture(shear)};
  const char* names[2] = {"conformal", "skewed"};
  for(int which = 0; which < 2; ++which) {
    const Torus_texture& x = tex[which];
    const RF::Image im = RF::checkerboard_image(1024, x.squares);
    const std::string stem = std::string("fig7/torus_") + names[which];
    if(!g.write_png(f, stem + "_texture.png", im)) return false;
    // the mesh: one vertex per (vertex, texture point) pair: the vertices on the seams are split
    RF::IO::Glb_mesh m;
    m.name = c.name + " " + names[which] + " checkerboard";
    std::map<std::pair<Index, std::pair<double, double> >, std::size_t> id;
    for(Index t3 = 0; t3 < Index(itr.number_of_faces()); ++t3) {
      std::array<std::size_t, 3> tri;
      for(int j = 0; j < 3; ++j) {
        const Index h = 3 * t3 + Index(j), v = itr.origin(h);
        const auto key = std::make_pair(v, std::make_pair(x.corner_uv[h][0], x.corner_uv[h][1]));
        const auto it = id.find(key);
        if(it != id.end()) tri[std::size_t(j)] = it->second;
        else {
          id[key] = m.positions.size();
          tri[std::size_t(j)] = m.positions.size();
          m.positions.push_back(c.positions[v]);
          m.uvs.push_back(x.corner_uv[h]);
        }
      }
      m.triangles.push_back(tri);
    }
    if(!RF::IO::encode_png(im, m.texture_png)) { f.message = "the texture could not be encoded"; return false; }
    if(!g.write_glb(f, stem + ".glb", m)) return false;
    // the fundamental domain in the texture: the checkerboard where the domain covers it
    const std::size_t side = 480;
    const RF::Image board = RF::checkerboard_image(side, x.squares);
    const RF::Texture_raster raster = RF::rasterize_texture(itr, x.corner_uv, side, side);
    std::size_t x0 = side, x1 = 0, y0 = side, y1 = 0; // (the picture cropped to the domain, 4 pixels around it)
    for(std::size_t i = 0; i < raster.face.size(); ++i)
      if(raster.face[i] != Itr::null()) {
        x0 = (std::min)(x0, i % side); x1 = (std::max)(x1, i % side);
        y0 = (std::min)(y0, i / side); y1 = (std::max)(y1, i / side);
      }
    if(x0 > x1 || y0 > y1) { f.message = "the fundamental domain covers no pixel of its texture"; return false; }
    x0 = x0 >= 4 ? x0 - 4 : 0; y0 = y0 >= 4 ? y0 - 4 : 0;
    x1 = (std::min)(side - 1, x1 + 4); y1 = (std::min)(side - 1, y1 + 4);
    RF::Image domain(x1 - x0 + 1, y1 - y0 + 1, RF::Rgb8{{255, 255, 255}});
    for(std::size_t i = 0; i < raster.face.size(); ++i)
      if(raster.face[i] != Itr::null() && i % side >= x0 && i % side <= x1 && i / side >= y0 && i / side <= y1)
        domain.set(i % side - x0, i / side - y0, board.at(i % side, i / side));
    if(!g.write_png(f, stem + "_domain.png", domain)) return false;
  }
  // the statistics, for the page and the tests: one row per texture
  const C exact(0, std::sqrt(R * R - r_tube * r_tube) / r_tube);
  const double expected = std::pow((std::sqrt(shear * shear + 4) + std::abs(shear)) / 2, 2);
  std::string csv = "texture,shear,squares,mean_aspect_ratio,median_aspect_ratio,max_aspect_ratio,mean_angle_error_degrees,"
                    "degenerate_faces,flat_aspect_ratio_of_the_shear,tau_re,tau_im,tau_reduced_re,tau_reduced_im,tau_exact_im\n";
  for(int which = 0; which < 2; ++which) {
    const RF::Texture_distortion& d = tex[which].distortion;
    const double s = which == 0 ? 0.0 : shear;
    csv += std::string(names[which]) + "," + shortest(s) + "," + std::to_string(tex[which].squares) + "," + shortest(d.mean_aspect_ratio) +
           "," + shortest(d.median_aspect_ratio) + "," + shortest(d.max_aspect_ratio) + "," + shortest(d.mean_angle_error) + "," +
           std::to_string(d.degenerate_faces) + "," + shortest(which == 0 ? 1.0 : expected) + "," + shortest(t.tau.real()) + "," +
           shortest(t.tau.imag()) + "," + shortest(t.tau_reduced.real()) + "," + shortest(t.tau_reduced.imag()) + "," +
           shortest(exact.imag()) + "\n";
  }
  std::string error;
  if(!write_text_file(g.path("fig7/checkerboard_statistics.csv"), csv, error)) { f.message = not_writable(error); return false; }
  f.files.push_back("fig7/checkerboard_statistics.csv");

  const RF::Texture_distortion& a = tex[0].distortion;
  const RF::Texture_distortion& b = tex[1].distortion;
  f.panels.push_back(Panel{"fig7_conformal", "3d", "fig7/torus_conformal.glb",
                           "conformal: the checkerboard of the flat torus's layout, its squares stay squares (mean aspect ratio " +
                           number(a.mean_aspect_ratio, 4) + ")", 0});
  f.panels.back().view = "tilted";
  f.panels.push_back(Panel{"fig7_skewed", "3d", "fig7/torus_skewed.glb",
                           "skewed: the same layout sheared by " + number(shear, 3) + ", the squares become parallelograms (mean aspect ratio " +
                           number(b.mean_aspect_ratio, 4) + ")", 0});
  f.panels.back().view = "tilted";
  f.panels.push_back(Panel{"fig7_conformal_domain", "image", "fig7/torus_conformal_domain.png",
                           "the fundamental domain in the conformal texture (" + std::to_string(tex[0].squares) + " squares a side)", 0});
  f.panels.push_back(Panel{"fig7_skewed_domain", "image", "fig7/torus_skewed_domain.png",
                           "the sheared fundamental domain in the skewed texture", 0});
  f.text = "uniformize_torus() of the " + c.name + " (" + std::to_string(itr.number_of_faces()) + " faces): the flat metric (vertex "
           "scaling with flips, " + std::to_string(t.flow.iterations) + " Newton steps), cut along a shortest homotopy basis and laid "
           "out as a fundamental domain; tau = " + number(t.tau.real(), 6) + " + " + number(t.tau.imag(), 6) + " i, reduced " +
           number(t.tau_reduced.real(), 6) + " + " + number(t.tau_reduced.imag(), 6) + " i (exact for a torus of revolution: i sqrt(R^2 - r^2) / r = " +
           number(exact.imag(), 6) + " i). The checkerboard's squares fit both periods (up to " + number(best, 2) + " square across "
           "the second seam). Aspect ratio sigma_max / sigma_min of the texture map per face (area-weighted, texture_distortion()): "
           "conformal mean " + number(a.mean_aspect_ratio, 4) + ", median " + number(a.median_aspect_ratio, 4) + ", max " +
           number(a.max_aspect_ratio, 4) + ", mean angle error " + number(a.mean_angle_error, 2) + " deg; skewed (shear " +
           number(shear, 3) + ", " + number(expected, 4) + " on a flat surface) mean " + number(b.mean_aspect_ratio, 4) + ", median " +
           number(b.median_aspect_ratio, 4) + ", max " + number(b.max_aspect_ratio, 4) + ", mean angle error " +
           number(b.mean_angle_error, 2) + " deg.";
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
          h += "<div class=\"viewer\" data-glb=\"" + p.file + "\" data-still=\"" + number(p.still, 6) + "\" data-view=\"" + p.view + "\"" +
               (p.lighting.empty() ? std::string() : " data-lighting=\"" + p.lighting + "\"") + "></div>";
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
       "<li>Figure 1: a genus 2 surface in the hyperbolic disk with its fundamental domain</li>\n"
       "<li>Figure 9c: a genus 0 surface with three boundaries mapped to a circle domain</li>\n"
       "<li>Figure 11: the visual proof of the Poincar&eacute;-Koebe theorem (two convex caps glued)</li>\n"
       "</ul>\n<p>Genus &gt;= 2 needs the hyperbolic flow, and figures 9c and 11 the circle-domain layout, which are not in "
       "this version. Figure 2 (the circle packing metric of one triangle) is a diagram.</p>\n</section>\n";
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
  for(const char* sub : {"fig3", "fig4", "fig5", "fig7", "fig8", "fig9", "fig10"})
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
  // the closed surfaces: a bumpy sphere made here (quick) or the corpus brain (the paper's figure 6),
  // else the corpus's Stanford bunny, which uniformize_sphere() maps injectively (spot, armadillo
  // and sphere966 end with TRIANGLE_INEQUALITY_VIOLATED); a torus of revolution made here
  std::string sphere = "generated bumpy sphere";
  if(!o.quick && !corpus.empty()) {
    if(file_exists(corpus + "/genus0/brain.obj")) sphere = corpus + "/genus0/brain.obj";
    else if(file_exists(corpus + "/genus0/cgal_bunny00.off")) sphere = corpus + "/genus0/cgal_bunny00.off";
  }
  const double torus_R = 2, torus_r = 1;
  const std::size_t torus_nu = o.quick ? 96 : 160, torus_nv = o.quick ? 36 : 60;
  const std::string torus = "generated torus of revolution (R, r) = (2, 1), " + std::to_string(2 * torus_nu * torus_nv) + " faces";
  if(!o.quiet) {
    std::printf("ricci_flow gallery: %s figures into %s (meshes from %s%s)\n", o.quick ? "quick" : "full", g.dir.c_str(), data.c_str(),
                face != surface ? (", " + corpus).c_str() : "");
    std::fflush(stdout);
  }

  struct Job { const char* id; const char* paper; const char* title; int which; std::string mesh; };
  const std::vector<Job> jobs = {
    {"fig3", "3, 6", "a genus 0 surface mapped to the sphere, with its shading carried over", 3, sphere},
    {"fig4", "4", "curvature diffusion", 4, surface},
    {"fig5", "5, 9d", "the curvature flow as a texture (image-based flow visualization)", 5, face},
    {"fig7", "7", "a torus: conformal against skewed checkerboard", 7, torus},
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
    else if(j.which == 3 || j.which == 7) {
      Closed c;
      std::string message;
      RF::Status s = RF::Status::OK;
      if(j.which == 7) torus_of_revolution(c, torus_R, torus_r, torus_nu, torus_nv);
      else if(j.mesh == "generated bumpy sphere") bumpy_sphere(c, o.quick ? 3 : 4);
      else {
        c.name = stem_of(j.mesh);
        s = read_mesh_file(j.mesh, c.mesh, message);
      }
      if(s == RF::Status::OK) s = check_closed(c, j.which == 3 ? 0 : 1, message);
      if(s != RF::Status::OK) f.message = c.name + ": " + message;
      else if(j.which == 3) f.ok = figure_3(g, f, c);
      else f.ok = figure_7(g, f, c, torus_R, torus_r);
      if(!f.ok && j.which == 3 && j.mesh != "generated bumpy sphere" && !interrupt_requested()) {
        // the corpus mesh failed: the bumpy sphere instead, saying why
        const std::string why = f.message;
        Closed b;
        bumpy_sphere(b, 4);
        f.files.clear();
        f.panels.clear();
        f.message.clear();
        if(check_closed(b, 0, message) != RF::Status::OK) f.message = b.name + ": " + message;
        else f.ok = figure_3(g, f, b);
        f.mesh = "generated bumpy sphere (" + stem_of(j.mesh) + ": " + why + ")";
      }
    }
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
