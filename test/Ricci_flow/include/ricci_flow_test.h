// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// A minimal test harness: CHECK counts, failures print file:line and the expression; the
// program ends with "N passed, M failed" (and ", K skipped") and returns non-zero on failure.

#ifndef RICCI_FLOW_TEST_H
#define RICCI_FLOW_TEST_H

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/stat.h>
#include <limits.h>

namespace ricci_flow_test {

struct Counters { int passed = 0, failed = 0, skipped = 0; };
inline Counters& counters() { static Counters c; return c; }

inline void check(bool ok, const char* expr, const char* file, int line, const std::string& info = std::string())
{
  if(ok) { ++counters().passed; return; }
  ++counters().failed;
  std::fprintf(stderr, "FAILED %s:%d: %s %s\n", file, line, expr, info.c_str());
}

inline void skip(const std::string& what)
{
  ++counters().skipped;
  std::printf("SKIPPED: %s\n", what.c_str());
}

/// the shared corpus directory (../shared/meshes from the repository root, or
/// $RICCI_FLOW_SHARED_MESHES), or "" when absent
inline std::string shared_meshes()
{
  const char* env = std::getenv("RICCI_FLOW_SHARED_MESHES");
  struct stat st;
  if(env && stat(env, &st) == 0) return env;
  if(stat("../shared/meshes", &st) != 0) return "";
  // absolute, so that programs run from another directory (test_cli) find it too
  char* real = realpath("../shared/meshes", nullptr);
  const std::string path = real ? std::string(real) : std::string("../shared/meshes");
  std::free(real);
  return path;
}

inline int finish()
{
  const Counters& c = counters();
  if(c.skipped > 0) std::printf("%d passed, %d failed, %d skipped\n", c.passed, c.failed, c.skipped);
  else std::printf("%d passed, %d failed\n", c.passed, c.failed);
  return c.failed == 0 ? 0 : 1;
}

} // namespace ricci_flow_test

#define RF_CHECK(expr) ::ricci_flow_test::check(bool(expr), #expr, __FILE__, __LINE__)
#define RF_CHECK_MSG(expr, info) ::ricci_flow_test::check(bool(expr), #expr, __FILE__, __LINE__, (info))
#define RF_CHECK_NEAR(a, b, tol) ::ricci_flow_test::check(std::abs(double(a) - double(b)) <= double(tol), #a " ~ " #b, __FILE__, __LINE__, \
    std::to_string(double(a)) + " vs " + std::to_string(double(b)) + " (tol " + std::to_string(double(tol)) + ")")

#endif // RICCI_FLOW_TEST_H
