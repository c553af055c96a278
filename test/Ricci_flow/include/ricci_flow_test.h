// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The test harness of the suite.
//
// - RF_CHECK* count passed and failed checks; a failure prints file:line, the expression and its
//   figures on stderr.
// - A test program is a list of sections (`run_sections`), each marked as needing the shared
//   corpus (../shared/meshes) or not. `PROGRAM --part core` runs the sections that need nothing,
//   `--part corpus` the others; without `--part` all run. ctest registers both parts as their own
//   entries (test/Ricci_flow/CMakeLists.txt).
// - A skip is only for something absent from the machine (the corpus, an optional library, a
//   browser), never for a result that was not reached. Any skip makes the program exit with
//   `skip_return_code` (77, ctest's SKIP_RETURN_CODE), so ctest shows it as *Skipped*, never as
//   *Passed*; failures win (exit 1).
// - Inside a present corpus, a mesh that cannot be read is a failure (`corpus_path` does not
//   check existence; reading it is the test's first check).
// - A case that is known not to reach the goal is an *expected limitation*
//   (`RF_EXPECT_LIMITATION`): named, with its reason and the status it must end with, so that a
//   change either way (it now works, or it fails differently) is a failure that gets noticed.
// - Every program ends with the line `N passed, N failed, N skipped`, and lists its skips and
//   expected limitations above it.

#ifndef RICCI_FLOW_TEST_H
#define RICCI_FLOW_TEST_H

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>
#include <sys/stat.h>
#include <limits.h>

namespace ricci_flow_test {

/// the exit code of a program that skipped something (and failed nothing); registered as
/// SKIP_RETURN_CODE in ctest
constexpr int skip_return_code = 77;

struct Counters
{
  int passed = 0, failed = 0, skipped = 0;
  std::vector<std::string> skips;        // what was skipped, and why
  std::vector<std::string> limitations;  // expected limitations met
};
inline Counters& counters() { static Counters c; return c; }

inline void check(bool ok, const char* expr, const char* file, int line, const std::string& info = std::string())
{
  if(ok) { ++counters().passed; return; }
  ++counters().failed;
  std::fprintf(stderr, "FAILED %s:%d: %s %s\n", file, line, expr, info.c_str());
  std::fflush(stderr);
}

/// records a skip: `what` is absent from this machine (the shared corpus, an optional library);
/// never use it for a result that was not reached
inline void skip(const std::string& what)
{
  ++counters().skipped;
  counters().skips.push_back(what);
  std::printf("SKIPPED: %s\n", what.c_str());
  std::fflush(stdout);
}

/// an expected limitation: the case `name` does not reach the goal for `reason`, and must end
/// with the status `expected`; `actual` is what it ended with. A different outcome (better or
/// worse) is a failure, so that it gets noticed and the list is kept true.
inline void expected_limitation(const std::string& name, const std::string& reason, const std::string& expected,
                                const std::string& actual, const char* file, int line)
{
  const std::string text = name + ": " + reason + " (expected " + expected + ")";
  if(actual == expected) {
    ++counters().passed;
    counters().limitations.push_back(text);
    std::printf("EXPECTED LIMITATION: %s\n", text.c_str());
  } else {
    ++counters().failed;
    std::fprintf(stderr, "FAILED %s:%d: expected limitation changed: %s, got %s\n", file, line, text.c_str(), actual.c_str());
  }
  std::fflush(stdout);
  std::fflush(stderr);
}

/// the shared corpus directory (../shared/meshes from the repository root, or
/// $RICCI_FLOW_SHARED_MESHES), or "" when absent. An absolute path, so that programs run from
/// another directory (test_cli) find it too.
inline std::string shared_meshes()
{
  const char* env = std::getenv("RICCI_FLOW_SHARED_MESHES");
  struct stat st;
  const char* candidate = (env && *env) ? env : "../shared/meshes";
  if(stat(candidate, &st) != 0 || !S_ISDIR(st.st_mode)) return "";
  char* real = realpath(candidate, nullptr);
  const std::string path = real ? std::string(real) : std::string(candidate);
  std::free(real);
  return path;
}

/// `shared_meshes() + "/" + relative`; only call it inside a corpus section (the corpus is there)
inline std::string corpus_path(const std::string& relative) { return shared_meshes() + "/" + relative; }

/// prints the skips, the expected limitations and the closing line; returns the exit code: 1 if a
/// check failed, `skip_return_code` if something was skipped, 0 otherwise
inline int finish()
{
  const Counters& c = counters();
  if(!c.limitations.empty()) {
    std::printf("expected limitations (%zu):\n", c.limitations.size());
    for(const std::string& s : c.limitations) std::printf("  %s\n", s.c_str());
  }
  if(!c.skips.empty()) {
    std::printf("skipped (%zu):\n", c.skips.size());
    for(const std::string& s : c.skips) std::printf("  %s\n", s.c_str());
  }
  std::printf("%d passed, %d failed, %d skipped\n", c.passed, c.failed, c.skipped);
  std::fflush(stdout);
  if(c.failed > 0) return 1;
  return c.skipped > 0 ? skip_return_code : 0;
}

/// what a section needs
enum class Needs { NOTHING, CORPUS };

/// one section of a test program
struct Section
{
  std::string name;
  std::function<void()> run;
  Needs needs = Needs::NOTHING;
};

/// runs the sections selected by the command line and returns `finish()`:
///   PROGRAM [--part core|corpus|all] [--section NAME]... [--list]
/// Sections that need the corpus are skipped (visibly) when it is absent; a check that fails
/// is never turned into a skip. `after`, if given, runs after the sections and before the
/// closing line (checks over what the sections made, such as test_cli's report validation).
inline int run_sections(int argc, char** argv, const std::vector<Section>& sections,
                        const std::function<void()>& after = std::function<void()>())
{
  std::string part = "all";
  std::vector<std::string> only;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--part" && i + 1 < argc) part = argv[++i];
    else if(a == "--section" && i + 1 < argc) only.push_back(argv[++i]);
    else if(a == "--list") {
      for(const Section& s : sections) std::printf("%s%s\n", s.name.c_str(), s.needs == Needs::CORPUS ? " (corpus)" : "");
      return 0;
    } else {
      std::fprintf(stderr, "usage: %s [--part core|corpus|all] [--section NAME]... [--list]\n", argv[0]);
      return 2;
    }
  }
  if(part != "core" && part != "corpus" && part != "all") {
    std::fprintf(stderr, "unknown --part '%s' (use core, corpus or all)\n", part.c_str());
    return 2;
  }
  for(const std::string& n : only) {
    bool known = false;
    for(const Section& s : sections) known = known || s.name == n;
    if(!known) { std::fprintf(stderr, "unknown --section '%s' (see --list)\n", n.c_str()); return 2; }
  }
  const bool have_corpus = !shared_meshes().empty();
  const auto t0 = std::chrono::steady_clock::now();
  for(const Section& s : sections) {
    if(part == "core" && s.needs != Needs::NOTHING) continue;
    if(part == "corpus" && s.needs != Needs::CORPUS) continue;
    if(!only.empty()) {
      bool selected = false;
      for(const std::string& n : only) selected = selected || s.name == n;
      if(!selected) continue;
    }
    if(s.needs == Needs::CORPUS && !have_corpus) {
      skip(s.name + " (the shared corpus ../shared/meshes is absent)");
      continue;
    }
    const auto t = std::chrono::steady_clock::now();
    const int failed_before = counters().failed;
    std::printf("== %s\n", s.name.c_str());
    std::fflush(stdout);
    s.run();
    std::printf("   (%s: %.2f s%s)\n", s.name.c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count(),
                counters().failed > failed_before ? ", FAILED" : "");
    std::fflush(stdout);
  }
  if(after) after();
  std::printf("total %.1f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return finish();
}

} // namespace ricci_flow_test

#define RF_CHECK(expr) ::ricci_flow_test::check(bool(expr), #expr, __FILE__, __LINE__)
#define RF_CHECK_MSG(expr, info) ::ricci_flow_test::check(bool(expr), #expr, __FILE__, __LINE__, (info))
#define RF_CHECK_NEAR(a, b, tol) ::ricci_flow_test::check(std::abs(double(a) - double(b)) <= double(tol), #a " ~ " #b, __FILE__, __LINE__, \
    std::to_string(double(a)) + " vs " + std::to_string(double(b)) + " (tol " + std::to_string(double(tol)) + ")")
/// a check with the figure and its bound printed on failure: `value <= bound`
#define RF_CHECK_LE(value, bound) ::ricci_flow_test::check(double(value) <= double(bound), #value " <= " #bound, __FILE__, __LINE__, \
    [&] { char b_[96]; std::snprintf(b_, sizeof b_, "(%.6g > %.6g)", double(value), double(bound)); return std::string(b_); }())
/// an expected limitation (see the header comment): NAME, REASON, the expected status name, the actual one
#define RF_EXPECT_LIMITATION(name, reason, expected, actual) \
  ::ricci_flow_test::expected_limitation((name), (reason), (expected), (actual), __FILE__, __LINE__)

#endif // RICCI_FLOW_TEST_H
