// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

// End-to-end tests of the command-line program `ricci_flow` (RICCI_FLOW_PROGRAM): exit codes and
// usage errors (exit 2, `ricci_flow: MESSAGE` naming the problem, `see 'ricci_flow COMMAND
// --help'`), the help of each command, the OBJ contract (input vertices and faces in input order,
// per-vertex or per-corner texture coordinates, positively oriented uv triangles, free boundary
// keeping the boundary lengths, a conformal (vertex-scaling) change of the metric), the
// REPORT.json contract (read with nlohmann-json, strict: no NaN, no Infinity; also on failure),
// default output locations, created output directories, cones, every input Status from a file,
// the file formats (binary OFF, GOCAD .ts through CGAL's reader), --repair's merge of the
// duplicate points of a mesh split at seams, the boundary conditions, flips, schemes and
// precision, `batch` (folders, list files, missing and broken meshes, duplicate names, shards
// and --merge, GNU parallel, Slurm array variables, --timeout, batch cap and batch deform),
// SIGINT and SIGTERM (INTERRUPTED, no partial output), determinism and that the input file is
// never modified; the pictures (`--texture checker|ibfv`, `--svg`: the OBJ names the MTL, which
// names the PNG; the PNG decodes and is not blank; the SVG is well-formed XML; the texture
// coordinates are the map moved by the report's similarity, include/visual_checks.h); on the
// shared corpus (../shared/meshes): the robustness meshes (free boundary and Riemann map, with
// and without --repair, under --max-seconds 10) and a disk that needs flips.
//
// Every report a run writes is recorded with its command and validated against
// doc/Ricci_flow/schema/ at the end, in one call of scripts/validate_reports.py
// (include/report_checks.h): the schema decides the types and the presence of the keys, the
// checks here their values and meanings.
//
// The program runs in a child process (fork + exec) in a fresh directory under /tmp, with stdout
// and stderr captured to files; a run that ends by a signal or exceeds its time limit fails.
// Sections (ricci_flow_test.h): `--part core` needs only the bundled data, `--part corpus` the
// shared corpus.

#include "program_runner.h"
#include "report_checks.h"
#include "ricci_flow_test.h"
#include "visual_checks.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <boost/multiprecision/cpp_bin_float.hpp>

#ifdef CGAL_RICCI_FLOW_HAS_ZLIB
#include <zlib.h>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#ifndef RICCI_FLOW_PROGRAM
#error "RICCI_FLOW_PROGRAM must name the ricci_flow program"
#endif
#ifndef RICCI_FLOW_DATA_DIR
#define RICCI_FLOW_DATA_DIR "examples/Ricci_flow/data"
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef std::array<double, 3> P3;
typedef std::array<double, 2> P2;
typedef std::array<std::size_t, 3> Tri;

namespace {

using report_checks::Json;
using report_checks::str_of;
using report_checks::num_of;
using report_checks::is_null;
using report_checks::is_true;
using report_checks::is_false;
using report_checks::member;

const double pi = 3.14159265358979323846;

std::string tmp_root; // the fresh temporary directory of this run

std::string tmp(const std::string& name) { return tmp_root + "/" + name; }

// ------------------------------------------------------------------------------------------------
// files

bool exists(const std::string& path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

std::string read_bytes(const std::string& path)
{
  std::ifstream f(path.c_str(), std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void write_bytes(const std::string& path, const std::string& data)
{
  std::ofstream f(path.c_str(), std::ios::binary);
  f.write(data.data(), std::streamsize(data.size()));
}

void make_dir(const std::string& path) { mkdir(path.c_str(), 0777); }

std::vector<std::string> list_directory(const std::string& dir)
{
  std::vector<std::string> names;
  if(DIR* d = opendir(dir.c_str())) {
    while(dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if(n != "." && n != "..") names.push_back(n);
    }
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// `path` without its last 4 characters (`.obj`)
std::string without_obj(const std::string& path) { return path.substr(0, path.size() - 4); }

/// `%.17g`: reads back to the same double
std::string num(double x)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

// ------------------------------------------------------------------------------------------------
// running the program

/// runs RICCI_FLOW_PROGRAM with `args` in the directory `cwd` (`options`: time limit, broken
/// stdout, environment, a signal to send); the reports the run writes are recorded for the
/// validator. The checks of the fixed triangulation (the OBJ's faces are a vertex scaling of the
/// input metric) run `disk` with `--flips off` unless the arguments say otherwise; the flips
/// sections test the default inside a `Default_flips` scope.
bool g_flips_off = true;

/// within its scope, `disk` runs with the program's default flips
struct Default_flips
{
  Default_flips() { g_flips_off = false; }
  ~Default_flips() { g_flips_off = true; }
};

Run run_with(const std::string& cwd, const std::vector<std::string>& args, const Run_options& options)
{
  const std::string out_file = tmp("stdout.txt"), err_file = tmp("stderr.txt");
  std::vector<std::string> all;
  all.push_back(RICCI_FLOW_PROGRAM);
  all.insert(all.end(), args.begin(), args.end());
  // (after the command, so that an option missing its value at the end stays the last argument)
  if(g_flips_off && !args.empty() && args[0] == "disk" && std::find(args.begin(), args.end(), "--flips") == args.end())
    all.insert(all.begin() + 2, {"--flips", "off"});
  report_checks::Run_report_recorder recorder(cwd, std::vector<std::string>(all.begin() + 1, all.end()));
  const Run r = run_program(all, cwd, out_file, err_file, options);
  recorder.after();
  return r;
}

Run run_in(const std::string& cwd, const std::vector<std::string>& args, double limit = 120, bool broken_stdout = false)
{
  Run_options o;
  o.limit = limit;
  o.broken_stdout = broken_stdout;
  return run_with(cwd, args, o);
}

Run run(const std::vector<std::string>& args, double limit = 120, bool broken_stdout = false)
{
  return run_in(tmp_root, args, limit, broken_stdout);
}

// ------------------------------------------------------------------------------------------------
// reports: read with nlohmann-json, strictly (report_checks.h); the JSON Schema decides types and
// presence (every report is validated at the end), the checks here values and meanings

/// reads the `disk` report at `path`; checks what its values mean across keys; `ok` is false if
/// the file is missing or not strict JSON
Json load_report(const std::string& path, bool& ok, const std::string& context, const std::string& command = "disk")
{
  Json j = report_checks::load_report(command, path, context, ok);
  if(!ok || command != "disk") return j;
  const std::string status = str_of(j, "status");
  RF_CHECK_MSG((status == "OK") == !is_null(j, "output"), context + ": an output exactly when the status is OK (" + status + ")");
  if(status == "OK") {
    RF_CHECK_MSG(num_of(j, "max_curvature_error") >= 0 && !is_null(j, "flipped_faces") && !is_null(j, "input_faces_flipped"),
                 context + ": OK: a curvature error and the layout's counts");
  }
  if(!is_null(j, "seconds_flow"))
    RF_CHECK_MSG(num_of(j, "seconds_flow") <= num_of(j, "seconds_total") + 1e-9, context + ": seconds_flow <= seconds_total");
  RF_CHECK_MSG(is_null(j, "subdivision") == is_null(j, "subdivision_triangles"), context + ": subdivision fields together");
  const Json& repair = member(j, "repair");
  if(is_false(repair, "requested")) RF_CHECK_MSG(member(repair, "applied").empty(), context + ": a repair applied without --repair");
  return j;
}

// ------------------------------------------------------------------------------------------------
// meshes

struct Mesh
{
  std::vector<P3> points;
  std::vector<Tri> faces;
};

/// a minimal OFF reader (for the test's own files and the bundled data)
bool read_off(const std::string& path, Mesh& m)
{
  std::ifstream in(path.c_str());
  std::string word;
  std::size_t nv = 0, nf = 0, ne = 0;
  if(!(in >> word) || word != "OFF" || !(in >> nv >> nf >> ne)) return false;
  m.points.resize(nv);
  for(P3& p : m.points)
    for(double& x : p) {
      std::string t;
      if(!(in >> t)) return false;
      x = std::strtod(t.c_str(), nullptr);
    }
  m.faces.resize(nf);
  for(Tri& f : m.faces) {
    std::size_t n = 0;
    if(!(in >> n) || n != 3 || !(in >> f[0] >> f[1] >> f[2])) return false;
  }
  return true;
}

std::string off_text(const Mesh& m)
{
  std::string s = "OFF\n" + std::to_string(m.points.size()) + " " + std::to_string(m.faces.size()) + " 0\n";
  for(const P3& p : m.points) s += num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
  for(const Tri& f : m.faces) s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  return s;
}

/// the OBJ file the program writes
struct Obj
{
  bool parsed = false;
  bool textured_faces = true; // every face entry is `a/t`
  std::vector<P3> v;
  std::vector<P2> vt;
  std::vector<Tri> f, ft;     // 0-based vertex and texture indices
  std::string mtllib, usemtl; // the material (--texture), once each
};

Obj read_obj(const std::string& path)
{
  Obj o;
  std::ifstream in(path.c_str());
  if(!in) return o;
  std::string line;
  while(std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    if(!(ls >> key) || key[0] == '#') continue;
    if(key == "v") {
      P3 p; std::string t[3];
      if(!(ls >> t[0] >> t[1] >> t[2])) return o;
      for(int k = 0; k < 3; ++k) p[std::size_t(k)] = std::strtod(t[k].c_str(), nullptr);
      o.v.push_back(p);
    } else if(key == "vt") {
      P2 p; std::string t[2];
      if(!(ls >> t[0] >> t[1])) return o;
      for(int k = 0; k < 2; ++k) p[std::size_t(k)] = std::strtod(t[k].c_str(), nullptr);
      o.vt.push_back(p);
    } else if(key == "f") {
      Tri a{}, b{};
      std::string t;
      int k = 0;
      while(ls >> t) {
        if(k == 3) return o;
        const std::size_t slash = t.find('/');
        if(slash == std::string::npos || t.find('/', slash + 1) != std::string::npos) o.textured_faces = false;
        const long vi = std::strtol(t.c_str(), nullptr, 10);
        const long ti = slash == std::string::npos ? 0 : std::strtol(t.c_str() + slash + 1, nullptr, 10);
        if(vi < 1 || ti < 1) o.textured_faces = false;
        a[std::size_t(k)] = std::size_t(vi - 1);
        b[std::size_t(k)] = std::size_t(ti - 1);
        ++k;
      }
      if(k != 3) return o;
      o.f.push_back(a);
      o.ft.push_back(b);
    } else if(key == "mtllib" || key == "usemtl") {
      std::string& name = key == "mtllib" ? o.mtllib : o.usemtl;
      if(!name.empty() || !(ls >> name)) return o;
    } else
      return o; // the program writes nothing else
  }
  for(const Tri& t : o.f) for(std::size_t i : t) if(i >= o.v.size()) return o;
  for(const Tri& t : o.ft) for(std::size_t i : t) if(i >= o.vt.size()) return o;
  o.parsed = true;
  return o;
}

double dist3(const P3& a, const P3& b) { return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2])); }
double dist2(const P2& a, const P2& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

/// undirected edges with their face counts
std::map<std::pair<std::size_t, std::size_t>, int> edge_faces(const std::vector<Tri>& faces)
{
  std::map<std::pair<std::size_t, std::size_t>, int> e;
  for(const Tri& t : faces)
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = t[std::size_t(k)], b = t[std::size_t((k + 1) % 3)];
      ++e[std::make_pair((std::min)(a, b), (std::max)(a, b))];
    }
  return e;
}

std::vector<char> boundary_vertices(const Mesh& m)
{
  std::vector<char> b(m.points.size(), 0);
  for(const auto& e : edge_faces(m.faces)) if(e.second == 1) b[e.first.first] = b[e.first.second] = 1;
  return b;
}

/// checks an OBJ written by the program against the input `m`: vertices in order, faces in order,
/// positively oriented uv triangles (exact), boundary lengths kept, and a conformal change of the
/// metric: per face, u_i = w_ij + w_ik - w_jk with w = log(uv length / 3D length) must give the same
/// u_i in every face around vertex i, and u = 0 on the boundary (free boundary: u fixed to 0; with
/// `free_boundary` false, for the other boundary conditions, the two boundary checks are skipped)
void check_obj_against(const Obj& o, const Mesh& m, bool per_vertex, const std::string& context,
                       double length_tolerance = 1e-9, double conformal_tolerance = 1e-7, bool free_boundary = true)
{
  RF_CHECK_MSG(o.parsed, context + ": the OBJ does not parse");
  if(!o.parsed) return;
  RF_CHECK_MSG(o.textured_faces, context + ": faces are not all 'f a/t b/t c/t'");
  RF_CHECK_MSG(o.v.size() == m.points.size(), context + ": number of v lines");
  bool same_points = o.v.size() == m.points.size();
  for(std::size_t i = 0; same_points && i < o.v.size(); ++i) same_points = (o.v[i] == m.points[i]);
  RF_CHECK_MSG(same_points, context + ": v lines differ from the input vertices");
  RF_CHECK_MSG(o.f == m.faces, context + ": faces differ from the input faces (indices or order)");
  if(per_vertex) {
    RF_CHECK_MSG(o.vt.size() == o.v.size(), context + ": per-vertex vt count");
    RF_CHECK_MSG(o.ft == o.f, context + ": per-vertex faces are not f a/a b/b c/c");
  }
  if(o.f != m.faces || o.ft.size() != o.f.size()) return;
  std::size_t bad_orientation = 0;
  for(const Tri& t : o.ft)
    if(CGAL::orientation(K::Point_2(o.vt[t[0]][0], o.vt[t[0]][1]), K::Point_2(o.vt[t[1]][0], o.vt[t[1]][1]),
                         K::Point_2(o.vt[t[2]][0], o.vt[t[2]][1])) != CGAL::POSITIVE)
      ++bad_orientation;
  RF_CHECK_MSG(bad_orientation == 0, context + ": " + std::to_string(bad_orientation) + " uv triangles not positively oriented");
  // boundary edges keep their length
  const auto ef = edge_faces(m.faces);
  double worst_boundary = 0;
  std::vector<double> u_sum(m.points.size(), 0), u_min(m.points.size(), 1e300), u_max(m.points.size(), -1e300);
  for(std::size_t f = 0; f < m.faces.size(); ++f) {
    double w[3];
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = m.faces[f][std::size_t(k)], b = m.faces[f][std::size_t((k + 1) % 3)];
      const double l3 = dist3(m.points[a], m.points[b]);
      const double l2 = dist2(o.vt[o.ft[f][std::size_t(k)]], o.vt[o.ft[f][std::size_t((k + 1) % 3)]]);
      w[k] = std::log(l2 / l3);
      if(ef.at(std::make_pair((std::min)(a, b), (std::max)(a, b))) == 1)
        worst_boundary = (std::max)(worst_boundary, std::abs(l2 - l3) / l3);
    }
    // edge k joins corners k and k+1: u_k = w_k + w_{k+2} - w_{k+1}
    for(int k = 0; k < 3; ++k) {
      const double u = w[k] + w[(k + 2) % 3] - w[(k + 1) % 3];
      const std::size_t v = m.faces[f][std::size_t(k)];
      u_min[v] = (std::min)(u_min[v], u);
      u_max[v] = (std::max)(u_max[v], u);
      u_sum[v] = u;
    }
  }
  if(free_boundary) RF_CHECK_MSG(worst_boundary <= length_tolerance, context + ": boundary length relative error " + num(worst_boundary));
  const std::vector<char> on_boundary = boundary_vertices(m);
  double worst_spread = 0, worst_boundary_u = 0;
  for(std::size_t v = 0; v < m.points.size(); ++v) {
    if(u_min[v] > u_max[v]) continue; // unreferenced
    worst_spread = (std::max)(worst_spread, u_max[v] - u_min[v]);
    if(on_boundary[v]) worst_boundary_u = (std::max)(worst_boundary_u, std::abs(u_sum[v]));
  }
  RF_CHECK_MSG(worst_spread <= conformal_tolerance, context + ": not a vertex scaling of the input metric, u spread " + num(worst_spread));
  if(free_boundary) RF_CHECK_MSG(worst_boundary_u <= conformal_tolerance, context + ": u on the boundary not 0: " + num(worst_boundary_u));
}

/// the corner angle of uv triangle (a, b, c) at a
double uv_angle(const P2& a, const P2& b, const P2& c)
{
  const double x1 = b[0] - a[0], y1 = b[1] - a[1], x2 = c[0] - a[0], y2 = c[1] - a[1];
  return std::atan2(std::abs(x1 * y2 - y1 * x2), x1 * x2 + y1 * y2);
}

/// the per-vertex uv of an OBJ with per-vertex texture coordinates (vt i belongs to v i)
double max_uv_difference(const Obj& a, const Obj& b)
{
  if(!a.parsed || !b.parsed || a.vt.size() != b.vt.size()) return 1e300;
  double d = 0;
  for(std::size_t i = 0; i < a.vt.size(); ++i) d = (std::max)(d, dist2(a.vt[i], b.vt[i]));
  return d;
}

// small soups

/// a hexagonal fan: centre 0 lifted to height h, ring 1..6 on the unit circle (side 1)
Mesh hexagon_fan(double h)
{
  Mesh m;
  m.points.push_back(P3{{0, 0, h}});
  for(int i = 0; i < 6; ++i) m.points.push_back(P3{{std::cos(i * pi / 3), std::sin(i * pi / 3), 0}});
  for(std::size_t i = 0; i < 6; ++i) m.faces.push_back(Tri{{0, 1 + i, 1 + (i + 1) % 6}});
  return m;
}

std::string soup_off(const std::vector<P3>& pts, const std::vector<std::vector<long> >& faces)
{
  std::string s = "OFF\n" + std::to_string(pts.size()) + " " + std::to_string(faces.size()) + " 0\n";
  for(const P3& p : pts) s += num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
  for(const auto& f : faces) {
    s += std::to_string(f.size());
    for(long i : f) s += " " + std::to_string(i);
    s += "\n";
  }
  return s;
}

std::vector<std::vector<long> > faces_of(const Mesh& m)
{
  std::vector<std::vector<long> > f;
  for(const Tri& t : m.faces) f.push_back({long(t[0]), long(t[1]), long(t[2])});
  return f;
}

// ------------------------------------------------------------------------------------------------
// tests

const std::string data_dir = RICCI_FLOW_DATA_DIR;
const std::string nefertiti = data_dir + "/nefertiti.off";

/// a usage error: exit 2, `ricci_flow: MESSAGE` (naming `names`, if not empty) then `see
/// 'ricci_flow[ COMMAND] --help'` on stderr, nothing on stdout; checked, `line` names the case
void check_usage_error(const Run& r, const std::string& line, const std::string& names, const std::string& command = "")
{
  RF_CHECK_MSG(r.exited && r.code == 2, "usage error expected for" + line + ": " + describe(r));
  const std::string see = "see 'ricci_flow " + (command.empty() ? std::string() : command + " ") + "--help'";
  RF_CHECK_MSG(r.err.compare(0, 12, "ricci_flow: ") == 0 && r.err.find(see) != std::string::npos,
               "'ricci_flow: MESSAGE' and \"" + see + "\" on stderr for" + line + ": " + r.err.substr(0, 300));
  if(!names.empty())
    RF_CHECK_MSG(r.err.find(names) != std::string::npos, "the message names '" + names + "' for" + line + ": " + r.err.substr(0, 300));
  RF_CHECK_MSG(r.err.find("usage:") == std::string::npos, "no 'usage:' line any more for" + line);
  RF_CHECK_MSG(r.out.empty(), "nothing on stdout for" + line + ": " + r.out.substr(0, 200));
}

std::string quoted_line(const std::vector<std::string>& args)
{
  std::string line;
  for(const std::string& a : args) line += " '" + a + "'";
  return line;
}

void test_usage_errors()
{
  const std::string usage_dir = tmp("usage");
  make_dir(usage_dir);
  // the arguments, what the message must name ("" for no check), the command of the help hint
  struct Bad { std::vector<std::string> args; std::string names, command; };
  const std::vector<Bad> bad = {
    {{}, "subcommand", ""},
    {{"frobnicate"}, "frobnicate", ""},
    {{"frobnicate", nefertiti}, "frobnicate", ""},
    {{"disk"}, "INPUT", "disk"},
    {{"disk", "--solver", "newton"}, "INPUT", "disk"},
    {{"disk", nefertiti, "--frobnicate"}, "--frobnicate", "disk"},
    {{"disk", nefertiti, "-x"}, "-x", "disk"},
    {{"disk", nefertiti, "--solver", "bogus"}, "--solver", "disk"},
    {{"disk", nefertiti, "--solver", ""}, "--solver", "disk"},
    {{"disk", nefertiti, "--boundary", "fixed"}, "--boundary", "disk"},
    {{"disk", nefertiti, "--tolerance", "-1"}, "--tolerance", "disk"},
    {{"disk", nefertiti, "--tolerance", "abc"}, "--tolerance", "disk"},
    {{"disk", nefertiti, "--tolerance", "nan"}, "--tolerance", "disk"},
    {{"disk", nefertiti, "--tolerance", "inf"}, "--tolerance", "disk"},
    {{"disk", nefertiti, "--tolerance", "0"}, "--tolerance", "disk"},
    {{"disk", nefertiti, "--tolerance", "1e-8x"}, "--tolerance", "disk"},
    {{"disk", nefertiti, "--tolerance", ""}, "--tolerance", "disk"},
    {{"disk", nefertiti, "--tolerance"}, "--tolerance", "disk"},
    {{"disk", nefertiti, "--solver"}, "--solver", "disk"},
    {{"disk", nefertiti, "--boundary"}, "--boundary", "disk"},
    {{"disk", nefertiti, "--cones"}, "--cones", "disk"},
    {{"disk", nefertiti, "-o"}, "--output", "disk"},
    {{"disk", nefertiti, "--report"}, "--report", "disk"},
    {{"disk", nefertiti, "--max-iterations"}, "--max-iterations", "disk"},
    {{"disk", nefertiti, "--max-iterations", "foo"}, "--max-iterations", "disk"},
    {{"disk", nefertiti, "--max-iterations", "0"}, "--max-iterations", "disk"},
    {{"disk", nefertiti, "--max-iterations", "-3"}, "--max-iterations", "disk"},
    {{"disk", nefertiti, "--max-iterations", "1.5"}, "--max-iterations", "disk"},
    {{"disk", nefertiti, "--max-iterations", "1234567890123456789012"}, "--max-iterations", "disk"},
    {{"disk", nefertiti, "--max-seconds", "-1"}, "--max-seconds", "disk"},
    {{"disk", nefertiti, "--time-step", "0"}, "--time-step", "disk"},
    {{"disk", nefertiti, "--mollify", "1"}, "--mollify", "disk"},
    {{"disk", nefertiti, "-o", ""}, "-o", "disk"},
    {{"disk", nefertiti, "--report", ""}, "--report", "disk"},
    {{"disk", nefertiti, nefertiti}, nefertiti, "disk"},
    {{"disk", nefertiti, "--repair=maybe"}, "--repair", "disk"},
    {{"cap", nefertiti, "--flow", "2"}, "--flow", "cap"},
    {{"cap", nefertiti, "--flow", "-0.5"}, "", "cap"},
    {{"deform", nefertiti, "--frames", "1"}, "--frames", "deform"},
    {{"deform", nefertiti, "--frames", "2.5"}, "--frames", "deform"},
    {{"batch"}, "COMMAND", "batch"},
    {{"batch", "frobnicate", nefertiti, "-o", "out"}, "frobnicate", "batch"},
    {{"batch", "disk", nefertiti}, "--output", "batch disk"},
    {{"batch", "disk", "-o", "out"}, "INPUT", "batch disk"},
    {{"batch", "disk", nefertiti, "-o", "out", "--timeout", "0"}, "--timeout", "batch disk"},
    {{"batch", "disk", nefertiti, "-o", "out", "--max-iterations", "foo"}, "--max-iterations", "batch disk"},
    {{"batch", "disk", nefertiti, "-o", "out", "--shard", "0/2"}, "--shard", "batch disk"},
    {{"batch", "disk", nefertiti, "-o", "out", "--shard", "3/2"}, "--shard", "batch disk"},
    {{"batch", "disk", nefertiti, "-o", "out", "--shard", "x"}, "--shard", "batch disk"},
    {{"batch", "disk", nefertiti, "-o", "out", "--shard", "1/0"}, "--shard", "batch disk"},
    {{"batch", "--merge", "a", "b"}, "-o", "batch"},
    {{"disk", nefertiti, "--texture", "stripes"}, "--texture", "disk"},
    {{"disk", nefertiti, "--texture"}, "--texture", "disk"},
    {{"disk", nefertiti, "--svg"}, "--svg", "disk"},
    {{"cap", nefertiti, "--texture", "ibfv"}, "--texture", "cap"},
    {{"deform", nefertiti, "--glb"}, "--glb", "deform"},
    // one FILE for every mesh of a batch: not an option of batch
    {{"batch", "disk", nefertiti, "-o", "out", "--svg", "a.svg"}, "--svg", "batch disk"},
    {{"batch", "deform", nefertiti, "-o", "out", "--glb", "a.glb"}, "--glb", "batch deform"},
  };
  for(const Bad& b : bad) {
    const Run r = run_in(usage_dir, b.args);
    check_usage_error(r, quoted_line(b.args), b.names, b.command);
  }
  // a usage error writes nothing
  RF_CHECK_MSG(list_directory(usage_dir).empty(), "files written on usage errors");

  // help: exit 0, on stdout, naming the command (its usage line) and its options
  struct Help { std::vector<std::string> args; std::string usage; std::vector<std::string> names; };
  const std::vector<Help> helps = {
    {{"--help"}, "ricci_flow", {"disk", "cap", "deform", "batch", "--version"}},
    {{"-h"}, "ricci_flow", {"disk", "cap", "deform", "batch"}},
    {{"disk", "--help"}, "ricci_flow disk", {"INPUT", "--output", "--report", "--quiet", "--boundary", "--cones", "--corners", "--scale",
                                             "--solver", "--tolerance", "--max-iterations", "--max-seconds", "--time-step", "--flips",
                                             "--scheme", "--precision", "--repair", "--subdivision", "--mollify", "SIGTERM"}},
    {{"disk", nefertiti, "-h"}, "ricci_flow disk", {"--solver", "--boundary"}},
    {{"cap", "--help"}, "ricci_flow cap", {"INPUT", "--output", "--report", "--flow", "CAP_OVERHANGS"}},
    {{"deform", "--help"}, "ricci_flow deform", {"INPUT", "--output", "--frames", "--epsilon"}},
    {{"batch", "--help"}, "ricci_flow batch", {"disk", "cap", "deform", "--merge", "--shard", "SLURM_ARRAY_TASK_ID", "batch.csv"}},
    {{"batch", "disk", "--help"}, "ricci_flow batch disk", {"INPUT", "--output", "--shard", "--timeout", "--quiet", "--boundary", "--solver"}},
    {{"batch", "cap", "--help"}, "ricci_flow batch cap", {"--shard", "--timeout", "--flow"}},
  };
  for(const Help& h : helps) {
    const Run r = run_in(usage_dir, h.args);
    const std::string line = quoted_line(h.args);
    RF_CHECK_MSG(r.exited && r.code == 0, "help" + line + ": " + describe(r));
    RF_CHECK_MSG(r.out.find("Usage: " + h.usage + " ") != std::string::npos, "help" + line + ": the usage line names '" + h.usage + "': " + r.out.substr(0, 300));
    for(const std::string& n : h.names) RF_CHECK_MSG(r.out.find(n) != std::string::npos, "help" + line + " does not name " + n);
    RF_CHECK_MSG(r.err.empty(), "help" + line + ": nothing on stderr");
  }
  for(const std::vector<std::string>& args : {std::vector<std::string>{"--version"},
                                             std::vector<std::string>{"disk", nefertiti, "--version"}}) {
    const Run r = run_in(usage_dir, args);
    RF_CHECK_MSG(r.exited && r.code == 0, "--version: " + describe(r));
    RF_CHECK_MSG(r.out.find("ricci_flow") != std::string::npos && r.out.find_first_of("0123456789") != std::string::npos,
                 "--version prints a version");
  }
  RF_CHECK_MSG(list_directory(usage_dir).empty(), "files written by --help or --version");
  // stdout a pipe nobody reads: the program must not die of SIGPIPE
  {
    const Run r = run_in(usage_dir, {"--help"}, 120, true);
    RF_CHECK_MSG(r.exited, "--help into a closed pipe: " + describe(r));
    const Run d = run({"disk", nefertiti, "-o", tmp("pipe/out.obj")}, 120, true);
    RF_CHECK_MSG(d.exited && (d.code == 0 || d.code == 1), "a run with stdout a closed pipe: " + describe(d));
    RF_CHECK(exists(tmp("pipe/out.obj")));
  }
  // --name=value is accepted
  const Run r = run({"disk", nefertiti, "--tolerance=1e-9", "--solver=newton", "--quiet", "-o", tmp("inline/out.obj")});
  RF_CHECK_MSG(r.exited && r.code == 0, "--tolerance=1e-9: " + describe(r));
  RF_CHECK_MSG(r.out.empty(), "--quiet prints nothing on stdout");
}

/// one successful run on nefertiti with `solver`; returns its OBJ
Obj test_nefertiti(const Mesh& nef, const std::string& solver, const std::string& tolerance)
{
  const std::string out = tmp("nef_" + solver + "/map.obj"), rep = tmp("nef_" + solver + "/report.json");
  const Run r = run({"disk", nefertiti, "--solver", solver, "--tolerance", tolerance, "-o", out, "--report", rep});
  const std::string ctx = "nefertiti " + solver;
  RF_CHECK_MSG(r.exited && r.code == 0, ctx + ": " + describe(r));
  RF_CHECK_MSG(r.out.find("wrote") != std::string::npos, ctx + ": 'wrote' lines without --quiet");
  const Obj o = read_obj(out);
  check_obj_against(o, nef, true, ctx);
  bool ok = false;
  const Json j = load_report(rep, ok, ctx);
  if(ok) {
    RF_CHECK_MSG(str_of(j, "status") == "OK", ctx + ": status " + str_of(j, "status"));
    RF_CHECK(num_of(j, "vertices") == double(nef.points.size()));
    RF_CHECK(num_of(j, "faces") == double(nef.faces.size()));
    RF_CHECK(num_of(j, "genus") == 0);
    RF_CHECK(num_of(j, "boundaries") == 1);
    RF_CHECK(num_of(j, "iterations") >= 1);
    RF_CHECK(num_of(j, "factorizations") >= 1);
    RF_CHECK_MSG(num_of(j, "max_curvature_error") <= std::strtod(tolerance.c_str(), nullptr),
                 ctx + ": max_curvature_error " + num(num_of(j, "max_curvature_error")));
    RF_CHECK(num_of(j, "seconds_flow") <= num_of(j, "seconds_total"));
    RF_CHECK(str_of(j, "solver") == solver);
    RF_CHECK(num_of(j, "cones") == 0);
    RF_CHECK(is_false(member(j, "repair"), "requested") && member(member(j, "repair"), "applied").empty());
  }
  return o;
}

void test_success(const Mesh& nef)
{
  const Obj newton = test_nefertiti(nef, "newton", "1e-10");
  // the layout error grows like (number of vertices) x (curvature error): 1e-12 keeps the boundary
  // lengths within 1e-9
  const Obj gradient = test_nefertiti(nef, "gradient", "1e-12");
  // the two solvers reach the same flat metric (the unique minimiser), and the layout is built
  // the same way, so the uv agree up to the accuracy
  RF_CHECK_MSG(max_uv_difference(newton, gradient) < 1e-6, "newton vs gradient uv: " + num(max_uv_difference(newton, gradient)));

  // a curved hexagonal fan: the flat free-boundary metric keeps the ring (side 1) and makes the
  // spokes 1 too (the only flat metric with u = 0 on the ring is the regular hexagon)
  const Mesh fan = hexagon_fan(0.6);
  write_bytes(tmp("fan.off"), off_text(fan));
  const Run r = run({"disk", tmp("fan.off"), "-o", tmp("fan/fan.obj"), "--quiet"});
  RF_CHECK_MSG(r.exited && r.code == 0, "fan: " + describe(r));
  const Obj o = read_obj(tmp("fan/fan.obj"));
  check_obj_against(o, fan, true, "fan");
  if(o.parsed && o.vt.size() == 7) {
    double worst = 0;
    for(std::size_t i = 1; i <= 6; ++i) {
      worst = (std::max)(worst, std::abs(dist2(o.vt[0], o.vt[i]) - 1));
      worst = (std::max)(worst, std::abs(dist2(o.vt[i], o.vt[1 + i % 6]) - 1));
    }
    RF_CHECK_MSG(worst < 1e-9, "fan: not the regular hexagon, error " + num(worst));
  }
  bool ok = false;
  const Json j = load_report(tmp("fan/fan_report.json"), ok, "fan");
  if(ok) RF_CHECK(str_of(j, "status") == "OK");

  // determinism: two runs give byte-identical OBJ files
  for(const std::string solver : {"newton", "gradient"}) {
    const Run a = run({"disk", nefertiti, "--solver", solver, "-o", tmp("det/a.obj"), "--quiet"});
    const Run b = run({"disk", nefertiti, "--solver", solver, "-o", tmp("det/b.obj"), "--quiet"});
    RF_CHECK(a.exited && a.code == 0 && b.exited && b.code == 0);
    const std::string ta = read_bytes(tmp("det/a.obj")), tb = read_bytes(tmp("det/b.obj"));
    RF_CHECK_MSG(!ta.empty() && ta == tb, "two " + solver + " runs give different OBJ files");
  }
}

/// `disk --texture checker|ibfv --svg FILE`: the OBJ names <OUT stem>.mtl, which names the PNG
/// beside it; the PNG decodes and is not blank; the texture coordinates are the map of a run
/// without --texture moved by the report's similarity (uv_scale, uv_offset) into the unit square,
/// and, that similarity undone, still the flat conformal map with the free boundary; the SVG is
/// well-formed XML with at least one element per face (the layout's triangles)
void test_pictures(const Mesh& nef)
{
  const Run plain = run({"disk", nefertiti, "-o", tmp("pictures/plain.obj"), "--quiet"});
  RF_CHECK_MSG(plain.exited && plain.code == 0, "disk without --texture: " + describe(plain));
  const Obj base = read_obj(tmp("pictures/plain.obj"));
  RF_CHECK(base.parsed && base.mtllib.empty() && base.usemtl.empty());
  for(const std::string kind : {"checker", "ibfv"}) {
    const std::string ctx = "disk --texture " + kind;
    const std::string obj = tmp("pictures/" + kind + ".obj"), svg = tmp("pictures/" + kind + "_layout.svg");
    std::vector<std::string> args = {"disk", nefertiti, "-o", obj, "--texture", kind, "--svg", svg};
    if(kind == "ibfv") { args.push_back("--boundary"); args.push_back("circle"); }
    const Run r = run(args);
    RF_CHECK_MSG(r.exited && r.code == 0, ctx + ": " + describe(r));
    const std::string mtl = without_obj(obj) + ".mtl", png = without_obj(obj) + "_" + kind + ".png";
    for(const std::string& f : {mtl, png, svg})
      RF_CHECK_MSG(r.out.find("wrote " + f) != std::string::npos, ctx + ": no 'wrote " + f + "' line: " + r.out);
    bool ok = false;
    const Json j = load_report(without_obj(obj) + "_report.json", ok, ctx);
    if(!ok) continue;
    RF_CHECK_MSG(str_of(j, "status") == "OK", ctx + ": " + str_of(j, "status"));
    RF_CHECK_MSG(str_of(j, "texture") == kind && str_of(j, "material") == mtl && str_of(j, "texture_image") == png &&
                 str_of(j, "svg") == svg, ctx + ": the report names the texture, the MTL, the PNG and the SVG");
    // the files: the OBJ names the MTL, the MTL the PNG; the PNG decodes and is not blank
    const std::string image = visual_checks::check_obj_material(obj, mtl, kind, ctx);
    RF_CHECK_MSG(image == png, ctx + ": the MTL names " + image + ", not " + png);
    CGAL::Ricci_flow::Image im;
    if(visual_checks::check_png(png, ctx, im)) {
      RF_CHECK_MSG(im.width == 512 && im.height == 512, ctx + ": a 512 x 512 texture");
      // the checkerboard has the colours of its two kinds of squares (and of the grid line along
      // their sides); the flow texture is noise advected and blended (many grey levels under a
      // colour ramp)
      const std::size_t colours = visual_checks::distinct_colours(im);
      if(kind == "checker") RF_CHECK_MSG(colours >= 2 && colours <= 3, ctx + ": " + std::to_string(colours) + " colours in a checkerboard");
      else RF_CHECK_MSG(colours > 1000, ctx + ": only " + std::to_string(colours) + " colours in the flow texture");
    }
    visual_checks::check_svg(svg, ctx, nef.faces.size());
    const Obj o = read_obj(obj);
    RF_CHECK_MSG(o.parsed && o.mtllib == kind + ".mtl", ctx + ": mtllib " + o.mtllib);
    RF_CHECK_MSG(o.usemtl == kind, ctx + ": usemtl " + o.usemtl);
    if(!o.parsed || o.vt.size() != o.v.size()) { RF_CHECK_MSG(false, ctx + ": per-vertex texture coordinates"); continue; }
    // in the unit square, filling it along one side
    double lo = 1e300, hi = -1e300;
    for(const P2& p : o.vt) for(double x : p) { lo = (std::min)(lo, x); hi = (std::max)(hi, x); }
    RF_CHECK_MSG(lo >= -1e-12 && hi <= 1 + 1e-12 && hi - lo >= 1 - 1e-9, ctx + ": the texture coordinates span [" + num(lo) + ", " + num(hi) + "]");
    const double scale = num_of(j, "uv_scale");
    const Json& offset = member(j, "uv_offset");
    RF_CHECK_MSG(scale > 0 && offset.is_array() && offset.size() == 2, ctx + ": uv_scale and uv_offset");
    if(!(scale > 0) || !offset.is_array() || offset.size() != 2) continue;
    const double ox = offset[0].get<double>(), oy = offset[1].get<double>();
    // the similarity undone: the flat conformal map again
    Obj undone = o;
    for(P2& p : undone.vt) p = P2{{(p[0] - ox) / scale, (p[1] - oy) / scale}};
    if(kind == "checker") {
      double d = 0;
      for(std::size_t i = 0; i < o.vt.size() && i < base.vt.size(); ++i)
        d = (std::max)(d, dist2(o.vt[i], P2{{scale * base.vt[i][0] + ox, scale * base.vt[i][1] + oy}}));
      RF_CHECK_MSG(base.vt.size() == o.vt.size() && d <= 1e-12, ctx + ": vt is not uv_scale * map + uv_offset (" + num(d) + ")");
      check_obj_against(undone, nef, true, ctx + " (similarity undone)");
    } else
      check_obj_against(undone, nef, true, ctx + " (similarity undone)", 1e-9, 1e-7, false);
  }
  // without --texture and --svg: no material, the texture keys null
  bool ok = false;
  const Json j = load_report(tmp("pictures/plain_report.json"), ok, "disk without --texture");
  if(ok)
    RF_CHECK(is_null(j, "texture") && is_null(j, "material") && is_null(j, "texture_image") && is_null(j, "uv_scale") &&
             is_null(j, "uv_offset") && is_null(j, "svg"));
  RF_CHECK(list_directory(tmp("pictures")).size() == 2 + 2 * 5);
}

/// a .glb read back: its JSON chunk and its binary chunk (empty JSON if the file is not a glb)
struct Glb_file
{
  Json json;
  std::string bin;
  /// the float accessor `a` (every component, in order)
  std::vector<float> floats(int a) const
  {
    std::vector<float> out;
    if(!json.contains("accessors") || a < 0 || a >= int(json["accessors"].size())) return out;
    const Json& acc = json["accessors"][std::size_t(a)];
    const Json& view = json["bufferViews"][std::size_t(acc["bufferView"].get<int>())];
    const std::size_t components = acc["type"] == "SCALAR" ? 1 : acc["type"] == "VEC2" ? 2 : 3;
    const std::size_t offset = view.value("byteOffset", std::size_t(0)) + acc.value("byteOffset", std::size_t(0));
    const std::size_t n = acc["count"].get<std::size_t>() * components;
    if(acc["componentType"] != 5126 || offset + 4 * n > bin.size()) return out;
    out.resize(n);
    std::memcpy(out.data(), bin.data() + offset, 4 * n);
    return out;
  }
  /// the 32-bit index accessor `a`
  std::vector<std::uint32_t> indices(int a) const
  {
    std::vector<std::uint32_t> out;
    if(!json.contains("accessors") || a < 0 || a >= int(json["accessors"].size())) return out;
    const Json& acc = json["accessors"][std::size_t(a)];
    const Json& view = json["bufferViews"][std::size_t(acc["bufferView"].get<int>())];
    const std::size_t offset = view.value("byteOffset", std::size_t(0)) + acc.value("byteOffset", std::size_t(0));
    const std::size_t n = acc["count"].get<std::size_t>();
    if(acc["componentType"] != 5125 || offset + 4 * n > bin.size()) return out;
    out.resize(n);
    std::memcpy(out.data(), bin.data() + offset, 4 * n);
    return out;
  }
  /// the first primitive's attribute `name` (-1: none)
  int attribute(const std::string& name) const
  {
    if(!json.contains("meshes")) return -1;
    const Json& a = json["meshes"][0]["primitives"][0]["attributes"];
    return a.contains(name) ? a[name].get<int>() : -1;
  }
};

Glb_file read_glb(const std::string& path)
{
  Glb_file g;
  const std::string s = read_bytes(path);
  auto u32 = [&](std::size_t i) { std::uint32_t x = 0; if(i + 4 <= s.size()) std::memcpy(&x, s.data() + i, 4); return x; };
  if(s.size() < 20 || u32(0) != 0x46546C67u || u32(16) != 0x4E4F534Au) return g;
  const std::size_t jl = u32(12);
  if(20 + jl > s.size()) return g;
  try { g.json = Json::parse(s.substr(20, jl)); } catch(...) { return g; }
  if(20 + jl + 8 <= s.size() && u32(20 + jl + 4) == 0x004E4942u) g.bin = s.substr(20 + jl + 8, u32(20 + jl));
  return g;
}

/// the area-weighted mean over the triangles of the aspect ratio sigma_max / sigma_min of the
/// texture map (the affine map of each texture triangle onto its triangle in space) of a glb mesh
double glb_mean_aspect_ratio(const Glb_file& g, std::size_t& triangles)
{
  const std::vector<float> p = g.floats(g.attribute("POSITION")), t = g.floats(g.attribute("TEXCOORD_0"));
  const std::vector<std::uint32_t> idx = g.indices(g.json.contains("meshes") ? g.json["meshes"][0]["primitives"][0].value("indices", -1) : -1);
  triangles = idx.size() / 3;
  double sum = 0, area = 0;
  for(std::size_t f = 0; 3 * f + 2 < idx.size(); ++f) {
    const std::uint32_t a = idx[3 * f], b = idx[3 * f + 1], c = idx[3 * f + 2];
    if(3 * std::size_t((std::max)({a, b, c})) + 2 >= p.size() || 2 * std::size_t((std::max)({a, b, c})) + 1 >= t.size()) return 0;
    double P[3][2], Q[2][2];
    for(int k = 0; k < 3; ++k) { P[k][0] = double(p[3 * b + k]) - p[3 * a + k]; P[k][1] = double(p[3 * c + k]) - p[3 * a + k]; }
    for(int k = 0; k < 2; ++k) { Q[k][0] = double(t[2 * b + k]) - t[2 * a + k]; Q[k][1] = double(t[2 * c + k]) - t[2 * a + k]; }
    const double det = Q[0][0] * Q[1][1] - Q[0][1] * Q[1][0];
    if(det == 0) continue;
    double J[3][2];
    for(int k = 0; k < 3; ++k) {
      J[k][0] = (P[k][0] * Q[1][1] - P[k][1] * Q[1][0]) / det;
      J[k][1] = (-P[k][0] * Q[0][1] + P[k][1] * Q[0][0]) / det;
    }
    double g11 = 0, g12 = 0, g22 = 0;
    for(int k = 0; k < 3; ++k) { g11 += J[k][0] * J[k][0]; g12 += J[k][0] * J[k][1]; g22 += J[k][1] * J[k][1]; }
    const double h = std::sqrt(0.25 * (g11 - g22) * (g11 - g22) + g12 * g12), lmax = 0.5 * (g11 + g22) + h, lmin = 0.5 * (g11 + g22) - h;
    const double cx = P[1][0] * P[2][1] - P[2][0] * P[1][1], cy = P[2][0] * P[0][1] - P[0][0] * P[2][1], cz = P[0][0] * P[1][1] - P[1][0] * P[0][1];
    const double A = 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
    if(!(lmin > 0) || !(A > 0)) continue;
    sum += A * std::sqrt(lmax / lmin);
    area += A;
  }
  return area > 0 ? sum / area : 0;
}

/// figure 3: the last morph target of the sphere map puts every vertex on the unit sphere (to
/// 1e-6, the glb's single precision), the first frame is the surface (RMS radius 1 about its
/// centroid, not a sphere), and the baked shading varies
void check_gallery_sphere(const std::string& path)
{
  const Glb_file g = read_glb(path);
  RF_CHECK_MSG(!g.json.is_null() && !g.bin.empty(), "gallery fig3: " + path + " is not a glb");
  if(g.json.is_null() || g.bin.empty()) return;
  const std::vector<float> base = g.floats(g.attribute("POSITION")), colour = g.floats(g.attribute("COLOR_0"));
  const Json& targets = g.json["meshes"][0]["primitives"][0].value("targets", Json::array());
  RF_CHECK_MSG(targets.size() == 2 && base.size() >= 3 * 100, "gallery fig3: two morph targets over at least 100 vertices");
  if(targets.size() != 2) return;
  const std::vector<float> d = g.floats(targets[1]["POSITION"].get<int>());
  RF_CHECK_MSG(d.size() == base.size(), "gallery fig3: the sphere's morph target has one position per vertex");
  if(d.size() != base.size()) return;
  const std::size_t n = base.size() / 3;
  double worst = 0, spread = 0, c[3] = {0, 0, 0}, rms = 0;
  for(std::size_t v = 0; v < n; ++v) {
    double r = 0;
    for(int k = 0; k < 3; ++k) { const double x = double(base[3 * v + k]) + double(d[3 * v + k]); r += x * x; c[k] += base[3 * v + k] / double(n); }
    worst = (std::max)(worst, std::abs(std::sqrt(r) - 1));
  }
  double lo = 1e300, hi = 0;
  for(std::size_t v = 0; v < n; ++v) {
    double r = 0;
    for(int k = 0; k < 3; ++k) r += (base[3 * v + k] - c[k]) * (base[3 * v + k] - c[k]);
    rms += r / double(n);
    lo = (std::min)(lo, std::sqrt(r));
    hi = (std::max)(hi, std::sqrt(r));
  }
  RF_CHECK_MSG(worst < 1e-6, "gallery fig3: a sphere vertex at | |x| - 1 | = " + std::to_string(worst));
  RF_CHECK_MSG(std::abs(std::sqrt(rms) - 1) < 1e-5 && hi - lo > 0.1, "gallery fig3: the surface is not the input moved to RMS radius 1 (or is a sphere)");
  float cmin = 1, cmax = 0;
  for(float x : colour) { cmin = (std::min)(cmin, x); cmax = (std::max)(cmax, x); }
  spread = double(cmax) - double(cmin);
  RF_CHECK_MSG(colour.size() == base.size() && spread > 0.3, "gallery fig3: the shading does not vary (" + std::to_string(spread) + ")");
}

/// figure 7: the conformal checkerboard's squares stay squares on the torus (mean aspect ratio of
/// the texture map near 1, from the glb itself), the skewed one's do not (near the shear's ratio on
/// a flat surface); the statistics file agrees, and tau is the torus of revolution's
void check_gallery_torus(const std::string& dir)
{
  std::size_t tc = 0, ts = 0;
  const double conformal = glb_mean_aspect_ratio(read_glb(dir + "/fig7/torus_conformal.glb"), tc);
  const double skewed = glb_mean_aspect_ratio(read_glb(dir + "/fig7/torus_skewed.glb"), ts);
  RF_CHECK_MSG(tc >= 1000 && ts == tc, "gallery fig7: the two tori have " + std::to_string(tc) + " and " + std::to_string(ts) + " triangles");
  RF_CHECK_MSG(conformal > 0.999 && conformal < 1.05, "gallery fig7: conformal mean aspect ratio " + std::to_string(conformal));
  RF_CHECK_MSG(skewed > 1.4, "gallery fig7: skewed mean aspect ratio " + std::to_string(skewed));
  // checkerboard_statistics.csv: a header and the rows conformal, skewed
  std::map<std::string, std::map<std::string, double> > row;
  {
    std::istringstream in(read_bytes(dir + "/fig7/checkerboard_statistics.csv"));
    std::string line;
    std::vector<std::string> header;
    while(std::getline(in, line)) {
      std::vector<std::string> cells;
      std::stringstream ls(line);
      std::string cell;
      while(std::getline(ls, cell, ',')) cells.push_back(cell);
      if(header.empty()) { header = cells; continue; }
      if(cells.size() != header.size()) continue;
      for(std::size_t i = 1; i < cells.size(); ++i) row[cells[0]][header[i]] = std::strtod(cells[i].c_str(), nullptr);
    }
  }
  RF_CHECK_MSG(row.count("conformal") && row.count("skewed"), "gallery fig7: checkerboard_statistics.csv has no rows conformal and skewed");
  if(!row.count("conformal") || !row.count("skewed")) return;
  const double expected = row["skewed"]["flat_aspect_ratio_of_the_shear"];
  RF_CHECK_MSG(std::abs(skewed - expected) < 0.1 * expected, "gallery fig7: skewed mean aspect ratio " + std::to_string(skewed) +
                                                                  ", the shear gives " + std::to_string(expected) + " on a flat surface");
  RF_CHECK_MSG(std::abs(row["conformal"]["mean_aspect_ratio"] - conformal) < 1e-3 && std::abs(row["skewed"]["mean_aspect_ratio"] - skewed) < 1e-3,
               "gallery fig7: the statistics file disagrees with the glb files");
  const double re = row["conformal"]["tau_reduced_re"], im = row["conformal"]["tau_reduced_im"], exact = row["conformal"]["tau_exact_im"];
  RF_CHECK_MSG(std::abs(exact - std::sqrt(3.0)) < 1e-12 && std::abs(re) < 0.01 && std::abs(im - exact) < 0.02 * exact,
               "gallery fig7: tau reduced " + std::to_string(re) + " + " + std::to_string(im) + " i, exact i sqrt(3)");
}

/// `gallery --quick -o DIR`: progress per figure, the page's path printed last; every figure's
/// files (the PNGs decode and are not blank, the SVGs are well-formed drawings, the .glb files pass
/// the Khronos validator), the page names them (the 3D ones in viewers, three.js from the local
/// copy, nothing from the network) and lists figure 1 (genus 2) as not yet available; the
/// closed surfaces' figures checked from their files (fig3: the sphere map's vertices on the unit
/// sphere; fig7: the conformal checkerboard square on the torus, the skewed one not, and tau); the
/// deformation's report is the deform command's. The page in a browser: ctest -L browser.
void test_gallery()
{
  const std::string dir = tmp("gallery/out");
  const Run r = run({"gallery", "--quick", "-o", dir}, 300);
  RF_CHECK_MSG(r.exited && r.code == 0, "gallery --quick: " + describe(r));
  std::string out = r.out;
  while(!out.empty() && out.back() == '\n') out.pop_back();
  RF_CHECK_MSG(out.substr(out.find_last_of('\n') + 1) == dir + "/index.html", "gallery: the last line is not the page: " + out);
  for(const char* f : {"3, 6", "4", "5, 9d", "7", "8", "9a-b", "10-13"})
    RF_CHECK_MSG(r.err.find(std::string(": ") + f + " (") != std::string::npos, std::string("gallery: no progress line of figure ") + f);
  const std::vector<std::string> pngs = {"fig3/surface_and_sphere.png", "fig4/curvature_frames.png", "fig5/curvature_flow_texture.png", "fig7/torus_conformal_texture.png",
                                         "fig7/torus_skewed_texture.png", "fig7/torus_conformal_domain.png", "fig7/torus_skewed_domain.png", "fig10/frames/texture_checker.png"};
  const std::vector<std::string> svgs = {"fig4/frame_00.svg", "fig4/frame_01.svg", "fig4/frame_02.svg", "fig4/frame_03.svg",
                                         "fig8/potential_layout.svg", "fig9/conformal_lines_layout.svg"};
  const std::vector<std::string> glbs = {"fig3/sphere_map.glb", "fig7/torus_conformal.glb", "fig7/torus_skewed.glb", "fig4/curvature_flow.glb", "fig5/curvature_flow_texture.glb", "fig8/potential_surface.glb",
                                         "fig9/conformal_lines_surface.glb", "fig10/deformation.glb"};
  const std::string page = read_bytes(dir + "/index.html");
  RF_CHECK_MSG(!page.empty(), "gallery: no index.html");
  for(const std::vector<std::string>* list : {&pngs, &svgs, &glbs})
    for(const std::string& f : *list) {
      RF_CHECK_MSG(exists(dir + "/" + f), "gallery: " + f + " is missing");
      RF_CHECK_MSG(page.find("\"" + f + "\"") != std::string::npos, "gallery: the page does not name " + f);
    }
  for(const std::string& f : pngs) {
    CGAL::Ricci_flow::Image im;
    visual_checks::check_png(dir + "/" + f, "gallery " + f, im);
  }
  for(const std::string& f : svgs) visual_checks::check_svg(dir + "/" + f, "gallery " + f, 20);
  std::vector<std::string> glb_paths;
  for(const std::string& f : glbs) {
    glb_paths.push_back(dir + "/" + f);
    RF_CHECK_MSG(page.find("data-glb=\"" + f + "\"") != std::string::npos, "gallery: " + f + " is not in a viewer");
  }
  visual_checks::check_glb(glb_paths, "gallery");
  // every figure made, the closed surfaces 3, 6 and 7 among them; genus 2 (figure 1) listed as not yet available
  RF_CHECK_MSG(page.find("data-status=\"failed\"") == std::string::npos, "gallery: a figure failed");
  for(const char* id : {"fig3", "fig4", "fig5", "fig7", "fig8", "fig9", "fig10"})
    RF_CHECK_MSG(page.find(std::string("id=\"") + id + "\" data-status=\"ok\"") != std::string::npos, std::string("gallery: no figure ") + id);
  const std::size_t not_yet = page.find("id=\"not-yet\"");
  RF_CHECK_MSG(not_yet != std::string::npos, "gallery: no list of the figures not yet available");
  for(const char* f : {"Figure 1:"})
    RF_CHECK_MSG(not_yet != std::string::npos && page.find(f, not_yet) != std::string::npos, std::string("gallery: ") + f + " is not listed");
  RF_CHECK_MSG(page.find("Figure 3, 6: ") != std::string::npos, "gallery: the sphere map is not titled as the paper's figures 3 and 6");
  for(const char* f : {"Figure 3", "Figure 6", "Figure 7"})
    RF_CHECK_MSG(not_yet == std::string::npos || page.find(f, not_yet) == std::string::npos, std::string("gallery: ") + f + " is still listed as not yet available");
  RF_CHECK_MSG(not_yet == std::string::npos || page.find("hyperbolic flow", not_yet) != std::string::npos, "gallery: the reason (the hyperbolic flow) is not given");
  // the closed surfaces' mathematics, from their files
  check_gallery_sphere(dir + "/fig3/sphere_map.glb");
  check_gallery_torus(dir);
  // three.js from the local copy, nothing from the network
  RF_CHECK_MSG(page.find("src=\"http") == std::string::npos && page.find("href=\"http") == std::string::npos &&
               page.find("\"https:") == std::string::npos && page.find("\"http:") == std::string::npos,
               "gallery: the page loads something from the network");
  if(exists(std::string(RICCI_FLOW_SOURCE_DIR) + "/node_modules/three/build/three.module.js")) {
    RF_CHECK_MSG(page.find("\"three\": \"./vendor/three/build/three.module.js\"") != std::string::npos, "gallery: no import map to the local three.js");
    for(const char* f : {"vendor/three/build/three.module.js", "vendor/three/build/three.core.js", "vendor/three/examples/jsm/loaders/GLTFLoader.js",
                         "vendor/three/examples/jsm/controls/OrbitControls.js", "vendor/three/examples/jsm/utils/BufferGeometryUtils.js",
                         "vendor/three/LICENSE", "viewer.js"})
      RF_CHECK_MSG(exists(dir + "/" + f), std::string("gallery: ") + f + " is missing");
  } else
    ricci_flow_test::skip("gallery: the copy of three.js (node_modules/three is not installed: npm ci)");
  // the deformation is `ricci_flow deform`'s, with its report
  bool ok = false;
  const Json j = load_report(dir + "/fig10/deform_report.json", ok, "gallery deform report", "deform");
  if(ok) RF_CHECK_MSG(str_of(j, "status") == "OK" && num_of(j, "frames_written") == 5, "gallery: the deformation's report");
  // a usage error without -o
  const Run u = run({"gallery", "--quick"});
  RF_CHECK_MSG(u.exited && u.code == 2, "gallery without -o: " + describe(u));
}

void test_output_locations()
{
  // defaults: ricci_flow_output/<stem>.obj and <stem>_report.json in the working directory
  const std::string cwd = tmp("defaults");
  make_dir(cwd);
  Run r = run_in(cwd, {"disk", nefertiti, "--quiet"});
  RF_CHECK_MSG(r.exited && r.code == 0, "default outputs: " + describe(r));
  RF_CHECK(exists(cwd + "/ricci_flow_output/nefertiti.obj"));
  RF_CHECK(exists(cwd + "/ricci_flow_output/nefertiti_report.json"));
  RF_CHECK(list_directory(cwd).size() == 1 && list_directory(cwd + "/ricci_flow_output").size() == 2);
  bool ok = false;
  Json j = load_report(cwd + "/ricci_flow_output/nefertiti_report.json", ok, "default report");
  if(ok) RF_CHECK(str_of(j, "status") == "OK");

  // -o without --report: the report is next to OUT as <OUT stem>_report.json; missing
  // directories are created
  r = run({"disk", nefertiti, "--quiet", "-o", tmp("new1/new2/map.obj")});
  RF_CHECK_MSG(r.exited && r.code == 0, "-o in new directories: " + describe(r));
  RF_CHECK(exists(tmp("new1/new2/map.obj")));
  RF_CHECK(exists(tmp("new1/new2/map_report.json")));
  // relative paths against the working directory, with "./" and a repeated slash
  r = run_in(cwd, {"disk", nefertiti, "--quiet", "-o", "./rel//a/map.obj", "--report", "rep/b/r.json"});
  RF_CHECK_MSG(r.exited && r.code == 0, "relative -o and --report: " + describe(r));
  RF_CHECK(exists(cwd + "/rel/a/map.obj"));
  RF_CHECK(exists(cwd + "/rep/b/r.json"));
  RF_CHECK(!exists(cwd + "/rel/a/map_report.json"));
  // --report alone: the OBJ in the default place
  r = run_in(cwd, {"disk", nefertiti, "--quiet", "--report", "only/r.json"});
  RF_CHECK_MSG(r.exited && r.code == 0, "--report alone: " + describe(r));
  RF_CHECK(exists(cwd + "/only/r.json"));
  RF_CHECK(exists(cwd + "/ricci_flow_output/nefertiti.obj"));
}

/// a run that must fail with exit 1 and `status`: message on stderr, report with that status and
/// no OBJ; returns the report (type NUL if missing)
Json expect_failure(const std::vector<std::string>& args_without_outputs, const std::string& name, const std::string& status)
{
  const std::string out = tmp("fail/" + name + ".obj"), rep = tmp("fail/" + name + "_report.json");
  std::vector<std::string> args = args_without_outputs;
  args.insert(args.end(), {"-o", out, "--report", rep});
  const Run r = run(args);
  RF_CHECK_MSG(r.exited && r.code == 1, name + ": exit 1 expected: " + describe(r));
  RF_CHECK_MSG(r.err.find(status) != std::string::npos, name + ": stderr does not name " + status + ": " + r.err.substr(0, 300));
  RF_CHECK_MSG(!exists(out), name + ": an OBJ was written on failure");
  bool ok = false;
  Json j = load_report(rep, ok, name);
  if(!ok) return Json();
  RF_CHECK_MSG(str_of(j, "status") == status, name + ": report status " + str_of(j, "status") + ", expected " + status);
  RF_CHECK_MSG(str_of(j, "message").size() > 5, name + ": report message");
  RF_CHECK_MSG(is_null(j, "output"), name + ": report names an output");
  return j;
}

/// an input refused by the checks: counts as in the soup (or null), no flow
void expect_input_failure(const std::string& file, const std::string& status, long vertices, long faces,
                          const std::vector<std::string>& extra = {})
{
  const std::size_t slash = file.rfind('/');
  const std::string name = file.substr(slash + 1);
  std::vector<std::string> args = {"disk", file};
  args.insert(args.end(), extra.begin(), extra.end());
  const Json j = expect_failure(args, name, status);
  if(!j.is_object()) return;
  if(vertices < 0) {
    RF_CHECK_MSG(is_null(j, "vertices") && is_null(j, "faces"), name + ": vertices/faces must be null");
    RF_CHECK_MSG(is_null(j, "genus") && is_null(j, "boundaries"), name + ": genus/boundaries must be null");
  } else {
    RF_CHECK_MSG(is_null(j, "vertices") || num_of(j, "vertices") == double(vertices), name + ": vertices");
    RF_CHECK_MSG(is_null(j, "faces") || num_of(j, "faces") == double(faces), name + ": faces");
  }
  RF_CHECK_MSG(num_of(j, "iterations") == 0, name + ": iterations");
  RF_CHECK_MSG(is_null(j, "max_curvature_error"), name + ": max_curvature_error must be null (no flow ran)");
}

void test_input_statuses()
{
  const Mesh fan = hexagon_fan(0.5);
  const std::vector<P3>& fp = fan.points;
  const auto ff = faces_of(fan);

  expect_input_failure(tmp("does_not_exist.off"), "FILE_NOT_READABLE", -1, -1);
  {
    // a file name that needs escaping in JSON
    const std::string odd = tmp("we\"ird\\ na\nme.off");
    const Run r = run({"disk", odd, "-o", tmp("odd/odd.obj")});
    RF_CHECK_MSG(r.exited && r.code == 1, "odd file name: " + describe(r));
    bool ok = false;
    const Json j = load_report(tmp("odd/odd_report.json"), ok, "odd file name");
    if(ok) {
      RF_CHECK(str_of(j, "status") == "FILE_NOT_READABLE");
      RF_CHECK_MSG(str_of(j, "input") == odd, "the report's input is not the file name");
    }
  }
  write_bytes(tmp("truncated.off"), "OFF\n7 6 0\n0 0 0\n1 0 0\n");
  expect_input_failure(tmp("truncated.off"), "FILE_PARSE_ERROR", -1, -1);
  write_bytes(tmp("garbage.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nend_header\n1 2 3\n");
  expect_input_failure(tmp("garbage.ply"), "FILE_PARSE_ERROR", -1, -1);
  write_bytes(tmp("points.xyz"), "0 0 0\n1 0 0\n0 1 0\n");
  expect_input_failure(tmp("points.xyz"), "UNSUPPORTED_FILE_FORMAT", -1, -1);
  write_bytes(tmp("empty.off"), "OFF\n0 0 0\n");
  expect_input_failure(tmp("empty.off"), "EMPTY_MESH", 0, 0);
  write_bytes(tmp("points_only.off"), soup_off(fp, {}));
  expect_input_failure(tmp("points_only.off"), "EMPTY_MESH", 7, 0);
  {
    auto f = ff;
    f[3] = {0, 4, 9};
    write_bytes(tmp("bad_index.off"), soup_off(fp, f));
    expect_input_failure(tmp("bad_index.off"), "INVALID_FACE_INDEX", 7, 6);
  }
  {
    // the last two triangles replaced by one quad
    auto f = ff;
    f.pop_back();
    f.pop_back();
    f.push_back({0, 5, 6, 1});
    write_bytes(tmp("quad.off"), soup_off(fp, f));
    expect_input_failure(tmp("quad.off"), "NOT_TRIANGLE_MESH", 7, 5);
  }
  {
    auto f = ff;
    f[2] = {0, 3, 3};
    write_bytes(tmp("repeated.off"), soup_off(fp, f));
    expect_input_failure(tmp("repeated.off"), "REPEATED_FACE_VERTEX", 7, 6);
  }
  for(const char* bad : {"nan", "inf", "-inf"}) {
    // one coordinate of vertex 4 replaced by a non-finite value
    std::string t = "OFF\n7 6 0\n";
    for(std::size_t i = 0; i < 7; ++i) t += num(fp[i][0]) + " " + num(fp[i][1]) + " " + (i == 4 ? std::string(bad) : num(fp[i][2])) + "\n";
    for(const auto& f : ff) t += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
    const std::string file = tmp(std::string("non_finite_") + (bad[0] == '-' ? "minus_inf" : bad) + ".off");
    write_bytes(file, t);
    expect_input_failure(file, "NON_FINITE_COORDINATES", 7, 6);
  }
  {
    // a fin: a third face on the spoke 0-1
    auto p = fp;
    p.push_back(P3{{0.5, 0, 1}});
    auto f = ff;
    f.push_back({0, 1, 7});
    write_bytes(tmp("fin.off"), soup_off(p, f));
    expect_input_failure(tmp("fin.off"), "NOT_MANIFOLD_EDGE", 8, 7);
    // a duplicate face
    f = ff;
    f.push_back(ff[0]);
    write_bytes(tmp("duplicate.off"), soup_off(fp, f));
    expect_input_failure(tmp("duplicate.off"), "NOT_MANIFOLD_EDGE", 7, 7);
  }
  {
    // a bowtie: two triangles sharing only vertex 0
    const std::vector<P3> p = {P3{{0, 0, 0}}, P3{{1, 0, 0}}, P3{{1, 1, 0}}, P3{{-1, 0, 0}}, P3{{-1, -1, 0}}};
    write_bytes(tmp("bowtie.off"), soup_off(p, {{0, 1, 2}, {0, 3, 4}}));
    expect_input_failure(tmp("bowtie.off"), "NOT_MANIFOLD_VERTEX", 5, 2);
  }
  {
    // one face of the fan flipped
    auto f = ff;
    std::swap(f[2][1], f[2][2]);
    write_bytes(tmp("flipped.off"), soup_off(fp, f));
    const std::string before = read_bytes(tmp("flipped.off"));
    expect_input_failure(tmp("flipped.off"), "INCONSISTENT_ORIENTATION", 7, 6);
    // --repair re-orients it and records it
    const Run r = run({"disk", tmp("flipped.off"), "--repair", "--quiet", "-o", tmp("repair/flipped.obj")});
    RF_CHECK_MSG(r.exited && r.code == 0, "--repair: " + describe(r));
    bool ok = false;
    const Json j = load_report(tmp("repair/flipped_report.json"), ok, "--repair");
    if(ok) {
      RF_CHECK(str_of(j, "status") == "OK");
      RF_CHECK(is_true(member(j, "repair"), "requested"));
      const Json& applied = member(member(j, "repair"), "applied");
      RF_CHECK_MSG(applied.size() == 1 && applied[0].is_string() && applied[0].get<std::string>() == "reorient 1 faces",
                   "--repair: repair.applied lists the re-orientation of 1 face: " + applied.dump());
    }
    // the OBJ has the input vertices; the faces are the repaired ones (the majority orientation)
    const Obj o = read_obj(tmp("repair/flipped.obj"));
    Mesh repaired;
    repaired.points = fp;
    repaired.faces = fan.faces;
    check_obj_against(o, repaired, true, "--repair");
    RF_CHECK_MSG(read_bytes(tmp("flipped.off")) == before, "--repair modified the input file");
    // --repair on a consistent mesh: nothing applied
    write_bytes(tmp("fan_consistent.off"), off_text(hexagon_fan(0.6)));
    const Run r2 = run({"disk", tmp("fan_consistent.off"), "--repair", "--quiet", "-o", tmp("repair/fan.obj")});
    RF_CHECK(r2.exited && r2.code == 0);
    const Json j2 = load_report(tmp("repair/fan_report.json"), ok, "--repair (consistent)");
    if(ok) {
      RF_CHECK(is_true(member(j2, "repair"), "requested") && member(member(j2, "repair"), "applied").empty());
    }
  }
  {
    // a Moebius strip of 6 quads (12 triangles)
    std::vector<P3> p;
    const int n = 6;
    for(int i = 0; i < n; ++i) {
      const double t = 2 * pi * i / n;
      for(int s = -1; s <= 1; s += 2) {
        const double w = 0.3 * s;
        p.push_back(P3{{(1 + w * std::cos(t / 2)) * std::cos(t), (1 + w * std::cos(t / 2)) * std::sin(t), w * std::sin(t / 2)}});
      }
    }
    std::vector<std::vector<long> > f;
    for(int i = 0; i < n; ++i) {
      const long a = 2 * i, b = 2 * i + 1;
      long c = 2 * ((i + 1) % n), d = 2 * ((i + 1) % n) + 1;
      if(i == n - 1) std::swap(c, d); // the half twist
      f.push_back({a, b, d});
      f.push_back({a, d, c});
    }
    write_bytes(tmp("moebius.off"), soup_off(p, f));
    expect_input_failure(tmp("moebius.off"), "NOT_ORIENTABLE", 12, 12);
    expect_input_failure(tmp("moebius.off"), "NOT_ORIENTABLE", 12, 12, {"--repair"});
  }
  {
    // two separate triangles
    const std::vector<P3> p = {P3{{0, 0, 0}}, P3{{1, 0, 0}}, P3{{0, 1, 0}}, P3{{5, 0, 0}}, P3{{6, 0, 0}}, P3{{5, 1, 0}}};
    write_bytes(tmp("two.off"), soup_off(p, {{0, 1, 2}, {3, 4, 5}}));
    expect_input_failure(tmp("two.off"), "MULTIPLE_COMPONENTS", 6, 2);
  }
  {
    // an unreferenced vertex (index 3 of 8): kept with vt 0 0 by default, refused on request
    std::vector<P3> p = fp;
    p.insert(p.begin() + 3, P3{{7, 8, 9}});
    Mesh m;
    m.points = p;
    for(const Tri& t : fan.faces) {
      Tri u = t;
      for(std::size_t& i : u) if(i >= 3) ++i;
      m.faces.push_back(u);
    }
    write_bytes(tmp("unreferenced.off"), off_text(m));
    expect_input_failure(tmp("unreferenced.off"), "UNREFERENCED_VERTICES", 8, 6, {"--reject-unreferenced"});
    const Run r = run({"disk", tmp("unreferenced.off"), "--quiet", "-o", tmp("unref/u.obj")});
    RF_CHECK_MSG(r.exited && r.code == 0, "unreferenced vertex kept: " + describe(r));
    const Obj o = read_obj(tmp("unref/u.obj"));
    check_obj_against(o, m, true, "unreferenced");
    RF_CHECK(o.parsed && o.vt.size() == 8 && o.vt[3] == (P2{{0.0, 0.0}}));
    bool ok = false;
    const Json j = load_report(tmp("unref/u_report.json"), ok, "unreferenced");
    if(ok) {
      RF_CHECK(str_of(j, "status") == "OK");
      RF_CHECK(num_of(j, "vertices") == 8);
      RF_CHECK(num_of(j, "unreferenced_vertices") == 1);
    }
  }
  {
    auto p = fp;
    p[4] = p[3];
    write_bytes(tmp("zero_edge.off"), soup_off(p, ff));
    expect_input_failure(tmp("zero_edge.off"), "ZERO_LENGTH_EDGE", 7, 6);
  }
  {
    // a disk of three faces around vertex 0, one of them (1, 0, 2) flat: 0 is the midpoint of
    // 1 and 2 (exactly collinear, no coinciding points)
    const std::vector<P3> p = {P3{{0.5, 0, 0}}, P3{{0, 0, 0}}, P3{{1, 0, 0}}, P3{{0.5, 1, 0}}};
    write_bytes(tmp("degenerate.off"), soup_off(p, {{1, 3, 0}, {0, 3, 2}, {1, 0, 2}}));
    expect_input_failure(tmp("degenerate.off"), "DEGENERATE_TRIANGLE", 4, 3);
  }
  {
    // closed tetrahedron
    const std::vector<P3> p = {P3{{0, 0, 0}}, P3{{1, 0, 0}}, P3{{0, 1, 0}}, P3{{0, 0, 1}}};
    write_bytes(tmp("tetrahedron.off"), soup_off(p, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}));
    const Json j = expect_failure({"disk", tmp("tetrahedron.off")}, "tetrahedron", "WRONG_TOPOLOGY");
    if(j.is_object()) {
      RF_CHECK(num_of(j, "genus") == 0);
      RF_CHECK(num_of(j, "boundaries") == 0);
      RF_CHECK(num_of(j, "vertices") == 4 && num_of(j, "faces") == 4);
      RF_CHECK(is_null(j, "max_curvature_error"));
    }
  }
  {
    // an annulus: two hexagons, 12 triangles
    std::vector<P3> p;
    for(int i = 0; i < 6; ++i) p.push_back(P3{{std::cos(i * pi / 3), std::sin(i * pi / 3), 0}});
    for(int i = 0; i < 6; ++i) p.push_back(P3{{2 * std::cos(i * pi / 3), 2 * std::sin(i * pi / 3), 0.3}});
    std::vector<std::vector<long> > f;
    for(long i = 0; i < 6; ++i) {
      const long j = (i + 1) % 6;
      f.push_back({i, 6 + i, 6 + j});
      f.push_back({i, 6 + j, j});
    }
    write_bytes(tmp("annulus.off"), soup_off(p, f));
    const Json j = expect_failure({"disk", tmp("annulus.off")}, "annulus", "WRONG_TOPOLOGY");
    if(j.is_object()) {
      RF_CHECK(num_of(j, "genus") == 0);
      RF_CHECK(num_of(j, "boundaries") == 2);
    }
  }
}

void test_flow_failures(const Mesh& nef)
{
  Json j = expect_failure({"disk", nefertiti, "--max-iterations", "1"}, "max_iterations_1", "NOT_CONVERGED");
  if(j.is_object()) {
    RF_CHECK(num_of(j, "iterations") == 1);
    RF_CHECK_MSG(num_of(j, "max_curvature_error") > 1e-10, "NOT_CONVERGED: the error is above the tolerance");
    RF_CHECK(num_of(j, "vertices") == double(nef.points.size()));
    RF_CHECK(num_of(j, "genus") == 0 && num_of(j, "boundaries") == 1);
  }
  j = expect_failure({"disk", nefertiti, "--solver", "gradient", "--max-iterations", "3"}, "gradient_3", "NOT_CONVERGED");
  if(j.is_object()) RF_CHECK(num_of(j, "iterations") == 3);
  j = expect_failure({"disk", nefertiti, "--max-seconds", "1e-9"}, "max_seconds", "TIME_LIMIT_REACHED");
  // a progress line on long runs (the gradient flow with a tiny step runs for its 1.5 s limit)
  const Run r = run({"disk", nefertiti, "--solver", "gradient", "--time-step", "1e-5", "--max-seconds", "1.5",
                     "--max-iterations", "1000000000",
                     "-o", tmp("progress/p.obj")});
  RF_CHECK_MSG(r.exited && r.code == 1, "progress run: " + describe(r));
  RF_CHECK_MSG(r.err.find("iteration") != std::string::npos, "no progress line on a long run");
  RF_CHECK_MSG(r.err.find("TIME_LIMIT_REACHED") != std::string::npos, "progress run: " + r.err.substr(0, 200));
  RF_CHECK(!exists(tmp("progress/p.obj")) && exists(tmp("progress/p_report.json")));
}

void test_not_writable()
{
  write_bytes(tmp("plain_file"), "not a directory\n");
  // -o under a regular file used as a directory: refused before the flow, report written
  Json j;
  for(const std::string out : {"plain_file/out.obj", "plain_file/sub/out.obj"}) {
    const Run r = run({"disk", nefertiti, "-o", tmp(out), "--report", tmp("nw/r2.json")});
    RF_CHECK_MSG(r.exited && r.code == 1, "-o under a file: " + describe(r));
    RF_CHECK(r.err.find("FILE_NOT_WRITABLE") != std::string::npos);
    bool ok = false;
    j = load_report(tmp("nw/r2.json"), ok, "-o under a file");
    if(ok) {
      RF_CHECK(str_of(j, "status") == "FILE_NOT_WRITABLE");
      RF_CHECK(is_null(j, "output"));
    }
  }
  // the same without --report: the report cannot be written either; still exit 1 and a message
  {
    const Run r = run({"disk", nefertiti, "-o", tmp("plain_file/out.obj")});
    RF_CHECK_MSG(r.exited && r.code == 1, "-o under a file, no report: " + describe(r));
    RF_CHECK(r.err.find("FILE_NOT_WRITABLE") != std::string::npos);
  }
  // --report under a file: refused before anything is written
  {
    const Run r = run({"disk", nefertiti, "--report", tmp("plain_file/r.json"), "-o", tmp("nw/never.obj")});
    RF_CHECK_MSG(r.exited && r.code == 1, "--report under a file: " + describe(r));
    RF_CHECK(r.err.find("FILE_NOT_WRITABLE") != std::string::npos);
    RF_CHECK(!exists(tmp("nw/never.obj")));
  }
  // /proc: a directory cannot be made there, and a file cannot be created there (after the flow)
  {
    const Run r = run({"disk", nefertiti, "-o", "/proc/ricci_flow_test_dir/out.obj", "--report", tmp("nw/proc1.json")});
    RF_CHECK_MSG(r.exited && r.code == 1, "-o in /proc/x/: " + describe(r));
    bool ok = false;
    j = load_report(tmp("nw/proc1.json"), ok, "/proc dir");
    if(ok) RF_CHECK(str_of(j, "status") == "FILE_NOT_WRITABLE");
    RF_CHECK(!exists("/proc/ricci_flow_test_dir"));
  }
  {
    const Run r = run({"disk", nefertiti, "-o", "/proc/ricci_flow_test.obj", "--report", tmp("nw/proc2.json")});
    RF_CHECK_MSG(r.exited && r.code == 1, "-o /proc/x.obj: " + describe(r));
    bool ok = false;
    j = load_report(tmp("nw/proc2.json"), ok, "/proc file");
    if(ok) {
      RF_CHECK(str_of(j, "status") == "FILE_NOT_WRITABLE");
      RF_CHECK(num_of(j, "iterations") >= 1); // the flow ran; writing failed
      RF_CHECK(is_null(j, "output"));
    }
  }
  // an output or the report naming the input file: refused, the input untouched
  {
    {
      const Mesh fan = hexagon_fan(0.6);
      std::string text = "# a fan\n";
      for(const P3& p : fan.points) text += "v " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
      for(const Tri& t : fan.faces) text += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
      write_bytes(tmp("self.obj"), text);
    }
    const std::string before = read_bytes(tmp("self.obj"));
    RF_CHECK(!before.empty());
    Run r = run({"disk", tmp("self.obj"), "-o", tmp("self.obj"), "--report", tmp("nw/self_report.json")});
    RF_CHECK_MSG(r.exited && r.code == 1, "-o INPUT: " + describe(r));
    bool ok = false;
    j = load_report(tmp("nw/self_report.json"), ok, "-o INPUT");
    if(ok) RF_CHECK(str_of(j, "status") == "FILE_NOT_WRITABLE");
    r = run({"disk", tmp("self.obj"), "--report", tmp("self.obj"), "-o", tmp("nw/self2.obj")});
    RF_CHECK_MSG(r.exited && r.code == 1, "--report INPUT: " + describe(r));
    RF_CHECK(r.err.find("FILE_NOT_WRITABLE") != std::string::npos);
    RF_CHECK(!exists(tmp("nw/self2.obj")));
    // the same file through another path
    r = run_in(tmp_root, {"disk", "./self.obj", "-o", tmp("nw/../self.obj")});
    RF_CHECK_MSG(r.exited && r.code == 1, "-o INPUT by another path: " + describe(r));
    RF_CHECK_MSG(read_bytes(tmp("self.obj")) == before, "the input was overwritten by an output");
    r = run({"disk", nefertiti, "-o", tmp("nw/same.x"), "--report", tmp("nw/same.x")});
    RF_CHECK_MSG(r.exited && r.code == 1, "-o and --report the same file: " + describe(r));
  }
  // the default output directory name taken by a regular file
  {
    const std::string cwd = tmp("taken");
    make_dir(cwd);
    write_bytes(cwd + "/ricci_flow_output", "x");
    const Run r = run_in(cwd, {"disk", nefertiti});
    RF_CHECK_MSG(r.exited && r.code == 1, "ricci_flow_output is a file: " + describe(r));
    RF_CHECK(r.err.find("FILE_NOT_WRITABLE") != std::string::npos);
    RF_CHECK(read_bytes(cwd + "/ricci_flow_output") == "x");
  }
}

/// BFS distance (in edges) of every vertex from the boundary
std::vector<int> depth_from_boundary(const Mesh& m)
{
  std::vector<std::vector<std::size_t> > adj(m.points.size());
  for(const auto& e : edge_faces(m.faces)) { adj[e.first.first].push_back(e.first.second); adj[e.first.second].push_back(e.first.first); }
  std::vector<int> d(m.points.size(), -1);
  std::vector<std::size_t> q;
  const std::vector<char> b = boundary_vertices(m);
  for(std::size_t v = 0; v < b.size(); ++v) if(b[v]) { d[v] = 0; q.push_back(v); }
  for(std::size_t i = 0; i < q.size(); ++i)
    for(std::size_t w : adj[q[i]]) if(d[w] < 0) { d[w] = d[q[i]] + 1; q.push_back(w); }
  return d;
}

void test_cones(const Mesh& nef)
{
  const std::vector<int> depth = depth_from_boundary(nef);
  std::vector<std::size_t> deep;
  for(std::size_t v = 0; v < depth.size(); ++v) if(depth[v] >= 2) deep.push_back(v);
  RF_CHECK(deep.size() >= 8);
  if(deep.size() < 8) return;
  std::vector<std::size_t> cones;
  const auto ef = edge_faces(nef.faces);
  for(std::size_t q = 1; q <= 7 && cones.size() < 4; q += 2) {
    // the candidate at q/8 of the list, or the next one not adjacent to a chosen cone
    for(std::size_t i = q * deep.size() / 8; i < deep.size(); ++i) {
      bool adjacent = false;
      for(std::size_t c : cones) adjacent = adjacent || c == deep[i] || ef.count(std::make_pair((std::min)(c, deep[i]), (std::max)(c, deep[i])));
      if(!adjacent) { cones.push_back(deep[i]); break; }
    }
  }
  RF_CHECK(cones.size() == 4);
  std::string text = "# four cones of 90 degrees\n";
  for(std::size_t c : cones) text += std::to_string(c) + " 1.5707963267948966\n";
  text += "\n";
  write_bytes(tmp("cones.txt"), text);
  const Run r = run({"disk", nefertiti, "--cones", tmp("cones.txt"), "--quiet", "-o", tmp("cones/map.obj")});
  RF_CHECK_MSG(r.exited && r.code == 0, "cones: " + describe(r));
  const Obj o = read_obj(tmp("cones/map.obj"));
  check_obj_against(o, nef, false, "cones");
  if(o.parsed) {
    RF_CHECK_MSG(o.vt.size() == 3 * nef.faces.size(), "cones: per-corner vt: " + std::to_string(o.vt.size()));
    std::set<std::size_t> corners;
    for(const Tri& t : o.ft) corners.insert(t.begin(), t.end());
    RF_CHECK_MSG(corners.size() == 3 * nef.faces.size(), "cones: face uv indices are not distinct per corner");
    // flat everywhere but at the cones, whose angle sum is 2 pi - pi/2
    if(o.ft.size() == nef.faces.size()) {
      std::vector<double> angle_sum(nef.points.size(), 0);
      for(std::size_t f = 0; f < nef.faces.size(); ++f)
        for(int k = 0; k < 3; ++k)
          angle_sum[nef.faces[f][std::size_t(k)]] += uv_angle(o.vt[o.ft[f][std::size_t(k)]], o.vt[o.ft[f][std::size_t((k + 1) % 3)]],
                                                              o.vt[o.ft[f][std::size_t((k + 2) % 3)]]);
      const std::vector<char> b = boundary_vertices(nef);
      double worst_flat = 0, worst_cone = 0;
      for(std::size_t v = 0; v < nef.points.size(); ++v) {
        if(b[v]) continue;
        const bool cone = std::find(cones.begin(), cones.end(), v) != cones.end();
        const double e = std::abs(angle_sum[v] - (cone ? 1.5 * pi : 2 * pi));
        (cone ? worst_cone : worst_flat) = (std::max)(cone ? worst_cone : worst_flat, e);
      }
      RF_CHECK_MSG(worst_flat < 1e-8, "cones: angle sums of flat vertices off by " + num(worst_flat));
      RF_CHECK_MSG(worst_cone < 1e-8, "cones: angle sums at the cones off by " + num(worst_cone));
    }
  }
  bool ok = false;
  const Json j = load_report(tmp("cones/map_report.json"), ok, "cones");
  if(ok) {
    RF_CHECK(str_of(j, "status") == "OK");
    RF_CHECK(num_of(j, "cones") == 4);
    RF_CHECK(num_of(j, "max_curvature_error") <= 1e-10);
  }

  // a sharp cone (curvature 6, an angle of 16 degrees) at vertex 150: the Delaunay triangulation
  // of its metric holds it in a self-folded triangle (--self-folded on, the default); with
  // --self-folded off the flips stop on a non-Delaunay edge, and the message says so (--flips on:
  // this part of the suite runs without flips unless asked)
  {
    write_bytes(tmp("sharp.txt"), "150 6.0\n");
    const Run rs = run({"disk", nefertiti, "--cones", tmp("sharp.txt"), "--flips", "on", "--quiet", "-o", tmp("sharp/map.obj")});
    RF_CHECK_MSG(rs.exited && rs.code == 0, "sharp cone: " + describe(rs));
    bool okj = false;
    const Json js = load_report(tmp("sharp/map_report.json"), okj, "sharp cone");
    if(okj) {
      RF_CHECK_MSG(is_true(js, "self_folded_triangles") && num_of(js, "self_folded_faces") == 1 && is_true(js, "layout_injective") &&
                   num_of(js, "max_curvature_error") <= 1e-10 && num_of(js, "input_faces_flipped") == 0 && num_of(js, "self_folded_flips") >= 1,
                   "sharp cone: OK with one self-folded face, injective, no input face folds");
    }
    const Obj o = read_obj(tmp("sharp/map.obj"));
    if(o.ft.size() == nef.faces.size()) { // the input faces' uv angles at the cone sum to its angle
      double sum = 0;
      for(std::size_t f = 0; f < nef.faces.size(); ++f)
        for(int k = 0; k < 3; ++k)
          if(nef.faces[f][std::size_t(k)] == 150)
            sum += uv_angle(o.vt[o.ft[f][std::size_t(k)]], o.vt[o.ft[f][std::size_t((k + 1) % 3)]], o.vt[o.ft[f][std::size_t((k + 2) % 3)]]);
      RF_CHECK_MSG(std::abs(sum - (2 * pi - 6.0)) < 1e-8, "sharp cone: angle sum in the OBJ " + num(sum));
    } else RF_CHECK_MSG(false, "sharp cone: per-corner uvs");
    const Run ro = run({"disk", nefertiti, "--cones", tmp("sharp.txt"), "--flips", "on", "--self-folded", "off", "--quiet", "-o", tmp("sharp_off/map.obj")});
    RF_CHECK_MSG(ro.exited && ro.code == 1, "sharp cone, --self-folded off: exit 1, " + describe(ro));
    const Json jo = load_report(tmp("sharp_off/map_report.json"), okj, "sharp cone off");
    if(okj) {
      RF_CHECK_MSG(str_of(jo, "status") == "TRIANGLE_INEQUALITY_VIOLATED" && is_false(jo, "self_folded_triangles") &&
                   str_of(jo, "message").find("self-folded triangles off") != std::string::npos,
                   "sharp cone, --self-folded off: a clear status naming the refused flip: " + str_of(jo, "message"));
    }
    const Run ru = run({"disk", nefertiti, "--self-folded", "maybe"});
    RF_CHECK_MSG(ru.exited && ru.code == 2, "--self-folded maybe: a usage error");
  }

  // cones file errors
  std::size_t boundary_vertex = 0;
  {
    const std::vector<char> b = boundary_vertices(nef);
    while(!b[boundary_vertex]) ++boundary_vertex;
  }
  const std::string c0 = std::to_string(cones[0]);
  const std::vector<std::pair<std::string, std::string> > bad = {
    {std::to_string(boundary_vertex) + " 0.5\n", "INVALID_PARAMETER"},
    {std::to_string(nef.points.size()) + " 0.5\n", "INVALID_PARAMETER"},
    {"12345678901234567890 0.5\n", "INVALID_PARAMETER"},
    {"-1 0.5\n", "INVALID_PARAMETER"},
    {c0 + " abc\n", "INVALID_PARAMETER"},
    {c0 + "\n", "INVALID_PARAMETER"},
    {c0 + " 0.5 7\n", "INVALID_PARAMETER"},
    {"x 0.5\n", "INVALID_PARAMETER"},
    {c0 + " 0.5\n" + c0 + " 0.25\n", "INVALID_PARAMETER"},
    {c0 + " 6.283185307179586477\n", "TARGET_CURVATURE_OUT_OF_BOUNDS"},
    {c0 + " 7\n", "TARGET_CURVATURE_OUT_OF_BOUNDS"},
    {c0 + " inf\n", "TARGET_CURVATURE_OUT_OF_BOUNDS"},
    {c0 + " nan\n", "TARGET_CURVATURE_OUT_OF_BOUNDS"},
  };
  for(std::size_t i = 0; i < bad.size(); ++i) {
    const std::string file = tmp("bad_cones_" + std::to_string(i) + ".txt");
    write_bytes(file, "# a comment\n" + bad[i].first);
    const Json jb = expect_failure({"disk", nefertiti, "--cones", file}, "bad_cones_" + std::to_string(i), bad[i].second);
    if(jb.is_object()) RF_CHECK(is_null(jb, "max_curvature_error") && num_of(jb, "iterations") == 0);
  }
  expect_failure({"disk", nefertiti, "--cones", tmp("no_such_cones.txt")}, "missing_cones", "FILE_NOT_READABLE");
  // a cone just below 2 pi is accepted by the parser (the flow may or may not reach it)
  write_bytes(tmp("big_cone.txt"), c0 + " 6.28\n");
  const Run rb = run({"disk", nefertiti, "--cones", tmp("big_cone.txt"), "--quiet", "-o", tmp("cones/big.obj"), "--max-seconds", "20"});
  RF_CHECK_MSG(rb.exited && (rb.code == 0 || rb.code == 1), "big cone: " + describe(rb));
  if(rb.exited && rb.code == 1) RF_CHECK(rb.err.find("TARGET_CURVATURE_OUT_OF_BOUNDS") == std::string::npos);
}

// ------------------------------------------------------------------------------------------------
// formats

/// `x` rounded to float. Through a volatile: GCC 12.2 at -O2/-O3 vectorises a run of
/// `double(float(x))` conversions (SLP) and drops the rounding of some lanes.
double float_precision(double x)
{
  volatile float f = float(x);
  return double(f);
}

void put_u32(std::string& s, std::uint32_t x) { for(int k = 0; k < 4; ++k) s += char((x >> (8 * k)) & 0xff); }
void put_f32(std::string& s, float f) { std::uint32_t b; std::memcpy(&b, &f, 4); put_u32(s, b); }
void put_f64(std::string& s, double d) { std::uint64_t b; std::memcpy(&b, &d, 8); for(int k = 0; k < 8; ++k) s += char((b >> (8 * k)) & 0xff); }

#ifdef CGAL_RICCI_FLOW_HAS_ZLIB
bool write_gz(const std::string& path, const std::string& data)
{
  gzFile f = gzopen(path.c_str(), "wb");
  if(f == nullptr) return false;
  const bool ok = gzwrite(f, data.data(), unsigned(data.size())) == int(data.size());
  return gzclose(f) == Z_OK && ok;
}
#endif

void test_formats(const Mesh& nef)
{
  // the disk used here: nefertiti with its coordinates rounded to float (so binary STL and
  // float PLY store them exactly) and its vertices renumbered in order of first use by the faces
  // (the order in which an STL reader that welds equal points creates them)
  Mesh d;
  {
    std::vector<std::size_t> new_index(nef.points.size(), std::size_t(-1));
    for(const Tri& t : nef.faces) {
      Tri u;
      for(int k = 0; k < 3; ++k) {
        std::size_t& n = new_index[t[std::size_t(k)]];
        if(n == std::size_t(-1)) {
          n = d.points.size();
          const P3& p = nef.points[t[std::size_t(k)]];
          d.points.push_back(P3{{float_precision(p[0]), float_precision(p[1]), float_precision(p[2])}});
        }
        u[std::size_t(k)] = n;
      }
      d.faces.push_back(u);
    }
    std::set<P3> distinct(d.points.begin(), d.points.end());
    RF_CHECK_MSG(distinct.size() == d.points.size(), "rounding to float merged vertices");
  }
  const std::size_t nv = d.points.size(), nf = d.faces.size();
  const std::string off = off_text(d);
  write_bytes(tmp("formats/fdisk.off"), off);
  {
    std::string s = "# fdisk\n";
    for(const P3& p : d.points) s += "v " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
    for(const Tri& t : d.faces) s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
    write_bytes(tmp("formats/fdisk.obj"), s);
  }
  {
    std::string s = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(nv) +
                    "\nproperty double x\nproperty double y\nproperty double z\nelement face " + std::to_string(nf) +
                    "\nproperty list uchar int vertex_indices\nend_header\n";
    for(const P3& p : d.points) s += num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
    for(const Tri& t : d.faces) s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
    write_bytes(tmp("formats/fdisk_ascii.ply"), s);
  }
  for(const bool use_double : {false, true}) {
    const std::string type = use_double ? "double" : "float";
    std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(nv) + "\nproperty " + type +
                    " x\nproperty " + type + " y\nproperty " + type + " z\nelement face " + std::to_string(nf) +
                    "\nproperty list uchar int vertex_indices\nend_header\n";
    for(const P3& p : d.points)
      for(double x : p) { if(use_double) put_f64(s, x); else put_f32(s, float(x)); }
    for(const Tri& t : d.faces) { s += char(3); for(std::size_t i : t) put_u32(s, std::uint32_t(i)); }
    write_bytes(tmp("formats/fdisk_binary_" + type + ".ply"), s);
  }
  {
    std::string s = "solid fdisk\n";
    for(const Tri& t : d.faces) {
      s += "  facet normal 0 0 0\n    outer loop\n";
      for(std::size_t i : t) s += "      vertex " + num(d.points[i][0]) + " " + num(d.points[i][1]) + " " + num(d.points[i][2]) + "\n";
      s += "    endloop\n  endfacet\n";
    }
    s += "endsolid fdisk\n";
    write_bytes(tmp("formats/fdisk_ascii.stl"), s);
  }
  std::string binary_stl(80, ' ');
  binary_stl.replace(0, 24, "binary STL of the test  ");
  put_u32(binary_stl, std::uint32_t(nf));
  for(const Tri& t : d.faces) {
    for(int k = 0; k < 3; ++k) put_f32(binary_stl, 0.0f);
    for(std::size_t i : t) for(double x : d.points[i]) put_f32(binary_stl, float(x));
    binary_stl += std::string(2, '\0');
  }
  write_bytes(tmp("formats/fdisk_binary.stl"), binary_stl);

  std::vector<std::string> files = {"fdisk.obj", "fdisk_ascii.ply", "fdisk_binary_float.ply", "fdisk_binary_double.ply",
                                    "fdisk_ascii.stl", "fdisk_binary.stl"};
#ifdef CGAL_RICCI_FLOW_HAS_ZLIB
  RF_CHECK(write_gz(tmp("formats/fdisk_gz.off.gz"), off));
  RF_CHECK(write_gz(tmp("formats/fdisk_gz.stl.gz"), binary_stl));
  files.push_back("fdisk_gz.off.gz");
  files.push_back("fdisk_gz.stl.gz");
#else
  ricci_flow_test::skip("formats: .gz inputs (built without zlib)");
#endif

  const Run r0 = run({"disk", tmp("formats/fdisk.off"), "--quiet", "-o", tmp("formats/out/fdisk_off.obj")});
  RF_CHECK_MSG(r0.exited && r0.code == 0, "formats: OFF: " + describe(r0));
  const Obj reference = read_obj(tmp("formats/out/fdisk_off.obj"));
  check_obj_against(reference, d, true, "formats: OFF");
  for(const std::string& f : files) {
    const std::string out = tmp("formats/out/" + f + ".obj");
    const Run r = run({"disk", tmp("formats/" + f), "--quiet", "-o", out});
    RF_CHECK_MSG(r.exited && r.code == 0, "formats: " + f + ": " + describe(r));
    const Obj o = read_obj(out);
    check_obj_against(o, d, true, "formats: " + f);
    RF_CHECK_MSG(max_uv_difference(o, reference) <= 1e-12, "formats: " + f + ": uv differ from the OFF run by " + num(max_uv_difference(o, reference)));
    bool ok = false;
    const Json j = load_report(without_obj(out) + "_report.json", ok, "formats: " + f);
    if(ok) {
      RF_CHECK(str_of(j, "status") == "OK");
      RF_CHECK(num_of(j, "vertices") == double(nv) && num_of(j, "faces") == double(nf));
    }
  }
#ifdef CGAL_RICCI_FLOW_HAS_ZLIB
  // the stem of a .gz input drops both extensions
  const std::string cwd = tmp("formats/gzdefault");
  make_dir(cwd);
  const Run rg = run_in(cwd, {"disk", tmp("formats/fdisk_gz.off.gz"), "--quiet"});
  RF_CHECK(rg.exited && rg.code == 0);
  RF_CHECK(exists(cwd + "/ricci_flow_output/fdisk_gz.obj") && exists(cwd + "/ricci_flow_output/fdisk_gz_report.json"));
  // a corrupt gzip stream
  write_bytes(tmp("corrupt.off.gz"), std::string("\x1f\x8b\x08\x00garbage garbage garbage", 27));
  expect_input_failure(tmp("corrupt.off.gz"), "FILE_PARSE_ERROR", -1, -1);
#endif
}

// ------------------------------------------------------------------------------------------------
// robustness corpus

/// (corpus) every mesh of ../shared/meshes/robustness, free boundary and Riemann map, as given and
/// with --repair
void test_robustness()
{
  const std::string dir = ricci_flow_test::corpus_path("robustness");
  const std::vector<std::string> names = list_directory(dir);
  RF_CHECK_MSG(names.size() >= 20, "the corpus folder " + dir + " holds " + std::to_string(names.size()) + " meshes");
  const std::vector<std::string> flow_failures = {"NOT_CONVERGED", "LINE_SEARCH_FAILED", "TRIANGLE_INEQUALITY_VIOLATED",
                                                  "SOLVER_FAILED", "TIME_LIMIT_REACHED", "LAYOUT_NOT_INJECTIVE",
                                                  "LAYOUT_BOUNDARY_NOT_SIMPLE"};
  for(const std::string& name : names) {
    std::string path = dir + "/" + name;
    if(path.compare(0, 1, "/") != 0) { char buf[4096]; if(getcwd(buf, sizeof(buf))) path = std::string(buf) + "/" + path; }
    const std::string before = read_bytes(path);
    // the free boundary and the Riemann map, each as given and with --repair; the 10 s are the
    // library's own time cap (--max-seconds), ctest's limit is far above
    for(int run_index = 0; run_index < 4; ++run_index) {
      const bool repair = (run_index & 1) != 0, circle = (run_index & 2) != 0;
      const std::string tag = name + (circle ? " --boundary circle" : "") + (repair ? " --repair" : "");
      const std::string out = tmp("robustness/" + name + (circle ? "_circle" : "") + (repair ? "_repair" : "") + ".obj");
      std::vector<std::string> args = {"disk", path, "--quiet", "--max-seconds", "10", "-o", out};
      if(repair) args.push_back("--repair");
      if(circle) { args.push_back("--boundary"); args.push_back("circle"); }
      const Run r = run(args, 120);
      RF_CHECK_MSG(r.exited && (r.code == 0 || r.code == 1), tag + ": " + describe(r));
      bool ok = false;
      const Json j = load_report(without_obj(out) + "_report.json", ok, tag);
      if(!ok) continue;
      const std::string status = str_of(j, "status");
      // the cap holds (seconds_flow is null when the input was refused before any flow)
      if(!is_null(j, "seconds_flow"))
        RF_CHECK_MSG(num_of(j, "seconds_flow") <= 10.5, tag + ": the flow ran " + std::to_string(num_of(j, "seconds_flow")) + " s");
      RF_CHECK_MSG(r.seconds <= 20, tag + ": the program ran " + std::to_string(r.seconds) + " s");
      RF_CHECK_MSG((r.code == 0) == (status == "OK"), tag + ": exit code " + std::to_string(r.code) + " with status " + status);
      RF_CHECK_MSG(exists(out) == (status == "OK"), tag + ": OBJ written iff OK");
      if(status != "OK") RF_CHECK_MSG(r.err.find(status) != std::string::npos, tag + ": stderr names the status");
      if(status == "OK") {
        // what succeeded must be a valid map of the input
        Mesh m;
        const Obj o = read_obj(out);
        RF_CHECK_MSG(o.parsed && o.textured_faces, tag + ": OBJ");
        std::size_t non_finite = 0;
        for(const P3& p : o.v) non_finite += !(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]));
        for(const P2& p : o.vt) non_finite += !(std::isfinite(p[0]) && std::isfinite(p[1]));
        RF_CHECK_MSG(non_finite == 0, tag + ": NaN or infinite coordinates in the OBJ");
        if(non_finite != 0) continue;
        std::size_t bad = 0;
        for(const Tri& t : o.ft)
          if(CGAL::orientation(K::Point_2(o.vt[t[0]][0], o.vt[t[0]][1]), K::Point_2(o.vt[t[1]][0], o.vt[t[1]][1]),
                               K::Point_2(o.vt[t[2]][0], o.vt[t[2]][1])) != CGAL::POSITIVE) ++bad;
        RF_CHECK_MSG(bad == 0, tag + ": flipped uv triangles in a successful map");
        if(name.size() > 4 && name.compare(name.size() - 4, 4, ".off") == 0 && !repair) {
          const bool read = read_off(path, m);
          RF_CHECK_MSG(read, tag + ": the test cannot read the corpus mesh " + path);
          if(read) check_obj_against(o, m, true, tag, 1e-8, 1e-6, !circle);
        }
      }
      if(name == "synthetic_needle_fan.off" || name == "synthetic_sliver_strip.off")
        RF_CHECK_MSG(status == "OK" || std::find(flow_failures.begin(), flow_failures.end(), status) != flow_failures.end(),
                     tag + ": a valid disk must succeed or fail in the flow, got " + status);
      if(repair) {
        RF_CHECK(is_true(member(j, "repair"), "requested"));
        RF_CHECK_MSG(status != "INCONSISTENT_ORIENTATION", tag + ": --repair left the orientation inconsistent");
      }
    }
    RF_CHECK_MSG(read_bytes(path) == before, name + ": the input file changed");
  }
}

// ------------------------------------------------------------------------------------------------
// boundary conditions: polygon, mixed, circle

/// the boundary vertices of a disk in loop order (the direction of the faces: interior to the left)
std::vector<std::size_t> boundary_loop(const Mesh& m)
{
  const auto ef = edge_faces(m.faces);
  std::map<std::size_t, std::size_t> next;
  for(const Tri& t : m.faces)
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = t[std::size_t(k)], b = t[std::size_t((k + 1) % 3)];
      if(ef.at(std::make_pair((std::min)(a, b), (std::max)(a, b))) == 1) next[a] = b;
    }
  std::vector<std::size_t> loop;
  if(next.empty()) return loop;
  const std::size_t start = next.begin()->first;
  std::size_t v = start;
  do { loop.push_back(v); v = next[v]; } while(v != start && loop.size() <= next.size());
  return loop;
}

/// per-vertex uv angle sums of an OBJ (corners of its uv faces)
std::vector<double> obj_angle_sums(const Obj& o, const Mesh& m)
{
  std::vector<double> sum(m.points.size(), 0);
  for(std::size_t f = 0; f < m.faces.size() && f < o.ft.size(); ++f)
    for(int k = 0; k < 3; ++k)
      sum[m.faces[f][std::size_t(k)]] += uv_angle(o.vt[o.ft[f][std::size_t(k)]], o.vt[o.ft[f][std::size_t((k + 1) % 3)]],
                                                  o.vt[o.ft[f][std::size_t((k + 2) % 3)]]);
  return sum;
}

/// per-vertex conformal factor of the uv metric against the 3D one, u_i = w_ij + w_ik - w_jk with
/// w = log(uv length / 3D length), averaged over the faces around i
std::vector<double> obj_conformal_factors(const Obj& o, const Mesh& m)
{
  std::vector<double> u(m.points.size(), 0), count(m.points.size(), 0);
  for(std::size_t f = 0; f < m.faces.size() && f < o.ft.size(); ++f) {
    double w[3];
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = m.faces[f][std::size_t(k)], b = m.faces[f][std::size_t((k + 1) % 3)];
      w[k] = std::log(dist2(o.vt[o.ft[f][std::size_t(k)]], o.vt[o.ft[f][std::size_t((k + 1) % 3)]]) / dist3(m.points[a], m.points[b]));
    }
    for(int k = 0; k < 3; ++k) {
      const std::size_t v = m.faces[f][std::size_t(k)];
      u[v] += w[k] + w[(k + 2) % 3] - w[(k + 1) % 3];
      count[v] += 1;
    }
  }
  for(std::size_t v = 0; v < u.size(); ++v) if(count[v] > 0) u[v] /= count[v];
  return u;
}

/// the per-vertex uv of an OBJ written per vertex (vt i belongs to v i)
P2 uv_of(const Obj& o, std::size_t v) { return v < o.vt.size() ? o.vt[v] : P2{{0, 0}}; }

/// the largest distance of the boundary vertices strictly between positions a and b of `loop`
/// (b > a, modulo the loop size) from the line through them, over their distance
double off_line(const Obj& o, const std::vector<std::size_t>& loop, std::size_t a, std::size_t b)
{
  const P2 p = uv_of(o, loop[a % loop.size()]), q = uv_of(o, loop[b % loop.size()]);
  const double dx = q[0] - p[0], dy = q[1] - p[1], d2 = dx * dx + dy * dy;
  double worst = 0;
  for(std::size_t i = a + 1; i < b; ++i) {
    const P2 r = uv_of(o, loop[i % loop.size()]);
    worst = (std::max)(worst, std::abs(dx * (r[1] - p[1]) - dy * (r[0] - p[0])) / d2);
  }
  return worst;
}

void test_boundary_polygon(const Mesh& nef)
{
  const std::vector<std::size_t> loop = boundary_loop(nef);
  const std::size_t n = loop.size();
  RF_CHECK(n >= 12);
  if(n < 12) return;
  std::vector<std::size_t> corner_pos = {0, n / 4, n / 2, 3 * n / 4};
  std::string text = "# a rectangle\n";
  for(std::size_t c : corner_pos) text += std::to_string(loop[c]) + " 90   # right angle\n";
  write_bytes(tmp("corners.txt"), text);
  const Run r = run({"disk", nefertiti, "--boundary", "polygon", "--corners", tmp("corners.txt"), "--quiet", "-o", tmp("polygon/map.obj")});
  RF_CHECK_MSG(r.exited && r.code == 0, "polygon: " + describe(r));
  const Obj o = read_obj(tmp("polygon/map.obj"));
  check_obj_against(o, nef, true, "polygon", 0, 1e-7, false);
  if(o.parsed && o.ft.size() == nef.faces.size()) {
    const std::vector<double> sums = obj_angle_sums(o, nef);
    const std::vector<char> b = boundary_vertices(nef);
    double corner = 0, side = 0, inside = 0;
    for(std::size_t v = 0; v < nef.points.size(); ++v) {
      if(!b[v]) { inside = (std::max)(inside, std::abs(sums[v] - 2 * pi)); continue; }
      const bool is_corner = std::find(corner_pos.begin(), corner_pos.end(), std::size_t(std::find(loop.begin(), loop.end(), v) - loop.begin())) != corner_pos.end();
      (is_corner ? corner : side) = (std::max)(is_corner ? corner : side, std::abs(sums[v] - (is_corner ? pi / 2 : pi)));
    }
    RF_CHECK_MSG(corner <= 1e-7, "polygon: corner angles off by " + num(corner));
    RF_CHECK_MSG(side <= 1e-7, "polygon: side vertices not straight, off by " + num(side));
    RF_CHECK_MSG(inside <= 1e-7, "polygon: not flat inside, off by " + num(inside));
    double line = 0;
    for(std::size_t c = 0; c < 4; ++c) line = (std::max)(line, off_line(o, loop, corner_pos[c], c == 3 ? n : corner_pos[c + 1]));
    RF_CHECK_MSG(line <= 1e-7, "polygon: sides not straight, " + num(line));
    // a rectangle: opposite sides parallel and equal, turning counter-clockwise
    P2 q[4];
    for(int c = 0; c < 4; ++c) q[c] = uv_of(o, loop[corner_pos[std::size_t(c)]]);
    double worst = 0;
    for(int c = 0; c < 2; ++c) {
      const P2 d0 = {{q[c + 1][0] - q[c][0], q[c + 1][1] - q[c][1]}}, d2 = {{q[(c + 3) % 4][0] - q[c + 2][0], q[(c + 3) % 4][1] - q[c + 2][1]}};
      worst = (std::max)(worst, std::hypot(d0[0] + d2[0], d0[1] + d2[1]) / std::hypot(d0[0], d0[1]));
    }
    RF_CHECK_MSG(worst <= 1e-7, "polygon: not a parallelogram, " + num(worst));
  }
  bool ok = false;
  const Json j = load_report(tmp("polygon/map_report.json"), ok, "polygon");
  if(ok) {
    RF_CHECK(str_of(j, "status") == "OK");
    RF_CHECK(str_of(j, "boundary") == "polygon");
    RF_CHECK(num_of(j, "max_curvature_error") <= 1e-10);
    RF_CHECK(num_of(j, "cones") == 0);
    RF_CHECK(is_true(j, "layout_injective"));
  }
  // the default boundary is reported as "free"
  {
    const Run rf = run({"disk", nefertiti, "--quiet", "-o", tmp("polygon/free.obj")});
    RF_CHECK_MSG(rf.exited && rf.code == 0, "free: " + describe(rf));
    const Json jf = load_report(tmp("polygon/free_report.json"), ok, "free");
    if(ok) RF_CHECK(str_of(jf, "boundary") == "free");
  }

  // corners file errors: exit 1, the status, no OBJ, the message names the line (line 2: line 1 is a comment)
  std::size_t inside = 0;
  {
    const std::vector<char> b = boundary_vertices(nef);
    while(b[inside]) ++inside;
  }
  const std::string c0 = std::to_string(loop[0]), c1 = std::to_string(loop[n / 4]), c2 = std::to_string(loop[n / 2]),
                    c3 = std::to_string(loop[3 * n / 4]);
  struct Bad { std::string text, status; bool names_line; };
  const std::vector<Bad> bad = {
    {std::to_string(inside) + " 90\n" + c1 + " 90\n" + c2 + " 90\n" + c3 + " 90\n", "INVALID_PARAMETER", true},
    {c0 + " 0\n" + c1 + " 180\n" + c2 + " 90\n" + c3 + " 90\n", "TARGET_CURVATURE_OUT_OF_BOUNDS", true},
    {c0 + " 400\n" + c1 + " 90\n" + c2 + " 90\n" + c3 + " -130\n", "TARGET_CURVATURE_OUT_OF_BOUNDS", true},
    {c0 + " 360\n", "TARGET_CURVATURE_OUT_OF_BOUNDS", true},
    {c0 + " nan\n", "TARGET_CURVATURE_OUT_OF_BOUNDS", true},
    {c0 + " 90 7\n", "INVALID_PARAMETER", true},
    {c0 + "\n", "INVALID_PARAMETER", true},
    {c0 + " ninety\n", "INVALID_PARAMETER", true},
    {"x 90\n", "INVALID_PARAMETER", true},
    {"-1 90\n", "INVALID_PARAMETER", true},
    {std::to_string(nef.points.size()) + " 90\n", "INVALID_PARAMETER", true},
    {c0 + " 90\n" + c0 + " 90\n", "INVALID_PARAMETER", false}, // names line 3
    {c0 + " 90\n" + c1 + " 90\n" + c2 + " 90\n", "GAUSS_BONNET_VIOLATED", false},
    {c0 + " 90\n" + c1 + " 90\n" + c2 + " 90\n" + c3 + " 91\n", "GAUSS_BONNET_VIOLATED", false},
    {"# nothing\n", "GAUSS_BONNET_VIOLATED", false},
  };
  for(std::size_t i = 0; i < bad.size(); ++i) {
    const std::string name = "bad_corners_" + std::to_string(i), file = tmp(name + ".txt");
    write_bytes(file, "# a comment\n" + bad[i].text);
    const Json jb = expect_failure({"disk", nefertiti, "--boundary", "polygon", "--corners", file}, name, bad[i].status);
    if(!jb.is_object()) continue;
    RF_CHECK_MSG(str_of(jb, "boundary") == "polygon", name + ": report boundary");
    RF_CHECK(is_null(jb, "max_curvature_error") && num_of(jb, "iterations") == 0);
    if(bad[i].names_line) RF_CHECK_MSG(str_of(jb, "message").find("line 2") != std::string::npos, name + ": " + str_of(jb, "message"));
  }
  expect_failure({"disk", nefertiti, "--boundary", "polygon", "--corners", tmp("no_such_corners.txt")}, "missing_corners", "FILE_NOT_READABLE");
  // a reflex corner is fine where Gauss-Bonnet holds: five right angles and one of 270 degrees
  {
    std::string l = "";
    for(int i = 0; i < 6; ++i) l += std::to_string(loop[std::size_t(i) * n / 6]) + (i == 3 ? " 270\n" : " 90\n");
    write_bytes(tmp("l_shape.txt"), l);
    const Run rl = run({"disk", nefertiti, "--boundary", "polygon", "--corners", tmp("l_shape.txt"), "--quiet", "-o", tmp("polygon/l.obj")});
    RF_CHECK_MSG(rl.exited && (rl.code == 0 || rl.code == 1), "L shape: " + describe(rl));
    RF_CHECK_MSG(rl.err.find("GAUSS_BONNET") == std::string::npos && rl.err.find("OUT_OF_BOUNDS") == std::string::npos &&
                 rl.err.find("INVALID_PARAMETER") == std::string::npos, "L shape refused: " + rl.err);
  }
}

void test_boundary_mixed(const Mesh& nef)
{
  const std::vector<std::size_t> loop = boundary_loop(nef);
  const std::size_t n = loop.size(), half = n / 2;
  RF_CHECK(n >= 12);
  if(n < 12) return;
  for(int variant = 0; variant < 2; ++variant) {
    const std::string name = variant == 0 ? "mixed" : "mixed_nonzero";
    std::map<std::size_t, double> prescribed;
    std::string text = "# u on half of the boundary\n";
    for(std::size_t i = 0; i <= half; ++i) {
      const double u = variant == 0 ? 0.0 : 0.1 * std::sin(3.0 * double(i) / double(half));
      prescribed[loop[i]] = u;
      text += std::to_string(loop[i]) + " " + num(u) + "\n";
    }
    write_bytes(tmp(name + ".txt"), text);
    const Run r = run({"disk", nefertiti, "--boundary", "mixed", "--scale", tmp(name + ".txt"), "--quiet", "-o", tmp("mixed/" + name + ".obj")});
    RF_CHECK_MSG(r.exited && r.code == 0, name + ": " + describe(r));
    const Obj o = read_obj(tmp("mixed/" + name + ".obj"));
    check_obj_against(o, nef, true, name, 0, 1e-7, false);
    if(o.parsed && o.ft.size() == nef.faces.size()) {
      // u is the prescribed value where prescribed (the layout is not rescaled)
      const std::vector<double> u = obj_conformal_factors(o, nef);
      double worst_u = 0;
      for(const auto& p : prescribed) worst_u = (std::max)(worst_u, std::abs(u[p.first] - p.second));
      RF_CHECK_MSG(worst_u <= 1e-7, name + ": prescribed u missed by " + num(worst_u));
      // straight on the other half, flat inside
      const std::vector<double> sums = obj_angle_sums(o, nef);
      const std::vector<char> b = boundary_vertices(nef);
      double side = 0, inside = 0, turning = 0;
      for(std::size_t v = 0; v < nef.points.size(); ++v) {
        if(!b[v]) inside = (std::max)(inside, std::abs(sums[v] - 2 * pi));
        else if(!prescribed.count(v)) side = (std::max)(side, std::abs(sums[v] - pi));
        else turning += pi - sums[v];
      }
      RF_CHECK_MSG(side <= 1e-7, name + ": free half not straight, off by " + num(side));
      RF_CHECK_MSG(inside <= 1e-7, name + ": not flat inside, off by " + num(inside));
      RF_CHECK_MSG(std::abs(turning - 2 * pi) <= 1e-6, name + ": Gauss-Bonnet, turning of the prescribed half " + num(turning));
      RF_CHECK_MSG(off_line(o, loop, half, n) <= 1e-7, name + ": the free half is not one segment");
    }
    bool ok = false;
    const Json j = load_report(tmp("mixed/" + name + "_report.json"), ok, name);
    if(ok) {
      RF_CHECK(str_of(j, "status") == "OK");
      RF_CHECK(str_of(j, "boundary") == "mixed");
      RF_CHECK(num_of(j, "max_curvature_error") <= 1e-10);
    }
  }
  // scale file errors
  std::size_t inside = 0;
  {
    const std::vector<char> b = boundary_vertices(nef);
    while(b[inside]) ++inside;
  }
  const std::string c0 = std::to_string(loop[0]), c1 = std::to_string(loop[1]);
  struct Bad { std::string text, status; };
  const std::vector<Bad> bad = {
    {std::to_string(inside) + " 0\n", "INVALID_PARAMETER"},
    {c0 + " nan\n", "INVALID_PARAMETER"},
    {c0 + " inf\n", "INVALID_PARAMETER"},
    {c0 + " zero\n", "INVALID_PARAMETER"},
    {c0 + "\n", "INVALID_PARAMETER"},
    {c0 + " 0 0\n", "INVALID_PARAMETER"},
    {std::to_string(nef.points.size()) + " 0\n", "INVALID_PARAMETER"},
    {c0 + " 0\n" + c1 + " 0\n" + c0 + " 0\n", "INVALID_PARAMETER"},
    {"\n# no prescribed vertex: every vertex has a curvature target, flat and straight\n", "GAUSS_BONNET_VIOLATED"},
  };
  for(std::size_t i = 0; i < bad.size(); ++i) {
    const std::string name = "bad_scale_" + std::to_string(i), file = tmp(name + ".txt");
    write_bytes(file, "# a comment\n" + bad[i].text);
    const Json jb = expect_failure({"disk", nefertiti, "--boundary", "mixed", "--scale", file}, name, bad[i].status);
    if(!jb.is_object()) continue;
    RF_CHECK_MSG(str_of(jb, "boundary") == "mixed", name + ": report boundary");
    RF_CHECK(num_of(jb, "iterations") == 0);
    if(bad[i].status == "INVALID_PARAMETER") RF_CHECK_MSG(str_of(jb, "message").find("line") != std::string::npos, name + ": " + str_of(jb, "message"));
  }
  expect_failure({"disk", nefertiti, "--boundary", "mixed", "--scale", tmp("no_such_scale.txt")}, "missing_scale", "FILE_NOT_READABLE");
}

void test_boundary_circle(const Mesh& nef)
{
  const Run r = run({"disk", nefertiti, "--boundary", "circle", "--quiet", "-o", tmp("circle/map.obj")});
  RF_CHECK_MSG(r.exited && r.code == 0, "circle: the Riemann map of nefertiti succeeds: " + describe(r));
  bool ok = false;
  const Json j = load_report(tmp("circle/map_report.json"), ok, "circle");
  if(!ok) return;
  RF_CHECK(str_of(j, "boundary") == "circle");
  RF_CHECK_MSG(str_of(j, "status") == "OK", "circle: status " + str_of(j, "status") + ": " + str_of(j, "message").substr(0, 200));
  const Obj o = read_obj(tmp("circle/map.obj"));
  if(!o.parsed || o.vt.size() != nef.points.size()) { RF_CHECK_MSG(false, "circle: the OBJ does not parse or is not per vertex"); return; }
  const std::vector<char> b = boundary_vertices(nef);
  // not the free-boundary map: a map onto the unit circle cannot keep every boundary length of
  // this mesh (its boundary is not a unit-circle polygon)
  {
    bool kept = true;
    for(const auto& e : edge_faces(nef.faces))
      if(e.second == 1) {
        const double l3 = dist3(nef.points[e.first.first], nef.points[e.first.second]);
        kept = kept && std::abs(dist2(o.vt[e.first.first], o.vt[e.first.second]) - l3) <= 1e-9 * l3;
      }
    RF_CHECK_MSG(!kept, "--boundary circle returned the free-boundary map (every boundary edge kept its length)");
  }
  RF_CHECK(num_of(j, "max_curvature_error") <= 1e-10);
  check_obj_against(o, nef, true, "circle", 0, 1e-7, false);
  // boundary on the unit circle, interior strictly inside
  double radius = 0, inner = 0;
  for(std::size_t v = 0; v < nef.points.size(); ++v) {
    const double rho = std::hypot(o.vt[v][0], o.vt[v][1]);
    if(b[v]) radius = (std::max)(radius, std::abs(rho - 1));
    else inner = (std::max)(inner, rho);
  }
  RF_CHECK_MSG(radius <= 1e-8, "circle: boundary off the unit circle by " + num(radius));
  RF_CHECK_MSG(inner < 1, "circle: an interior vertex outside the disk, radius " + num(inner));
  // the default normalisation: the interior vertex farthest from the boundary (smallest index on
  // ties) at the centre, the boundary vertex of smallest index at angle 0
  const std::vector<int> depth = depth_from_boundary(nef);
  std::size_t centre = 0;
  for(std::size_t v = 0; v < depth.size(); ++v) if(depth[v] > depth[centre]) centre = v;
  std::size_t anchor = 0;
  while(!b[anchor]) ++anchor;
  RF_CHECK_MSG(std::hypot(o.vt[centre][0], o.vt[centre][1]) <= 1e-8, "circle: the centre vertex is not at 0");
  RF_CHECK_MSG(std::hypot(o.vt[anchor][0] - 1, o.vt[anchor][1]) <= 1e-8, "circle: the anchor vertex is not at angle 0");
}

void test_boundary_usage()
{
  const std::string dir = tmp("boundary_usage");
  make_dir(dir);
  write_bytes(tmp("any.txt"), "");
  // the arguments and what the message must name
  const std::vector<std::pair<std::vector<std::string>, std::string> > bad = {
    {{"disk", nefertiti, "--boundary", "polygon"}, "--corners"},
    {{"disk", nefertiti, "--boundary", "mixed"}, "--scale"},
    {{"disk", nefertiti, "--corners", tmp("any.txt")}, "--corners"},
    {{"disk", nefertiti, "--scale", tmp("any.txt")}, "--scale"},
    {{"disk", nefertiti, "--boundary", "mixed", "--corners", tmp("any.txt")}, "--corners"},
    {{"disk", nefertiti, "--boundary", "polygon", "--scale", tmp("any.txt")}, "--"},
    {{"disk", nefertiti, "--boundary", "circle", "--corners", tmp("any.txt")}, "--corners"},
    {{"disk", nefertiti, "--boundary", "square"}, "--boundary"},
    {{"disk", nefertiti, "--boundary", ""}, "--boundary"},
    {{"disk", nefertiti, "--boundary", "polygon", "--corners"}, "--corners"},
    {{"disk", nefertiti, "--boundary", "mixed", "--scale"}, "--scale"},
  };
  for(const auto& b : bad) check_usage_error(run_in(dir, b.first), quoted_line(b.first), b.second, "disk");
  RF_CHECK_MSG(list_directory(dir).empty(), "files written on usage errors");
  const Run h = run_in(dir, {"disk", "--help"});
  for(const char* word : {"circle", "polygon", "mixed", "--corners", "--scale"})
    RF_CHECK_MSG(h.out.find(word) != std::string::npos, std::string("disk --help does not mention ") + word);
}

} // namespace


// --subdivision: the common subdivision tiles the input surface (total 3D area), its texture
// triangles are all positively oriented (exact) and tile the layout (total uv area = that of
// the input OBJ's triangles, which do not fold here)
double area3(const P3& a, const P3& b, const P3& c)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] }, v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2], z = u[0] * v[1] - u[1] * v[0];
  return 0.5 * std::sqrt(x * x + y * y + z * z);
}

double area2(const P2& a, const P2& b, const P2& c) { return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])); }

/// `disk INPUT --subdivision EXTRA...` into flips/NAME.obj
void check_subdivision(const std::string& input, const std::string& name, const std::vector<std::string>& extra)
{
  std::vector<std::string> args = {"disk", input, "--subdivision", "-o", tmp("flips/" + name + ".obj")};
  args.insert(args.end(), extra.begin(), extra.end());
  const Run r = run(args);
  RF_CHECK_MSG(r.exited && r.code == 0, "subdivision " + name + ": " + describe(r));
  bool ok = false;
  const Json j = load_report(tmp("flips/" + name + "_report.json"), ok, "subdivision " + name);
  if(!ok) return;
  RF_CHECK_MSG(str_of(j, "subdivision") == tmp("flips/" + name + "_subdivision.obj"), "subdivision " + name + ": path in the report");
  const Obj in = read_obj(tmp("flips/" + name + ".obj")), sub = read_obj(tmp("flips/" + name + "_subdivision.obj"));
  RF_CHECK_MSG(in.parsed && sub.parsed && sub.textured_faces, "subdivision " + name + ": both OBJ files parse");
  if(!in.parsed || !sub.parsed) return;
  RF_CHECK_MSG(double(sub.f.size()) == num_of(j, "subdivision_triangles") && sub.f.size() >= in.f.size(),
               "subdivision " + name + ": triangle count");
  double a_in = 0, a_sub = 0, uv_in = 0, uv_sub = 0;
  std::size_t folded = 0;
  for(std::size_t f = 0; f < in.f.size(); ++f) {
    a_in += area3(in.v[in.f[f][0]], in.v[in.f[f][1]], in.v[in.f[f][2]]);
    uv_in += area2(in.vt[in.ft[f][0]], in.vt[in.ft[f][1]], in.vt[in.ft[f][2]]);
  }
  for(std::size_t f = 0; f < sub.f.size(); ++f) {
    a_sub += area3(sub.v[sub.f[f][0]], sub.v[sub.f[f][1]], sub.v[sub.f[f][2]]);
    uv_sub += area2(sub.vt[sub.ft[f][0]], sub.vt[sub.ft[f][1]], sub.vt[sub.ft[f][2]]);
    if(CGAL::orientation(K::Point_2(sub.vt[sub.ft[f][0]][0], sub.vt[sub.ft[f][0]][1]), K::Point_2(sub.vt[sub.ft[f][1]][0], sub.vt[sub.ft[f][1]][1]),
                         K::Point_2(sub.vt[sub.ft[f][2]][0], sub.vt[sub.ft[f][2]][1])) != CGAL::POSITIVE) ++folded;
  }
  RF_CHECK_MSG(folded == 0 && num_of(j, "subdivision_faces_flipped") == 0, "subdivision " + name + ": no folded texture triangle");
  RF_CHECK_MSG(std::abs(a_sub - a_in) <= 1e-9 * a_in, "subdivision " + name + ": it tiles the input surface, area " + num(a_sub) + " vs " + num(a_in));
  if(num_of(j, "input_faces_flipped") == 0)
    RF_CHECK_MSG(std::abs(uv_sub - uv_in) <= 1e-9 * uv_in, "subdivision " + name + ": it tiles the layout, uv area " + num(uv_sub) + " vs " + num(uv_in));
}

/// the default run (flips on): the report's flip fields, the OBJ against them (input faces that
/// fold are counted exactly as the report says), the option's values, the subdivision, the
/// symmetric double
void test_flips(const Mesh& nef)
{
  const Default_flips default_flips;
  for(int variant = 0; variant < 2; ++variant) {
    const std::string name = variant == 0 ? "default" : "off";
    const std::string out = tmp("flips/" + name + ".obj");
    std::vector<std::string> args = {"disk", nefertiti, "-o", out};
    if(variant == 1) { args.push_back("--flips"); args.push_back("off"); }
    const Run r = run(args);
    RF_CHECK_MSG(r.exited && r.code == 0, "flips " + name + ": " + describe(r));
    bool ok = false;
    const Json j = load_report(without_obj(out) + "_report.json", ok, "flips " + name);
    if(!ok) continue;
    RF_CHECK_MSG(report_checks::is_bool(j, "flips_enabled", variant == 0), "flips " + name + ": flips_enabled");
    if(variant == 0) RF_CHECK_MSG(num_of(j, "flips") > 0, "flips default: nefertiti is flipped to Delaunay first");
    else RF_CHECK_MSG(num_of(j, "flips") == 0 && num_of(j, "input_faces_flipped") == 0, "flips off: no flips");
    const Obj o = read_obj(out);
    RF_CHECK_MSG(o.parsed && o.f == nef.faces && o.ft.size() == o.f.size(), "flips " + name + ": the OBJ keeps the input faces");
    if(!o.parsed || o.ft.size() != o.f.size()) continue;
    std::size_t folded = 0;
    for(const Tri& t : o.ft)
      if(CGAL::orientation(K::Point_2(o.vt[t[0]][0], o.vt[t[0]][1]), K::Point_2(o.vt[t[1]][0], o.vt[t[1]][1]),
                           K::Point_2(o.vt[t[2]][0], o.vt[t[2]][1])) != CGAL::POSITIVE)
        ++folded;
    RF_CHECK_MSG(double(folded) == num_of(j, "input_faces_flipped"),
                 "flips " + name + ": input_faces_flipped is the number of folded OBJ faces, " + std::to_string(folded));
    // free boundary: boundary edges are never flipped and keep their length in the uv plane
    const auto ef = edge_faces(nef.faces);
    double worst = 0;
    for(std::size_t f = 0; f < nef.faces.size(); ++f)
      for(int k = 0; k < 3; ++k) {
        const std::size_t a = nef.faces[f][std::size_t(k)], b = nef.faces[f][std::size_t((k + 1) % 3)];
        if(ef.at(std::make_pair((std::min)(a, b), (std::max)(a, b))) != 1) continue;
        const double l3 = dist3(nef.points[a], nef.points[b]);
        worst = (std::max)(worst, std::abs(dist2(o.vt[o.ft[f][std::size_t(k)]], o.vt[o.ft[f][std::size_t((k + 1) % 3)]]) - l3) / l3);
      }
    RF_CHECK_MSG(worst <= 1e-9, "flips " + name + ": boundary lengths kept, " + num(worst));
  }
  check_subdivision(nefertiti, "sub_nefertiti", {});
  check_subdivision(nefertiti, "sub_nefertiti_circle", {"--boundary", "circle"});
  // --boundary-flips on: the symmetric double (nefertiti doubles: a boundary triangle is obtuse)
  {
    const Run r = run({"disk", nefertiti, "--boundary-flips", "on", "-o", tmp("flips/bf.obj")});
    RF_CHECK_MSG(r.exited && r.code == 0, "--boundary-flips on: " + describe(r));
    bool ok = false;
    const Json j = load_report(tmp("flips/bf_report.json"), ok, "boundary flips");
    if(ok) {
      RF_CHECK_MSG(is_true(j, "boundary_flips") && str_of(j, "status") == "OK" && num_of(j, "max_curvature_error") <= 1e-10,
                   "--boundary-flips on: OK, reported");
      RF_CHECK_MSG(is_true(j, "layout_injective"), "--boundary-flips on: injective layout");
    }
    const Run u1 = run({"disk", nefertiti, "--boundary-flips", "on", "--flips", "off"});
    RF_CHECK_MSG(u1.exited && u1.code == 2, "--boundary-flips on --flips off: a usage error");
    // the subdivision of the flowed double, cut back to the disk (nefertiti doubles)
    const Run u2 = run({"disk", nefertiti, "--boundary-flips", "on", "--subdivision", "-o", tmp("flips/bfsub.obj")});
    RF_CHECK_MSG(u2.exited && u2.code == 0, "--boundary-flips on --subdivision: " + describe(u2));
    const Json js = load_report(tmp("flips/bfsub_report.json"), ok, "boundary flips with subdivision");
    if(ok) {
      RF_CHECK_MSG(is_true(js, "boundary_flips"), "--boundary-flips on --subdivision: the double was used");
      RF_CHECK_MSG(str_of(js, "subdivision") == tmp("flips/bfsub_subdivision.obj"), "--boundary-flips on --subdivision: path");
      RF_CHECK_MSG(num_of(js, "subdivision_triangles") > 562 && num_of(js, "subdivision_faces_flipped") == 0,
                   "--boundary-flips on --subdivision: " + std::to_string(num_of(js, "subdivision_triangles")) + " triangles, " +
                   std::to_string(num_of(js, "subdivision_faces_flipped")) + " folded");
    }
    check_subdivision(nefertiti, "sub_nefertiti_bf", {"--boundary-flips", "on"}); // tiles surface and layout
    const Json jb = load_report(tmp("flips/bf_report.json"), ok, "boundary flips");
    if(ok) {
      RF_CHECK_MSG(is_true(jb, "doubled") && num_of(jb, "restoring_flips") >= 1 && num_of(jb, "stuck_edges") >= 0,
                   "--boundary-flips on: doubled, restoring_flips, stuck_edges reported");
    }
    // the Riemann map on the double: nefertiti's double keeps stuck edges, measured through their
    // Delaunay metric; its subdivision follows the Euclidean flips that put that metric back on
    // the symmetric triangulation
    const Run c = run({"disk", nefertiti, "--boundary", "circle", "--boundary-flips", "on", "-o", tmp("flips/bfc.obj")});
    RF_CHECK_MSG(c.exited && c.code == 0, "--boundary circle --boundary-flips on: " + describe(c));
    const Json jc = load_report(tmp("flips/bfc_report.json"), ok, "Riemann map on the double");
    if(ok) {
      RF_CHECK_MSG(str_of(jc, "status") == "OK" && num_of(jc, "max_curvature_error") <= 1e-10 && is_true(jc, "doubled") &&
                   num_of(jc, "restoring_flips") >= 1 && num_of(jc, "stuck_edges") >= 1 && num_of(jc, "iterations") <= 20 &&
                   is_true(jc, "layout_injective"),
                   "--boundary circle --boundary-flips on: OK on the double, kites and stuck edges reported, injective");
      RF_CHECK_MSG(is_false(jc, "warm_start"), "--boundary circle --boundary-flips on: warm_start reported (false: no restart)");
    }
    const Obj oc = read_obj(tmp("flips/bfc.obj"));
    double rmax = 0;
    for(const auto& t : oc.vt) rmax = std::max(rmax, std::hypot(t[0], t[1]));
    RF_CHECK_MSG(oc.parsed && std::abs(rmax - 1) <= 1e-9, "--boundary circle --boundary-flips on: the layout fills the unit disk, max |uv| " + num(rmax));
    check_subdivision(nefertiti, "sub_nefertiti_bfc", {"--boundary", "circle", "--boundary-flips", "on"}); // with stuck edges
  }
  const Run bad = run({"disk", nefertiti, "--flips", "maybe"});
  RF_CHECK_MSG(bad.exited && bad.code == 2 && bad.err.find("--flips") != std::string::npos, "--flips maybe: a usage error");
}

/// (corpus) a disk that needs flips: cgal_mannequin-devil fails without them
/// (TRIANGLE_INEQUALITY_VIOLATED) and maps with them; its subdivision tiles surface and layout
void test_flips_corpus()
{
  const Default_flips default_flips;
  const std::string devil = ricci_flow_test::corpus_path("disk/cgal_mannequin-devil.off");
  Mesh m;
  RF_CHECK_MSG(read_off(devil, m) && m.faces.size() == 25888, "the corpus disk " + devil + " cannot be read");
  make_dir(tmp("flips"));
  const Run off = run({"disk", devil, "--flips", "off", "-o", tmp("flips/devil_off.obj")});
  RF_CHECK_MSG(off.exited && off.code == 1, "devil --flips off: exit 1, " + describe(off));
  bool ok = false;
  Json j = load_report(tmp("flips/devil_off_report.json"), ok, "devil off");
  if(ok) RF_CHECK_MSG(str_of(j, "status") == "TRIANGLE_INEQUALITY_VIOLATED", "devil --flips off: " + str_of(j, "status"));
  check_subdivision(devil, "sub_devil", {});
  const Run on = run({"disk", devil, "-o", tmp("flips/devil_on.obj")});
  RF_CHECK_MSG(on.exited && on.code == 0, "devil (flips on by default): " + describe(on));
  j = load_report(tmp("flips/devil_on_report.json"), ok, "devil on");
  if(ok) {
    RF_CHECK_MSG(str_of(j, "status") == "OK" && num_of(j, "max_curvature_error") <= 1e-10, "devil with flips: OK");
    RF_CHECK_MSG(is_true(j, "layout_injective"), "devil with flips: the intrinsic layout is injective");
    RF_CHECK_MSG(num_of(j, "flips") > 1000, "devil with flips: thousands of flips");
  }
}

// ------------------------------------------------------------------------------------------------
// --scheme: the circle-packing schemes through the program

// ------------------------------------------------------------------------------------------------
// --precision quad: the Riemann map of a zigzag strip of height 1e-7 (robustness/synthetic_sliver_strip,
// rebuilt here), which double precision cannot hold (test_riemann_map, sections 8 and 9)

void test_precision()
{
  typedef boost::multiprecision::cpp_bin_float_100 Big;
  std::string off = "OFF\n42 40 0\n";
  for(int i = 0; i < 42; ++i) off += num(0.025 * i) + (i % 2 ? " 1e-07 0\n" : " 0 0\n");
  for(int i = 0; i + 2 < 42; ++i)
    off += i % 2 == 0 ? "3 " + std::to_string(i) + " " + std::to_string(i + 2) + " " + std::to_string(i + 1) + "\n"
                      : "3 " + std::to_string(i) + " " + std::to_string(i + 1) + " " + std::to_string(i + 2) + "\n";
  write_bytes(tmp("strip.off"), off);
  // double: a clear failure that names the crowding
  const Run rd = run({"disk", tmp("strip.off"), "--boundary", "circle", "--flips", "off", "--quiet", "-o", tmp("strip_double/map.obj")});
  RF_CHECK_MSG(rd.exited && rd.code == 1, "strip in double: exit 1, " + describe(rd));
  bool ok = false;
  const Json jd = load_report(tmp("strip_double/map_report.json"), ok, "strip in double");
  if(ok) RF_CHECK_MSG(str_of(jd, "precision") == "double" && str_of(jd, "message").find("crowded") != std::string::npos,
                      "strip in double: the message names the crowding: " + str_of(jd, "message"));
  for(const char* flips : {"off", "on"}) {
    const std::string dir = tmp(std::string("strip_quad_flips_") + flips);
    const Run rq = run({"disk", tmp("strip.off"), "--boundary", "circle", "--precision", "quad", "--flips", flips, "--quiet", "-o", dir + "/map.obj"});
    const std::string what = std::string("strip, --precision quad --flips ") + flips;
    RF_CHECK_MSG(rq.exited && rq.code == 0, what + ": " + describe(rq));
    const Json j = load_report(dir + "/map_report.json", ok, what);
    if(!ok) continue;
    RF_CHECK_MSG(str_of(j, "status") == "OK" && str_of(j, "precision") == "quad" && is_true(j, "layout_injective") &&
                 num_of(j, "max_curvature_error") <= 1e-10 && num_of(j, "iterations") <= 20,
                 what + ": OK, injective, curvature reached in at most 20 Newton steps: " + str_of(j, "message"));
    if(std::string(flips) == "on") continue; // (flips: the OBJ keeps the input faces, which may fold)
    // the OBJ's vt values, read in 100 digits (exact for what binary128 writes) and in double
    std::ifstream in((dir + "/map.obj").c_str());
    std::string line;
    std::vector<std::array<Big, 2> > vt;
    std::vector<std::array<std::size_t, 3> > faces;
    std::size_t long_values = 0;
    while(std::getline(in, line)) {
      std::istringstream ls(line);
      std::string key, a, b, c;
      ls >> key;
      if(key == "vt" && (ls >> a >> b)) {
        vt.push_back({{Big(a), Big(b)}});
        long_values += (a.size() > 30) + (b.size() > 30);
      } else if(key == "f" && (ls >> a >> b >> c)) {
        faces.push_back({{std::size_t(std::strtoul(a.c_str() + a.find('/') + 1, nullptr, 10) - 1),
                          std::size_t(std::strtoul(b.c_str() + b.find('/') + 1, nullptr, 10) - 1),
                          std::size_t(std::strtoul(c.c_str() + c.find('/') + 1, nullptr, 10) - 1)}});
      }
    }
    RF_CHECK_MSG(vt.size() == 42 && faces.size() == 40, what + ": 42 vt, 40 faces");
    std::size_t folded = 0, folded_double = 0;
    for(const auto& f : faces) {
      if(f[0] >= vt.size() || f[1] >= vt.size() || f[2] >= vt.size()) { ++folded; continue; }
      const auto &p = vt[f[0]], &q = vt[f[1]], &r = vt[f[2]];
      if(!((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]) > 0)) ++folded;
      typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_2 Pt;
      auto d = [](const std::array<Big, 2>& x) { return Pt(static_cast<double>(x[0]), static_cast<double>(x[1])); };
      if(CGAL::orientation(d(p), d(q), d(r)) != CGAL::LEFT_TURN) ++folded_double;
    }
    RF_CHECK_MSG(folded == 0, what + ": every face of the OBJ positively oriented in its written digits, " + std::to_string(folded) + " not");
    RF_CHECK_MSG(long_values > 0 && folded_double > 0,
                 what + ": the extra digits are needed (" + std::to_string(long_values) + " long values; read as doubles, " +
                 std::to_string(folded_double) + " faces fold)");
  }
  // what quad refuses, and usage errors
  const Run rb = run({"disk", tmp("strip.off"), "--boundary", "circle", "--precision", "quad", "--flips", "on", "--boundary-flips", "on",
                      "--quiet", "-o", tmp("strip_quad_double/map.obj")});
  RF_CHECK_MSG(rb.exited && rb.code == 1, "--precision quad --boundary-flips on: exit 1, " + describe(rb));
  const Json jb = load_report(tmp("strip_quad_double/map_report.json"), ok, "quad with the double");
  if(ok) RF_CHECK_MSG(str_of(jb, "status") == "INVALID_PARAMETER" && str_of(jb, "message").find("Precision::QUAD") != std::string::npos,
                      "--precision quad --boundary-flips on: refused, and the message says why: " + str_of(jb, "message"));
  const Run ru = run({"disk", tmp("strip.off"), "--precision", "triple"});
  RF_CHECK_MSG(ru.exited && ru.code == 2, "--precision triple: a usage error, " + describe(ru));
}

void test_schemes()
{
  make_dir(tmp("schemes"));
  auto report_of = [&](const std::string& scheme, const std::vector<std::string>& extra, int code, bool& ok) {
    std::vector<std::string> args = {"disk", nefertiti, "--scheme", scheme, "--quiet", "-o", tmp("schemes/" + scheme + ".obj")};
    args.insert(args.end(), extra.begin(), extra.end());
    const Run r = run(args);
    RF_CHECK_MSG(r.exited && r.code == code, "--scheme " + scheme + ": exit " + std::to_string(code) + ", " + describe(r));
    return load_report(tmp("schemes/" + scheme + "_report.json"), ok, "--scheme " + scheme);
  };
  struct Case { const char* option; const char* name; bool reproduces_input; };
  for(const Case& c : {Case{"vertex-scaling", "vertex_scaling", true}, Case{"thurston", "thurston", false},
                       Case{"tangential", "tangential", false}, Case{"inversive", "inversive", true}}) {
    bool ok = false;
    const Json j = report_of(c.option, {}, 0, ok);
    if(!ok) continue;
    const std::string ctx = std::string("--scheme ") + c.option;
    RF_CHECK_MSG(str_of(j, "scheme") == c.name, ctx + ": scheme " + str_of(j, "scheme"));
    RF_CHECK_MSG(str_of(j, "status") == "OK" && num_of(j, "max_curvature_error") <= 1e-10, ctx + ": converged");
    RF_CHECK_MSG(is_true(j, "layout_injective"), ctx + ": injective layout");
    const double clamped = num_of(j, "clamped_edges");
    const double dev = num_of(j, "initial_length_deviation");
    if(c.reproduces_input) RF_CHECK_MSG(dev <= 1e-12, ctx + ": the scheme reproduces the input lengths at u = 0, " + num(dev));
    else RF_CHECK_MSG(dev > 1e-3 && dev < 1, ctx + ": one radius per vertex does not reproduce the input, deviation " + num(dev));
    if(std::string(c.option) == "thurston") RF_CHECK_MSG(clamped > 0, ctx + ": edges clamped into [0, pi/2]");
    else RF_CHECK_MSG(clamped == 0, ctx + ": no clamped edges");
    if(std::string(c.option) != "vertex-scaling") {
      RF_CHECK_MSG(is_false(j, "flips_enabled") && num_of(j, "flips") == 0, ctx + ": no flips for circle packings");
    }
  }
  // the Riemann map of a packing is the maximal packing: refused with its status
  {
    bool ok = false;
    const Json j = report_of("tangential", {"--boundary", "circle"}, 1, ok);
    if(ok) RF_CHECK_MSG(str_of(j, "status") == "INVALID_PARAMETER" && str_of(j, "message").find("hyperbolic") != std::string::npos,
                        "--scheme tangential --boundary circle: INVALID_PARAMETER naming hyperbolic geometry, " + str_of(j, "message"));
  }
  const Run u1 = run({"disk", nefertiti, "--scheme", "thurston", "--flips", "on"});
  RF_CHECK_MSG(u1.exited && u1.code == 2, "--scheme thurston --flips on: a usage error");
  const Run u3 = run({"disk", nefertiti, "--scheme", "thurston", "--dynamic-flips"});
  RF_CHECK_MSG(u3.exited && u3.code == 2, "--scheme thurston --dynamic-flips: a usage error");
  const Run u2 = run({"disk", nefertiti, "--scheme", "apollonian"});
  RF_CHECK_MSG(u2.exited && u2.code == 2 && u2.err.find("--scheme") != std::string::npos, "--scheme apollonian: a usage error");
}

// ------------------------------------------------------------------------------------------------
// the new program: batch, shards and --merge, interrupts, --repair's merge, binary OFF, CGAL's
// reader (.ts), the version

namespace {

/// a disk on a paraboloid: an n x n grid of squares over [0, 1]^2, each cut along a diagonal
/// (alternating), z = c ((x - 1/2)^2 + (y - 1/2)^2)
Mesh grid_disk(int n, double c)
{
  Mesh m;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      m.points.push_back(P3{{x, y, c * ((x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5))}});
    }
  auto at = [n](int i, int j) { return std::size_t(j * (n + 1) + i); };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      if((i + j) % 2 == 0) {
        m.faces.push_back(Tri{{at(i, j), at(i + 1, j), at(i + 1, j + 1)}});
        m.faces.push_back(Tri{{at(i, j), at(i + 1, j + 1), at(i, j + 1)}});
      } else {
        m.faces.push_back(Tri{{at(i, j), at(i + 1, j), at(i, j + 1)}});
        m.faces.push_back(Tri{{at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}});
      }
    }
  return m;
}

std::string obj_text(const Mesh& m)
{
  std::string s = "# a test mesh\n";
  for(const P3& p : m.points) s += "v " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
  for(const Tri& t : m.faces) s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  return s;
}

/// the lines of an OBJ file that are not comments (its body: what the header line aside must agree)
std::vector<std::string> obj_body(const std::string& path)
{
  std::vector<std::string> lines;
  std::istringstream in(read_bytes(path));
  std::string l;
  while(std::getline(in, l)) if(!l.empty() && l[0] != '#') lines.push_back(l);
  return lines;
}

/// the `vt` lines of an OBJ file, as written
std::vector<std::string> vt_lines(const std::string& path)
{
  std::vector<std::string> lines;
  for(const std::string& l : obj_body(path)) if(l.compare(0, 3, "vt ") == 0) lines.push_back(l);
  return lines;
}

/// the records of a CSV file (RFC 4180 quoting), each a list of fields
std::vector<std::vector<std::string> > read_csv(const std::string& path)
{
  const std::string t = read_bytes(path);
  std::vector<std::vector<std::string> > rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  for(std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    if(quoted) {
      if(c == '"' && i + 1 < t.size() && t[i + 1] == '"') { field += '"'; ++i; }
      else if(c == '"') quoted = false;
      else field += c;
    } else if(c == '"') { quoted = true; any = true; }
    else if(c == ',') { row.push_back(field); field.clear(); any = true; }
    else if(c == '\n') { row.push_back(field); rows.push_back(row); row.clear(); field.clear(); any = false; }
    else if(c != '\r') { field += c; any = true; }
  }
  if(any) { row.push_back(field); rows.push_back(row); }
  return rows;
}

/// the records of a CSV without the columns named `drop` (by the header)
std::vector<std::vector<std::string> > without_columns(const std::vector<std::vector<std::string> >& rows,
                                                       const std::set<std::string>& drop)
{
  std::vector<std::vector<std::string> > out;
  if(rows.empty()) return out;
  std::vector<char> keep(rows[0].size(), 1);
  for(std::size_t c = 0; c < rows[0].size(); ++c) keep[c] = !drop.count(rows[0][c]);
  for(const auto& r : rows) {
    std::vector<std::string> k;
    for(std::size_t c = 0; c < r.size(); ++c) if(c >= keep.size() || keep[c]) k.push_back(r[c]);
    out.push_back(k);
  }
  return out;
}

/// the column `name` of the header `header` (npos if absent)
std::size_t column(const std::vector<std::string>& header, const std::string& name)
{
  for(std::size_t c = 0; c < header.size(); ++c) if(header[c] == name) return c;
  return std::string::npos;
}

/// a CSV field against a report value: empty for null, the same number or string otherwise
bool field_matches(const std::string& field, const Json& value)
{
  if(value.is_null()) return field.empty();
  if(value.is_number()) return !field.empty() && std::strtod(field.c_str(), nullptr) == value.get<double>();
  if(value.is_string()) return field == value.get<std::string>();
  if(value.is_boolean()) return field == (value.get<bool>() ? "true" : "false");
  return false;
}

/// true if `name` is a program in PATH
bool in_path(const std::string& name)
{
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "";
  std::size_t b = 0;
  while(b <= p.size()) {
    const std::size_t e = p.find(':', b) == std::string::npos ? p.size() : p.find(':', b);
    const std::string dir = p.substr(b, e - b);
    if(!dir.empty() && access((dir + "/" + name).c_str(), X_OK) == 0) return true;
    b = e + 1;
  }
  return false;
}

/// the files of `dir` left by an interrupted write: the program's temporary names `.NAME.part-PID`
std::vector<std::string> partial_files(const std::string& dir)
{
  std::vector<std::string> bad;
  for(const std::string& n : list_directory(dir)) if(n.find(".part") != std::string::npos) bad.push_back(n);
  return bad;
}

/// the project's version, as project(... VERSION x.y.z ...) in the top-level CMakeLists.txt says
std::string project_version()
{
  const std::string text = read_bytes(std::string(RICCI_FLOW_SOURCE_DIR) + "/CMakeLists.txt");
  const std::size_t p = text.find("project(");
  if(p == std::string::npos) return "";
  const std::size_t close = text.find(')', p);
  const std::size_t v = text.find("VERSION", p);
  if(v == std::string::npos || v > close) return "";
  std::size_t b = v + 7;
  while(b < text.size() && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
  std::size_t e = b;
  while(e < text.size() && (std::isdigit(static_cast<unsigned char>(text[e])) || text[e] == '.')) ++e;
  return text.substr(b, e - b);
}

void test_version()
{
  const std::string version = project_version();
  RF_CHECK_MSG(!version.empty(), "no project(... VERSION ...) in CMakeLists.txt");
  for(const std::vector<std::string>& args : {std::vector<std::string>{"--version"}, std::vector<std::string>{"disk", nefertiti, "--version"}}) {
    const Run r = run(args);
    RF_CHECK_MSG(r.exited && r.code == 0, quoted_line(args) + ": " + describe(r));
    RF_CHECK_MSG(r.out == "ricci_flow " + version + " (CGAL Ricci_flow package)\n",
                 quoted_line(args) + ": prints the project version " + version + ": " + r.out);
  }
}

// ------------------------------------------------------------------------------------------------
// batch

/// the inputs of the batch tests: a folder of small disks (a subfolder, an OBJ, a file that is
/// not a mesh, a stem that recurs in another folder), a list file (a comment, blank lines, a
/// missing file, a truncated file, a non-manifold mesh, a mesh listed twice), another folder
struct Batch_inputs
{
  std::vector<std::string> args;    // the INPUT arguments
  std::vector<std::string> meshes;  // the list the batch must make, in order
  std::vector<std::string> names;   // their output names
  std::vector<std::string> status;  // their statuses
  std::map<std::string, Mesh> disks; // the meshes that map, by name
};

Batch_inputs batch_inputs()
{
  Batch_inputs in;
  const std::string root = tmp("batch_in");
  for(const char* d : {"", "/a", "/a/sub", "/b", "/c"}) make_dir(root + d);
  auto add = [&](const std::string& file, const std::string& name, const std::string& status, const Mesh* m) {
    in.meshes.push_back(root + file);
    in.names.push_back(name);
    in.status.push_back(status);
    if(m) in.disks[name] = *m;
  };
  const Mesh fan1 = hexagon_fan(0.3), fan2 = hexagon_fan(0.7), deep = grid_disk(3, 0.2), twin1 = grid_disk(4, 0.5),
             square = grid_disk(2, 0.1), twin2 = hexagon_fan(0.5);
  write_bytes(root + "/a/fan1.off", off_text(fan1));
  write_bytes(root + "/a/fan2.obj", obj_text(fan2));
  write_bytes(root + "/a/notes.txt", "not a mesh\n");
  write_bytes(root + "/a/sub/deep.off", off_text(deep));
  write_bytes(root + "/a/twin.off", off_text(twin1));
  write_bytes(root + "/c/square.off", off_text(square));
  write_bytes(root + "/c/broken.off", "OFF\n7 6 0\n0 0 0\n1 0 0\n");
  {
    Mesh fin = hexagon_fan(0.5);
    fin.points.push_back(P3{{0.5, 0, 1}});
    fin.faces.push_back(Tri{{0, 1, 7}});
    write_bytes(root + "/c/fin.off", off_text(fin));
  }
  write_bytes(root + "/b/twin.off", off_text(twin2));
  write_bytes(root + "/list.txt", "# the list\n  " + root + "/c/square.off  \n\n" + root + "/c/missing.off # absent\n" + root +
                                  "/c/broken.off\n" + root + "/c/fin.off\n" + root + "/a/fan1.off\n");
  in.args = {root + "/a", "@" + root + "/list.txt", root + "/b"};
  add("/a/fan1.off", "fan1", "OK", &fan1);
  add("/a/fan2.obj", "fan2", "OK", &fan2);
  add("/a/sub/deep.off", "deep", "OK", &deep);
  add("/a/twin.off", "twin-1", "OK", &twin1);
  add("/c/square.off", "square", "OK", &square);
  add("/c/missing.off", "missing", "FILE_NOT_READABLE", nullptr);
  add("/c/broken.off", "broken", "FILE_PARSE_ERROR", nullptr);
  add("/c/fin.off", "fin", "NOT_MANIFOLD_EDGE", nullptr);
  add("/b/twin.off", "twin-2", "OK", &twin2);
  return in;
}

/// `batch disk INPUTS -o OUTDIR --flips off EXTRA...`
std::vector<std::string> batch_disk_args(const Batch_inputs& in, const std::string& outdir, const std::vector<std::string>& extra)
{
  std::vector<std::string> args = {"batch", "disk"};
  args.insert(args.end(), in.args.begin(), in.args.end());
  args.insert(args.end(), {"-o", outdir, "--flips", "off", "--quiet"});
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

/// checks the folder of a batch disk run of `in` (shard K of N): batch.json, batch.csv (the
/// header, one line per mesh of the shard in order, each line's status and figures its report's),
/// the reports and the OBJ files beside them
void check_batch_folder(const Batch_inputs& in, const std::string& outdir, std::size_t k, std::size_t n, const std::string& context)
{
  bool ok = false;
  const Json meta = load_report(outdir + "/batch.json", ok, context + ": batch.json", "batch");
  if(ok) {
    RF_CHECK_MSG(str_of(meta, "command") == "disk", context + ": batch.json command");
    RF_CHECK_MSG(member(meta, "shard") == Json::array({k, n}), context + ": batch.json shard " + member(meta, "shard").dump());
    RF_CHECK_MSG(member(meta, "meshes") == Json(in.meshes), context + ": batch.json meshes " + member(meta, "meshes").dump().substr(0, 300));
    RF_CHECK_MSG(member(meta, "names") == Json(in.names), context + ": batch.json names " + member(meta, "names").dump());
    RF_CHECK_MSG(member(meta, "options") == Json::array({"--flips off"}), context + ": the command's options " + member(meta, "options").dump());
  }
  std::vector<std::size_t> mine;
  for(std::size_t i = k - 1; i < in.meshes.size(); i += n) mine.push_back(i);
  if(ok) RF_CHECK_MSG(num_of(meta, "handled") == double(mine.size()), context + ": batch.json handled");
  const auto rows = read_csv(outdir + "/batch.csv");
  RF_CHECK_MSG(!rows.empty() && rows.size() == mine.size() + 1, context + ": batch.csv has " + std::to_string(rows.size()) + " records");
  if(rows.empty()) return;
  std::string header;
  for(const std::string& h : rows[0]) header += (header.empty() ? "" : ",") + h;
  const std::string common = "mesh,status,seconds_total,iterations,max_curvature_error,flips,vertices,faces,genus,boundaries,";
  RF_CHECK_MSG(header.compare(0, common.size(), common) == 0 && header == common + "peak_rss_mb,report,message",
               context + ": the header " + header);
  const std::vector<std::string>& h = rows[0];
  for(std::size_t r = 1; r < rows.size() && r <= mine.size(); ++r) {
    const std::size_t i = mine[r - 1];
    const std::vector<std::string>& line = rows[r];
    const std::string what = context + ": " + in.names[i];
    RF_CHECK_MSG(line.size() == h.size(), what + ": fields " + std::to_string(line.size()));
    if(line.size() != h.size()) continue;
    RF_CHECK_MSG(line[column(h, "mesh")] == in.meshes[i], what + ": mesh " + line[0]);
    RF_CHECK_MSG(line[column(h, "report")] == in.names[i] + ".json", what + ": report " + line[column(h, "report")]);
    const std::string report = outdir + "/" + in.names[i] + ".json";
    const Json j = load_report(report, ok, what);
    if(!ok) continue;
    RF_CHECK_MSG(line[column(h, "status")] == str_of(j, "status"), what + ": the line's status " + line[1] + ", the report's " + str_of(j, "status"));
    RF_CHECK_MSG(str_of(j, "status") == in.status[i], what + ": status " + str_of(j, "status") + ", expected " + in.status[i]);
    RF_CHECK_MSG(str_of(j, "input") == in.meshes[i], what + ": the report's input");
    for(const char* key : {"iterations", "max_curvature_error", "flips", "vertices", "faces", "genus", "boundaries", "message"})
      RF_CHECK_MSG(field_matches(line[column(h, key)], member(j, key)), what + ": column " + key + " '" + line[column(h, key)] +
                                                                        "' is not the report's " + member(j, key).dump());
    RF_CHECK_MSG(std::strtod(line[column(h, "peak_rss_mb")].c_str(), nullptr) > 0, what + ": peak_rss_mb");
    const std::string obj = outdir + "/" + in.names[i] + ".obj";
    RF_CHECK_MSG(exists(obj) == (in.status[i] == "OK"), what + ": an OBJ beside the report exactly when OK");
    const auto d = in.disks.find(in.names[i]);
    if(d != in.disks.end() && exists(obj)) {
      check_obj_against(read_obj(obj), d->second, true, what);
      RF_CHECK_MSG(str_of(j, "output") == obj, what + ": the report's output " + str_of(j, "output"));
    }
  }
}

void test_batch()
{
  const Batch_inputs in = batch_inputs();
  const std::string out = tmp("batch/all");
  const Run r = run(batch_disk_args(in, out, {}));
  RF_CHECK_MSG(r.exited && r.code == 0, "batch disk: every mesh handled, exit 0: " + describe(r));
  // --quiet: nothing on stdout, no progress lines; the failing meshes' errors on stderr
  RF_CHECK_MSG(r.out.empty() && r.err.find("[1/") == std::string::npos && r.err.find("batch disk:") == std::string::npos,
               "batch --quiet prints no progress: " + r.out.substr(0, 200) + r.err.substr(0, 200));
  for(const char* status : {"FILE_NOT_READABLE", "FILE_PARSE_ERROR", "NOT_MANIFOLD_EDGE"})
    RF_CHECK_MSG(r.err.find(std::string("ricci_flow: ") + status + ": ") != std::string::npos, std::string("batch --quiet: the error ") + status + " on stderr");
  check_batch_folder(in, out, 1, 1, "batch disk");
  // without --quiet: a line per mesh on stderr, and the 'wrote' line
  const Run v = run({"batch", "disk", in.meshes[0], in.meshes[5], "-o", tmp("batch/verbose"), "--flips", "off"});
  RF_CHECK_MSG(v.exited && v.code == 0, "batch disk (2 meshes): " + describe(v));
  RF_CHECK_MSG(v.err.find("[1/2] " + in.meshes[0] + ": OK") != std::string::npos &&
               v.err.find("[2/2] " + in.meshes[5] + ": FILE_NOT_READABLE") != std::string::npos &&
               v.out.find("wrote " + tmp("batch/verbose") + "/batch.csv") != std::string::npos,
               "batch without --quiet: one line per mesh with its status: " + v.err.substr(0, 400));
  // an OUTDIR that cannot be made: exit 1 and a message, nothing run
  write_bytes(tmp("batch/plain_file"), "x");
  const Run w = run({"batch", "disk", in.meshes[0], "-o", tmp("batch/plain_file/out")});
  RF_CHECK_MSG(w.exited && w.code == 1 && w.err.find("FILE_NOT_WRITABLE") != std::string::npos, "batch into an OUTDIR under a file: " + describe(w));
  // a list file that cannot be read
  const Run l = run({"batch", "disk", "@" + tmp("batch/no_such_list.txt"), "-o", tmp("batch/nolist")});
  RF_CHECK_MSG(l.exited && l.code == 1 && l.err.find("no_such_list.txt") != std::string::npos, "batch @missing-list: " + describe(l));
}

/// the records of two batch.csv, compared without the timing columns
void check_same_csv(const std::string& a, const std::string& b, const std::string& context)
{
  const std::set<std::string> timing = {"seconds_total", "peak_rss_mb"};
  const auto ra = without_columns(read_csv(a), timing), rb = without_columns(read_csv(b), timing);
  RF_CHECK_MSG(!ra.empty() && ra == rb, context + ": batch.csv differs from the unsharded run's (timings aside)");
  RF_CHECK_MSG(read_csv(a).size() == read_csv(b).size() && !ra.empty() && ra[0].size() + 2 == read_csv(a)[0].size(),
               context + ": both have the two timing columns");
}

/// merges `dirs` into `out`; checks the result against the unsharded run `all`
void check_merge(const Batch_inputs& in, const std::vector<std::string>& dirs, const std::string& out, const std::string& all,
                 const std::string& context)
{
  std::vector<std::string> args = {"batch", "--merge"};
  args.insert(args.end(), dirs.begin(), dirs.end());
  args.insert(args.end(), {"-o", out});
  const Run m = run(args);
  RF_CHECK_MSG(m.exited && m.code == 0, context + ": batch --merge: " + describe(m));
  check_same_csv(out + "/batch.csv", all + "/batch.csv", context);
  bool ok = false;
  const Json meta = load_report(out + "/batch.json", ok, context + ": merged batch.json", "batch");
  if(ok) {
    RF_CHECK_MSG(member(meta, "shard") == Json::array({1, 1}) && num_of(meta, "handled") == double(in.meshes.size()) &&
                 member(meta, "merged_from") == Json(dirs) && member(meta, "meshes") == Json(in.meshes),
                 context + ": merged batch.json: " + meta.dump().substr(0, 300));
  }
  // every report and output in the merged folder, the same as the shard's
  for(std::size_t i = 0; i < in.names.size(); ++i) {
    const std::string report = out + "/" + in.names[i] + ".json";
    RF_CHECK_MSG(exists(report), context + ": the merged folder holds " + in.names[i] + ".json");
    RF_CHECK_MSG(exists(out + "/" + in.names[i] + ".obj") == (in.status[i] == "OK"), context + ": the merged folder's " + in.names[i] + ".obj");
    if(in.status[i] == "OK")
      RF_CHECK_MSG(read_bytes(out + "/" + in.names[i] + ".obj") == read_bytes(all + "/" + in.names[i] + ".obj"),
                   context + ": " + in.names[i] + ".obj differs from the unsharded run's");
  }
}

void test_batch_shards()
{
  const Batch_inputs in = batch_inputs();
  const std::string all = tmp("shards/all"), s1 = tmp("shards/s1"), s2 = tmp("shards/s2");
  Run r = run(batch_disk_args(in, all, {}));
  RF_CHECK_MSG(r.exited && r.code == 0, "batch (unsharded): " + describe(r));
  r = run(batch_disk_args(in, s1, {"--shard", "1/2"}));
  RF_CHECK_MSG(r.exited && r.code == 0, "batch --shard 1/2: " + describe(r));
  check_batch_folder(in, s1, 1, 2, "batch --shard 1/2");
  r = run(batch_disk_args(in, s2, {"--shard", "2/2"}));
  RF_CHECK_MSG(r.exited && r.code == 0, "batch --shard 2/2: " + describe(r));
  check_batch_folder(in, s2, 2, 2, "batch --shard 2/2");
  RF_CHECK_MSG(!exists(s1 + "/" + in.names[1] + ".json") && !exists(s2 + "/" + in.names[0] + ".json"), "a shard ran another shard's mesh");
  // merged in reverse order: the unsharded run's batch.csv
  check_merge(in, {s2, s1}, tmp("shards/merged"), all, "--merge s2 s1");

  // merge refuses a missing shard, a shard given twice, and shards of different runs
  {
    const Run m = run({"batch", "--merge", s1, "-o", tmp("shards/bad1")});
    RF_CHECK_MSG(m.exited && m.code == 1 && m.err.find("shard 2/2 is missing") != std::string::npos, "--merge without shard 2: " + describe(m));
    const Run t = run({"batch", "--merge", s1, s1, "-o", tmp("shards/bad2")});
    RF_CHECK_MSG(t.exited && t.code == 1 && t.err.find("given twice") != std::string::npos, "--merge s1 s1: " + describe(t));
    // another run: other options, and another mesh list
    const std::string o2 = tmp("shards/other_options_s2"), l2 = tmp("shards/other_list_s2");
    r = run(batch_disk_args(in, o2, {"--shard", "2/2", "--tolerance", "1e-11"}));
    RF_CHECK_MSG(r.exited && r.code == 0, "batch --shard 2/2 --tolerance 1e-11: " + describe(r));
    Batch_inputs fewer = in;
    fewer.args.pop_back();
    r = run(batch_disk_args(fewer, l2, {"--shard", "2/2"}));
    RF_CHECK_MSG(r.exited && r.code == 0, "batch --shard 2/2 of fewer meshes: " + describe(r));
    for(const std::string& other : {o2, l2}) {
      const Run x = run({"batch", "--merge", s1, other, "-o", tmp("shards/mixed")});
      RF_CHECK_MSG(x.exited && x.code == 1 && x.err.find("not a shard of the same run") != std::string::npos,
                   "--merge of shards of two runs (" + other + "): " + describe(x));
    }
    RF_CHECK_MSG(!exists(tmp("shards/mixed/batch.csv")) && !exists(tmp("shards/bad1/batch.csv")), "a refused merge wrote batch.csv");
    const Run n = run({"batch", "--merge", tmp("shards/no_such_folder"), "-o", tmp("shards/bad3")});
    RF_CHECK_MSG(n.exited && n.code == 1 && n.err.find("batch.json") != std::string::npos, "--merge of a folder that is no batch run: " + describe(n));
  }

  // the Slurm array variables: task 2 of 2 (IDs from 1) without --shard is shard 2/2
  {
    Run_options o;
    o.env = {"SLURM_ARRAY_TASK_ID=2", "SLURM_ARRAY_TASK_COUNT=2", "SLURM_ARRAY_TASK_MIN=1"};
    const std::string dir = tmp("shards/slurm2");
    r = run_with(tmp_root, batch_disk_args(in, dir, {}), o);
    RF_CHECK_MSG(r.exited && r.code == 0, "batch under SLURM_ARRAY_TASK_ID=2 of 2: " + describe(r));
    check_batch_folder(in, dir, 2, 2, "SLURM_ARRAY_TASK_ID=2/COUNT=2/MIN=1");
    check_same_csv(dir + "/batch.csv", s2 + "/batch.csv", "SLURM_ARRAY_TASK_ID=2 vs --shard 2/2");
    // --shard wins over the variables
    const std::string d1 = tmp("shards/slurm_shard1");
    r = run_with(tmp_root, batch_disk_args(in, d1, {"--shard", "1/2"}), o);
    bool ok = false;
    const Json j = load_report(d1 + "/batch.json", ok, "--shard 1/2 under SLURM_ARRAY_TASK_ID=2", "batch");
    if(ok) RF_CHECK_MSG(member(j, "shard") == Json::array({1, 2}), "--shard 1/2 under SLURM_ARRAY_TASK_ID=2: shard " + member(j, "shard").dump());
    // a task ID outside the array is a usage error
    o.env = {"SLURM_ARRAY_TASK_ID=5", "SLURM_ARRAY_TASK_COUNT=2", "SLURM_ARRAY_TASK_MIN=1"};
    r = run_with(tmp_root, batch_disk_args(in, tmp("shards/slurm5"), {}), o);
    check_usage_error(r, " batch under SLURM_ARRAY_TASK_ID=5 of 2", "SLURM_ARRAY_TASK_ID=5", "batch disk");
  }

  // GNU parallel: the two shards as two jobs, then the merge
  if(!in_path("parallel")) {
    ricci_flow_test::skip("batch through GNU parallel (parallel is not installed)");
    return;
  }
  const std::string pdir = tmp("shards/parallel");
  make_dir(pdir);
  std::vector<std::string> args = {"parallel", "--will-cite", RICCI_FLOW_PROGRAM, "batch", "disk"};
  args.insert(args.end(), in.args.begin(), in.args.end());
  args.insert(args.end(), {"-o", pdir + "/s{}", "--shard", "{}/2", "--flips", "off", "--quiet", ":::", "1", "2"});
  report_checks::Run_report_recorder rec1(tmp_root, batch_disk_args(in, pdir + "/s1", {"--shard", "1/2"}));
  report_checks::Run_report_recorder rec2(tmp_root, batch_disk_args(in, pdir + "/s2", {"--shard", "2/2"}));
  Run_options po;
  po.limit = 300;
  const Run p = run_program(args, tmp_root, tmp("stdout.txt"), tmp("stderr.txt"), po);
  rec1.after();
  rec2.after();
  RF_CHECK_MSG(p.exited && p.code == 0, "parallel ricci_flow batch disk ... --shard {}/2 ::: 1 2: " + describe(p));
  check_batch_folder(in, pdir + "/s1", 1, 2, "parallel shard 1");
  check_batch_folder(in, pdir + "/s2", 2, 2, "parallel shard 2");
  check_merge(in, {pdir + "/s2", pdir + "/s1"}, pdir + "/merged", all, "parallel, --merge s2 s1");
}

/// `batch cap` and `batch deform` on the bundled convex cap, and --timeout
void test_batch_commands()
{
  const std::string cap_in = data_dir + "/paraboloid_cap.off";
  Mesh pc;
  RF_CHECK_MSG(read_off(cap_in, pc), "cannot read " + cap_in);
  bool ok = false;
  {
    const std::string out = tmp("batch_cap");
    const Run r = run({"batch", "cap", cap_in, "-o", out, "--quiet"});
    RF_CHECK_MSG(r.exited && r.code == 0, "batch cap: " + describe(r));
    const auto rows = read_csv(out + "/batch.csv");
    RF_CHECK_MSG(rows.size() == 2 && !rows[0].empty() &&
                 rows[0].back() == "message" && column(rows[0], "max_defect") == 10 && column(rows[0], "peak_rss_mb") == 11,
                 "batch cap: the header adds max_defect after the common columns");
    const Json j = load_report(out + "/paraboloid_cap.json", ok, "batch cap", "cap");
    if(ok && rows.size() == 2 && rows[1].size() == rows[0].size()) {
      RF_CHECK_MSG(str_of(j, "status") == "OK" && rows[1][1] == "OK", "batch cap: OK");
      RF_CHECK_MSG(field_matches(rows[1][column(rows[0], "max_defect")], member(j, "max_defect")) && num_of(j, "max_defect") <= 1e-10,
                   "batch cap: max_defect column");
      RF_CHECK_MSG(str_of(j, "output") == out + "/paraboloid_cap.obj", "batch cap: the OBJ is OUTDIR/<name>.obj: " + str_of(j, "output"));
    }
    // the cap: the input's vertices and faces, the boundary on z = 0, every edge length kept
    std::ifstream f((out + "/paraboloid_cap.obj").c_str());
    std::vector<P3> v;
    std::vector<Tri> faces;
    std::string line;
    while(std::getline(f, line)) {
      std::istringstream ls(line);
      std::string key;
      ls >> key;
      if(key == "v") { P3 p; ls >> p[0] >> p[1] >> p[2]; v.push_back(p); }
      else if(key == "f") { // `f a b c` or, with texture coordinates, `f a/t b/t c/t`
        std::string a, b, c;
        ls >> a >> b >> c;
        faces.push_back(Tri{{std::size_t(std::strtol(a.c_str(), nullptr, 10) - 1), std::size_t(std::strtol(b.c_str(), nullptr, 10) - 1),
                             std::size_t(std::strtol(c.c_str(), nullptr, 10) - 1)}});
      }
    }
    RF_CHECK_MSG(v.size() == pc.points.size() && faces == pc.faces, "batch cap: the OBJ has the input's vertices and faces");
    if(v.size() == pc.points.size() && faces == pc.faces) {
      double worst = 0, bz = 0;
      for(const auto& e : edge_faces(pc.faces)) {
        const double l0 = dist3(pc.points[e.first.first], pc.points[e.first.second]);
        worst = (std::max)(worst, std::abs(dist3(v[e.first.first], v[e.first.second]) - l0) / l0);
      }
      const std::vector<char> b = boundary_vertices(pc);
      for(std::size_t i = 0; i < v.size(); ++i) if(b[i]) bz = (std::max)(bz, std::abs(v[i][2]));
      RF_CHECK_MSG(worst <= 1e-9 && bz <= 1e-12, "batch cap: a cap of the input metric, length error " + num(worst) + ", boundary z " + num(bz));
    }
  }
  {
    const std::string out = tmp("batch_deform");
    const Run r = run({"batch", "deform", cap_in, "-o", out, "--frames", "3", "--quiet"});
    RF_CHECK_MSG(r.exited && r.code == 0, "batch deform: " + describe(r));
    const auto rows = read_csv(out + "/batch.csv");
    RF_CHECK_MSG(rows.size() == 2 && column(rows[0], "frames_written") == 10 && column(rows[0], "max_defect") == 11,
                 "batch deform: the header adds frames_written and max_defect");
    const Json j = load_report(out + "/paraboloid_cap.json", ok, "batch deform", "deform");
    if(ok) {
      RF_CHECK_MSG(str_of(j, "status") == "OK" && num_of(j, "frames_written") == 3 && str_of(j, "directory") == out + "/paraboloid_cap",
                   "batch deform: OK, 3 frames in OUTDIR/<name>/: " + str_of(j, "directory"));
      if(rows.size() == 2 && rows[1].size() == rows[0].size())
        RF_CHECK_MSG(rows[1][1] == "OK" && rows[1][column(rows[0], "frames_written")] == "3", "batch deform: the line");
    }
    for(const char* f : {"frame_0000.obj", "frame_0001.obj", "frame_0002.obj"})
      // a v and a vt line per vertex (frame 0's layout), an f line per face
      RF_CHECK_MSG(obj_body(out + "/paraboloid_cap/" + f).size() == 2 * pc.points.size() + pc.faces.size(), std::string("batch deform: ") + f);
    RF_CHECK_MSG(!exists(out + "/paraboloid_cap/frame_0003.obj") && !exists(out + "/paraboloid_cap/REPORT.json"),
                 "batch deform: 3 frames, the report beside the folder");
  }
  // --timeout: a run that passes it is killed, its line says TIME_LIMIT_REACHED with a report
  // written for it, and the batch goes on with the next mesh (the gradient flow on mushroom needs
  // about 40 s; the fan converges at once)
  {
    const std::string out = tmp("batch_timeout");
    const Mesh fan = hexagon_fan(0.4);
    write_bytes(tmp("timeout_fan.off"), off_text(fan));
    const Run r = run({"batch", "disk", data_dir + "/mushroom.off", tmp("timeout_fan.off"), "-o", out, "--timeout", "1", "--solver",
                       "gradient", "--max-iterations", "100000000", "--flips", "off", "--quiet"});
    RF_CHECK_MSG(r.exited && r.code == 0, "batch --timeout 1: every mesh handled, exit 0: " + describe(r));
    RF_CHECK_MSG(r.seconds < 30, "batch --timeout 1: ran " + num(r.seconds) + " s");
    const auto rows = read_csv(out + "/batch.csv");
    RF_CHECK_MSG(rows.size() == 3, "batch --timeout 1: two lines");
    const Json j = load_report(out + "/mushroom.json", ok, "batch --timeout: the killed run's report");
    if(ok) {
      RF_CHECK_MSG(str_of(j, "status") == "TIME_LIMIT_REACHED" && str_of(j, "message").find("--timeout") != std::string::npos &&
                   str_of(j, "input") == data_dir + "/mushroom.off" && str_of(j, "solver") == "gradient",
                   "batch --timeout: TIME_LIMIT_REACHED naming --timeout: " + str_of(j, "message"));
    }
    if(rows.size() == 3 && rows[1].size() == rows[0].size() && rows[2].size() == rows[0].size()) {
      const double seconds = std::strtod(rows[1][column(rows[0], "seconds_total")].c_str(), nullptr);
      RF_CHECK_MSG(rows[1][1] == "TIME_LIMIT_REACHED" && seconds >= 1 && seconds < 10,
                   "batch --timeout: the line of mushroom: " + rows[1][1] + ", " + num(seconds) + " s");
      std::printf("batch --timeout 1: mushroom killed after %.2f s, then the fan: %s\n", seconds, rows[2][1].c_str());
      RF_CHECK_MSG(rows[2][1] == "OK", "batch --timeout: the next mesh ran: " + rows[2][1]);
    }
    RF_CHECK_MSG(!exists(out + "/mushroom.obj") && exists(out + "/timeout_fan.obj"), "batch --timeout: no OBJ for the killed run, the next one's");
    RF_CHECK_MSG(partial_files(out).empty(), "batch --timeout: partial files left: " + (partial_files(out).empty() ? "" : partial_files(out)[0]));
    if(exists(out + "/timeout_fan.obj")) check_obj_against(read_obj(out + "/timeout_fan.obj"), fan, true, "batch --timeout: the fan");
  }
}

// ------------------------------------------------------------------------------------------------
// SIGINT, SIGTERM

/// a run sent `sig` once `when` is on its stderr (and `after` seconds have passed): exit 1,
/// INTERRUPTED naming the signal in the report, which validates; promptly after the signal
Json check_interrupted(const std::vector<std::string>& args, int sig, const std::string& when, double after, const std::string& report,
                       const std::string& command, const std::string& context)
{
  Run_options o;
  o.limit = 120;
  o.signal = sig;
  o.signal_after = after;
  o.signal_when = when;
  const Run r = run_with(tmp_root, args, o);
  RF_CHECK_MSG(r.signal_sent_after >= 0, context + ": the signal was not sent (the run ended first?): " + describe(r));
  RF_CHECK_MSG(r.exited && r.code == 1, context + ": exit 1: " + describe(r));
  RF_CHECK_MSG(r.err.find("INTERRUPTED") != std::string::npos, context + ": stderr names INTERRUPTED: " + r.err.substr(r.err.size() > 300 ? r.err.size() - 300 : 0));
  if(r.signal_sent_after >= 0) {
    RF_CHECK_LE(r.seconds - r.signal_sent_after, 10.0);
    std::printf("%s: the signal after %.2f s, the program ended %.2f s later\n", context.c_str(), r.signal_sent_after,
                r.seconds - r.signal_sent_after);
  }
  bool ok = false;
  const Json j = load_report(report, ok, context, command);
  if(!ok) return j;
  const std::string name = sig == SIGTERM ? "SIGTERM" : "SIGINT";
  RF_CHECK_MSG(str_of(j, "status") == "INTERRUPTED" && str_of(j, "message").find(name) != std::string::npos,
               context + ": the report says INTERRUPTED (" + name + "): " + str_of(j, "status") + ": " + str_of(j, "message"));
  return j;
}

void test_interrupts()
{
  const std::string mushroom = data_dir + "/mushroom.off";
  // disk: the gradient flow on mushroom runs for minutes; the progress line is due after 1 s
  for(const int sig : {SIGINT, SIGTERM}) {
    const std::string name = sig == SIGINT ? "disk_sigint" : "disk_sigterm";
    const std::string dir = tmp("signals/" + name);
    const Json j = check_interrupted({"disk", mushroom, "--solver", "gradient", "--max-iterations", "10000000", "--tolerance", "1e-300",
                                      "-o", dir + "/map.obj"},
                                     sig, "iteration", 0.5, dir + "/map_report.json", "disk", "disk " + name);
    RF_CHECK_MSG(list_directory(dir) == std::vector<std::string>{"map_report.json"},
                 "disk " + name + ": the report alone in the output folder (no OBJ, no partial file)");
    if(j.is_object()) RF_CHECK_MSG(num_of(j, "iterations") > 0 && is_null(j, "output"), "disk " + name + ": the flow ran, no output");
  }
  // deform: 100 frames of mushroom take about 10 s; interrupted after the second frame, the frames
  // written so far are whole
  {
    const std::string dir = tmp("signals/deform");
    const Json j = check_interrupted({"deform", mushroom, "--frames", "100", "-o", dir}, SIGINT, "frame 2/100", 0.5, dir + "/REPORT.json",
                                     "deform", "deform SIGINT");
    const std::size_t written = std::size_t(num_of(j, "frames_written"));
    RF_CHECK_MSG(j.is_object() && written >= 2 && written < 100, "deform SIGINT: frames_written " + std::to_string(written));
    RF_CHECK_MSG(partial_files(dir).empty(), "deform SIGINT: a partial file is left");
    std::size_t frames = 0;
    for(const std::string& n : list_directory(dir)) frames += n.compare(0, 6, "frame_") == 0;
    RF_CHECK_MSG(frames == written, "deform SIGINT: " + std::to_string(frames) + " frame files, the report says " + std::to_string(written));
    for(std::size_t i = 0; i < written; ++i) {
      char f[64];
      std::snprintf(f, sizeof f, "/frame_%04zu.obj", i);
      // mushroom: 2337 vertices (a v and a vt line each), 4608 faces
      RF_CHECK_MSG(obj_body(dir + f).size() == 2 * 2337 + 4608, std::string("deform SIGINT: ") + f + " is whole");
    }
  }
  // batch: the signal stops the mesh that runs (its line says INTERRUPTED) and the batch
  {
    const std::string out = tmp("signals/batch");
    write_bytes(tmp("signals/fan.off"), off_text(hexagon_fan(0.4)));
    const std::vector<std::string> args = {"batch", "disk", tmp("signals/missing.off"), mushroom, tmp("signals/fan.off"), "-o", out,
                                           "--solver", "gradient", "--max-iterations", "10000000", "--tolerance", "1e-300"};
    Run_options o;
    o.signal = SIGINT;
    o.signal_after = 1.0;
    o.signal_when = "[1/3]";
    const Run r = run_with(tmp_root, args, o);
    RF_CHECK_MSG(r.signal_sent_after >= 0 && r.exited && r.code == 1, "batch SIGINT: exit 1: " + describe(r));
    RF_CHECK_MSG(r.err.find("1 of 3 meshes handled") != std::string::npos, "batch SIGINT: the message counts the meshes handled: " + r.err.substr(0, 400));
    const auto rows = read_csv(out + "/batch.csv");
    RF_CHECK_MSG(rows.size() == 3, "batch SIGINT: batch.csv holds the meshes handled so far and the interrupted one");
    if(rows.size() == 3 && rows[1].size() > 2 && rows[2].size() > 2)
      RF_CHECK_MSG(rows[1][1] == "FILE_NOT_READABLE" && rows[2][0] == mushroom && rows[2][1] == "INTERRUPTED",
                   "batch SIGINT: the lines " + rows[1][1] + ", " + rows[2][1]);
    bool ok = false;
    const Json j = load_report(out + "/mushroom.json", ok, "batch SIGINT: the interrupted mesh");
    if(ok) RF_CHECK_MSG(str_of(j, "status") == "INTERRUPTED", "batch SIGINT: the report of mushroom: " + str_of(j, "status"));
    const Json meta = load_report(out + "/batch.json", ok, "batch SIGINT: batch.json", "batch");
    if(ok) RF_CHECK_MSG(num_of(meta, "handled") == 1, "batch SIGINT: handled 1");
    RF_CHECK_MSG(!exists(out + "/mushroom.obj") && !exists(out + "/fan.json") && partial_files(out).empty(),
                 "batch SIGINT: no OBJ of the interrupted run, the next mesh not run, no partial file");
  }
}

/// (corpus) cap --flow on camelhead (the cap step takes about 10 s), interrupted in the cap
void test_interrupts_corpus()
{
  const std::string camel = ricci_flow_test::corpus_path("disk/igl_camelhead.off");
  RF_CHECK_MSG(exists(camel), "the corpus disk " + camel + " is missing");
  const std::string dir = tmp("signals/cap_flow");
  const Json j = check_interrupted({"cap", camel, "--flow", "-o", dir + "/cap.obj"}, SIGINT, "cap step", 0.5, dir + "/cap_report.json",
                                   "cap", "cap --flow SIGINT");
  RF_CHECK_MSG(list_directory(dir) == std::vector<std::string>{"cap_report.json"}, "cap --flow SIGINT: the report alone (no OBJ, no partial file)");
  if(j.is_object())
    RF_CHECK_MSG(str_of(j, "flow_status") == "OK" && num_of(j, "iterations") > 0 && is_null(j, "output"),
                 "cap --flow SIGINT: the flow ended, the cap iteration was interrupted: " + str_of(j, "flow_status"));
}

// ------------------------------------------------------------------------------------------------
// --repair: nefertiti split at a seam

/// a path of interior edges from boundary vertex `a` to boundary vertex `b` through interior
/// vertices (breadth first: a shortest one)
std::vector<std::size_t> interior_path(const Mesh& m, std::size_t a, std::size_t b)
{
  const auto ef = edge_faces(m.faces);
  const std::vector<char> boundary = boundary_vertices(m);
  std::vector<std::vector<std::size_t> > adj(m.points.size());
  for(const auto& e : ef)
    if(e.second == 2) { adj[e.first.first].push_back(e.first.second); adj[e.first.second].push_back(e.first.first); }
  std::vector<std::size_t> from(m.points.size(), std::size_t(-1));
  std::vector<std::size_t> queue = {a};
  from[a] = a;
  for(std::size_t q = 0; q < queue.size() && from[b] == std::size_t(-1); ++q)
    for(std::size_t w : adj[queue[q]])
      if(from[w] == std::size_t(-1) && (w == b || !boundary[w]) && !(queue[q] == a && w == b)) { from[w] = queue[q]; queue.push_back(w); }
  std::vector<std::size_t> path;
  if(from[b] == std::size_t(-1)) return path;
  for(std::size_t v = b; v != a; v = from[v]) path.push_back(v);
  path.push_back(a);
  std::reverse(path.begin(), path.end());
  return path;
}

void test_repair_merge(const Mesh& nef)
{
  const std::string dir = tmp("repair_merge");
  make_dir(dir);
  // the cut: from a boundary vertex to the one half way round the boundary
  const std::vector<std::size_t> loop = boundary_loop(nef);
  const std::vector<std::size_t> path = interior_path(nef, loop[0], loop[loop.size() / 2]);
  RF_CHECK_MSG(path.size() >= 4, "no interior path across nefertiti");
  if(path.size() < 4) return;
  std::set<std::pair<std::size_t, std::size_t> > cut;
  for(std::size_t i = 0; i + 1 < path.size(); ++i) cut.insert(std::make_pair((std::min)(path[i], path[i + 1]), (std::max)(path[i], path[i + 1])));
  // the faces on one side: flood fill from a face at the first cut edge, never across the cut
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t> > faces_at;
  for(std::size_t f = 0; f < nef.faces.size(); ++f)
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = nef.faces[f][std::size_t(k)], b = nef.faces[f][std::size_t((k + 1) % 3)];
      faces_at[std::make_pair((std::min)(a, b), (std::max)(a, b))].push_back(f);
    }
  const std::pair<std::size_t, std::size_t> first = *cut.begin();
  std::vector<char> side(nef.faces.size(), 0);
  std::vector<std::size_t> queue = {faces_at[first][0]};
  side[queue[0]] = 1;
  for(std::size_t q = 0; q < queue.size(); ++q)
    for(int k = 0; k < 3; ++k) {
      const Tri& t = nef.faces[queue[q]];
      const auto e = std::make_pair((std::min)(t[std::size_t(k)], t[std::size_t((k + 1) % 3)]), (std::max)(t[std::size_t(k)], t[std::size_t((k + 1) % 3)]));
      if(cut.count(e)) continue;
      for(std::size_t g : faces_at[e]) if(!side[g]) { side[g] = 1; queue.push_back(g); }
    }
  RF_CHECK_MSG(!side[faces_at[first][1]] && queue.size() < nef.faces.size(), "the cut does not separate the two sides");
  // the split file: a copy of every vertex of the cut (appended), used by the faces of the side
  Mesh split = nef;
  std::map<std::size_t, std::size_t> copy_of;
  for(std::size_t v : path) { copy_of[v] = split.points.size(); split.points.push_back(nef.points[v]); }
  for(std::size_t f = 0; f < split.faces.size(); ++f)
    if(side[f]) for(std::size_t& v : split.faces[f]) if(copy_of.count(v)) v = copy_of[v];
  const std::size_t copies = path.size();
  write_bytes(dir + "/nefertiti_split.off", off_text(split));
  std::printf("nefertiti split along a cut of %zu vertices (%zu interior); %zu of %zu faces use the copies\n", copies, copies - 2,
              queue.size(), nef.faces.size());

  Run r = run({"disk", nefertiti, "--quiet", "-o", dir + "/whole.obj"});
  RF_CHECK_MSG(r.exited && r.code == 0, "nefertiti: " + describe(r));
  // without --repair: two disks sharing no vertex
  {
    const Json j = expect_failure({"disk", dir + "/nefertiti_split.off"}, "nefertiti_split", "MULTIPLE_COMPONENTS");
    if(j.is_object()) RF_CHECK(num_of(j, "vertices") == double(split.points.size()) && member(member(j, "repair"), "applied").empty());
  }
  // with --repair: the copies merged, the map of nefertiti
  r = run({"disk", dir + "/nefertiti_split.off", "--repair", "--quiet", "-o", dir + "/repaired.obj"});
  RF_CHECK_MSG(r.exited && r.code == 0, "nefertiti split, --repair: " + describe(r));
  bool ok = false;
  const Json j = load_report(dir + "/repaired_report.json", ok, "nefertiti split, --repair");
  if(ok) {
    RF_CHECK_MSG(str_of(j, "status") == "OK", "nefertiti split, --repair: " + str_of(j, "status"));
    const Json& applied = member(member(j, "repair"), "applied");
    RF_CHECK_MSG(applied == Json::array({"merge " + std::to_string(copies) + " duplicate points"}),
                 "nefertiti split, --repair: repair.applied " + applied.dump() + ", expected the merge of " + std::to_string(copies) + " points");
    RF_CHECK_MSG(num_of(j, "vertices") == double(split.points.size()) && num_of(j, "faces") == double(split.faces.size()),
                 "nefertiti split, --repair: the file's counts");
  }
  const Obj o = read_obj(dir + "/repaired.obj");
  RF_CHECK_MSG(o.parsed && o.v.size() == split.points.size() && o.v == split.points && o.f == split.faces,
               "nefertiti split, --repair: the OBJ has the file's " + std::to_string(split.points.size()) + " vertices and its faces");
  RF_CHECK_MSG(o.parsed && o.vt.size() == o.v.size() && o.ft == o.f, "nefertiti split, --repair: per-vertex uv");
  const std::vector<std::string> vt = vt_lines(dir + "/repaired.obj"), whole = vt_lines(dir + "/whole.obj");
  if(vt.size() != split.points.size() || whole.size() != nef.points.size()) { RF_CHECK_MSG(false, "nefertiti split, --repair: vt counts"); return; }
  std::size_t copy_differs = 0, original_differs = 0;
  for(const auto& c : copy_of) copy_differs += vt[c.second] != vt[c.first];
  for(std::size_t i = 0; i < nef.points.size(); ++i) original_differs += vt[i] != whole[i];
  RF_CHECK_MSG(copy_differs == 0, "nefertiti split, --repair: " + std::to_string(copy_differs) + " copies without their original's uv");
  RF_CHECK_MSG(original_differs == 0, "nefertiti split, --repair: " + std::to_string(original_differs) +
                                      " vertices whose uv differ (bit for bit) from the run on nefertiti");
}

// ------------------------------------------------------------------------------------------------
// binary OFF, GOCAD .ts

void put_be32(std::string& s, std::uint32_t x) { for(int k = 3; k >= 0; --k) s += char((x >> (8 * k)) & 0xff); }
void put_be_f32(std::string& s, float f) { std::uint32_t b; std::memcpy(&b, &f, 4); put_be32(s, b); }

void test_binary_off(const Mesh& nef)
{
  // nefertiti with float32 coordinates: binary OFF (Geomview: "OFF BINARY", big-endian counts,
  // float32 coordinates, per face its size, its indices and a colour count of 0), and the ASCII OFF
  // of the same float-rounded coordinates
  Mesh f = nef;
  for(P3& p : f.points) for(double& x : p) x = float_precision(x);
  const std::string dir = tmp("binary_off");
  make_dir(dir);
  write_bytes(dir + "/nef_ascii.off", off_text(f));
  std::string b = "OFF BINARY\n";
  put_be32(b, std::uint32_t(f.points.size()));
  put_be32(b, std::uint32_t(f.faces.size()));
  put_be32(b, 0);
  for(const P3& p : f.points) for(double x : p) put_be_f32(b, float(x));
  for(const Tri& t : f.faces) { put_be32(b, 3); for(std::size_t i : t) put_be32(b, std::uint32_t(i)); put_be32(b, 0); }
  write_bytes(dir + "/nef_binary.off", b);
  const Run ra = run({"disk", dir + "/nef_ascii.off", "--quiet", "-o", dir + "/ascii.obj"});
  RF_CHECK_MSG(ra.exited && ra.code == 0, "ASCII OFF of the float coordinates: " + describe(ra));
  check_obj_against(read_obj(dir + "/ascii.obj"), f, true, "ASCII OFF of the float coordinates");
  const Run rb = run({"disk", dir + "/nef_binary.off", "--quiet", "-o", dir + "/binary.obj"});
  bool ok = false;
  const Json j = load_report(dir + "/binary_report.json", ok, "binary OFF");
  RF_CHECK_MSG(ok && str_of(j, "status") == "OK", "binary OFF read and mapped: " + (ok ? str_of(j, "message") : std::string("no report")));
  RF_CHECK_MSG(rb.exited && rb.code == 0, "binary OFF: " + describe(rb));
  check_obj_against(read_obj(dir + "/binary.obj"), f, true, "binary OFF");
  const std::vector<std::string> ba = obj_body(dir + "/ascii.obj"), bb = obj_body(dir + "/binary.obj");
  RF_CHECK_MSG(!ba.empty() && ba == bb, "binary OFF: the OBJ body differs from the ASCII OFF run's");
}

void test_gocad_ts()
{
  const Mesh g = grid_disk(4, 0.4);
  const std::string dir = tmp("gocad");
  make_dir(dir);
  write_bytes(dir + "/grid.off", off_text(g));
  std::string ts = "GOCAD TSurf 1\nHEADER {\nname:grid\n}\nTFACE\n";
  for(std::size_t i = 0; i < g.points.size(); ++i)
    ts += "VRTX " + std::to_string(i + 1) + " " + num(g.points[i][0]) + " " + num(g.points[i][1]) + " " + num(g.points[i][2]) + "\n";
  for(const Tri& t : g.faces) ts += "TRGL " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  ts += "END\n";
  write_bytes(dir + "/grid.ts", ts);
  const Run ro = run({"disk", dir + "/grid.off", "--quiet", "-o", dir + "/off.obj"});
  RF_CHECK_MSG(ro.exited && ro.code == 0, "grid.off: " + describe(ro));
  const Run rt = run({"disk", dir + "/grid.ts", "--quiet", "-o", dir + "/ts.obj"});
  RF_CHECK_MSG(rt.exited && rt.code == 0, "grid.ts (CGAL's reader): " + describe(rt));
  bool ok = false;
  const Json j = load_report(dir + "/ts_report.json", ok, "grid.ts");
  if(ok) RF_CHECK_MSG(str_of(j, "status") == "OK" && num_of(j, "vertices") == double(g.points.size()) && num_of(j, "faces") == double(g.faces.size()),
                      "grid.ts: OK with the file's counts");
  check_obj_against(read_obj(dir + "/ts.obj"), g, true, "grid.ts");
  const std::vector<std::string> a = obj_body(dir + "/off.obj"), b = obj_body(dir + "/ts.obj");
  RF_CHECK_MSG(!a.empty() && a == b, "grid.ts: the OBJ body differs from the OFF run's");
  // a .ts file CGAL's reader refuses (no END), and one that is not there
  write_bytes(dir + "/cut.ts", ts.substr(0, ts.size() / 2));
  expect_input_failure(dir + "/cut.ts", "FILE_PARSE_ERROR", -1, -1);
  expect_input_failure(dir + "/absent.ts", "FILE_NOT_READABLE", -1, -1);
}

} // namespace

/// the bundled nefertiti, read by the test (every core section uses it)
const Mesh& nefertiti_mesh()
{
  static Mesh m;
  static bool read = false;
  if(!read) {
    read = true;
    RF_CHECK_MSG(read_off(nefertiti, m) && m.points.size() == 299 && m.faces.size() == 562, "cannot read " + nefertiti);
  }
  return m;
}

int main(int argc, char** argv)
{
  char templ[] = "/tmp/ricci_flow_test_cli_XXXXXX";
  if(mkdtemp(templ) == nullptr) {
    std::fprintf(stderr, "cannot create a temporary directory\n");
    return 1;
  }
  tmp_root = templ;
  make_dir(tmp("formats"));
  std::printf("temporary directory %s\n", tmp_root.c_str());
  report_checks::validator().set_directory(tmp("validated_reports"), tmp_root);
  const std::string nefertiti_bytes = read_bytes(nefertiti);
  const Mesh& nef = nefertiti_mesh();

  typedef ricci_flow_test::Section Section;
  const ricci_flow_test::Needs CORPUS = ricci_flow_test::Needs::CORPUS;
  const int code = ricci_flow_test::run_sections(argc, argv, {
    Section{"usage errors", [] { test_usage_errors(); }},
    Section{"version", [] { test_version(); }},
    Section{"successful runs", [&] { test_success(nef); }},
    Section{"output locations", [] { test_output_locations(); }},
    Section{"pictures", [&] { test_pictures(nef); }},
    Section{"gallery", [] { test_gallery(); }},
    Section{"input statuses", [] { test_input_statuses(); }},
    Section{"flow failures", [&] { test_flow_failures(nef); }},
    Section{"not writable", [] { test_not_writable(); }},
    Section{"cones", [&] { test_cones(nef); }},
    Section{"boundary usage", [] { test_boundary_usage(); }},
    Section{"boundary polygon", [&] { test_boundary_polygon(nef); }},
    Section{"boundary mixed", [&] { test_boundary_mixed(nef); }},
    Section{"boundary circle", [&] { test_boundary_circle(nef); }},
    Section{"formats", [&] { test_formats(nef); }},
    Section{"binary OFF", [&] { test_binary_off(nef); }},
    Section{"GOCAD ts", [] { test_gocad_ts(); }},
    Section{"repair merge", [&] { test_repair_merge(nef); }},
    Section{"flips", [&] { test_flips(nef); }},
    Section{"schemes", [] { test_schemes(); }},
    Section{"precision", [] { test_precision(); }},
    Section{"batch", [] { test_batch(); }},
    Section{"batch shards", [] { test_batch_shards(); }},
    Section{"batch commands", [] { test_batch_commands(); }},
    Section{"interrupts", [] { test_interrupts(); }},
    Section{"input unchanged", [&] { RF_CHECK_MSG(read_bytes(nefertiti) == nefertiti_bytes, "the input file " + nefertiti + " changed"); }},
    Section{"robustness meshes", [] { test_robustness(); }, CORPUS},
    Section{"flips corpus", [] { test_flips_corpus(); }, CORPUS},
    Section{"interrupts corpus", [] { test_interrupts_corpus(); }, CORPUS},
  }, [] { report_checks::validate_recorded_reports(); });
  if(code != 1) {
    const std::string cmd = "rm -rf '" + tmp_root + "'";
    if(std::system(cmd.c_str()) != 0) std::printf("could not remove %s\n", tmp_root.c_str());
  } else
    std::printf("outputs kept in %s\n", tmp_root.c_str());
  return code;
}
