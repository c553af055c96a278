// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers
//
// cap.cpp: `ricci_flow cap INPUT [--flow [EPS]]`: the metric of a disk (its edge lengths alone)
// embedded as a convex cap in R^3 (Alexandrov's theorem, Izmestiev's method:
// convex_cap_embedding()); with --flow the metric is first flowed conformally (vertex scaling
// with intrinsic Delaunay flips) to the convex target of EPS.

#include "cap_common.h"

#include <limits>

namespace ricci_flow_cli {
namespace {

using namespace cap_common;

const char* const cap_description =
  "Convex cap of a topological disk from its edge lengths alone (Alexandrov's convex cap\n"
  "theorem, Izmestiev's variational method): a convex polyhedral surface with the boundary in\n"
  "the plane z = 0 and the interior above it, isometric to the metric of INPUT (the input\n"
  "positions are forgotten; the cap is unique up to rigid motions). The metric must be convex\n"
  "(angle sum <= 2 pi at every interior vertex) and its boundary strictly convex (angle sum < pi\n"
  "at every boundary vertex); otherwise it is refused with METRIC_NOT_CONVEX or\n"
  "BOUNDARY_NOT_STRICTLY_CONVEX (exit 1). A convex metric may still have a cap that leans out\n"
  "over its base at a boundary face (not a graph over the base): then CAP_OVERHANGS (exit 1);\n"
  "with --flow a larger EPS flattens the walls.";

const char* const cap_footer =
  "OUT.obj (default ricci_flow_output/<stem>_cap.obj): the input vertices in input order at\n"
  "their cap positions and the input faces (the cap's own triangulation may differ by flips: the\n"
  "report counts the input faces that are not cap faces); unreferenced vertices at the origin.\n"
  "Its vt are the flat conformal map of the input (free boundary) in the unit square, so that a\n"
  "checkerboard (--texture checker) shows the conformal structure on the cap.\n"
  "Ctrl-C (SIGINT) or SIGTERM stops the run: status INTERRUPTED, the report is written, no OBJ.\n"
  "exit codes: 0 success, 1 input refused or flow/embedding failed (the report says why),\n"
  "            2 usage error";

struct Cap_options
{
  bool flow = false;                // --flow
  double epsilon = default_epsilon; // --flow EPS
  std::string texture;              // --texture checker (empty: none)
};

struct Cap_run
{
  Clock::time_point start = Clock::now();
  const Cap_options* options = nullptr;
  Run_paths paths;
  bool quiet = false;
  bool report_enabled = false;
  std::string output_path, report_path;
  std::string status = "OK", message;
  Disk_input input;
  bool flowed = false;
  RF::Flow_result flow;
  double scale = 1;
  bool capped = false;
  RF::Cap_result cap;
  double cap_height = 0;
  std::size_t faces_not_in_cap = 0, edges_not_in_cap = 0;
  bool output_written = false;
  bool texture_coordinates = false; // the OBJ has the flat map as vt
  Texture_files texture;
  bool texture_written = false;
};

Json cap_report(const Cap_run& s)
{
  const Cap_options& o = *s.options;
  Json j;
  j["schema_version"] = 1;
  j["command"] = "cap";
  j["status"] = s.status;
  j["message"] = s.message;
  j["input"] = s.paths.input;
  set_input_fields(j, s.input);
  j["method"] = "izmestiev";
  j["iterations"] = s.cap.iterations;
  j["max_defect"] = s.capped && !s.cap.heights.empty() ? number_or_null(s.cap.max_defect) : Json(nullptr);
  j["flips"] = s.cap.flips;
  j["start_attempts"] = s.cap.start_attempts;
  j["start_raised_vertices"] = s.cap.start_raised_vertices;
  j["start_envelope_raises"] = s.cap.envelope_raises;
  j["overhang_vertices"] = s.capped ? Json(s.cap.overhang_vertices.size()) : Json(nullptr);
  if(s.capped && s.cap.status == RF::Status::OK) {
    j["max_relative_length_error"] = number_or_null(s.cap.max_relative_length_error);
    j["cap_height"] = s.cap_height;
    j["input_faces_not_in_cap"] = s.faces_not_in_cap;
    j["input_edges_not_in_cap"] = s.edges_not_in_cap;
  } else {
    j["max_relative_length_error"] = nullptr;
    j["cap_height"] = nullptr;
    j["input_faces_not_in_cap"] = nullptr;
    j["input_edges_not_in_cap"] = nullptr;
  }
  j["flow"] = o.flow;
  if(o.flow) {
    j["flow_epsilon"] = o.epsilon;
    j["flow_status"] = s.flowed ? RF::status_name(s.flow.status) : "NOT_RUN";
    j["flow_iterations"] = s.flow.iterations;
    j["flow_flips"] = s.flow.flips;
    j["flow_max_curvature_error"] = number_or_null(s.flow.max_curvature_error);
    j["flow_area_scale"] = number_or_null(s.scale);
    j["seconds_flow"] = number_or_null(s.flow.seconds);
  } else {
    j["flow_epsilon"] = nullptr;
    j["flow_status"] = nullptr;
    j["flow_iterations"] = 0;
    j["flow_flips"] = 0;
    j["flow_max_curvature_error"] = nullptr;
    j["flow_area_scale"] = nullptr;
    j["seconds_flow"] = nullptr;
  }
  j["seconds_cap"] = number_or_null(s.cap.seconds);
  j["seconds_total"] = seconds_since(s.start);
  j["output"] = s.output_written ? Json(s.output_path) : Json(nullptr);
  j["texture_coordinates"] = s.texture_coordinates;
  j["texture"] = o.texture.empty() ? Json(nullptr) : Json(o.texture);
  j["texture_image"] = s.texture_written ? Json(s.texture.image_path) : Json(nullptr);
  j["material"] = s.texture_written ? Json(s.texture.material_path) : Json(nullptr);
  return j;
}

bool write_report(const Cap_run& s)
{
  if(!s.report_enabled) return false;
  return write_run_report(s.paths, s.report_path, cap_report(s), s.quiet);
}

int fail(Cap_run& s, RF::Status status, const std::string& message)
{
  s.status = RF::status_name(status);
  s.message = message.empty() ? std::string(RF::status_message(status)) : message;
  if(s.paths.memory == nullptr) print_failure(s.status, s.message);
  write_report(s);
  return 1;
}

int run_cap(Cap_run& s)
{
  const Cap_options& o = *s.options;
  const std::string& input = s.paths.input;
  if(s.paths.memory != nullptr) s.report_enabled = true; // a run in memory writes nothing
  else {
  resolve_output_paths(s.paths.output, s.paths.report, stem_of(input) + "_cap", s.output_path, s.report_path);
  if(same_file(s.report_path, input))
    return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("the report '" + s.report_path + "' would overwrite the input"));
  std::string error;
  if(!make_parent_directories(s.report_path, error))
    return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("report '" + s.report_path + "': " + error));
  s.report_enabled = true;
  if(same_file(s.output_path, input) || same_file(s.output_path, s.report_path))
    return fail(s, RF::Status::FILE_NOT_WRITABLE,
                not_writable("the output '" + s.output_path + "' would overwrite the " +
                             (same_file(s.output_path, input) ? "input" : "report")));
  if(!make_parent_directories(s.output_path, error))
    return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("output '" + s.output_path + "': " + error));
  if(!o.texture.empty()) {
    s.texture = texture_files_for(s.output_path, o.texture);
    for(const std::string& p : {s.texture.material_path, s.texture.image_path})
      if(same_file(p, input) || same_file(p, s.report_path))
        return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("the texture file '" + p + "' would overwrite the " +
                                                                   (same_file(p, input) ? "input" : "report")));
  }
  }

  std::string message;
  const RF::Status rs = read_disk(s.paths, s.input, message);
  if(rs != RF::Status::OK) return fail(s, rs, message);
  if(interrupt_requested()) return fail(s, RF::Status::INTERRUPTED, interrupt_message());
  const Itr& itr = s.input.itr;

  Progress progress;
  progress.quiet = s.quiet;
  progress.start = s.start;
  RF::Cap_settings settings;
  settings.visitor = cap_visitor(progress, "");
  if(o.flow) {
    std::vector<double> u;
    RF::Flow_geometry geometry;
    s.flowed = true;
    s.flow = flow_to(itr, RF::convex_cap_curvature(itr, o.epsilon), u, progress.flow_callbacks("flow "), geometry, s.scale);
    if(s.flow.status == RF::Status::INTERRUPTED) return fail(s, RF::Status::INTERRUPTED, interrupt_message());
    if(s.flow.status != RF::Status::OK) return fail(s, s.flow.status, "flow: " + s.flow.message);
    s.cap = RF::convex_cap_embedding(geometry.triangulation, geometry.lengths, settings);
  } else
    s.cap = RF::convex_cap_embedding(itr, itr.lengths(), settings);
  s.capped = true;
  if(s.cap.status == RF::Status::INTERRUPTED) return fail(s, RF::Status::INTERRUPTED, interrupt_message());
  if(s.cap.status == RF::Status::CAP_OVERHANGS && o.flow)
    return fail(s, s.cap.status, s.cap.message + "; a larger --flow EPS gives flatter walls");
  if(s.cap.status != RF::Status::OK) return fail(s, s.cap.status, s.cap.message);
  for(const auto& p : s.cap.positions) s.cap_height = (std::max)(s.cap_height, p[2]);
  count_input_elements_not_in(itr, s.cap.triangulation, s.faces_not_in_cap, s.edges_not_in_cap);

  const std::string header = std::string("ricci_flow ") + program_version() + ": convex cap (Izmestiev)" +
                             (o.flow ? ", after a flow to the convex target of EPS = " + shortest(o.epsilon) : std::string()) +
                             "\ninput: " + input;
  // the texture coordinates: the flat conformal map of the input, conformal for the cap too
  const std::vector<std::array<double, 2> > uvs = flat_map_uvs(itr, s.input.mesh, progress.flow_callbacks("texture map "));
  if(interrupt_requested()) return fail(s, RF::Status::INTERRUPTED, interrupt_message());
  s.texture_coordinates = !uvs.empty();
  if(!o.texture.empty() && uvs.empty())
    std::fprintf(stderr, "warning: the flat conformal map of the input failed: the OBJ has no texture coordinates and no texture\n");
  const RF::Status ws = write_mesh_obj(s.paths, s.output_path, s.input.mesh, input_order(itr, s.input.mesh, s.cap.positions), header, uvs,
                                       o.texture.empty() || uvs.empty() ? nullptr : &s.texture.material);
  if(ws != RF::Status::OK) return fail(s, ws, not_writable(s.output_path));
  s.output_written = s.paths.memory == nullptr;
  if(!s.quiet && s.output_written) std::printf("wrote %s\n", s.output_path.c_str());
  if(!o.texture.empty() && !uvs.empty()) {
    std::string which;
    const RF::Status ts = write_texture(s.texture, checker_image(), header.substr(0, header.find('\n')), which);
    if(ts != RF::Status::OK) {
      std::remove(s.output_path.c_str());
      s.output_written = false;
      return fail(s, ts, not_writable(which));
    }
    s.texture_written = true;
    if(!s.quiet) std::printf("wrote %s\nwrote %s\n", s.texture.material_path.c_str(), s.texture.image_path.c_str());
  }
  s.status = "OK";
  s.message = RF::status_message(RF::Status::OK);
  if(!write_report(s)) {
    std::remove(s.output_path.c_str()); // no result that looks like a success without its report
    if(s.texture_written) { std::remove(s.texture.image_path.c_str()); std::remove(s.texture.material_path.c_str()); }
    return 1;
  }
  return 0;
}

class Cap_command : public Command
{
public:
  const char* name() const override { return "cap"; }
  const char* summary() const override { return "convex cap of a disk's metric (Alexandrov, Izmestiev)"; }

  void add_options(CLI::App& app, bool /*for_batch*/) override
  {
    app.footer(std::string(cap_description) + "\n\n" + cap_footer);
    // `--flow` takes an optional value: main() rewrites `--flow EPS` (EPS a number) into
    // `--flow=EPS` before parsing, so that INPUT after a bare `--flow` is never taken for EPS
    app.add_option("--flow", options_.epsilon,
                   "first flow the metric conformally (vertex-scaling Ricci flow with\n"
                   "intrinsic Delaunay flips) to a convex target: interior curvature\n"
                   "proportional to the vertex areas (1/3 of the incident face areas),\n"
                   "summing to (1 - EPS) 2 pi; boundary geodesic curvature EPS 2 pi shared\n"
                   "by boundary length. EPS in (0, 1), default 0.05; the argument after\n"
                   "--flow is taken as EPS if it is a number (or write --flow=EPS). The\n"
                   "flowed metric is scaled to the input's area.")
      ->expected(0, 1)->default_str("0.05")->check(number_in_open_interval(0, 1))->type_name("[EPS]")
      ->each([this](const std::string&) { options_.flow = true; });
    flow_option_ = app.get_option("--flow");
    app.add_option("--texture", options_.texture,
                   "also write <OUT stem>.mtl and the checkerboard <OUT stem>_checker.png,\n"
                   "which the OBJ names: its texture coordinates (always written) are the\n"
                   "flat conformal map of the input (free boundary), conformal on the cap too")
      ->check(CLI::IsMember({"checker"}))->type_name("checker");
  }

  int run(const Run_paths& paths, bool quiet) override
  {
    Cap_options o = options_;
    o.flow = flow_option_ != nullptr && flow_option_->count() > 0;
    Cap_run s;
    s.options = &o;
    s.paths = paths;
    s.quiet = quiet;
    return run_cap(s);
  }

  Run_paths batch_paths(const std::string& input, const std::string& outdir, const std::string& name) const override
  {
    Run_paths p;
    p.input = input;
    p.output = outdir + "/" + name + ".obj";
    p.report = outdir + "/" + name + ".json";
    return p;
  }

  bool write_failure_report(const Run_paths& paths, const std::string& status, const std::string& message) override
  {
    Cap_options o = options_;
    o.flow = flow_option_ != nullptr && flow_option_->count() > 0;
    Cap_run s;
    s.options = &o;
    s.paths = paths;
    s.quiet = true;
    resolve_output_paths(paths.output, paths.report, stem_of(paths.input) + "_cap", s.output_path, s.report_path);
    s.report_enabled = true;
    s.status = status;
    s.message = message;
    return write_report(s);
  }

  std::vector<std::string> csv_columns() const override { return {"max_defect"}; }
  std::vector<std::string> csv_values(const Json& r) const override
  {
    return {r.contains("max_defect") ? csv_text(r["max_defect"]) : std::string()};
  }
  std::string csv_max_curvature_error(const Json& r) const override
  {
    return r.contains("flow_max_curvature_error") ? csv_text(r["flow_max_curvature_error"]) : std::string();
  }

private:
  Cap_options options_;
  CLI::Option* flow_option_ = nullptr;
};

} // namespace

std::unique_ptr<Command> make_cap_command() { return std::unique_ptr<Command>(new Cap_command()); }

} // namespace ricci_flow_cli
