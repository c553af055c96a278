// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers
//
// deform.cpp: `ricci_flow deform INPUT [--frames N] [--epsilon EPS] [-o DIR]`: the conformal
// deformation of a disk from the flat disk to a convex cap (compute_conformal_deformation()),
// one OBJ per frame, with a report of every frame.

#include "cap_common.h"

#include <CGAL/Ricci_flow/visual_quantities.h>

#include <limits>

namespace ricci_flow_cli {
namespace {

using namespace cap_common;

const char* const deform_description =
  "Conformal deformation of a topological disk from a flat disk to a convex cap, as N OBJ\n"
  "frames: curvature targets k(t) = (1 - t) k0 + t k1, with k0 flat inside and 2 pi / m at each of\n"
  "the m boundary vertices, and k1 the convex target of `ricci_flow cap --flow EPS`. Frame i is at\n"
  "t_i = (i / (N - 1))^2 (dense near t = 0, where the heights grow like sqrt t). Each frame flows\n"
  "the input metric to k(t_i) (vertex-scaling Ricci flow with intrinsic Delaunay flips, started\n"
  "from the previous frame's conformal factors), scales it to the input's area, and embeds it as a\n"
  "convex cap (started from the previous frame's heights); frame 0 (t = 0) is flat: its planar\n"
  "layout at z = 0. Every frame is rotated and translated in the plane to fit the previous one.";

const char* const deform_footer =
  "-o DIR (default ricci_flow_output/<stem>_deform), created if missing: DIR/frame_0000.obj ...\n"
  "(input vertices in input order, input faces, frame 0's flat layout as texture coordinates);\n"
  "the report (default DIR/REPORT.json) gives per frame t, status, iterations, max_defect, ...\n"
  "Ctrl-C (SIGINT) or SIGTERM stops the run after the frames written so far: status INTERRUPTED.\n"
  "exit codes: 0 success, 1 input refused or a frame failed (the report says which),\n"
  "            2 usage error";

struct Deform_options
{
  std::size_t frames = 10;
  double epsilon = default_epsilon;
  std::string texture;   // --texture checker (empty: none)
  std::string glb;       // --glb FILE (empty: none)
};

struct Frame
{
  std::size_t index = 0;
  double t = 0;
  std::string file;
  std::string status = "OK", message;
  RF::Flow_result flow;
  double scale = 1;
  bool capped = false;
  RF::Cap_result cap;             // counts only (iterations, flips, max_defect)
  double height = 0;              // max z
  std::size_t faces_not_in_cap = 0;
  double max_dihedral_excess = 0; // max over interior edges of theta - pi, from the written positions
  bool written = false;
  double seconds = 0;
};

struct Deform_run
{
  Clock::time_point start = Clock::now();
  const Deform_options* options = nullptr;
  Run_paths paths;
  bool quiet = false;
  bool report_enabled = false;
  std::string directory, report_path;
  std::string status = "OK", message;
  Disk_input input;
  std::vector<Frame> frames;
  bool texture_coordinates = false;  // the frames have frame 0's flat layout as vt
  Texture_files texture;
  bool texture_written = false;
  bool glb_written = false;
};

Json frame_json(const Frame& f)
{
  Json j;
  j["frame"] = f.index;
  j["t"] = f.t;
  j["file"] = f.file;
  j["status"] = f.status;
  j["iterations"] = f.cap.iterations;
  j["max_defect"] = f.index == 0 ? Json(0.0) : (f.capped && f.status == "OK" ? number_or_null(f.cap.max_defect) : Json(nullptr));
  j["flips"] = f.cap.flips;
  j["flow_iterations"] = f.flow.iterations;
  j["flow_flips"] = f.flow.flips;
  j["flow_max_curvature_error"] = number_or_null(f.flow.max_curvature_error);
  j["area_scale"] = number_or_null(f.scale);
  j["height"] = number_or_null(f.height);
  j["input_faces_not_in_cap"] = f.faces_not_in_cap;
  j["max_dihedral_excess"] = f.written ? number_or_null(f.max_dihedral_excess) : Json(nullptr);
  j["written"] = f.written;
  j["seconds"] = number_or_null(f.seconds);
  if(f.status != "OK") j["message"] = f.message;
  return j;
}

Json deform_report(const Deform_run& s)
{
  const Deform_options& o = *s.options;
  Json j;
  j["schema_version"] = 1;
  j["command"] = "deform";
  j["status"] = s.status;
  j["message"] = s.message;
  j["input"] = s.paths.input;
  set_input_fields(j, s.input);
  j["frames"] = o.frames;
  j["epsilon"] = o.epsilon;
  j["schedule"] = "t_i = (i / (N - 1))^2";
  std::size_t written = 0, iterations = 0, flips = 0;
  double max_defect = 0;
  for(const Frame& f : s.frames) {
    written += f.written;
    iterations += f.cap.iterations + f.flow.iterations;
    flips += f.cap.flips;
    if(f.capped) max_defect = (std::max)(max_defect, f.cap.max_defect);
  }
  j["frames_written"] = written;
  j["iterations"] = iterations;                 // flow and cap iterations over all frames
  j["max_defect"] = number_or_null(max_defect); // over the cap frames
  j["flips"] = flips;                           // cap flips over all frames
  j["directory"] = s.directory;
  j["seconds_total"] = seconds_since(s.start);
  Json frames = Json::array();
  for(const Frame& f : s.frames) frames.push_back(frame_json(f));
  j["frame_reports"] = frames;
  j["texture_coordinates"] = s.texture_coordinates;
  j["texture"] = o.texture.empty() ? Json(nullptr) : Json(o.texture);
  j["texture_image"] = s.texture_written ? Json(s.texture.image_path) : Json(nullptr);
  j["material"] = s.texture_written ? Json(s.texture.material_path) : Json(nullptr);
  j["glb"] = s.glb_written ? Json(o.glb) : Json(nullptr);
  return j;
}

bool write_report(const Deform_run& s)
{
  if(!s.report_enabled) return false;
  return write_run_report(s.paths, s.report_path, deform_report(s), s.quiet);
}

int fail(Deform_run& s, RF::Status status, const std::string& message)
{
  s.status = RF::status_name(status);
  s.message = message.empty() ? std::string(RF::status_message(status)) : message;
  if(s.paths.memory == nullptr) print_failure(s.status, s.message);
  write_report(s);
  return 1;
}

std::string frame_name(std::size_t i)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "frame_%04zu.obj", i);
  return buf;
}

/// rotates and translates `p` in the xy-plane to fit `q` (least squares, a proper rotation)
void fit_in_plane(std::vector<std::array<double, 3> >& p, const std::vector<std::array<double, 3> >& q)
{
  const std::size_t n = p.size();
  if(n == 0 || q.size() != n) return;
  double cp[2] = {0, 0}, cq[2] = {0, 0};
  for(std::size_t i = 0; i < n; ++i) for(int k = 0; k < 2; ++k) { cp[k] += p[i][k] / double(n); cq[k] += q[i][k] / double(n); }
  double sc = 0, ss = 0; // sum of dot and cross products of the centred points
  for(std::size_t i = 0; i < n; ++i) {
    const double x = p[i][0] - cp[0], y = p[i][1] - cp[1], u = q[i][0] - cq[0], v = q[i][1] - cq[1];
    sc += x * u + y * v;
    ss += x * v - y * u;
  }
  const double r = std::hypot(sc, ss);
  const double c = r > 0 ? sc / r : 1, sn = r > 0 ? ss / r : 0;
  for(std::size_t i = 0; i < n; ++i) {
    const double x = p[i][0] - cp[0], y = p[i][1] - cp[1];
    p[i][0] = c * x - sn * y + cq[0];
    p[i][1] = sn * x + c * y + cq[1];
  }
}

std::string default_directory(const std::string& input)
{
  return std::string(default_output_directory()) + "/" + stem_of(input) + "_deform";
}

/// for --glb: every frame's positions and target curvature density, per file vertex
struct Glb_frames
{
  std::vector<Point_list> points;
  std::vector<std::vector<double> > density;

  /// records a frame: `positions` and `target` (its target curvatures; null: none) per intrinsic
  /// vertex; the density is k_v / area_v at the interior vertices (the boundary's geodesic
  /// curvature is of another kind), 0 on the boundary
  void add(const Itr& itr, const Mesh_input& mesh, const std::vector<double>& vertex_area, const Point_list& positions,
           const std::vector<double>* target)
  {
    points.push_back(input_order(itr, mesh, positions));
    Point_list d(itr.number_of_vertices(), std::array<double, 3>{{0.0, 0.0, 0.0}});
    for(Index v = 0; v < Index(d.size()); ++v)
      if(target != nullptr && vertex_area[v] > 0 && !itr.is_boundary_vertex(v)) d[v][0] = (*target)[v] / vertex_area[v];
    std::vector<double> dv;
    for(const auto& x : input_order(itr, mesh, d)) dv.push_back(x[0]);
    density.push_back(dv);
  }

  /// the frames as morph targets of frame 0 with the checkerboard over `uvs` and the densities
  /// as vertex colours, on one scale over the frames
  Animation animation(const std::string& name, const Mesh_input& mesh, const Uv_list& uvs) const
  {
    double scale = 0;
    for(const auto& fd : density)
      for(double x : fd) scale = (std::max)(scale, std::abs(x));
    Animation a;
    a.name = name;
    a.positions = points.front();
    a.triangles = file_triangles(mesh);
    a.uvs = uvs;
    a.frame_positions = points;
    for(const auto& fd : density) {
      std::vector<RF::Rgb8> c(fd.size());
      for(std::size_t i = 0; i < fd.size(); ++i) c[i] = RF::diverging_color(fd[i], scale);
      a.frame_colors.push_back(c);
    }
    a.texture = checker_image();
    return a;
  }
};

/// --texture: the MTL and the PNG that every frame names; OK or the status, `error` its message
RF::Status write_deform_texture(Deform_run& s, std::string& error)
{
  std::string which;
  const RF::Status ts = write_texture(s.texture, checker_image(), "ricci_flow deform " + s.paths.input, which);
  if(ts != RF::Status::OK) { error = not_writable(which); return ts; }
  s.texture_written = true;
  if(!s.quiet) std::printf("wrote %s\nwrote %s\n", s.texture.material_path.c_str(), s.texture.image_path.c_str());
  return RF::Status::OK;
}

int run_deform(Deform_run& s)
{
  const Deform_options& o = *s.options;
  const std::string& input = s.paths.input;
  if(s.paths.memory != nullptr) s.report_enabled = true; // a run in memory writes nothing
  else {
  s.directory = s.paths.output.empty() ? default_directory(input) : s.paths.output;
  while(s.directory.size() > 1 && s.directory.back() == '/') s.directory.pop_back();
  s.report_path = s.paths.report.empty() ? s.directory + "/REPORT.json" : s.paths.report;
  if(same_file(s.report_path, input))
    return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("the report '" + s.report_path + "' would overwrite the input"));
  std::string error;
  if(!make_parent_directories(s.report_path, error))
    return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("report '" + s.report_path + "': " + error));
  s.report_enabled = true;
  if(!make_directories(s.directory, error))
    return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("output directory '" + s.directory + "': " + error));
  if(!o.glb.empty()) {
    if(same_file(o.glb, input) || same_file(o.glb, s.report_path))
      return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("the glTF file '" + o.glb + "' would overwrite the input or the report"));
    if(!make_parent_directories(o.glb, error))
      return fail(s, RF::Status::FILE_NOT_WRITABLE, not_writable("glTF file '" + o.glb + "': " + error));
  }
  if(!o.texture.empty()) s.texture = texture_files_for(s.directory + "/texture", o.texture);
  for(std::size_t i = 0; i < o.frames; ++i) {
    const std::string f = s.directory + "/" + frame_name(i);
    if(same_file(f, input) || same_file(f, s.report_path))
      return fail(s, RF::Status::FILE_NOT_WRITABLE,
                  not_writable("the frame '" + f + "' would overwrite the " + (same_file(f, input) ? "input" : "report")));
  }
  }

  std::string message;
  const RF::Status rs = read_disk(s.paths, s.input, message);
  if(rs != RF::Status::OK) return fail(s, rs, message);
  if(interrupt_requested()) return fail(s, RF::Status::INTERRUPTED, interrupt_message());
  const Itr& itr = s.input.itr;
  const std::vector<double> k0 = RF::flat_disk_curvature(itr), k1 = RF::convex_cap_curvature(itr, o.epsilon);

  Progress progress;
  progress.quiet = s.quiet;
  progress.start = s.start;
  RF::Deformation_settings settings;
  settings.frames = o.frames;
  settings.flow_callbacks = progress.flow_callbacks("flow ");
  settings.cap.visitor = cap_visitor(progress, "");
  std::vector<std::array<double, 3> > previous; // positions of the previous frame (per intrinsic vertex)
  std::string write_error;
  // frame 0's flat layout as the texture coordinates of every frame (the frames are conformal to it)
  std::vector<std::array<double, 2> > uvs;
  Glb_frames glb_frames;
  const std::vector<double> vertex_area = RF::barycentric_vertex_areas(itr, itr.lengths());
  bool stopped = false;
  auto on_frame = [&](const RF::Deformation_frame& d) {
    s.frames.emplace_back();
    Frame& f = s.frames.back();
    f.index = d.index;
    f.t = d.t;
    f.file = frame_name(d.index);
    f.flow = d.flow;
    f.scale = d.area_scale;
    f.capped = d.index > 0;
    f.cap.iterations = d.cap.iterations;
    f.cap.flips = d.cap.flips;
    f.cap.max_defect = d.cap.max_defect;
    f.max_dihedral_excess = d.max_dihedral_excess;
    std::vector<std::array<double, 3> > positions = *d.positions; // per intrinsic vertex
    for(const auto& p : positions) f.height = (std::max)(f.height, p[2]);
    std::size_t edges = 0;
    count_input_elements_not_in(itr, *d.triangulation, f.faces_not_in_cap, edges);
    fit_in_plane(positions, previous);
    previous = positions;
    if(d.index == 0) {
      uvs = unit_square_vertex_uvs(itr, s.input.mesh, positions);
      s.texture_coordinates = true;
      const RF::Status ts = o.texture.empty() ? RF::Status::OK : write_deform_texture(s, write_error);
      if(ts != RF::Status::OK) { f.status = RF::status_name(ts); f.message = write_error; return false; }
    }
    if(!o.glb.empty()) glb_frames.add(itr, s.input.mesh, vertex_area, positions, d.target);
    const std::string path = s.paths.memory != nullptr ? f.file : s.directory + "/" + f.file;
    const std::string header = std::string("ricci_flow ") + program_version() + ": conformal deformation to a convex cap, frame " +
                               std::to_string(d.index) + " of " + std::to_string(o.frames) + ", t = " + shortest(f.t) +
                               "\ninput: " + input;
    const RF::Status ws = write_mesh_obj(s.paths, path, s.input.mesh, input_order(itr, s.input.mesh, positions), header, uvs,
                                         s.texture_written ? &s.texture.material : nullptr);
    f.seconds = d.seconds;
    if(ws != RF::Status::OK) {
      f.status = RF::status_name(ws);
      f.message = write_error = not_writable(path);
      return false;
    }
    f.written = true;
    if(!s.quiet) {
      std::fprintf(stderr, "frame %zu/%zu  t = %.4g  flow %zu it  cap %zu it  max|kappa| = %.2g  height %.4g\n", d.index + 1,
                   o.frames, f.t, f.flow.iterations, f.cap.iterations, f.capped ? f.cap.max_defect : 0.0, f.height);
      std::fflush(stderr);
      if(s.paths.memory == nullptr) std::printf("wrote %s\n", path.c_str());
    }
    if(interrupt_requested()) { stopped = true; return false; }
    return true;
  };
  const RF::Deformation_result r = RF::compute_conformal_deformation(itr, k0, k1, settings, on_frame);
  if(!write_error.empty()) return fail(s, RF::Status::FILE_NOT_WRITABLE, write_error);
  if(stopped || interrupt_requested() || r.status == RF::Status::INTERRUPTED)
    return fail(s, RF::Status::INTERRUPTED, interrupt_message());
  if(r.status != RF::Status::OK) {
    if(r.failed_frame < o.frames && (s.frames.empty() || s.frames.back().index != r.failed_frame)) {
      // the failing frame: what its flow and its cap reached
      s.frames.emplace_back();
      Frame& f = s.frames.back();
      f.index = r.failed_frame;
      const double x = double(f.index) / double(o.frames - 1);
      f.t = x * x;
      f.file = frame_name(f.index);
      f.status = RF::status_name(r.status);
      f.message = r.message;
      f.flow = r.failed_flow;
      f.capped = !r.failed_cap.heights.empty();
      f.cap.iterations = r.failed_cap.iterations;
      f.cap.flips = r.failed_cap.flips;
      f.cap.max_defect = r.failed_cap.max_defect;
    }
    return fail(s, r.status, r.status == RF::Status::CAP_OVERHANGS ? r.message + "; a larger --epsilon gives flatter walls" : r.message);
  }
  if(!o.glb.empty() && !glb_frames.points.empty()) {
    const RF::Status gs = write_animation_glb(o.glb, glb_frames.animation(stem_of(input) + " deform", s.input.mesh, uvs));
    if(gs != RF::Status::OK) return fail(s, gs, not_writable(o.glb));
    s.glb_written = true;
    if(!s.quiet) std::printf("wrote %s\n", o.glb.c_str());
  }
  s.status = "OK";
  s.message = RF::status_message(RF::Status::OK);
  return write_report(s) ? 0 : 1;
}

class Deform_command : public Command
{
public:
  const char* name() const override { return "deform"; }
  const char* summary() const override { return "conformal deformation from the flat disk to a convex cap"; }

  void add_options(CLI::App& app, bool for_batch) override
  {
    app.footer(std::string(deform_description) + "\n\n" + deform_footer);
    app.add_option("--frames", options_.frames, "number of frames, N >= 2 (default 10)")
      ->check(integer_in_range(2, 100000))->type_name("N");
    app.add_option("--epsilon", options_.epsilon, "the boundary share of the final curvature, in (0, 1) (default 0.05)")
      ->check(number_in_open_interval(0, 1))->type_name("EPS");
    app.add_option("--texture", options_.texture,
                   "also write DIR/texture.mtl and the checkerboard DIR/texture_checker.png,\n"
                   "which every frame names; the frames' texture coordinates (always\n"
                   "written) are frame 0's flat layout, conformal on every frame")
      ->check(CLI::IsMember({"checker"}))->type_name("checker");
    if(!for_batch) // one FILE for every mesh of a batch would be overwritten
      app.add_option("--glb", options_.glb,
                     "also write the deformation as one glTF 2.0 binary file: every frame a\n"
                     "morph target of frame 0, an animation through them (0.5 s a frame), the\n"
                     "checkerboard texture, and the curvature density of each frame's target\n"
                     "as vertex colours (red positive, grey zero, blue negative)")->type_name("FILE");
  }

  int run(const Run_paths& paths, bool quiet) override
  {
    Deform_run s;
    s.options = &options_;
    s.paths = paths;
    s.quiet = quiet;
    return run_deform(s);
  }

  /// batch: OUTDIR/<name>.json, the frames in OUTDIR/<name>/
  Run_paths batch_paths(const std::string& input, const std::string& outdir, const std::string& name) const override
  {
    Run_paths p;
    p.input = input;
    p.output = outdir + "/" + name;
    p.report = outdir + "/" + name + ".json";
    return p;
  }

  bool write_failure_report(const Run_paths& paths, const std::string& status, const std::string& message) override
  {
    Deform_run s;
    s.options = &options_;
    s.paths = paths;
    s.quiet = true;
    s.directory = paths.output.empty() ? default_directory(paths.input) : paths.output;
    s.report_path = paths.report.empty() ? s.directory + "/REPORT.json" : paths.report;
    s.report_enabled = true;
    s.status = status;
    s.message = message;
    return write_report(s);
  }

  std::vector<std::string> csv_columns() const override { return {"frames_written", "max_defect"}; }
  std::vector<std::string> csv_values(const Json& r) const override
  {
    return {r.contains("frames_written") ? csv_text(r["frames_written"]) : std::string(),
            r.contains("max_defect") ? csv_text(r["max_defect"]) : std::string()};
  }
  /// the largest flow error over the frames
  std::string csv_max_curvature_error(const Json& r) const override
  {
    if(!r.contains("frame_reports") || !r["frame_reports"].is_array() || r["frame_reports"].empty()) return std::string();
    double m = 0;
    bool any = false;
    for(const Json& f : r["frame_reports"])
      if(f.contains("flow_max_curvature_error") && f["flow_max_curvature_error"].is_number()) {
        m = (std::max)(m, f["flow_max_curvature_error"].get<double>());
        any = true;
      }
    return any ? csv_text(Json(m)) : std::string();
  }

private:
  Deform_options options_;
};

} // namespace

std::unique_ptr<Command> make_deform_command() { return std::unique_ptr<Command>(new Deform_command()); }

} // namespace ricci_flow_cli
