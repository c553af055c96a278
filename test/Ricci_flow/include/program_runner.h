// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Running the command-line program in a child process for its tests (fork + exec, stdout and
// stderr to files, a time limit, an environment, a signal sent to it), shared by test_cli.cpp and
// test_cap_commands.cpp.

#ifndef RICCI_FLOW_TEST_PROGRAM_RUNNER_H
#define RICCI_FLOW_TEST_PROGRAM_RUNNER_H

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

struct Run
{
  bool exited = false;     // ended by exit(), not by a signal, within the time limit
  int code = -1;           // exit status if exited
  int signal = 0;          // the signal if killed
  bool timed_out = false;
  double seconds = 0;
  double signal_sent_after = -1; // when Run_options::signal was sent (seconds), -1 if not
  std::string out, err;
};

inline std::string describe(const Run& r)
{
  std::string s = r.exited ? "exit " + std::to_string(r.code) : (r.timed_out ? "timed out" : "signal " + std::to_string(r.signal));
  return s + "; stderr: " + r.err.substr(0, 400);
}

/// the whole content of a file ("" if it cannot be read)
inline std::string read_file_bytes(const std::string& path)
{
  std::ifstream f(path.c_str(), std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// how a child runs (run_program)
struct Run_options
{
  double limit = 120;               // killed (SIGKILL) after this many seconds
  bool broken_stdout = false;       // stdout a pipe that nobody reads (closed read end)
  std::vector<std::string> env;     // NAME=VALUE set in the child; SLURM_ARRAY_TASK_* are cleared first
  int signal = 0;                   // a signal to send to the child ...
  double signal_after = 0;          // ... this many seconds after the start ...
  std::string signal_when;          // ... and once its stderr holds this text (if not empty)
};

/// runs `all` (the program and its arguments; a name without '/' is looked up in PATH) in the
/// directory `cwd`, stdout to `out_file` and stderr to `err_file`, as `options` say
inline Run run_program(std::vector<std::string> all, const std::string& cwd, const std::string& out_file,
                       const std::string& err_file, const Run_options& options)
{
  Run r;
  std::vector<char*> argv;
  for(std::string& a : all) argv.push_back(&a[0]);
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if(pid < 0) { r.err = "fork failed"; return r; }
  if(pid == 0) {
    const int fo = open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
    const int fe = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if(fo < 0 || fe < 0 || dup2(fo, 1) < 0 || dup2(fe, 2) < 0 || chdir(cwd.c_str()) != 0) _exit(126);
    if(options.broken_stdout) {
      int fds[2];
      if(pipe(fds) != 0 || close(fds[0]) != 0 || dup2(fds[1], 1) < 0) _exit(126);
    }
    // a test runs the program as it would run outside a Slurm array unless it says otherwise
    for(const char* v : {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_MAX",
                         "SLURM_ARRAY_TASK_STEP"})
      unsetenv(v);
    for(const std::string& e : options.env) {
      const std::size_t eq = e.find('=');
      if(eq != std::string::npos) setenv(e.substr(0, eq).c_str(), e.substr(eq + 1).c_str(), 1);
    }
    // (the signals the test sends must reach the program with their default dispositions)
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  bool signalled = false;
  for(;;) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if(w == pid) break;
    if(w < 0) { r.err = "waitpid failed"; return r; }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if(options.signal != 0 && !signalled && elapsed >= options.signal_after &&
       (options.signal_when.empty() || read_file_bytes(err_file).find(options.signal_when) != std::string::npos)) {
      kill(pid, options.signal);
      signalled = true;
      r.signal_sent_after = elapsed;
    }
    if(elapsed > options.limit) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.timed_out = true;
      break;
    }
    usleep(1000);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(!r.timed_out) {
    if(WIFEXITED(status)) { r.exited = true; r.code = WEXITSTATUS(status); }
    else if(WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  }
  r.out = read_file_bytes(out_file);
  r.err = read_file_bytes(err_file);
  return r;
}

/// runs `all` in `cwd` (see above), killed after `limit` seconds; with `broken_stdout`, its
/// stdout is a pipe that nobody reads
inline Run run_program(std::vector<std::string> all, const std::string& cwd, const std::string& out_file,
                       const std::string& err_file, double limit, bool broken_stdout = false)
{
  Run_options o;
  o.limit = limit;
  o.broken_stdout = broken_stdout;
  return run_program(all, cwd, out_file, err_file, o);
}

#endif // RICCI_FLOW_TEST_PROGRAM_RUNNER_H
