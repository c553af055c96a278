// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_FLIP_TO_DELAUNAY_H
#define CGAL_RICCI_FLOW_FLIP_TO_DELAUNAY_H

/// \file flip_to_delaunay.h
/// Intrinsic Delaunay flips: the exact Delaunay test of an edge, and flipping to Delaunay with
/// Ptolemy (conformal) or isometric flips, of Euclidean or hyperbolic triangles.

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/delaunay_predicate.h>
#include <CGAL/Ricci_flow/internal/exact_predicates.h>
#include <CGAL/Ricci_flow/internal/extended_precision.h>

#include <cmath>
#include <cstddef>
#include <deque>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
How a flip sets the length of the new diagonal kl of the quadrilateral (i, l, j, k).
*/
enum class Flip_rule
{
  /// `l_kl = (l_ik l_jl + l_il l_jk) / l_ij`: keeps the discrete conformal class (Penner
  /// coordinates of the decorated hyperbolic metric), commutes with vertex scaling; the one to
  /// use inside a vertex-scaling flow. Changes the Euclidean metric unless the quad is cyclic.
  PTOLEMY,
  /// the distance of k and l in the planar layout of the two triangles: keeps the metric (angle
  /// sums, curvature); needs valid triangles and a convex quad (true for a non-Delaunay edge)
  EUCLIDEAN,
  /// the lengths are those of hyperbolic triangles (curvature -1): Ptolemy's relation on
  /// sinh(l/2), `sinh(l_kl/2) = (sinh(l_ik/2) sinh(l_jl/2) + sinh(l_il/2) sinh(l_jk/2)) / sinh(l_ij/2)`.
  /// It keeps the hyperbolic discrete conformal class and commutes with hyperbolic vertex scaling
  /// `sinh(l/2) = e^((u_i+u_j)/2) sinh(l0/2)` (Bobenko, Pinkall, Springborn 2015); it equals the
  /// hyperbolic isometric flip on a quad inscribed in a circle
  HYPERBOLIC_PTOLEMY,
  /// hyperbolic triangles: the hyperbolic distance of k and l when the two triangles are laid out
  /// in the hyperbolic plane on either side of ij; keeps the hyperbolic metric; needs valid
  /// triangles and a convex quad
  HYPERBOLIC
};

/// \ingroup PkgRicciFlowRef
/// true for the rules whose lengths are those of hyperbolic triangles
inline bool is_hyperbolic(Flip_rule rule) { return rule == Flip_rule::HYPERBOLIC_PTOLEMY || rule == Flip_rule::HYPERBOLIC; }

/// \ingroup PkgRicciFlowRef
/// The outcome of `flip_to_delaunay()`.
struct Flip_result
{
  Status status = Status::OK; ///< `OK` iff every edge is Delaunay at the end
  std::string message;        ///< empty for `OK`, otherwise what stopped the flips
  std::size_t flips = 0;      ///< number of flips done (also when the status is not `OK`)
};

namespace internal {

/// the five lengths of the quad of interior edge e: l_ik, l_jk (face of h), l_il, l_jl (face of twin), l_ij
inline void quad_lengths(const Intrinsic_triangulation& itr, const std::vector<double>& lengths,
                         Intrinsic_triangulation::Index e, double out[5])
{
  typedef Intrinsic_triangulation Itr;
  const Itr::Index h = itr.edge_halfedge(e), t = itr.twin(h);
  out[0] = lengths[itr.edge(Itr::prev(h))]; // k -> i
  out[1] = lengths[itr.edge(Itr::next(h))]; // j -> k
  out[2] = lengths[itr.edge(Itr::next(t))]; // i -> l
  out[3] = lengths[itr.edge(Itr::prev(t))]; // l -> j
  out[4] = lengths[e];
}

/// 4A of a triangle with sides (a, b, c), Kahan's ordering; NaN-free, 0 if not a triangle
inline double four_area(double a, double b, double c)
{
  if(a < b) std::swap(a, b);
  if(b < c) std::swap(b, c);
  if(a < b) std::swap(a, b);
  const double f = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return f > 0 ? std::sqrt(f) : 0.0;
}

/// distance of k and l after laying out (i, j, k) above and (j, i, l) below the segment ij;
/// a negative value if a face is not a valid triangle or the quad is not strictly convex (kl
/// does not cross ij between i and j: the flip would change the angle sums)
inline double euclidean_flip_length(const double q[5])
{
  const double l_ik = q[0], l_jk = q[1], l_il = q[2], l_jl = q[3], l_ij = q[4];
  if(!is_valid_euclidean_triangle(l_ij, l_jk, l_ik) || !is_valid_euclidean_triangle(l_ij, l_jl, l_il)) return -1;
  const double xk = (l_ij * l_ij + l_ik * l_ik - l_jk * l_jk) / (2 * l_ij);
  const double yk = four_area(l_ij, l_jk, l_ik) / (2 * l_ij);
  const double xl = (l_ij * l_ij + l_il * l_il - l_jl * l_jl) / (2 * l_ij);
  const double yl = four_area(l_ij, l_jl, l_il) / (2 * l_ij);
  const double cross = (xk * yl + xl * yk) / (yk + yl); // where kl meets the line ij
  if(!(cross > 0 && cross < l_ij)) return -1;
  return std::hypot(xk - xl, yk + yl);
}

/// the angle at the first corner a of a hyperbolic triangle with sides b, c at a and a opposite
/// (half-angle form, tan^2(theta/2) = sinh(s-b) sinh(s-c) / (sinh s sinh(s-a)), stable for thin
/// triangles); NaN if not a triangle
inline double hyperbolic_angle(double opposite, double b, double c)
{
  const double s = 0.5 * (opposite + b + c);
  const double num = std::sinh(s - b) * std::sinh(s - c), den = std::sinh(s) * std::sinh(s - opposite);
  if(!(num > 0) || !(den > 0)) return std::numeric_limits<double>::quiet_NaN();
  return 2 * std::atan(std::sqrt(num / den));
}

/// the hyperbolic distance of k and l after laying out the hyperbolic triangles (i, j, k) and
/// (j, i, l) on either side of ij: the cosine law at i with the angle alpha + beta, in the form
/// sinh^2(d/2) = sinh^2((a - b)/2) + sinh a sinh b sin^2(theta/2); a negative value if a face is
/// not a valid triangle or the quad is not strictly convex (its angle at i or at j reaches pi)
inline double hyperbolic_flip_length(const double q[5])
{
  const double l_ik = q[0], l_jk = q[1], l_il = q[2], l_jl = q[3], l_ij = q[4];
  if(!is_valid_euclidean_triangle(l_ij, l_jk, l_ik) || !is_valid_euclidean_triangle(l_ij, l_jl, l_il)) return -1;
  const double pi = internal::pi_of<double>();
  const double theta = hyperbolic_angle(l_jk, l_ij, l_ik) + hyperbolic_angle(l_jl, l_ij, l_il);   // at i
  const double theta_j = hyperbolic_angle(l_ik, l_ij, l_jk) + hyperbolic_angle(l_il, l_ij, l_jl); // at j
  if(!(theta > 0 && theta < pi) || !(theta_j > 0 && theta_j < pi)) return -1;
  const double sh = std::sinh(0.5 * (l_ik - l_il)), sn = std::sin(0.5 * theta);
  const double x = sh * sh + std::sinh(l_ik) * std::sinh(l_il) * sn * sn;
  return x > 0 && std::isfinite(x) ? 2 * std::asinh(std::sqrt(x)) : -1;
}

/// the quad of e as the test sees it: the lengths, or sinh(l/2) of them for hyperbolic triangles
inline void delaunay_quad(const Intrinsic_triangulation& itr, const std::vector<double>& lengths,
                          Intrinsic_triangulation::Index e, bool hyperbolic, double q[5])
{
  quad_lengths(itr, lengths, e, q);
  if(hyperbolic) for(int k = 0; k < 5; ++k) q[k] = std::sinh(0.5 * q[k]);
}

} // namespace internal


/*!
\ingroup PkgRicciFlowRef
`is_delaunay_edge()` (below) for the triangles of `rule`: with `Flip_rule::HYPERBOLIC_PTOLEMY` or
`Flip_rule::HYPERBOLIC` the lengths are hyperbolic, and the test is the same exact test on
sinh(l/2) (each rounded once to a double). For hyperbolic triangles it is the condition
alpha_k + alpha_l <= (the four angles of the two faces at i and j), the empty circumdisk (the
other apex lies on the far side of the plane of a face in the hyperboloid model), and the
Delaunay test of the decorated ideal triangulation whose lambda-lengths are sinh(l/2).
*/
inline bool is_delaunay_edge(const Intrinsic_triangulation& itr, const std::vector<double>& lengths,
                             Intrinsic_triangulation::Index e, Flip_rule rule)
{
  if(itr.is_boundary_edge(e)) return true;
  double q[5];
  internal::delaunay_quad(itr, lengths, e, is_hyperbolic(rule), q);
  return internal::delaunay_sign(q[0], q[1], q[2], q[3], q[4]) != CGAL::NEGATIVE;
}

/*!
\ingroup PkgRicciFlowRef
true iff the edge `e` is Delaunay for the per-edge `lengths` (indexed like the edges of `itr`):
boundary edges always are; for an interior edge ij between the faces (i, j, k) and (j, i, l),
iff
  (l_ik^2 + l_jk^2 - l_ij^2) / (l_ik l_jk) + (l_il^2 + l_jl^2 - l_ij^2) / (l_il l_jl) >= 0,
decided exactly on the double lengths (interval filter, rational fallback, no square roots).
For Euclidean triangles this is alpha_k + alpha_l <= pi; the test is defined, and is the
Delaunay test of Penner's lambda-lengths, also when a triangle inequality fails. Ties (= 0,
a cyclic quad) count as Delaunay.
\pre lengths are positive and finite.
*/
inline bool is_delaunay_edge(const Intrinsic_triangulation& itr, const std::vector<double>& lengths,
                             Intrinsic_triangulation::Index e)
{
  return is_delaunay_edge(itr, lengths, e, Flip_rule::PTOLEMY);
}

/// \ingroup PkgRicciFlowRef
/// true iff every edge is Delaunay (`is_delaunay_edge()`; with `rule`, for its triangles)
inline bool is_delaunay(const Intrinsic_triangulation& itr, const std::vector<double>& lengths,
                        Flip_rule rule = Flip_rule::PTOLEMY)
{
  for(Intrinsic_triangulation::Index e = 0; e < Intrinsic_triangulation::Index(itr.number_of_edges()); ++e)
    if(!is_delaunay_edge(itr, lengths, e, rule)) return false;
  return true;
}

/*!
\ingroup PkgRicciFlowRef
flips the interior edge `e` (`Intrinsic_triangulation::flip_edge()`) and sets `lengths[e]` to the
length of the new diagonal by `rule`. Returns false, changing nothing, if the triangulation
refuses the flip, or, for `Flip_rule::EUCLIDEAN` and `Flip_rule::HYPERBOLIC`, if a face of the
quad or of the result is not a valid triangle (a non-convex quad).
*/
inline bool flip_edge(Intrinsic_triangulation& itr, std::vector<double>& lengths,
                      Intrinsic_triangulation::Index e, Flip_rule rule = Flip_rule::PTOLEMY)
{
  if(itr.is_boundary_edge(e)) return false;
  double q[5];
  internal::quad_lengths(itr, lengths, e, q);
  double l_kl;
  if(rule == Flip_rule::PTOLEMY) {
    l_kl = (q[0] * q[3] + q[2] * q[1]) / q[4];
  } else if(rule == Flip_rule::HYPERBOLIC_PTOLEMY) {
    double s[5];
    for(int k = 0; k < 5; ++k) s[k] = std::sinh(0.5 * q[k]);
    l_kl = 2 * std::asinh((s[0] * s[3] + s[2] * s[1]) / s[4]);
  } else {
    l_kl = rule == Flip_rule::HYPERBOLIC ? internal::hyperbolic_flip_length(q) : internal::euclidean_flip_length(q);
    // the new faces (k, l, j) and (l, k, i) must be triangles
    if(!(l_kl > 0) || !internal::is_valid_euclidean_triangle(l_kl, q[3], q[1]) ||
       !internal::is_valid_euclidean_triangle(l_kl, q[0], q[2])) return false;
  }
  if(!(l_kl > 0) || !std::isfinite(l_kl)) return false;
  if(!itr.flip_edge(e)) return false;
  lengths[e] = l_kl;
  return true;
}

namespace internal {

/// the first interior edge that is not Delaunay for `lengths` and cannot flip because an end point
/// has degree 2 (its flip would leave that vertex inside a loop, a self-folded triangle, which
/// `itr.self_folded_triangles()` refuses), or `null()` (always when self-folded triangles are allowed)
inline Intrinsic_triangulation::Index needs_self_folded_triangle(const Intrinsic_triangulation& itr, const std::vector<double>& lengths)
{
  typedef Intrinsic_triangulation Itr;
  if(itr.self_folded_triangles()) return Itr::null();
  for(Itr::Index e = 0; e < Itr::Index(itr.number_of_edges()); ++e) {
    if(itr.is_boundary_edge(e)) continue;
    const Itr::Index h = itr.edge_halfedge(e), t = itr.twin(h);
    if(Itr::face(h) == Itr::face(t)) continue;
    const bool degree_2 = itr.twin(Itr::next(h)) == Itr::prev(t) || itr.twin(Itr::prev(h)) == Itr::next(t);
    if(degree_2 && !is_delaunay_edge(itr, lengths, e)) return e;
  }
  return Itr::null();
}

/// undoes the connectivity of the last flip of `e` (three more flips: four flips of an edge leave
/// its quadrilateral, and every face, halfedge and edge index, as they were); lengths untouched
inline void undo_flip(Intrinsic_triangulation& itr, Intrinsic_triangulation::Index e)
{
  itr.flip_edge(e); itr.flip_edge(e); itr.flip_edge(e);
}

/// the test and the flip of flip_to_delaunay_impl() on double lengths: `is_delaunay_edge()`,
/// `flip_edge()`
inline bool delaunay_edge_of(const Intrinsic_triangulation& itr, const std::vector<double>& lengths,
                             Intrinsic_triangulation::Index e, Flip_rule rule)
{ return is_delaunay_edge(itr, lengths, e, rule); }
inline bool flip_edge_of(Intrinsic_triangulation& itr, std::vector<double>& lengths, Intrinsic_triangulation::Index e, Flip_rule rule)
{ return flip_edge(itr, lengths, e, rule); }

/// the same on binary128 lengths (Flow_settings::precision = Precision::QUAD), for
/// `Flip_rule::PTOLEMY` only: the exact lambda-length test on the binary128 values, and the
/// Ptolemy length; any other rule, and a new length outside the exact range, refuse the flip
inline bool delaunay_edge_of(const Intrinsic_triangulation& itr, const std::vector<Quad>& lengths,
                             Intrinsic_triangulation::Index e, Flip_rule rule)
{
  typedef Intrinsic_triangulation Itr;
  if(itr.is_boundary_edge(e) || rule != Flip_rule::PTOLEMY) return true;
  const Itr::Index h = itr.edge_halfedge(e), t = itr.twin(h);
  return delaunay_sign(lengths[itr.edge(Itr::prev(h))], lengths[itr.edge(Itr::next(h))], lengths[itr.edge(Itr::next(t))],
                       lengths[itr.edge(Itr::prev(t))], lengths[e]) != CGAL::NEGATIVE;
}
inline bool flip_edge_of(Intrinsic_triangulation& itr, std::vector<Quad>& lengths, Intrinsic_triangulation::Index e, Flip_rule rule)
{
  typedef Intrinsic_triangulation Itr;
  if(itr.is_boundary_edge(e) || rule != Flip_rule::PTOLEMY) return false;
  const Itr::Index h = itr.edge_halfedge(e), t = itr.twin(h);
  const Quad l_kl = (lengths[itr.edge(Itr::prev(h))] * lengths[itr.edge(Itr::prev(t))] +
                     lengths[itr.edge(Itr::next(t))] * lengths[itr.edge(Itr::next(h))]) / lengths[e];
  if(!in_exact_range(l_kl) || !itr.flip_edge(e)) return false;
  lengths[e] = l_kl;
  return true;
}

/// `flip_to_delaunay()` with edges that are never flipped (`is_constrained(e)`, treated as
/// Delaunay) and a callback `on_flip(e)` after each flip (the triangulation and `lengths` are
/// already updated when it is called); `FT` is `double` or `Quad`
///
/// With `seed`, the caller guarantees that every edge not in `seed` is Delaunay (or constrained):
/// the first pass starts from `seed` alone, and the test after each pass covers only the edges
/// that were queued (an edge's test changes only when a flip changes its quad, which queues it).
template <class FT, class Constrained, class On_flip>
Flip_result flip_to_delaunay_impl(Intrinsic_triangulation& itr, std::vector<FT>& lengths,
                                  std::size_t max_flips_per_pass, Flip_rule rule,
                                  const Constrained& is_constrained, On_flip&& on_flip,
                                  const std::vector<Intrinsic_triangulation::Index>* seed = nullptr)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  Flip_result r;
  const std::size_t ne = itr.number_of_edges();
  if(lengths.size() != ne) {
    r.status = Status::INVALID_PARAMETER;
    r.message = "flip_to_delaunay: " + std::to_string(lengths.size()) + " lengths for " + std::to_string(ne) + " edges";
    return r;
  }
  using std::isfinite;
  for(std::size_t e = 0; e < ne; ++e)
    if(!(lengths[e] > 0) || !isfinite(lengths[e])) {
      r.status = Status::INVALID_PARAMETER;
      r.message = "flip_to_delaunay: the length of edge " + std::to_string(e) + " is not positive and finite";
      return r;
    }
  const std::size_t cap = max_flips_per_pass > 0 ? max_flips_per_pass : 10 * ne;
  const int max_passes = 16;
  auto delaunay = [&](Index e) { return is_constrained(e) || delaunay_edge_of(itr, lengths, e, rule); };

  std::vector<char> queued(ne, 0), touched(seed ? ne : 0, 0);
  std::vector<Index> seen; // with a seed: the edges queued so far
  std::deque<Index> queue;
  auto push = [&](Index e) {
    if(queued[e] || itr.is_boundary_edge(e)) return;
    queued[e] = 1;
    queue.push_back(e);
    if(seed && !touched[e]) { touched[e] = 1; seen.push_back(e); }
  };
  if(seed) { for(Index e : *seed) if(e < Index(ne)) push(e); }
  else for(Index e = 0; e < Index(ne); ++e) push(e);

  for(int pass = 0; pass < max_passes; ++pass) {
    std::size_t flips_in_pass = 0;
    while(!queue.empty()) {
      const Index e = queue.front();
      queue.pop_front();
      queued[e] = 0;
      if(delaunay(e)) continue;
      if(flips_in_pass == cap) {
        r.status = Status::NOT_CONVERGED;
        r.message = "flip cap reached: " + std::to_string(cap) + " flips in pass " + std::to_string(pass + 1) +
                    " and edges are still not Delaunay";
        return r;
      }
      if(!flip_edge_of(itr, lengths, e, rule)) continue; // retried after the pass
      ++flips_in_pass;
      ++r.flips;
      on_flip(e);
      const Index h = itr.edge_halfedge(e), t = itr.twin(h);
      push(itr.edge(Itr::next(h))); push(itr.edge(Itr::prev(h)));
      push(itr.edge(Itr::next(t))); push(itr.edge(Itr::prev(t)));
    }
    Index first_bad = Itr::null();
    auto retest = [&](Index e) { if(!delaunay(e)) { if(first_bad == Itr::null()) first_bad = e; push(e); } };
    if(seed) { for(std::size_t k = 0, m = seen.size(); k < m; ++k) retest(seen[k]); }
    else for(Index e = 0; e < Index(ne); ++e) retest(e);
    if(first_bad == Itr::null()) return r; // OK
    if(flips_in_pass == 0) {
      r.status = Status::NOT_CONVERGED;
      r.message = "edge " + std::to_string(first_bad) + " is not Delaunay and cannot be flipped" +
                  std::string(rule == Flip_rule::EUCLIDEAN || rule == Flip_rule::HYPERBOLIC
                                ? " (an end point of degree 2 with self-folded triangles off, or a non-convex quad)"
                                : " (an end point of degree 2, with self-folded triangles off)");
      return r;
    }
  }
  r.status = Status::NOT_CONVERGED;
  r.message = "flip cap reached: " + std::to_string(max_passes) + " passes and edges are still not Delaunay";
  return r;
}

} // namespace internal

/*!
\ingroup PkgRicciFlowRef
flips `itr` to an intrinsic Delaunay triangulation of the per-edge `lengths` (indexed like the
edges of `itr`, updated in place), with the exact test of `is_delaunay_edge()` (for the
hyperbolic rules, on sinh(l/2): `is_delaunay_edge(itr, lengths, e, rule)`): only strict
violations are flipped.

<b>Algorithm.</b> A pass starts from a queue of edges (all interior edges in the first pass),
pops an edge, flips it (`flip_edge()` with `rule`) if it is not Delaunay, and queues the four
sides of its quad. When the queue is empty, every edge is tested again; the edges still not
Delaunay (flips that were refused) seed the next pass. A pass that flips nothing ends the
function.

<b>Flip cap.</b> A pass does at most `max_flips_per_pass` flips (0 means 10 times the number of
edges; in exact arithmetic Ptolemy and Euclidean flips to Delaunay terminate, the cap guards
against cycles caused by rounded lengths); and there are at most 16 passes. Reaching either limit
returns `Status::NOT_CONVERGED` with a message starting "flip cap reached"; the triangulation is
then valid but not Delaunay.

\return `Flip_result::status`: `OK` iff `is_delaunay(itr, lengths, rule)` holds at the end;
`INVALID_PARAMETER` if `lengths` has the wrong size or a length is not positive and finite
(nothing is flipped); `NOT_CONVERGED` at the flip cap, or if a non-Delaunay edge cannot be flipped
(an end point of degree 2 while `itr.self_folded_triangles()` is false, or for the isometric
rules a face that is not a triangle). With self-folded triangles allowed, the flips reach a
Delaunay triangulation in exact arithmetic: the isometric flips of a Euclidean metric (Indermitte
et al. 2001; Bobenko and Springborn 2007), and the Ptolemy flips of lambda-lengths (the
Epstein-Penner convex hull; Gillespie, Springborn and Crane 2021).
`Flip_result::flips` counts the flips done.

After a flip, `itr.input_face()` is meaningless (`itr.has_flips()`), and `itr.length()` is not
updated: `lengths` is the metric.
*/
inline Flip_result flip_to_delaunay(Intrinsic_triangulation& itr, std::vector<double>& lengths,
                                    std::size_t max_flips_per_pass = 0, Flip_rule rule = Flip_rule::PTOLEMY)
{
  return internal::flip_to_delaunay_impl(itr, lengths, max_flips_per_pass, rule,
                                         [](Intrinsic_triangulation::Index) { return false; },
                                         [](Intrinsic_triangulation::Index) {});
}

/*!
\ingroup PkgRicciFlowRef

`flip_to_delaunay()` with constrained edges, for post-processing a result (not an option of the
flow: the flow needs the Delaunay triangulation of its metric, which a constraint would forbid):
an edge e with `constrained[e]` true is never flipped and counts as Delaunay, every other edge is
flipped as above. With `Flip_rule::EUCLIDEAN` on a planar metric this gives the constrained Delaunay
triangulation of the vertices with the constrained edges as constraints (unique where no four
vertices are cocircular: test_flips compares it with `CGAL::Constrained_Delaunay_triangulation_2`);
with the Ptolemy rules, a triangulation of the same discrete conformal class in which every
unconstrained edge is Delaunay. Edge indices are kept by flips, so a constrained edge keeps its
index, its end points and its length.

\param constrained one entry per edge of `itr` (`itr.number_of_edges()`)
\return as `flip_to_delaunay()`, with `OK` iff every unconstrained edge is Delaunay at the end;
`INVALID_PARAMETER` also if `constrained` has the wrong size (nothing is flipped).
*/
inline Flip_result flip_to_delaunay(Intrinsic_triangulation& itr, std::vector<double>& lengths,
                                    const std::vector<bool>& constrained, std::size_t max_flips_per_pass = 0,
                                    Flip_rule rule = Flip_rule::PTOLEMY)
{
  if(constrained.size() != itr.number_of_edges()) {
    Flip_result r;
    r.status = Status::INVALID_PARAMETER;
    r.message = "flip_to_delaunay: " + std::to_string(constrained.size()) + " constrained flags for " +
                std::to_string(itr.number_of_edges()) + " edges";
    return r;
  }
  return internal::flip_to_delaunay_impl(itr, lengths, max_flips_per_pass, rule,
                                         [&](Intrinsic_triangulation::Index e) { return bool(constrained[e]); },
                                         [](Intrinsic_triangulation::Index) {});
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_FLIP_TO_DELAUNAY_H
