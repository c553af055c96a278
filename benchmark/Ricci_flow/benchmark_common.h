// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the corpus benchmarks (disk_corpus_benchmark.cpp, closed_corpus_benchmark.cpp) share: the
// mesh type and its reader, the quasi-conformal distortion of a uv map, one forked child per run
// with its peak memory, the list of mesh files of the inputs and its shard, CSV number cells.

#ifndef RICCI_FLOW_BENCHMARK_COMMON_H
#define RICCI_FLOW_BENCHMARK_COMMON_H

#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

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
#include <iostream>
#include <limits>
#include <new>
#include <signal.h>
#include <stdexcept>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace ricci_flow_benchmark {

namespace RF = CGAL::Ricci_flow;
typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index VI;
typedef Mesh::Halfedge_index HI;

const double nan_value = std::numeric_limits<double>::quiet_NaN();
inline double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

inline std::string basename_of(const std::string& p)
{
  const std::size_t k = p.find_last_of('/');
  return k == std::string::npos ? p : p.substr(k + 1);
}

/// `s` into the fixed-size text field `dst` of a child's plain-data result
inline void set_text(char* dst, std::size_t n, const std::string& s) { std::snprintf(dst, n, "%s", s.c_str()); }
/// the status field of a child's result
template <class Result>
void set_status(Result& r, const std::string& s) { set_text(r.status, sizeof r.status, s); }

// ---------------------------------------------------------------------------------------------
// Quasi-conformal distortion. For each face, J is the linear map from the triangle in its own
// plane (orthonormal frame: x along p1 - p0) to its uv triangle. Split J = conformal part z +
// anticonformal part w (as complex numbers); its singular values are |z| + |w| and ||z| - |w||,
// so the ratio is computed without cancellation even for nearly conformal faces. The orientation
// of the whole map is the sign of its total signed uv area (a mirrored map is not penalised);
// faces whose uv orientation disagrees, or whose uv area is 0, are flipped: counted in
// flipped_faces and left out of the statistics. Faces of zero 3D area are left out too.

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

inline bool read_mesh(const std::string& path, Mesh& m, std::string& detail)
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

/// Forks, runs `run()` (which returns a `Result`: plain data with a `char status[]`) in the child
/// with an alarm after `timeout` seconds (0: none), and returns its result and the child's peak RSS
/// in MB (`peak_mb`). A child that dies reports TIMEOUT, KILLED_BY_SIGNAL_n or CHILD_FAILED.
template <class Result, class Run>
Result run_in_child(Run run, const std::string& method, unsigned timeout, double& peak_mb)
{
  Result r;
  peak_mb = nan_value;
  int fd[2];
  if(pipe(fd) != 0) { set_status(r, "PIPE_FAILED"); return r; }
  std::cout.flush(); std::cerr.flush();
  const pid_t pid = fork();
  if(pid < 0) { close(fd[0]); close(fd[1]); set_status(r, "FORK_FAILED"); return r; }
  if(pid == 0) {
    close(fd[0]);
    if(timeout > 0) alarm(timeout);
    Result c;
    try {
      c = run();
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
    r = Result();
    if(WIFSIGNALED(wstatus))
      set_status(r, WTERMSIG(wstatus) == SIGALRM ? std::string("TIMEOUT") : "KILLED_BY_SIGNAL_" + std::to_string(WTERMSIG(wstatus)));
    else
      set_status(r, "CHILD_FAILED");
  }
  return r;
}

inline bool is_mesh_file(const std::string& n)
{
  std::string s = n;
  for(char& c : s) c = char(std::tolower((unsigned char)c));
  if(s.size() > 3 && s.compare(s.size() - 3, 3, ".gz") == 0) s.resize(s.size() - 3);
  for(const char* e : {".off", ".obj", ".ply", ".stl"})
    if(s.size() > 4 && s.compare(s.size() - 4, 4, e) == 0) return true;
  return false;
}

/// the mesh files of `inputs` (files as given; folders: their mesh files, sorted by name), then
/// every `shard_n`-th of them from the `shard_k`-th; false (and a message) if an input does not
/// exist or nothing is found
inline bool list_mesh_files(const std::vector<std::string>& inputs, std::size_t shard_k, std::size_t shard_n, std::vector<std::string>& files)
{
  files.clear();
  for(const std::string& in : inputs) {
    struct stat st;
    if(stat(in.c_str(), &st) != 0) { std::cerr << "cannot open " << in << "\n"; return false; }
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
  if(files.empty()) { std::cerr << "no mesh files found\n"; return false; }
  if(shard_n > 1) {
    std::vector<std::string> mine;
    for(std::size_t i = shard_k - 1; i < files.size(); i += shard_n) mine.push_back(files[i]);
    std::cerr << "shard " << shard_k << "/" << shard_n << ": " << mine.size() << " of " << files.size() << " meshes\n";
    files.swap(mine);
  }
  return true;
}

/// `option` (K/N), or the Slurm array task where it is empty and SLURM_ARRAY_TASK_ID and
/// SLURM_ARRAY_TASK_COUNT are set, into `shard_k`/`shard_n` (1/1 when neither is given); false,
/// with a message naming `program`, unless 1 <= K <= N
inline bool parse_shard(const std::string& option, const char* program, std::size_t& shard_k, std::size_t& shard_n)
{
  shard_k = 1;
  shard_n = 1;
  auto integer = [](const std::string& t, std::size_t& v) {
    if(t.empty() || t.size() > 18 || t.find_first_not_of("0123456789") != std::string::npos) return false;
    v = std::size_t(std::stoull(t));
    return true;
  };
  std::string text = option;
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
      std::cerr << program << ": --shard needs K/N with 1 <= K <= N, got '" << text << "'\n";
      return false;
    }
  }
  return true;
}

/// a CSV number cell: `x` formatted by `f`, empty for NaN
inline std::string fmt(const char* f, double x)
{
  if(std::isnan(x)) return "";
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}
inline std::string fmt_count(long long x) { return x < 0 ? std::string() : std::to_string(x); }

} // namespace ricci_flow_benchmark

#endif // RICCI_FLOW_BENCHMARK_COMMON_H
