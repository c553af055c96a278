// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The reports of the command-line program in its tests (test_cli.cpp, test_cap_commands.cpp):
// - reading one with nlohmann-json (strict: NaN and Infinity are not JSON, and a report that
//   holds one is a failure named as such), and accessors for its members;
// - the report validator: every report the tests see is recorded with its command (disk, cap,
//   deform, batch) and a copy of its bytes at that moment (a later run may overwrite the file);
//   `validate_recorded_reports()`, at the end of the program, checks them all against the JSON
//   Schemas of doc/Ricci_flow/schema/ in one call of `scripts/validate_reports.py --list FILE`,
//   one check per report (a failure names the report, where it came from and the reason). Where
//   python3 or its jsonschema package is absent, that is a visible skip.
// - `Run_report_recorder`: the reports a run of the program writes, found from its arguments
//   (the program's output rules: -o, --report, the default ricci_flow_output/ names, batch's
//   OUTDIR/<name>.json and batch.json), recorded when the run wrote them.
// The schema decides the types and the presence of the keys; the tests check values and meanings.

#ifndef RICCI_FLOW_TEST_REPORT_CHECKS_H
#define RICCI_FLOW_TEST_REPORT_CHECKS_H

#include "program_runner.h"
#include "ricci_flow_test.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <sys/stat.h>

#ifndef RICCI_FLOW_SOURCE_DIR
#error "RICCI_FLOW_SOURCE_DIR must name the source tree (for scripts/validate_reports.py)"
#endif
#ifndef RICCI_FLOW_PYTHON
#define RICCI_FLOW_PYTHON "python3"
#endif

namespace report_checks {

/// reports keep their keys in order (as the program writes them)
typedef nlohmann::ordered_json Json;

inline bool file_exists(const std::string& path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

// ------------------------------------------------------------------------------------------------
// accessors

/// the string member `key` of `j`, or "<not a string>"
inline std::string str_of(const Json& j, const std::string& key)
{
  if(!j.is_object()) return "<not a string>";
  const auto it = j.find(key);
  return (it != j.end() && it->is_string()) ? it->get<std::string>() : std::string("<not a string>");
}

/// the number member `key` of `j`, or NaN
inline double num_of(const Json& j, const std::string& key)
{
  if(!j.is_object()) return std::nan("");
  const auto it = j.find(key);
  return (it != j.end() && it->is_number()) ? it->get<double>() : std::nan("");
}

/// true if `key` is present and null
inline bool is_null(const Json& j, const std::string& key)
{
  if(!j.is_object()) return false;
  const auto it = j.find(key);
  return it != j.end() && it->is_null();
}

/// true if `key` is present and the boolean `value`
inline bool is_bool(const Json& j, const std::string& key, bool value)
{
  if(!j.is_object()) return false;
  const auto it = j.find(key);
  return it != j.end() && it->is_boolean() && it->get<bool>() == value;
}
inline bool is_true(const Json& j, const std::string& key) { return is_bool(j, key, true); }
inline bool is_false(const Json& j, const std::string& key) { return is_bool(j, key, false); }

/// the member `key` of `j`, or null
inline const Json& member(const Json& j, const std::string& key)
{
  static const Json null_json;
  if(!j.is_object()) return null_json;
  const auto it = j.find(key);
  return it != j.end() ? *it : null_json;
}

/// the number of items of the array `key` (0 if it is not an array)
inline std::size_t array_size(const Json& j, const std::string& key)
{
  const Json& a = member(j, key);
  return a.is_array() ? a.size() : 0;
}

// ------------------------------------------------------------------------------------------------
// reading

inline std::string read_all(const std::string& path)
{
  std::ifstream f(path.c_str(), std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// true if `text`, outside string literals, holds a word other than true, false and null (for
/// example nan, inf, NaN, Infinity): what a writer of non-finite numbers leaves
inline bool has_bare_words(const std::string& text)
{
  bool in_string = false;
  for(std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if(in_string) {
      if(c == '\\') ++i;
      else if(c == '"') in_string = false;
      continue;
    }
    if(c == '"') { in_string = true; continue; }
    if(std::isalpha(static_cast<unsigned char>(c))) {
      std::size_t j = i;
      while(j < text.size() && std::isalpha(static_cast<unsigned char>(text[j]))) ++j;
      const std::string w = text.substr(i, j - i);
      // an exponent marker directly after a digit is part of a number
      const bool exponent = (w == "e" || w == "E") && i > 0 && std::isdigit(static_cast<unsigned char>(text[i - 1]));
      if(w != "true" && w != "false" && w != "null" && !exponent) return true;
      i = j - 1;
    }
  }
  return false;
}

/// parses `text` strictly (RFC 8259: nlohmann-json refuses NaN, Infinity, trailing commas,
/// comments); false with `error` set otherwise
inline bool parse_strict(const std::string& text, Json& j, std::string& error)
{
  try {
    j = Json::parse(text, nullptr, true, false);
    return true;
  } catch(const Json::parse_error& e) {
    error = e.what();
    return false;
  }
}

// ------------------------------------------------------------------------------------------------
// the validator

class Report_validator
{
public:
  /// where the copies of the recorded reports go (a directory of the test's own); `root`, if
  /// given, is the test's temporary directory: every `.json` file in it must have been recorded
  void set_directory(const std::string& dir, const std::string& root = std::string())
  {
    dir_ = dir;
    root_ = root;
    mkdir(dir_.c_str(), 0777);
  }

  /// records the report at `path` (if it exists) for `command` (disk, cap, deform, uniformize, batch), with a
  /// copy of its bytes now; the same bytes at the same path are recorded once
  void record(const std::string& command, const std::string& path, const std::string& context)
  {
    if(dir_.empty() || !file_exists(path)) return;
    paths_.insert(std::filesystem::path(path).lexically_normal().string());
    const std::string bytes = read_all(path);
    if(!seen_.insert(path + '\n' + bytes).second) return;
    Entry e;
    e.command = command;
    e.path = path;
    e.context = context;
    e.copy = dir_ + "/" + std::to_string(entries_.size()) + "_" + command + ".json";
    std::ofstream f(e.copy.c_str(), std::ios::binary);
    f.write(bytes.data(), std::streamsize(bytes.size()));
    entries_.push_back(e);
  }

  std::size_t size() const { return entries_.size(); }

  /// the number of recorded reports of `command`
  std::size_t count(const std::string& command) const
  {
    std::size_t n = 0;
    for(const Entry& e : entries_) n += e.command == command;
    return n;
  }

  /// validates every recorded report in one call of scripts/validate_reports.py --list; one check
  /// per report; a skip where python3 or jsonschema is absent
  void validate_all()
  {
    if(!root_.empty()) {
      // every report the runs left in the temporary directory was recorded
      std::size_t unrecorded = 0;
      std::error_code ec;
      for(std::filesystem::recursive_directory_iterator it(root_, ec), end; !ec && it != end; it.increment(ec)) {
        const std::filesystem::path p = it->path().lexically_normal();
        if(!it->is_regular_file(ec) || p.extension() != ".json" || p.string().compare(0, dir_.size(), dir_) == 0) continue;
        if(paths_.count(p.string())) continue;
        ++unrecorded;
        RF_CHECK_MSG(false, "the report " + p.string() + " was written by a run but not recorded for validation");
      }
      std::printf("%zu reports recorded, %zu reports in the temporary directory not recorded\n", entries_.size(), unrecorded);
    }
    if(entries_.empty()) return;
    const std::string list = dir_ + "/list.txt";
    {
      std::ofstream f(list.c_str());
      for(const Entry& e : entries_) f << e.command << " " << e.copy << "\n";
    }
    // the interpreter CMake found, else python3 in PATH, else Debian's (python3-jsonschema)
    Run r;
    for(const char* python : {RICCI_FLOW_PYTHON, "python3", "/usr/bin/python3"}) {
      std::vector<std::string> argv = {python, std::string(RICCI_FLOW_SOURCE_DIR) + "/scripts/validate_reports.py", "--list", list};
      r = run_program(argv, dir_, dir_ + "/validate_stdout.txt", dir_ + "/validate_stderr.txt", 600);
      if(!(r.exited && (r.code == ricci_flow_test::skip_return_code || r.code == 127))) break;
    }
    if(r.exited && (r.code == ricci_flow_test::skip_return_code || r.code == 127)) {
      ricci_flow_test::skip("validating " + std::to_string(entries_.size()) + " reports against their JSON Schemas (" +
                            (r.code == 127 ? std::string("python3 is absent") : std::string("python3-jsonschema is absent")) + ")");
      return;
    }
    RF_CHECK_MSG(r.exited && (r.code == 0 || r.code == 1), "scripts/validate_reports.py --list: " + describe(r));
    std::map<std::string, std::string> verdict; // copy -> "" (valid) or the reason
    std::istringstream lines(r.out);
    std::string line;
    while(std::getline(lines, line)) {
      if(line.compare(0, 6, "valid ") == 0) verdict[line.substr(6)] = "";
      else if(line.compare(0, 8, "INVALID ") == 0) {
        const std::size_t colon = line.find(": ", 8);
        const std::string path = line.substr(8, colon == std::string::npos ? std::string::npos : colon - 8);
        verdict[path] = colon == std::string::npos ? std::string("invalid") : line.substr(colon + 2);
      }
    }
    std::size_t valid = 0;
    for(const Entry& e : entries_) {
      const auto it = verdict.find(e.copy);
      const std::string what = "report " + e.path + " (" + e.context + ") against " + e.command + ".schema.json";
      if(it == verdict.end()) { RF_CHECK_MSG(false, what + ": no verdict from validate_reports.py"); continue; }
      RF_CHECK_MSG(it->second.empty(), what + ": " + it->second);
      valid += it->second.empty();
    }
    std::printf("validated %zu reports against their JSON Schemas (disk %zu, cap %zu, deform %zu, uniformize %zu, batch %zu): %zu valid\n",
                entries_.size(), count("disk"), count("cap"), count("deform"), count("uniformize"), count("batch"), valid);
    std::fflush(stdout);
  }

private:
  struct Entry { std::string command, path, copy, context; };
  std::string dir_, root_;
  std::vector<Entry> entries_;
  std::set<std::string> seen_, paths_;
};

inline Report_validator& validator()
{
  static Report_validator v;
  return v;
}

/// reads the report of `command` at `path`: it exists, is strict JSON (no NaN, no Infinity) and
/// an object; records it for the validator; `ok` is false otherwise (each failure is a check)
inline Json load_report(const std::string& command, const std::string& path, const std::string& context, bool& ok)
{
  ok = false;
  const bool present = file_exists(path);
  RF_CHECK_MSG(present, context + ": no report " + path);
  if(!present) return Json();
  validator().record(command, path, context);
  const std::string text = read_all(path);
  RF_CHECK_MSG(!has_bare_words(text), context + ": non-JSON words (NaN, Infinity?) in the report " + path);
  Json j;
  std::string error;
  const bool parsed = parse_strict(text, j, error);
  RF_CHECK_MSG(parsed, context + ": the report " + path + " is not strict JSON: " + error);
  if(!parsed) return Json();
  RF_CHECK_MSG(j.is_object(), context + ": the report is not a JSON object");
  if(!j.is_object()) return Json();
  ok = true;
  return j;
}

// ------------------------------------------------------------------------------------------------
// the reports a run writes

/// the file name of `path` without directories, `.gz` and its extension (the program's stem_of)
inline std::string stem_of(const std::string& path)
{
  std::string name = path;
  while(!name.empty() && name.back() == '/') name.pop_back();
  const std::size_t slash = name.rfind('/');
  if(slash != std::string::npos) name = name.substr(slash + 1);
  std::string low = name;
  for(char& c : low) c = char(std::tolower(static_cast<unsigned char>(c)));
  if(low.size() >= 3 && low.compare(low.size() - 3, 3, ".gz") == 0) name.resize(name.size() - 3);
  const std::size_t dot = name.rfind('.');
  if(dot != std::string::npos && dot > 0) name.resize(dot);
  if(name.empty() || name == "." || name == "..") name = "mesh";
  return name;
}

/// `path` without the extension of its file name
inline std::string without_extension(const std::string& path)
{
  const std::size_t slash = path.rfind('/');
  const std::size_t name = (slash == std::string::npos) ? 0 : slash + 1;
  const std::size_t dot = path.rfind('.');
  return (dot != std::string::npos && dot > name) ? path.substr(0, dot) : path;
}

/// records the reports one run of the program writes: construct it with the run's working
/// directory and arguments before the run, call `after()` after it
class Run_report_recorder
{
public:
  Run_report_recorder(const std::string& cwd, const std::vector<std::string>& args) : cwd_(cwd)
  {
    if(args.empty()) return;
    command_ = args[0];
    context_ = "ricci_flow";
    for(const std::string& a : args) context_ += " " + a;
    if(context_.size() > 160) context_ = context_.substr(0, 157) + "...";
    std::vector<std::string> positional;
    std::string output, report;
    bool merge = false;
    const std::set<std::string> flags = {"--quiet", "--subdivision", "--repair", "--reject-unreferenced", "--dynamic-flips"};
    std::string batch_command;
    for(std::size_t i = 1; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&](const std::string& name, std::string& v) {
        if(a == name && i + 1 < args.size()) { v = args[++i]; return true; }
        if(a.compare(0, name.size() + 1, name + "=") == 0) { v = a.substr(name.size() + 1); return true; }
        return false;
      };
      if(value("-o", output) || value("--output", output) || value("--report", report)) continue;
      if(a == "--merge") { merge = true; continue; }
      if(a == "--flow") {
        char* end = nullptr;
        if(i + 1 < args.size()) {
          std::strtod(args[i + 1].c_str(), &end);
          if(end != args[i + 1].c_str() && *end == '\0') ++i;
        }
        continue;
      }
      if(flags.count(a) || a == "--") continue;
      if(!a.empty() && a[0] == '-') {
        if(a.find('=') == std::string::npos && i + 1 < args.size()) ++i;
        continue;
      }
      if(command_ == "batch" && batch_command.empty() && !merge) { batch_command = a; continue; }
      positional.push_back(a);
    }
    if(command_ == "batch") {
      if(output.empty()) return;
      batch_command_ = merge ? std::string() : batch_command;
      outdir_ = absolute(output);
      while(outdir_.size() > 1 && outdir_.back() == '/') outdir_.pop_back();
      // what OUTDIR's reports held before, to record only what this run wrote
      before_batch_ = read_all(outdir_ + "/batch.json");
      for(const auto& e : reports_of_batch_json(before_batch_)) before_[e.second] = read_all(e.second);
      return;
    }
    if(positional.empty()) return;
    const std::string stem = stem_of(positional[0]);
    std::string path;
    if(command_ == "disk" || command_ == "cap" || command_ == "uniformize") {
      const std::string name = command_ == "cap" ? stem + "_cap" : command_ == "uniformize" ? stem + "_uniformized" : stem;
      if(output.empty()) path = report.empty() ? "ricci_flow_output/" + name + "_report.json" : report;
      else path = report.empty() ? without_extension(output) + "_report.json" : report;
    } else if(command_ == "deform") {
      std::string dir = output.empty() ? "ricci_flow_output/" + stem + "_deform" : output;
      while(dir.size() > 1 && dir.back() == '/') dir.pop_back();
      path = report.empty() ? dir + "/REPORT.json" : report;
    } else
      return;
    path = absolute(path);
    before_[path] = read_all(path);
    single_ = path;
  }

  /// records what the run wrote
  void after()
  {
    if(!single_.empty()) {
      if(file_exists(single_) && read_all(single_) != before_[single_]) validator().record(command_, single_, context_);
      return;
    }
    if(outdir_.empty()) return;
    const std::string meta = read_all(outdir_ + "/batch.json");
    if(meta.empty() || meta == before_batch_) return;
    std::string command = batch_command_;
    if(command.empty()) { // --merge: the command of the merged run
      Json j;
      std::string error;
      if(parse_strict(meta, j, error) && j.is_object()) command = str_of(j, "command");
    }
    for(const auto& e : reports_of_batch_json(meta)) {
      if(!file_exists(e.second)) continue;
      const auto b = before_.find(e.second);
      if(b != before_.end() && b->second == read_all(e.second)) continue;
      validator().record(command, e.second, context_ + ": " + e.first);
    }
    validator().record("batch", outdir_ + "/batch.json", context_);
  }

private:
  std::string cwd_, command_, context_, single_, outdir_, batch_command_, before_batch_;
  std::map<std::string, std::string> before_;

  std::string absolute(const std::string& p) const { return (!p.empty() && p[0] == '/') ? p : cwd_ + "/" + p; }

  /// (name, OUTDIR/<name>.json) of the meshes of a batch.json
  std::vector<std::pair<std::string, std::string> > reports_of_batch_json(const std::string& text) const
  {
    std::vector<std::pair<std::string, std::string> > r;
    Json j;
    std::string error;
    if(text.empty() || !parse_strict(text, j, error) || !j.is_object()) return r;
    const Json& names = member(j, "names");
    if(!names.is_array()) return r;
    for(const Json& n : names)
      if(n.is_string()) r.emplace_back(n.get<std::string>(), outdir_ + "/" + n.get<std::string>() + ".json");
    return r;
  }
};

/// validates the recorded reports (call once, at the end of the test program)
inline void validate_recorded_reports() { validator().validate_all(); }

} // namespace report_checks

#endif // RICCI_FLOW_TEST_REPORT_CHECKS_H
