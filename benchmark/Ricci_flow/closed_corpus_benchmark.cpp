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
typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index VI;
typedef Mesh::Halfedge_index HI;

namespace {

const double nan_value = std::numeric_limits<double>::quiet_NaN();
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

#ifdef CGAL_RICCI_FLOW_USE_CHOLMOD
const char* const factorization_method = "cholmod_cotan_factorization";
#else
const char* const factorization_method = "eigen_cotan_factorization";
#endif
const char* const all_methods[] = {"ricci_flow_sphere", "ricci_flow_torus", "ricci_flow_hyperbolic", factorization_method};

std::string basename_of(const std::string& p)
{
  const std::size_t k = p.find_last_of('/');
  return k == std::string::npos ? p : p.substr(k + 1);
}

std::size_t g_threads = 0; // --threads: TBB's thread cap in the children (0 = TBB's default)

// ---------------------------------------------------------------------------------------------
// Quasi-conformal distortion (as in disk_corpus_benchmark.cpp): per face, the ratio of the singular
// values of the linear map from the 3D triangle (in its own plane) to its uv triangle; faces whose
// orientation disagrees with the total signed uv area's are flipped and left out.

struct Quality
{
  bool valid = false;
  double mean = nan_value, p95 = nan_value, max = nan_value;
  std::size_t flipped = 0;
};

template <class UVOfHalfedge>
Quality quasi_conformal_distortion(const Mesh& m, UVOfHalfedge uv)
{
  const std::size_t nf = m.number_of_faces();
  std::vector<double> det(nf, 0.0), ratio(nf, nan_value);
  double signed_area = 0;
  std::size_t i = 0;
  for(Mesh::Face_index f : m.faces()) {
    const HI h0 = m.halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
    const K::Point_3 &p0 = m.point(m.target(h0)), &p1 = m.point(m.target(h1)), &p2 = m.point(m.target(h2));
    const K::Point_2 a = uv(h0), b = uv(h1), c = uv(h2);
    const K::Vector_3 e1 = p1 - p0, e2 = p2 - p0;
    const double l1 = std::sqrt(e1.squared_length());
    const double e2x = (e2 * e1) / l1;
    const double e2y = std::sqrt(std::max(0.0, e2.squared_length() - e2x * e2x));
    const double bx = b.x() - a.x(), by = b.y() - a.y(), cx = c.x() - a.x(), cy = c.y() - a.y();
    signed_area += 0.5 * (bx * cy - by * cx);
    if(!(l1 > 0) || !(e2y > 0)) { ++i; continue; } // degenerate input face
    // J (l1, 0) = (bx, by), J (e2x, e2y) = (cx, cy);  J = [[j11, j12], [j21, j22]]
    const double j11 = bx / l1, j21 = by / l1;
    const double j12 = (cx - e2x * j11) / e2y, j22 = (cy - e2x * j21) / e2y;
    det[i] = j11 * j22 - j12 * j21;
    const double z = 0.5 * std::hypot(j11 + j22, j21 - j12), w = 0.5 * std::hypot(j11 - j22, j21 + j12);
    ratio[i] = (z + w) / std::abs(z - w);
    ++i;
  }
  Quality q;
  q.valid = true;
  const double orientation = signed_area >= 0 ? 1.0 : -1.0;
  std::vector<double> good;
  good.reserve(nf);
  for(std::size_t k = 0; k < nf; ++k) {
    if(std::isnan(ratio[k])) continue;
    if(!(det[k] * orientation > 0)) { ++q.flipped; continue; }
    good.push_back(ratio[k]);
  }
  if(good.empty()) return q;
  double s = 0;
  for(double r : good) s += r;
  q.mean = s / double(good.size());
  q.max = *std::max_element(good.begin(), good.end());
  // nearest-rank 95th percentile
  const std::size_t rank = std::size_t(std::ceil(0.95 * double(good.size()))) - 1;
  std::nth_element(good.begin(), good.begin() + std::ptrdiff_t(rank), good.end());
  q.p95 = good[rank];
  return q;
}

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

void set_text(char* dst, std::size_t n, const std::string& s) { std::snprintf(dst, n, "%s", s.c_str()); }
void set_status(Run_result& r, const std::string& s) { set_text(r.status, sizeof r.status, s); }

bool read_mesh(const std::string& path, Mesh& m, std::string& detail)
{
  RF::Polygon_soup soup;
  if(RF::IO::read_polygon_soup(path, soup, &detail) != RF::Status::OK) return false;
  std::vector<K::Point_3> pts;
  pts.reserve(soup.points.size());
  for(const auto& p : soup.points) pts.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t> > polys;
  polys.swap(soup.polygons);
  soup.points.clear();
  soup.points.shrink_to_fit();
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polys)) { detail = "not a polygon mesh"; return false; }
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, m);
  return true;
}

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
// Forks, runs the method in the child, returns its report and the child's peak RSS (MB).
Run_result run_in_child(const std::string& path, const std::string& method, std::size_t max_faces, double accuracy,
                        unsigned timeout, double& peak_mb)
{
  Run_result r;
  peak_mb = nan_value;
  int fd[2];
  if(pipe(fd) != 0) { set_status(r, "PIPE_FAILED"); return r; }
  std::cout.flush(); std::cerr.flush();
  const pid_t pid = fork();
  if(pid < 0) { close(fd[0]); close(fd[1]); set_status(r, "FORK_FAILED"); return r; }
  if(pid == 0) {
    close(fd[0]);
    if(timeout > 0) alarm(timeout);
    Run_result c;
    try {
      c = run_method(path, method, max_faces, accuracy);
    } catch(const std::bad_alloc&) {
      set_status(c, "OUT_OF_MEMORY");
    } catch(const std::exception& ex) {
      set_status(c, std::string("EXCEPTION"));
      std::cerr << method << ": " << ex.what() << "\n";
    }
    const char* p = reinterpret_cast<const char*>(&c);
    std::size_t left = sizeof c;
    while(left > 0) {
      const ssize_t w = write(fd[1], p, left);
      if(w <= 0) { if(errno == EINTR) continue; break; }
      p += w; left -= std::size_t(w);
    }
    close(fd[1]);
    _exit(0);
  }
  close(fd[1]);
  char* p = reinterpret_cast<char*>(&r);
  std::size_t got = 0;
  while(got < sizeof r) {
    const ssize_t n = read(fd[0], p + got, sizeof r - got);
    if(n < 0 && errno == EINTR) continue;
    if(n <= 0) break;
    got += std::size_t(n);
  }
  close(fd[0]);
  int wstatus = 0;
  rusage ru;
  std::memset(&ru, 0, sizeof ru);
  while(wait4(pid, &wstatus, 0, &ru) < 0 && errno == EINTR) {}
  peak_mb = double(ru.ru_maxrss) / 1024.0; // Linux: kilobytes
  if(got != sizeof r) {
    r = Run_result();
    if(WIFSIGNALED(wstatus))
      set_status(r, WTERMSIG(wstatus) == SIGALRM ? std::string("TIMEOUT") : "KILLED_BY_SIGNAL_" + std::to_string(WTERMSIG(wstatus)));
    else
      set_status(r, "CHILD_FAILED");
  }
  return r;
}

bool is_mesh_file(const std::string& n)
{
  std::string s = n;
  for(char& c : s) c = char(std::tolower((unsigned char)c));
  if(s.size() > 3 && s.compare(s.size() - 3, 3, ".gz") == 0) s.resize(s.size() - 3);
  for(const char* e : {".off", ".obj", ".ply", ".stl"})
    if(s.size() > 4 && s.compare(s.size() - 4, 4, e) == 0) return true;
  return false;
}


std::string fmt(const char* f, double x)
{
  if(std::isnan(x)) return "";
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}
std::string fmt_count(long long x) { return x < 0 ? std::string() : std::to_string(x); }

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
  {
    auto integer = [](const std::string& t, std::size_t& v) {
      if(t.empty() || t.size() > 18 || t.find_first_not_of("0123456789") != std::string::npos) return false;
      v = std::size_t(std::stoull(t));
      return true;
    };
    std::string text = shard;
    if(text.empty() && std::getenv("SLURM_ARRAY_TASK_ID") && std::getenv("SLURM_ARRAY_TASK_COUNT")) {
      // the array's K-th task (from 1), whatever its first index and step
      const long long id = std::atoll(std::getenv("SLURM_ARRAY_TASK_ID"));
      const long long lo = std::getenv("SLURM_ARRAY_TASK_MIN") ? std::atoll(std::getenv("SLURM_ARRAY_TASK_MIN")) : 1;
      const long long step = std::getenv("SLURM_ARRAY_TASK_STEP") ? std::max(1LL, std::atoll(std::getenv("SLURM_ARRAY_TASK_STEP"))) : 1;
      text = std::to_string((id - lo) / step + 1) + "/" + std::getenv("SLURM_ARRAY_TASK_COUNT");
    }
    if(!text.empty()) {
      const std::size_t slash = text.find('/');
      if(slash == std::string::npos || !integer(text.substr(0, slash), shard_k) || !integer(text.substr(slash + 1), shard_n) ||
         shard_k < 1 || shard_k > shard_n) {
        std::cerr << "closed_corpus_benchmark: --shard needs K/N with 1 <= K <= N, got '" << text << "'\n";
        return 2;
      }
    }
  }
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
  for(const std::string& in : inputs) {
    struct stat st;
    if(stat(in.c_str(), &st) != 0) { std::cerr << "cannot open " << in << "\n"; return 2; }
    if(S_ISDIR(st.st_mode)) {
      std::vector<std::string> names;
      if(DIR* d = opendir(in.c_str())) {
        while(dirent* e = readdir(d)) { const std::string n = e->d_name; if(n[0] != '.' && is_mesh_file(n)) names.push_back(n); }
        closedir(d);
      }
      std::sort(names.begin(), names.end());
      for(const std::string& n : names) files.push_back(in + "/" + n);
    } else {
      files.push_back(in);
    }
  }
  if(files.empty()) { std::cerr << "no mesh files found\n"; return 2; }
  if(shard_n > 1) {
    std::vector<std::string> mine;
    for(std::size_t i = shard_k - 1; i < files.size(); i += shard_n) mine.push_back(files[i]);
    std::cerr << "shard " << shard_k << "/" << shard_n << ": " << mine.size() << " of " << files.size() << " meshes\n";
    files.swap(mine);
  }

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
        const Run_result r = run_in_child(path, method, max_faces, accuracy, timeout, peak);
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
