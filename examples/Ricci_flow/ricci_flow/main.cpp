// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers
//
// ricci_flow: the command-line program of the Ricci_flow package.
//
//   ricci_flow disk INPUT [options]       flat conformal map of a disk          (disk.cpp)
//   ricci_flow cap INPUT [options]        convex cap of a disk's metric         (cap.cpp)
//   ricci_flow deform INPUT [options]     conformal deformation to a cap        (deform.cpp)
//   ricci_flow uniformize INPUT [options] closed surface: sphere or flat torus  (uniformize.cpp)
//   ricci_flow batch COMMAND INPUT... -o OUTDIR [--shard K/N] [options]         (batch.cpp)
//   ricci_flow gallery -o DIR [--corpus DIR] [--quick]  the paper's figures   (gallery.cpp)
//   ricci_flow --help | --version
//
// Command-line parsing by CLI11; each command's help is generated from its options. Exit codes:
// 0 success, 1 input refused or computation failed (the report says why), 2 usage error.

#include "program.h"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <string>
#include <vector>

using namespace ricci_flow_cli;

namespace {

/// a command run on one INPUT, with its -o, --report and --quiet
struct Single_run
{
  std::unique_ptr<Command> command;
  CLI::App* app = nullptr;
  Run_paths paths;
  bool quiet = false;
};

/// `cap --flow` takes an optional value EPS: `--flow EPS` (EPS a number) becomes `--flow=EPS`,
/// and a bare `--flow` goes last, so that the INPUT after it is never taken for EPS
std::vector<std::string> normalised_arguments(int argc, char** argv)
{
  std::vector<std::string> args;
  bool bare_flow = false;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    double x = 0;
    if(a == "--" || a.empty() || a[0] != '-' || a == "--flow") {
      if(a == "--") { for(; i < argc; ++i) args.push_back(argv[i]); break; }
      if(a == "--flow" && i + 1 < argc && parse_double(argv[i + 1], x)) { args.push_back(a + "=" + argv[i + 1]); ++i; }
      else if(a == "--flow" && !bare_flow) bare_flow = true;
      else if(a == "--flow") args.push_back(a); // given twice: CLI11 reports it
      else args.push_back(a);
    } else
      args.push_back(a);
  }
  if(bare_flow) args.push_back("--flow");
  return args;
}

int run_program(int argc, char** argv)
{
  CLI::App app("ricci_flow: discrete surface Ricci flow on triangle meshes (the CGAL Ricci_flow package)", "ricci_flow");
  app.get_formatter()->column_width(30);
  app.set_version_flag("--version", std::string("ricci_flow ") + program_version() + " (CGAL Ricci_flow package)");
  app.require_subcommand(1, 1);
  app.footer("Run 'ricci_flow COMMAND --help' for a command's options.\n"
             "exit codes: 0 success, 1 input refused or computation failed (the report says why), 2 usage error");

  std::vector<Single_run> runs;
  for(const std::string& name : command_names()) {
    Single_run r;
    r.command = make_command(name);
    runs.push_back(std::move(r));
  }
  for(Single_run& r : runs) {
    r.app = app.add_subcommand(r.command->name(), r.command->summary());
    // (the command's help: its summary, the options, then its description and footer)
    r.app->add_option("INPUT", r.paths.input, "the mesh file")->required()->type_name("INPUT");
    const bool deform = std::string(r.command->name()) == "deform";
    r.app->add_option("-o,--output", r.paths.output,
                      deform ? "output directory (default ricci_flow_output/<stem>_deform)"
                             : std::string("output mesh (default ricci_flow_output/<stem>") +
                                 (std::string(r.command->name()) == "cap" ? "_cap" : std::string(r.command->name()) == "uniformize" ? "_uniformized" : "") + ".obj)")
      ->type_name(deform ? "DIR" : "OUT.obj");
    r.app->add_option("--report", r.paths.report,
                      deform ? "report (default DIR/REPORT.json)"
                             : "report (default: next to OUT.obj as <OUT stem>_report.json)")
      ->type_name("REPORT.json");
    r.app->add_flag("--quiet", r.quiet, "no progress and no 'wrote' lines; errors are always printed");
    r.command->add_options(*r.app, false);
  }
  const std::function<int()> batch = add_batch_command(app);
  const std::function<int()> gallery = add_gallery_command(app);
  // --version after a command too (`ricci_flow disk INPUT --version`), as on its own
  const std::function<void(CLI::App&)> add_version = [&add_version](CLI::App& a) {
    for(CLI::App* sub : a.get_subcommands([](CLI::App*) { return true; })) {
      sub->set_version_flag("--version", std::string("ricci_flow ") + program_version() + " (CGAL Ricci_flow package)");
      add_version(*sub);
    }
  };
  add_version(app);

  // `ricci_flow[ COMMAND...]`: the command line's (parsed) subcommands, for the help hint
  const auto command_path = [&app]() {
    std::string path = app.get_name();
    for(const CLI::App* a = &app;;) {
      const std::vector<CLI::App*> subs = a->get_subcommands();
      if(subs.empty()) break;
      a = subs.front();
      path += " " + a->get_name();
    }
    return path;
  };

  const std::vector<std::string> args = normalised_arguments(argc, argv);
  std::vector<std::string> reversed(args.rbegin(), args.rend()); // CLI11 takes them reversed
  try {
    app.parse(reversed);
    for(Single_run& r : runs) {
      if(!r.app->parsed()) continue;
      if(r.paths.output.empty() && r.app->get_option("--output")->count() > 0)
        throw CLI::ValidationError("-o needs a non-empty name");
      if(r.paths.report.empty() && r.app->get_option("--report")->count() > 0)
        throw CLI::ValidationError("--report needs a non-empty file name");
      r.command->check_options();
    }
  } catch(const CLI::CallForHelp&) {
    // the help of the command named last on the command line (App::help() goes down the parsed
    // subcommands; its usage line names the whole path, `ricci_flow batch disk`)
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch(const CLI::CallForAllHelp&) {
    std::fputs(app.help("", CLI::AppFormatMode::All).c_str(), stdout);
    return 0;
  } catch(const CLI::CallForVersion&) {
    std::printf("ricci_flow %s (CGAL Ricci_flow package)\n", program_version());
    return 0;
  } catch(const CLI::ParseError& e) {
    if(app.get_subcommands().empty() && !args.empty() && !args.front().empty() && args.front()[0] != '-') {
      // CLI11 would only say that a subcommand is required
      std::fprintf(stderr, "ricci_flow: unknown command '%s' (the commands: disk, cap, deform, uniformize, batch, gallery)\nsee 'ricci_flow --help'\n",
                   args.front().c_str());
      return 2;
    }
    std::fprintf(stderr, "ricci_flow: %s\nsee '%s --help'\n", e.what(), command_path().c_str());
    return 2;
  }

  install_interrupt_handlers();
  for(Single_run& r : runs) {
    if(!r.app->parsed()) continue;
    try {
      return r.command->run(r.paths, r.quiet);
    } catch(const std::bad_alloc&) {
      print_failure(RF::status_name(RF::Status::OUT_OF_MEMORY), RF::status_message(RF::Status::OUT_OF_MEMORY));
      try { r.command->write_failure_report(r.paths, RF::status_name(RF::Status::OUT_OF_MEMORY),
                                           RF::status_message(RF::Status::OUT_OF_MEMORY)); } catch(...) {}
    } catch(const std::exception& e) {
      const std::string m = std::string(RF::status_message(RF::Status::INTERNAL_ERROR)) + " (" + e.what() + ")";
      print_failure(RF::status_name(RF::Status::INTERNAL_ERROR), m);
      try { r.command->write_failure_report(r.paths, RF::status_name(RF::Status::INTERNAL_ERROR), m); } catch(...) {}
    }
    return 1;
  }
  try {
    if(app.got_subcommand("gallery")) return gallery();
    return batch();
  } catch(const CLI::ParseError& e) {
    std::fprintf(stderr, "ricci_flow: %s\nsee '%s --help'\n", e.what(), command_path().c_str());
    return 2;
  }
}

} // namespace

int main(int argc, char** argv)
{
#ifdef SIGPIPE
  // output to a closed pipe (`ricci_flow ... | head -1`) fails the write instead of killing the program
  std::signal(SIGPIPE, SIG_IGN);
#endif
  try {
    const int code = run_program(argc, argv);
    std::fflush(stdout);
    return code;
  } catch(const std::bad_alloc&) {
    print_failure(RF::status_name(RF::Status::OUT_OF_MEMORY), RF::status_message(RF::Status::OUT_OF_MEMORY));
  } catch(const std::exception& e) {
    print_failure(RF::status_name(RF::Status::INTERNAL_ERROR),
                  std::string(RF::status_message(RF::Status::INTERNAL_ERROR)) + " (" + e.what() + ")");
  } catch(...) {
    print_failure(RF::status_name(RF::Status::INTERNAL_ERROR), RF::status_message(RF::Status::INTERNAL_ERROR));
  }
  return 1;
}
