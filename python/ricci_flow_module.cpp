// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers
//
// ricci_flow_module.cpp: the C++ core of the Python package `ricci_flow` (python/ricci_flow/__init__.py
// is its interface): one run of a command of the `ricci_flow` program in memory, with the
// program's own option parsing (CLI11), checks, computation and report (examples/Ricci_flow/ricci_flow/),
// so that a Python call and the program give the same report and the same numbers. The flow runs
// without the GIL; Ctrl-C (the interpreter's SIGINT handler, polled through the run hooks) and
// the progress callback reach it at every flow iteration.

#include "program.h"

#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <string>
#include <vector>

namespace py = pybind11;
namespace cli = ricci_flow_cli;
namespace RF = CGAL::Ricci_flow;

namespace {

typedef py::array_t<double, py::array::c_style> Double_array;
typedef py::array_t<long long, py::array::c_style> Index_array;

/// the soup of contiguous float64 (n, 3) points and int64 (m, k) faces (checked by the caller,
/// __init__.py: k >= 1, indices >= 0)
RF::Polygon_soup soup_of(const Double_array& vertices, const Index_array& faces)
{
  RF::Polygon_soup soup;
  if(vertices.ndim() != 2 || vertices.shape(1) != 3) throw std::invalid_argument("V must have shape (n, 3)");
  if(faces.ndim() != 2) throw std::invalid_argument("F must have shape (m, k)");
  const std::size_t n = std::size_t(vertices.shape(0)), m = std::size_t(faces.shape(0)), k = std::size_t(faces.shape(1));
  const double* v = vertices.data();
  soup.points.resize(n);
  for(std::size_t i = 0; i < n; ++i) soup.points[i] = {{v[3 * i], v[3 * i + 1], v[3 * i + 2]}};
  const long long* f = faces.data();
  soup.polygons.assign(m, std::vector<std::size_t>(k));
  for(std::size_t i = 0; i < m; ++i)
    for(std::size_t j = 0; j < k; ++j) {
      const long long x = f[k * i + j];
      if(x < 0) throw std::invalid_argument("F has a negative index");
      soup.polygons[i][j] = std::size_t(x);
    }
  return soup;
}

template <std::size_t N>
Double_array double_array_of(const std::vector<std::array<double, N> >& a)
{
  Double_array r({py::ssize_t(a.size()), py::ssize_t(N)});
  if(!a.empty()) std::memcpy(r.mutable_data(), a.data(), a.size() * N * sizeof(double));
  return r;
}

Index_array index_array_of(const std::vector<std::array<std::size_t, 3> >& a)
{
  Index_array r({py::ssize_t(a.size()), py::ssize_t(3)});
  long long* d = r.mutable_data();
  for(std::size_t i = 0; i < a.size(); ++i)
    for(std::size_t k = 0; k < 3; ++k) d[3 * i + k] = static_cast<long long>(a[i][k]);
  return r;
}

/// a Python exception raised by a callback, kept while the run ends (the GIL not held)
struct Pending_error
{
  PyObject* type = nullptr;
  PyObject* value = nullptr;
  PyObject* traceback = nullptr;
  bool set() const { return type != nullptr; }
  void fetch() { PyErr_Fetch(&type, &value, &traceback); }
  void restore() { PyErr_Restore(type, value, traceback); type = value = traceback = nullptr; }
};

/// `_run(command, arguments, vertices, faces, input, texts, progress)`: one run of the program's
/// command `command` ("disk", "cap", "deform", "uniformize") with the command-line options
/// `arguments` (as the program takes them after INPUT), on the arrays (`vertices` not None) or on
/// the file `input`; `texts` are files by name (the cones, corners and scale arguments). Returns
/// a dict: `usage_error` (a message when the options are refused, as the program's exit code 2),
/// `exit_code`, `report` (the report's JSON text) and `meshes` (per OBJ the program would write:
/// name, points, triangles, uv, uv_index).
py::dict run(const std::string& command_name, const std::vector<std::string>& arguments, py::object vertices,
             py::object faces, const std::string& input, const std::map<std::string, std::string>& texts,
             py::object progress)
{
  py::dict result;
  std::unique_ptr<cli::Command> command = cli::make_command(command_name);
  if(!command) throw std::invalid_argument("unknown command '" + command_name + "'");

  // the program's own option parsing and checks (the usage errors, exit code 2, of the program)
  CLI::App app(command->summary(), command->name());
  command->add_options(app, false);
  std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());
  try {
    app.parse(reversed);
    command->check_options();
  } catch(const CLI::ParseError& e) {
    result["usage_error"] = std::string(e.what());
    return result;
  }

  cli::Memory_run memory;
  memory.texts = texts;
  if(!vertices.is_none()) {
    memory.soup = soup_of(vertices.cast<Double_array>(), faces.cast<Index_array>());
    memory.have_soup = true;
  }
  cli::Run_paths paths;
  paths.input = input;
  paths.memory = &memory;

  // Ctrl-C and the progress callback, polled by the run (without the GIL) in this thread
  Pending_error pending;
  bool stopped_by_signal = false;
  cli::Run_hooks hooks;
  hooks.interrupt = [&]() {
    if(pending.set() || stopped_by_signal) return true;
    py::gil_scoped_acquire gil;
    if(PyErr_CheckSignals() != 0) { pending.fetch(); stopped_by_signal = true; return true; }
    return false;
  };
  if(!progress.is_none())
    hooks.progress = [&](const std::string&, std::size_t iteration, double error) {
      if(pending.set() || stopped_by_signal) return false;
      py::gil_scoped_acquire gil;
      PyObject* r = PyObject_CallFunction(progress.ptr(), "nd", Py_ssize_t(iteration), error);
      if(r == nullptr) { pending.fetch(); return false; }
      const bool stop = r == Py_False;
      Py_DECREF(r);
      return !stop;
    };

  int code = 1;
  std::string internal_error;
  {
    py::gil_scoped_release release;
    cli::Run_hooks_guard guard(&hooks);
    try {
      code = command->run(paths, true);
    } catch(const std::bad_alloc&) {
      internal_error = RF::status_name(RF::Status::OUT_OF_MEMORY);
    } catch(const std::exception& e) {
      internal_error = std::string(RF::status_name(RF::Status::INTERNAL_ERROR)) + ": " + e.what();
    }
  }
  if(pending.set()) {
    // the callback's exception, or KeyboardInterrupt from Ctrl-C: raised in Python as it came
    pending.restore();
    throw py::error_already_set();
  }
  if(!internal_error.empty()) {
    // as the program: a report with the status (OUT_OF_MEMORY, INTERNAL_ERROR) and its message
    const bool oom = internal_error == RF::status_name(RF::Status::OUT_OF_MEMORY);
    const RF::Status st = oom ? RF::Status::OUT_OF_MEMORY : RF::Status::INTERNAL_ERROR;
    const std::string message = oom ? std::string(RF::status_message(st))
                                    : std::string(RF::status_message(st)) + " (" + internal_error.substr(internal_error.find(": ") + 2) + ")";
    cli::Memory_run failure;
    cli::Run_paths fp = paths;
    fp.memory = &failure;
    command->write_failure_report(fp, RF::status_name(st), message);
    memory.report = failure.report;
    memory.have_report = failure.have_report;
    memory.meshes.clear();
    code = 1;
  }
  result["exit_code"] = code;
  result["report"] = memory.have_report ? memory.report.dump() : std::string();
  py::list meshes;
  for(const cli::Mesh_output& m : memory.meshes) {
    py::dict d;
    d["name"] = m.name;
    d["points"] = double_array_of(m.points);
    d["triangles"] = index_array_of(m.triangles);
    d["uv"] = m.uv.empty() ? py::object(py::none()) : py::object(double_array_of(m.uv));
    d["uv_index"] = m.uv_index.empty() ? py::object(py::none()) : py::object(index_array_of(m.uv_index));
    meshes.append(d);
  }
  result["meshes"] = meshes;
  return result;
}

/// `_read_mesh(path)`: the program's reader (the package's for OFF, OBJ, PLY, STL, plain or .gz;
/// CGAL's for .ts): a dict with `status`, `message`, `points` and `polygons` (a list of lists)
py::dict read_mesh(const std::string& path)
{
  cli::Mesh_input in;
  std::string message;
  RF::Status st;
  {
    py::gil_scoped_release release;
    st = cli::read_mesh_file(path, in, message);
  }
  py::dict d;
  d["status"] = std::string(RF::status_name(st));
  d["message"] = st == RF::Status::OK ? std::string(RF::status_message(st)) : message;
  d["reader"] = in.reader;
  if(st == RF::Status::OK) {
    d["points"] = double_array_of(in.soup.points);
    py::list polygons;
    bool triangles = true;
    for(const auto& p : in.soup.polygons) triangles = triangles && p.size() == 3;
    if(triangles) {
      Index_array f({py::ssize_t(in.soup.polygons.size()), py::ssize_t(3)});
      long long* x = f.mutable_data();
      for(std::size_t i = 0; i < in.soup.polygons.size(); ++i)
        for(std::size_t k = 0; k < 3; ++k) x[3 * i + k] = static_cast<long long>(in.soup.polygons[i][k]);
      d["faces"] = f;
    } else {
      for(const auto& p : in.soup.polygons) polygons.append(py::cast(p));
      d["polygons"] = polygons;
    }
  }
  return d;
}

std::vector<std::string> status_names()
{
  std::vector<std::string> names;
  for(int i = 0;; ++i) {
    const RF::Status s = static_cast<RF::Status>(i);
    const std::string n = RF::status_name(s);
    if(n == "UNKNOWN_STATUS" || i > 200) break;
    names.push_back(n);
  }
  return names;
}

} // namespace

PYBIND11_MODULE(_ricci_flow, m)
{
  m.doc() = "The C++ core of the Python package ricci_flow (use the package: import ricci_flow).";
  m.def("_run", &run, py::arg("command"), py::arg("arguments"), py::arg("vertices"), py::arg("faces"),
        py::arg("input"), py::arg("texts"), py::arg("progress"));
  m.def("_read_mesh", &read_mesh, py::arg("path"));
  m.def("_status_names", &status_names);
  m.def("_status_message", [](const std::string& name) {
    for(int i = 0; i <= 200; ++i) {
      const RF::Status s = static_cast<RF::Status>(i);
      if(name == RF::status_name(s)) return std::string(RF::status_message(s));
    }
    return std::string();
  });
  m.attr("__version__") = cli::program_version();
}
