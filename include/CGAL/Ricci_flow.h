// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_H
#define CGAL_RICCI_FLOW_H

/// \file Ricci_flow.h
/// Umbrella header of the Ricci_flow package (everything but the IO headers).

#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/Polygon_soup.h>
#include <CGAL/Ricci_flow/check_polygon_soup.h>
#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/make_intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/parameters.h>
#include <CGAL/Ricci_flow/Flow_result.h>
#include <CGAL/Ricci_flow/Flow_geometry.h>
#include <CGAL/Ricci_flow/Sparse_symmetric_solver.h>
#include <CGAL/Ricci_flow/Conformal_scheme.h>
#include <CGAL/Ricci_flow/Flow_settings.h>
#include <CGAL/Ricci_flow/Flow_target.h>
#include <CGAL/Ricci_flow/compute_ricci_flow.h>
#include <CGAL/Ricci_flow/layout_planar.h>
#include <CGAL/Ricci_flow/ricci_flow_parameterization.h>
#include <CGAL/Ricci_flow/common_subdivision.h>
#include <CGAL/Ricci_flow/convex_cap_embedding.h>
#include <CGAL/Ricci_flow/conformal_deformation.h>
#include <CGAL/Ricci_flow/surface_topology.h>
#include <CGAL/Ricci_flow/uniformize_sphere.h>
#include <CGAL/Ricci_flow/uniformize_torus.h>
#include <CGAL/Ricci_flow/uniformize_hyperbolic.h>

#endif // CGAL_RICCI_FLOW_H
