// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The discrete Riemann map of a disk given as a CGAL::Surface_mesh: the conformal map onto the
// round unit disk that is exact in the discrete (vertex-scaling) sense. Flat interior, boundary
// vertices concyclic; one Newton system; normalised so that a chosen interior vertex goes to the
// centre and a chosen boundary vertex to angle 0. Then the same mesh onto a rectangle with
// corners at four boundary vertices (a polygon target), whose aspect ratio is the conformal
// modulus of the quadrilateral. Last, the Riemann map again with intrinsic Delaunay flips that may
// cross the boundary (through the symmetric double of the disk): on data/nefertiti.off edges
// cross the boundary in the solution, and the boundary rule measures the boundary through them.
// Then an elongated strip built here (20 quads of 0.05 x 0.1, no interior vertex), on which
// Newton's method from u = 0 fails: the warm start's fixed-point rounds bring it close enough.
// Finally the same strip 1e-7 high (robustness/synthetic_sliver_strip), whose Riemann map puts
// whole faces within 1e-14 of each other on the circle: double precision cannot hold it, binary128
// (Precision::QUAD) can, and its layout is written with the digits it needs.
//
// Usage: riemann_map [mesh.off]      (default: data/mushroom.off)
// Output: riemann_map.obj, rectangle_map.obj, riemann_map_flips.obj (and its common subdivision with
// the input, riemann_map_flips_subdivision.obj), riemann_map_strip.obj and riemann_map_thin_strip.obj
// in the current directory.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Ricci_flow.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2                                          Point_2;
typedef K::Point_3                                          Point_3;
typedef CGAL::Surface_mesh<Point_3>                         Mesh;
typedef Mesh::Vertex_index                                  vertex_descriptor;
typedef Mesh::Halfedge_index                                halfedge_descriptor;

namespace RF = CGAL::Ricci_flow;

// the positions and triangles of a mesh, as write_textured_obj() takes them
static void mesh_arrays(const Mesh& mesh, std::vector<std::array<double, 3> >& points, std::vector<std::array<std::size_t, 3> >& triangles)
{
  for(vertex_descriptor v : vertices(mesh)) {
    const Point_3& p = mesh.point(v);
    points.push_back({{ p.x(), p.y(), p.z() }});
  }
  for(Mesh::Face_index f : faces(mesh)) {
    std::array<std::size_t, 3> t;
    std::size_t k = 0;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, mesh), mesh)) t[k++] = std::size_t(v);
    triangles.push_back(t);
  }
}

static bool write_obj(const Mesh& mesh, Mesh::Property_map<vertex_descriptor, Point_2> uv, const std::string& out,
                      const std::string& comment)
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::array<std::size_t, 3> > triangles;
  mesh_arrays(mesh, points, triangles);
  std::vector<std::array<double, 2> > uvs;
  for(vertex_descriptor v : vertices(mesh)) uvs.push_back({{ get(uv, v).x(), get(uv, v).y() }});
  return RF::IO::write_textured_obj(out, points, triangles, uvs, comment) == RF::Status::OK;
}

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : RICCI_FLOW_DATA_DIR "/mushroom.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh) || is_empty(mesh)) {
    std::cerr << "Error: cannot read a mesh from " << filename << std::endl;
    return 1;
  }

  // the boundary, in order
  halfedge_descriptor bh;
  for(halfedge_descriptor h : halfedges(mesh)) if(is_border(h, mesh)) { bh = opposite(h, mesh); break; }
  std::vector<vertex_descriptor> boundary;
  for(halfedge_descriptor h : CGAL::halfedges_around_face(opposite(bh, mesh), mesh)) boundary.push_back(target(h, mesh));
  if(boundary.size() < 4) { std::cerr << "Error: the mesh has no boundary of 4 or more vertices" << std::endl; return 1; }

  // 1. The Riemann map, anchored at the first boundary vertex (the centre: the default, the
  //    interior vertex farthest from the boundary)
  Mesh::Property_map<vertex_descriptor, Point_2> uv =
    mesh.add_property_map<vertex_descriptor, Point_2>("v:uv", Point_2(0, 0)).first;
  const RF::Parameterization_result disk =
    RF::ricci_flow_parameterization(mesh, RF::parameters::boundary_condition(RF::Boundary_condition::CIRCLE)
                                                         .anchor_vertex(boundary.front())
                                                         .vertex_uv_map(uv));
  std::cout << "Riemann map: " << RF::status_name(disk.status) << " (" << disk.message << ")" << std::endl;
  if(!disk) return 1;
  double worst = 0; // distance of the boundary vertices from the unit circle
  for(vertex_descriptor v : boundary) worst = (std::max)(worst, std::abs(std::hypot(get(uv, v).x(), get(uv, v).y()) - 1));
  std::cout << "  Newton iterations: " << disk.flow.iterations << ", factorizations: " << disk.flow.factorizations
            << ", max |k - k_target|: " << disk.flow.max_curvature_error << ", radius before normalisation: "
            << disk.flow.circle_radius << std::endl;
  std::cout << "  boundary on the unit circle to " << worst << ", anchor at (" << get(uv, boundary.front()).x() << ", "
            << get(uv, boundary.front()).y() << "), injective: " << (disk.layout.injective ? "yes" : "no") << std::endl;
  if(!write_obj(mesh, uv, "riemann_map.obj", "discrete Riemann map of " + filename)) return 1;
  std::cout << "wrote riemann_map.obj" << std::endl;

  // 2. A rectangle: corners at four boundary vertices about a quarter of the boundary apart,
  //    curvature pi/2 there, 0 elsewhere on the boundary (straight sides) and inside
  Mesh::Property_map<vertex_descriptor, double> k =
    mesh.add_property_map<vertex_descriptor, double>("v:target_curvature", 0.).first;
  std::array<vertex_descriptor, 4> corner;
  for(int c = 0; c < 4; ++c) {
    corner[c] = boundary[boundary.size() * std::size_t(c) / 4];
    put(k, corner[c], 0.5 * 3.14159265358979323846);
  }
  const RF::Parameterization_result rect =
    RF::ricci_flow_parameterization(mesh, RF::parameters::boundary_condition(RF::Boundary_condition::PRESCRIBED_CURVATURE)
                                                         .target_curvature_map(k)
                                                         .vertex_uv_map(uv));
  std::cout << "rectangle: " << RF::status_name(rect.status) << " (" << rect.message << ")" << std::endl;
  if(!rect) return 1;
  auto dist = [&](vertex_descriptor a, vertex_descriptor b) {
    return std::hypot(get(uv, a).x() - get(uv, b).x(), get(uv, a).y() - get(uv, b).y());
  };
  const double w = dist(corner[0], corner[1]), h = dist(corner[1], corner[2]);
  std::cout << "  Newton iterations: " << rect.flow.iterations << ", sides " << w << " x " << h
            << " (opposite sides " << dist(corner[2], corner[3]) << " x " << dist(corner[3], corner[0])
            << "), conformal modulus " << w / h << std::endl;
  if(!write_obj(mesh, uv, "rectangle_map.obj", "conformal map onto a rectangle of " + filename)) return 1;
  std::cout << "wrote rectangle_map.obj" << std::endl;

  // 3. The Riemann map with flips inside the flow, across the boundary too: the flow moves to the
  //    symmetric double when a boundary face becomes obtuse at its apex, and cuts it back
  const RF::Parameterization_result flipped =
    RF::ricci_flow_parameterization(mesh, RF::parameters::boundary_condition(RF::Boundary_condition::CIRCLE)
                                                         .edge_flips(true)
                                                         .symmetric_double(true)
                                                         .record_flips(true) // for its common subdivision (3b)
                                                         .anchor_vertex(boundary.front())
                                                         .vertex_uv_map(uv));
  std::cout << "Riemann map with flips across the boundary: " << RF::status_name(flipped.status) << " (" << flipped.message << ")"
            << std::endl;
  if(!flipped) return 1;
  worst = 0;
  for(vertex_descriptor v : boundary) worst = (std::max)(worst, std::abs(std::hypot(get(uv, v).x(), get(uv, v).y()) - 1));
  std::cout << "  Newton iterations: " << flipped.flow.iterations << ", flips: " << flipped.flow.flips << ", on the double: "
            << (flipped.symmetric_double ? "yes" : "no") << ", edges crossing the boundary at the end: " << flipped.restoring_flips
            << ", stuck edges: " << flipped.stuck_edges << std::endl;
  std::cout << "  max |k - k_target|: " << flipped.flow.max_curvature_error << ", boundary on the unit circle to " << worst
            << ", intrinsic layout injective: " << (flipped.layout.injective ? "yes" : "no") << ", input faces folded: "
            << flipped.input_faces_flipped << std::endl;
  if(!write_obj(mesh, uv, "riemann_map_flips.obj", "discrete Riemann map with flips across the boundary of " + filename)) return 1;
  std::cout << "wrote riemann_map_flips.obj" << std::endl;

  // 3b. Its common subdivision with the input, for exact texture mapping: the input's triangles cut
  //     by the intrinsic edges, every piece with its exact place on the surface and in the disk
  //     (where the double kept stuck edges, through the Euclidean flips that put their Delaunay
  //     metric back on the symmetric triangulation)
  {
    // the input triangulation the call flowed, rebuilt from the mesh the same way
    RF::Intrinsic_triangulation itr;
    RF::Mesh_correspondence<Mesh> corr;
    const RF::Input_report ir = RF::make_intrinsic_triangulation(mesh, itr, corr);
    if(!ir) { std::cerr << ir.message << std::endl; return 1; }
    const RF::Parameterization_result& pr = flipped;
    RF::Common_subdivision cs;
    std::string message;
    const RF::Status s = RF::compute_common_subdivision(itr, pr, cs, &message);
    if(s != RF::Status::OK) { std::cerr << "common subdivision: " << message << std::endl; return 1; }
    std::cout << "  common subdivision: " << cs.polygons.size() << " pieces, " << cs.vertices.size() << " vertices, "
              << pr.double_euclidean_suffix / 3 << " Euclidean flips after the Ptolemy ones (stuck edges)" << std::endl;
    std::vector<std::array<double, 3> > input_points;
    for(vertex_descriptor v : vertices(mesh)) input_points.push_back({{ mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z() }});
    const std::vector<std::array<double, 3> > points = RF::subdivision_vertex_points(itr, cs, input_points);
    const std::vector<std::array<double, 2> > uvs = RF::subdivision_vertex_uv(cs, pr.corner_uv);
    std::vector<std::array<std::size_t, 3> > triangles;
    for(const RF::Common_subdivision::Polygon& P : cs.polygons)
      for(std::size_t c = 1; c + 1 < P.vertices.size(); ++c) triangles.push_back({{ P.vertices[0], P.vertices[c], P.vertices[c + 1] }});
    if(RF::IO::write_textured_obj("riemann_map_flips_subdivision.obj", points, triangles, uvs,
                                  "common subdivision of " + filename + " and its Riemann map with flips across the boundary") != RF::Status::OK)
      return 1;
    std::cout << "wrote riemann_map_flips_subdivision.obj" << std::endl;
  }

  // 4. An elongated disk: a zigzag strip of 42 boundary vertices. Newton's method on the cyclic
  //    rule fails from u = 0; compute_ricci_flow() then solves convex maps with prescribed
  //    boundary curvature (equal ones, then the cyclic rule at the previous solution) until they
  //    settle, and restarts the Riemann map from there
  Mesh strip;
  std::vector<vertex_descriptor> sv;
  for(int i = 0; i < 42; ++i) sv.push_back(strip.add_vertex(Point_3(0.025 * i, i % 2 ? 0.1 : 0.0, 0)));
  for(std::size_t i = 0; i < 40; ++i) {
    if(i % 2 == 0) strip.add_face(sv[i], sv[i + 2], sv[i + 1]);
    else strip.add_face(sv[i], sv[i + 1], sv[i + 2]);
  }
  Mesh::Property_map<vertex_descriptor, Point_2> suv =
    strip.add_property_map<vertex_descriptor, Point_2>("v:uv", Point_2(0, 0)).first;
  const RF::Parameterization_result elongated =
    RF::ricci_flow_parameterization(strip, RF::parameters::boundary_condition(RF::Boundary_condition::CIRCLE)
                                                          .edge_flips(true)
                                                          .vertex_uv_map(suv));
  std::cout << "Riemann map of a zigzag strip: " << RF::status_name(elongated.status) << " (" << elongated.message << ")"
            << std::endl;
  if(!elongated) return 1;
  std::cout << "  warm start: " << (elongated.flow.warm_start ? "yes" : "no") << ", " << elongated.flow.warm_start_rounds
            << " rounds (" << elongated.flow.warm_start_iterations << " Newton steps), then " << elongated.flow.iterations
            << " Newton steps to max |k - k_target| " << elongated.flow.max_curvature_error << "; injective: "
            << (elongated.layout.injective ? "yes" : "no") << std::endl;
  if(!write_obj(strip, suv, "riemann_map_strip.obj", "discrete Riemann map of a zigzag strip")) return 1;
  std::cout << "wrote riemann_map_strip.obj" << std::endl;

  // 5. The strip 1e-7 high. In double the flow fails, and says that the boundary is crowded; in
  //    binary128 it converges, and the layout comes as pairs of doubles (corner_uv +
  //    corner_uv_low), which the injectivity checks test and the OBJ writes in 36 digits
  Mesh thin;
  std::vector<vertex_descriptor> tv;
  for(int i = 0; i < 42; ++i) tv.push_back(thin.add_vertex(Point_3(0.025 * i, i % 2 ? 1e-7 : 0.0, 0)));
  for(std::size_t i = 0; i < 40; ++i) {
    if(i % 2 == 0) thin.add_face(tv[i], tv[i + 2], tv[i + 1]);
    else thin.add_face(tv[i], tv[i + 1], tv[i + 2]);
  }
  const RF::Parameterization_result in_double =
    RF::ricci_flow_parameterization(thin, RF::parameters::boundary_condition(RF::Boundary_condition::CIRCLE));
  std::cout << "Riemann map of a strip 1e-7 high, in double: " << RF::status_name(in_double.status) << std::endl;
  const RF::Parameterization_result in_quad =
    RF::ricci_flow_parameterization(thin, RF::parameters::boundary_condition(RF::Boundary_condition::CIRCLE)
                                                        .precision(RF::Precision::QUAD));
  std::cout << "  in binary128: " << RF::status_name(in_quad.status) << " (" << in_quad.message << ")" << std::endl;
  if(!in_quad) return 1;
  const RF::Intrinsic_triangulation& T = in_quad.triangulation;
  std::size_t folded_if_rounded = 0;
  for(std::size_t f = 0; f < T.number_of_faces(); ++f) {
    const std::array<double, 2>& a = in_quad.corner_uv[3 * f];
    const std::array<double, 2>& b = in_quad.corner_uv[3 * f + 1];
    const std::array<double, 2>& c = in_quad.corner_uv[3 * f + 2];
    if(CGAL::orientation(Point_2(a[0], a[1]), Point_2(b[0], b[1]), Point_2(c[0], c[1])) != CGAL::LEFT_TURN) ++folded_if_rounded;
  }
  std::cout << "  warm start: " << in_quad.flow.warm_start_rounds << " rounds (" << in_quad.flow.warm_start_iterations
            << " Newton steps), then " << in_quad.flow.iterations << " Newton steps to max |k - k_target| "
            << in_quad.flow.max_curvature_error << "; injective in binary128: " << (in_quad.layout.injective ? "yes" : "no")
            << "; faces that fold if the layout is rounded to doubles: " << folded_if_rounded << std::endl;
  std::vector<std::array<double, 3> > points;
  std::vector<std::array<std::size_t, 3> > triangles;
  mesh_arrays(thin, points, triangles);
  std::vector<std::array<double, 2> > thin_uv(points.size()), uv_low(points.size());
  for(RF::Intrinsic_triangulation::Index c = 0; c < RF::Intrinsic_triangulation::Index(T.number_of_halfedges()); ++c) {
    thin_uv[T.input_vertex(T.origin(c))] = in_quad.corner_uv[c];
    uv_low[T.input_vertex(T.origin(c))] = in_quad.corner_uv_low[c];
  }
  if(RF::IO::write_textured_obj("riemann_map_thin_strip.obj", points, triangles, thin_uv,
                                "discrete Riemann map of a zigzag strip 1e-7 high, in binary128 (36-digit texture coordinates)",
                                &uv_low) != RF::Status::OK)
    return 1;
  std::cout << "wrote riemann_map_thin_strip.obj" << std::endl;
  return 0;
}
