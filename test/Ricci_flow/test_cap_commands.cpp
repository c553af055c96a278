// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

// End-to-end tests of the subcommands `cap`, `deform` and `uniformize` of the command-line program `ricci_flow`
// (RICCI_FLOW_PROGRAM), examples/Ricci_flow/cap_commands.h:
// - usage errors (exit 2) and --help (exit 0);
// - `cap` on the bundled convex cap paraboloid_cap.off reproduces the input up to a rigid motion:
//   every input edge length to 1e-9 (relative), boundary on z = 0, interior above, positions equal
//   to the input's after the best rotation and translation in the plane (z is not moved), all
//   faces facing up (a graph over the plane);
// - nefertiti.off (not convex) is refused without --flow (exit 1, METRIC_NOT_CONVEX or
//   BOUNDARY_NOT_STRICTLY_CONVEX, no OBJ) and embedded with --flow 0.2 (exit 0, max_defect small,
//   boundary on z = 0, the OBJ a conformal change of the input metric on the edges that no flip
//   touched: per face, u_i = w_ij + w_ik - w_jk with w = log(OBJ length / input length) agrees
//   around the vertex);
// - `deform --frames 5` on nefertiti: 5 OBJ files, every frame OK in DIR/REPORT.json, the schedule
//   t_i = (i/4)^2, frame 0 flat (z = 0), the height of the top vertex non-decreasing in t.
// - `cap --flow` with the default EPS = 0.05 on nefertiti: the flowed metric is convex but its cap
//   leans out over its base (nefertiti's few, long boundary edges; see the manual, "Caps That
//   Overhang Their Base"): exit 1, CAP_OVERHANGS, overhang_vertices > 0, the advice to take a
//   larger EPS, no OBJ; the bundled overhanging_cap.off (a convex metric whose cap leans out)
//   without --flow: CAP_OVERHANGS naming vertex 4.
// The other flow runs use EPS = 0.2 (--flow 0.2, --epsilon 0.2).
// Every report is read with nlohmann-json (strict: no NaN, no Infinity) and validated against
// doc/Ricci_flow/schema/{cap,deform,uniformize}.schema.json at the end (include/report_checks.h); the schema
// decides types and presence, the checks here values and meanings.
//
// - the texture coordinates (the flat conformal map for `cap`, frame 0's layout for `deform`) are
//   conformal on the surface (most edges) and fill the unit square; `--texture checker`: the OBJ
//   names the MTL, which names the PNG, which decodes and is not blank; `deform --glb`: a glTF 2.0
//   binary with morph targets, an animation and the texture, which passes the Khronos validator
//   (a visible skip where node or the npm gltf-validator is absent; include/visual_checks.h).
// - `uniformize` on closed surfaces written by the test: an inscribed sphere triangulation (twisted
//   latitude rings, irregular degrees at the poles) maps onto the unit sphere as a Moebius image of
//   itself (cross-ratios of well-separated quadruples to 1e-8, every input face positively
//   oriented on the sphere, the OBJ's faces the input's); a torus of revolution (R, r) = (2, 1)
//   gives tau_reduced = i sqrt(3) to 1%, its vt seams differ by one lattice vector of the reported
//   periods at both ends of every input edge; a genus-2 polycube is refused (WRONG_TOPOLOGY, genus
//   >= 2 needs the hyperbolic flow) with its report, and a disk with a message that names `disk`
//   and `cap`; batch uniformize over the three.
// - (corpus) bff_hemisphere.obj, a convex metric with a strictly convex boundary: its cap keeps
//   every edge length; cgal_lion-head.off with --flow (EPS 0.05): CAP_OVERHANGS.
//
// The program runs in a child process (fork + exec) in a fresh directory under /tmp. Sections
// (ricci_flow_test.h, run_sections): the core part needs only the bundled data.

#include "program_runner.h"
#include "report_checks.h"
#include "ricci_flow_test.h"
#include "visual_checks.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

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

typedef std::array<double, 3> P3;
typedef std::array<double, 2> P2;
typedef std::array<std::size_t, 3> Tri;

namespace {

using report_checks::Json;
using report_checks::str_of;
using report_checks::num_of;
using report_checks::is_null;
using report_checks::member;

std::string tmp_root;
std::string tmp(const std::string& name) { return tmp_root + "/" + name; }
const std::string data_dir = RICCI_FLOW_DATA_DIR;

bool exists(const std::string& path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

// ------------------------------------------------------------------------------------------------
// running the program (as test_cli.cpp)

// (Run, describe() and run_program() are in program_runner.h, shared with test_cli.cpp); the
// reports a run writes are recorded for the validator
Run run(const std::vector<std::string>& args, double limit = 120)
{
  std::vector<std::string> all;
  all.push_back(RICCI_FLOW_PROGRAM);
  all.insert(all.end(), args.begin(), args.end());
  report_checks::Run_report_recorder recorder(tmp_root, args);
  const Run r = run_program(all, tmp_root, tmp("stdout.txt"), tmp("stderr.txt"), limit);
  recorder.after();
  return r;
}

// ------------------------------------------------------------------------------------------------
// reports (report_checks.h: nlohmann-json, strict; the schema checks types and presence)

/// the report of `command` (cap or deform) at `path`, parsed; checks what the values mean
/// across keys: the command, an output exactly when OK (cap), the frames written (deform)
Json load_report(const std::string& path, const std::string& context, bool& ok, const std::string& command = "cap")
{
  const Json j = report_checks::load_report(command, path, context, ok);
  if(!ok) return j;
  RF_CHECK_MSG(str_of(j, "command") == command, context + ": command " + str_of(j, "command"));
  const bool succeeded = str_of(j, "status") == "OK";
  if(command == "cap") {
    RF_CHECK_MSG(succeeded == !is_null(j, "output"), context + ": an output exactly when the status is OK");
    RF_CHECK_MSG(succeeded == !is_null(j, "cap_height"), context + ": cap_height exactly when the status is OK");
    if(report_checks::is_true(j, "flow")) RF_CHECK_MSG(!is_null(j, "flow_status"), context + ": flow_status with --flow");
    else RF_CHECK_MSG(is_null(j, "flow_status") && is_null(j, "flow_epsilon"), context + ": no flow fields without --flow");
  } else {
    std::size_t written = 0;
    for(const Json& f : report_checks::member(j, "frame_reports")) written += report_checks::is_true(f, "written");
    RF_CHECK_MSG(double(written) == num_of(j, "frames_written"), context + ": frames_written is the number of frames written");
    if(succeeded) RF_CHECK_MSG(num_of(j, "frames_written") == num_of(j, "frames"), context + ": every frame written when OK");
  }
  return j;
}

// ------------------------------------------------------------------------------------------------
// meshes

struct Mesh
{
  bool parsed = false;
  std::vector<P3> points;
  std::vector<Tri> faces;
  std::vector<P2> uvs;           // the OBJ's vt (one per vertex: faces are `a/a`)
  std::string mtllib, usemtl;    // the OBJ's material, if any
};

Mesh read_off(const std::string& path)
{
  Mesh m;
  std::ifstream in(path.c_str());
  std::string word;
  std::size_t nv = 0, nf = 0, ne = 0;
  if(!(in >> word) || word != "OFF" || !(in >> nv >> nf >> ne)) return m;
  m.points.resize(nv);
  for(P3& p : m.points) for(double& x : p) if(!(in >> x)) return m;
  m.faces.resize(nf);
  for(Tri& f : m.faces) {
    std::size_t n = 0;
    if(!(in >> n) || n != 3 || !(in >> f[0] >> f[1] >> f[2])) return m;
  }
  m.parsed = true;
  return m;
}

/// what the program writes: `v x y z`, `vt u v` (one per vertex), `f a/a b/b c/c` lines (1-based;
/// `f a b c` without vt), `mtllib` and `usemtl` once, `#` comments
Mesh read_obj(const std::string& path)
{
  Mesh m;
  std::ifstream in(path.c_str());
  if(!in) return m;
  std::string line;
  while(std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    if(!(ls >> key) || key[0] == '#') continue;
    if(key == "v") {
      P3 p;
      if(!(ls >> p[0] >> p[1] >> p[2])) return m;
      m.points.push_back(p);
    } else if(key == "vt") {
      P2 p;
      if(!(ls >> p[0] >> p[1])) return m;
      m.uvs.push_back(p);
    } else if(key == "mtllib" || key == "usemtl") {
      std::string& name = key == "mtllib" ? m.mtllib : m.usemtl;
      if(!name.empty() || !(ls >> name)) return m;
    } else if(key == "f") {
      Tri t;
      std::string w[3], extra;
      if(!(ls >> w[0] >> w[1] >> w[2]) || (ls >> extra)) return m;
      for(int k = 0; k < 3; ++k) {
        const std::size_t slash = w[k].find('/');
        const long v = std::strtol(w[k].c_str(), nullptr, 10);
        if(v < 1 || std::size_t(v) > m.points.size()) return m;
        // texture indices exactly when there are texture coordinates, and then the vertex's own
        if((slash != std::string::npos) != !m.uvs.empty()) return m;
        if(slash != std::string::npos && w[k].substr(slash + 1) != w[k].substr(0, slash)) return m;
        t[std::size_t(k)] = std::size_t(v - 1);
      }
      m.faces.push_back(t);
    } else
      return m;
  }
  if(!m.uvs.empty() && m.uvs.size() != m.points.size()) return m;
  m.parsed = true;
  return m;
}

double dist(const P3& a, const P3& b) { return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2])); }

typedef std::pair<std::size_t, std::size_t> Edge;
std::map<Edge, int> edge_faces(const std::vector<Tri>& faces)
{
  std::map<Edge, int> e;
  for(const Tri& t : faces)
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = t[std::size_t(k)], b = t[std::size_t((k + 1) % 3)];
      ++e[Edge((std::min)(a, b), (std::max)(a, b))];
    }
  return e;
}

std::vector<char> boundary_vertices(const Mesh& m)
{
  std::vector<char> b(m.points.size(), 0);
  for(const auto& e : edge_faces(m.faces)) if(e.second == 1) b[e.first.first] = b[e.first.second] = 1;
  return b;
}

/// z component of the (unnormalised) normal of face t
double normal_z(const Mesh& m, const Tri& t)
{
  const P3& a = m.points[t[0]];
  const P3& b = m.points[t[1]];
  const P3& c = m.points[t[2]];
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/// the OBJ keeps the input's vertex count and faces in order
bool same_connectivity(const Mesh& in, const Mesh& out, const std::string& context)
{
  RF_CHECK_MSG(out.parsed, context + ": OBJ not parsed");
  RF_CHECK_MSG(out.points.size() == in.points.size(), context + ": vertex count");
  RF_CHECK_MSG(out.faces == in.faces, context + ": the OBJ faces are not the input faces in order");
  return out.parsed && out.points.size() == in.points.size() && out.faces == in.faces;
}

/// the OBJ is a cap: boundary vertices on z = 0 (to 1e-12 relative to the size), interior
/// vertices above
void check_cap_shape(const Mesh& in, const Mesh& out, const std::string& context, bool strictly_above = true)
{
  const std::vector<char> bd = boundary_vertices(in);
  double scale = 0;
  for(const P3& p : out.points) scale = (std::max)(scale, std::hypot(p[0], p[1]));
  double max_bd_z = 0, min_int_z = 1e300;
  for(std::size_t v = 0; v < out.points.size(); ++v) {
    if(bd[v]) max_bd_z = (std::max)(max_bd_z, std::abs(out.points[v][2]));
    else min_int_z = (std::min)(min_int_z, out.points[v][2]);
  }
  RF_CHECK_MSG(max_bd_z <= 1e-12 * (1 + scale), context + ": boundary off z = 0 by " + std::to_string(max_bd_z));
  if(strictly_above) RF_CHECK_MSG(min_int_z > 0, context + ": an interior vertex at z = " + std::to_string(min_int_z));
}

/// per face, u_i = w_ij + w_ik - w_jk with w = log(OBJ length / input length); the median over the
/// faces at i is u_i; returns the fraction of input edges with |w_ij - (u_i + u_j)/2| <= tol
/// (exactly the conformal edges: a vertex scaling of the input metric, up to a global scale)
double conformal_edge_fraction(const Mesh& in, const Mesh& out, double tol)
{
  std::map<Edge, double> w;
  for(const auto& e : edge_faces(in.faces)) {
    const std::size_t a = e.first.first, b = e.first.second;
    w[e.first] = std::log(dist(out.points[a], out.points[b]) / dist(in.points[a], in.points[b]));
  }
  auto W = [&](std::size_t a, std::size_t b) { return w[Edge((std::min)(a, b), (std::max)(a, b))]; };
  std::vector<std::vector<double> > est(in.points.size());
  for(const Tri& t : in.faces)
    for(int k = 0; k < 3; ++k) {
      const std::size_t i = t[std::size_t(k)], j = t[std::size_t((k + 1) % 3)], l = t[std::size_t((k + 2) % 3)];
      est[i].push_back(W(i, j) + W(i, l) - W(j, l));
    }
  std::vector<double> u(in.points.size(), 0.0);
  for(std::size_t v = 0; v < u.size(); ++v)
    if(!est[v].empty()) {
      std::sort(est[v].begin(), est[v].end());
      u[v] = est[v][est[v].size() / 2];
    }
  std::size_t good = 0;
  for(const auto& e : w) good += std::abs(e.second - 0.5 * (u[e.first.first] + u[e.first.second])) <= tol;
  return w.empty() ? 0.0 : double(good) / double(w.size());
}

// ------------------------------------------------------------------------------------------------
// tests

void test_usage()
{
  const std::string nef = data_dir + "/nefertiti.off";
  // code 2: a usage error whose message names `names`; code 0: the help, naming `names`
  struct Case { std::vector<std::string> args; int code; std::string names; };
  const std::vector<Case> cases = {
    {{"cap"}, 2, "INPUT"},
    {{"cap", nef, nef}, 2, nef},
    {{"cap", nef, "--flow", "1.5"}, 2, "--flow"},
    {{"cap", nef, "--flow", "2"}, 2, "--flow"},
    {{"cap", nef, "--flow=abc"}, 2, "--flow"},
    {{"cap", nef, "--flow=0"}, 2, "--flow"},
    {{"cap", nef, "--bogus"}, 2, "--bogus"},
    {{"cap", nef, "-o"}, 2, "-o"},
    {{"deform", nef, "--frames", "1"}, 2, "--frames"},
    {{"deform", nef, "--frames", "x"}, 2, "--frames"},
    {{"deform", nef, "--frames", "-3"}, 2, "--frames"},
    {{"deform", nef, "--epsilon", "0"}, 2, "--epsilon"},
    {{"deform", nef, "--epsilon", "nan"}, 2, "--epsilon"},
    {{"deform", nef, "--flow", "0.1"}, 2, "--flow"},
    {{"cap", "--help"}, 0, "--flow"},
    {{"deform", "-h"}, 0, "--frames"},
    {{"deform", "--help"}, 0, "--epsilon"},
    {{"cap", nef, "--texture", "ibfv"}, 2, "--texture"},
    {{"deform", nef, "--texture", "stripes"}, 2, "--texture"},
    {{"cap", "--help"}, 0, "--texture"},
    {{"deform", "--help"}, 0, "--glb"},
  };
  for(const Case& c : cases) {
    const Run r = run(c.args);
    std::string joined;
    for(const std::string& a : c.args) joined += a + " ";
    RF_CHECK_MSG(r.exited && r.code == c.code, joined + ": " + describe(r));
    if(c.code == 0) {
      RF_CHECK_MSG(r.out.find("ricci_flow " + c.args[0]) != std::string::npos && r.out.find(c.names) != std::string::npos &&
                   r.out.find("--report") != std::string::npos && r.out.find("--quiet") != std::string::npos,
                   joined + ": the help names the command and its options (" + c.names + ")");
      RF_CHECK_MSG(r.err.empty(), joined + ": nothing on stderr");
    }
    if(c.code == 2) {
      RF_CHECK_MSG(r.err.compare(0, 12, "ricci_flow: ") == 0 && r.err.find("see 'ricci_flow " + c.args[0] + " --help'") != std::string::npos,
                   joined + ": 'ricci_flow: MESSAGE' and 'see 'ricci_flow " + c.args[0] + " --help'' on stderr: " + r.err);
      RF_CHECK_MSG(r.err.find(c.names) != std::string::npos, joined + ": the message names " + c.names + ": " + r.err);
      RF_CHECK_MSG(r.out.empty(), joined + ": nothing on stdout");
    }
  }
  RF_CHECK_MSG(!exists(tmp("ricci_flow_output")), "a usage error or a help wrote an output");
}

/// the paraboloid cap is a convex cap: `cap` rebuilds it up to a rigid motion
void test_paraboloid()
{
  const std::string path = data_dir + "/paraboloid_cap.off";
  const Mesh in = read_off(path);
  RF_CHECK_MSG(in.parsed, "cannot read " + path);
  if(!in.parsed) return;
  const Run r = run({"cap", path, "-o", "para/cap.obj", "--quiet"});
  RF_CHECK_MSG(r.exited && r.code == 0, "cap paraboloid: " + describe(r));
  RF_CHECK_MSG(r.out.empty(), "--quiet: no 'wrote' lines");
  bool ok = false;
  const Json rep = load_report(tmp("para/cap_report.json"), "cap paraboloid", ok);
  if(!ok) return;
  RF_CHECK_MSG(str_of(rep, "status") == "OK", "status " + str_of(rep, "status"));
  RF_CHECK_MSG(num_of(rep, "max_defect") <= 1e-10, "max_defect " + std::to_string(num_of(rep, "max_defect")));
  RF_CHECK(num_of(rep, "vertices") == double(in.points.size()));
  RF_CHECK(num_of(rep, "faces") == double(in.faces.size()));
  const Mesh out = read_obj(tmp("para/cap.obj"));
  if(!same_connectivity(in, out, "cap paraboloid")) return;
  check_cap_shape(in, out, "cap paraboloid");

  // every input edge keeps its length (the cap's triangulation is the input's)
  double max_rel = 0;
  for(const auto& e : edge_faces(in.faces)) {
    const double l0 = dist(in.points[e.first.first], in.points[e.first.second]);
    const double l1 = dist(out.points[e.first.first], out.points[e.first.second]);
    max_rel = (std::max)(max_rel, std::abs(l1 - l0) / l0);
  }
  RF_CHECK_MSG(max_rel <= 1e-9, "cap paraboloid: max relative edge length error " + std::to_string(max_rel));
  RF_CHECK_MSG(num_of(rep, "input_faces_not_in_cap") == 0, "cap paraboloid: input_faces_not_in_cap");

  // positions: the best rotation and translation in the plane (z untouched: the boundary plane
  // is z = 0 in both), a proper rotation (the cap faces up as the input does)
  const std::size_t n = in.points.size();
  double cp[2] = {0, 0}, cq[2] = {0, 0};
  for(std::size_t i = 0; i < n; ++i) for(int k = 0; k < 2; ++k) { cp[k] += out.points[i][k] / double(n); cq[k] += in.points[i][k] / double(n); }
  double sc = 0, ss = 0;
  for(std::size_t i = 0; i < n; ++i) {
    const double x = out.points[i][0] - cp[0], y = out.points[i][1] - cp[1];
    const double u = in.points[i][0] - cq[0], v = in.points[i][1] - cq[1];
    sc += x * u + y * v;
    ss += x * v - y * u;
  }
  const double c = sc / std::hypot(sc, ss), s = ss / std::hypot(sc, ss);
  double max_dev = 0, size = 0;
  for(std::size_t i = 0; i < n; ++i) {
    const double x = out.points[i][0] - cp[0], y = out.points[i][1] - cp[1];
    const P3 q = {{c * x - s * y + cq[0], s * x + c * y + cq[1], out.points[i][2]}};
    max_dev = (std::max)(max_dev, dist(q, in.points[i]));
    size = (std::max)(size, dist(in.points[i], in.points[0]));
  }
  RF_CHECK_MSG(max_dev <= 1e-9 * size, "cap paraboloid: positions differ from the input's by " + std::to_string(max_dev));
  std::size_t same_side = 0;
  for(const Tri& t : in.faces) same_side += (normal_z(in, t) > 0) == (normal_z(out, t) > 0);
  RF_CHECK_MSG(same_side == in.faces.size(), "cap paraboloid: orientation (a reflection?)");
}

void test_nefertiti_refused()
{
  const std::string path = data_dir + "/nefertiti.off";
  const Run r = run({"cap", path, "-o", "nef/refused.obj"});
  RF_CHECK_MSG(r.exited && r.code == 1, "cap nefertiti without --flow: " + describe(r));
  bool ok = false;
  const Json rep = load_report(tmp("nef/refused_report.json"), "cap nefertiti refused", ok);
  if(!ok) return;
  const std::string st = str_of(rep, "status");
  RF_CHECK_MSG(st == "METRIC_NOT_CONVEX" || st == "BOUNDARY_NOT_STRICTLY_CONVEX", "status " + st);
  RF_CHECK_MSG(r.err.find(st) != std::string::npos, "the status is printed on stderr");
  RF_CHECK_MSG(!exists(tmp("nef/refused.obj")), "no OBJ for a refused input");
  RF_CHECK(is_null(rep, "output"));
}

void test_nefertiti_overhang()
{
  const std::string path = data_dir + "/nefertiti.off";
  const Run r = run({"cap", path, "--flow", "-o", "nef/default.obj"});
  RF_CHECK_MSG(r.exited && r.code == 1, "cap nefertiti --flow: " + describe(r));
  bool ok = false;
  const Json rep = load_report(tmp("nef/default_report.json"), "cap nefertiti --flow", ok);
  if(!ok) return;
  RF_CHECK_MSG(str_of(rep, "status") == "CAP_OVERHANGS", "status " + str_of(rep, "status") + " " + str_of(rep, "message"));
  RF_CHECK_MSG(str_of(rep, "message").find("larger --flow EPS") != std::string::npos, str_of(rep, "message"));
  RF_CHECK_MSG(num_of(rep, "flow_epsilon") == 0.05, "the default EPS");
  RF_CHECK(str_of(rep, "flow_status") == "OK");
  RF_CHECK_MSG(num_of(rep, "overhang_vertices") >= 1, "overhang_vertices");
  RF_CHECK_MSG(r.err.find("CAP_OVERHANGS") != std::string::npos, "the status is printed on stderr");
  RF_CHECK_MSG(!exists(tmp("nef/default.obj")), "no OBJ for a cap that does not exist");
  std::printf("cap nefertiti --flow (EPS 0.05): %s, %g vertices held at vertical boundary faces\n",
              str_of(rep, "status").c_str(), num_of(rep, "overhang_vertices"));
}

// the bundled overhanging_cap.off: a convex metric whose cap leans out (no --flow: no EPS advice)
void test_overhanging_cap()
{
  const Run r = run({"cap", data_dir + "/overhanging_cap.off", "-o", "over/cap.obj"});
  RF_CHECK_MSG(r.exited && r.code == 1, "cap overhanging_cap.off: " + describe(r));
  bool ok = false;
  const Json rep = load_report(tmp("over/cap_report.json"), "cap overhanging_cap.off", ok);
  if(!ok) return;
  RF_CHECK_MSG(str_of(rep, "status") == "CAP_OVERHANGS", "status " + str_of(rep, "status"));
  RF_CHECK(num_of(rep, "overhang_vertices") == 1);
  RF_CHECK(str_of(rep, "message").find("vertex 4") != std::string::npos);
  RF_CHECK(str_of(rep, "message").find("--flow") == std::string::npos);
  RF_CHECK(!exists(tmp("over/cap.obj")));
}

void test_nefertiti_flow(const std::string& eps)
{
  const std::string path = data_dir + "/nefertiti.off";
  const std::string context = "cap nefertiti --flow " + eps;
  const Mesh in = read_off(path);
  if(!in.parsed) { RF_CHECK_MSG(in.parsed, "cannot read " + path); return; }
  const std::string obj = "nef/flow_" + eps + ".obj";
  const Run r = run({"cap", path, "--flow", eps, "-o", obj});
  RF_CHECK_MSG(r.exited && r.code == 0, context + ": " + describe(r));
  bool ok = false;
  const Json rep = load_report(tmp("nef/flow_" + eps + "_report.json"), context, ok);
  if(!ok) return;
  RF_CHECK_MSG(str_of(rep, "status") == "OK", context + ": status " + str_of(rep, "status") + " " + str_of(rep, "message"));
  if(str_of(rep, "status") != "OK") return;
  RF_CHECK_MSG(num_of(rep, "max_defect") <= 1e-9, context + ": max_defect " + std::to_string(num_of(rep, "max_defect")));
  RF_CHECK_MSG(num_of(rep, "flow_epsilon") == std::strtod(eps.c_str(), nullptr), context + ": flow_epsilon");
  RF_CHECK_MSG(num_of(rep, "flow_max_curvature_error") <= 1e-9, context + ": flow_max_curvature_error");
  const Mesh out = read_obj(tmp(obj));
  if(!same_connectivity(in, out, context)) return;
  check_cap_shape(in, out, context);
  // the OBJ is a vertex scaling of the input metric on the edges that no flip (flow or cap) touched
  const double fraction = conformal_edge_fraction(in, out, 1e-8);
  RF_CHECK_MSG(fraction >= 0.6, context + ": only " + std::to_string(fraction) + " of the edges are conformal");
  // the report's count of input edges that are not cap edges bounds the non-conformal ones from below
  const double not_in_cap = num_of(rep, "input_edges_not_in_cap");
  const double edges = double(edge_faces(in.faces).size());
  RF_CHECK_MSG(not_in_cap >= 0 && not_in_cap <= (1 - fraction) * edges + 0.5,
               context + ": input_edges_not_in_cap " + std::to_string(not_in_cap) + " but " +
               std::to_string((1 - fraction) * edges) + " non-conformal edges");
  std::printf("%s: %.3f of the edges conformal, %g input edges not cap edges, %g input faces not cap faces\n",
              context.c_str(), fraction, not_in_cap, num_of(rep, "input_faces_not_in_cap"));
}

void test_deform(const std::string& eps)
{
  const std::string path = data_dir + "/nefertiti.off";
  const std::string context = "deform nefertiti --epsilon " + eps;
  const Mesh in = read_off(path);
  if(!in.parsed) { RF_CHECK_MSG(in.parsed, "cannot read " + path); return; }
  const std::string dir = "deform_" + eps;
  const Run r = run({"deform", path, "--frames", "5", "--epsilon", eps, "-o", dir});
  RF_CHECK_MSG(r.exited && r.code == 0, context + ": " + describe(r));
  bool ok = false;
  const Json rep = load_report(tmp(dir + "/REPORT.json"), context, ok, "deform");
  if(!ok) return;
  RF_CHECK_MSG(str_of(rep, "status") == "OK", context + ": status " + str_of(rep, "status") + " " + str_of(rep, "message"));
  const Json& frames = report_checks::member(rep, "frame_reports");
  RF_CHECK_MSG(frames.is_array() && frames.size() == 5, context + ": 5 frame reports");
  if(!frames.is_array()) return;
  for(std::size_t i = 0; i < frames.size(); ++i) {
    const Json& f = frames[i];
    const double x = double(i) / 4;
    RF_CHECK_MSG(num_of(f, "frame") == double(i), context + ": frame " + std::to_string(i) + " numbered");
    RF_CHECK_MSG(std::abs(num_of(f, "t") - x * x) <= 1e-15, context + ": t of frame " + std::to_string(i));
    RF_CHECK_MSG(str_of(f, "status") == "OK", context + ": frame " + std::to_string(i) + " " + str_of(f, "status"));
    RF_CHECK_MSG(num_of(f, "max_defect") <= 1e-9, context + ": frame max_defect");
    char name[64];
    std::snprintf(name, sizeof(name), "frame_%04zu.obj", i);
    RF_CHECK_MSG(str_of(f, "file") == name, context + ": the frame's file " + str_of(f, "file"));
  }
  std::vector<Mesh> meshes;
  for(std::size_t i = 0; i < 5; ++i) {
    char name[64];
    std::snprintf(name, sizeof(name), "/frame_%04zu.obj", i);
    RF_CHECK_MSG(exists(tmp(dir + name)), context + ": missing " + name);
    meshes.push_back(read_obj(tmp(dir + name)));
    if(!same_connectivity(in, meshes.back(), context + name)) return;
  }
  RF_CHECK_MSG(!exists(tmp(dir + "/frame_0005.obj")), context + ": more than 5 frames");
  double max_z0 = 0;
  for(const P3& p : meshes[0].points) max_z0 = (std::max)(max_z0, std::abs(p[2]));
  RF_CHECK_MSG(max_z0 == 0, context + ": frame 0 is not flat");
  for(std::size_t i = 1; i < 5; ++i) check_cap_shape(in, meshes[i], context + " frame " + std::to_string(i));
  // every frame is a conformal change of the input metric on the unflipped edges
  for(std::size_t i = 0; i < 5; ++i) {
    const double fraction = conformal_edge_fraction(in, meshes[i], 1e-8);
    RF_CHECK_MSG(fraction >= 0.6, context + ": frame " + std::to_string(i) + ": only " + std::to_string(fraction) +
                                  " of the edges are conformal");
  }
  // the top vertex of the last frame rises monotonically
  std::size_t top = 0;
  for(std::size_t v = 0; v < meshes[4].points.size(); ++v) if(meshes[4].points[v][2] > meshes[4].points[top][2]) top = v;
  for(std::size_t i = 1; i < 5; ++i)
    RF_CHECK_MSG(meshes[i].points[top][2] >= meshes[i - 1].points[top][2] - 1e-12,
                 context + ": the height of vertex " + std::to_string(top) + " drops at frame " + std::to_string(i));
  RF_CHECK_MSG(meshes[1].points[top][2] > 0, context + ": frame 1 is flat");
}

/// the texture coordinates of `m` as a mesh in the plane z = 0 (its faces)
Mesh uv_mesh(const Mesh& m)
{
  Mesh t;
  t.parsed = m.parsed && m.uvs.size() == m.points.size();
  t.faces = m.faces;
  for(const P2& p : m.uvs) t.points.push_back(P3{{p[0], p[1], 0.0}});
  return t;
}

/// the texture coordinates: in the unit square, and a conformal map of the surface `out` on the
/// edges that no flip touched (`fraction` at least of them)
void check_conformal_uvs(const Mesh& out, const std::string& context, double fraction = 0.6)
{
  RF_CHECK_MSG(out.uvs.size() == out.points.size(), context + ": one texture coordinate per vertex");
  if(out.uvs.size() != out.points.size()) return;
  double lo = 1e300, hi = -1e300;
  for(const P2& p : out.uvs) for(double x : p) { lo = (std::min)(lo, x); hi = (std::max)(hi, x); }
  RF_CHECK_MSG(lo >= 0 && hi <= 1 && hi - lo > 0.9, context + ": the texture coordinates fill the unit square (" +
                                                    std::to_string(lo) + ", " + std::to_string(hi) + ")");
  const double f = conformal_edge_fraction(out, uv_mesh(out), 1e-7);
  RF_CHECK_MSG(f >= fraction, context + ": the texture coordinates are conformal on only " + std::to_string(f) + " of the edges");
  std::printf("%s: the texture coordinates are conformal on %.3f of the edges\n", context.c_str(), f);
}

/// `cap --texture checker`: the OBJ names OUT.mtl, which names the checkerboard PNG beside it;
/// the PNG decodes and is not blank; the texture coordinates are a conformal map of the cap in the
/// unit square; with the free boundary of that map, the boundary edges keep their length ratios
void test_cap_texture()
{
  const std::string path = data_dir + "/paraboloid_cap.off";
  const std::string context = "cap --texture checker";
  const Mesh in = read_off(path);
  if(!in.parsed) { RF_CHECK_MSG(in.parsed, "cannot read " + path); return; }
  const Run r = run({"cap", path, "-o", "texture/cap.obj", "--texture", "checker"});
  RF_CHECK_MSG(r.exited && r.code == 0, context + ": " + describe(r));
  bool ok = false;
  const Json rep = load_report(tmp("texture/cap_report.json"), context, ok);
  if(!ok) return;
  RF_CHECK_MSG(str_of(rep, "status") == "OK", context + ": " + str_of(rep, "status"));
  RF_CHECK(str_of(rep, "texture") == "checker" && report_checks::is_true(rep, "texture_coordinates"));
  RF_CHECK_MSG(str_of(rep, "material") == "texture/cap.mtl" && str_of(rep, "texture_image") == "texture/cap_checker.png",
               context + ": the report names the MTL and the PNG beside the OBJ: " + str_of(rep, "material") + ", " +
               str_of(rep, "texture_image"));
  RF_CHECK_MSG(r.out.find("wrote texture/cap.mtl") != std::string::npos && r.out.find("wrote texture/cap_checker.png") != std::string::npos,
               context + ": the 'wrote' lines name the texture files: " + r.out);
  const std::string image = visual_checks::check_obj_material(tmp("texture/cap.obj"), tmp("texture/cap.mtl"), "checker", context);
  RF_CHECK_MSG(image == tmp("texture/cap_checker.png"), context + ": the MTL names " + image);
  CGAL::Ricci_flow::Image im;
  if(!image.empty()) visual_checks::check_png(image, context, im);
  const Mesh out = read_obj(tmp("texture/cap.obj"));
  if(!same_connectivity(in, out, context)) return;
  RF_CHECK_MSG(out.mtllib == "cap.mtl" && out.usemtl == "checker", context + ": mtllib " + out.mtllib + ", usemtl " + out.usemtl);
  check_cap_shape(in, out, context);
  check_conformal_uvs(out, context);
  // the free boundary (u = 0 there): every boundary edge of the map is its input length times
  // one scale
  double lo = 1e300, hi = 0;
  for(const auto& e : edge_faces(in.faces))
    if(e.second == 1) {
      const std::size_t a = e.first.first, b = e.first.second;
      const double ratio = std::hypot(out.uvs[a][0] - out.uvs[b][0], out.uvs[a][1] - out.uvs[b][1]) / dist(in.points[a], in.points[b]);
      lo = (std::min)(lo, ratio);
      hi = (std::max)(hi, ratio);
    }
  RF_CHECK_MSG(hi > 0 && hi - lo <= 1e-8 * hi, context + ": the boundary edges of the map are not one scale of the input's: " +
                                               std::to_string(lo) + " to " + std::to_string(hi));
  // without --texture: the same texture coordinates, no material, no texture files
  const Run plain = run({"cap", path, "-o", "texture/plain.obj", "--quiet"});
  RF_CHECK_MSG(plain.exited && plain.code == 0, "cap without --texture: " + describe(plain));
  const Mesh p = read_obj(tmp("texture/plain.obj"));
  RF_CHECK_MSG(p.parsed && p.uvs == out.uvs && p.mtllib.empty() && p.usemtl.empty(),
               "cap without --texture: the same texture coordinates and no material");
  RF_CHECK(!exists(tmp("texture/plain.mtl")) && !exists(tmp("texture/plain_checker.png")));
  const Json pr = load_report(tmp("texture/plain_report.json"), "cap without --texture", ok);
  if(ok) RF_CHECK(is_null(pr, "texture") && is_null(pr, "texture_image") && is_null(pr, "material"));
}

/// `deform --texture checker --glb FILE`: every frame names DIR/texture.mtl and carries the same
/// texture coordinates, frame 0's flat layout moved and scaled into the unit square (a similarity
/// of frame 0), conformal on every frame; the checkerboard PNG decodes and is not blank; the .glb
/// is a glTF 2.0 binary with the animation and passes the Khronos validator
void test_deform_texture_glb()
{
  const std::string path = data_dir + "/nefertiti.off";
  const std::string context = "deform --texture checker --glb";
  const Mesh in = read_off(path);
  if(!in.parsed) { RF_CHECK_MSG(in.parsed, "cannot read " + path); return; }
  const std::size_t frames = 4;
  const Run r = run({"deform", path, "--frames", std::to_string(frames), "--epsilon", "0.2", "-o", "deform_glb",
                     "--texture", "checker", "--glb", "deform_glb/deformation.glb"});
  RF_CHECK_MSG(r.exited && r.code == 0, context + ": " + describe(r));
  bool ok = false;
  const Json rep = load_report(tmp("deform_glb/REPORT.json"), context, ok, "deform");
  if(!ok) return;
  RF_CHECK_MSG(str_of(rep, "status") == "OK", context + ": " + str_of(rep, "status") + " " + str_of(rep, "message"));
  RF_CHECK(str_of(rep, "texture") == "checker" && report_checks::is_true(rep, "texture_coordinates"));
  RF_CHECK_MSG(str_of(rep, "material") == "deform_glb/texture.mtl" && str_of(rep, "texture_image") == "deform_glb/texture_checker.png" &&
               str_of(rep, "glb") == "deform_glb/deformation.glb", context + ": the report names the texture files and the .glb");
  RF_CHECK_MSG(r.out.find("wrote deform_glb/deformation.glb") != std::string::npos, context + ": a 'wrote' line for the .glb");
  std::vector<Mesh> meshes;
  for(std::size_t i = 0; i < frames; ++i) {
    char name[64];
    std::snprintf(name, sizeof(name), "deform_glb/frame_%04zu.obj", i);
    const std::string image = visual_checks::check_obj_material(tmp(name), tmp("deform_glb/texture.mtl"), "checker", context);
    RF_CHECK_MSG(image == tmp("deform_glb/texture_checker.png"), context + ": frame " + std::to_string(i) + " names " + image);
    meshes.push_back(read_obj(tmp(name)));
    if(!same_connectivity(in, meshes.back(), context + " " + name)) return;
    RF_CHECK_MSG(meshes.back().uvs == meshes.front().uvs, context + ": frame " + std::to_string(i) + " has other texture coordinates");
    check_conformal_uvs(meshes.back(), context + " frame " + std::to_string(i));
  }
  CGAL::Ricci_flow::Image im;
  visual_checks::check_png(tmp("deform_glb/texture_checker.png"), context, im);
  // frame 0 is flat: its texture coordinates are a similarity of its (x, y)
  const Mesh& f0 = meshes.front();
  double lo = 1e300, hi = 0;
  for(const auto& e : edge_faces(in.faces)) {
    const std::size_t a = e.first.first, b = e.first.second;
    const double ratio = std::hypot(f0.uvs[a][0] - f0.uvs[b][0], f0.uvs[a][1] - f0.uvs[b][1]) / dist(f0.points[a], f0.points[b]);
    lo = (std::min)(lo, ratio);
    hi = (std::max)(hi, ratio);
  }
  RF_CHECK_MSG(hi > 0 && hi - lo <= 1e-9 * hi, context + ": frame 0's texture coordinates are not a similarity of its layout");
  // the .glb: header (magic, version 2, the length), a JSON chunk with the morph targets and the
  // animation, then the validator
  const std::string glb = report_checks::read_all(tmp("deform_glb/deformation.glb"));
  const unsigned char* u = reinterpret_cast<const unsigned char*>(glb.data());
  auto word = [&](std::size_t at) { return std::size_t(u[at]) | std::size_t(u[at + 1]) << 8 | std::size_t(u[at + 2]) << 16 | std::size_t(u[at + 3]) << 24; };
  RF_CHECK_MSG(glb.size() > 28 && glb.compare(0, 4, "glTF") == 0 && word(4) == 2 && word(8) == glb.size(), context + ": not a glTF 2.0 binary");
  if(glb.size() > 28) {
    const std::string json = glb.substr(20, (std::min)(word(12), glb.size() - 20));
    RF_CHECK_MSG(json.find("\"targets\"") != std::string::npos && json.find("\"animations\"") != std::string::npos &&
                 json.find("\"TEXCOORD_0\"") != std::string::npos && json.find("\"image/png\"") != std::string::npos,
                 context + ": the .glb has no morph targets, animation or texture");
  }
  visual_checks::check_glb({tmp("deform_glb/deformation.glb")}, context);
}

/// `v` and `f` lines of an OBJ (texture and normal indices dropped), for the corpus inputs
Mesh read_obj_input(const std::string& path)
{
  Mesh m;
  std::ifstream in(path.c_str());
  if(!in) return m;
  std::string line;
  while(std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    if(!(ls >> key)) continue;
    if(key == "v") {
      P3 p;
      if(!(ls >> p[0] >> p[1] >> p[2])) return m;
      m.points.push_back(p);
    } else if(key == "f") {
      std::vector<std::size_t> f;
      std::string w;
      while(ls >> w) f.push_back(std::size_t(std::strtol(w.c_str(), nullptr, 10) - 1));
      if(f.size() != 3) return m;
      m.faces.push_back(Tri{{f[0], f[1], f[2]}});
    }
  }
  m.parsed = !m.points.empty() && !m.faces.empty();
  return m;
}

/// (corpus) the hemisphere of boundary-first-flattening is a convex metric with a strictly convex
/// boundary: its cap keeps every edge length (the boundary in z = 0, the interior above); the
/// lion head's flowed metric (EPS 0.05) overhangs its base
// ------------------------------------------------------------------------------------------------
// uniformize

const double PI = 3.14159265358979323846;

void write_off(const std::string& path, const std::vector<P3>& points, const std::vector<Tri>& faces)
{
  std::ofstream f(path.c_str());
  f.precision(17);
  f << "OFF\n" << points.size() << " " << faces.size() << " 0\n";
  for(const P3& p : points) f << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(const Tri& t : faces) f << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
}

/// latitude rings of n points, every other ring shifted by half a step, and the two poles: points
/// on the unit sphere, the triangulation their convex hull
void inscribed_sphere(std::size_t rings, std::size_t n, std::vector<P3>& points, std::vector<Tri>& faces)
{
  points.assign(1, P3{{0.0, 0.0, 1.0}});
  for(std::size_t j = 0; j < rings; ++j) {
    const double theta = PI * double(j + 1) / double(rings + 1);
    for(std::size_t i = 0; i < n; ++i) {
      const double phi = 2 * PI * (double(i) + (j % 2 ? 0.5 : 0.0)) / double(n);
      points.push_back(P3{{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)}});
    }
  }
  points.push_back(P3{{0.0, 0.0, -1.0}});
  const std::size_t south = points.size() - 1;
  auto id = [n](std::size_t j, std::size_t i) { return 1 + j * n + i % n; };
  faces.clear();
  for(std::size_t i = 0; i < n; ++i) {
    faces.push_back(Tri{{0, id(0, i), id(0, i + 1)}});
    faces.push_back(Tri{{south, id(rings - 1, i + 1), id(rings - 1, i)}});
  }
  for(std::size_t j = 0; j + 1 < rings; ++j)
    for(std::size_t i = 0; i < n; ++i) {
      if(j % 2 == 0) { // ring j+1 is shifted forward by half a step
        faces.push_back(Tri{{id(j, i), id(j + 1, i), id(j, i + 1)}});
        faces.push_back(Tri{{id(j, i + 1), id(j + 1, i), id(j + 1, i + 1)}});
      } else {         // ring j is shifted
        faces.push_back(Tri{{id(j, i), id(j + 1, i), id(j + 1, i + 1)}});
        faces.push_back(Tri{{id(j, i), id(j + 1, i + 1), id(j, i + 1)}});
      }
    }
}

void torus_of_revolution(double R, double r, std::size_t nu, std::size_t nv, std::vector<P3>& points, std::vector<Tri>& faces)
{
  points.clear();
  faces.clear();
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      const double a = 2 * PI * double(i) / double(nu), b = 2 * PI * double(j) / double(nv);
      points.push_back(P3{{(R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b)}});
    }
  auto id = [&](std::size_t i, std::size_t j) { return (i % nu) * nv + (j % nv); };
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      faces.push_back(Tri{{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      faces.push_back(Tri{{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
}

/// the surface of a 5 x 3 slab of unit cubes with two holes (genus 2), each square two triangles
void two_holed_slab(std::vector<P3>& points, std::vector<Tri>& faces)
{
  const std::vector<std::string> cells = {"#####", "#.#.#", "#####"};
  std::map<std::array<int, 3>, std::size_t> index;
  points.clear();
  faces.clear();
  auto vertex = [&](int x, int y, int z) {
    const std::array<int, 3> key = {{x, y, z}};
    const auto it = index.find(key);
    if(it != index.end()) return it->second;
    index[key] = points.size();
    points.push_back(P3{{double(x), double(y), double(z)}});
    return points.size() - 1;
  };
  const int ny = int(cells.size()), nx = int(cells[0].size());
  auto full = [&](int x, int y, int z) { return z == 0 && y >= 0 && y < ny && x >= 0 && x < nx && cells[std::size_t(y)][std::size_t(x)] == '#'; };
  for(int y = 0; y < ny; ++y)
    for(int x = 0; x < nx; ++x) {
      if(!full(x, y, 0)) continue;
      const int c[3] = {x, y, 0};
      for(int k = 0; k < 3; ++k)
        for(int sg = -1; sg <= 1; sg += 2) {
          int nb[3] = {x, y, 0};
          nb[k] += sg;
          if(full(nb[0], nb[1], nb[2])) continue;
          const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
          auto corner = [&](int da, int db) {
            int g[3];
            g[k] = c[k] + (sg > 0 ? 1 : 0);
            g[k1] = c[k1] + da;
            g[k2] = c[k2] + db;
            return vertex(g[0], g[1], g[2]);
          };
          const std::size_t p00 = corner(0, 0), p10 = corner(1, 0), p11 = corner(1, 1), p01 = corner(0, 1);
          if(sg > 0) { faces.push_back(Tri{{p00, p10, p11}}); faces.push_back(Tri{{p00, p11, p01}}); }
          else { faces.push_back(Tri{{p00, p11, p10}}); faces.push_back(Tri{{p00, p01, p11}}); }
        }
    }
}

/// an OBJ with `v`, `vt` and `f a/ta b/tb c/tc` (1-based)
struct Textured
{
  bool parsed = false;
  std::vector<P3> points;
  std::vector<std::array<double, 2> > uv;
  std::vector<Tri> faces, uv_faces;
};

Textured read_textured_obj(const std::string& path)
{
  Textured m;
  std::ifstream in(path.c_str());
  if(!in) return m;
  std::string line;
  while(std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    if(!(ls >> key) || key[0] == '#') continue;
    if(key == "v") {
      P3 p;
      if(!(ls >> p[0] >> p[1] >> p[2])) return m;
      m.points.push_back(p);
    } else if(key == "vt") {
      std::array<double, 2> t;
      if(!(ls >> t[0] >> t[1])) return m;
      m.uv.push_back(t);
    } else if(key == "f") {
      Tri t, tt;
      for(int k = 0; k < 3; ++k) {
        std::string w;
        if(!(ls >> w)) return m;
        const std::size_t slash = w.find('/');
        if(slash == std::string::npos) return m;
        const long a = std::strtol(w.c_str(), nullptr, 10), b = std::strtol(w.c_str() + slash + 1, nullptr, 10);
        if(a < 1 || b < 1 || std::size_t(a) > m.points.size() || std::size_t(b) > m.uv.size()) return m;
        t[std::size_t(k)] = std::size_t(a - 1);
        tt[std::size_t(k)] = std::size_t(b - 1);
      }
      m.faces.push_back(t);
      m.uv_faces.push_back(tt);
    } else if(key != "mtllib" && key != "usemtl" && key != "o" && key != "g" && key != "s")
      return m;
  }
  m.parsed = true;
  return m;
}

/// the report of uniformize at `path`, with the checks across keys: the command, an output
/// exactly when OK, the genus-1 fields exactly for a torus, the genus-0 ones for a sphere, the
/// hyperbolic ones for genus >= 2
Json load_uniformize_report(const std::string& path, const std::string& context, bool& ok)
{
  const Json j = report_checks::load_report("uniformize", path, context, ok);
  if(!ok) return j;
  RF_CHECK_MSG(str_of(j, "command") == "uniformize", context + ": command " + str_of(j, "command"));
  const bool succeeded = str_of(j, "status") == "OK";
  RF_CHECK_MSG(succeeded == !is_null(j, "output"), context + ": an output exactly when the status is OK");
  if(succeeded) {
    const bool torus = str_of(j, "geometry") == "euclidean", sphere = str_of(j, "geometry") == "spherical",
               hyperbolic = str_of(j, "geometry") == "hyperbolic";
    RF_CHECK_MSG(torus == !is_null(j, "tau") && torus == !is_null(j, "periods") && sphere == !is_null(j, "infinity_vertex") &&
                 hyperbolic == !is_null(j, "hyperbolic_area") && hyperbolic == !is_null(j, "generators") &&
                 hyperbolic == !is_null(j, "boundary_word") && hyperbolic == !is_null(j, "translation_lengths"),
                 context + ": the torus fields exactly for a torus, the sphere fields for a sphere, the hyperbolic ones for genus >= 2");
  }
  return j;
}

double dist2(const std::array<double, 2>& a, const std::array<double, 2>& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

void test_uniformize()
{
  // usage and help
  {
    const Run a = run({"uniformize"});
    RF_CHECK_MSG(a.exited && a.code == 2 && a.err.find("INPUT") != std::string::npos, "uniformize without INPUT: " + describe(a));
    const Run b = run({"uniformize", data_dir + "/nefertiti.off", "--max-seconds", "-1"});
    RF_CHECK_MSG(b.exited && b.code == 2 && b.err.find("--max-seconds") != std::string::npos, "uniformize --max-seconds -1: " + describe(b));
    const Run h = run({"uniformize", "--help"});
    RF_CHECK_MSG(h.exited && h.code == 0 && h.out.find("ricci_flow uniformize") != std::string::npos &&
                 h.out.find("hyperbolic") != std::string::npos && h.out.find("--report") != std::string::npos,
                 "uniformize --help: " + describe(h));
  }
  mkdir(tmp("uni").c_str(), 0777);
  // the sphere: a Moebius image of the inscribed input
  std::vector<P3> sp;
  std::vector<Tri> sf;
  inscribed_sphere(14, 24, sp, sf);
  write_off(tmp("uni/sphere.off"), sp, sf);
  {
    const Run r = run({"uniformize", "uni/sphere.off", "-o", "uni/sphere_map.obj"});
    RF_CHECK_MSG(r.exited && r.code == 0 && r.out.find("wrote") != std::string::npos, "uniformize sphere: " + describe(r));
    bool ok = false;
    const Json rep = load_uniformize_report(tmp("uni/sphere_map_report.json"), "uniformize sphere", ok);
    if(ok)
      RF_CHECK_MSG(str_of(rep, "status") == "OK" && str_of(rep, "geometry") == "spherical" && num_of(rep, "genus") == 0 &&
                   num_of(rep, "inverted_faces") == 0 && num_of(rep, "input_faces_flipped") == 0 && num_of(rep, "max_curvature_error") <= 1e-9,
                   "uniformize sphere: OK, spherical, nothing inverted: " + str_of(rep, "message"));
    const Mesh out = read_obj(tmp("uni/sphere_map.obj"));
    Mesh in;
    in.parsed = true;
    in.points = sp;
    in.faces = sf;
    if(same_connectivity(in, out, "uniformize sphere")) {
      double off = 0;
      std::size_t negative = 0;
      for(const P3& p : out.points) off = (std::max)(off, std::abs(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1));
      for(const Tri& t : out.faces) {
        const P3 &a = out.points[t[0]], &b = out.points[t[1]], &c = out.points[t[2]];
        const double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
        negative += det > 0 ? 0 : 1;
      }
      RF_CHECK_MSG(off <= 1e-14, "uniformize sphere: the OBJ's vertices on the unit sphere, off by " + std::to_string(off));
      RF_CHECK_MSG(negative == 0, "uniformize sphere: " + std::to_string(negative) + " faces not positively oriented on the sphere");
      // cross-ratios |x_i - x_j| |x_k - x_l| / (|x_i - x_k| |x_j - x_l|) of well-separated quadruples
      double worst = 0;
      std::size_t count = 0;
      for(std::size_t i = 0; i < sp.size() && count < 3000; i += 3)
        for(std::size_t j = i + 7; j < sp.size() && count < 3000; j += 11)
          for(std::size_t k = j + 5; k < sp.size() && count < 3000; k += 13)
            for(std::size_t l = k + 3; l < sp.size() && count < 3000; l += 17) {
              const std::size_t q[4] = {i, j, k, l};
              bool separated = true;
              for(int a = 0; a < 4; ++a) for(int b = a + 1; b < 4; ++b) separated = separated && dist(sp[q[a]], sp[q[b]]) > 0.5;
              if(!separated) continue;
              ++count;
              auto cr = [&](const std::vector<P3>& x) { return dist(x[i], x[j]) * dist(x[k], x[l]) / (dist(x[i], x[k]) * dist(x[j], x[l])); };
              worst = (std::max)(worst, std::abs(cr(out.points) - cr(sp)) / cr(sp));
            }
      RF_CHECK_MSG(count >= 1000, "uniformize sphere: only " + std::to_string(count) + " quadruples");
      RF_CHECK_MSG(worst <= 1e-8, "uniformize sphere: cross-ratio error " + std::to_string(worst));
      std::printf("  uniformize sphere (%zu faces): cross-ratio error %.2e over %zu quadruples\n", sf.size(), worst, count);
    }
  }
  // the torus of revolution (2, 1): tau = i sqrt(3)
  std::vector<P3> tp;
  std::vector<Tri> tf;
  torus_of_revolution(2, 1, 60, 30, tp, tf);
  write_off(tmp("uni/torus.off"), tp, tf);
  {
    const Run r = run({"uniformize", "uni/torus.off", "-o", "uni/torus_map.obj", "--report", "uni/torus.json", "--quiet"});
    RF_CHECK_MSG(r.exited && r.code == 0 && r.out.empty(), "uniformize torus: " + describe(r));
    bool ok = false;
    const Json rep = report_checks::load_report("uniformize", tmp("uni/torus.json"), "uniformize torus", ok);
    const Json& tr = member(rep, "tau_reduced");
    const Json& w = member(rep, "periods");
    if(ok && tr.is_array() && w.is_array() && w.size() == 2) {
      const double e = std::hypot(tr[0].get<double>(), tr[1].get<double>() - std::sqrt(3.0)) / std::sqrt(3.0);
      RF_CHECK_MSG(str_of(rep, "geometry") == "euclidean" && num_of(rep, "genus") == 1, "uniformize torus: euclidean, genus 1");
      RF_CHECK_MSG(e <= 0.01, "uniformize torus: tau_reduced off i sqrt(3) by " + std::to_string(e));
      std::printf("  uniformize torus (%zu faces): tau_reduced = %.6f + %.6f i, relative error %.2e\n", tf.size(), tr[0].get<double>(),
                  tr[1].get<double>(), e);
      const std::array<double, 2> w1 = {{w[0][0].get<double>(), w[0][1].get<double>()}}, w2 = {{w[1][0].get<double>(), w[1][1].get<double>()}};
      const Textured out = read_textured_obj(tmp("uni/torus_map.obj"));
      RF_CHECK_MSG(out.parsed && out.points.size() == tp.size() && out.faces == tf && out.uv.size() == 3 * tf.size(),
                   "uniformize torus: the OBJ holds the input's vertices and faces and a vt per corner");
      if(out.parsed && out.faces == tf && out.points.size() == tp.size()) {
        double moved = 0;
        for(std::size_t i = 0; i < tp.size(); ++i) moved = (std::max)(moved, dist(tp[i], out.points[i]));
        RF_CHECK_MSG(moved <= 1e-14, "uniformize torus: v are the input positions");
        // the seams: across every input edge, the vt of its two ends differ by one lattice vector m w1 + n w2
        std::map<Edge, std::vector<std::array<std::array<double, 2>, 2> > > sides; // per edge (a < b): (uv of a, uv of b) per face
        for(std::size_t f = 0; f < out.faces.size(); ++f)
          for(int k = 0; k < 3; ++k) {
            const std::size_t a = out.faces[f][std::size_t(k)], b = out.faces[f][std::size_t((k + 1) % 3)];
            const auto& ua = out.uv[out.uv_faces[f][std::size_t(k)]];
            const auto& ub = out.uv[out.uv_faces[f][std::size_t((k + 1) % 3)]];
            if(a < b) sides[Edge(a, b)].push_back({{ua, ub}});
            else sides[Edge(b, a)].push_back({{ub, ua}});
          }
        const double det = w1[0] * w2[1] - w1[1] * w2[0], size = std::hypot(w1[0], w1[1]);
        double seam = 0, off_lattice = 0;
        std::size_t seams = 0;
        for(const auto& e : sides) {
          if(e.second.size() != 2) { off_lattice = 1; continue; }
          const std::array<double, 2> d0 = {{e.second[1][0][0] - e.second[0][0][0], e.second[1][0][1] - e.second[0][0][1]}};
          const std::array<double, 2> d1 = {{e.second[1][1][0] - e.second[0][1][0], e.second[1][1][1] - e.second[0][1][1]}};
          seam = (std::max)(seam, dist2(d0, d1) / size);
          const double s = (d0[0] * w2[1] - d0[1] * w2[0]) / det, t = (w1[0] * d0[1] - w1[1] * d0[0]) / det;
          off_lattice = (std::max)(off_lattice, (std::abs(s - std::round(s)) + std::abs(t - std::round(t))));
          seams += (std::round(s) != 0 || std::round(t) != 0) ? 1 : 0;
        }
        RF_CHECK_MSG(seam <= 1e-8 && off_lattice <= 1e-8, "uniformize torus: seams " + std::to_string(seam) + ", off the lattice " +
                                                            std::to_string(off_lattice));
        RF_CHECK_MSG(seams > 0, "uniformize torus: the layout is cut (seams)");
      }
    } else
      RF_CHECK_MSG(false, "uniformize torus: tau_reduced and periods in the report");
  }
  // genus 2: the hyperbolic metric, its fundamental domain in the Poincare disk, the generators
  std::vector<P3> gp;
  std::vector<Tri> gf;
  two_holed_slab(gp, gf);
  write_off(tmp("uni/genus2.off"), gp, gf);
  {
    const Run r = run({"uniformize", "uni/genus2.off", "-o", "uni/genus2.obj"});
    RF_CHECK_MSG(r.exited && r.code == 0, "uniformize genus 2: " + describe(r));
    bool ok = false;
    const Json rep = load_uniformize_report(tmp("uni/genus2_report.json"), "uniformize genus 2", ok);
    if(ok) {
      RF_CHECK_MSG(str_of(rep, "status") == "OK" && num_of(rep, "genus") == 2 && str_of(rep, "geometry") == "hyperbolic",
                   "uniformize genus 2: OK, hyperbolic: " + str_of(rep, "message"));
      RF_CHECK_MSG(std::abs(num_of(rep, "hyperbolic_area") - 4 * 3.14159265358979323846) <= 1e-9, "uniformize genus 2: area 4 pi");
      RF_CHECK(num_of(rep, "max_curvature_error") <= 1e-10 && num_of(rep, "relation_error") <= 1e-8 && num_of(rep, "side_length_error") <= 1e-10);
      // the word: 8 letters, each generator once forwards (x) and once backwards (X)
      const std::string word = str_of(rep, "boundary_word");
      std::map<std::string, int> letters;
      std::istringstream in(word);
      for(std::string w; in >> w;) ++letters[w];
      RF_CHECK_MSG(letters.size() == 8 && letters["x1"] == 1 && letters["X1"] == 1 && letters["x4"] == 1 && letters["X4"] == 1,
                   "uniformize genus 2: boundary_word " + word);
      // the generators: SU(1,1) (c = conj b, d = conj a, |a|^2 - |b|^2 = 1), their translation lengths 2 acosh |Re a|
      const Json& g = rep["generators"];
      const Json& tl = rep["translation_lengths"];
      RF_CHECK(g.is_array() && g.size() == 4 && tl.is_array() && tl.size() == 4);
      for(std::size_t j = 0; g.is_array() && j < g.size() && j < tl.size(); ++j) {
        const Json& m = g[j]["matrix"];
        RF_CHECK(g[j]["name"] == "x" + std::to_string(j + 1));
        const double ar = m[0][0], ai = m[0][1], br = m[1][0], bi = m[1][1], cr = m[2][0], ci = m[2][1], dr = m[3][0], di = m[3][1];
        RF_CHECK(cr == br && ci == -bi && dr == ar && di == -ai);
        RF_CHECK(std::abs(ar * ar + ai * ai - br * br - bi * bi - 1) <= 1e-10);
        RF_CHECK(std::abs(double(tl[j]) - 2 * std::acosh(std::abs(ar))) <= 1e-12 && double(tl[j]) > 0.1);
      }
      // the OBJ: the input positions, one vt per input corner inside the unit disk
      const std::string obj = report_checks::read_all(tmp("uni/genus2.obj"));
      std::size_t vt = 0;
      bool inside = true;
      std::istringstream lines(obj);
      for(std::string line; std::getline(lines, line);)
        if(line.compare(0, 3, "vt ") == 0) {
          ++vt;
          std::istringstream p(line.substr(3));
          double x = 2, y = 2;
          p >> x >> y;
          inside = inside && x * x + y * y < 1;
        }
      RF_CHECK_MSG(vt == 3 * gf.size() && inside, "uniformize genus 2: per-corner vt in the Poincare disk");
    }
  }
  // a disk: refused, naming the commands that take it
  {
    const Run r = run({"uniformize", data_dir + "/nefertiti.off", "-o", "uni/nef.obj"});
    RF_CHECK_MSG(r.exited && r.code == 1, "uniformize disk: " + describe(r));
    bool ok = false;
    const Json rep = load_uniformize_report(tmp("uni/nef_report.json"), "uniformize disk", ok);
    if(ok)
      RF_CHECK_MSG(str_of(rep, "status") == "WRONG_TOPOLOGY" && is_null(rep, "geometry") && num_of(rep, "boundaries") == 1 &&
                   str_of(rep, "message").find("ricci_flow disk") != std::string::npos &&
                   str_of(rep, "message").find("ricci_flow cap") != std::string::npos,
                   "uniformize disk: WRONG_TOPOLOGY naming disk and cap: " + str_of(rep, "message"));
    RF_CHECK_MSG(!exists(tmp("uni/nef.obj")), "uniformize disk: no OBJ");
  }
  // batch uniformize over the three closed surfaces
  {
    const Run r = run({"batch", "uniformize", "uni/sphere.off", "uni/torus.off", "uni/genus2.off", "-o", "uni/batch"}, 300);
    RF_CHECK_MSG(r.exited && r.code == 0, "batch uniformize: " + describe(r));
    const std::string csv = report_checks::read_all(tmp("uni/batch/batch.csv"));
    RF_CHECK_MSG(csv.find("geometry,tau_reduced_re,tau_reduced_im,hyperbolic_area") != std::string::npos && csv.find("uni/sphere.off,OK,") != std::string::npos &&
                 csv.find("uni/torus.off,OK,") != std::string::npos && csv.find("uni/genus2.off,OK,") != std::string::npos,
                 "batch uniformize: batch.csv: " + csv);
    RF_CHECK_MSG(exists(tmp("uni/batch/sphere.obj")) && exists(tmp("uni/batch/torus.obj")) && exists(tmp("uni/batch/genus2.obj")),
                 "batch uniformize: the OBJs");
  }
}

void test_corpus_caps()
{
  const std::string hemisphere = ricci_flow_test::corpus_path("disk/bff_hemisphere.obj");
  const Mesh in = read_obj_input(hemisphere);
  RF_CHECK_MSG(in.parsed && in.points.size() == 2051 && in.faces.size() == 4000, "cannot read the corpus mesh " + hemisphere);
  if(in.parsed) {
    const Run r = run({"cap", hemisphere, "-o", "corpus/hemisphere.obj", "--quiet"});
    RF_CHECK_MSG(r.exited && r.code == 0, "cap bff_hemisphere: " + describe(r));
    bool ok = false;
    const Json rep = load_report(tmp("corpus/hemisphere_report.json"), "cap bff_hemisphere", ok);
    if(ok) {
      RF_CHECK_MSG(str_of(rep, "status") == "OK" && num_of(rep, "max_defect") <= 1e-10 && num_of(rep, "input_edges_not_in_cap") == 0,
                   "cap bff_hemisphere: OK, the cap's triangulation is the input's: " + str_of(rep, "message"));
      const Mesh out = read_obj(tmp("corpus/hemisphere.obj"));
      if(same_connectivity(in, out, "cap bff_hemisphere")) {
        check_cap_shape(in, out, "cap bff_hemisphere");
        double max_rel = 0;
        for(const auto& e : edge_faces(in.faces)) {
          const double l0 = dist(in.points[e.first.first], in.points[e.first.second]);
          max_rel = (std::max)(max_rel, std::abs(dist(out.points[e.first.first], out.points[e.first.second]) - l0) / l0);
        }
        RF_CHECK_MSG(max_rel <= 1e-9, "cap bff_hemisphere: max relative edge length error " + std::to_string(max_rel));
        double height = 0;
        for(const P3& p : out.points) height = (std::max)(height, p[2]);
        RF_CHECK_MSG(std::abs(height - num_of(rep, "cap_height")) <= 1e-12 * (1 + height), "cap bff_hemisphere: cap_height is the OBJ's");
      }
    }
  }
  const std::string lion = ricci_flow_test::corpus_path("disk/cgal_lion-head.off");
  const Mesh lm = read_off(lion);
  RF_CHECK_MSG(lm.parsed && lm.points.size() == 8356, "cannot read the corpus mesh " + lion);
  const Run r = run({"cap", lion, "--flow", "-o", "corpus/lion.obj", "--quiet"});
  RF_CHECK_MSG(r.exited && r.code == 1, "cap --flow cgal_lion-head: " + describe(r));
  bool ok = false;
  const Json rep = load_report(tmp("corpus/lion_report.json"), "cap --flow cgal_lion-head", ok);
  if(ok)
    RF_CHECK_MSG(str_of(rep, "status") == "CAP_OVERHANGS" && str_of(rep, "flow_status") == "OK" && num_of(rep, "overhang_vertices") >= 1 &&
                 str_of(rep, "message").find("larger --flow EPS") != std::string::npos && !exists(tmp("corpus/lion.obj")),
                 "cap --flow cgal_lion-head: CAP_OVERHANGS with the advice, no OBJ: " + str_of(rep, "status") + " " + str_of(rep, "message"));
}

} // namespace

int main(int argc, char** argv)
{
  char templ[] = "/tmp/ricci_flow_test_cap_XXXXXX";
  if(mkdtemp(templ) == nullptr) {
    std::fprintf(stderr, "cannot create a temporary directory\n");
    return 1;
  }
  tmp_root = templ;
  std::printf("temporary directory %s\n", tmp_root.c_str());
  report_checks::validator().set_directory(tmp("validated_reports"), tmp_root);
  typedef ricci_flow_test::Section Section;
  const int code = ricci_flow_test::run_sections(argc, argv, {
    Section{"usage", [] { test_usage(); }},
    Section{"paraboloid cap", [] { test_paraboloid(); }},
    Section{"nefertiti refused", [] { test_nefertiti_refused(); }},
    // EPS = 0.05, the default: the cap of the flowed metric overhangs
    Section{"nefertiti overhang", [] { test_nefertiti_overhang(); }},
    Section{"overhanging cap", [] { test_overhanging_cap(); }},
    Section{"nefertiti flow", [] { test_nefertiti_flow("0.2"); }},
    Section{"deform", [] { test_deform("0.2"); }},
    Section{"cap texture", [] { test_cap_texture(); }},
    Section{"deform texture and glb", [] { test_deform_texture_glb(); }},
    Section{"uniformize", [] { test_uniformize(); }},
    Section{"corpus caps", [] { test_corpus_caps(); }, ricci_flow_test::Needs::CORPUS},
  }, [] { report_checks::validate_recorded_reports(); });
  if(code != 1) {
    const std::string cmd = "rm -rf '" + tmp_root + "'";
    if(std::system(cmd.c_str()) != 0) std::printf("could not remove %s\n", tmp_root.c_str());
  } else
    std::printf("outputs kept in %s\n", tmp_root.c_str());
  return code;
}
