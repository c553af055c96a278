// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Intrinsic flips of hyperbolic triangles (flip_to_delaunay.h, Flip_rule::HYPERBOLIC and
// Flip_rule::HYPERBOLIC_PTOLEMY).
//
// 400 points of the hyperbolic plane, drawn uniformly in the Klein disk of radius 0.9 (seeded:
// the output is deterministic), are triangulated by the Euclidean Delaunay triangulation of their
// Klein coordinates. Klein geodesics are straight chords, so this is a geodesic triangulation of
// their hyperbolic convex hull, but not the hyperbolic Delaunay one (Klein circles are ellipses).
//  1. Isometric hyperbolic flips take it to the hyperbolic Delaunay triangulation; every final
//     edge keeps the hyperbolic distance of its end points (the flips keep the metric).
//  2. Hyperbolic vertex scaling sinh(l/2) -> e^((u_i+u_j)/2) sinh(l/2), then Ptolemy flips to the
//     Delaunay triangulation of the scaled metric (with self-folded triangles, which it needs):
//     the discrete conformal class is kept, and a flip of the unscaled lengths, scaled afterwards,
//     gives the same length as the flip of the scaled lengths.
//  3. Constrained edges (post-processing): the input edges between points of the left part of the
//     disk (Klein x < -0.3) are kept as they are, every other edge is flipped to Delaunay.
//
// Usage: hyperbolic_flips
// Output: hyperbolic_flips.obj in the current directory: the hyperbolic Delaunay triangulation
//         drawn in the Poincare disk (vertex positions and uvs are the Poincare coordinates; the
//         edges are drawn straight, the geodesics are circular arcs).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <random>
#include <string>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel         K;
typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vb;
typedef CGAL::Triangulation_data_structure_2<Vb>                    Tds;
typedef CGAL::Delaunay_triangulation_2<K, Tds>                      Delaunay;

namespace RF = CGAL::Ricci_flow;
typedef RF::Intrinsic_triangulation Itr;
typedef Itr::Index Index;

// a point of the Klein disk on the hyperboloid x0^2 - x1^2 - x2^2 = 1
static std::array<double, 3> hyperboloid(const std::array<double, 2>& p)
{
  const double w = 1 / std::sqrt(1 - p[0] * p[0] - p[1] * p[1]);
  return {{ w, w * p[0], w * p[1] }};
}

// hyperbolic distance: 2 asinh(c / 2), c the Minkowski length of the chord (stable for short edges)
static double distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  const double d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  return 2 * std::asinh(std::sqrt((std::max)(0.0, d1 * d1 + d2 * d2 - d0 * d0)) / 2);
}

int main()
{
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> U(-0.9, 0.9);
  std::vector<std::array<double, 2> > klein;
  while(klein.size() < 400) {
    const std::array<double, 2> p = {{ U(rng), U(rng) }};
    if(p[0] * p[0] + p[1] * p[1] < 0.81) klein.push_back(p);
  }
  std::vector<std::pair<K::Point_2, std::size_t> > points;
  for(std::size_t i = 0; i < klein.size(); ++i) points.emplace_back(K::Point_2(klein[i][0], klein[i][1]), i);
  const Delaunay dt(points.begin(), points.end());
  std::vector<std::array<std::size_t, 3> > triangles;
  for(auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    triangles.push_back({{ f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info() }});

  // the intrinsic triangulation with hyperbolic lengths (lengths[3f+k]: corner k to corner k+1)
  std::vector<std::array<double, 3> > X;
  for(const auto& p : klein) X.push_back(hyperboloid(p));
  std::vector<double> lengths(3 * triangles.size());
  for(std::size_t f = 0; f < triangles.size(); ++f)
    for(std::size_t k = 0; k < 3; ++k) lengths[3 * f + k] = distance(X[triangles[f][k]], X[triangles[f][(k + 1) % 3]]);
  Itr itr;
  if(itr.build(klein.size(), triangles, lengths) != RF::Status::OK) {
    std::cerr << "Error: the triangulation could not be built" << std::endl;
    return 1;
  }

  // 1. isometric hyperbolic flips to the hyperbolic Delaunay triangulation
  std::cout << "Klein Delaunay triangulation: " << itr.number_of_faces() << " faces; hyperbolic Delaunay: "
            << (RF::is_delaunay(itr, itr.lengths(), RF::Flip_rule::HYPERBOLIC) ? "yes" : "no") << std::endl;
  Itr hyp = itr;
  std::vector<double> l = itr.lengths();
  const RF::Flip_result r = RF::flip_to_delaunay(hyp, l, 0, RF::Flip_rule::HYPERBOLIC);
  double worst = 0;
  for(Index e = 0; e < Index(hyp.number_of_edges()); ++e) {
    const Index h = hyp.edge_halfedge(e);
    const double d = distance(X[hyp.input_vertex(hyp.origin(h))], X[hyp.input_vertex(hyp.target(h))]);
    worst = (std::max)(worst, std::abs(l[e] - d) / d);
  }
  std::cout << "1. isometric flips: " << RF::status_name(r.status) << ", " << r.flips << " flips, hyperbolic Delaunay: "
            << (RF::is_delaunay(hyp, l, RF::Flip_rule::HYPERBOLIC) ? "yes" : "no")
            << ", max relative error of an edge against the distance of its end points: " << worst << std::endl;
  if(r.status != RF::Status::OK) return 1;

  // 2. hyperbolic vertex scaling, then Ptolemy flips to the Delaunay triangulation of the scaled metric
  std::uniform_real_distribution<double> V(-0.5, 0.5);
  std::vector<double> u(itr.number_of_vertices());
  for(double& x : u) x = V(rng);
  auto scaled = [&u](const Itr& t, const std::vector<double>& len) {
    std::vector<double> out(len.size());
    for(Index e = 0; e < Index(len.size()); ++e) {
      const Index h = t.edge_halfedge(e);
      out[e] = 2 * std::asinh(std::exp(0.5 * (u[t.origin(h)] + u[t.target(h)])) * std::sinh(0.5 * len[e]));
    }
    return out;
  };
  // (the scaled metric has vertices of angle below pi: its Delaunay triangulation may need
  // self-folded triangles, a vertex of degree 1 inside a loop)
  Itr conf = itr;
  conf.set_self_folded_triangles(true);
  std::vector<double> lu = scaled(itr, itr.lengths());
  const RF::Flip_result p = RF::flip_to_delaunay(conf, lu, 0, RF::Flip_rule::HYPERBOLIC_PTOLEMY);
  // the commutation, flip by flip: every interior edge of the input flipped on the unscaled
  // lengths and then scaled, against the same flip of the scaled lengths
  const std::vector<double> l0 = itr.lengths(), l0_scaled = scaled(itr, l0);
  std::size_t flips = 0;
  double commute = 0;
  for(Index e = 0; e < Index(itr.number_of_edges()); ++e) {
    Itr a = itr, b = itr;
    std::vector<double> la = l0, lb = l0_scaled;
    if(!RF::flip_edge(a, la, e, RF::Flip_rule::HYPERBOLIC_PTOLEMY) || !RF::flip_edge(b, lb, e, RF::Flip_rule::HYPERBOLIC_PTOLEMY)) continue;
    commute = (std::max)(commute, std::abs(scaled(a, la)[e] - lb[e]) / lb[e]);
    ++flips;
  }
  std::cout << "2. hyperbolic vertex scaling, then Ptolemy flips: " << RF::status_name(p.status) << ", " << p.flips
            << " flips, Delaunay for the scaled metric: " << (RF::is_delaunay(conf, lu, RF::Flip_rule::HYPERBOLIC) ? "yes" : "no")
            << " (" << conf.number_of_self_folded_faces() << " self-folded faces)"
            << "; over " << flips << " single flips, scaling then flipping = flipping then scaling to " << commute << std::endl;
  if(p.status != RF::Status::OK) return 1;

  // 3. isometric flips with constrained edges: the input edges of the left part are never flipped
  std::vector<bool> constrained(itr.number_of_edges(), false);
  std::size_t kept = 0;
  for(Index e = 0; e < Index(itr.number_of_edges()); ++e) {
    const Index h = itr.edge_halfedge(e);
    if(klein[itr.input_vertex(itr.origin(h))][0] < -0.3 && klein[itr.input_vertex(itr.target(h))][0] < -0.3) {
      constrained[e] = true;
      ++kept;
    }
  }
  Itr cons = itr;
  std::vector<double> lc = itr.lengths();
  const RF::Flip_result c = RF::flip_to_delaunay(cons, lc, constrained, 0, RF::Flip_rule::HYPERBOLIC);
  std::size_t unchanged = 0, delaunay = 0;
  for(Index e = 0; e < Index(cons.number_of_edges()); ++e) {
    if(constrained[e]) unchanged += cons.origin(cons.edge_halfedge(e)) == itr.origin(itr.edge_halfedge(e)) &&
                                    cons.target(cons.edge_halfedge(e)) == itr.target(itr.edge_halfedge(e));
    else delaunay += RF::is_delaunay_edge(cons, lc, e, RF::Flip_rule::HYPERBOLIC);
  }
  std::cout << "3. constrained flips: " << RF::status_name(c.status) << ", " << c.flips << " flips; " << unchanged << " of "
            << kept << " constrained edges unchanged, " << delaunay << " of " << cons.number_of_edges() - kept
            << " other edges Delaunay" << std::endl;
  if(c.status != RF::Status::OK) return 1;

  // the hyperbolic Delaunay triangulation of step 1 in the Poincare disk
  std::vector<std::array<double, 3> > out_points;
  std::vector<std::array<double, 2> > uvs;
  for(const auto& q : klein) {
    const double s = 1 + std::sqrt(1 - q[0] * q[0] - q[1] * q[1]);
    out_points.push_back({{ q[0] / s, q[1] / s, 0.0 }});
    uvs.push_back({{ q[0] / s, q[1] / s }});
  }
  std::vector<std::array<std::size_t, 3> > faces;
  for(Index f = 0; f < Index(hyp.number_of_faces()); ++f)
    faces.push_back({{ std::size_t(hyp.input_vertex(hyp.origin(3 * f))), std::size_t(hyp.input_vertex(hyp.origin(3 * f + 1))),
                       std::size_t(hyp.input_vertex(hyp.origin(3 * f + 2))) }});
  const std::string out = "hyperbolic_flips.obj";
  if(RF::IO::write_textured_obj(out, out_points, faces, uvs, "hyperbolic Delaunay triangulation of 400 points, Poincare disk") != RF::Status::OK) {
    std::cerr << "Error: cannot write " << out << std::endl;
    return 1;
  }
  std::cout << "wrote " << out << std::endl;
  return 0;
}
