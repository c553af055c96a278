// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers
//
// disk.cpp: `ricci_flow disk INPUT [options]`, the flat conformal map of a topological disk by
// vertex-scaling Ricci flow (free boundary, the discrete Riemann map onto the disk, a polygon
// with given corner angles, prescribed u on part of the boundary, cones), written as a textured
// OBJ file with a JSON report (also on failure).

#include "program.h"
#include "visual_outputs.h"

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace ricci_flow_cli {
namespace {

const char* const disk_description =
  "Flat conformal map of a topological disk (one component, one boundary loop, genus 0) by\n"
  "vertex-scaling Ricci flow, written as a textured OBJ file (the input's vertices and faces, the\n"
  "map as vt) and a JSON report (also on failure). INPUT: OFF (ASCII or binary), OBJ, PLY or STL,\n"
  "optionally gzip-compressed (.gz), or a format of CGAL's reader (.ts).";

const char* const disk_footer =
  "Missing directories of OUT.obj and REPORT.json are created; neither may be the input file.\n"
  "Ctrl-C (SIGINT) or SIGTERM stops the flow: status INTERRUPTED, the report is written, no OBJ.\n"
  "exit codes: 0 success, 1 input refused or flow/layout failed (the report says why),\n"
  "            2 usage error";

// ------------------------------------------------------------------------------------------------
// options

struct Disk_options
{
  std::string boundary = "free";
  std::string cones_file;
  std::string corners_file;
  std::string scale_file;
  std::string solver = "newton";
  // (the library's defaults, from their one place, RF::Flow_settings)
  double tolerance = RF::Flow_settings().accuracy;
  std::size_t max_iterations = RF::Flow_settings().number_of_iterations;
  double time_step = RF::Flow_settings().time_step;
  double max_seconds = RF::Flow_settings().maximum_running_time;
  bool flips = true;
  bool flips_given = false;            // --flips was on the command line
  std::string scheme = "vertex-scaling";
  bool subdivision = false;
  bool dynamic_flips = false;          // --dynamic-flips (inversive, virtual)
  bool boundary_flips = false;
  bool self_folded = true;             // --self-folded on|off
  std::string precision = "double";    // --precision double|quad
  double mollify = RF::Flow_settings().mollification;
  bool repair = false;
  bool reject_unreferenced = false;
  std::string texture;                 // --texture checker|ibfv (empty: none)
  std::string svg;                     // --svg FILE (empty: none)
};

// cones, corners and scale files: 'VERTEX_INDEX VALUE' per vertex

struct Vertex_value
{
  RF::Intrinsic_triangulation::Index vertex; // intrinsic
  std::size_t input_vertex;
  double value;
  std::string text;                          // the value as written
  std::size_t line;
};

/// reads a file of 'VERTEX_INDEX VALUE' lines ('#' comments, blank lines ignored) naming distinct
/// vertices used by faces, all on the boundary (`on_boundary`) or all interior; `what` names the
/// file in messages ("cones", "corners", "scale"), `value_name` the second field. Returns OK or
/// INVALID_PARAMETER / FILE_NOT_READABLE with a message naming the line; the values themselves are
/// checked by the caller.
RF::Status read_vertex_values(const Run_paths& paths, const std::string& what, const char* value_name, bool on_boundary,
                              const std::string& filename, const Mesh_input& mesh,
                              const RF::Intrinsic_triangulation& itr, std::vector<Vertex_value>& values,
                              std::string& message)
{
  typedef RF::Intrinsic_triangulation::Index Index;
  values.clear();
  const std::unique_ptr<std::istream> stream = open_input_text(paths, filename);
  if(!stream) {
    message = std::string(RF::status_message(RF::Status::FILE_NOT_READABLE)) + " (" + what + " file '" + filename + "')";
    return RF::Status::FILE_NOT_READABLE;
  }
  auto invalid = [&](std::size_t line, const std::string& detail) {
    message = std::string(RF::status_message(RF::Status::INVALID_PARAMETER)) + " (" + what + " file '" + filename +
              "' line " + std::to_string(line) + ": " + detail + ")";
    return RF::Status::INVALID_PARAMETER;
  };
  // (vertex indices are those of the file; with --repair's merge, several can name one vertex)
  const std::size_t file_vertices = mesh.output_soup().points.size();
  std::vector<Index> intrinsic(mesh.soup.points.size(), RF::Intrinsic_triangulation::null());
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) intrinsic[itr.input_vertex(v)] = v;
  std::vector<std::size_t> seen_on_line(mesh.soup.points.size(), 0);
  std::string text;
  std::size_t line = 0;
  std::istream& in = *stream;
  while(std::getline(in, text)) {
    ++line;
    const std::size_t hash = text.find('#');
    if(hash != std::string::npos) text.resize(hash);
    std::istringstream tokens(text);
    std::vector<std::string> tok;
    std::string t;
    while(tokens >> t) tok.push_back(t);
    if(tok.empty()) continue;
    if(tok.size() != 2)
      return invalid(line, std::string("expected 'VERTEX_INDEX ") + value_name + "', found " + std::to_string(tok.size()) + " fields");
    std::size_t vi = 0;
    {
      const std::string& w = tok[0];
      bool ok = !w.empty() && w.size() <= 18;
      for(char c : w) ok = ok && c >= '0' && c <= '9';
      if(!ok) return invalid(line, "'" + w + "' is not a vertex index (a non-negative integer)");
      for(char c : w) vi = 10 * vi + std::size_t(c - '0');
    }
    double x = 0;
    {
      const std::string& w = tok[1];
      char* end = nullptr;
      x = std::strtod(w.c_str(), &end);
      if(end == w.c_str() || *end != '\0')
        return invalid(line, "'" + w + "' is not a number");
    }
    if(vi >= file_vertices)
      return invalid(line, "vertex " + std::to_string(vi) + " does not exist (the mesh has " +
                           std::to_string(file_vertices) + " vertices)");
    const std::size_t si = mesh.soup_vertex_of(vi);
    if(intrinsic[si] == RF::Intrinsic_triangulation::null())
      return invalid(line, "vertex " + std::to_string(vi) + " is not used by any face");
    if(on_boundary && !itr.is_boundary_vertex(intrinsic[si]))
      return invalid(line, "vertex " + std::to_string(vi) + " is not on the boundary (" + what + " must be boundary vertices)");
    if(!on_boundary && itr.is_boundary_vertex(intrinsic[si]))
      return invalid(line, "vertex " + std::to_string(vi) + " is on the boundary (" + what + " must be interior vertices)");
    if(seen_on_line[si] != 0)
      return invalid(line, "vertex " + std::to_string(vi) + " is listed twice (also line " + std::to_string(seen_on_line[si]) + ")");
    seen_on_line[si] = line;
    values.push_back(Vertex_value{intrinsic[si], vi, x, tok[1], line});
  }
  if(in.bad()) {
    message = std::string(RF::status_message(RF::Status::FILE_NOT_READABLE)) + " (" + what + " file '" + filename + "': read error)";
    return RF::Status::FILE_NOT_READABLE;
  }
  return RF::Status::OK;
}

/// reads and validates the cones file ('VERTEX_INDEX CURVATURE' per interior vertex) against the
/// triangulation; fills the interior curvature per intrinsic vertex. Returns OK or the status,
/// with a message naming the line.
RF::Status read_cones(const Run_paths& paths, const std::string& filename, const Mesh_input& in,
                      const RF::Intrinsic_triangulation& itr, std::vector<double>& interior,
                      std::size_t& cone_count, std::string& message)
{
  const double two_pi = 2 * RF::internal::pi;
  cone_count = 0;
  std::vector<Vertex_value> values;
  const RF::Status st = read_vertex_values(paths, "cones", "CURVATURE", false, filename, in, itr, values, message);
  if(st != RF::Status::OK) return st;
  interior.assign(itr.number_of_vertices(), 0.0);
  for(const Vertex_value& b : values) {
    if(!std::isfinite(b.value) || !(b.value < two_pi)) {
      message = std::string(RF::status_message(RF::Status::TARGET_CURVATURE_OUT_OF_BOUNDS)) + " (cones file '" + filename +
                "' line " + std::to_string(b.line) + ": vertex " + std::to_string(b.input_vertex) + ": curvature " + b.text +
                " is not below 2 pi)";
      return RF::Status::TARGET_CURVATURE_OUT_OF_BOUNDS;
    }
    interior[b.vertex] = b.value;
    if(b.value != 0.0) ++cone_count;
  }
  return RF::Status::OK;
}

/// the polygon target of a corners file (angles in degrees, 0 < angle < 360)
RF::Status read_corners(const Run_paths& paths, const std::string& filename, const Mesh_input& in, const RF::Intrinsic_triangulation& itr,
                        const std::vector<double>& interior, RF::Flow_target& target, std::string& message)
{
  std::vector<Vertex_value> values;
  const RF::Status st = read_vertex_values(paths, "corners", "ANGLE_DEGREES", true, filename, in, itr, values, message);
  if(st != RF::Status::OK) return st;
  std::vector<std::pair<RF::Intrinsic_triangulation::Index, double> > corners;
  for(const Vertex_value& b : values) {
    if(!std::isfinite(b.value) || !(b.value > 0 && b.value < 360)) {
      message = std::string(RF::status_message(RF::Status::TARGET_CURVATURE_OUT_OF_BOUNDS)) + " (corners file '" + filename +
                "' line " + std::to_string(b.line) + ": vertex " + std::to_string(b.input_vertex) + ": angle " + b.text +
                " is not between 0 and 360 degrees)";
      return RF::Status::TARGET_CURVATURE_OUT_OF_BOUNDS;
    }
    corners.emplace_back(b.vertex, b.value * (RF::internal::pi / 180));
  }
  target = RF::make_polygon_target(itr, corners, interior);
  return RF::Status::OK;
}

/// the mixed target of a scale file: u prescribed at its vertices, curvature elsewhere (0 on the
/// boundary, `interior` inside)
RF::Status read_scale(const Run_paths& paths, const std::string& filename, const Mesh_input& in, const RF::Intrinsic_triangulation& itr,
                      const std::vector<double>& interior, RF::Flow_target& target, std::string& message)
{
  std::vector<Vertex_value> values;
  const RF::Status st = read_vertex_values(paths, "scale", "U", true, filename, in, itr, values, message);
  if(st != RF::Status::OK) return st;
  std::vector<double> k(itr.number_of_vertices(), 0.0);
  for(std::size_t v = 0; v < k.size() && !interior.empty(); ++v) k[v] = interior[v];
  target = RF::make_curvature_target(itr, k);
  for(const Vertex_value& b : values) {
    if(!std::isfinite(b.value)) {
      message = std::string(RF::status_message(RF::Status::INVALID_PARAMETER)) + " (scale file '" + filename + "' line " +
                std::to_string(b.line) + ": vertex " + std::to_string(b.input_vertex) + ": u " + b.text + " is not finite)";
      return RF::Status::INVALID_PARAMETER;
    }
    target.kind[b.vertex] = RF::Flow_target::Kind::SCALE;
    target.value[b.vertex] = b.value;
  }
  return RF::Status::OK;
}

// ------------------------------------------------------------------------------------------------
// the run and its report

struct Disk_run
{
  Clock::time_point start = Clock::now();
  const Disk_options* options = nullptr;
  Run_paths paths;
  bool quiet = false;
  bool report_enabled = false;     // paths resolved: the report can be written
  std::string report_path;
  std::string output_path;

  std::string status = "OK";
  std::string message;
  Mesh_input in;
  int genus = -1;
  bool have_boundaries = false;
  std::size_t boundaries = 0;
  RF::Flow_result flow;
  bool layout_done = false;
  RF::Layout_result layout;
  std::size_t input_faces_flipped = 0;
  bool doubled = false;                // the flow ran on the symmetric double (--boundary-flips on)
  std::size_t restoring_flips = 0, stuck_edges = 0;
  std::size_t self_folded_faces = 0;   // in the final intrinsic triangulation
  std::size_t cones = 0;
  std::string subdivision_path;        // set when --subdivision was written
  std::size_t subdivision_triangles = 0, subdivision_faces_flipped = 0;
  bool output_written = false;
  Texture_files texture;               // with --texture
  bool texture_written = false;
  double uv_scale = 1;                 // with --texture: vt = uv_scale * map + uv_offset
  std::array<double, 2> uv_offset = {{0.0, 0.0}};
  bool svg_written = false;
};

/// the library's scheme of a --scheme value
RF::Conformal_scheme scheme_of(const std::string& name)
{
  if(name == "thurston") return RF::Conformal_scheme::THURSTON;
  if(name == "tangential") return RF::Conformal_scheme::TANGENTIAL;
  if(name == "inversive") return RF::Conformal_scheme::INVERSIVE_DISTANCE;
  if(name == "virtual") return RF::Conformal_scheme::VIRTUAL_RADIUS;
  return RF::Conformal_scheme::VERTEX_SCALING;
}

Json disk_report(const Disk_run& s)
{
  const Disk_options& o = *s.options;
  Json j;
  j["schema_version"] = 1;
  j["status"] = s.status;
  j["message"] = s.message;
  j["input"] = s.paths.input;
  if(s.in.have_soup) { j["vertices"] = s.in.file_vertices; j["faces"] = s.in.file_faces; }
  else { j["vertices"] = nullptr; j["faces"] = nullptr; }
  j["genus"] = s.genus >= 0 ? Json(s.genus) : Json(nullptr);
  j["boundaries"] = s.have_boundaries ? Json(s.boundaries) : Json(nullptr);
  j["scheme"] = RF::conformal_scheme_name(scheme_of(o.scheme));
  j["clamped_edges"] = s.flow.clamped_edges;
  j["initial_length_deviation"] = number_or_null(s.flow.initial_length_deviation);
  j["shifted_steps"] = s.flow.shifted_steps;
  j["warm_start"] = s.flow.warm_start;
  j["warm_start_rounds"] = s.flow.warm_start_rounds;
  j["solver"] = o.solver;
  j["boundary"] = o.boundary;
  j["iterations"] = s.flow.iterations;
  j["factorizations"] = s.flow.factorizations;
  j["linear_solves"] = s.flow.linear_solves;
  j["flips_enabled"] = o.flips;
  j["dynamic_flips"] = o.dynamic_flips;
  j["flips"] = s.flow.flips;
  j["boundary_flips"] = o.boundary_flips;
  j["doubled"] = s.doubled;
  j["restoring_flips"] = s.restoring_flips;
  j["stuck_edges"] = s.stuck_edges;
  j["self_folded_triangles"] = o.self_folded;
  j["self_folded_faces"] = s.self_folded_faces;
  j["self_folded_flips"] = s.flow.self_folded_flips;
  j["precision"] = o.precision;
  j["double_iterations"] = s.flow.double_iterations;
  j["mollified_edges"] = s.flow.mollified_edges;
  j["mollification_delta"] = number_or_null(s.flow.mollification_delta);
  j["max_curvature_error"] = number_or_null(s.flow.max_curvature_error); // NaN (not computed) -> null
  j["seconds_total"] = seconds_since(s.start);
  j["seconds_flow"] = number_or_null(s.flow.seconds);
  j["layout_injective"] = s.layout_done && s.layout.injective;
  j["layout_per_vertex"] = s.layout_done && s.layout.per_vertex;
  if(s.layout_done) {
    j["flipped_faces"] = s.layout.flipped_faces;
    j["max_relative_length_error"] = number_or_null(s.layout.max_relative_length_error);
    j["input_faces_flipped"] = s.input_faces_flipped;
  } else {
    j["flipped_faces"] = nullptr;
    j["max_relative_length_error"] = nullptr;
    j["input_faces_flipped"] = nullptr;
  }
  j["cones"] = s.cones;
  j["unreferenced_vertices"] = s.in.have_soup ? Json(s.in.unreferenced) : Json(nullptr);
  Json repair;
  repair["requested"] = o.repair;
  repair["applied"] = s.in.repairs;
  j["repair"] = repair;
  j["output"] = s.output_written ? Json(s.output_path) : Json(nullptr);
  if(!s.subdivision_path.empty()) {
    j["subdivision"] = s.subdivision_path;
    j["subdivision_triangles"] = s.subdivision_triangles;
    j["subdivision_faces_flipped"] = s.subdivision_faces_flipped;
  } else {
    j["subdivision"] = nullptr;
    j["subdivision_triangles"] = nullptr;
    j["subdivision_faces_flipped"] = nullptr;
  }
  j["texture"] = o.texture.empty() ? Json(nullptr) : Json(o.texture);
  j["texture_image"] = s.texture_written ? Json(s.texture.image_path) : Json(nullptr);
  j["material"] = s.texture_written ? Json(s.texture.material_path) : Json(nullptr);
  j["uv_scale"] = s.texture_written ? number_or_null(s.uv_scale) : Json(nullptr);
  j["uv_offset"] = s.texture_written ? Json::array({number_or_null(s.uv_offset[0]), number_or_null(s.uv_offset[1])}) : Json(nullptr);
  j["svg"] = s.svg_written ? Json(o.svg) : Json(nullptr);
  return j;
}

bool write_report(const Disk_run& s)
{
  if(!s.report_enabled) return false;
  return write_run_report(s.paths, s.report_path, disk_report(s), s.quiet);
}

/// records a failure, prints it, writes the report; returns the exit code 1
int fail(Disk_run& s, RF::Status status, const std::string& message)
{
  s.status = RF::status_name(status);
  s.message = message.empty() ? std::string(RF::status_message(status)) : message;
  if(s.paths.memory == nullptr) print_failure(s.status, s.message);
  write_report(s);
  return 1;
}

/// true for the statuses after which `check_polygon_soup()` has counted the boundary loops
bool boundary_loops_known(RF::Status st)
{
  return st == RF::Status::OK || st == RF::Status::UNREFERENCED_VERTICES || st == RF::Status::MULTIPLE_COMPONENTS ||
         st == RF::Status::ZERO_LENGTH_EDGE || st == RF::Status::DEGENERATE_TRIANGLE;
}

/// --texture and --svg: the texture of the map `corner_uv` (the map `pr` moved into the unit
/// square) with its MTL, and the SVG of the layout; OK or the status, `which` the file
RF::Status write_pictures(Disk_run& s, const RF::Intrinsic_triangulation& itr, const RF::Parameterization_result& pr,
                          const Uv_list& corner_uv, const std::string& title, std::string& which)
{
  const Disk_options& o = *s.options;
  if(!o.texture.empty()) {
    const RF::Image image = o.texture == "ibfv" ? curvature_flow_image(itr, corner_uv, pr.u) : checker_image();
    const RF::Status ts = write_texture(s.texture, image, title, which);
    if(ts != RF::Status::OK) return ts;
    s.texture_written = true;
    if(!s.quiet) std::printf("wrote %s\nwrote %s\n", s.texture.material_path.c_str(), s.texture.image_path.c_str());
  }
  if(!o.svg.empty()) {
    const RF::Status vs = write_layout_svg_file(o.svg, itr, pr.input_corner_uv, o.boundary == "circle", "ricci_flow disk " + s.paths.input);
    if(vs != RF::Status::OK) { which = o.svg; return vs; }
    s.svg_written = true;
    if(!s.quiet) std::printf("wrote %s\n", o.svg.c_str());
  }
  return RF::Status::OK;
}

int run_disk(Disk_run& s)
{
  const Disk_options& o = *s.options;
  const std::string& input = s.paths.input;

  // output paths: the outputs must not overwrite the input, nor each other; missing parent
  // directories are created (the report's first, so that it can tell when OUT.obj's cannot be);
  // a run in memory writes nothing
  if(s.paths.memory != nullptr) s.report_enabled = true;
  else {
  resolve_output_paths(s.paths.output, s.paths.report, stem_of(input), s.output_path, s.report_path);
  if(same_file(s.report_path, input))
    return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("the report '" + s.report_path + "' would overwrite the input"));
  {
    std::string error;
    if(!make_parent_directories(s.report_path, error))
      return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("report '" + s.report_path + "': " + error));
    s.report_enabled = true;
    if(same_file(s.output_path, input) || same_file(s.output_path, s.report_path))
      return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("the output '" + s.output_path + "' would overwrite the " +
                                                                 (same_file(s.output_path, input) ? "input" : "report")));
    if(!make_parent_directories(s.output_path, error))
      return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("output '" + s.output_path + "': " + error));
    if(!o.texture.empty()) {
      s.texture = texture_files_for(s.output_path, o.texture);
      for(const std::string& p : {s.texture.material_path, s.texture.image_path})
        if(same_file(p, input) || same_file(p, s.report_path))
          return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("the texture file '" + p + "' would overwrite the " +
                                                                     (same_file(p, input) ? "input" : "report")));
    }
    if(!o.svg.empty()) {
      if(same_file(o.svg, input) || same_file(o.svg, s.report_path) || same_file(o.svg, s.output_path))
        return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("the SVG '" + o.svg + "' would overwrite the input, the report or the OBJ"));
      if(!make_parent_directories(o.svg, error))
        return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("SVG '" + o.svg + "': " + error));
    }
  }
  }

  // read (and, with --repair, merge duplicate points)
  {
    std::string message;
    const RF::Status rs = read_input(s.paths, s.in, message);
    if(rs != RF::Status::OK) return fail(s, rs, message);
  }
  if(interrupt_requested()) return fail(s, RF::Status::INTERRUPTED, interrupt_message());
  if(o.repair) merge_duplicate_points(s.in);

  // check and build
  RF::Input_check_options check_options;
  check_options.allow_isolated_vertices = !o.reject_unreferenced;
  check_options.allow_multiple_components = false;
  check_options.allow_degenerate_triangles = o.mollify > 0;
  RF::Intrinsic_triangulation itr;
  RF::Input_report in = RF::make_intrinsic_triangulation(s.in.soup, itr, check_options);
  if(o.repair && in.status == RF::Status::INCONSISTENT_ORIENTATION) {
    reorient(s.in);
    if(!s.quiet) std::fprintf(stderr, "ricci_flow: repair: %s\n", s.in.repairs.back().c_str());
    in = RF::make_intrinsic_triangulation(s.in.soup, itr, check_options);
  }
  if(in.genus >= 0) s.genus = in.genus;
  if(boundary_loops_known(in.status)) { s.have_boundaries = true; s.boundaries = in.boundary_loops; }
  if(!in) return fail(s, in.status, in.message);

  // target
  std::vector<double> interior;
  if(!o.cones_file.empty()) {
    std::string message;
    const RF::Status cs = read_cones(s.paths, o.cones_file, s.in, itr, interior, s.cones, message);
    if(cs != RF::Status::OK) return fail(s, cs, message);
  }
  RF::Flow_target target;
  if(o.boundary == "circle")
    target = RF::make_riemann_map_target(itr, interior);
  else if(o.boundary == "polygon" || o.boundary == "mixed") {
    std::string message;
    const RF::Status ts = o.boundary == "polygon" ? read_corners(s.paths, o.corners_file, s.in, itr, interior, target, message)
                                                  : read_scale(s.paths, o.scale_file, s.in, itr, interior, target, message);
    if(ts != RF::Status::OK) return fail(s, ts, message);
    // refused targets (Gauss-Bonnet) are named here, with the file
    const RF::Status cs = RF::check_target(itr, target, 0.5 * o.tolerance, &message);
    if(cs != RF::Status::OK)
      return fail(s, cs, message + (cs == RF::Status::GAUSS_BONNET_VIOLATED && o.boundary == "polygon"
                                      ? " (corners file '" + o.corners_file + "': the sum of (180 - angle) over the corners "
                                        "must be 360 degrees minus the cone curvatures)"
                                      : std::string()));
  }
  else
    target = RF::make_free_boundary_target(itr, interior);

  // settings and progress
  RF::Flow_settings settings;
  settings.flow_method = (o.solver == "gradient") ? RF::Flow_method::GRADIENT_FLOW : RF::Flow_method::NEWTON;
  settings.accuracy = o.tolerance;
  settings.number_of_iterations = o.max_iterations;
  settings.maximum_running_time = o.max_seconds;
  settings.edge_flips = o.flips;
  settings.conformal_scheme = scheme_of(o.scheme);
  settings.dynamic_flips = o.dynamic_flips;
  settings.record_flips = o.subdivision;
  settings.mollification = o.mollify;
  settings.symmetric_double = o.boundary_flips;
  settings.self_folded_triangles = o.self_folded;
  settings.precision = o.precision == "quad" ? RF::Precision::QUAD : RF::Precision::DOUBLE;
  settings.time_step = o.time_step;
  Progress progress;
  progress.quiet = s.quiet;
  progress.start = s.start;
  RF::Flow_callbacks callbacks = progress.flow_callbacks("");
  std::size_t last_iteration = 0;
  double last_error = 0, last_step = 0;
  {
    const auto print = callbacks.on_iteration;
    callbacks.on_iteration = [&, print](const RF::Flow_state& st) {
      last_iteration = st.iteration; last_error = st.max_curvature_error; last_step = st.step;
      return print(st);
    };
  }
  callbacks.on_finish = [&](const RF::Flow_result& r) {
    if(progress.printed && r.iterations != 0 && last_iteration == r.iterations)
      std::fprintf(stderr, "iteration %zu  max|k-k*| = %.2g  step %.3g  (%s)\n", last_iteration, last_error, last_step,
                   RF::status_name(r.status));
  };
  if(interrupt_requested()) return fail(s, RF::Status::INTERRUPTED, interrupt_message());

  // flow, cut, layout
  const RF::Parameterization_result pr = RF::ricci_flow_parameterization(itr, target, settings, callbacks);
  s.flow = pr.flow;
  s.doubled = pr.symmetric_double;
  s.restoring_flips = pr.restoring_flips;
  s.stuck_edges = pr.stuck_edges;
  s.self_folded_faces = pr.triangulation.number_of_self_folded_faces();
  if(pr.flow.status == RF::Status::OK && pr.input_corner_uv.size() == itr.number_of_halfedges()) {
    s.layout_done = true;
    s.layout = pr.layout;
    s.input_faces_flipped = pr.input_faces_flipped;
    s.cones = pr.cones.size();
  }
  if(pr.status == RF::Status::INTERRUPTED) return fail(s, RF::Status::INTERRUPTED, interrupt_message());
  if(!pr) return fail(s, pr.status, pr.message);

  // the common subdivision (computed before anything is written: a failure leaves no output)
  std::vector<std::array<double, 3> > sub_points;
  std::vector<std::array<std::size_t, 3> > sub_triangles, sub_uv_index;
  std::vector<std::array<double, 2> > sub_uvs;
  if(o.subdivision) {
    RF::Common_subdivision cs;
    std::string message;
    // (on the symmetric double, --boundary-flips on when the flow doubled: the subdivision of the
    // double with its flips, cut back to the disk by the restoring flips)
    const RF::Status ss = RF::compute_common_subdivision(itr, pr, cs, &message);
    if(ss != RF::Status::OK)
      return fail(s, ss, std::string(RF::status_message(ss)) + " (common subdivision: " + message + ")");
    sub_points = RF::subdivision_vertex_points(itr, cs, s.in.soup.points);
    const std::vector<std::vector<std::array<double, 2> > > puv = RF::subdivision_polygon_uv(cs, pr.corner_uv);
    // each convex polygon as a fan of triangles; its corners have uv indices of their own (seams)
    for(std::size_t p = 0; p < cs.polygons.size(); ++p) {
      const std::vector<RF::Intrinsic_triangulation::Index>& pv = cs.polygons[p].vertices;
      const std::size_t base = sub_uvs.size();
      sub_uvs.insert(sub_uvs.end(), puv[p].begin(), puv[p].end());
      for(std::size_t c = 1; c + 1 < pv.size(); ++c) {
        sub_triangles.push_back({{std::size_t(pv[0]), std::size_t(pv[c]), std::size_t(pv[c + 1])}});
        sub_uv_index.push_back({{base, base + c, base + c + 1}});
      }
    }
    std::vector<std::array<double, 2> > corners; // three per triangle, for the exact orientation test
    corners.reserve(3 * sub_triangles.size());
    for(const auto& t : sub_uv_index) for(std::size_t k : t) corners.push_back(sub_uvs[k]);
    s.subdivision_faces_flipped = RF::internal::count_non_positive_faces(corners, sub_triangles.size());
    s.subdivision_triangles = sub_triangles.size();
  }
  if(interrupt_requested()) return fail(s, RF::Status::INTERRUPTED, interrupt_message());

  // OBJ: the file's vertices and faces in file order (with --repair's merge, every copy of a
  // merged point gets the uv of the merged vertex)
  typedef RF::Intrinsic_triangulation::Index Index;
  const RF::Polygon_soup& out = s.in.output_soup();
  std::vector<std::array<std::size_t, 3> > triangles(out.polygons.size());
  for(std::size_t f = 0; f < out.polygons.size(); ++f)
    for(int k = 0; k < 3; ++k) triangles[f][std::size_t(k)] = out.polygons[f][std::size_t(k)];
  const std::string header = std::string("ricci_flow ") + program_version() + ": flat conformal map (vertex-scaling Ricci flow, " +
                             o.solver + ")\ninput: " + input;
  RF::Status ws;
  // --texture: the map moved and scaled into the unit square (a similarity), so that the texture
  // covers it once; the report gives the similarity (without the binary128 low parts)
  const std::vector<std::array<double, 2> > corner_uv =
    o.texture.empty() ? pr.input_corner_uv : unit_square_uv(pr.input_corner_uv, &s.uv_scale, &s.uv_offset);
  const bool low = o.texture.empty() && pr.input_corner_uv_low.size() == pr.input_corner_uv.size(); // --precision quad: the second doubles
  const RF::IO::Obj_material* material = o.texture.empty() ? nullptr : &s.texture.material;
  if(pr.layout.per_vertex) {
    std::vector<std::array<double, 2> > soup_uv(s.in.soup.points.size(), std::array<double, 2>{{0.0, 0.0}});
    std::vector<std::array<double, 2> > soup_uv_low(low ? s.in.soup.points.size() : 0, std::array<double, 2>{{0.0, 0.0}});
    for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) {
      soup_uv[itr.input_vertex(itr.origin(c))] = corner_uv[c];
      if(low) soup_uv_low[itr.input_vertex(itr.origin(c))] = pr.input_corner_uv_low[c];
    }
    std::vector<std::array<double, 2> > vertex_uv(out.points.size()), vertex_uv_low(low ? out.points.size() : 0);
    for(std::size_t i = 0; i < out.points.size(); ++i) {
      vertex_uv[i] = soup_uv[s.in.soup_vertex_of(i)];
      if(low) vertex_uv_low[i] = soup_uv_low[s.in.soup_vertex_of(i)];
    }
    Mesh_output m;
    m.points = out.points;
    m.triangles = triangles;
    m.uv = vertex_uv;
    ws = write_run_obj(s.paths, s.output_path, std::move(m), header, low ? &vertex_uv_low : nullptr, material);
  } else {
    std::vector<std::array<std::size_t, 3> > uv_index(out.polygons.size());
    for(Index f = 0; f < Index(itr.number_of_faces()); ++f)
      for(int k = 0; k < 3; ++k) uv_index[itr.input_face(f)][std::size_t(k)] = std::size_t(3 * f + Index(k));
    // intrinsic corner 3f+k is corner k of input face input_face(f)
    Mesh_output m;
    m.points = out.points;
    m.triangles = triangles;
    m.uv = corner_uv;
    m.uv_index = uv_index;
    ws = write_run_obj(s.paths, s.output_path, std::move(m), header, low ? &pr.input_corner_uv_low : nullptr, material);
  }
  if(ws != RF::Status::OK)
    return fail(s, ws, std::string(RF::status_message(ws)) + " (" + s.output_path + ")");
  s.output_written = s.paths.memory == nullptr;
  if(!s.quiet && s.output_written) std::printf("wrote %s\n", s.output_path.c_str());
  auto remove_outputs = [&s, &o]() {
    if(s.output_written) std::remove(s.output_path.c_str());
    s.output_written = false;
    if(s.texture_written) { std::remove(s.texture.image_path.c_str()); std::remove(s.texture.material_path.c_str()); }
    s.texture_written = false;
    if(s.svg_written) std::remove(o.svg.c_str());
    s.svg_written = false;
  };
  std::string which;
  const RF::Status ps = write_pictures(s, itr, pr, corner_uv, header.substr(0, header.find('\n')), which);
  if(ps != RF::Status::OK) {
    remove_outputs();
    return fail(s, ps, std::string(RF::status_message(ps)) + " (" + which + ")");
  }
  if(o.subdivision) {
    const std::string stem = ends_with(lower(s.output_path), ".obj") ? s.output_path.substr(0, s.output_path.size() - 4) : s.output_path;
    const std::string path = stem + "_subdivision.obj";
    const RF::Status ss = write_atomically(path, [&](const std::string& p) {
      return RF::IO::write_textured_obj(p, sub_points, sub_triangles, sub_uvs, sub_uv_index,
                                        header + "\ncommon subdivision of the input and the intrinsic triangulation");
    });
    if(ss != RF::Status::OK) {
      remove_outputs();
      return fail(s, ss, std::string(RF::status_message(ss)) + " (" + path + ")");
    }
    s.subdivision_path = path;
    if(!s.quiet) std::printf("wrote %s\n", path.c_str());
  }
  s.status = "OK";
  s.message = RF::status_message(RF::Status::OK);
  if(!write_report(s)) {
    // a run without its report is a failed run: do not leave a result that looks like a success
    remove_outputs();
    if(!s.subdivision_path.empty()) std::remove(s.subdivision_path.c_str());
    return 1;
  }
  return 0;
}

// ------------------------------------------------------------------------------------------------
// the command

class Disk_command : public Command
{
public:
  const char* name() const override { return "disk"; }
  const char* summary() const override { return "flat conformal map of a topological disk (vertex-scaling Ricci flow)"; }

  void add_options(CLI::App& app, bool for_batch) override
  {
    Disk_options& o = options_;
    app.footer(std::string(disk_description) + "\n\n" + disk_footer);
    app.add_option("--boundary", o.boundary,
                   "boundary condition (default free):\n"
                   "free     u = 0 on the boundary: the boundary keeps its lengths,\n"
                   "         its shape is free\n"
                   "circle   the discrete Riemann map onto the unit disk (boundary\n"
                   "         vertices concyclic; a centre vertex at 0, the boundary\n"
                   "         vertex of smallest index at angle 0)\n"
                   "polygon  a polygon with the corner angles of --corners and\n"
                   "         straight sides between the corners\n"
                   "mixed    u prescribed at the boundary vertices of --scale, the\n"
                   "         other boundary vertices straight (curvature 0)")
      ->check(CLI::IsMember({"free", "circle", "polygon", "mixed"}))->type_name("free|circle|polygon|mixed");
    app.add_option("--corners", o.corners_file,
                   "with --boundary polygon (required): one 'VERTEX_INDEX ANGLE_DEGREES'\n"
                   "per line (0-based input vertex index of a boundary vertex; interior\n"
                   "corner angle in degrees, 0 < angle < 360, e.g. 90 at four vertices\n"
                   "for a rectangle); the angles must satisfy sum(180 - angle) = 360\n"
                   "(minus the cone curvatures in degrees); '#' starts a comment")->type_name("FILE");
    app.add_option("--scale", o.scale_file,
                   "with --boundary mixed (required): one 'VERTEX_INDEX U' per line\n"
                   "(0-based input vertex index of a boundary vertex; its conformal\n"
                   "factor u: lengths there scale by exp(u)); '#' starts a comment")->type_name("FILE");
    app.add_option("--cones", o.cones_file,
                   "cone singularities: one 'VERTEX_INDEX CURVATURE' per line (0-based\n"
                   "input vertex index, interior vertex; curvature 2 pi - angle sum in\n"
                   "radians, e.g. 1.5707963 for a 90-degree cone); '#' starts a comment")->type_name("FILE");
    app.add_option("--scheme", o.scheme,
                   "discrete conformal scheme (default vertex-scaling): vertex scaling\n"
                   "l = exp((u_i + u_j)/2) l0, or a circle packing l^2 = eps r_i^2 +\n"
                   "eps r_j^2 + 2 eta r_i r_j with r = r0 exp(u): Thurston's (intersection\n"
                   "angles clamped into [0, 90] degrees), tangential, inversive distance or\n"
                   "virtual radius. Thurston and tangential start from a nearby metric (one\n"
                   "radius per vertex; the report gives initial_length_deviation and\n"
                   "clamped_edges) and refuse targets that fail Thurston's conditions\n"
                   "(TARGET_NOT_FEASIBLE). With a circle packing --flips defaults to off\n"
                   "(--flips on is a usage error) and --boundary circle is refused (the\n"
                   "maximal packing needs hyperbolic geometry, not implemented yet)")
      ->check(CLI::IsMember({"vertex-scaling", "thurston", "tangential", "inversive", "virtual"}))
      ->type_name("vertex-scaling|thurston|tangential|inversive|virtual");
    app.add_option("--solver", o.solver, "Newton's method (default) or the gradient flow")
      ->check(CLI::IsMember({"newton", "gradient"}))->type_name("newton|gradient");
    app.add_option("--tolerance", o.tolerance, "stop when max |k - k_target| <= T radians (default 1e-10)")
      ->check(positive_number())->type_name("T");
    app.add_option("--max-iterations", o.max_iterations, "iteration cap (default 100 for newton, 100000 for gradient)")
      ->check(positive_integer())->type_name("N");
    app.add_option("--time-step", o.time_step, "time step of the gradient flow (default 0.5)")
      ->check(positive_number())->type_name("DT");
    app.add_option("--max-seconds", o.max_seconds, "wall-clock limit of the flow (default none)")
      ->check(positive_number())->type_name("S");
    flips_option_ = add_on_off(app, "--flips", o.flips,
                   "intrinsic Delaunay edge flips inside the flow (default on; off with a\n"
                   "circle-packing --scheme, which cannot flip): the input metric is\n"
                   "flipped to its intrinsic Delaunay triangulation, then every evaluation\n"
                   "of the curvature flips to the Delaunay triangulation of the current\n"
                   "metric (Ptolemy flips); boundary edges never flip. The OBJ keeps the\n"
                   "input faces with the intrinsic layout's vertex positions; the report\n"
                   "counts the input faces that fold (input_faces_flipped)");
    add_on_off(app, "--boundary-flips", o.boundary_flips,
               "with --flips on: let flips cross the boundary, through the symmetric\n"
               "double of the disk (default off). The report gives doubled,\n"
               "restoring_flips and stuck_edges");
    add_on_off(app, "--self-folded", o.self_folded,
               "with --flips on and --boundary-flips off: let the flips make\n"
               "self-folded triangles (a vertex of degree 1 inside a loop), which the\n"
               "Delaunay triangulation of a sharp cone needs (default on). The report\n"
               "gives self_folded_faces and self_folded_flips");
    app.add_option("--precision", o.precision,
                   "the number type of the flow and the layout (default double). quad:\n"
                   "IEEE binary128 in software (about 200 times slower), with exact\n"
                   "predicates on its values, for maps that double precision cannot hold\n"
                   "(the Riemann map of a long thin strip). The OBJ's vt values then carry\n"
                   "36 significant digits where they need more than a double. Vertex\n"
                   "scaling with Newton only")
      ->check(CLI::IsMember({"double", "quad"}))->type_name("double|quad");
    app.add_option("--mollify", o.mollify,
                   "intrinsic mollification of a degenerate input (zero-length edges,\n"
                   "collinear triangles, which are refused otherwise): every edge length\n"
                   "grows by the smallest delta that gives every triangle inequality a\n"
                   "margin of EPS times the mean edge length (the report gives\n"
                   "mollified_edges and mollification_delta); off by default")
      ->check(number_in_open_interval(0, 1))->type_name("EPS");
    app.add_flag("--dynamic-flips", o.dynamic_flips,
                 "experimental, with --scheme inversive or virtual: Delaunay flips at\n"
                 "every evaluation, the new edge's eta from its current length");
    app.add_flag("--subdivision", o.subdivision,
                 "also write the common subdivision of the input and the flipped\n"
                 "intrinsic triangulation, <OUT stem>_subdivision.obj (positions on the\n"
                 "input surface, texture coordinates in the intrinsic layout)");
    app.add_option("--texture", o.texture,
                   "also write a texture beside OUT.obj: <OUT stem>.mtl and <OUT stem>_KIND.png,\n"
                   "which the OBJ names (mtllib, usemtl), so that a viewer shows it. checker:\n"
                   "a 16 x 16 checkerboard (a conformal map keeps its squares square); ibfv:\n"
                   "the curvature flow of the map (streaks along grad u, van Wijk's image\n"
                   "based flow visualization), red where curvature comes from, blue where\n"
                   "it goes. The vt are then the map moved and scaled into the unit square\n"
                   "(the report's uv_scale and uv_offset: vt = uv_scale * map + uv_offset)")
      ->check(CLI::IsMember({"checker", "ibfv"}))->type_name("checker|ibfv");
    if(!for_batch) // one FILE for every mesh of a batch would be overwritten
      app.add_option("--svg", o.svg,
                     "also write the layout (the map's triangles; with --boundary circle the\n"
                     "unit circle) as an SVG drawing")->type_name("FILE");
    app.add_flag("--repair", o.repair,
                 "merge points with equal coordinates (a mesh split at texture seams is\n"
                 "one surface; the OBJ keeps the file's vertices, copies of a point get\n"
                 "the same uv), and re-orient faces that are not consistently oriented;\n"
                 "each repair is recorded in the report; nothing else is ever repaired");
    app.add_flag("--reject-unreferenced", o.reject_unreferenced,
                 "refuse vertices used by no face (UNREFERENCED_VERTICES); by default\n"
                 "they are kept in the OBJ with 'vt 0 0'");
  }

  void check_options() const override
  {
    const Disk_options& o = options_;
    auto usage = [](const std::string& m) { throw CLI::ValidationError(m); };
    if(o.boundary == "polygon" && o.corners_file.empty()) usage("--boundary polygon needs --corners FILE");
    if(!o.corners_file.empty() && o.boundary != "polygon") usage("--corners is only read with --boundary polygon");
    if(o.dynamic_flips && o.scheme != "inversive" && o.scheme != "virtual")
      usage("--dynamic-flips is for --scheme inversive or virtual");
    if(o.scheme != "vertex-scaling" && flips_option_->count() > 0 && o.flips)
      usage("--flips on is for --scheme vertex-scaling only (the circle packings run on the fixed triangulation)");
    const bool flips = o.flips && o.scheme == "vertex-scaling";
    if(o.boundary_flips && !flips) usage("--boundary-flips on needs --flips on");
    if(o.boundary == "mixed" && o.scale_file.empty()) usage("--boundary mixed needs --scale FILE");
    if(!o.scale_file.empty() && o.boundary != "mixed") usage("--scale is only read with --boundary mixed");
  }

  int run(const Run_paths& paths, bool quiet) override
  {
    Disk_options o = options_;
    // the circle packings run on the fixed triangulation: flips default to off for them
    if(o.scheme != "vertex-scaling") o.flips = false;
    Disk_run s;
    s.options = &o;
    s.paths = paths;
    s.quiet = quiet;
    return run_disk(s);
  }

  bool write_failure_report(const Run_paths& paths, const std::string& status, const std::string& message) override
  {
    Disk_run s;
    s.options = &options_;
    s.paths = paths;
    s.quiet = true;
    resolve_output_paths(paths.output, paths.report, stem_of(paths.input), s.output_path, s.report_path);
    s.report_enabled = true;
    s.status = status;
    s.message = message;
    return write_report(s);
  }

private:
  Disk_options options_;
  CLI::Option* flips_option_ = nullptr;
};

} // namespace

std::unique_ptr<Command> make_disk_command() { return std::unique_ptr<Command>(new Disk_command()); }

} // namespace ricci_flow_cli
