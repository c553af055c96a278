// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers
//
// program.h: what the commands of the `ricci_flow` program share: the command interface (each
// command is one source file: disk.cpp, cap.cpp, deform.cpp, uniformize.cpp, batch.cpp), option validators for
// CLI11, output paths, atomic file writing, the JSON report, progress lines, Ctrl-C, and reading
// a mesh file (the package's reader, CGAL's for other formats, and the --repair step). Part of
// the program, not of the library.

#ifndef RICCI_FLOW_PROGRAM_H
#define RICCI_FLOW_PROGRAM_H

#include <CGAL/Ricci_flow/Flow_settings.h>
#include <CGAL/Ricci_flow/Polygon_soup.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <cstddef>
#include <functional>
#include <istream>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ricci_flow_cli {

namespace RF = CGAL::Ricci_flow;
typedef std::chrono::steady_clock Clock;
/// reports keep their keys in insertion order
typedef nlohmann::ordered_json Json;

/// the program's version (CMake's project() version, configured into ricci_flow_version.h)
const char* program_version();

/// the directory of the default outputs
inline const char* default_output_directory() { return "ricci_flow_output"; }

inline double seconds_since(Clock::time_point t)
{
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// ------------------------------------------------------------------------------------------------
// Ctrl-C

/// installs the SIGINT and SIGTERM handlers: the first signal asks the running computation to
/// stop (the flows and the cap iteration end with `INTERRUPTED`, the report is written, no
/// partial output); with `second_signal_ends`, a second one ends the program at once
void install_interrupt_handlers(bool second_signal_ends = true);
/// true once SIGINT or SIGTERM was received, or when the interrupt poll of the calling thread's
/// run hooks says so (the Python module: Ctrl-C in the interpreter)
bool interrupt_requested();
/// how many were received
int interrupt_count();
/// the signal received (0 if none)
int interrupt_signal();
/// the message of an interrupted run
std::string interrupt_message();

// ------------------------------------------------------------------------------------------------
// run hooks: what a caller other than the program (the Python module) sees of a run in its thread

/// the hooks of the runs of one thread: `interrupt` is polled where the program checks for Ctrl-C
/// (true stops the run with INTERRUPTED); `progress` sees every flow iteration (its stage prefix,
/// "" or "flow " or "texture map ", the iteration and max |k - k*|) and returns false to stop
struct Run_hooks
{
  std::function<bool()> interrupt;
  std::function<bool(const std::string& stage, std::size_t iteration, double error)> progress;
};
/// installs `hooks` for the calling thread until the guard ends (null: none); not copied into
/// other threads (the flows call their callbacks from the thread that runs them)
class Run_hooks_guard
{
public:
  explicit Run_hooks_guard(const Run_hooks* hooks);
  ~Run_hooks_guard();
  Run_hooks_guard(const Run_hooks_guard&) = delete;
  Run_hooks_guard& operator=(const Run_hooks_guard&) = delete;
private:
  const Run_hooks* previous_;
};

// ------------------------------------------------------------------------------------------------
// option values (CLI11 validators with the program's own messages)

/// a finite number, all of the text
bool parse_double(const std::string& s, double& value);
/// a positive decimal integer of at most 18 digits
bool parse_positive_integer(const std::string& s, std::size_t& value);
/// validators: a finite number > 0; an integer >= 1 (at most 18 digits); a number in (lo, hi);
/// an integer in [lo, hi]
CLI::Validator positive_number();
CLI::Validator positive_integer();
CLI::Validator number_in_open_interval(double lo, double hi);
CLI::Validator integer_in_range(std::size_t lo, std::size_t hi);
/// `on` or `off`, stored as a bool
CLI::Option* add_on_off(CLI::App& app, const std::string& name, bool& value, const std::string& description);

// ------------------------------------------------------------------------------------------------
// paths and files

std::string lower(std::string s);
bool ends_with(const std::string& s, const std::string& suffix);
/// the file name of `path` without directories, without `.gz` and without its mesh extension
std::string stem_of(const std::string& path);
/// `path` without the extension of its file name (`out/map.obj` -> `out/map`; `out.d/map` stays)
std::string without_extension(const std::string& path);
/// true if `a` and `b` name the same file: equal strings, or both exist and are one inode
bool same_file(const std::string& a, const std::string& b);
/// `mkdir -p dir`; false with `error` set if a component cannot be made
bool make_directories(const std::string& dir, std::string& error);
/// `mkdir -p` of the directory of the file `path`
bool make_parent_directories(const std::string& path, std::string& error);
/// true if `path` is an existing directory
bool is_directory(const std::string& path);
/// the output rules of `ricci_flow disk`: without `-o`, OUT = ricci_flow_output/<default_name>.obj
/// and the report ricci_flow_output/<default_name>_report.json (or `--report`); with `-o OUT.obj`
/// and no `--report`, the report is `<OUT without extension>_report.json`
void resolve_output_paths(const std::string& output_option, const std::string& report_option,
                          const std::string& default_name, std::string& output_path, std::string& report_path);
/// a temporary name beside `path` (same directory, so that rename() is atomic)
std::string temporary_path_for(const std::string& path);
/// writes `text` to `path` through a temporary file renamed into place: `path` is either the old
/// file or the whole new one, never a partial file; `error` is set on failure
bool write_text_file(const std::string& path, const std::string& text, std::string& error);
/// runs `write(temporary)` and renames the temporary file to `path` if it returned OK (removes it
/// otherwise): the writers of the library write through this, so no partial output is left
RF::Status write_atomically(const std::string& path, const std::function<RF::Status(const std::string&)>& write);

// ------------------------------------------------------------------------------------------------
// reports

/// writes the report `j` (indent 2, a final newline) atomically; prints `wrote PATH` unless
/// quiet, and an error if it cannot be written (then returns false)
bool write_report_file(const std::string& path, const Json& j, bool quiet);
/// a number, or null when it is not finite
Json number_or_null(double x);
/// prints `ricci_flow: STATUS: message` on stderr
void print_failure(const std::string& status, const std::string& message);
/// the message of a FILE_NOT_WRITABLE failure
std::string not_writable(const std::string& detail);

// ------------------------------------------------------------------------------------------------
// progress (stderr; after one second, at most every 0.25 s)

struct Progress
{
  bool quiet = false;
  Clock::time_point start = Clock::now();
  Clock::time_point last = Clock::now();
  bool printed = false;
  /// true if a progress line may be printed now (and records it)
  bool due();
  /// callbacks that print the flow's iterations (prefixed) and stop it on Ctrl-C
  RF::Flow_callbacks flow_callbacks(const std::string& prefix);
};

// ------------------------------------------------------------------------------------------------
// reading

/// the input of a command after reading and the optional repair
struct Mesh_input
{
  bool have_soup = false;
  RF::Polygon_soup soup;             // as checked (after --repair's merge and reorientation)
  std::size_t file_vertices = 0;     // counts in the file
  std::size_t file_faces = 0;
  std::size_t unreferenced = 0;      // vertices of `soup` used by no face
  /// when --repair merged duplicate points: the file's points and faces (the faces oriented as
  /// in `soup`), and per file vertex its vertex in `soup`; empty otherwise
  RF::Polygon_soup file;
  std::vector<std::size_t> soup_vertex;
  std::vector<std::string> repairs;  // what --repair changed
  std::string reader;                // "ricci_flow" or "cgal"
  bool merged() const { return !soup_vertex.empty(); }
  /// the points and faces the outputs are written with (the file's, in file order)
  const RF::Polygon_soup& output_soup() const { return merged() ? file : soup; }
  /// the soup vertex of the output vertex `i`
  std::size_t soup_vertex_of(std::size_t i) const { return merged() ? soup_vertex[i] : i; }
};

/// reads `path` into `in` (the package's reader for OFF, OBJ, PLY and STL, plain or .gz; CGAL's
/// reader for the other formats it knows); OK or the status with its message
RF::Status read_mesh_file(const std::string& path, Mesh_input& in, std::string& message);
/// --repair, before the checks: merges points with equal coordinates (a mesh split at texture
/// seams becomes one surface); recorded in `in.repairs`
void merge_duplicate_points(Mesh_input& in);
/// --repair, after the checks reported INCONSISTENT_ORIENTATION: re-orients faces consistently
/// (the majority of each component keeps its orientation); recorded in `in.repairs`
void reorient(Mesh_input& in);
/// the number of vertices of `soup` used by no face
std::size_t count_unreferenced(const RF::Polygon_soup& soup);

// ------------------------------------------------------------------------------------------------
// commands

/// what a command would write to one OBJ file, kept in memory (`Memory_run`)
struct Mesh_output
{
  std::string name;                                      // the file's name (deform: frame_NNNN.obj)
  std::vector<std::array<double, 3> > points;            // the v lines, in file order
  std::vector<std::array<std::size_t, 3> > triangles;    // the f lines
  std::vector<std::array<double, 2> > uv;                // the vt lines (empty: none)
  std::vector<std::array<std::size_t, 3> > uv_index;     // per face, its corners' vt (empty: vt per vertex)
};

/// a run of a command in memory (the Python module): the input given as a soup instead of a file
/// (or `paths.input` read as usual when `have_soup` is false), no file written: the OBJ content
/// and the report are kept here; files named by options (cones, corners, scale) may be texts
/// given here by name instead
struct Memory_run
{
  bool have_soup = false;
  RF::Polygon_soup soup;                                 // the input (have_soup)
  std::map<std::string, std::string> texts;              // "file name" -> content
  std::vector<Mesh_output> meshes;                       // what the run would have written as OBJ
  Json report;                                           // the report (also on failure)
  bool have_report = false;
};

/// where one run of a command writes
struct Run_paths
{
  std::string input;
  std::string output;  // disk, cap, uniformize: OUT.obj; deform: DIR; empty: the command's default
  std::string report;  // empty: the command's default
  Memory_run* memory = nullptr; // non-null: a run in memory, nothing read but `input` if given, nothing written
};

/// the input of a run: `paths.memory`'s soup, or the file `paths.input` (read_mesh_file())
RF::Status read_input(const Run_paths& paths, Mesh_input& in, std::string& message);
/// the text file `filename` named by an option, or the memory run's text of that name; null if
/// it cannot be opened
std::unique_ptr<std::istream> open_input_text(const Run_paths& paths, const std::string& filename);
/// the report of a run: written to `path` (write_report_file()), or kept in the memory run
bool write_run_report(const Run_paths& paths, const std::string& path, const Json& j, bool quiet);
/// an OBJ file of a run: written atomically to `path` (per-vertex vt when `m.uv_index` is empty),
/// or kept in the memory run as `m` named `path`; `uv_low` are the binary128 low parts (null:
/// none; not kept in memory)
RF::Status write_run_obj(const Run_paths& paths, const std::string& path, Mesh_output m, const std::string& header,
                         const std::vector<std::array<double, 2> >* uv_low = nullptr,
                         const RF::IO::Obj_material* material = nullptr);

/// a command of the program (`disk`, `cap`, `deform`, and later ones): its options, one run on
/// one input, and what `batch` needs to run it over many inputs
class Command
{
public:
  virtual ~Command() {}
  /// the command's name on the command line
  virtual const char* name() const = 0;
  /// one line for the program's help
  virtual const char* summary() const = 0;
  /// adds the command's own options to `app` (not INPUT, -o, --report, --quiet, which the
  /// program and batch add), and its description (the help's footer: CLI11 shows the
  /// description in the list of commands); `for_batch` is true for `ricci_flow batch COMMAND`
  virtual void add_options(CLI::App& app, bool for_batch) = 0;
  /// the checks across options that CLI11 cannot express; throws CLI::ValidationError
  virtual void check_options() const {}
  /// runs the command on `paths`; returns the exit code (0 success, 1 failure)
  virtual int run(const Run_paths& paths, bool quiet) = 0;
  /// the paths of one batch run: OUTDIR/<name>.json and the outputs beside it
  virtual Run_paths batch_paths(const std::string& input, const std::string& outdir, const std::string& name) const
  {
    Run_paths p;
    p.input = input;
    p.output = outdir + "/" + name + ".obj";
    p.report = outdir + "/" + name + ".json";
    return p;
  }
  /// writes a report for a run that ended without writing its own (the batch's child was killed):
  /// the command's report with every field unknown, the status and the message
  virtual bool write_failure_report(const Run_paths& paths, const std::string& status, const std::string& message) = 0;
  /// the columns batch.csv adds after the common ones, and their values from a report
  virtual std::vector<std::string> csv_columns() const { return {}; }
  virtual std::vector<std::string> csv_values(const Json& /*report*/) const { return {}; }
  /// the `iterations`, `max_curvature_error` and `flips` of batch.csv from a report
  virtual std::string csv_iterations(const Json& report) const;
  virtual std::string csv_max_curvature_error(const Json& report) const;
  virtual std::string csv_flips(const Json& report) const;
};

/// the commands (a fresh instance each call)
std::unique_ptr<Command> make_disk_command();
std::unique_ptr<Command> make_cap_command();
std::unique_ptr<Command> make_deform_command();
std::unique_ptr<Command> make_uniformize_command();
/// the names of the commands batch can run, and the command of a name (null if unknown)
std::vector<std::string> command_names();
std::unique_ptr<Command> make_command(const std::string& name);

/// adds `ricci_flow batch` to `app`; returns the function that runs it after parsing
std::function<int()> add_batch_command(CLI::App& app);

/// adds `ricci_flow gallery` to `app` (gallery.cpp); returns the function that runs it after parsing
std::function<int()> add_gallery_command(CLI::App& app);

/// a JSON value as CSV text: numbers in the shortest form, null as empty, strings quoted where
/// needed
std::string csv_text(const Json& value);
std::string csv_quote(const std::string& s);

} // namespace ricci_flow_cli

#endif // RICCI_FLOW_PROGRAM_H
