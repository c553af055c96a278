// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_PTOLEMY_CORE_H
#define CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_PTOLEMY_CORE_H

/// \file internal/subdivision/ptolemy_core.h
/// Part of `common_subdivision.h` (which includes it after `Common_subdivision`): the common
/// subdivision of T0 and of T = T0 after a sequence of Ptolemy flips (or of Euclidean flips, the
/// overlay of a Euclidean prefix), from the normal coordinates of the flips: the replay, the scale
/// factors of the final metric, the crossings on every edge of T with their parameters along both
/// edges (Ptolemy's relation along the strip of T0 triangles the edge crosses, or the unfolded strip
/// for Euclidean flips), and the polygons, face of T by face of T, from the arcs of T0 in it.

#ifndef CGAL_RICCI_FLOW_COMMON_SUBDIVISION_H
#error "internal/subdivision/ptolemy_core.h is a part of <CGAL/Ricci_flow/common_subdivision.h>: include that header"
#endif

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/flip_to_delaunay.h>
#include <CGAL/Ricci_flow/internal/Normal_coordinates.h>
#include <CGAL/Ricci_flow/internal/subdivision/charts.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

/// the failure of `compute_common_subdivision()` on arguments that do not fit (sizes, lengths, a
/// sequence whose flips do not replay): `Status::INVALID_PARAMETER`, `*message` says why
inline Status subdivision_refusal(std::string* message, const std::string& m)
{
  if(message) *message = "compute_common_subdivision: " + m;
  return Status::INVALID_PARAMETER;
}

/// the failure of an internal consistency check of `compute_common_subdivision()` (a result that
/// the invariants of the construction exclude once the flips replayed: a bug):
/// `Status::CONSISTENCY_CHECK_FAILED`, `*message` says which
inline Status subdivision_inconsistency(std::string* message, const std::string& m)
{
  if(message) *message = "compute_common_subdivision: " + m;
  return Status::CONSISTENCY_CHECK_FAILED;
}

/// a corner of a polygon of the Ptolemy part, as it is found in a face of T
struct Subdivision_corner
{
  Intrinsic_triangulation::Index vertex;     // subdivision vertex
  std::array<double, 3> t_bary;              // in the T face
  Intrinsic_triangulation::Index t0_edge;    // crossing: T0 edge, else null
  Intrinsic_triangulation::Index t0_vertex;  // vertex: its index, else null
};

// what the Ptolemy (or Euclidean) part keeps for the Euclidean prefix: the strips of the crossings
struct Subdivision_extra
{
  std::vector<std::size_t> offset;                   // per edge of T: its first crossing
  std::vector<std::array<double, 4> > lambda;        // per crossing: lambda(k,L), lambda(k,R), lambda(l,L), lambda(l,R)
  std::vector<Intrinsic_triangulation::Index> strip; // per crossing: the halfedge of the reference from R to L
  std::vector<double> u;                             // per vertex: the scale factors
  std::vector<Intrinsic_triangulation::Index> shared;// per edge of T: the reference edge it is, or null
  std::vector<char> shared_same_direction;           // per edge of T
};

/// the crossings of the Ptolemy part with their parameters along both edges
struct Subdivision_crossings
{
  /// per edge e of T: its first crossing (crossing j of e is `offset[e] + j`, vertex `nv + offset[e] + j`); size ne + 1
  std::vector<std::size_t> offset;
  /// per crossing: (1 - tau, tau) along the T edge from its reference halfedge's origin
  std::vector<std::array<double, 2> > t_param;
  /// per crossing: (1 - t, t) along the T0 edge from `T0.edge_halfedge(e0)`'s origin
  std::vector<std::array<double, 2> > t0_param;
};

/// the work arrays of the strip of one edge kl of T, per crossing m (R_m, L_m: the ends of the
/// crossed T0 edge on the right and on the left of k->l)
struct Subdivision_strip
{
  std::vector<double> aL, aR, bL, bR;           // lambda(k, L_m), lambda(k, R_m), lambda(l, L_m), lambda(l, R_m)
  std::vector<std::array<double, 2> > pRL, pkl; // (1 - t, t) along R->L, (1 - tau, tau) along k->l
  std::vector<Intrinsic_triangulation::Index> g;// the crossed T0 halfedge from R_m to L_m
};

/// replays the `n_flips` flips on T = `out.t` (a copy of `t0` that may make self-folded
/// triangles), with the lengths `out.ptolemy_lengths` of T0's metric (flipped by `rule`) and the
/// normal coordinates `nc`; `out.normal_coordinates` per edge of T
inline Status replay_flips(const Intrinsic_triangulation& t0, const Intrinsic_triangulation::Index* flip_sequence,
                           std::size_t n_flips, Flip_rule rule, Common_subdivision& out, Normal_coordinates& nc,
                           std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const std::size_t ne = t0.number_of_edges();
  Itr& t = out.t;
  t = t0;
  t.set_self_folded_triangles(true); // the sequence may make them (a flow with sharp cones)
  std::vector<double>& lambda = out.ptolemy_lengths;
  lambda = t0.lengths();
  nc.init(t0);
  for(std::size_t s = 0; s < n_flips; ++s) {
    const Index e = flip_sequence[s];
    if(e >= ne) return subdivision_refusal(message, "flip " + std::to_string(s) + ": edge " + std::to_string(e) + " does not exist");
    const Normal_coordinates::Edge_state saved = nc.state(e);
    if(!nc.flip(t, e)) return subdivision_refusal(message, "flip " + std::to_string(s) + " of edge " + std::to_string(e) + " is refused or inconsistent");
    if(!flip_edge(t, lambda, e, rule)) {
      nc.set_state(e, saved);
      return subdivision_refusal(message, "flip " + std::to_string(s) + " of edge " + std::to_string(e) + " is refused");
    }
  }
  out.normal_coordinates.resize(ne);
  for(Index e = 0; e < Index(ne); ++e) out.normal_coordinates[e] = nc.normal_coordinate(e);
  return Status::OK;
}

/// the scale factors u per vertex of T: e^{u_i} = (l'_ij l'_ik / l'_jk) / (lambda_ij lambda_ik / lambda_jk),
/// averaged over the corners at i (l' the final lengths, lambda the Ptolemy lengths); `spread`
/// becomes the largest deviation of a corner's value from its vertex's
inline void vertex_scale_factors(const Intrinsic_triangulation& t, const std::vector<double>& lambda,
                                 const std::vector<double>& final_lengths, std::vector<double>& u, double& spread)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const std::size_t nv = t.number_of_vertices(), nf = t.number_of_faces();
  u.assign(nv, 0.0);
  std::vector<double> u_corner(3 * nf);
  std::vector<int> u_count(nv, 0);
  for(Index f = 0; f < Index(nf); ++f)
    for(int k = 0; k < 3; ++k) {
      const Index a = t.edge(Itr::halfedge(f, k)), o = t.edge(Itr::halfedge(f, (k + 1) % 3)), b = t.edge(Itr::halfedge(f, (k + 2) % 3));
      const double val = std::log(final_lengths[a] / lambda[a]) + std::log(final_lengths[b] / lambda[b]) -
                         std::log(final_lengths[o] / lambda[o]);
      u_corner[3 * f + k] = val;
      const Index v = t.origin(Itr::halfedge(f, k));
      u[v] += val; ++u_count[v];
    }
  for(std::size_t v = 0; v < nv; ++v) if(u_count[v] > 0) u[v] /= u_count[v];
  for(Index c = 0; c < Index(3 * nf); ++c)
    spread = (std::max)(spread, std::fabs(u_corner[c] - u[t.origin(c)]));
}

/// the strip of T0 triangles that the T edge e from k to l crosses: `strip.g[m]` the crossed T0
/// halfedge from the right of k->l to its left; refused if it does not run from k to l
inline Status crossing_strip(const Intrinsic_triangulation& t0, const std::vector<Normal_crossing>& S,
                             Intrinsic_triangulation::Index e, Intrinsic_triangulation::Index k,
                             Intrinsic_triangulation::Index l, Subdivision_strip& strip, std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const std::size_t M = S.size();
  std::vector<Index>& g = strip.g;
  for(std::size_t m = 0; m < M; ++m) {
    const Index g0 = t0.edge_halfedge(S[m].e0);
    g[m] = S[m].r2l ? g0 : t0.twin(g0); // from the right of k->l to its left
    if(g[m] == Itr::null()) return subdivision_inconsistency(message, "a boundary edge of T0 is crossed");
  }
  if(t0.apex(g[0]) != k) return subdivision_inconsistency(message, "inconsistent strip (start) of edge " + std::to_string(e));
  for(std::size_t m = 0; m + 1 < M; ++m) {
    const Index tw = t0.twin(g[m]);
    if(g[m + 1] != Itr::next(tw) && g[m + 1] != Itr::prev(tw)) return subdivision_inconsistency(message, "inconsistent strip of edge " + std::to_string(e));
  }
  if(t0.apex(t0.twin(g[M - 1])) != l) return subdivision_inconsistency(message, "inconsistent strip (end) of edge " + std::to_string(e));
  return Status::OK;
}

/// Euclidean flips: the crossing parameters of the strip unfolded in the plane (T0's metric is
/// flat around the edge), by segment intersections; `lambda_e` the edge's length
inline void euclidean_strip_parameters(const Intrinsic_triangulation& t0, std::size_t M, double lambda_e,
                                       Subdivision_strip& strip, double& max_strip_length_error)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef std::array<double, 2> P2;
  const std::vector<Index>& g = strip.g;
  auto L = [&](Index h) { return t0.length(t0.edge(h)); };
  const auto apex_of = apex_position; // on the left of p->q
  const auto orient = orient2;
  std::vector<P2> R(M), Lp(M);
  R[0] = P2{ 0, 0 }; Lp[0] = P2{ L(g[0]), 0 };
  const P2 pk = apex_of(R[0], Lp[0], L(Itr::prev(g[0])), L(Itr::next(g[0])));
  for(std::size_t m = 0; m + 1 < M; ++m) {
    const Index tw = t0.twin(g[m]); // L_m -> R_m, apex x on its left
    const P2 x = apex_of(Lp[m], R[m], L(Itr::prev(tw)), L(Itr::next(tw)));
    if(g[m + 1] == Itr::next(tw)) { R[m + 1] = R[m]; Lp[m + 1] = x; }
    else { R[m + 1] = x; Lp[m + 1] = Lp[m]; }
  }
  const Index twl = t0.twin(g[M - 1]);
  const P2 pl = apex_of(Lp[M - 1], R[M - 1], L(Itr::prev(twl)), L(Itr::next(twl)));
  const double lkl = std::hypot(pl[0] - pk[0], pl[1] - pk[1]);
  max_strip_length_error = (std::max)(max_strip_length_error, std::fabs(lkl / lambda_e - 1));
  for(std::size_t m = 0; m < M; ++m) {
    const double oR = orient(pk, pl, R[m]), oL = orient(pk, pl, Lp[m]); // oR < 0 < oL
    const double ok = orient(R[m], Lp[m], pk), ol = orient(R[m], Lp[m], pl); // ok > 0 > ol
    const double tt = oR / (oR - oL), tau = ok / (ok - ol);
    strip.pRL[m] = { 1 - tt, tt };
    strip.pkl[m] = { 1 - tau, tau };
  }
}

/// Ptolemy flips: the Penner lengths from k and from l to the ends of every crossed T0 edge
/// (Ptolemy's relation swept along the strip, forwards from k and backwards from l) and the
/// crossing parameters t/(1-t) = (lambda_Rk lambda_Rl) / (lambda_Lk lambda_Ll) along R->L and
/// tau/(1-tau) = (lambda_kR lambda_kL) / (lambda_lR lambda_lL) e^{u_k - u_l} along k->l; kept in
/// `extra` from its crossing `first` on
inline void ptolemy_strip_parameters(const Intrinsic_triangulation& t0, const std::vector<Normal_crossing>& S,
                                     double lambda_e, double u_k, double u_l, Subdivision_strip& strip,
                                     double& max_strip_length_error, Subdivision_extra* extra, std::size_t first)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  const std::size_t M = S.size();
  const std::vector<Index>& g = strip.g;
  std::vector<double> &aL = strip.aL, &aR = strip.aR, &bL = strip.bL, &bR = strip.bR;
  // forward sweep: lambda(k, L_m), lambda(k, R_m)
  aL[0] = t0.length(t0.edge(Itr::next(g[0])));
  aR[0] = t0.length(t0.edge(Itr::prev(g[0])));
  for(std::size_t m = 0; m + 1 < M; ++m) {
    const Index tw = t0.twin(g[m]);
    const double l_Rx = t0.length(t0.edge(Itr::next(tw))), l_xL = t0.length(t0.edge(Itr::prev(tw)));
    const double l_kx = (aL[m] * l_Rx + aR[m] * l_xL) / t0.length(S[m].e0);
    if(g[m + 1] == Itr::next(tw)) { aR[m + 1] = aR[m]; aL[m + 1] = l_kx; }
    else { aR[m + 1] = l_kx; aL[m + 1] = aL[m]; }
  }
  // backward sweep: lambda(l, L_m), lambda(l, R_m)
  {
    const Index tw = t0.twin(g[M - 1]);
    bR[M - 1] = t0.length(t0.edge(Itr::next(tw)));
    bL[M - 1] = t0.length(t0.edge(Itr::prev(tw)));
  }
  for(std::size_t m = M - 1; m > 0; --m) {
    const double l_Ly = t0.length(t0.edge(Itr::next(g[m]))), l_yR = t0.length(t0.edge(Itr::prev(g[m])));
    const double l_ly = (bR[m] * l_Ly + bL[m] * l_yR) / t0.length(S[m].e0);
    const Index tw = t0.twin(g[m - 1]);
    if(tw == Itr::prev(g[m])) { bL[m - 1] = l_ly; bR[m - 1] = bR[m]; }
    else { bL[m - 1] = bL[m]; bR[m - 1] = l_ly; }
  }
  const double scale = std::exp(u_k - u_l);
  for(std::size_t m = 0; m < M; ++m) {
    const double lkl = (aR[m] * bL[m] + aL[m] * bR[m]) / t0.length(S[m].e0);
    max_strip_length_error = (std::max)(max_strip_length_error, std::fabs(lkl / lambda_e - 1));
    const double rho0 = (aR[m] / aL[m]) * (bR[m] / bL[m]); // t/(1-t) along R->L
    const double rho = (aR[m] / bR[m]) * (aL[m] / bL[m]) * scale; // tau/(1-tau) along k->l
    strip.pRL[m] = { 1 / (1 + rho0), rho0 / (1 + rho0) };
    strip.pkl[m] = { 1 / (1 + rho), rho / (1 + rho) };
    if(extra) {
      extra->lambda[first + m] = { { aL[m], aR[m], bL[m], bR[m] } };
      extra->strip[first + m] = g[m];
    }
  }
}

/// the vertices of the subdivision: T0's (one-hot coordinates), then the crossings, edge of T by
/// edge of T, with their parameters `X` along both edges
inline Status subdivision_vertices(const Intrinsic_triangulation& t0, const Normal_coordinates& nc, Flip_rule rule,
                                   const std::vector<double>& u, Common_subdivision& out, Subdivision_crossings& X,
                                   Subdivision_extra* extra, std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef Common_subdivision::Vertex Vertex;
  const Itr& t = out.t;
  const std::vector<double>& lambda = out.ptolemy_lengths;
  const std::size_t ne = t0.number_of_edges(), nv = t0.number_of_vertices();
  std::vector<std::size_t>& offset = X.offset;
  offset.assign(ne + 1, 0);
  for(Index e = 0; e < Index(ne); ++e) offset[e + 1] = offset[e] + std::size_t(nc.crossing_count(e));
  std::vector<Vertex>& V = out.vertices;
  V.resize(nv + offset[ne]);
  out.t0_vertex_map.resize(nv);
  for(Index v = 0; v < Index(nv); ++v) {
    Vertex& x = V[v];
    const Index g = t0.vertex_halfedge(v), h = t.vertex_halfedge(v);
    x.t0_face = Itr::face(g); x.t0_barycentric = { 0, 0, 0 }; x.t0_barycentric[g % 3] = 1;
    x.t_face = Itr::face(h); x.t_barycentric = { 0, 0, 0 }; x.t_barycentric[h % 3] = 1;
    x.t0_vertex = v; x.t0_edge = Itr::null(); x.t_edge = Itr::null();
    out.t0_vertex_map[v] = v;
  }
  X.t_param.resize(offset[ne]);
  X.t0_param.resize(offset[ne]);
  Subdivision_strip strip;
  if(extra) {
    extra->offset = offset;
    extra->lambda.assign(offset[ne], std::array<double, 4>{ { 0, 0, 0, 0 } });
    extra->strip.assign(offset[ne], Itr::null());
  }
  for(Index e = 0; e < Index(ne); ++e) {
    const std::vector<Normal_crossing>& S = nc.crossings(e);
    const std::size_t M = S.size();
    if(M == 0) continue;
    const Index hT = t.edge_halfedge(e), k = t.origin(hT), l = t.target(hT);
    strip.g.resize(M); strip.aL.resize(M); strip.aR.resize(M); strip.bL.resize(M); strip.bR.resize(M);
    strip.pRL.resize(M); strip.pkl.resize(M);
    const Status s = crossing_strip(t0, S, e, k, l, strip, message);
    if(s != Status::OK) return s;
    if(rule == Flip_rule::EUCLIDEAN) euclidean_strip_parameters(t0, M, lambda[e], strip, out.max_strip_length_error);
    else ptolemy_strip_parameters(t0, S, lambda[e], u[k], u[l], strip, out.max_strip_length_error, extra, offset[e]);
    for(std::size_t m = 0; m < M; ++m) {
      const std::size_t id = offset[e] + m;
      const std::array<double, 2> pR = strip.pRL[m];
      X.t0_param[id] = S[m].r2l ? pR : std::array<double, 2>{ pR[1], pR[0] };
      X.t_param[id] = strip.pkl[m];
      Vertex& x = V[nv + id];
      x.t0_vertex = Itr::null(); x.t0_edge = S[m].e0; x.t_edge = e;
      const Index g0 = t0.edge_halfedge(S[m].e0);
      x.t0_face = Itr::face(g0); x.t0_barycentric = { 0, 0, 0 };
      x.t0_barycentric[g0 % 3] = X.t0_param[id][0]; x.t0_barycentric[(g0 + 1) % 3] = X.t0_param[id][1];
      x.t_face = Itr::face(hT); x.t_barycentric = { 0, 0, 0 };
      x.t_barycentric[hT % 3] = X.t_param[id][0]; x.t_barycentric[(hT + 1) % 3] = X.t_param[id][1];
    }
  }
  return Status::OK;
}

/// the polygons, face of T by face of T, from the arcs of T0 in it (corner caps and strips, then
/// the arcs emanating from a corner, or the middle piece)
inline Status subdivision_polygons(const Intrinsic_triangulation& t0, const Normal_coordinates& nc,
                                   const Subdivision_crossings& X, Common_subdivision& out, std::string* message)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  typedef Common_subdivision::Polygon Polygon;
  typedef Subdivision_corner Corner;
  const Itr& t = out.t;
  const std::vector<Common_subdivision::Vertex>& V = out.vertices;
  const std::size_t nv = t0.number_of_vertices(), nf = t0.number_of_faces();
  const std::vector<std::size_t>& offset = X.offset;
  const std::vector<std::array<double, 2> >& t_param = X.t_param;
  const std::vector<std::array<double, 2> >& t0_param = X.t0_param;
  auto Xc = [&](Index H, int idx) -> Corner { // crossing number idx along the T halfedge H
    const Index e = t.edge(H);
    const bool ref = t.edge_halfedge(e) == H;
    const int j = ref ? idx : nc.crossing_count(e) - 1 - idx;
    const std::size_t id = offset[e] + std::size_t(j);
    Corner c;
    c.vertex = Index(nv + id);
    c.t_bary = { 0, 0, 0 };
    c.t_bary[H % 3] = ref ? t_param[id][0] : t_param[id][1];
    c.t_bary[(H + 1) % 3] = ref ? t_param[id][1] : t_param[id][0];
    c.t0_edge = V[nv + id].t0_edge; c.t0_vertex = Itr::null();
    return c;
  };
  auto C = [&](Index f, int k) -> Corner { // corner k of the T face f
    Corner c;
    c.vertex = t.origin(Itr::halfedge(f, k));
    c.t_bary = { 0, 0, 0 }; c.t_bary[k] = 1;
    c.t0_edge = Itr::null(); c.t0_vertex = c.vertex;
    return c;
  };
  // the T0 face of the region on the origin side (or target side) of crossing idx along H
  auto T0_face = [&](Index H, int idx, bool origin_side) -> Index {
    const Normal_crossing c = nc.crossing_along(t, H, idx);
    const Index g0 = t0.edge_halfedge(c.e0);
    return Itr::face(c.r2l == origin_side ? g0 : t0.twin(g0));
  };
  bool ok = true;
  auto emit = [&](Index f, Index f0, const std::vector<Corner>& cs) {
    Polygon p;
    p.t0_face = f0; p.t_face = f;
    for(const Corner& c : cs) {
      std::array<double, 3> b0 = { 0, 0, 0 };
      bool found = false;
      for(int k = 0; k < 3 && !found; ++k) {
        const Index g0 = Itr::halfedge(f0, k);
        if(c.t0_edge != Itr::null()) {
          if(t0.edge(g0) != c.t0_edge) continue;
          const std::size_t id = c.vertex - nv;
          const bool ref = t0.edge_halfedge(c.t0_edge) == g0;
          b0[k] = ref ? t0_param[id][0] : t0_param[id][1];
          b0[(k + 1) % 3] = ref ? t0_param[id][1] : t0_param[id][0];
          found = true;
        } else if(t0.origin(g0) == c.t0_vertex) { b0[k] = 1; found = true; }
      }
      if(!found) ok = false;
      p.vertices.push_back(c.vertex);
      p.t_barycentric.push_back(c.t_bary);
      p.t0_barycentric.push_back(b0);
    }
    out.polygons.push_back(std::move(p));
  };
  for(Index f = 0; f < Index(nf) && ok; ++f) {
    Face_arcs a;
    if(!nc.face_arcs(t, f, a)) return subdivision_inconsistency(message, "parity error in face " + std::to_string(f) + " of T");
    const Index H[3] = { Itr::halfedge(f, 0), Itr::halfedge(f, 1), Itr::halfedge(f, 2) };
    // corner caps and strips
    for(int k = 0; k < 3; ++k) {
      const int k2 = (k + 2) % 3, Nin = a.n[k2];
      if(a.c[k] == 0) continue;
      emit(f, T0_face(H[k], 0, true), { C(f, k), Xc(H[k], 0), Xc(H[k2], Nin - 1) });
      for(int d = 0; d + 1 < a.c[k]; ++d)
        emit(f, T0_face(H[k], d + 1, true), { Xc(H[k], d), Xc(H[k], d + 1), Xc(H[k2], Nin - 2 - d), Xc(H[k2], Nin - 1 - d) });
    }
    int ke = -1;
    for(int k = 0; k < 3; ++k) if(a.e[k] > 0) ke = k;
    if(ke >= 0) {
      const int k = ke, k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      const int first = a.c[k1], last = a.c[k1] + a.e[k] - 1;
      for(int q = first; q < last; ++q) emit(f, T0_face(H[k1], q + 1, true), { C(f, k), Xc(H[k1], q), Xc(H[k1], q + 1) });
      if(a.c[k1] > 0) emit(f, T0_face(H[k1], first, true), { C(f, k), Xc(H[k], 0), Xc(H[k1], first - 1), Xc(H[k1], first) });
      else emit(f, T0_face(H[k1], first, true), { C(f, k), C(f, k1), Xc(H[k1], first) });
      if(a.c[k2] > 0) emit(f, T0_face(H[k1], last, false), { C(f, k), Xc(H[k1], last), Xc(H[k1], last + 1), Xc(H[k2], a.c[k2] - 1) });
      else emit(f, T0_face(H[k1], last, false), { C(f, k), Xc(H[k1], last), C(f, k2) });
    } else {
      std::vector<Corner> cs;
      Index f0 = Itr::null();
      for(int k = 0; k < 3; ++k) {
        const int k2 = (k + 2) % 3;
        if(a.c[k] > 0) {
          cs.push_back(Xc(H[k2], a.n[k2] - a.c[k]));
          cs.push_back(Xc(H[k], a.c[k] - 1));
          if(f0 == Itr::null()) f0 = T0_face(H[k], a.c[k] - 1, false);
        } else cs.push_back(C(f, k));
      }
      if(f0 == Itr::null()) { // no arc in f: all sides are edges of T0, f is a face of T0
        const Index e = t.edge(H[0]);
        const Index e0 = nc.shared_edge(e);
        if(e0 == Itr::null()) return subdivision_inconsistency(message, "face " + std::to_string(f) + " of T has an uncrossed side that is not in T0");
        const bool same = (t.edge_halfedge(e) == H[0]) == nc.shared_same_direction(e);
        const Index g0 = t0.edge_halfedge(e0);
        f0 = Itr::face(same ? g0 : t0.twin(g0));
      }
      emit(f, f0, cs);
    }
  }
  if(!ok) return subdivision_inconsistency(message, "a polygon's vertex is not on its T0 face (inconsistent combinatorics)");
  return Status::OK;
}

/// the common subdivision of `t0` and of T = `t0` after the `n_flips` flips (`rule`: Ptolemy
/// flips, or the Euclidean flips of a prefix), for the final lengths `final_lengths_in` on T
/// (without them, the flipped lengths); `extra`, if given, receives the strips, the scale factors
/// and the shared edges (for the Euclidean prefix)
inline Status subdivision_impl(const Intrinsic_triangulation& t0, const Intrinsic_triangulation::Index* flip_sequence,
                               std::size_t n_flips, Flip_rule rule, const std::vector<double>* final_lengths_in,
                               Common_subdivision& out, std::string* message, Subdivision_extra* extra)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  out = Common_subdivision();
  const std::size_t ne = t0.number_of_edges();
  if(final_lengths_in) {
    const std::vector<double>& fl = *final_lengths_in;
    if(fl.size() != ne) return subdivision_refusal(message, std::to_string(fl.size()) + " final lengths for " + std::to_string(ne) + " edges");
    for(std::size_t e = 0; e < ne; ++e)
      if(!(fl[e] > 0) || !std::isfinite(fl[e]))
        return subdivision_refusal(message, "final length of edge " + std::to_string(e) + " is not positive and finite");
  }
  // without final lengths (the Euclidean overlay), the final metric is the flipped one
  const std::vector<double>& final_lengths = final_lengths_in ? *final_lengths_in : out.ptolemy_lengths;

  // 1. replay the flips: connectivity, Ptolemy lengths of T0's metric, crossings
  Normal_coordinates nc;
  Status s = replay_flips(t0, flip_sequence, n_flips, rule, out, nc, message);
  if(s != Status::OK) return s;
  // 2. scale factors u per vertex
  std::vector<double> u;
  vertex_scale_factors(out.t, out.ptolemy_lengths, final_lengths, u, out.max_scale_factor_spread);
  // 3. vertices: T0's, then the crossings with their parameters
  Subdivision_crossings X;
  s = subdivision_vertices(t0, nc, rule, u, out, X, extra, message);
  if(s != Status::OK) return s;
  // 4. polygons, face of T by face of T, from the arcs of T0 in it
  s = subdivision_polygons(t0, nc, X, out, message);
  if(s != Status::OK) return s;
  if(extra) {
    extra->u = u;
    extra->shared.resize(ne);
    extra->shared_same_direction.resize(ne);
    for(Index e = 0; e < Index(ne); ++e) {
      extra->shared[e] = nc.shared_edge(e);
      extra->shared_same_direction[e] = nc.shared_same_direction(e) ? 1 : 0;
    }
  }
  if(message) message->clear();
  return Status::OK;
}

/// the projective map of every polygon P of `cs` (the Ptolemy part: T0' = `tp` with its lengths,
/// T = `cs.t` with its final lengths): final T-barycentric ~ K[P] (T0'-barycentric), homogeneous,
/// 3 x 3 row-major; from the light-cone vectors of T's corners in the frame of P's face of T0'
inline bool ptolemy_polygon_maps(const Intrinsic_triangulation& tp, const Common_subdivision& cs, const Subdivision_extra& ptolemy_extra,
                                 std::vector<Mat3>& K, std::string& why)
{
  typedef Intrinsic_triangulation Itr;
  typedef Common_subdivision::Polygon Polygon;
  typedef Itr::Index Index;
  auto nope = [&](const std::string& m) { why = m; return false; };
  const Itr& t = cs.t;
  const std::size_t nv = tp.number_of_vertices();
  const std::vector<Polygon>& PP = cs.polygons;
  K.assign(PP.size(), Mat3());
  for(std::size_t pi = 0; pi < PP.size(); ++pi) {
    const Polygon& P = PP[pi];
    const Index f = P.t_face, fp = P.t0_face;
    const std::size_t n = P.vertices.size();
    double C[3][3];
    bool have[3] = { false, false, false };
    for(std::size_t c = 0; c < n; ++c) {
      if(P.vertices[c] >= nv) continue;
      for(int j = 0; j < 3; ++j)
        if(P.t_barycentric[c][j] == 1)
          for(int a = 0; a < 3; ++a) if(P.t0_barycentric[c][a] == 1) { have[j] = true; for(int k = 0; k < 3; ++k) C[j][k] = (k == a); }
    }
    const double l01 = tp.length(tp.edge(3 * fp)), l12 = tp.length(tp.edge(3 * fp + 1)), l20 = tp.length(tp.edge(3 * fp + 2));
    const double z = l01 * l01, x = l12 * l12, y = l20 * l20;
    const double Gi[3][3] = { { -x * x, x * y, x * z }, { x * y, -y * y, y * z }, { x * z, y * z, -z * z } };
    const double Gs = 1 / (2 * x * y * z);
    for(std::size_t c = 0; c < n && !(have[0] && have[1] && have[2]); ++c) {
      const std::size_t d = (c + 1) % n;
      int s = -1;
      for(int zz = 0; zz < 3; ++zz) if(P.t_barycentric[c][zz] == 0 && P.t_barycentric[d][zz] == 0) s = (zz + 1) % 3;
      if(s < 0) continue;
      std::size_t cx = c, cy = d; // cx: a crossing on the side
      if(P.vertices[cx] < nv) std::swap(cx, cy);
      if(P.vertices[cx] < nv) continue; // a side of f that is a side of f'
      const Index e = cs.vertices[P.vertices[cx]].t_edge, hT = t.edge_halfedge(e);
      if(t.edge(Itr::halfedge(f, s)) != e) return nope("inconsistent polygon side (Euclidean prefix)");
      const int jk = (Itr::halfedge(f, s) == hT) ? s : (s + 1) % 3, jl = (jk == s) ? (s + 1) % 3 : s; // the corners k, l of f
      const std::size_t m = P.vertices[cx] - nv - ptolemy_extra.offset[e], M = ptolemy_extra.offset[e + 1] - ptolemy_extra.offset[e];
      bool towards_k;
      if(P.vertices[cy] >= nv) towards_k = P.vertices[cy] - nv - ptolemy_extra.offset[e] < m;
      else towards_k = P.t_barycentric[cy][jk] == 1;
      const std::size_t id = ptolemy_extra.offset[e] + m;
      const std::array<double, 4>& lm = ptolemy_extra.lambda[id]; // kL, kR, lL, lR
      const double lkl = cs.ptolemy_lengths[e];
      Index H;
      double lk[3], ll[3];
      if(towards_k) {
        H = ptolemy_extra.strip[id]; // R -> L, apex on k's side
        lk[H % 3] = lm[1]; ll[H % 3] = lm[3]; lk[(H + 1) % 3] = lm[0]; ll[(H + 1) % 3] = lm[2];
        double ak, al;
        if(m == 0) { ak = 0; al = lkl; }
        else {
          const Index tw = tp.twin(ptolemy_extra.strip[id - 1]);
          const std::array<double, 4>& lq = ptolemy_extra.lambda[id - 1];
          if(H == Itr::next(tw)) { ak = lq[0]; al = lq[2]; } else { ak = lq[1]; al = lq[3]; }
        }
        lk[(H + 2) % 3] = ak; ll[(H + 2) % 3] = al;
      } else {
        H = tp.twin(ptolemy_extra.strip[id]); // L -> R, apex on l's side
        lk[H % 3] = lm[0]; ll[H % 3] = lm[2]; lk[(H + 1) % 3] = lm[1]; ll[(H + 1) % 3] = lm[3];
        double ak, al;
        if(m + 1 == M) { ak = lkl; al = 0; }
        else {
          const std::array<double, 4>& lq = ptolemy_extra.lambda[id + 1];
          if(ptolemy_extra.strip[id + 1] == Itr::next(H)) { ak = lq[0]; al = lq[2]; } else { ak = lq[1]; al = lq[3]; }
        }
        lk[(H + 2) % 3] = ak; ll[(H + 2) % 3] = al;
      }
      if(Itr::face(H) != fp) return nope("inconsistent strip face (Euclidean prefix)");
      for(int w = 0; w < 2; ++w) {
        const int j = w ? jl : jk;
        if(have[j]) continue;
        const double* lv = w ? ll : lk;
        const double L2[3] = { lv[0] * lv[0], lv[1] * lv[1], lv[2] * lv[2] };
        for(int a = 0; a < 3; ++a) C[j][a] = Gs * (Gi[a][0] * L2[0] + Gi[a][1] * L2[1] + Gi[a][2] * L2[2]);
        have[j] = true;
      }
    }
    if(!(have[0] && have[1] && have[2])) return nope("a polygon without enough sides on T (Euclidean prefix)");
    // beta = C^T gamma: gamma = (C^T)^{-1} beta; K = diag(e^{-u}) (C^T)^{-1}
    const double a00 = C[0][0], a01 = C[1][0], a02 = C[2][0], a10 = C[0][1], a11 = C[1][1], a12 = C[2][1], a20 = C[0][2], a21 = C[1][2], a22 = C[2][2];
    const double inv[9] = { a11 * a22 - a12 * a21, a02 * a21 - a01 * a22, a01 * a12 - a02 * a11,
                            a12 * a20 - a10 * a22, a00 * a22 - a02 * a20, a02 * a10 - a00 * a12,
                            a10 * a21 - a11 * a20, a01 * a20 - a00 * a21, a00 * a11 - a01 * a10 };
    const double det = a00 * inv[0] + a01 * inv[3] + a02 * inv[6];
    for(int j = 0; j < 3; ++j) {
      const double w = std::exp(-ptolemy_extra.u[t.origin(Itr::halfedge(f, j))]) / det;
      for(int k = 0; k < 3; ++k) K[pi][3 * j + k] = w * inv[3 * j + k];
    }
  }
  return true;
}

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_SUBDIVISION_PTOLEMY_CORE_H
