// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers
//
// uniformize.cpp: `ricci_flow uniformize INPUT`, the constant-curvature conformal metric of a
// closed surface, chosen from its topology: genus 0 onto the unit sphere (uniformize_sphere()),
// genus 1 the flat torus with its periods and modulus (uniformize_torus()); genus >= 2 (the
// hyperbolic flow) is refused in this version, a surface with boundary is sent to `disk` and `cap`.

#include "cap_common.h"

#include <CGAL/Ricci_flow/uniformize_sphere.h>
#include <CGAL/Ricci_flow/uniformize_torus.h>
#include <CGAL/Ricci_flow/uniformize_hyperbolic.h>

#include <complex>

namespace ricci_flow_cli {
namespace {

using namespace cap_common;

const char* const uniformize_description =
  "Uniformization of a closed surface (one component, no boundary): the conformal metric of\n"
  "constant curvature, by vertex-scaling Ricci flow with intrinsic Delaunay flips, in the\n"
  "geometry the topology chooses. Genus 0: onto the unit sphere (a vertex sent to infinity, the\n"
  "rest flattened, the inverse stereographic projection, then the Moebius normalisation that puts\n"
  "the area-weighted centre at the origin and the rotation of the principal axes); every face is\n"
  "checked positively oriented on the sphere (exact). Genus 1: the flat torus, cut along a\n"
  "shortest homotopy basis into a fundamental domain; the periods, tau = w2 / w1 (Im tau > 0) and\n"
  "tau reduced to the modular fundamental domain (|tau| >= 1, |Re tau| <= 1/2). Genus >= 2: the\n"
  "hyperbolic metric of curvature -1 (hyperbolic vertex scaling, the input lengths read as\n"
  "hyperbolic lengths, with hyperbolic Ptolemy flips), cut into a fundamental domain in the\n"
  "Poincare disk; the side pairings of the generators as SU(1,1) matrices and their translation\n"
  "lengths. A surface with boundary is refused: `ricci_flow disk` maps a disk, `ricci_flow cap`\n"
  "embeds one.";

const char* const uniformize_footer =
  "OUT.obj (default ricci_flow_output/<stem>_uniformized.obj): genus 0: the sphere positions as v\n"
  "in input vertex order with the input faces; genus 1: the input positions as v and the\n"
  "fundamental domain as per-corner vt (across a seam, the vt differ by a period); genus >= 2: the\n"
  "input positions as v and the fundamental domain in the Poincare disk as per-corner vt.\n"
  "Ctrl-C (SIGINT) or SIGTERM stops the flow: status INTERRUPTED, the report is written, no OBJ.\n"
  "exit codes: 0 success, 1 input refused or flow/layout failed (the report says why),\n"
  "            2 usage error";

struct Uniformize_options
{
  double max_seconds = RF::Flow_settings().maximum_running_time; // --max-seconds
};

struct Uniformize_run
{
  Clock::time_point start = Clock::now();
  const Uniformize_options* options = nullptr;
  Run_paths paths;
  bool quiet = false;
  bool report_enabled = false;
  std::string output_path, report_path;
  std::string status = "OK", message;
  Disk_input input;
  bool closed = false;               // the checks found a closed surface
  bool flowed = false;               // a flow ran (its figures are in `flow`)
  RF::Flow_result flow;
  bool sphere_done = false;          // genus 0: the map was computed
  RF::Sphere_uniformization_result sphere;
  bool torus_done = false;           // genus 1: the periods were computed
  RF::Torus_uniformization_result torus;
  bool hyperbolic_done = false;      // genus >= 2: the domain and its pairings were computed
  RF::Hyperbolic_uniformization_result hyperbolic;
  bool output_written = false;
};

Json complex_json(const std::complex<double>& z) { return Json::array({number_or_null(z.real()), number_or_null(z.imag())}); }

const char* geometry_of(int genus) { return genus == 0 ? "spherical" : genus == 1 ? "euclidean" : "hyperbolic"; }

Json uniformize_report(const Uniformize_run& s)
{
  Json j;
  j["schema_version"] = 1;
  j["command"] = "uniformize";
  j["status"] = s.status;
  j["message"] = s.message;
  j["input"] = s.paths.input;
  set_input_fields(j, s.input);
  const int genus = s.input.checked ? s.input.check.genus : -1;
  j["geometry"] = s.closed && genus >= 0 ? Json(geometry_of(genus)) : Json(nullptr);
  j["flips"] = s.flow.flips;
  j["iterations"] = s.flow.iterations;
  j["max_curvature_error"] = s.flowed ? number_or_null(s.flow.max_curvature_error) : Json(nullptr);
  // genus 0
  if(s.sphere_done) {
    j["infinity_vertex"] = s.input.itr.input_vertex(s.sphere.infinity_vertex);
    j["inverted_faces"] = s.sphere.inverted_faces;
    j["covering_degree"] = number_or_null(s.sphere.covering_degree);
    j["centre_residual"] = number_or_null(s.sphere.mobius_residual);
  } else {
    j["infinity_vertex"] = nullptr;
    j["inverted_faces"] = nullptr;
    j["covering_degree"] = nullptr;
    j["centre_residual"] = nullptr;
  }
  // genus 1
  if(s.torus_done) {
    j["tau"] = complex_json(s.torus.tau);
    j["tau_reduced"] = complex_json(s.torus.tau_reduced);
    const auto& m = s.torus.tau_reduction;
    j["tau_reduction"] = Json::array({Json::array({m[0][0], m[0][1]}), Json::array({m[1][0], m[1][1]})});
    j["periods"] = Json::array({complex_json(s.torus.periods[0]), complex_json(s.torus.periods[1])});
    j["seam_error"] = number_or_null(s.torus.seam_error);
  } else {
    j["tau"] = nullptr;
    j["tau_reduced"] = nullptr;
    j["tau_reduction"] = nullptr;
    j["periods"] = nullptr;
    j["seam_error"] = nullptr;
  }
  // genus >= 2
  if(s.hyperbolic_done) {
    const RF::Hyperbolic_uniformization_result& h = s.hyperbolic;
    j["hyperbolic_area"] = number_or_null(h.area);
    std::string word;
    for(int w : h.word) word += (word.empty() ? "" : " ") + std::string(w > 0 ? "x" : "X") + std::to_string(w > 0 ? w : -w);
    j["boundary_word"] = word;
    Json generators = Json::array(), lengths = Json::array();
    for(std::size_t g = 0; g < h.generators.size(); ++g) {
      const RF::Disk_isometry& m = h.generators[g].isometry;
      Json gj;
      gj["name"] = "x" + std::to_string(g + 1);
      gj["matrix"] = Json::array({complex_json(m.a), complex_json(m.b), complex_json(std::conj(m.b)), complex_json(std::conj(m.a))});
      generators.push_back(gj);
      lengths.push_back(number_or_null(h.translation_lengths[g]));
    }
    j["generators"] = generators;
    j["translation_lengths"] = lengths;
    j["relation_error"] = number_or_null(h.relation_error);
    j["side_length_error"] = number_or_null(h.side_length_error);
  } else {
    j["hyperbolic_area"] = nullptr;
    j["boundary_word"] = nullptr;
    j["generators"] = nullptr;
    j["translation_lengths"] = nullptr;
    j["relation_error"] = nullptr;
    j["side_length_error"] = nullptr;
  }
  if(s.sphere_done) j["input_faces_flipped"] = s.sphere.input_faces_flipped;
  else if(s.torus_done) j["input_faces_flipped"] = s.torus.input_faces_flipped;
  else if(s.hyperbolic_done) j["input_faces_flipped"] = s.hyperbolic.input_faces_flipped;
  else j["input_faces_flipped"] = nullptr;
  j["seconds_flow"] = s.flowed ? number_or_null(s.flow.seconds) : Json(nullptr);
  j["seconds_total"] = seconds_since(s.start);
  j["output"] = s.output_written ? Json(s.output_path) : Json(nullptr);
  return j;
}

bool write_report(const Uniformize_run& s)
{
  if(!s.report_enabled) return false;
  return write_run_report(s.paths, s.report_path, uniformize_report(s), s.quiet);
}

int fail(Uniformize_run& s, RF::Status status, const std::string& message)
{
  s.status = RF::status_name(status);
  s.message = message.empty() ? std::string(RF::status_message(status)) : message;
  if(s.paths.memory == nullptr) print_failure(s.status, s.message);
  write_report(s);
  return 1;
}

/// reads and checks INPUT (one component, unreferenced vertices allowed); the topology is
/// decided by the caller
RF::Status read_surface(const Run_paths& paths, Disk_input& in, std::string& message)
{
  const RF::Status rs = read_input(paths, in.mesh, message);
  if(rs != RF::Status::OK) return rs;
  RF::Input_check_options options;
  options.allow_isolated_vertices = true;
  options.allow_multiple_components = false;
  in.check = RF::make_intrinsic_triangulation(in.mesh.soup, in.itr, options);
  in.checked = true;
  if(!in.check) { message = in.check.message; return in.check.status; }
  return RF::Status::OK;
}

/// the OBJ of a per-corner layout: the file's points and faces in file order, `corner_uv` per
/// intrinsic corner as vt (intrinsic corner 3f+k is corner k of input face input_face(f))
Mesh_output per_corner_obj(const Itr& itr, const Mesh_input& mesh, std::vector<std::array<double, 2> > corner_uv)
{
  Mesh_output m;
  m.points = mesh.output_soup().points;
  m.triangles = file_triangles(mesh);
  m.uv_index.resize(m.triangles.size());
  for(Index f = 0; f < Index(itr.number_of_faces()); ++f)
    for(int k = 0; k < 3; ++k) m.uv_index[itr.input_face(f)][std::size_t(k)] = std::size_t(3 * f + Index(k));
  m.uv = std::move(corner_uv);
  return m;
}

int run_uniformize(Uniformize_run& s)
{
  const std::string& input = s.paths.input;
  if(s.paths.memory != nullptr) s.report_enabled = true; // a run in memory writes nothing
  else {
  resolve_output_paths(s.paths.output, s.paths.report, stem_of(input) + "_uniformized", s.output_path, s.report_path);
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
  }

  std::string message;
  const RF::Status rs = read_surface(s.paths, s.input, message);
  if(rs != RF::Status::OK) return fail(s, rs, message);
  if(interrupt_requested()) return fail(s, RF::Status::INTERRUPTED, interrupt_message());
  const Itr& itr = s.input.itr;
  const int genus = s.input.check.genus;
  if(s.input.check.boundary_loops > 0)
    return fail(s, RF::Status::WRONG_TOPOLOGY,
                std::string(RF::status_message(RF::Status::WRONG_TOPOLOGY)) + " (uniformize needs a closed surface; this one has " +
                  std::to_string(s.input.check.boundary_loops) + " boundary loop" + (s.input.check.boundary_loops > 1 ? "s" : "") +
                  ": 'ricci_flow disk' maps a topological disk to the plane, 'ricci_flow cap' embeds its metric as a convex cap)");
  s.closed = true;

  Progress progress;
  progress.quiet = s.quiet;
  progress.start = s.start;
  RF::Flow_settings settings;
  settings.edge_flips = true;
  settings.maximum_running_time = s.options->max_seconds;
  const std::string header_start = std::string("ricci_flow ") + program_version() + ": ";
  RF::Status ws = RF::Status::OK;
  if(genus == 0) {
    std::vector<std::array<double, 3> > points(itr.number_of_vertices());
    for(Index v = 0; v < Index(points.size()); ++v) points[v] = s.input.mesh.soup.points[itr.input_vertex(v)];
    s.sphere = RF::uniformize_sphere(itr, settings, progress.flow_callbacks("flow "), &points);
    s.flow = s.sphere.flow;
    s.flowed = true;
    s.sphere_done = s.sphere.positions.size() == itr.number_of_vertices();
    if(s.sphere.status == RF::Status::INTERRUPTED) return fail(s, RF::Status::INTERRUPTED, interrupt_message());
    if(!s.sphere) return fail(s, s.sphere.status, s.sphere.message);
    const std::string header = header_start + "the sphere map (vertex-scaling Ricci flow, vertex at infinity, Moebius normalisation)\ninput: " + input;
    ws = write_mesh_obj(s.paths, s.output_path, s.input.mesh, input_order(itr, s.input.mesh, s.sphere.positions), header);
  } else if(genus >= 2) {
    s.hyperbolic = RF::uniformize_hyperbolic(itr, settings, progress.flow_callbacks("flow "));
    s.flow = s.hyperbolic.flow;
    s.flowed = true;
    s.hyperbolic_done = s.hyperbolic.input_corner_z.size() == itr.number_of_halfedges();
    if(s.hyperbolic.status == RF::Status::INTERRUPTED) return fail(s, RF::Status::INTERRUPTED, interrupt_message());
    if(!s.hyperbolic) return fail(s, s.hyperbolic.status, s.hyperbolic.message);
    // the Poincare-disk positions per corner as vt
    std::vector<std::array<double, 2> > uv(s.hyperbolic.input_corner_z.size());
    for(std::size_t c = 0; c < uv.size(); ++c) uv[c] = {{s.hyperbolic.input_corner_z[c].real(), s.hyperbolic.input_corner_z[c].imag()}};
    Mesh_output m = per_corner_obj(itr, s.input.mesh, std::move(uv));
    const std::string header = header_start + "the hyperbolic metric (hyperbolic vertex-scaling Ricci flow), a fundamental domain in the Poincare disk as vt\ninput: " + input;
    ws = write_run_obj(s.paths, s.output_path, std::move(m), header);
  } else {
    s.torus = RF::uniformize_torus(itr, settings, progress.flow_callbacks("flow "));
    s.flow = s.torus.flow;
    s.flowed = true;
    s.torus_done = s.torus.input_corner_uv.size() == itr.number_of_halfedges();
    if(s.torus.status == RF::Status::INTERRUPTED) return fail(s, RF::Status::INTERRUPTED, interrupt_message());
    if(!s.torus) return fail(s, s.torus.status, s.torus.message);
    const std::string header = header_start + "the flat torus (vertex-scaling Ricci flow), a fundamental domain as vt\ninput: " + input;
    Mesh_output m = per_corner_obj(itr, s.input.mesh, s.torus.input_corner_uv);
    ws = write_run_obj(s.paths, s.output_path, std::move(m), header);
  }
  if(ws != RF::Status::OK) return fail(s, ws, not_writable(s.output_path));
  s.output_written = s.paths.memory == nullptr;
  if(!s.quiet && s.output_written) std::printf("wrote %s\n", s.output_path.c_str());
  s.status = "OK";
  s.message = RF::status_message(RF::Status::OK);
  if(!write_report(s)) {
    std::remove(s.output_path.c_str()); // no result that looks like a success without its report
    return 1;
  }
  return 0;
}

class Uniformize_command : public Command
{
public:
  const char* name() const override { return "uniformize"; }
  const char* summary() const override { return "constant-curvature metric of a closed surface (sphere, flat torus)"; }

  void add_options(CLI::App& app, bool /*for_batch*/) override
  {
    app.footer(std::string(uniformize_description) + "\n\n" + uniformize_footer);
    app.add_option("--max-seconds", options_.max_seconds, "time limit of the flow in seconds (default: none)")
      ->check(positive_number())->type_name("S");
  }

  int run(const Run_paths& paths, bool quiet) override
  {
    Uniformize_run s;
    s.options = &options_;
    s.paths = paths;
    s.quiet = quiet;
    return run_uniformize(s);
  }

  bool write_failure_report(const Run_paths& paths, const std::string& status, const std::string& message) override
  {
    Uniformize_run s;
    s.options = &options_;
    s.paths = paths;
    s.quiet = true;
    resolve_output_paths(paths.output, paths.report, stem_of(paths.input) + "_uniformized", s.output_path, s.report_path);
    s.report_enabled = true;
    s.status = status;
    s.message = message;
    return write_report(s);
  }

  std::vector<std::string> csv_columns() const override { return {"geometry", "tau_reduced_re", "tau_reduced_im", "hyperbolic_area"}; }
  std::vector<std::string> csv_values(const Json& r) const override
  {
    const bool tau = r.contains("tau_reduced") && r["tau_reduced"].is_array() && r["tau_reduced"].size() == 2;
    return {r.contains("geometry") ? csv_text(r["geometry"]) : std::string(), tau ? csv_text(r["tau_reduced"][0]) : std::string(),
            tau ? csv_text(r["tau_reduced"][1]) : std::string(),
            r.contains("hyperbolic_area") ? csv_text(r["hyperbolic_area"]) : std::string()};
  }

private:
  Uniformize_options options_;
};

} // namespace

std::unique_ptr<Command> make_uniformize_command() { return std::unique_ptr<Command>(new Uniformize_command()); }

} // namespace ricci_flow_cli
