// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The paper's gradient flow du/dt = k_target - k (Flow_method::GRADIENT_FLOW), watched through a
// visitor. The target is the free boundary one (u = 0 on the boundary, flat interior); the flow
// takes linearly implicit steps (I + dt H) du = dt (k_target - k). Every N iterations the visitor
// records the max curvature error and a copy of the curvature of every vertex, which is what an
// animation of the curvature diffusion would colour the mesh with.
//
// The program writes the recorded (iteration, max error) pairs as CSV and prints a summary,
// checking on every recorded state that the curvatures sum to 2 pi chi (Gauss-Bonnet holds for
// every metric, not only the final one), and that the visitor's per-vertex curvature agrees
// with the max error the flow reports.
//
// Usage: record_gradient_flow [mesh.off [N [DT]]]   (default: data/mushroom.off, N = 5, DT = 10)
// Output: record_gradient_flow.csv in the current directory.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Ricci_flow.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3                                          Point_3;
typedef CGAL::Surface_mesh<Point_3>                         Mesh;
typedef Mesh::Vertex_index                                  vertex_descriptor;

namespace RF = CGAL::Ricci_flow;

// One recorded state of the flow.
struct Record
{
  std::size_t iteration;
  double max_error;              // as reported by the flow
  std::vector<double> curvature; // per vertex (intrinsic index = vertex index here)
};

// A model of RicciFlowVisitor: records the initial state, every `every`-th iteration, and the
// last iteration. The state's arrays are only valid during the call, so they are copied.
struct Flow_recorder : RF::Default_flow_visitor
{
  explicit Flow_recorder(std::size_t every) : every(every) {}

  void on_start(const RF::Flow_state& s) { records.push_back(copy(s)); }

  bool on_iteration(const RF::Flow_state& s)
  {
    if(s.iteration % every == 0)
      records.push_back(copy(s));
    else
      last = copy(s);
    return true; // never stop the flow
  }

  void on_finish(const RF::Flow_result& r)
  {
    if(!records.empty() && records.back().iteration < r.iterations && last.iteration == r.iterations)
      records.push_back(last);
    finished = true;
  }

  static Record copy(const RF::Flow_state& s)
  {
    return Record{ s.iteration, s.max_curvature_error, *s.curvature };
  }

  std::size_t every;
  std::vector<Record> records;
  Record last{ 0, 0., {} };
  bool finished = false;
};

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : RICCI_FLOW_DATA_DIR "/mushroom.off";
  const std::size_t every = (argc > 2) ? std::size_t(std::strtoul(argv[2], nullptr, 10)) : 5;
  const double dt = (argc > 3) ? std::strtod(argv[3], nullptr) : 10.0;
  if(every == 0 || !(dt > 0))
  {
    std::cerr << "Error: N must be a positive integer and DT a positive number" << std::endl;
    return 1;
  }

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh) || is_empty(mesh))
  {
    std::cerr << "Error: cannot read a mesh from " << filename << std::endl;
    return 1;
  }

  // The gradient flow with a time step of 10 (the default is 0.5): the steps are implicit, so
  // any dt > 0 is stable, and a larger dt reaches the fixed point in fewer steps (dt -> infinity
  // would be Newton's method). The accuracy is looser than Newton's default 1e-10 because the
  // gradient flow converges only linearly; the iteration cap ends a run that is too slow with
  // NOT_CONVERGED. The visitor is passed with std::ref so that its records survive the call.
  Flow_recorder recorder(every);
  const RF::Flow_result result =
    RF::compute_ricci_flow(mesh, RF::parameters::flow_method(RF::Flow_method::GRADIENT_FLOW)
                                                .time_step(dt)
                                                .accuracy(1e-8)
                                                .number_of_iterations(5000)
                                                .visitor(std::ref(recorder)));

  std::cout << "status: " << RF::status_name(result.status) << " (" << result.message << ")" << std::endl;
  std::cout << "vertices: " << num_vertices(mesh) << ", faces: " << num_faces(mesh) << std::endl;
  std::cout << "gradient-flow steps: " << result.iterations << ", factorizations: " << result.factorizations
            << ", linear solves: " << result.linear_solves << ", seconds: " << result.seconds << std::endl;
  if(!recorder.finished || recorder.records.empty())
  {
    std::cerr << "Error: the flow did not start (the input was refused)" << std::endl;
    return 1;
  }

  // The CSV: one line per recorded state.
  const std::string out = "record_gradient_flow.csv";
  {
    std::ofstream csv(out.c_str());
    csv << "iteration,max_curvature_error\n" << std::setprecision(17);
    for(const Record& r : recorder.records)
      csv << r.iteration << "," << r.max_error << "\n";
    if(!csv)
    {
      std::cerr << "Error: cannot write " << out << std::endl;
      return 1;
    }
  }

  // Checks on every recorded state: Gauss-Bonnet (sum of all curvatures = 2 pi chi), and the
  // max over interior vertices of |k - 0| is the error the flow reported.
  const double pi = 3.14159265358979323846;
  const long chi = long(num_vertices(mesh)) - long(num_edges(mesh)) + long(num_faces(mesh));
  double worst_gauss_bonnet = 0, worst_error_mismatch = 0;
  for(const Record& r : recorder.records)
  {
    double sum = 0, interior_max = 0;
    for(vertex_descriptor v : vertices(mesh))
    {
      const double k = r.curvature[std::size_t(v)];
      sum += k;
      if(!is_border(v, mesh))
        interior_max = (std::max)(interior_max, std::abs(k));
    }
    worst_gauss_bonnet = (std::max)(worst_gauss_bonnet, std::abs(sum - 2 * pi * double(chi)));
    worst_error_mismatch = (std::max)(worst_error_mismatch, std::abs(interior_max - r.max_error));
  }

  // How the error decays: the gradient flow converges linearly, so the error ratio per step
  // tends to a constant (1 / (1 + dt lambda_min) for the smallest eigenvalue of the Hessian).
  const Record& first = recorder.records.front();
  const Record& final_state = recorder.records.back();
  std::cout << "recorded " << recorder.records.size() << " states (every " << every << " iterations) in " << out
            << std::endl;
  std::cout << std::setprecision(3);
  std::cout << "max |k - k_target|: " << first.max_error << " at iteration 0, " << final_state.max_error
            << " at iteration " << final_state.iteration << std::endl;
  for(std::size_t i = 0; i < recorder.records.size(); i += (std::max<std::size_t>)(1, recorder.records.size() / 6))
    std::cout << "  iteration " << std::setw(5) << recorder.records[i].iteration << ": " << recorder.records[i].max_error
              << std::endl;
  if(recorder.records.size() >= 3)
  {
    const Record& a = recorder.records[recorder.records.size() / 2];
    if(final_state.iteration > a.iteration && a.max_error > 0 && final_state.max_error > 0)
    {
      const double ratio = std::pow(final_state.max_error / a.max_error, 1.0 / double(final_state.iteration - a.iteration));
      std::cout << "mean error ratio per step over the second half: " << ratio
                << " (implied smallest Hessian eigenvalue (1/ratio - 1)/dt = " << (1 / ratio - 1) / dt << ")"
                << std::endl;
    }
  }
  std::cout << "Gauss-Bonnet |sum k - 2 pi chi| over the recorded states: at most " << worst_gauss_bonnet << std::endl;
  std::cout << "visitor curvature vs reported error: differ by at most " << worst_error_mismatch << std::endl;

  const bool consistent = worst_gauss_bonnet < 1e-9 && worst_error_mismatch == 0;
  if(!consistent)
    std::cerr << "Error: a recorded state is inconsistent" << std::endl;
  return (result && consistent) ? 0 : 1;
}
