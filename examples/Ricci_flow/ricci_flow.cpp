// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): Ricci_flow developers
//
// ricci_flow: the command-line program of the Ricci_flow package.
//
//   ricci_flow disk INPUT [options]
//
// computes the flat conformal map of a topological disk by vertex-scaling Ricci flow (free
// boundary, the discrete Riemann map onto the disk, a polygon with given corner angles, or
// prescribed u on part of the boundary) and writes it as a textured OBJ file, plus a JSON report
// (also on failure). Exit codes: 0 success, 1 input refused or flow/layout failed, 2 usage
// error. See `ricci_flow --help`.

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/Json_writer.h>
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include "cap_commands.h"
#include "cli_common.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <fstream>
#include <limits>
#include <memory>
#include <new>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <sys/stat.h>
#include <sys/types.h>

namespace RF = CGAL::Ricci_flow;

namespace {

const char* const program_version = ricci_flow_cli::program_version();
const char* const default_output_directory = ricci_flow_cli::default_output_directory();

using ricci_flow_cli::Clock;
using ricci_flow_cli::Usage_error;
using ricci_flow_cli::Option_argument;
using ricci_flow_cli::ends_with;
using ricci_flow_cli::lower;
using ricci_flow_cli::make_parent_directories;
using ricci_flow_cli::parse_positive_double;
using ricci_flow_cli::parse_positive_integer;
using ricci_flow_cli::same_file;
using ricci_flow_cli::seconds_since;
using ricci_flow_cli::stem_of;
using ricci_flow_cli::without_extension;

// ------------------------------------------------------------------------------------------------
// usage

const char* const usage_text =
  "usage: ricci_flow disk INPUT [options]\n"
  "       ricci_flow cap INPUT [--flow [EPS]] [-o OUT.obj] [--report R.json]   (ricci_flow cap --help)\n"
  "       ricci_flow deform INPUT [--frames N] [-o DIR]                          (ricci_flow deform --help)\n"
  "       ricci_flow --help | --version\n"
  "\n"
  "Flat conformal map of a topological disk (one component, one boundary loop, genus 0) by\n"
  "vertex-scaling Ricci flow. INPUT: OFF, OBJ, PLY or STL, optionally gzip-compressed (.gz).\n"
  "\n"
  "options:\n"
  "  --boundary free|circle|polygon|mixed\n"
  "                         boundary condition (default free):\n"
  "                           free     u = 0 on the boundary: the boundary keeps its lengths,\n"
  "                                    its shape is free\n"
  "                           circle   the discrete Riemann map onto the unit disk (boundary\n"
  "                                    vertices concyclic; a centre vertex at 0, the boundary\n"
  "                                    vertex of smallest index at angle 0)\n"
  "                           polygon  a polygon with the corner angles of --corners and\n"
  "                                    straight sides between the corners\n"
  "                           mixed    u prescribed at the boundary vertices of --scale, the\n"
  "                                    other boundary vertices straight (curvature 0)\n"
  "  --corners FILE         with --boundary polygon (required): one 'VERTEX_INDEX ANGLE_DEGREES'\n"
  "                         per line (0-based input vertex index of a boundary vertex; interior\n"
  "                         corner angle in degrees, 0 < angle < 360, e.g. 90 at four vertices\n"
  "                         for a rectangle); the angles must satisfy sum(180 - angle) = 360\n"
  "                         (minus the cone curvatures in degrees); '#' starts a comment\n"
  "  --scale FILE           with --boundary mixed (required): one 'VERTEX_INDEX U' per line\n"
  "                         (0-based input vertex index of a boundary vertex; its conformal\n"
  "                         factor u: lengths there scale by exp(u)); '#' starts a comment\n"
  "  --cones FILE           cone singularities: one 'VERTEX_INDEX CURVATURE' per line (0-based\n"
  "                         input vertex index, interior vertex; curvature 2 pi - angle sum in\n"
  "                         radians, e.g. 1.5707963 for a 90-degree cone); '#' starts a comment\n"
  "  --scheme vertex-scaling|thurston|tangential|inversive|virtual\n"
  "                         discrete conformal scheme (default vertex-scaling): vertex scaling\n"
  "                         l = exp((u_i + u_j)/2) l0, or a circle packing l^2 = eps r_i^2 +\n"
  "                         eps r_j^2 + 2 eta r_i r_j with r = r0 exp(u): Thurston's (intersection\n"
  "                         angles clamped into [0, 90] degrees), tangential, inversive distance or\n"
  "                         virtual radius. Thurston and tangential start from a nearby metric (one\n"
  "                         radius per vertex; the report gives initial_length_deviation and\n"
  "                         clamped_edges) and refuse targets that fail Thurston's conditions\n"
  "                         (TARGET_NOT_FEASIBLE). With a circle packing --flips defaults to off\n"
  "                         (--flips on is a usage error) and --boundary circle is refused (the\n"
  "                         maximal packing needs hyperbolic geometry, not implemented yet)\n"
  "  --solver newton|gradient\n"
  "                         Newton's method (default) or the gradient flow\n"
  "  --tolerance T          stop when max |k - k_target| <= T radians (default 1e-10)\n"
  "  --max-iterations N     iteration cap (default 100 for newton, 100000 for gradient)\n"
  "  --time-step DT         time step of the gradient flow (default 0.5)\n"
  "  --max-seconds S        wall-clock limit of the flow (default none)\n"
  "  --flips on|off         intrinsic Delaunay edge flips inside the flow (default on; off with a\n"
  "                         circle-packing --scheme, which cannot flip): the input metric is\n"
  "                         flipped to its intrinsic Delaunay triangulation, then\n"
  "                         every evaluation of the curvature flips to the Delaunay triangulation\n"
  "                         of the current metric (Ptolemy flips); boundary edges never flip. The\n"
  "                         OBJ keeps the input faces with the intrinsic layout's vertex positions;\n"
  "                         the report counts the input faces that fold (input_faces_flipped)\n"
  "  --boundary-flips on|off\n"
  "                         with --flips on: let flips cross the boundary, through the symmetric\n"
  "                         double of the disk (default off). Boundary edges that a flip crossed\n"
  "                         get the length of the final metric; with --boundary circle the\n"
  "                         boundary is measured through the edges that cross it. The report\n"
  "                         gives doubled, restoring_flips (edges that crossed the boundary at\n"
  "                         the end) and stuck_edges (non-Delaunay edges left by the symmetry)\n"
  "  --self-folded on|off   with --flips on and --boundary-flips off: let the flips make\n"
  "                         self-folded triangles (a vertex of degree 1 inside a loop), which the\n"
  "                         Delaunay triangulation of a sharp cone (angle below 180 degrees)\n"
  "                         needs (default on; off refuses them, and such a flow can stop on a\n"
  "                         non-Delaunay edge). The report gives self_folded_faces (in the final\n"
  "                         intrinsic triangulation) and self_folded_flips (the flips that made one)\n"
  "  --precision double|quad\n"
  "                         the number type of the flow and the layout (default double). quad:\n"
  "                         IEEE binary128 in software (113-bit significand, about 200 times\n"
  "                         slower), with exact predicates on its values, for maps that double\n"
  "                         precision cannot hold, such as the Riemann map of a long thin strip\n"
  "                         (whole faces within 1e-14 of each other on the circle). The OBJ's vt\n"
  "                         values then carry 36 significant digits where they need more than a\n"
  "                         double (a reader in double gets the nearest double, which may fold);\n"
  "                         layout_injective refers to the written values. Vertex scaling with\n"
  "                         Newton only: --boundary-flips on, --mollify, --solver gradient and the\n"
  "                         circle-packing schemes are refused (INVALID_PARAMETER)\n"
  "  --mollify EPS          intrinsic mollification of a degenerate input (zero-length edges,\n"
  "                         collinear triangles, which are refused otherwise): every edge length\n"
  "                         grows by the smallest delta that gives every triangle inequality a\n"
  "                         margin of EPS times the mean edge length (EPS in (0, 1); the report\n"
  "                         gives mollified_edges and mollification_delta); off by default\n"
  "  --dynamic-flips        experimental, with --scheme inversive or virtual: Delaunay flips at\n"
  "                         every evaluation, the new edge's eta from its current length (changes\n"
  "                         the conformal structure along the path; the report's flips counts them)\n"
  "  --subdivision          also write the common subdivision of the input and the flipped\n"
  "                         intrinsic triangulation, <OUT stem>_subdivision.obj: every input face\n"
  "                         cut along the intrinsic edges, positions on the input surface, texture\n"
  "                         coordinates in the intrinsic layout (exact texture mapping; its\n"
  "                         triangles do not fold where the intrinsic layout is injective); with\n"
  "                         --boundary-flips on, of the flowed double cut back to the disk (also\n"
  "                         for --boundary circle with stuck edges: through the Euclidean flips\n"
  "                         that put the Delaunay metric back on the symmetric triangulation)\n"
  "  --repair               if the faces are not consistently oriented, re-orient them (the\n"
  "                         repair is recorded in the report); nothing else is ever repaired\n"
  "  --reject-unreferenced  refuse vertices used by no face (UNREFERENCED_VERTICES); by default\n"
  "                         they are kept in the OBJ with 'vt 0 0'\n"
  "  -o OUT.obj             output mesh (default ricci_flow_output/<stem>.obj)\n"
  "  --report REPORT.json   report (default: next to OUT.obj as <OUT stem>_report.json, i.e.\n"
  "                         ricci_flow_output/<stem>_report.json)\n"
  "                         missing directories of OUT.obj and REPORT.json are created; neither\n"
  "                         may be the input file\n"
  "  --quiet                no progress and no 'wrote' lines; errors are always printed\n"
  "  -h, --help             this text\n"
  "\n"
  "exit codes: 0 success, 1 input refused or flow/layout failed (the report says why),\n"
  "            2 usage error\n";

const char* const short_usage =
  "usage: ricci_flow disk INPUT [--boundary free|circle|polygon|mixed] [--corners FILE]\n"
  "                  [--scale FILE] [--cones FILE]\n"
  "                  [--scheme vertex-scaling|thurston|tangential|inversive|virtual] [--solver newton|gradient]\n"
  "                  [--tolerance T] [--max-iterations N] [--time-step DT] [--max-seconds S]\n"
  "                  [--flips on|off] [--boundary-flips on|off] [--self-folded on|off] [--precision double|quad] [--dynamic-flips] [--subdivision] [--mollify EPS] [--repair]\n"
  "                  [--reject-unreferenced] [-o OUT.obj]\n"
  "                  [--report REPORT.json] [--quiet]\n"
  "       ricci_flow cap INPUT [--flow [EPS]] [-o OUT.obj] [--report R.json]\n"
  "       ricci_flow deform INPUT [--frames N] [-o DIR]\n"
  "       ricci_flow --help | --version\n";

// ------------------------------------------------------------------------------------------------
// command line

struct Options
{
  std::string input;
  std::string boundary = "free";
  std::string cones_file;
  bool has_cones = false;
  std::string corners_file;
  bool has_corners = false;
  std::string scale_file;
  bool has_scale = false;
  std::string solver = "newton";
  double tolerance = 1e-10;
  std::size_t max_iterations = 0;
  double time_step = 0.5;
  double max_seconds = std::numeric_limits<double>::infinity();
  bool flips = true;
  bool flips_given = false;            // --flips was on the command line
  std::string scheme = "vertex-scaling";
  bool subdivision = false;
  bool dynamic_flips = false;          // --dynamic-flips (inversive, virtual)
  bool boundary_flips = false;
  bool self_folded = true;             // --self-folded on|off
  std::string precision = "double";    // --precision double|quad
  double mollify = 0;
  bool repair = false;
  bool reject_unreferenced = false;
  bool quiet = false;
  std::string output;
  std::string report;
};

/// parses argv; returns false if the program should stop with exit code 0 (help, version)
bool parse_command_line(int argc, char** argv, Options& o)
{
  if(argc < 2)
    throw Usage_error{"missing subcommand"};
  const std::string cmd = argv[1];
  if(cmd == "-h" || cmd == "--help" || cmd == "help") {
    std::fputs(usage_text, stdout);
    return false;
  }
  if(cmd == "--version") {
    std::printf("ricci_flow %s (CGAL Ricci_flow package)\n", program_version);
    return false;
  }
  if(cmd != "disk")
    throw Usage_error{"unknown subcommand '" + cmd + "' (use disk, cap or deform)"};

  bool have_input = false;
  bool options_done = false;
  for(int i = 2; i < argc; ++i) {
    std::string arg = argv[i];
    if(options_done || arg.empty() || arg[0] != '-' || arg == "-") {
      if(have_input)
        throw Usage_error{"more than one INPUT ('" + o.input + "' and '" + arg + "')"};
      o.input = arg;
      have_input = true;
      continue;
    }
    if(arg == "--") { options_done = true; continue; }
    const Option_argument opt(arg); // --name=value
    const std::string& name = opt.name;
    auto value = [&]() { return opt.value(argc, argv, i); };
    auto flag = [&]() { opt.flag(); };
    if(name == "-h" || name == "--help") { flag(); std::fputs(usage_text, stdout); return false; }
    else if(name == "--version") {
      flag();
      std::printf("ricci_flow %s (CGAL Ricci_flow package)\n", program_version);
      return false;
    }
    else if(name == "--boundary") {
      o.boundary = value();
      if(o.boundary != "free" && o.boundary != "circle" && o.boundary != "polygon" && o.boundary != "mixed")
        throw Usage_error{"unknown --boundary '" + o.boundary + "' (use free, circle, polygon or mixed)"};
    }
    else if(name == "--cones") { o.cones_file = value(); o.has_cones = true; }
    else if(name == "--corners") { o.corners_file = value(); o.has_corners = true; }
    else if(name == "--scale") { o.scale_file = value(); o.has_scale = true; }
    else if(name == "--scheme") {
      o.scheme = value();
      if(o.scheme != "vertex-scaling" && o.scheme != "thurston" && o.scheme != "tangential" && o.scheme != "inversive" &&
         o.scheme != "virtual")
        throw Usage_error{"unknown --scheme '" + o.scheme + "' (use vertex-scaling, thurston, tangential, inversive or virtual)"};
    }
    else if(name == "--solver") {
      o.solver = value();
      if(o.solver != "newton" && o.solver != "gradient")
        throw Usage_error{"unknown --solver '" + o.solver + "' (use newton or gradient)"};
    }
    else if(name == "--tolerance") {
      const std::string v = value();
      if(!parse_positive_double(v, o.tolerance))
        throw Usage_error{"--tolerance needs a positive finite number, got '" + v + "'"};
    }
    else if(name == "--max-iterations") {
      const std::string v = value();
      if(!parse_positive_integer(v, o.max_iterations))
        throw Usage_error{"--max-iterations needs a positive integer, got '" + v + "'"};
    }
    else if(name == "--time-step") {
      const std::string v = value();
      if(!parse_positive_double(v, o.time_step))
        throw Usage_error{"--time-step needs a positive finite number, got '" + v + "'"};
    }
    else if(name == "--max-seconds") {
      const std::string v = value();
      if(!parse_positive_double(v, o.max_seconds))
        throw Usage_error{"--max-seconds needs a positive finite number, got '" + v + "'"};
    }
    else if(name == "--flips") {
      const std::string v = value();
      if(v != "on" && v != "off") throw Usage_error{"unknown --flips '" + v + "' (use on or off)"};
      o.flips = v == "on";
      o.flips_given = true;
    }
    else if(name == "--subdivision") { flag(); o.subdivision = true; }
    else if(name == "--dynamic-flips") { flag(); o.dynamic_flips = true; }
    else if(name == "--boundary-flips") {
      const std::string v = value();
      if(v != "on" && v != "off") throw Usage_error{"unknown --boundary-flips '" + v + "' (use on or off)"};
      o.boundary_flips = v == "on";
    }
    else if(name == "--precision") {
      const std::string v = value();
      if(v != "double" && v != "quad") throw Usage_error{"unknown --precision '" + v + "' (use double or quad)"};
      o.precision = v;
    }
    else if(name == "--self-folded") {
      const std::string v = value();
      if(v != "on" && v != "off") throw Usage_error{"unknown --self-folded '" + v + "' (use on or off)"};
      o.self_folded = v == "on";
    }
    else if(name == "--mollify") {
      const std::string v = value();
      if(!parse_positive_double(v, o.mollify) || !(o.mollify < 1))
        throw Usage_error{"--mollify needs a number in (0, 1), got '" + v + "'"};
    }
    else if(name == "--repair") { flag(); o.repair = true; }
    else if(name == "--reject-unreferenced") { flag(); o.reject_unreferenced = true; }
    else if(name == "--quiet") { flag(); o.quiet = true; }
    else if(name == "-o" || name == "--output") {
      o.output = value();
      if(o.output.empty()) throw Usage_error{"-o needs a non-empty file name"};
    }
    else if(name == "--report") {
      o.report = value();
      if(o.report.empty()) throw Usage_error{"--report needs a non-empty file name"};
    }
    else
      throw Usage_error{"unknown option '" + arg + "'"};
  }
  if(!have_input)
    throw Usage_error{"missing INPUT"};
  if(o.boundary == "polygon" && !o.has_corners)
    throw Usage_error{"--boundary polygon needs --corners FILE"};
  if(o.has_corners && o.boundary != "polygon")
    throw Usage_error{"--corners is only read with --boundary polygon"};
  if(o.dynamic_flips && o.scheme != "inversive" && o.scheme != "virtual")
    throw Usage_error{"--dynamic-flips is for --scheme inversive or virtual"};
  if(o.scheme != "vertex-scaling") {
    // the circle packings run on the fixed triangulation: flips default to off for them
    if(o.flips_given && o.flips)
      throw Usage_error{"--flips on is for --scheme vertex-scaling only (the circle packings run on the fixed triangulation)"};
    o.flips = false;
  }
  if(o.boundary_flips && !o.flips)
    throw Usage_error{"--boundary-flips on needs --flips on"};
  if(o.boundary == "mixed" && !o.has_scale)
    throw Usage_error{"--boundary mixed needs --scale FILE"};
  if(o.has_scale && o.boundary != "mixed")
    throw Usage_error{"--scale is only read with --boundary mixed"};
  return true;
}

// ------------------------------------------------------------------------------------------------
// paths

// ------------------------------------------------------------------------------------------------
// repair: consistent re-orientation

/// flips faces of `soup` so that neighbouring faces agree, per connected component keeping the
/// orientation of the majority of its faces. `soup` must have passed the checks up to (not
/// including) the orientation test and be orientable. Returns the number of flipped faces.
std::size_t reorient_consistently(RF::Polygon_soup& soup)
{
  const std::size_t nf = soup.polygons.size();
  struct Half { std::size_t a, b, f; int k; };
  std::vector<Half> he;
  he.reserve(3 * nf);
  for(std::size_t f = 0; f < nf; ++f) {
    const std::vector<std::size_t>& t = soup.polygons[f];
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = t[std::size_t(k)], b = t[std::size_t((k + 1) % 3)];
      he.push_back(Half{(std::min)(a, b), (std::max)(a, b), f, k});
    }
  }
  std::sort(he.begin(), he.end(), [](const Half& x, const Half& y) {
    return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.f < y.f);
  });
  // neighbours with "traversed in the same direction" flags
  std::vector<std::vector<std::pair<std::size_t, bool> > > adj(nf);
  for(std::size_t i = 0; i < he.size();) {
    std::size_t j = i + 1;
    while(j < he.size() && he[j].a == he[i].a && he[j].b == he[i].b) ++j;
    if(j - i == 2) {
      const Half& x = he[i];
      const Half& y = he[i + 1];
      const bool same = soup.polygons[x.f][std::size_t(x.k)] == soup.polygons[y.f][std::size_t(y.k)];
      adj[x.f].emplace_back(y.f, same);
      adj[y.f].emplace_back(x.f, same);
    }
    i = j;
  }
  std::vector<signed char> flip(nf, -1);
  std::deque<std::size_t> queue;
  std::vector<std::size_t> component;
  std::size_t flipped = 0;
  for(std::size_t s = 0; s < nf; ++s) {
    if(flip[s] >= 0) continue;
    component.clear();
    flip[s] = 0;
    queue.push_back(s);
    while(!queue.empty()) {
      const std::size_t f = queue.front();
      queue.pop_front();
      component.push_back(f);
      for(const auto& n : adj[f])
        if(flip[n.first] < 0) {
          flip[n.first] = static_cast<signed char>(n.second ? 1 - flip[f] : flip[f]);
          queue.push_back(n.first);
        }
    }
    std::size_t count = 0;
    for(std::size_t f : component) count += std::size_t(flip[f]);
    const bool invert = 2 * count > component.size(); // flip the minority
    for(std::size_t f : component) {
      const bool do_flip = (flip[f] != 0) != invert;
      if(do_flip) {
        std::swap(soup.polygons[f][1], soup.polygons[f][2]);
        ++flipped;
      }
    }
  }
  return flipped;
}

// ------------------------------------------------------------------------------------------------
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
RF::Status read_vertex_values(const std::string& what, const char* value_name, bool on_boundary,
                              const std::string& filename, const RF::Polygon_soup& soup,
                              const RF::Intrinsic_triangulation& itr, std::vector<Vertex_value>& values,
                              std::string& message)
{
  typedef RF::Intrinsic_triangulation::Index Index;
  values.clear();
  std::ifstream in(filename.c_str(), std::ios::binary);
  if(!in) {
    message = std::string(RF::status_message(RF::Status::FILE_NOT_READABLE)) + " (" + what + " file '" + filename + "')";
    return RF::Status::FILE_NOT_READABLE;
  }
  auto invalid = [&](std::size_t line, const std::string& detail) {
    message = std::string(RF::status_message(RF::Status::INVALID_PARAMETER)) + " (" + what + " file '" + filename +
              "' line " + std::to_string(line) + ": " + detail + ")";
    return RF::Status::INVALID_PARAMETER;
  };
  std::vector<Index> intrinsic(soup.points.size(), RF::Intrinsic_triangulation::null());
  for(Index v = 0; v < Index(itr.number_of_vertices()); ++v) intrinsic[itr.input_vertex(v)] = v;
  std::vector<std::size_t> seen_on_line(soup.points.size(), 0);
  std::string text;
  std::size_t line = 0;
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
    if(vi >= soup.points.size())
      return invalid(line, "vertex " + std::to_string(vi) + " does not exist (the mesh has " +
                           std::to_string(soup.points.size()) + " vertices)");
    if(intrinsic[vi] == RF::Intrinsic_triangulation::null())
      return invalid(line, "vertex " + std::to_string(vi) + " is not used by any face");
    if(on_boundary && !itr.is_boundary_vertex(intrinsic[vi]))
      return invalid(line, "vertex " + std::to_string(vi) + " is not on the boundary (" + what + " must be boundary vertices)");
    if(!on_boundary && itr.is_boundary_vertex(intrinsic[vi]))
      return invalid(line, "vertex " + std::to_string(vi) + " is on the boundary (" + what + " must be interior vertices)");
    if(seen_on_line[vi] != 0)
      return invalid(line, "vertex " + std::to_string(vi) + " is listed twice (also line " + std::to_string(seen_on_line[vi]) + ")");
    seen_on_line[vi] = line;
    values.push_back(Vertex_value{intrinsic[vi], vi, x, tok[1], line});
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
RF::Status read_cones(const std::string& filename, const RF::Polygon_soup& soup,
                      const RF::Intrinsic_triangulation& itr, std::vector<double>& interior,
                      std::size_t& cone_count, std::string& message)
{
  const double two_pi = 2 * 3.14159265358979323846;
  cone_count = 0;
  std::vector<Vertex_value> values;
  const RF::Status st = read_vertex_values("cones", "CURVATURE", false, filename, soup, itr, values, message);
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
RF::Status read_corners(const std::string& filename, const RF::Polygon_soup& soup, const RF::Intrinsic_triangulation& itr,
                        const std::vector<double>& interior, RF::Flow_target& target, std::string& message)
{
  std::vector<Vertex_value> values;
  const RF::Status st = read_vertex_values("corners", "ANGLE_DEGREES", true, filename, soup, itr, values, message);
  if(st != RF::Status::OK) return st;
  std::vector<std::pair<RF::Intrinsic_triangulation::Index, double> > corners;
  for(const Vertex_value& b : values) {
    if(!std::isfinite(b.value) || !(b.value > 0 && b.value < 360)) {
      message = std::string(RF::status_message(RF::Status::TARGET_CURVATURE_OUT_OF_BOUNDS)) + " (corners file '" + filename +
                "' line " + std::to_string(b.line) + ": vertex " + std::to_string(b.input_vertex) + ": angle " + b.text +
                " is not between 0 and 360 degrees)";
      return RF::Status::TARGET_CURVATURE_OUT_OF_BOUNDS;
    }
    corners.emplace_back(b.vertex, b.value * (3.14159265358979323846 / 180));
  }
  target = RF::make_polygon_target(itr, corners, interior);
  return RF::Status::OK;
}

/// the mixed target of a scale file: u prescribed at its vertices, curvature elsewhere (0 on the
/// boundary, `interior` inside)
RF::Status read_scale(const std::string& filename, const RF::Polygon_soup& soup, const RF::Intrinsic_triangulation& itr,
                      const std::vector<double>& interior, RF::Flow_target& target, std::string& message)
{
  std::vector<Vertex_value> values;
  const RF::Status st = read_vertex_values("scale", "U", true, filename, soup, itr, values, message);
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
// report

struct Run_state
{
  Clock::time_point start = Clock::now();
  Options options;
  bool report_enabled = false;     // paths resolved: the report can be written
  std::string report_path;
  std::string output_path;

  std::string status = "OK";
  std::string message;
  bool have_soup = false;
  std::size_t vertices = 0, faces = 0, unreferenced = 0;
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
  std::vector<std::string> repairs;
  bool output_written = false;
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

std::string report_text(const Run_state& s)
{
  using RF::IO::Json_object;
  const char* const applied_marker = "@@ricci_flow_repair_applied@@";
  Json_object o;
  o.set("schema_version", 1);
  o.set("status", s.status);
  o.set("message", s.message);
  o.set("input", s.options.input);
  if(s.have_soup) { o.set("vertices", s.vertices); o.set("faces", s.faces); }
  else { o.set_null("vertices"); o.set_null("faces"); }
  if(s.genus >= 0) o.set("genus", s.genus); else o.set_null("genus");
  if(s.have_boundaries) o.set("boundaries", s.boundaries); else o.set_null("boundaries");
  o.set("scheme", RF::conformal_scheme_name(scheme_of(s.options.scheme)));
  o.set("clamped_edges", s.flow.clamped_edges);
  o.set("initial_length_deviation", s.flow.initial_length_deviation);
  o.set("shifted_steps", s.flow.shifted_steps);
  o.set("warm_start", s.flow.warm_start);
  o.set("warm_start_rounds", s.flow.warm_start_rounds);
  o.set("solver", s.options.solver);
  o.set("boundary", s.options.boundary);
  o.set("iterations", s.flow.iterations);
  o.set("factorizations", s.flow.factorizations);
  o.set("linear_solves", s.flow.linear_solves);
  o.set("flips_enabled", s.options.flips);
  o.set("dynamic_flips", s.options.dynamic_flips);
  o.set("flips", s.flow.flips);
  o.set("boundary_flips", s.options.boundary_flips);
  o.set("doubled", s.doubled);
  o.set("restoring_flips", s.restoring_flips);
  o.set("stuck_edges", s.stuck_edges);
  o.set("self_folded_triangles", s.options.self_folded);
  o.set("self_folded_faces", s.self_folded_faces);
  o.set("self_folded_flips", s.flow.self_folded_flips);
  o.set("precision", s.options.precision);
  o.set("double_iterations", s.flow.double_iterations);
  o.set("mollified_edges", s.flow.mollified_edges);
  o.set("mollification_delta", s.flow.mollification_delta);
  o.set("max_curvature_error", s.flow.max_curvature_error); // NaN (not computed) -> null
  o.set("seconds_total", seconds_since(s.start));
  o.set("seconds_flow", s.flow.seconds);
  o.set("layout_injective", s.layout_done && s.layout.injective);
  o.set("layout_per_vertex", s.layout_done && s.layout.per_vertex);
  if(s.layout_done) {
    o.set("flipped_faces", s.layout.flipped_faces);
    o.set("max_relative_length_error", s.layout.max_relative_length_error);
    o.set("input_faces_flipped", s.input_faces_flipped);
  } else {
    o.set_null("flipped_faces");
    o.set_null("max_relative_length_error");
    o.set_null("input_faces_flipped");
  }
  o.set("cones", s.cones);
  if(s.have_soup) o.set("unreferenced_vertices", s.unreferenced); else o.set_null("unreferenced_vertices");
  Json_object repair;
  repair.set("requested", s.options.repair);
  repair.set("applied", applied_marker); // replaced by an array of strings below
  o.set("repair", repair);
  if(s.output_written) o.set("output", s.output_path); else o.set_null("output");
  if(!s.subdivision_path.empty()) {
    o.set("subdivision", s.subdivision_path);
    o.set("subdivision_triangles", s.subdivision_triangles);
    o.set("subdivision_faces_flipped", s.subdivision_faces_flipped);
  } else {
    o.set_null("subdivision");
    o.set_null("subdivision_triangles");
    o.set_null("subdivision_faces_flipped");
  }

  std::string text = o.str(2);
  std::string list = "[";
  for(std::size_t i = 0; i < s.repairs.size(); ++i) {
    if(i > 0) list += ", ";
    list += Json_object::quote(s.repairs[i]);
  }
  list += "]";
  // the marker is a string value of the key "applied"; a quote inside any other string value
  // is escaped, so this pattern cannot occur elsewhere
  const std::string pattern = std::string("\"applied\": ") + Json_object::quote(applied_marker);
  const std::size_t at = text.find(pattern);
  if(at != std::string::npos)
    text.replace(at, pattern.size(), "\"applied\": " + list);
  return text + "\n";
}

/// writes the report; prints an error and returns false if it cannot be written
bool write_report(const Run_state& s)
{
  if(!s.report_enabled) return false;
  const std::string text = report_text(s);
  std::FILE* f = std::fopen(s.report_path.c_str(), "wb");
  bool ok = (f != nullptr);
  const int open_errno = errno;
  if(ok) {
    ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    ok = (std::fclose(f) == 0) && ok;
    if(!ok) std::remove(s.report_path.c_str());
  }
  if(!ok) {
    std::fprintf(stderr, "ricci_flow: %s: %s (report '%s'%s%s)\n", RF::status_name(RF::Status::FILE_NOT_WRITABLE),
                 RF::status_message(RF::Status::FILE_NOT_WRITABLE), s.report_path.c_str(),
                 f == nullptr ? ": " : "", f == nullptr ? std::strerror(open_errno) : "");
    return false;
  }
  if(!s.options.quiet) std::printf("wrote %s\n", s.report_path.c_str());
  return true;
}

/// records a failure, prints it, writes the report; returns the exit code 1
int fail(Run_state& s, RF::Status status, const std::string& message)
{
  s.status = RF::status_name(status);
  s.message = message.empty() ? std::string(RF::status_message(status)) : message;
  std::fprintf(stderr, "ricci_flow: %s: %s\n", s.status.c_str(), s.message.c_str());
  std::fflush(stderr);
  write_report(s);
  return 1;
}

// ------------------------------------------------------------------------------------------------
// the disk map

/// true for the statuses after which `check_polygon_soup()` has counted the boundary loops
bool boundary_loops_known(RF::Status s)
{
  return s == RF::Status::OK || s == RF::Status::UNREFERENCED_VERTICES || s == RF::Status::MULTIPLE_COMPONENTS ||
         s == RF::Status::ZERO_LENGTH_EDGE || s == RF::Status::DEGENERATE_TRIANGLE;
}

int run_disk(Run_state& s)
{
  const Options& o = s.options;

  // output paths
  std::string stem = stem_of(o.input);
  if(o.output.empty() || o.report.empty()) {
    const bool need_default_dir = o.output.empty();
    if(need_default_dir) {
      s.output_path = std::string(default_output_directory) + "/" + stem + ".obj";
      if(o.report.empty()) s.report_path = std::string(default_output_directory) + "/" + stem + "_report.json";
      else s.report_path = o.report;
    } else {
      s.output_path = o.output;
      s.report_path = without_extension(o.output) + "_report.json";
    }
  } else {
    s.output_path = o.output;
    s.report_path = o.report;
  }
  // the outputs must not overwrite the input, nor each other
  if(same_file(s.report_path, o.input))
    return fail(s, RF::Status::FILE_NOT_WRITABLE, std::string(RF::status_message(RF::Status::FILE_NOT_WRITABLE)) +
                                                    " (the report '" + s.report_path + "' would overwrite the input)");
  // missing parent directories of the report and of OUT.obj are created (mkdir -p); the report's
  // first, so that it can tell when OUT.obj's directory cannot be made
  {
    std::string error;
    if(!make_parent_directories(s.report_path, error))
      return fail(s, RF::Status::FILE_NOT_WRITABLE, std::string(RF::status_message(RF::Status::FILE_NOT_WRITABLE)) +
                                                      " (report '" + s.report_path + "': " + error + ")");
    s.report_enabled = true;
    if(same_file(s.output_path, o.input) || same_file(s.output_path, s.report_path))
      return fail(s, RF::Status::FILE_NOT_WRITABLE, std::string(RF::status_message(RF::Status::FILE_NOT_WRITABLE)) +
                                                      " (the output '" + s.output_path + "' would overwrite the " +
                                                      (same_file(s.output_path, o.input) ? "input" : "report") + ")");
    if(!make_parent_directories(s.output_path, error))
      return fail(s, RF::Status::FILE_NOT_WRITABLE, std::string(RF::status_message(RF::Status::FILE_NOT_WRITABLE)) +
                                                      " (output '" + s.output_path + "': " + error + ")");
  }

  // read
  RF::Polygon_soup soup;
  {
    std::string detail;
    const RF::Status rs = RF::IO::read_polygon_soup(o.input, soup, &detail);
    if(rs != RF::Status::OK)
      return fail(s, rs, std::string(RF::status_message(rs)) + " (" + o.input + (detail.empty() ? "" : ": " + detail) + ")");
  }
  s.have_soup = true;
  s.vertices = soup.points.size();
  s.faces = soup.polygons.size();
  {
    std::vector<char> used(soup.points.size(), 0);
    for(const auto& p : soup.polygons)
      for(std::size_t v : p) if(v < used.size()) used[v] = 1;
    s.unreferenced = std::size_t(std::count(used.begin(), used.end(), char(0)));
  }

  // check and build
  RF::Input_check_options check_options;
  check_options.allow_unreferenced_vertices = !o.reject_unreferenced;
  check_options.allow_multiple_components = false;
  check_options.allow_degenerate_triangles = o.mollify > 0;
  RF::Intrinsic_triangulation itr;
  RF::Input_report in = RF::make_intrinsic_triangulation(soup, itr, check_options);
  if(o.repair && in.status == RF::Status::INCONSISTENT_ORIENTATION) {
    const std::size_t n = reorient_consistently(soup);
    s.repairs.push_back("reorient " + std::to_string(n) + " faces");
    if(!o.quiet) std::fprintf(stderr, "ricci_flow: repair: reoriented %zu faces\n", n);
    in = RF::make_intrinsic_triangulation(soup, itr, check_options);
  }
  if(in.genus >= 0) s.genus = in.genus;
  if(boundary_loops_known(in.status)) { s.have_boundaries = true; s.boundaries = in.boundary_loops; }
  if(!in)
    return fail(s, in.status, in.message);

  // target
  std::vector<double> interior;
  if(o.has_cones) {
    std::string message;
    const RF::Status cs = read_cones(o.cones_file, soup, itr, interior, s.cones, message);
    if(cs != RF::Status::OK)
      return fail(s, cs, message);
  }
  RF::Flow_target target;
  if(o.boundary == "circle")
    target = RF::make_riemann_map_target(itr, interior);
  else if(o.boundary == "polygon" || o.boundary == "mixed") {
    std::string message;
    const RF::Status ts = o.boundary == "polygon" ? read_corners(o.corners_file, soup, itr, interior, target, message)
                                                  : read_scale(o.scale_file, soup, itr, interior, target, message);
    if(ts != RF::Status::OK)
      return fail(s, ts, message);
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
  settings.method = (o.solver == "gradient") ? RF::Flow_method::GRADIENT_FLOW : RF::Flow_method::NEWTON;
  settings.accuracy = o.tolerance;
  settings.max_iterations = o.max_iterations;
  settings.max_seconds = o.max_seconds;
  settings.flips = o.flips;
  settings.scheme = scheme_of(o.scheme);
  settings.dynamic_flips = o.dynamic_flips;
  settings.record_flips = o.subdivision;
  settings.mollification = o.mollify;
  settings.symmetric_double = o.boundary_flips;
  settings.self_folded_triangles = o.self_folded;
  settings.precision = o.precision == "quad" ? RF::Precision::QUAD : RF::Precision::DOUBLE;
  settings.time_step = o.time_step;
  RF::Flow_callbacks callbacks;
  bool printed_progress = false;
  Clock::time_point last_print = s.start;
  std::size_t last_iteration = 0;
  double last_error = 0, last_step = 0;
  if(!o.quiet) {
    callbacks.on_iteration = [&](const RF::Flow_state& st) {
      last_iteration = st.iteration; last_error = st.max_curvature_error; last_step = st.step;
      const Clock::time_point now = Clock::now();
      if(std::chrono::duration<double>(now - s.start).count() > 1.0 &&
         (!printed_progress || std::chrono::duration<double>(now - last_print).count() >= 0.25)) {
        std::fprintf(stderr, "iteration %zu  max|k-k*| = %.2g  step %.3g\n", st.iteration, st.max_curvature_error, st.step);
        std::fflush(stderr);
        printed_progress = true;
        last_print = now;
      }
      return true;
    };
    callbacks.on_finish = [&](const RF::Flow_result& r) {
      if(printed_progress && r.iterations != 0 && last_iteration == r.iterations)
        std::fprintf(stderr, "iteration %zu  max|k-k*| = %.2g  step %.3g  (%s)\n", last_iteration, last_error, last_step,
                     RF::status_name(r.status));
    };
  }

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
  if(!pr)
    return fail(s, pr.status, pr.message);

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
    sub_points = RF::subdivision_vertex_points(itr, cs, soup.points);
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

  // OBJ: input vertices and faces in input order
  typedef RF::Intrinsic_triangulation::Index Index;
  std::vector<std::array<std::size_t, 3> > triangles(soup.polygons.size());
  for(std::size_t f = 0; f < soup.polygons.size(); ++f)
    for(int k = 0; k < 3; ++k) triangles[f][std::size_t(k)] = soup.polygons[f][std::size_t(k)];
  const std::string header = std::string("ricci_flow ") + program_version + ": flat conformal map (vertex-scaling Ricci flow, " +
                             o.solver + ")\ninput: " + o.input;
  RF::Status ws;
  const bool low = pr.input_corner_uv_low.size() == pr.input_corner_uv.size(); // --precision quad: the second doubles
  if(pr.layout.per_vertex) {
    std::vector<std::array<double, 2> > vertex_uv(soup.points.size(), std::array<double, 2>{{0.0, 0.0}});
    std::vector<std::array<double, 2> > vertex_uv_low(low ? soup.points.size() : 0, std::array<double, 2>{{0.0, 0.0}});
    for(Index c = 0; c < Index(itr.number_of_halfedges()); ++c) {
      vertex_uv[itr.input_vertex(itr.origin(c))] = pr.input_corner_uv[c];
      if(low) vertex_uv_low[itr.input_vertex(itr.origin(c))] = pr.input_corner_uv_low[c];
    }
    ws = RF::IO::write_textured_obj(s.output_path, soup.points, triangles, vertex_uv, header, low ? &vertex_uv_low : nullptr);
  } else {
    std::vector<std::array<std::size_t, 3> > uv_index(soup.polygons.size());
    for(Index f = 0; f < Index(itr.number_of_faces()); ++f)
      for(int k = 0; k < 3; ++k) uv_index[itr.input_face(f)][std::size_t(k)] = std::size_t(3 * f + Index(k));
    // intrinsic corner 3f+k is corner k of input face input_face(f)
    ws = RF::IO::write_textured_obj(s.output_path, soup.points, triangles, pr.input_corner_uv, uv_index, header,
                                    low ? &pr.input_corner_uv_low : nullptr);
  }
  if(ws != RF::Status::OK)
    return fail(s, ws, std::string(RF::status_message(ws)) + " (" + s.output_path + ")");
  s.output_written = true;
  if(!o.quiet) std::printf("wrote %s\n", s.output_path.c_str());
  if(o.subdivision) {
    const std::string stem = ends_with(lower(s.output_path), ".obj") ? s.output_path.substr(0, s.output_path.size() - 4) : s.output_path;
    const std::string path = stem + "_subdivision.obj";
    const RF::Status ss = RF::IO::write_textured_obj(path, sub_points, sub_triangles, sub_uvs, sub_uv_index,
                                                     header + "\ncommon subdivision of the input and the intrinsic triangulation");
    if(ss != RF::Status::OK) {
      std::remove(s.output_path.c_str());
      s.output_written = false;
      return fail(s, ss, std::string(RF::status_message(ss)) + " (" + path + ")");
    }
    s.subdivision_path = path;
    if(!o.quiet) std::printf("wrote %s\n", path.c_str());
  }
  s.status = "OK";
  s.message = RF::status_message(RF::Status::OK);
  if(!write_report(s)) {
    // a run without its report is a failed run: do not leave a result that looks like a success
    std::remove(s.output_path.c_str());
    return 1;
  }
  return 0;
}

int run(int argc, char** argv, Run_state& s)
{
  try {
    if(!parse_command_line(argc, argv, s.options)) return 0;
  } catch(const Usage_error& e) {
    std::fprintf(stderr, "ricci_flow: %s\n%s", e.message.c_str(), short_usage);
    return 2;
  }
  return run_disk(s);
}

} // namespace

int main(int argc, char** argv)
{
#ifdef SIGPIPE
  // output to a closed pipe (`ricci_flow ... | head -1`) fails the write instead of killing the program
  std::signal(SIGPIPE, SIG_IGN);
#endif
  if(argc >= 2 && std::strcmp(argv[1], "cap") == 0) return run_cap_command(argc - 1, argv + 1);
  if(argc >= 2 && std::strcmp(argv[1], "deform") == 0) return run_deform_command(argc - 1, argv + 1);
  std::unique_ptr<Run_state> state;
  auto report_exception = [&state](const char* status, const std::string& message) {
    std::fprintf(stderr, "ricci_flow: %s: %s\n", status, message.c_str());
    if(state) {
      try { state->status = status; state->message = message; write_report(*state); } catch(...) {}
    }
  };
  try {
    state.reset(new Run_state());
    const int code = run(argc, argv, *state);
    std::fflush(stdout);
    return code;
  } catch(const std::bad_alloc&) {
    report_exception(RF::status_name(RF::Status::OUT_OF_MEMORY), RF::status_message(RF::Status::OUT_OF_MEMORY));
  } catch(const std::exception& e) {
    report_exception(RF::status_name(RF::Status::INTERNAL_ERROR),
                     std::string(RF::status_message(RF::Status::INTERNAL_ERROR)) + " (" + e.what() + ")");
  } catch(...) {
    report_exception(RF::status_name(RF::Status::INTERNAL_ERROR), RF::status_message(RF::Status::INTERNAL_ERROR));
  }
  return 1;
}
