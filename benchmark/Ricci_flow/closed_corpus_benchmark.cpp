// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// closed_corpus_benchmark [MESH_OR_FOLDER ...] [-o OUT.csv] [--methods a,b,...] [--repeat N] [--shard K/N]
//                         [--max-faces N] [--accuracy EPS] [--timeout S] [--threads N]
//
// Closed surfaces: the sphere and the flat torus, and a sparse factorization of the same mesh's
// cotangent Laplacian as the peer, measured in the same run on the same input. For every mesh (the
// files given, or the meshes of the folders given; default ../shared/meshes/genus0, genus1,
// genus2plus and large) and every method that applies to its topology, a child process is forked
// that reads the mesh from its file into a fresh CGAL::Surface_mesh, computes its topology, runs
// the method and reports back through a pipe; the parent takes the child's peak resident memory
// from wait4(), so every figure belongs to one method alone, the input mesh included (the
// mechanism of disk_corpus_benchmark). Meshes with a boundary are skipped (not closed).
//
// Methods (all by default, in this order; each runs on the meshes of its genus only):
//   ricci_flow_sphere   genus 0: CGAL::Ricci_flow::uniformize_sphere(mesh, sphere_map,
//                       parameters::edge_flips(true).accuracy(EPS)) (the mesh-level function, which
//                       passes the input 3D points for the principal-axes rotation)
//   ricci_flow_torus    genus 1: CGAL::Ricci_flow::uniformize_torus(mesh, halfedge_uv_map,
//                       parameters::edge_flips(true).accuracy(EPS)); quasi-conformal distortion of the
//                       fundamental domain
//   ricci_flow_hyperbolic  genus >= 2: no flow (the hyperbolic flow is not in this version; status
//                       WRONG_TOPOLOGY); the greedy homotopy basis (compute_homotopy_basis, input
//                       lengths) and the canonical system (compute_canonical_system) are computed and
//                       timed
//   cholmod_cotan_factorization (eigen_cotan_factorization when CHOLMOD is not compiled in)
//                       every genus: the cotangent Laplacian of the input mesh (3D cotangent weights),
//                       one vertex pinned (its diagonal entry increased by the mean diagonal entry: a
//                       closed surface's Laplacian is singular), one symbolic analysis + one numeric
//                       factorization (CHOLMOD supernodal LL^T, or Eigen SimplicialLDLT with AMD);
//                       then, untimed, one solve whose relative residual is the final_error
//
// CSV columns (see README.md): those of disk_corpus_benchmark (mesh, faces, method, seconds_call,
// seconds_total, iterations, factorizations, final_error, qc_mean, qc_p95, qc_max, flipped_faces,
// peak_rss_mb, status, seconds_read, seconds_quality, linear_solves, flips, self_folded_flips), then
// vertices, genus, euler_characteristic, boundary_loops, geometry, tau_re, tau_im, tau_reduced_re,
// tau_reduced_im, seam_error, inverted_faces, covering_degree, input_faces_flipped,
// infinity_attempts, seconds_canonical, note.

#include <CGAL/Ricci_flow.h>

#include <CLI/CLI.hpp>
#include "benchmark_common.h"
#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#ifdef CGAL_RICCI_FLOW_USE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <signal.h>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace RF = CGAL::Ricci_flow;
using namespace ricci_flow_benchmark;

namespace {

#ifdef CGAL_RICCI_FLOW_USE_CHOLMOD
const char* const factorization_method = "cholmod_cotan_factorization";
#else
const char* const factorization_method = "eigen_cotan_factorization";
#endif
const char* const all_methods[] = {"ricci_flow_sphere", "ricci_flow_torus", "ricci_flow_hyperbolic", factorization_method};

std::size_t g_threads = 0; // --threads: TBB's thread cap in the children (0 = TBB's default)

// ---------------------------------------------------------------------------------------------
// What a child reports (plain data through a pipe)

struct Run_result
{
  char status[64] = {0};
  char note[96] = {0};
  std::size_t faces = 0, vertices = 0;
  double seconds_read = nan_value, seconds_call = nan_value, seconds_quality = nan_value, seconds_total = nan_value;
  long long iterations = -1, factorizations = -1, linear_solves = -1, flips = -1, self_folded_flips = -1; // -1: not applicable
  double final_error = nan_value;
  int has_quality = 0;
  double qc_mean = nan_value, qc_p95 = nan_value, qc_max = nan_value;
  long long flipped = -1;
  int skipped = 0; // 1: more faces than --max-faces, 2: unreadable, 3: the method does not apply, 4: not closed
  // topology (filled whenever the mesh was read)
  int has_topology = 0;
  int genus = -1;
  long euler_characteristic = 0;
  long long boundary_loops = -1;
  // closed-surface results
  char geometry[16] = {0};
  double tau_re = nan_value, tau_im = nan_value, tau_reduced_re = nan_value, tau_reduced_im = nan_value, seam_error = nan_value;
  long long inverted_faces = -1, input_faces_flipped = -1, infinity_attempts = -1;
  double covering_degree = nan_value;
  double seconds_canonical = nan_value;
};

bool applies(const std::string& method, int genus)
{
  if(method == "ricci_flow_sphere") return genus == 0;
  if(method == "ricci_flow_torus") return genus == 1;
  if(method == "ricci_flow_hyperbolic") return genus >= 2;
  return true; // the factorization
}

// The cotangent Laplacian of m (3D cotangent weights, lower triangle), vertex 0 pinned; one
// analysis + one factorization timed in seconds_call, then one solve (untimed) for the residual.
void run_factorization(const Mesh& m, Run_result& r)
{
  typedef Eigen::SparseMatrix<double, Eigen::ColMajor, int> Matrix;
  const int n = int(m.number_of_vertices());
  std::vector<Eigen::Triplet<double, int> > t;
  t.reserve(m.number_of_faces() * 9);
  for(Mesh::Face_index f : m.faces()) {
    const HI h0 = m.halfedge(f);
    HI h = h0;
    do {
      // the corner at target(next(h)) is opposite the edge of h
      const VI a = m.source(h), b = m.target(h), c = m.target(m.next(h));
      const K::Vector_3 u = m.point(a) - m.point(c), v = m.point(b) - m.point(c);
      const double cr = std::sqrt(CGAL::cross_product(u, v).squared_length());
      const double w = cr > 0 ? 0.5 * (u * v) / cr : 0.0;
      const int i = int(std::size_t(a)), j = int(std::size_t(b));
      t.emplace_back(i, i, w);
      t.emplace_back(j, j, w);
      t.emplace_back((std::max)(i, j), (std::min)(i, j), -w);
      h = m.next(h);
    } while(h != h0);
  }
  Matrix L(n, n);
  L.setFromTriplets(t.begin(), t.end());
  double trace = 0;
  for(int i = 0; i < n; ++i) trace += L.coeff(i, i);
  L.coeffRef(0, 0) += trace / double(n > 0 ? n : 1);
  L.makeCompressed();
  std::vector<Eigen::Triplet<double, int> >().swap(t);
  Eigen::VectorXd b(n), x;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> U(-1, 1);
  for(int i = 0; i < n; ++i) b[i] = U(rng);
#ifdef CGAL_RICCI_FLOW_USE_CHOLMOD
  Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower> solver;
  solver.cholmod().print = 0;
#else
  Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Eigen::AMDOrdering<int> > solver;
#endif
  const double s0 = now();
  solver.analyzePattern(L);
  bool ok = solver.info() == Eigen::Success;
  if(ok) {
    solver.factorize(L);
    ok = solver.info() == Eigen::Success;
  }
  r.seconds_call = now() - s0;
  r.factorizations = 1;
  if(!ok) { set_status(r, "NOT_POSITIVE_DEFINITE"); return; }
  x = solver.solve(b);
  r.linear_solves = 1;
  // the full symmetric matrix times x
  const Eigen::VectorXd Lx = L.selfadjointView<Eigen::Lower>() * x;
  r.final_error = (Lx - b).norm() / b.norm();
  set_status(r, x.allFinite() ? "OK" : "SOLVE_FAILED");
}

Run_result run_method(const std::string& path, const std::string& method, std::size_t max_faces, double accuracy)
{
  Run_result r;
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> threads;
  if(g_threads != 0) threads.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, g_threads));
#endif
  const double t0 = now();
  Mesh m;
  std::string detail;
  if(!read_mesh(path, m, detail)) { set_status(r, "READ_FAILED"); set_text(r.note, sizeof r.note, detail); r.skipped = 2; return r; }
  r.faces = m.number_of_faces();
  r.vertices = m.number_of_vertices();
  r.seconds_read = now() - t0;
  if(max_faces != 0 && r.faces > max_faces) { set_status(r, "SKIPPED"); r.skipped = 1; return r; }
  // the topology (the package's input checks; not timed in seconds_call)
  RF::Surface_topology topo;
  const RF::Status ts = RF::surface_topology(m, topo);
  if(ts != RF::Status::OK) { set_status(r, RF::status_name(ts)); r.skipped = 2; return r; }
  r.has_topology = 1;
  r.genus = topo.genus;
  r.euler_characteristic = topo.euler_characteristic;
  r.boundary_loops = (long long)topo.boundary_loops;
  if(topo.boundary_loops != 0) { set_status(r, "NOT_CLOSED"); r.skipped = 4; return r; }
  if(!applies(method, topo.genus)) { set_status(r, "NOT_RUN"); r.skipped = 3; return r; }
  set_text(r.geometry, sizeof r.geometry, topo.genus == 0 ? "spherical" : topo.genus == 1 ? "euclidean" : "hyperbolic");

  if(method == "ricci_flow_sphere") {
    auto sphere = m.add_property_map<VI, K::Point_3>("v:sphere", K::Point_3(0, 0, 0)).first;
    const double s0 = now();
    const RF::Sphere_uniformization_result rs = RF::uniformize_sphere(m, sphere, RF::parameters::edge_flips(true).accuracy(accuracy));
    r.seconds_call = now() - s0;
    set_status(r, RF::status_name(rs.status));
    r.iterations = (long long)rs.flow.iterations;
    r.factorizations = (long long)rs.flow.factorizations;
    r.linear_solves = (long long)rs.flow.linear_solves;
    r.flips = (long long)rs.flow.flips;
    r.self_folded_flips = (long long)rs.flow.self_folded_flips;
    r.final_error = rs.flow.max_curvature_error;
    r.infinity_attempts = (long long)rs.infinity_attempts;
    if(rs || rs.status == RF::Status::LAYOUT_NOT_INJECTIVE) { // the result holds the map
      r.inverted_faces = (long long)rs.inverted_faces;
      r.covering_degree = rs.covering_degree;
      r.input_faces_flipped = (long long)rs.input_faces_flipped;
    }
    if(!rs) set_text(r.note, sizeof r.note, rs.message);
  } else if(method == "ricci_flow_torus") {
    auto huv = m.add_property_map<HI, K::Point_2>("h:uv", K::Point_2(0, 0)).first;
    const double s0 = now();
    const RF::Torus_uniformization_result rt = RF::uniformize_torus(m, huv, RF::parameters::edge_flips(true).accuracy(accuracy));
    r.seconds_call = now() - s0;
    set_status(r, RF::status_name(rt.status));
    r.iterations = (long long)rt.flow.iterations;
    r.factorizations = (long long)rt.flow.factorizations;
    r.linear_solves = (long long)rt.flow.linear_solves;
    r.flips = (long long)rt.flow.flips;
    r.self_folded_flips = (long long)rt.flow.self_folded_flips;
    r.final_error = rt.flow.max_curvature_error;
    if(!rt) set_text(r.note, sizeof r.note, rt.message);
    const double q0 = now();
    if(rt) {
      r.tau_re = rt.tau.real(); r.tau_im = rt.tau.imag();
      r.tau_reduced_re = rt.tau_reduced.real(); r.tau_reduced_im = rt.tau_reduced.imag();
      r.seam_error = rt.seam_error;
      r.input_faces_flipped = (long long)rt.input_faces_flipped;
      const Quality q = quasi_conformal_distortion(m, [&](HI h) { return huv[h]; });
      r.has_quality = 1; r.qc_mean = q.mean; r.qc_p95 = q.p95; r.qc_max = q.max; r.flipped = (long long)q.flipped;
    }
    r.seconds_quality = now() - q0;
  } else if(method == "ricci_flow_hyperbolic") {
    set_status(r, RF::status_name(RF::Status::WRONG_TOPOLOGY));
    set_text(r.note, sizeof r.note, "genus >= 2 needs the hyperbolic flow: not in this version");
    // the canonical system of loops, in the input metric
    RF::Intrinsic_triangulation itr;
    RF::Mesh_correspondence<Mesh> correspondence;
    if(RF::make_intrinsic_triangulation(m, itr, correspondence)) {
      const double c0 = now();
      RF::Homotopy_basis basis;
      RF::Canonical_system canon;
      RF::Status s = RF::compute_homotopy_basis(itr, itr.lengths(), 0, basis);
      if(s == RF::Status::OK) s = RF::compute_canonical_system(itr, basis, canon);
      r.seconds_canonical = now() - c0;
      if(s != RF::Status::OK) set_text(r.note, sizeof r.note, std::string("canonical system: ") + RF::status_name(s));
    }
  } else {
    run_factorization(m, r);
  }
  // everything the child did: the read, the topology, the call, the distortion, the assembly
  r.seconds_total = now() - t0;
  return r;
}

// a CSV cell: quoted when it holds a comma or a quote
std::string csv_text(const std::string& s)
{
  if(s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for(char c : s) { if(c == '"') q += '"'; q += (c == '\n' ? ' ' : c); }
  return q + "\"";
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
  s += "," + std::to_string(r.vertices) + "," + (r.has_topology ? std::to_string(r.genus) : std::string()) + "," +
       (r.has_topology ? std::to_string(r.euler_characteristic) : std::string()) + "," + fmt_count(r.boundary_loops) + "," +
       r.geometry + "," + fmt("%.12g", r.tau_re) + "," + fmt("%.12g", r.tau_im) + "," + fmt("%.12g", r.tau_reduced_re) + "," +
       fmt("%.12g", r.tau_reduced_im) + "," + fmt("%.3e", r.seam_error) + "," + fmt_count(r.inverted_faces) + "," +
       fmt("%.12f", r.covering_degree) + "," + fmt_count(r.input_faces_flipped) + "," + fmt_count(r.infinity_attempts) + "," +
       fmt("%.6f", r.seconds_canonical) + "," + csv_text(r.note);
  return s;
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> inputs, methods;
  std::string out = "benchmark_closed.csv", shard;
  std::size_t repeat = 1, max_faces = 0;
  double accuracy = 1e-10;
  unsigned timeout = 0;
  CLI::App app("closed_corpus_benchmark: the Ricci_flow sphere and torus uniformizations and a cotangent-Laplacian\n"
               "factorization on every closed mesh of the folders given (default ../shared/meshes/genus0, genus1,\n"
               "genus2plus, large), in the same run; one CSV row per mesh and method",
               "closed_corpus_benchmark");
  app.add_option("MESH_OR_FOLDER", inputs, "mesh files and folders (their mesh files, sorted)");
  app.add_option("-o", out, "the CSV file (default benchmark_closed.csv)")->type_name("OUT.csv");
  std::string all_names;
  for(const char* m : all_methods) all_names += std::string(all_names.empty() ? "" : ",") + m;
  std::vector<std::string> known(std::begin(all_methods), std::end(all_methods));
  app.add_option("--methods", methods, "comma-separated methods (default all; each runs on the meshes of its genus): " + all_names)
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
    std::cerr << "closed_corpus_benchmark: " << e.what() << "\nsee 'closed_corpus_benchmark --help'\n";
    return 2;
  }
  std::size_t shard_k = 1, shard_n = 1;
  if(!parse_shard(shard, "closed_corpus_benchmark", shard_k, shard_n)) return 2;
  if(methods.empty()) methods.assign(std::begin(all_methods), std::end(all_methods));
  else {
    // the order of the list above, whatever the order given
    std::vector<std::string> ordered;
    for(const char* m : all_methods)
      if(std::find(methods.begin(), methods.end(), m) != methods.end()) ordered.push_back(m);
    methods.swap(ordered);
  }
  if(inputs.empty())
    for(const char* d : {"genus0", "genus1", "genus2plus", "large"}) inputs.push_back(std::string("../shared/meshes/") + d);

  std::vector<std::string> files;
  if(!list_mesh_files(inputs, shard_k, shard_n, files)) return 2;

  std::ofstream csv(out);
  if(!csv) { std::cerr << "cannot write " << out << "\n"; return 2; }
  csv << "mesh,faces,method,seconds_call,seconds_total,iterations,factorizations,final_error,qc_mean,qc_p95,qc_max,"
         "flipped_faces,peak_rss_mb,status,seconds_read,seconds_quality,linear_solves,flips,self_folded_flips,"
         "vertices,genus,euler_characteristic,boundary_loops,geometry,tau_re,tau_im,tau_reduced_re,tau_reduced_im,seam_error,"
         "inverted_faces,covering_degree,input_faces_flipped,infinity_attempts,seconds_canonical,note\n";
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
    int genus = -2; // unknown until a child has read the mesh
    for(const std::string& method : methods) {
      ++run_index;
      if(skip_mesh) continue;
      if(genus != -2 && !applies(method, genus)) continue; // the parent knows the topology: no child
      Row row;
      row.mesh = name;
      row.method = method;
      for(std::size_t k = 0; k < repeat; ++k) {
        double peak = 0;
        const Run_result r = run_in_child<Run_result>([&] { return run_method(path, method, max_faces, accuracy); }, method, timeout, peak);
        if(r.has_topology) genus = r.genus;
        if(k == 0) { row.r = r; row.peak_mb = peak; }
        else {
          // minimum times over the repeats, largest peak; the rest is deterministic
          row.r.seconds_call = std::min(row.r.seconds_call, r.seconds_call);
          row.r.seconds_total = std::min(row.r.seconds_total, r.seconds_total);
          row.r.seconds_read = std::min(row.r.seconds_read, r.seconds_read);
          row.r.seconds_quality = std::min(row.r.seconds_quality, r.seconds_quality);
          row.r.seconds_canonical = std::min(row.r.seconds_canonical, r.seconds_canonical);
          row.peak_mb = std::max(row.peak_mb, peak);
        }
        if(r.skipped) break;
      }
      if(row.r.skipped == 3) continue; // the method does not apply to this genus
      if(row.r.skipped) {
        std::cerr << "[" << run_index << "/" << total_runs << "] " << name << ": "
                  << (row.r.skipped == 1 ? "skipped (" + std::to_string(row.r.faces) + " faces > --max-faces)"
                      : row.r.skipped == 4 ? "skipped (not closed: " + std::to_string(row.r.boundary_loops) + " boundary loops)"
                      : std::string("cannot read (") + row.r.status + (row.r.note[0] ? std::string(": ") + row.r.note : std::string()) + ")")
                  << "\n";
        skip_mesh = true;
        continue;
      }
      const Run_result& r = row.r;
      char line[640];
      std::snprintf(line, sizeof line,
                    "[%zu/%zu] %s (%zu faces, genus %d) %s: %s, call %s s, total %.3f s, it %s, fact %s, flips %s, err %s, peak %.0f MB%s%s",
                    run_index, total_runs, name.c_str(), r.faces, r.genus, method.c_str(), r.status, fmt("%.3f", r.seconds_call).c_str(),
                    r.seconds_total, fmt_count(r.iterations).c_str(), fmt_count(r.factorizations).c_str(), fmt_count(r.flips).c_str(),
                    fmt("%.1e", r.final_error).c_str(), row.peak_mb, r.note[0] ? "; " : "", r.note);
      std::cerr << line << std::endl;
      csv << csv_line(row) << "\n";
      csv.flush();
      rows.push_back(row);
    }
  }

  // summary
  std::printf("\n%-24s %9s %5s %-28s %-22s %9s %9s %4s %4s %7s %9s %8s %22s\n", "mesh", "faces", "genus", "method", "status", "call_s",
              "total_s", "it", "fact", "flips", "error", "rss_MB", "tau_reduced");
  for(const Row& w : rows) {
    const Run_result& r = w.r;
    std::string tau = std::isnan(r.tau_reduced_re) ? std::string() : fmt("%.6f", r.tau_reduced_re) + fmt("%+.6fi", r.tau_reduced_im);
    std::printf("%-24s %9zu %5d %-28s %-22s %9s %9.3f %4s %4s %7s %9s %8.0f %22s\n", w.mesh.c_str(), r.faces, r.genus, w.method.c_str(),
                r.status, fmt("%.3f", r.seconds_call).c_str(), r.seconds_total, fmt_count(r.iterations).c_str(),
                fmt_count(r.factorizations).c_str(), fmt_count(r.flips).c_str(), fmt("%.1e", r.final_error).c_str(), w.peak_mb, tau.c_str());
  }
  // ratios of the flows' seconds_call to the factorization's, per mesh
  std::map<std::string, std::map<std::string, const Row*> > by_mesh;
  std::vector<std::string> order;
  for(const Row& w : rows) {
    if(by_mesh.find(w.mesh) == by_mesh.end()) order.push_back(w.mesh);
    by_mesh[w.mesh][w.method] = &w;
  }
  std::printf("\nseconds_call / %s seconds_call (same run; status in brackets when not OK)\n", factorization_method);
  std::printf("%-24s %9s %14s %22s %22s\n", "mesh", "faces", "factor_call_s", "ricci_flow_sphere", "ricci_flow_torus");
  for(const std::string& mesh : order) {
    const auto& mm = by_mesh[mesh];
    auto fac = mm.find(factorization_method);
    if(fac == mm.end() || std::string(fac->second->r.status) != "OK") continue;
    const double base = fac->second->r.seconds_call;
    std::string cells[2];
    const char* ours[2] = {"ricci_flow_sphere", "ricci_flow_torus"};
    for(int k = 0; k < 2; ++k) {
      auto it = mm.find(ours[k]);
      if(it == mm.end()) { cells[k] = "-"; continue; }
      char b[96];
      std::snprintf(b, sizeof b, "%.1f", it->second->r.seconds_call / base);
      cells[k] = b;
      if(std::string(it->second->r.status) != "OK") cells[k] += std::string(" [") + it->second->r.status + "]";
    }
    std::printf("%-24s %9zu %14.4f %22s %22s\n", mesh.c_str(), fac->second->r.faces, base, cells[0].c_str(), cells[1].c_str());
  }
  std::printf("\nwrote %s\n", out.c_str());
  return 0;
}
