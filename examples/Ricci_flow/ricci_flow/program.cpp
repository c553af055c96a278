// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers
//
// program.cpp: the shared parts of the `ricci_flow` program declared in program.h.

#include "program.h"
#include "ricci_flow_version.h"

#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>
#include <CGAL/Ricci_flow/repair_polygon_soup.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

namespace ricci_flow_cli {

const char* program_version() { return RICCI_FLOW_VERSION; }

// ------------------------------------------------------------------------------------------------
// Ctrl-C

namespace {
volatile std::sig_atomic_t received_signal = 0;
volatile std::sig_atomic_t received_count = 0;
volatile std::sig_atomic_t second_ends = 1;

extern "C" void on_interrupt_signal(int sig)
{
  if(received_signal != 0 && second_ends) {
    // the second signal: end now, with the signal's default action
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  if(received_signal == 0) received_signal = sig;
  if(received_count < 1000) received_count = received_count + 1;
}
} // namespace

void install_interrupt_handlers(bool second_signal_ends)
{
  second_ends = second_signal_ends ? 1 : 0;
  struct sigaction sa;
  std::memset(&sa, 0, sizeof(sa));
  sa.sa_handler = on_interrupt_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0; // no SA_RESTART: a blocking read returns, the program checks the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

namespace {
thread_local const Run_hooks* current_hooks = nullptr;
thread_local int stopped_by_hook = 0; // 1: the interrupt poll, 2: the progress callback
} // namespace

Run_hooks_guard::Run_hooks_guard(const Run_hooks* hooks) : previous_(current_hooks)
{
  current_hooks = hooks;
  stopped_by_hook = 0;
}
Run_hooks_guard::~Run_hooks_guard() { current_hooks = previous_; }

bool interrupt_requested()
{
  if(received_signal != 0) return true;
  if(stopped_by_hook != 0) return true;
  if(current_hooks != nullptr && current_hooks->interrupt && current_hooks->interrupt()) stopped_by_hook = 1;
  return stopped_by_hook != 0;
}
int interrupt_signal() { return int(received_signal); }
int interrupt_count() { return int(received_count); }

std::string interrupt_message()
{
  if(received_signal == 0 && stopped_by_hook == 2)
    return std::string(RF::status_message(RF::Status::INTERRUPTED)) + " (the progress callback returned False)";
  return std::string(RF::status_message(RF::Status::INTERRUPTED)) + " (" +
         (interrupt_signal() == SIGTERM ? "SIGTERM" : "SIGINT, Ctrl-C") + ")";
}

// ------------------------------------------------------------------------------------------------
// option values

bool parse_double(const std::string& s, double& value)
{
  if(s.empty() || std::isspace(static_cast<unsigned char>(s[0])))
    return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if(end == s.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    return false;
  value = v;
  return true;
}

bool parse_positive_integer(const std::string& s, std::size_t& value)
{
  if(s.empty() || s.size() > 18)
    return false;
  std::size_t v = 0;
  for(char c : s) {
    if(c < '0' || c > '9') return false;
    v = 10 * v + std::size_t(c - '0');
  }
  if(v == 0)
    return false;
  value = v;
  return true;
}

CLI::Validator positive_number()
{
  return CLI::Validator(
    [](std::string& s) {
      double v = 0;
      if(!parse_double(s, v) || !(v > 0)) return "needs a positive finite number, got '" + s + "'";
      return std::string();
    },
    "POSITIVE", "positive number");
}

CLI::Validator positive_integer()
{
  return CLI::Validator(
    [](std::string& s) {
      std::size_t v = 0;
      if(!parse_positive_integer(s, v)) return "needs a positive integer, got '" + s + "'";
      return std::string();
    },
    "POSITIVE_INTEGER", "positive integer");
}

CLI::Validator number_in_open_interval(double lo, double hi)
{
  std::ostringstream desc;
  desc << "in (" << lo << ", " << hi << ")";
  const std::string d = desc.str();
  return CLI::Validator(
    [lo, hi, d](std::string& s) {
      double v = 0;
      if(!parse_double(s, v) || !(v > lo && v < hi)) return "needs a number " + d + ", got '" + s + "'";
      return std::string();
    },
    d, "number " + d);
}

CLI::Validator integer_in_range(std::size_t lo, std::size_t hi)
{
  const std::string d = "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
    [lo, hi, d](std::string& s) {
      std::size_t v = 0;
      if(!parse_positive_integer(s, v) || v < lo || v > hi) return "needs an integer " + d + ", got '" + s + "'";
      return std::string();
    },
    d, "integer " + d);
}

CLI::Option* add_on_off(CLI::App& app, const std::string& name, bool& value, const std::string& description)
{
  return app.add_option_function<std::string>(name, [&value](const std::string& v) { value = (v == "on"); }, description)
    ->check(CLI::IsMember({"on", "off"}))
    ->type_name("on|off");
}

// ------------------------------------------------------------------------------------------------
// paths and files

std::string lower(std::string s)
{
  for(char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool ends_with(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string stem_of(const std::string& path)
{
  std::string name = path;
  while(!name.empty() && name.back() == '/') name.pop_back();
  const std::size_t slash = name.rfind('/');
  if(slash != std::string::npos) name = name.substr(slash + 1);
  if(ends_with(lower(name), ".gz")) name.resize(name.size() - 3);
  const std::size_t dot = name.rfind('.');
  if(dot != std::string::npos && dot > 0) name.resize(dot);
  if(name.empty() || name == "." || name == "..") name = "mesh";
  return name;
}

std::string without_extension(const std::string& path)
{
  const std::size_t slash = path.rfind('/');
  const std::size_t name = (slash == std::string::npos) ? 0 : slash + 1;
  const std::size_t dot = path.rfind('.');
  if(dot != std::string::npos && dot > name) return path.substr(0, dot);
  return path;
}

bool same_file(const std::string& a, const std::string& b)
{
  if(a == b) return true;
  struct stat sa, sb;
  return stat(a.c_str(), &sa) == 0 && stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

bool is_directory(const std::string& path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool make_directories(const std::string& dir, std::string& error)
{
  for(std::size_t at = 1; at <= dir.size(); ++at) {
    if(at < dir.size() && dir[at] != '/') continue;
    if(dir[at - 1] == '/') continue; // repeated slashes
    const std::string prefix = dir.substr(0, at);
    struct stat st;
    if(stat(prefix.c_str(), &st) == 0) {
      if(S_ISDIR(st.st_mode)) continue;
      error = "cannot create directory '" + dir + "': '" + prefix + "' exists and is not a directory";
      return false;
    }
    if(mkdir(prefix.c_str(), 0777) != 0) {
      const int e = errno;
      if(e == EEXIST && stat(prefix.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) continue; // made meanwhile
      error = "cannot create directory '" + prefix + "': " + std::strerror(e);
      return false;
    }
  }
  return true;
}

bool make_parent_directories(const std::string& path, std::string& error)
{
  const std::size_t slash = path.rfind('/');
  if(slash == std::string::npos || slash == 0) return true; // the current directory, or "/"
  return make_directories(path.substr(0, slash), error);
}

void resolve_output_paths(const std::string& output_option, const std::string& report_option,
                          const std::string& default_name, std::string& output_path, std::string& report_path)
{
  if(output_option.empty()) {
    output_path = std::string(default_output_directory()) + "/" + default_name + ".obj";
    report_path = report_option.empty() ? std::string(default_output_directory()) + "/" + default_name + "_report.json"
                                        : report_option;
  } else {
    output_path = output_option;
    report_path = report_option.empty() ? without_extension(output_option) + "_report.json" : report_option;
  }
}

std::string temporary_path_for(const std::string& path)
{
  const std::size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return dir + "." + name + ".part-" + std::to_string(long(getpid()));
}

RF::Status write_atomically(const std::string& path, const std::function<RF::Status(const std::string&)>& write)
{
  const std::string tmp = temporary_path_for(path);
  const RF::Status s = write(tmp);
  if(s != RF::Status::OK) {
    std::remove(tmp.c_str());
    return s;
  }
  if(std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    return RF::Status::FILE_NOT_WRITABLE;
  }
  return RF::Status::OK;
}

bool write_text_file(const std::string& path, const std::string& text, std::string& error)
{
  int open_errno = 0;
  const RF::Status s = write_atomically(path, [&](const std::string& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if(f == nullptr) {
      open_errno = errno;
      return RF::Status::FILE_NOT_WRITABLE;
    }
    bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    ok = (std::fclose(f) == 0) && ok;
    return ok ? RF::Status::OK : RF::Status::FILE_NOT_WRITABLE;
  });
  if(s != RF::Status::OK) {
    error = open_errno != 0 ? std::strerror(open_errno) : "write error";
    return false;
  }
  return true;
}

// ------------------------------------------------------------------------------------------------
// reports

bool write_report_file(const std::string& path, const Json& j, bool quiet)
{
  std::string error;
  if(!write_text_file(path, j.dump(2) + "\n", error)) {
    std::fprintf(stderr, "ricci_flow: %s: %s (report '%s': %s)\n", RF::status_name(RF::Status::FILE_NOT_WRITABLE),
                 RF::status_message(RF::Status::FILE_NOT_WRITABLE), path.c_str(), error.c_str());
    return false;
  }
  if(!quiet) std::printf("wrote %s\n", path.c_str());
  std::fflush(stdout);
  return true;
}

Json number_or_null(double x)
{
  if(std::isfinite(x)) return Json(x);
  return Json(nullptr);
}

void print_failure(const std::string& status, const std::string& message)
{
  std::fprintf(stderr, "ricci_flow: %s: %s\n", status.c_str(), message.c_str());
  std::fflush(stderr);
}

std::string not_writable(const std::string& detail)
{
  return std::string(RF::status_message(RF::Status::FILE_NOT_WRITABLE)) + " (" + detail + ")";
}

// ------------------------------------------------------------------------------------------------
// progress

bool Progress::due()
{
  if(quiet) return false;
  const Clock::time_point now = Clock::now();
  if(std::chrono::duration<double>(now - start).count() <= 1.0) return false;
  if(printed && std::chrono::duration<double>(now - last).count() < 0.25) return false;
  printed = true;
  last = now;
  return true;
}

RF::Flow_callbacks Progress::flow_callbacks(const std::string& prefix)
{
  RF::Flow_callbacks cb;
  cb.on_iteration = [this, prefix](const RF::Flow_state& st) {
    if(current_hooks != nullptr && current_hooks->progress &&
       !current_hooks->progress(prefix, st.iteration, st.max_curvature_error)) {
      stopped_by_hook = 2;
      return false;
    }
    if(due()) {
      std::fprintf(stderr, "%siteration %zu  max|k-k*| = %.2g  step %.3g\n", prefix.c_str(), st.iteration,
                   st.max_curvature_error, st.step);
      std::fflush(stderr);
    }
    return !interrupt_requested();
  };
  return cb;
}

// ------------------------------------------------------------------------------------------------
// reading

std::size_t count_unreferenced(const RF::Polygon_soup& soup)
{
  std::vector<char> used(soup.points.size(), 0);
  for(const auto& p : soup.polygons)
    for(std::size_t v : p) if(v < used.size()) used[v] = 1;
  return std::size_t(std::count(used.begin(), used.end(), char(0)));
}

namespace {

/// CGAL's reader, for the formats the package's does not parse (CGAL 5.5: GOCAD .ts)
RF::Status read_with_cgal(const std::string& path, RF::Polygon_soup& soup, std::string& detail)
{
  typedef CGAL::Simple_cartesian<double>::Point_3 Point;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  if(!CGAL::IO::read_polygon_soup(path, points, polygons)) {
    detail = "CGAL's reader could not read it";
    return RF::Status::FILE_PARSE_ERROR;
  }
  soup.points.resize(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
    soup.points[i] = {{points[i].x(), points[i].y(), points[i].z()}};
  soup.polygons.swap(polygons);
  return RF::Status::OK;
}

/// the extension of a file name, lower case, without `.gz`
std::string extension_of(const std::string& path)
{
  std::string name = lower(path);
  const std::size_t slash = name.rfind('/');
  if(slash != std::string::npos) name = name.substr(slash + 1);
  const std::size_t dot = name.rfind('.');
  return dot == std::string::npos ? std::string() : name.substr(dot + 1);
}

} // namespace

RF::Status read_mesh_file(const std::string& path, Mesh_input& in, std::string& message)
{
  std::string detail;
  in.reader = "ricci_flow";
  RF::Status rs = RF::IO::read_polygon_soup(path, in.soup, &detail);
  if(rs == RF::Status::UNSUPPORTED_FILE_FORMAT && extension_of(path) == "ts") {
    struct stat st;
    if(stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) {
      rs = RF::Status::FILE_NOT_READABLE;
      detail = stat(path.c_str(), &st) != 0 ? std::strerror(errno) : "not a regular file";
    } else {
      in.reader = "cgal";
      rs = read_with_cgal(path, in.soup, detail);
    }
  } else if(rs == RF::Status::UNSUPPORTED_FILE_FORMAT)
    detail += " or a format of CGAL's reader (.ts)";
  if(rs != RF::Status::OK) {
    message = std::string(RF::status_message(rs)) + " (" + path + (detail.empty() ? "" : ": " + detail) + ")";
    return rs;
  }
  in.have_soup = true;
  in.file_vertices = in.soup.points.size();
  in.file_faces = in.soup.polygons.size();
  in.unreferenced = count_unreferenced(in.soup);
  return RF::Status::OK;
}

RF::Status read_input(const Run_paths& paths, Mesh_input& in, std::string& message)
{
  if(paths.memory == nullptr || !paths.memory->have_soup) return read_mesh_file(paths.input, in, message);
  in.reader = "arrays";
  in.soup = paths.memory->soup;
  in.have_soup = true;
  in.file_vertices = in.soup.points.size();
  in.file_faces = in.soup.polygons.size();
  in.unreferenced = count_unreferenced(in.soup);
  return RF::Status::OK;
}

std::unique_ptr<std::istream> open_input_text(const Run_paths& paths, const std::string& filename)
{
  if(paths.memory != nullptr) {
    const auto t = paths.memory->texts.find(filename);
    if(t != paths.memory->texts.end()) return std::unique_ptr<std::istream>(new std::istringstream(t->second));
  }
  std::unique_ptr<std::istream> in(new std::ifstream(filename.c_str(), std::ios::binary));
  if(!*in) return nullptr;
  return in;
}

bool write_run_report(const Run_paths& paths, const std::string& path, const Json& j, bool quiet)
{
  if(paths.memory == nullptr) return write_report_file(path, j, quiet);
  paths.memory->report = j;
  paths.memory->have_report = true;
  return true;
}

RF::Status write_run_obj(const Run_paths& paths, const std::string& path, Mesh_output m, const std::string& header,
                         const std::vector<std::array<double, 2> >* uv_low, const RF::IO::Obj_material* material)
{
  if(paths.memory != nullptr) {
    m.name = path;
    paths.memory->meshes.push_back(std::move(m));
    return RF::Status::OK;
  }
  return write_atomically(path, [&](const std::string& p) {
    if(!m.uv.empty() && m.uv_index.empty())
      return RF::IO::write_textured_obj(p, m.points, m.triangles, m.uv, header, uv_low, material);
    return RF::IO::write_textured_obj(p, m.points, m.triangles, m.uv, m.uv_index, header, uv_low, material);
  });
}

void merge_duplicate_points(Mesh_input& in)
{
  RF::Polygon_soup merged = in.soup;
  std::vector<std::size_t> index;
  const std::size_t removed = RF::merge_duplicate_points(merged, index);
  if(removed == 0) return;
  in.file.points.swap(in.soup.points);
  in.file.polygons.swap(in.soup.polygons);
  in.soup.points.swap(merged.points);
  in.soup.polygons.swap(merged.polygons);
  in.soup_vertex.swap(index);
  in.unreferenced = count_unreferenced(in.soup);
  in.repairs.push_back("merge " + std::to_string(removed) + " duplicate points");
}

void reorient(Mesh_input& in)
{
  std::vector<bool> reversed;
  const std::size_t n = RF::orient_polygon_soup_consistently(in.soup, &reversed);
  if(in.merged())
    for(std::size_t f = 0; f < reversed.size(); ++f)
      if(reversed[f]) std::reverse(in.file.polygons[f].begin() + 1, in.file.polygons[f].end());
  in.repairs.push_back("reorient " + std::to_string(n) + " faces");
}

// ------------------------------------------------------------------------------------------------
// commands

std::string Command::csv_iterations(const Json& report) const
{
  return report.contains("iterations") ? csv_text(report["iterations"]) : std::string();
}

std::string Command::csv_max_curvature_error(const Json& report) const
{
  return report.contains("max_curvature_error") ? csv_text(report["max_curvature_error"]) : std::string();
}

std::string Command::csv_flips(const Json& report) const
{
  return report.contains("flips") ? csv_text(report["flips"]) : std::string();
}

std::vector<std::string> command_names() { return {"disk", "cap", "deform", "uniformize"}; }

std::unique_ptr<Command> make_command(const std::string& name)
{
  if(name == "disk") return make_disk_command();
  if(name == "cap") return make_cap_command();
  if(name == "deform") return make_deform_command();
  if(name == "uniformize") return make_uniformize_command();
  return nullptr;
}

std::string csv_quote(const std::string& s)
{
  if(s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for(char c : s) {
    if(c == '"') q += "\"\"";
    else q += c;
  }
  return q + "\"";
}

std::string csv_text(const Json& value)
{
  if(value.is_null()) return std::string();
  if(value.is_string()) return csv_quote(value.get<std::string>());
  if(value.is_boolean()) return value.get<bool>() ? "true" : "false";
  return csv_quote(value.dump());
}

} // namespace ricci_flow_cli
