// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers
//
// batch.cpp: `ricci_flow batch COMMAND INPUT... -o OUTDIR [--shard K/N] [COMMAND's options]` runs
// one command over files, folders and list files, one child process per mesh (a mesh that fails,
// or crashes, is a line of batch.csv, never the end of the run), and `ricci_flow batch --merge
// DIR... -o OUTDIR` joins the folders of the shards of one run.

#include "program.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace ricci_flow_cli {
namespace {

namespace fs = std::filesystem;

const char* const batch_description =
  "Runs one command over many meshes: files, folders (every mesh file in them and in their\n"
  "subfolders, sorted by path) and list files (@LIST: one path a line, '#' starts a comment),\n"
  "in the order given. Each mesh runs in a child process; OUTDIR/<name>.json is its report and\n"
  "its outputs lie beside it (disk, cap, uniformize: <name>.obj; deform: the folder <name>/), where <name> is\n"
  "the mesh's file name without extensions (<name>-<k> for the k-th of several meshes with one\n"
  "name). OUTDIR/batch.csv has one line per mesh, the header first; a mesh that fails is a line\n"
  "with its status (a child that crashed or passed --timeout: INTERNAL_ERROR or\n"
  "TIME_LIMIT_REACHED, with a report written for it), never the end of the run.\n"
  "OUTDIR/batch.json records the command, its options, the shard and the whole list.\n"
  "\n"
  "  ricci_flow batch --merge DIR... -o OUTDIR\n"
  "joins the folders of the N shards of one run (any order) into OUTDIR: its batch.csv equals\n"
  "the unsharded run's (timings aside), in the same order.";

const char* const batch_footer =
  "--shard K/N defaults to the Slurm array task (SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT,\n"
  "SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_STEP) where those are set.\n"
  "Ctrl-C (SIGINT) or SIGTERM stops the mesh that runs (its line says INTERRUPTED) and the run;\n"
  "batch.csv then holds the meshes handled so far.\n"
  "exit codes: 0 every mesh was handled (whatever its status), 1 not every mesh was handled (an\n"
  "OUTDIR that cannot be written, an interruption), 2 usage error";

/// the extensions of the mesh files a folder contributes
bool is_mesh_file_name(const std::string& name)
{
  std::string n = lower(name);
  if(ends_with(n, ".gz")) n.resize(n.size() - 3);
  for(const char* e : {".off", ".obj", ".ply", ".stl", ".ts"})
    if(ends_with(n, e)) return true;
  return false;
}

/// the meshes of the INPUT arguments, in order (folders sorted by path, duplicates dropped)
bool expand_inputs(const std::vector<std::string>& args, std::vector<std::string>& meshes, std::string& error)
{
  std::set<std::string> seen;
  auto add = [&](const std::string& p) {
    if(seen.insert(p).second) meshes.push_back(p);
  };
  for(const std::string& a : args) {
    if(!a.empty() && a[0] == '@') {
      std::ifstream in(a.substr(1));
      if(!in) { error = "cannot read the list file '" + a.substr(1) + "'"; return false; }
      std::string line;
      while(std::getline(in, line)) {
        const std::size_t hash = line.find('#');
        if(hash != std::string::npos) line.resize(hash);
        while(!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
        std::size_t b = 0;
        while(b < line.size() && std::isspace(static_cast<unsigned char>(line[b]))) ++b;
        if(b < line.size()) add(line.substr(b));
      }
    } else if(is_directory(a)) {
      std::vector<std::string> found;
      std::error_code ec;
      for(fs::recursive_directory_iterator it(a, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
          it.increment(ec))
        if(it->is_regular_file(ec) && is_mesh_file_name(it->path().filename().string())) found.push_back(it->path().string());
      if(ec) { error = "cannot list the folder '" + a + "': " + ec.message(); return false; }
      std::sort(found.begin(), found.end());
      for(const std::string& f : found) add(f);
    } else
      add(a); // a file (a missing one is a line with FILE_NOT_READABLE)
  }
  return true;
}

/// unique output names: the stem, or <stem>-<k> for the k-th (from 1) of several with one stem
std::vector<std::string> output_names(const std::vector<std::string>& meshes)
{
  std::map<std::string, std::size_t> count, seen;
  for(const std::string& m : meshes) ++count[stem_of(m)];
  std::vector<std::string> names;
  for(const std::string& m : meshes) {
    const std::string s = stem_of(m);
    names.push_back(count[s] == 1 ? s : s + "-" + std::to_string(++seen[s]));
  }
  return names;
}

/// parses K/N (1 <= K <= N)
bool parse_shard(const std::string& text, std::size_t& k, std::size_t& n)
{
  const std::size_t slash = text.find('/');
  if(slash == std::string::npos) return false;
  return parse_positive_integer(text.substr(0, slash), k) && parse_positive_integer(text.substr(slash + 1), n) && k <= n;
}

/// the shard of a Slurm array task, if the variables are set
bool slurm_shard(std::size_t& k, std::size_t& n, std::string& error)
{
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if(id == nullptr || count == nullptr) return false;
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  const char* step = std::getenv("SLURM_ARRAY_TASK_STEP");
  long long i = 0, c = 0, lo = 1, st = 1;
  auto number = [](const char* s, long long& v) {
    char* end = nullptr;
    errno = 0;
    v = std::strtoll(s, &end, 10);
    return end != s && *end == '\0' && errno == 0;
  };
  if(!number(id, i) || !number(count, c) || (min && !number(min, lo)) || (step && !number(step, st)) || c < 1 || st < 1 ||
     i < lo || (i - lo) % st != 0 || (i - lo) / st >= c) {
    error = "the Slurm array variables do not give a shard (SLURM_ARRAY_TASK_ID=" + std::string(id) +
            ", SLURM_ARRAY_TASK_COUNT=" + count + ")";
    return true;
  }
  k = std::size_t((i - lo) / st + 1);
  n = std::size_t(c);
  return true;
}

std::string one_line(std::string s)
{
  for(char& c : s) if(c == '\n' || c == '\r') c = ' ';
  return s;
}

/// the common columns of batch.csv
const char* const common_columns = "mesh,status,seconds_total,iterations,max_curvature_error,flips,vertices,faces,genus,boundaries";

std::string csv_header(const Command& command)
{
  std::string h = common_columns;
  for(const std::string& c : command.csv_columns()) h += "," + c;
  return h + ",peak_rss_mb,report,message";
}

/// the line of batch.csv of one mesh, from its report (or from the parent's account of it)
std::string csv_line(const Command& command, const std::string& mesh, const Json& r, double peak_rss_mb,
                     const std::string& report_name)
{
  auto field = [&r](const char* key) { return r.contains(key) ? csv_text(r[key]) : std::string(); };
  std::string l = csv_quote(mesh) + "," + field("status") + "," + field("seconds_total") + "," + command.csv_iterations(r) +
                  "," + command.csv_max_curvature_error(r) + "," + command.csv_flips(r) + "," + field("vertices") + "," +
                  field("faces") + "," + field("genus") + "," + field("boundaries");
  for(const std::string& v : command.csv_values(r)) l += "," + v;
  char rss[32];
  std::snprintf(rss, sizeof rss, "%.1f", peak_rss_mb);
  l += "," + std::string(peak_rss_mb > 0 ? rss : "") + "," + csv_quote(report_name) + "," +
       csv_quote(one_line(r.contains("message") && r["message"].is_string() ? r["message"].get<std::string>() : std::string()));
  return l;
}

bool read_json_file(const std::string& path, Json& j)
{
  std::ifstream in(path);
  if(!in) return false;
  j = Json::parse(in, nullptr, false);
  return !j.is_discarded() && j.is_object();
}

/// what one child run gave
struct Child_result
{
  int exit_code = -1;
  int signal = 0;          // the signal that ended it
  bool timed_out = false;
  double peak_rss_mb = 0;
  double seconds = 0;
};

/// runs `command` on `paths` in a child process; `timeout` seconds (0: none)
Child_result run_child(Command& command, const Run_paths& paths, double timeout)
{
  Child_result r;
  std::fflush(stdout);
  std::fflush(stderr);
  const Clock::time_point start = Clock::now();
  const pid_t pid = fork();
  if(pid < 0) {
    r.exit_code = 1;
    return r;
  }
  if(pid == 0) {
    // the child: its own process group, so that a terminal's Ctrl-C reaches the batch only,
    // which passes it on exactly once
    setpgid(0, 0);
    install_interrupt_handlers(false);
    int code = 1;
    try {
      code = command.run(paths, true);
    } catch(const std::bad_alloc&) {
      command.write_failure_report(paths, RF::status_name(RF::Status::OUT_OF_MEMORY), RF::status_message(RF::Status::OUT_OF_MEMORY));
    } catch(const std::exception& e) {
      command.write_failure_report(paths, RF::status_name(RF::Status::INTERNAL_ERROR),
                                   std::string(RF::status_message(RF::Status::INTERNAL_ERROR)) + " (" + e.what() + ")");
    } catch(...) {
      command.write_failure_report(paths, RF::status_name(RF::Status::INTERNAL_ERROR), RF::status_message(RF::Status::INTERNAL_ERROR));
    }
    std::fflush(stdout);
    std::fflush(stderr);
    _exit(code);
  }
  setpgid(pid, pid);
  bool forwarded = false;
  int status = 0;
  struct rusage usage;
  std::memset(&usage, 0, sizeof usage);
  for(;;) {
    const pid_t w = wait4(pid, &status, WNOHANG, &usage);
    if(w == pid) break;
    if(w < 0 && errno != EINTR) break;
    if(interrupt_requested() && !forwarded) {
      kill(pid, interrupt_signal());
      forwarded = true;
    }
    if(interrupt_count() > 1) {
      // a second Ctrl-C: end the child and the batch at once
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      std::signal(SIGINT, SIG_DFL);
      std::raise(SIGINT);
    }
    if(timeout > 0 && !r.timed_out && seconds_since(start) > timeout) {
      kill(pid, SIGKILL);
      r.timed_out = true;
    }
    usleep(5000);
  }
  r.seconds = seconds_since(start);
  r.peak_rss_mb = double(usage.ru_maxrss) / 1024.0; // kilobytes on Linux
  if(WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  else if(WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

// ------------------------------------------------------------------------------------------------
// the run

struct Batch_options
{
  std::vector<std::string> inputs;
  std::string outdir;
  std::string shard;
  double timeout = 0;
  bool quiet = false;
};

int run_batch(Command& command, const Batch_options& o, const std::vector<std::string>& forwarded)
{
  install_interrupt_handlers(false); // the wait loop handles a second signal
  std::size_t k = 1, n = 1;
  if(!o.shard.empty()) {
    if(!parse_shard(o.shard, k, n)) throw CLI::ValidationError("--shard needs K/N with 1 <= K <= N, got '" + o.shard + "'");
  } else {
    std::string error;
    if(slurm_shard(k, n, error) && !error.empty()) throw CLI::ValidationError(error);
  }
  std::vector<std::string> meshes;
  std::string error;
  if(!expand_inputs(o.inputs, meshes, error)) {
    print_failure(RF::status_name(RF::Status::FILE_NOT_READABLE), error);
    return 1;
  }
  const std::vector<std::string> names = output_names(meshes);
  if(!make_directories(o.outdir, error)) {
    print_failure(RF::status_name(RF::Status::FILE_NOT_WRITABLE), not_writable(error));
    return 1;
  }
  std::vector<std::size_t> mine;
  for(std::size_t i = k - 1; i < meshes.size(); i += n) mine.push_back(i);

  Json meta;
  meta["schema_version"] = 1;
  meta["command"] = command.name();
  meta["options"] = forwarded;
  meta["shard"] = {k, n};
  meta["meshes"] = meshes;
  meta["names"] = names;
  meta["handled"] = 0;
  const std::string csv_path = o.outdir + "/batch.csv";
  const std::string meta_path = o.outdir + "/batch.json";
  std::string csv = csv_header(command) + "\n";
  auto save = [&](bool final_write) {
    std::string e;
    const bool ok = write_text_file(csv_path, csv, e) && write_text_file(meta_path, meta.dump(2) + "\n", e);
    if(!ok) print_failure(RF::status_name(RF::Status::FILE_NOT_WRITABLE), not_writable(csv_path + ": " + e));
    if(ok && final_write && !o.quiet) std::printf("wrote %s\n", csv_path.c_str());
    return ok;
  };
  if(!save(false)) return 1;
  if(!o.quiet)
    std::fprintf(stderr, "batch %s: %zu meshes%s\n", command.name(), mine.size(),
                 n > 1 ? (" (shard " + std::to_string(k) + "/" + std::to_string(n) + " of " + std::to_string(meshes.size()) + ")").c_str() : "");
  std::size_t handled = 0;
  for(std::size_t j = 0; j < mine.size(); ++j) {
    if(interrupt_requested()) break;
    const std::size_t i = mine[j];
    const Run_paths paths = command.batch_paths(meshes[i], o.outdir, names[i]);
    std::remove(paths.report.c_str()); // a report left by an earlier run is not this run's
    const Child_result c = run_child(command, paths, o.timeout);
    Json report;
    const bool have_report = read_json_file(paths.report, report);
    if(!have_report || c.timed_out || c.signal != 0) {
      // the child ended without its report: the batch writes one for it
      std::string status = RF::status_name(RF::Status::INTERNAL_ERROR), message;
      if(c.timed_out) {
        status = RF::status_name(RF::Status::TIME_LIMIT_REACHED);
        message = "the run passed the batch's --timeout of " + Json(o.timeout).dump() + " s and was killed";
      } else if(c.signal != 0)
        message = "the run was ended by signal " + std::to_string(c.signal) + " (" + strsignal(c.signal) + ")";
      else
        message = "the run wrote no report (exit code " + std::to_string(c.exit_code) + ")";
      if(interrupt_requested() && !c.timed_out) {
        status = RF::status_name(RF::Status::INTERRUPTED);
        message = interrupt_message();
      }
      command.write_failure_report(paths, status, message);
      if(!read_json_file(paths.report, report)) {
        report = Json::object();
        report["status"] = status;
        report["message"] = message;
      }
      report["seconds_total"] = c.seconds;
    }
    const std::string report_name = paths.report.substr(o.outdir.size() + 1);
    csv += csv_line(command, meshes[i], report, c.peak_rss_mb, report_name) + "\n";
    const bool interrupted = report.value("status", std::string()) == RF::status_name(RF::Status::INTERRUPTED);
    if(!interrupted) ++handled;
    meta["handled"] = handled;
    if(!o.quiet) {
      std::fprintf(stderr, "[%zu/%zu] %s: %s (%.2f s)\n", j + 1, mine.size(), meshes[i].c_str(),
                   report.value("status", std::string("?")).c_str(), c.seconds);
      std::fflush(stderr);
    }
    if(!save(false)) return 1;
    if(interrupted) break;
  }
  if(!save(true)) return 1;
  if(handled != mine.size()) {
    print_failure(RF::status_name(RF::Status::INTERRUPTED),
                  interrupt_message() + ": " + std::to_string(handled) + " of " + std::to_string(mine.size()) + " meshes handled");
    return 1;
  }
  return 0;
}

// ------------------------------------------------------------------------------------------------
// --merge

/// the records of a batch.csv after its header (one line each: messages are written on one line)
bool read_csv(const std::string& path, std::string& header, std::vector<std::string>& lines)
{
  std::ifstream in(path);
  if(!in) return false;
  if(!std::getline(in, header)) return false;
  std::string l;
  while(std::getline(in, l)) if(!l.empty()) lines.push_back(l);
  return true;
}

int run_merge(const std::vector<std::string>& dirs, const std::string& outdir, bool quiet)
{
  auto failure = [](RF::Status s, const std::string& m) {
    print_failure(RF::status_name(s), m);
    return 1;
  };
  struct Shard { std::string dir; Json meta; std::string header; std::vector<std::string> lines; };
  std::vector<Shard> shards;
  for(const std::string& d : dirs) {
    Shard s;
    s.dir = d;
    while(s.dir.size() > 1 && s.dir.back() == '/') s.dir.pop_back();
    if(!read_json_file(s.dir + "/batch.json", s.meta))
      return failure(RF::Status::FILE_NOT_READABLE, "'" + s.dir + "/batch.json' cannot be read: not the folder of a batch run");
    if(!read_csv(s.dir + "/batch.csv", s.header, s.lines))
      return failure(RF::Status::FILE_NOT_READABLE, "'" + s.dir + "/batch.csv' cannot be read");
    shards.push_back(s);
  }
  const Json& first = shards.front().meta;
  const std::size_t n = first["shard"][1].get<std::size_t>();
  const Json meshes = first["meshes"];
  std::vector<const Shard*> by_k(n + 1, nullptr);
  for(const Shard& s : shards) {
    if(s.meta["command"] != first["command"] || s.meta["options"] != first["options"] || s.meta["meshes"] != meshes ||
       s.meta["shard"][1].get<std::size_t>() != n || s.header != shards.front().header)
      return failure(RF::Status::INVALID_PARAMETER,
                     "'" + s.dir + "' is not a shard of the same run as '" + shards.front().dir +
                     "' (command, options, mesh list and shard count must agree)");
    const std::size_t k = s.meta["shard"][0].get<std::size_t>();
    if(k < 1 || k > n || by_k[k] != nullptr)
      return failure(RF::Status::INVALID_PARAMETER, "shard " + std::to_string(k) + "/" + std::to_string(n) + " is given twice");
    by_k[k] = &s;
  }
  for(std::size_t k = 1; k <= n; ++k)
    if(by_k[k] == nullptr)
      return failure(RF::Status::INVALID_PARAMETER, "shard " + std::to_string(k) + "/" + std::to_string(n) + " is missing");
  std::string error;
  if(!make_directories(outdir, error)) return failure(RF::Status::FILE_NOT_WRITABLE, not_writable(error));
  std::string csv = shards.front().header + "\n";
  std::size_t handled = 0;
  std::vector<std::size_t> next(n + 1, 0);
  const Json names = first["names"];
  for(std::size_t i = 0; i < meshes.size(); ++i) {
    const std::size_t k = i % n + 1;
    const Shard& s = *by_k[k];
    if(next[k] >= s.lines.size()) continue; // this shard stopped before mesh i (interrupted)
    csv += s.lines[next[k]++] + "\n";
    ++handled;
    // the mesh's files: <name>.json, <name>.obj, <name>_subdivision.obj, the folder <name>/
    const std::string name = names[i].get<std::string>();
    std::error_code ec;
    for(const std::string& f : {name + ".json", name + ".obj", name + "_subdivision.obj", name}) {
      const fs::path from = fs::path(s.dir) / f;
      if(!fs::exists(from, ec) || fs::equivalent(from, fs::path(outdir) / f, ec)) continue;
      fs::copy(from, fs::path(outdir) / f, fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
      if(ec) return failure(RF::Status::FILE_NOT_WRITABLE, not_writable("copying '" + from.string() + "': " + ec.message()));
    }
  }
  Json meta = first;
  meta["shard"] = {1, 1};
  meta["handled"] = handled;
  meta["merged_from"] = dirs;
  if(!write_text_file(outdir + "/batch.csv", csv, error) || !write_text_file(outdir + "/batch.json", meta.dump(2) + "\n", error))
    return failure(RF::Status::FILE_NOT_WRITABLE, not_writable(outdir + ": " + error));
  if(!quiet) std::printf("wrote %s/batch.csv (%zu of %zu meshes)\n", outdir.c_str(), handled, meshes.size());
  return handled == meshes.size() ? 0 : 1;
}

} // namespace

std::function<int()> add_batch_command(CLI::App& app)
{
  CLI::App* batch = app.add_subcommand("batch", "run a command over many meshes (files, folders, @LIST), optionally in shards");
  batch->footer(std::string(batch_description) + "\n\n" + batch_footer);
  auto merge = std::make_shared<std::vector<std::string> >();
  auto merge_out = std::make_shared<std::string>();
  auto merge_quiet = std::make_shared<bool>(false);
  batch->add_option("--merge", *merge, "join the folders of the shards of one run")->type_name("DIR...");
  batch->add_option("-o,--output", *merge_out, "with --merge: the output folder")->type_name("OUTDIR");
  batch->add_flag("--quiet", *merge_quiet, "with --merge: no 'wrote' line");
  batch->require_subcommand(0, 1);

  struct Entry
  {
    std::unique_ptr<Command> command;
    CLI::App* app = nullptr;
    Batch_options options;
  };
  auto entries = std::make_shared<std::vector<Entry> >();
  for(const std::string& name : command_names()) {
    Entry e;
    e.command = make_command(name);
    entries->push_back(std::move(e));
  }
  for(Entry& e : *entries) {
    e.app = batch->add_subcommand(e.command->name(), std::string("batch ") + e.command->summary());
    e.app->add_option("INPUT", e.options.inputs, "mesh files, folders and @LIST files")->required()->type_name("INPUT...");
    e.app->add_option("-o,--output", e.options.outdir, "the output folder (created if missing)")->required()->type_name("OUTDIR");
    e.app->add_option("--shard", e.options.shard, "run the K-th of N shards: every N-th mesh of the list from the K-th")
      ->type_name("K/N");
    e.app->add_option("--timeout", e.options.timeout,
                      "seconds after which a mesh's run is killed (TIME_LIMIT_REACHED; default none)")
      ->check(positive_number())->type_name("S");
    e.app->add_flag("--quiet", e.options.quiet, "no progress lines and no 'wrote' line");
    e.command->add_options(*e.app, true);
    e.app->footer(std::string("Runs `ricci_flow ") + e.command->name() + "` over many meshes (see ricci_flow batch --help); " +
                  "its options are those above after --quiet.");
  }
  return [batch, entries, merge, merge_out, merge_quiet]() -> int {
    if(!merge->empty()) {
      if(!batch->get_subcommands().empty()) throw CLI::ValidationError("--merge takes no COMMAND");
      if(merge_out->empty()) throw CLI::ValidationError("--merge needs -o OUTDIR");
      return run_merge(*merge, *merge_out, *merge_quiet);
    }
    for(Entry& e : *entries)
      if(e.app->parsed()) {
        e.command->check_options();
        // the command's options as given, for batch.json (and for --merge to compare shards)
        std::vector<std::string> forwarded;
        for(const CLI::Option* opt : e.app->get_options()) {
          const std::string n = opt->get_name(false, true);
          if(opt->count() == 0 || n == "INPUT" || n == "-o,--output" || n == "--shard" || n == "--quiet" || n == "--timeout" ||
             n == "-h,--help")
            continue;
          std::string t = n;
          for(const std::string& v : opt->results()) t += " " + v;
          forwarded.push_back(t);
        }
        return run_batch(*e.command, e.options, forwarded);
      }
    throw CLI::ValidationError("batch needs a COMMAND (" + std::string("disk, cap, deform or uniformize") + ") or --merge");
  };
}

} // namespace ricci_flow_cli
