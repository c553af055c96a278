// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// disk_corpus_benchmark [MESH_OR_FOLDER ...] [-o OUT.csv] [--methods a,b,...] [--repeat N] [--shard K/N]
//                       [--max-faces N] [--accuracy EPS] [--timeout S] [--dump DIR] [--threads N]
//
// Disk parameterizations, ours and CGAL's, measured in the same run on the same input. For every
// mesh (the files given, or the meshes of the folders given; default ../shared/meshes/disk) and
// every method, a child process is forked that reads the mesh from its file into a fresh
// CGAL::Surface_mesh, runs the method, evaluates the distortion and reports back through a pipe;
// the parent takes the child's peak resident memory from wait4(), so every figure belongs to one
// method alone, the input mesh included.
//
// Methods (all by default, in this order):
//   ricci_flow_circle  CGAL::Ricci_flow::ricci_flow_parameterization(mesh, boundary_condition(CIRCLE)):
//                      the discrete Riemann map onto the disk
//   ricci_flow_free    the same call with the free boundary (boundary lengths kept)
//   ricci_flow_circle_double  the Riemann map with edge_flips(true).symmetric_double(true): intrinsic
//                      flips inside the flow, across the boundary through the symmetric double
//   ricci_flow_circle_flips   the Riemann map with edge_flips(true): interior intrinsic flips only
//   ricci_flow_free_flips     the free boundary with edge_flips(true)
//   cgal_dcm_circle    CGAL Discrete_conformal_map_parameterizer_3 + Circular_border_arc_length_parameterizer_3
//   cgal_lscm          CGAL LSCM_parameterizer_3 (its default border: two fixed vertices)
//   cgal_mvc_circle    CGAL Mean_value_coordinates_parameterizer_3 + Circular_border_arc_length_parameterizer_3
// CGAL's parameterizers run with their default solvers, wrapped only to count the solves.
// Methods for the bit-check (scripts/bitcheck/run.sh; not run by default):
//   ricci_flow_thurston_free, ricci_flow_tangential_free, ricci_flow_inversive_free,
//   ricci_flow_virtual_free   the free boundary with conformal_scheme(THURSTON, TANGENTIAL,
//                      INVERSIVE_DISTANCE, VIRTUAL_RADIUS)
//   ricci_flow_gradient_free  the free boundary by the gradient flow, 200 steps
//   ricci_flow_circle_quad    the Riemann map with precision(QUAD) (nefertiti and mushroom only)
//
// --dump DIR writes, per mesh and method of ours, DIR/MESH.METHOD.txt: the status, every counter
// of Flow_result, and in %a hex floats the final error, u, the final lengths, the corner uv (and
// their binary128 low parts) and the halfedge uv map; two builds whose dumps are equal computed
// the same bits (scripts/bitcheck/compare.py). --threads N limits TBB to N threads.
//
// CSV columns (see README.md): mesh, faces, method, seconds_call, seconds_total, iterations,
// factorizations, final_error, qc_mean, qc_p95, qc_max, flipped_faces, peak_rss_mb, then status,
// seconds_read, seconds_quality, linear_solves, flips, self_folded_flips.

#include <CGAL/Ricci_flow.h>

#include <CLI/CLI.hpp>
#include "benchmark_common.h"
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <signal.h>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace RF = CGAL::Ricci_flow;
using namespace ricci_flow_benchmark;
namespace SMP = CGAL::Surface_mesh_parameterization;

namespace {

const char* const all_methods[] = {"ricci_flow_circle", "ricci_flow_free", "cgal_dcm_circle", "cgal_lscm", "cgal_mvc_circle",
                                   "ricci_flow_circle_double", "ricci_flow_circle_flips", "ricci_flow_free_flips"};
// the bit-check's extra modes (only when named in --methods)
const char* const extra_methods[] = {"ricci_flow_thurston_free", "ricci_flow_tangential_free", "ricci_flow_inversive_free",
                                     "ricci_flow_virtual_free", "ricci_flow_gradient_free", "ricci_flow_circle_quad"};

std::string g_dump_dir;   // --dump: where the children write their dumps ("" = none)
std::size_t g_threads = 0; // --threads: TBB's thread cap in the children (0 = TBB's default)

std::string hex(double x)
{
  char b[64];
  std::snprintf(b, sizeof b, "%a", x);
  return b;
}

// one line "name n v0 v1 ..." in %a
template <class Range, class Of>
void dump_array(std::ofstream& f, const char* name, const Range& v, Of of)
{
  f << name << " " << v.size();
  for(const auto& x : v) f << " " << of(x);
  f << "\n";
}

void dump_run(const std::string& mesh, const std::string& method, const Mesh& m, const RF::Parameterization_result& pr,
              const Mesh::Property_map<HI, K::Point_2>& huv)
{
  std::ofstream f(g_dump_dir + "/" + mesh + "." + method + ".txt");
  const RF::Flow_result& r = pr.flow;
  f << "status " << RF::status_name(pr.status) << "\nflow_status " << RF::status_name(r.status) << "\n";
  f << "iterations " << r.iterations << "\nfactorizations " << r.factorizations << "\nlinear_solves " << r.linear_solves
    << "\nevaluations " << r.evaluations << "\nconjugate_gradient_iterations " << r.conjugate_gradient_iterations
    << "\nflips " << r.flips << "\nself_folded_flips " << r.self_folded_flips << "\nmollified_edges " << r.mollified_edges
    << "\nclamped_edges " << r.clamped_edges << "\nshifted_steps " << r.shifted_steps << "\nwarm_start " << r.warm_start
    << "\nwarm_start_rounds " << r.warm_start_rounds << "\nwarm_start_iterations " << r.warm_start_iterations
    << "\ndouble_iterations " << r.double_iterations << "\ninput_faces_flipped " << pr.input_faces_flipped << "\n";
  f << "max_curvature_error " << hex(r.max_curvature_error) << "\ncircle_radius " << hex(r.circle_radius)
    << "\ninitial_length_deviation " << hex(r.initial_length_deviation) << "\nmollification_delta "
    << hex(r.mollification_delta) << "\n";
  f << "layout_status " << RF::status_name(pr.layout.status) << "\n";
  auto d = [](double x) { return hex(x); };
  auto p2 = [](const std::array<double, 2>& p) { return hex(p[0]) + " " + hex(p[1]); };
  dump_array(f, "u", pr.u, d);
  dump_array(f, "lengths", pr.lengths, d);
  dump_array(f, "corner_uv", pr.corner_uv, p2);
  dump_array(f, "corner_uv_low", pr.corner_uv_low, p2);
  dump_array(f, "input_corner_uv", pr.input_corner_uv, p2);
  dump_array(f, "input_corner_uv_low", pr.input_corner_uv_low, p2);
  std::vector<K::Point_2> uv;
  for(HI h : m.halfedges()) uv.push_back(huv[h]);
  dump_array(f, "halfedge_uv", uv, [](const K::Point_2& p) { return hex(p.x()) + " " + hex(p.y()); });
}

// ---------------------------------------------------------------------------------------------
// Counting CGAL's solves: the parameterizers are templates on their solver traits, so a traits
// class derived from CGAL's default one, hiding linear_solver(), sees every solve. One call of
// linear_solver() is one compute() (factorization or preconditioner set-up) and one solve.

struct Solve_counter
{
  std::size_t solves = 0;
  std::size_t iterations = 0;  // BiCGSTAB iterations, summed
  double max_error = nan_value; // BiCGSTAB's estimated relative residual, maximum over solves
  bool iterative = false;
};
Solve_counter g_counter;

template <class Solver>
void record_solver(Solver&) {}
template <class M, class P>
void record_solver(Eigen::BiCGSTAB<M, P>& s)
{
  g_counter.iterative = true;
  g_counter.iterations += std::size_t(s.iterations());
  const double e = double(s.error());
  g_counter.max_error = std::isnan(g_counter.max_error) ? e : std::max(g_counter.max_error, e);
}

template <class Base>
struct Counting_solver_traits : Base
{
  typedef typename Base::Matrix Matrix;
  typedef typename Base::Vector Vector;
  typedef typename Base::NT NT;
  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D)
  {
    const bool ok = Base::linear_solver(A, B, X, D);
    ++g_counter.solves;
    record_solver(this->solver());
    return ok;
  }
};

// CGAL 5.5's defaults: Fixed_border_parameterizer_3 (DCM, MVC) BiCGSTAB + IncompleteLUT,
// LSCM SimplicialLDLT on the symmetric normal equations
typedef Counting_solver_traits<CGAL::Eigen_solver_traits<
  Eigen::BiCGSTAB<CGAL::Eigen_sparse_matrix<double>::EigenType, Eigen::IncompleteLUT<double> > > > Fixed_border_solver;
typedef Counting_solver_traits<CGAL::Eigen_solver_traits<
  Eigen::SimplicialLDLT<CGAL::Eigen_sparse_symmetric_matrix<double>::EigenType> > > Lscm_solver;

// (the quasi-conformal distortion of a uv map: quasi_conformal_distortion() of benchmark_common.h)

// Checks the distortion measure on maps with known singular values: a planar patch placed in a
// tilted plane of R^3, mapped by similarities (ratio 1), by a stretch of 2 in one direction
// (ratio 2), by a mirror (ratio 1, nothing flipped), and with one vertex dragged across an edge
// (one face flipped). Returns false and prints what failed.
bool check_distortion_measure()
{
  const double e1[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3}, e2[3] = {2.0 / 3, 1.0 / 3, -2.0 / 3}; // orthonormal
  const double xy[5][2] = {{0, 0}, {1, 0}, {0.3, 0.9}, {1.2, 1.1}, {-0.6, 0.7}};
  Mesh m;
  for(const auto& p : xy)
    m.add_vertex(K::Point_3(0.5 + p[0] * e1[0] + p[1] * e2[0], -1 + p[0] * e1[1] + p[1] * e2[1], 2 + p[0] * e1[2] + p[1] * e2[2]));
  m.add_face(VI(0), VI(1), VI(2));
  m.add_face(VI(1), VI(3), VI(2));
  m.add_face(VI(0), VI(2), VI(4));
  bool ok = true;
  auto run = [&](const char* what, auto map, double ratio, std::size_t flipped) {
    std::vector<K::Point_2> uv;
    for(const auto& p : xy) uv.push_back(map(p[0], p[1]));
    const Quality q = quasi_conformal_distortion(m, [&](HI h) { return uv[std::size_t(m.target(h))]; });
    const bool good = q.flipped == flipped && std::abs(q.max - ratio) <= 1e-12 * ratio && std::abs(q.mean - ratio) <= 1e-12 * ratio;
    if(!good) {
      std::cerr << "distortion self-check failed (" << what << "): mean " << q.mean << " max " << q.max << " flipped " << q.flipped
                << ", expected ratio " << ratio << " and " << flipped << " flipped\n";
      ok = false;
    }
  };
  const double c = std::cos(0.7), s = std::sin(0.7);
  run("similarity", [&](double x, double y) { return K::Point_2(3 * (c * x - s * y) + 1, 3 * (s * x + c * y) - 2); }, 1.0, 0);
  run("stretch", [&](double x, double y) { const double u = 2 * (c * x + s * y), v = -s * x + c * y; return K::Point_2(c * u - s * v, s * u + c * v); }, 2.0, 0);
  run("mirror", [&](double x, double y) { return K::Point_2(x, -y); }, 1.0, 0);
  // vertex 4 dragged across edge (0, 2): face (0, 2, 4) flips, the other two keep ratio 1
  run("one flipped face", [&](double x, double y) { return x == -0.6 ? K::Point_2(0.9, 0.2) : K::Point_2(x, y); }, 1.0, 1);
  return ok;
}

// ---------------------------------------------------------------------------------------------
// What a child reports (plain data through a pipe)

struct Run_result
{
  char status[64] = {0};
  std::size_t faces = 0;
  double seconds_read = nan_value, seconds_call = nan_value, seconds_quality = nan_value, seconds_total = nan_value;
  long long iterations = -1, factorizations = -1, linear_solves = -1, flips = -1, self_folded_flips = -1; // -1: not applicable
  double final_error = nan_value;
  int has_quality = 0;
  double qc_mean = nan_value, qc_p95 = nan_value, qc_max = nan_value;
  long long flipped = -1;
  int skipped = 0; // 1: more faces than --max-faces, 2: unreadable
};

Run_result run_method(const std::string& path, const std::string& method, std::size_t max_faces, double accuracy)
{
  Run_result r;
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> threads;
  if(g_threads != 0) threads.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, g_threads));
#endif
  if(method == "ricci_flow_circle_quad" && path.find("nefertiti") == std::string::npos &&
     path.find("mushroom") == std::string::npos) {
    set_status(r, "NOT_RUN"); r.skipped = 3; // binary128 is 200 times slower: the two small disks only
    return r;
  }
  const double t0 = now();
  Mesh m;
  std::string detail;
  if(!read_mesh(path, m, detail)) { set_status(r, "READ_FAILED"); r.skipped = 2; return r; }
  r.faces = m.number_of_faces();
  r.seconds_read = now() - t0;
  if(max_faces != 0 && r.faces > max_faces) { set_status(r, "SKIPPED"); r.skipped = 1; return r; }

  if(method.compare(0, 10, "ricci_flow") == 0) {
    const bool free_boundary = method == "ricci_flow_free" || method == "ricci_flow_free_flips";
    const RF::Boundary_condition bc = free_boundary ? RF::Boundary_condition::FREE : RF::Boundary_condition::CIRCLE;
    const bool doubled = method == "ricci_flow_circle_double"; // intrinsic flips, across the boundary too
    const bool flips = doubled || method == "ricci_flow_circle_flips" || method == "ricci_flow_free_flips";
    const bool free_extra = method.size() > 5 && method.compare(method.size() - 5, 5, "_free") == 0 && method != "ricci_flow_free";
    const RF::Conformal_scheme scheme =
      method == "ricci_flow_thurston_free" ? RF::Conformal_scheme::THURSTON
      : method == "ricci_flow_tangential_free" ? RF::Conformal_scheme::TANGENTIAL
      : method == "ricci_flow_inversive_free" ? RF::Conformal_scheme::INVERSIVE_DISTANCE
      : method == "ricci_flow_virtual_free" ? RF::Conformal_scheme::VIRTUAL_RADIUS : RF::Conformal_scheme::VERTEX_SCALING;
    const bool gradient = method == "ricci_flow_gradient_free";
    const RF::Precision precision = method == "ricci_flow_circle_quad" ? RF::Precision::QUAD : RF::Precision::DOUBLE;
    auto huv = m.add_property_map<HI, K::Point_2>("h:uv", K::Point_2(0, 0)).first;
    const double s0 = now();
    const RF::Parameterization_result pr = RF::ricci_flow_parameterization(
      m, RF::parameters::boundary_condition(free_extra ? RF::Boundary_condition::FREE : bc)
           .accuracy(accuracy).halfedge_uv_map(huv).edge_flips(flips).symmetric_double(doubled)
           .conformal_scheme(scheme).precision(precision)
           .flow_method(gradient ? RF::Flow_method::GRADIENT_FLOW : RF::Flow_method::NEWTON)
           .number_of_iterations(std::size_t(gradient ? 200 : 0)));
    r.seconds_call = now() - s0;
    if(!g_dump_dir.empty()) dump_run(basename_of(path), method, m, pr, huv);
    set_status(r, RF::status_name(pr.status));
    r.iterations = (long long)pr.flow.iterations;
    r.factorizations = (long long)pr.flow.factorizations;
    r.linear_solves = (long long)pr.flow.linear_solves;
    r.flips = (long long)pr.flow.flips;
    r.self_folded_flips = (long long)pr.flow.self_folded_flips;
    r.final_error = pr.flow.max_curvature_error;
    const double q0 = now();
    if(pr) {
      const Quality q = quasi_conformal_distortion(m, [&](HI h) { return huv[h]; });
      r.has_quality = 1; r.qc_mean = q.mean; r.qc_p95 = q.p95; r.qc_max = q.max; r.flipped = (long long)q.flipped;
    }
    r.seconds_quality = now() - q0;
  } else {
    HI bhd;
    for(HI h : m.halfedges()) if(m.is_border(h)) { bhd = h; break; }
    auto uvmap = m.add_property_map<VI, K::Point_2>("v:uv", K::Point_2(0, 0)).first;
    typedef SMP::Circular_border_arc_length_parameterizer_3<Mesh> Border;
    g_counter = Solve_counter();
    SMP::Error_code e = SMP::ERROR_EMPTY_MESH;
    const double s0 = now();
    if(method == "cgal_dcm_circle")
      e = SMP::parameterize(m, SMP::Discrete_conformal_map_parameterizer_3<Mesh, Border, Fixed_border_solver>(), bhd, uvmap);
    else if(method == "cgal_lscm")
      e = SMP::parameterize(m, SMP::LSCM_parameterizer_3<Mesh, SMP::Two_vertices_parameterizer_3<Mesh>, Lscm_solver>(), bhd, uvmap);
    else if(method == "cgal_mvc_circle")
      e = SMP::parameterize(m, SMP::Mean_value_coordinates_parameterizer_3<Mesh, Border, Fixed_border_solver>(), bhd, uvmap);
    r.seconds_call = now() - s0;
    set_status(r, e == SMP::OK ? std::string("OK") : "CGAL_ERROR_" + std::to_string(int(e)));
    r.factorizations = (long long)g_counter.solves;
    r.linear_solves = (long long)g_counter.solves;
    if(g_counter.iterative) { r.iterations = (long long)g_counter.iterations; r.final_error = g_counter.max_error; }
    const double q0 = now();
    if(e == SMP::OK) {
      const Quality q = quasi_conformal_distortion(m, [&](HI h) { return uvmap[m.target(h)]; });
      r.has_quality = 1; r.qc_mean = q.mean; r.qc_p95 = q.p95; r.qc_max = q.max; r.flipped = (long long)q.flipped;
    }
    r.seconds_quality = now() - q0;
  }
  r.seconds_total = r.seconds_read + r.seconds_call + r.seconds_quality;
  return r;
}

struct Row
{
  std::string mesh, method;
  Run_result r;
  double peak_mb = nan_value;
};

std::string csv_line(const Row& w)
{
  const Run_result& r = w.r;
  std::string s = w.mesh + "," + std::to_string(r.faces) + "," + w.method + "," + fmt("%.6f", r.seconds_call) + "," +
                  fmt("%.6f", r.seconds_total) + "," + fmt_count(r.iterations) + "," + fmt_count(r.factorizations) + "," +
                  fmt("%.3e", r.final_error) + "," + fmt("%.6f", r.qc_mean) + "," + fmt("%.6f", r.qc_p95) + "," +
                  fmt("%.6g", r.qc_max) + "," + fmt_count(r.flipped) + "," + fmt("%.1f", w.peak_mb) + "," + r.status + "," +
                  fmt("%.6f", r.seconds_read) + "," + fmt("%.6f", r.seconds_quality) + "," + fmt_count(r.linear_solves) + "," +
                  fmt_count(r.flips) + "," + fmt_count(r.self_folded_flips);
  return s;
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> inputs, methods;
  std::string out = "benchmark_disk.csv", shard;
  std::size_t repeat = 1, max_faces = 0;
  double accuracy = 1e-10;
  unsigned timeout = 0;
  CLI::App app("disk_corpus_benchmark: the Ricci_flow disk maps and CGAL's parameterizers on every mesh of the\n"
               "folders given (default ../shared/meshes/disk), in the same run; one CSV row per mesh and method",
               "disk_corpus_benchmark");
  app.add_option("MESH_OR_FOLDER", inputs, "mesh files and folders (their mesh files, sorted)");
  app.add_option("-o", out, "the CSV file (default benchmark_disk.csv)")->type_name("OUT.csv");
  std::string all_names;
  for(const char* m : all_methods) all_names += std::string(all_names.empty() ? "" : ",") + m;
  std::vector<std::string> known(std::begin(all_methods), std::end(all_methods));
  known.insert(known.end(), std::begin(extra_methods), std::end(extra_methods));
  std::string extra_names;
  for(const char* m : extra_methods) extra_names += std::string(extra_names.empty() ? "" : ",") + m;
  app.add_option("--methods", methods, "comma-separated methods (default all): " + all_names + "; for the bit-check also " + extra_names)
    ->delimiter(',')->check(CLI::IsMember(known))
    ->type_name("a,b,...");
  auto positive_integer = CLI::Validator(
    [](std::string& v) {
      if(v.empty() || v.size() > 18 || v.find_first_not_of("0123456789") != std::string::npos || std::stoull(v) == 0)
        return "needs a positive integer, got '" + v + "'";
      return std::string();
    }, "N", "positive integer");
  auto non_negative_integer = CLI::Validator(
    [](std::string& v) {
      if(v.empty() || v.size() > 18 || v.find_first_not_of("0123456789") != std::string::npos)
        return "needs a non-negative integer, got '" + v + "'";
      return std::string();
    }, "N", "non-negative integer");
  auto positive_number = CLI::Validator(
    [](std::string& v) {
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if(v.empty() || end == v.c_str() || *end != '\0' || !std::isfinite(x) || !(x > 0))
        return "needs a positive finite number, got '" + v + "'";
      return std::string();
    }, "X", "positive number");
  app.add_option("--repeat", repeat, "runs per mesh and method; the CSV keeps the minimum of each time column and the largest peak memory (default 1)")->check(positive_integer);
  app.add_option("--max-faces", max_faces, "skip meshes with more faces (default 0: none)")->check(non_negative_integer);
  app.add_option("--accuracy", accuracy, "max |k - k_target| of the Ricci flows (default 1e-10)")->check(positive_number);
  app.add_option("--timeout", timeout, "seconds per run, 0 for none (default 0)")->check(non_negative_integer);
  app.add_option("--dump", g_dump_dir, "write every Ricci_flow run's counters and final arrays (hex floats) to DIR/MESH.METHOD.txt")
    ->type_name("DIR");
  app.add_option("--threads", g_threads, "TBB threads of each run (default 0: TBB's default)")->check(non_negative_integer);
  app.add_option("--shard", shard, "run the K-th of N shards: every N-th mesh of the sorted list from the K-th "
                                   "(default: the Slurm array task, SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT, where set)")
    ->type_name("K/N");
  try {
    app.parse(argc, argv);
  } catch(const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch(const CLI::ParseError& e) {
    std::cerr << "disk_corpus_benchmark: " << e.what() << "\nsee 'disk_corpus_benchmark --help'\n";
    return 2;
  }
  std::size_t shard_k = 1, shard_n = 1;
  if(!parse_shard(shard, "disk_corpus_benchmark", shard_k, shard_n)) return 2;
  if(methods.empty()) methods.assign(std::begin(all_methods), std::end(all_methods));
  if(inputs.empty()) inputs.push_back("../shared/meshes/disk");

  std::vector<std::string> files;
  if(!list_mesh_files(inputs, shard_k, shard_n, files)) return 2;
  if(!check_distortion_measure()) return 1;
  std::cerr << "distortion measure self-check passed\n";

  std::ofstream csv(out);
  if(!csv) { std::cerr << "cannot write " << out << "\n"; return 2; }
  csv << "mesh,faces,method,seconds_call,seconds_total,iterations,factorizations,final_error,qc_mean,qc_p95,qc_max,"
         "flipped_faces,peak_rss_mb,status,seconds_read,seconds_quality,linear_solves,flips,self_folded_flips\n";
  csv.flush();

  // the memory a child has before it does anything (the forked image of this process)
  {
    double base = 0;
    const pid_t pid = fork();
    if(pid == 0) _exit(0);
    int ws = 0;
    rusage ru;
    if(pid > 0 && wait4(pid, &ws, 0, &ru) == pid) base = double(ru.ru_maxrss) / 1024.0;
    std::cerr << "baseline peak RSS of an idle child: " << fmt("%.1f", base) << " MB; accuracy " << accuracy << "; "
              << files.size() << " meshes x " << methods.size() << " methods x " << repeat << " repeats\n";
  }

  std::vector<Row> rows;
  const std::size_t total_runs = files.size() * methods.size();
  std::size_t run_index = 0;
  for(const std::string& path : files) {
    const std::string name = basename_of(path);
    bool skip_mesh = false;
    for(const std::string& method : methods) {
      ++run_index;
      if(skip_mesh) continue;
      Row row;
      row.mesh = name;
      row.method = method;
      for(std::size_t k = 0; k < repeat; ++k) {
        double peak = 0;
        const Run_result r = run_in_child<Run_result>([&] { return run_method(path, method, max_faces, accuracy); }, method, timeout, peak);
        if(k == 0) { row.r = r; row.peak_mb = peak; }
        else {
          // minimum times over the repeats, largest peak; the rest is deterministic
          row.r.seconds_call = std::min(row.r.seconds_call, r.seconds_call);
          row.r.seconds_total = std::min(row.r.seconds_total, r.seconds_total);
          row.r.seconds_read = std::min(row.r.seconds_read, r.seconds_read);
          row.r.seconds_quality = std::min(row.r.seconds_quality, r.seconds_quality);
          row.peak_mb = std::max(row.peak_mb, peak);
        }
        if(r.skipped) break;
      }
      if(row.r.skipped == 3) continue; // the method does not run on this mesh
      if(row.r.skipped) {
        std::cerr << "[" << run_index << "/" << total_runs << "] " << name << ": "
                  << (row.r.skipped == 1 ? "skipped (" + std::to_string(row.r.faces) + " faces > --max-faces)" : std::string("cannot read"))
                  << "\n";
        skip_mesh = true;
        continue;
      }
      const Run_result& r = row.r;
      char line[512];
      std::snprintf(line, sizeof line,
                    "[%zu/%zu] %s (%zu faces) %s: %s, call %.3f s, total %.3f s, it %s, fact %s, err %s, qc %s/%s/%s, flipped %s, peak %.0f MB",
                    run_index, total_runs, name.c_str(), r.faces, method.c_str(), r.status, r.seconds_call, r.seconds_total,
                    fmt_count(r.iterations).c_str(), fmt_count(r.factorizations).c_str(), fmt("%.1e", r.final_error).c_str(),
                    fmt("%.4f", r.qc_mean).c_str(), fmt("%.4f", r.qc_p95).c_str(), fmt("%.3g", r.qc_max).c_str(),
                    fmt_count(r.flipped).c_str(), row.peak_mb);
      std::cerr << line << std::endl;
      csv << csv_line(row) << "\n";
      csv.flush();
      rows.push_back(row);
    }
  }

  // summary
  std::printf("\n%-26s %9s %-24s %-22s %9s %9s %4s %4s %9s %9s %9s %9s %7s %8s %6s\n", "mesh", "faces", "method", "status",
              "call_s", "total_s", "it", "fact", "error", "qc_mean", "qc_p95", "qc_max", "flipped", "rss_MB", "flips");
  for(const Row& w : rows) {
    const Run_result& r = w.r;
    std::printf("%-26s %9zu %-24s %-22s %9.3f %9.3f %4s %4s %9s %9s %9s %9s %7s %8.0f %6s\n", w.mesh.c_str(), r.faces, w.method.c_str(),
                r.status, r.seconds_call, r.seconds_total, fmt_count(r.iterations).c_str(), fmt_count(r.factorizations).c_str(),
                fmt("%.1e", r.final_error).c_str(), fmt("%.4f", r.qc_mean).c_str(), fmt("%.4f", r.qc_p95).c_str(),
                fmt("%.4g", r.qc_max).c_str(), fmt_count(r.flipped).c_str(), w.peak_mb, fmt_count(r.flips).c_str());
  }
  // ratios of our seconds_call to cgal_dcm_circle's, per mesh
  std::map<std::string, std::map<std::string, const Row*> > by_mesh;
  std::vector<std::string> order;
  for(const Row& w : rows) {
    if(by_mesh.find(w.mesh) == by_mesh.end()) order.push_back(w.mesh);
    by_mesh[w.mesh][w.method] = &w;
  }
  std::printf("\nseconds_call / cgal_dcm_circle seconds_call (same run; status in brackets when not OK)\n");
  std::printf("%-26s %9s %12s %22s %22s %26s %24s %22s\n", "mesh", "faces", "dcm_call_s", "ricci_flow_circle", "ricci_flow_free",
              "ricci_flow_circle_double", "ricci_flow_circle_flips", "ricci_flow_free_flips");
  for(const std::string& mesh : order) {
    const auto& mm = by_mesh[mesh];
    auto dcm = mm.find("cgal_dcm_circle");
    if(dcm == mm.end() || std::string(dcm->second->r.status) != "OK") continue;
    const double base = dcm->second->r.seconds_call;
    std::string cells[5];
    const char* ours[5] = {"ricci_flow_circle", "ricci_flow_free", "ricci_flow_circle_double", "ricci_flow_circle_flips", "ricci_flow_free_flips"};
    for(int k = 0; k < 5; ++k) {
      auto it = mm.find(ours[k]);
      if(it == mm.end()) { cells[k] = "-"; continue; }
      char b[96];
      std::snprintf(b, sizeof b, "%.3f", it->second->r.seconds_call / base);
      cells[k] = b;
      if(std::string(it->second->r.status) != "OK") cells[k] += std::string(" [") + it->second->r.status + "]";
    }
    std::printf("%-26s %9zu %12.3f %22s %22s %26s %24s %22s\n", mesh.c_str(), dcm->second->r.faces, base, cells[0].c_str(), cells[1].c_str(),
                cells[2].c_str(), cells[3].c_str(), cells[4].c_str());
  }
  std::printf("\nwrote %s\n", out.c_str());
  return 0;
}
