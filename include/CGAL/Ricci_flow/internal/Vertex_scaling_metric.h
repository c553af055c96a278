// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_VERTEX_SCALING_METRIC_H
#define CGAL_RICCI_FLOW_INTERNAL_VERTEX_SCALING_METRIC_H

// Euclidean vertex scaling on an intrinsic triangulation: l_ij = exp((u_i + u_j)/2) l0_ij,
// corner angles, curvature and the Hessian (cotangent Laplacian) assembled into a fixed sparse
// pattern. Flat arrays only; nothing here depends on the input mesh type.
//
// With a circle packing (set_packing(), the other schemes of Conformal_scheme.h) the lengths are
// l_ij^2 = eps r_i^2 + eps r_j^2 + 2 eta_ij r_i r_j, r_i = r0_i exp(u_i), and the Hessian is the
// weighted Laplacian of the per-halfedge weights d_ij / l_ij, d_ij the signed distance from the
// power centre O of the face's three vertex circles (powers a_v = eps r_v^2: |O - v|^2 - a_v is
// the same for the three vertices) to the edge ij, positive towards the face. With i at 0, j at
// (l_ij, 0) and k above: O_x = (x_ij + a_i - a_j) / (2 l_ij) (equal power to i and j), and equal
// power to k gives, with cot and the area A of the face,
//   d_ij / l_ij = cot(theta_k)/2 + (a_i - a_k)/(4A) - (a_i - a_j) cot(theta_i) / (2 x_ij)
// (x = squared length; symmetric in i and j since cot theta_i + cot theta_j = x_ij / (2A)).
// a = 0 (vertex scaling) gives the circumcentre and cot(theta_k)/2. Scale invariance (rows of H
// sum to 0) makes d theta_i / d u_i = -(d_ij/l_ij + d_ik/l_ik), so the assembly is unchanged.
//
// Multithreading: with CGAL_LINKED_WITH_TBB, triangulations of at least
// `parallel_face_threshold` faces update the lengths (per edge), the angles and the validity
// (per face) and the curvature (per vertex) with tbb::parallel_for. Every output value is written
// by one task only and computed by the same operations in the same order as in the serial loops
// (the curvature gathers the corner angles of each vertex in increasing corner order, the order
// of the serial scatter), so the results are bit-identical whatever the number of threads, and
// identical to a build without TBB. The first invalid face is the smallest invalid face index in
// both cases. The Hessian assembly stays serial: a deterministic gather needs per-slot term
// tables, and building them (once per pattern, 5 ms on 136k faces) cost more than the parallel
// assembly saved in a Newton solve of a few steps (0.4 ms per assembly with 2 threads).

#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/internal/Circle_packing.h>
#include <CGAL/Ricci_flow/internal/constants.h>
#include <CGAL/Ricci_flow/internal/euclidean_triangle.h>
#include <CGAL/Ricci_flow/internal/exact_predicates.h>
#include <CGAL/Ricci_flow/internal/Sparse_cholesky.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Ricci_flow {
namespace internal {


/// the number of faces from which the metric computations run in parallel (with TBB)
constexpr std::size_t parallel_face_threshold = 20000;

/// calls `f(begin, end)` on blocks covering [0, n): in parallel with TBB when `parallel`, else
/// once on the whole range
template <class F>
void for_each_block(std::size_t n, bool parallel, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 2048),
                      [&f](const tbb::blocked_range<std::size_t>& r) { f(r.begin(), r.end()); });
    return;
  }
#else
  (void)parallel;
#endif
  if(n > 0) f(std::size_t(0), n);
}

/// true when the metric computations of a triangulation with `faces` faces run in parallel
inline bool runs_in_parallel(std::size_t faces)
{
#ifdef CGAL_LINKED_WITH_TBB
  return faces >= parallel_face_threshold;
#else
  (void)faces;
  return false;
#endif
}

class Vertex_scaling_metric
{
public:
  typedef Intrinsic_triangulation::Index Index;
  typedef Sparse_cholesky::Matrix Matrix;

  explicit Vertex_scaling_metric(const Intrinsic_triangulation& itr)
    : itr_(itr), length_(itr.number_of_edges()), angle_(itr.number_of_halfedges()),
      cot_(itr.number_of_halfedges()), curvature_(itr.number_of_vertices()),
      parallel_(runs_in_parallel(itr.number_of_faces()))
  {
    update_connectivity();
  }

  /// rebuilds the tables that depend on the connectivity of the triangulation (the corners of
  /// each vertex, for the parallel curvature); to be called after it changed (edge flips), before
  /// the next evaluation. `build_pattern()` calls it.
  void update_connectivity()
  {
    vertex_corner_begin_.clear(); vertex_corner_.clear();
    if(!parallel_) return;
    // counting sort of the corners by vertex; within a vertex, in increasing corner order
    const std::size_t nv = itr_.number_of_vertices(), nh = itr_.number_of_halfedges();
    vertex_corner_begin_.assign(nv + 1, 0);
    for(Index c = 0; c < Index(nh); ++c) ++vertex_corner_begin_[itr_.origin(c) + 1];
    for(std::size_t v = 0; v < nv; ++v) vertex_corner_begin_[v + 1] += vertex_corner_begin_[v];
    vertex_corner_.resize(nh);
    std::vector<Index> fill(vertex_corner_begin_.begin(), vertex_corner_begin_.end() - 1);
    for(Index c = 0; c < Index(nh); ++c) vertex_corner_[fill[itr_.origin(c)]++] = c;
  }

  /// lengths, exact validity of every face, angles and curvature at u; false if a face is invalid
  /// (the arrays are then partially updated)
  bool evaluate(const std::vector<double>& u)
  {
    compute_lengths(u);
    return evaluate_angles();
  }

  /// uses the circle packing `cp` (not owned; per vertex and edge of the triangulation) for the
  /// lengths and the Hessian weights, or vertex scaling (`nullptr`, the default)
  void set_packing(const Circle_packing* cp)
  {
    packing_ = cp;
    thurston_type_ = cp && is_thurston_type(cp->scheme);
    if(cp) {
      power_.assign(itr_.number_of_vertices(), 0.0);
      radius_.assign(itr_.number_of_vertices(), 0.0);
      weight_.assign(itr_.number_of_halfedges(), 0.0);
    } else { power_.clear(); radius_.clear(); weight_.clear(); }
  }
  const Circle_packing* packing() const { return packing_; } ///< the circle packing, or `nullptr` (vertex scaling)
  /// circle packing: the radii r0 exp(u) of the last `compute_lengths()`, per vertex
  const std::vector<double>& radii() const { return radius_; }

  /// the lengths at u only (l_ij = exp((u_i + u_j)/2) times the triangulation's length of ij, or
  /// the circle packing's lengths); a non-positive squared length gives a NaN length
  void compute_lengths(const std::vector<double>& u)
  {
    if(packing_) { compute_packing_lengths(u); return; }
    for_each_block(itr_.number_of_edges(), parallel_, [this, &u](std::size_t b, std::size_t e) {
      for(Index i = Index(b); i < Index(e); ++i) {
        const Index h = itr_.edge_halfedge(i);
        length_[i] = std::exp(0.5 * (u[itr_.origin(h)] + u[itr_.target(h)])) * itr_.length(i);
      }
    });
  }

  /// angles and curvature of the current lengths (set by evaluate() or set_lengths()); false if a
  /// face is invalid: `first_invalid_face()` is then the smallest invalid face index, the angles
  /// are partially updated and the curvature is not
  bool evaluate_angles()
  {
    const std::size_t nf = itr_.number_of_faces();
    // the smallest invalid face found so far: a block stops at its first invalid face and is
    // skipped when it starts after one, so every face below the final minimum is examined
    std::atomic<Index> bad(Intrinsic_triangulation::null());
    for_each_block(nf, parallel_, [this, &bad](std::size_t b, std::size_t e) {
      if(bad.load(std::memory_order_relaxed) < Index(b)) return;
      for(Index f = Index(b); f < Index(e); ++f) {
        double l[3];
        // l[k] = length opposite corner 3f+k = edge of halfedge next(3f+k)
        for(int k = 0; k < 3; ++k) l[k] = length_[itr_.edge(Intrinsic_triangulation::next(3 * f + Index(k)))];
        Euclidean_triangle_angles t;
        bool valid;
        if(thurston_type_) {
          // the triangle inequality holds exactly (eta in [0, 1]): angles from the radii
          double r[3], eta[3];
          for(int k = 0; k < 3; ++k) {
            r[k] = radius_[itr_.origin(3 * f + Index(k))];
            eta[k] = packing_->eta[itr_.edge(Intrinsic_triangulation::next(3 * f + Index(k)))];
          }
          valid = packing_triangle_angles(r, eta, l, t);
        } else
          valid = is_valid_euclidean_triangle(l[0], l[1], l[2]) && euclidean_triangle_angles(l, t);
        if(!valid) {
          Index cur = bad.load(std::memory_order_relaxed);
          while(f < cur && !bad.compare_exchange_weak(cur, f, std::memory_order_relaxed)) {}
          return;
        }
        for(int k = 0; k < 3; ++k) { angle_[3 * f + k] = t.angle[k]; cot_[3 * f + k] = t.cot[k]; }
        if(packing_) packing_weights(f, l, t);
      }
    });
    first_invalid_face_ = bad.load();
    if(first_invalid_face_ != Intrinsic_triangulation::null()) return false;
    const std::size_t nv = itr_.number_of_vertices();
    if(!parallel_) {
      for(Index v = 0; v < Index(nv); ++v) curvature_[v] = itr_.is_boundary_vertex(v) ? pi : 2 * pi;
      for(Index c = 0; c < Index(3 * nf); ++c) curvature_[itr_.origin(c)] -= angle_[c];
      return true;
    }
    // the same subtractions per vertex, in the same (increasing corner) order, gathered
    for_each_block(nv, true, [this](std::size_t b, std::size_t e) {
      for(Index v = Index(b); v < Index(e); ++v) {
        double k = itr_.is_boundary_vertex(v) ? pi : 2 * pi;
        for(Index i = vertex_corner_begin_[v]; i < vertex_corner_begin_[v + 1]; ++i) k -= angle_[vertex_corner_[i]];
        curvature_[v] = k;
      }
    });
    return true;
  }

  /// replaces the current lengths (for metrics not given by u)
  void set_lengths(const std::vector<double>& l) { length_ = l; }

  /// cotangent weight of halfedge h: 1/2 cot of the angle opposite h
  double half_cot(Index h) const { return 0.5 * cot_[Intrinsic_triangulation::prev(h)]; }
  /// the Hessian weight of halfedge h (in its face, d theta_i/d u_j = d_ij / l_ij for h = ij):
  /// `half_cot(h)` for vertex scaling, the power-centre weight with a circle packing
  double weight(Index h) const { return packing_ ? weight_[h] : half_cot(h); }

  const std::vector<double>& lengths() const { return length_; }       ///< per edge
  std::vector<double>& mutable_lengths() { return length_; }           ///< per edge, for flips in place
  const std::vector<double>& angles() const { return angle_; }         ///< per corner
  const std::vector<double>& curvature() const { return curvature_; }  ///< per vertex
  Index first_invalid_face() const { return first_invalid_face_; }      ///< after a failed evaluation

  // ---- Hessian on a subset of "free" vertices, in a fixed pattern ----

  /// builds the lower-triangular pattern over the free vertices (`free_index[v]` = row, or -1)
  void build_pattern(const std::vector<int>& free_index, int n_free, Matrix& H)
  {
    // the lower triangle in compressed columns, built directly (a counting sort of the entries by
    // column, then each short column sorted and made unique) into buffers and a matrix that keep
    // their storage from one call to the next: flows with flips rebuild it after every change
    free_index_ = free_index;
    const std::size_t nh = itr_.number_of_halfedges(), n = std::size_t(n_free);
    std::vector<int>& start = pattern_start_;
    std::vector<int>& rows = pattern_rows_;
    start.assign(n + 1, 0);
    for(std::size_t i = 0; i < n; ++i) ++start[i + 1];
    for(Index h = 0; h < Index(nh); ++h) {
      const int i = free_index[itr_.origin(h)], j = free_index[itr_.target(h)];
      if(i >= 0 && j >= 0 && i != j) ++start[std::size_t((std::min)(i, j)) + 1];
    }
    for(std::size_t c = 0; c < n; ++c) start[c + 1] += start[c];
    rows.resize(std::size_t(start[n]));
    pattern_fill_.assign(start.begin(), start.end() - 1);
    std::vector<int>& fill = pattern_fill_;
    for(std::size_t i = 0; i < n; ++i) rows[std::size_t(fill[i]++)] = int(i);
    for(Index h = 0; h < Index(nh); ++h) {
      const int i = free_index[itr_.origin(h)], j = free_index[itr_.target(h)];
      if(i >= 0 && j >= 0 && i != j) rows[std::size_t(fill[std::size_t((std::min)(i, j))]++)] = (std::max)(i, j);
    }
    // sort and compact each column (a few entries each: insertion sort)
    int nnz = 0;
    for(std::size_t c = 0; c < n; ++c) {
      const int b = start[c], e = start[c + 1];
      for(int k = b + 1; k < e; ++k) {
        const int x = rows[std::size_t(k)];
        int m = k - 1;
        while(m >= b && rows[std::size_t(m)] > x) { rows[std::size_t(m + 1)] = rows[std::size_t(m)]; --m; }
        rows[std::size_t(m + 1)] = x;
      }
      start[c] = nnz;
      for(int k = b; k < e; ++k)
        if(k == b || rows[std::size_t(k)] != rows[std::size_t(k - 1)]) rows[std::size_t(nnz++)] = rows[std::size_t(k)];
    }
    start[n] = nnz;
    H.resize(n_free, n_free);
    H.resizeNonZeros(nnz);
    std::copy(start.begin(), start.end(), H.outerIndexPtr());
    std::copy(rows.begin(), rows.begin() + nnz, H.innerIndexPtr());
    std::fill(H.valuePtr(), H.valuePtr() + nnz, 0.0);
    diag_slot_.assign(n, -1);
    off_slot_.assign(nh, -1);
    auto slot = [&H](int row, int col) -> int {
      const int* inner = H.innerIndexPtr();
      const int b = H.outerIndexPtr()[col], e = H.outerIndexPtr()[col + 1];
      const int* p = std::lower_bound(inner + b, inner + e, row);
      return int(p - inner);
    };
    for(int i = 0; i < n_free; ++i) diag_slot_[std::size_t(i)] = slot(i, i);
    for(Index h = 0; h < Index(nh); ++h) {
      const int i = free_index[itr_.origin(h)], j = free_index[itr_.target(h)];
      if(i >= 0 && j >= 0 && i != j) off_slot_[h] = slot((std::max)(i, j), (std::min)(i, j));
    }
    update_connectivity();
  }

  /// H <- identity_shift * I + scale * (Hessian of the current metric), values only
  void assemble(Matrix& H, double identity_shift = 0.0, double scale = 1.0) const
  {
    if(packing_) assemble_weights(H, identity_shift, scale, [this](Index h) { return weight_[h]; });
    else assemble_weights(H, identity_shift, scale, [this](Index h) { return half_cot(h); });
  }

  /// H += w (1_a + 1_b)(1_a + 1_b)^T for the edge of halfedge h = ab (free vertices only), in
  /// the assembled pattern; used by the boundary term of the discrete Riemann map
  void add_edge_term(Matrix& H, Index h, double w) const
  {
    double* val = H.valuePtr();
    const int i = free_index_[itr_.origin(h)], j = free_index_[itr_.target(h)];
    if(i >= 0) val[diag_slot_[std::size_t(i)]] += w;
    if(j >= 0) val[diag_slot_[std::size_t(j)]] += w;
    if(off_slot_[h] >= 0) val[off_slot_[h]] += w;
    else if(i >= 0 && i == j) val[diag_slot_[std::size_t(i)]] += 2 * w; // self-loop
  }

private:
  template <class Weight>
  void assemble_weights(Matrix& H, double identity_shift, double scale, const Weight& weight) const
  {
    double* val = H.valuePtr();
    std::fill(val, val + H.nonZeros(), 0.0);
    for(int s : diag_slot_) val[s] = identity_shift;
    const std::size_t nh = itr_.number_of_halfedges();
    for(Index h = 0; h < Index(nh); ++h) {
      const double w = scale * weight(h);
      const int i = free_index_[itr_.origin(h)], j = free_index_[itr_.target(h)];
      if(i >= 0) val[diag_slot_[std::size_t(i)]] += w;
      if(j >= 0) val[diag_slot_[std::size_t(j)]] += w;
      if(off_slot_[h] >= 0) val[off_slot_[h]] -= w;
      else if(i >= 0 && i == j) val[diag_slot_[std::size_t(i)]] -= 2 * w; // self-loop
    }
  }

  /// circle packing: the powers a_v = eps r_v^2 and the lengths at u
  void compute_packing_lengths(const std::vector<double>& u)
  {
    const Circle_packing& cp = *packing_;
    const std::size_t nv = itr_.number_of_vertices();
    for(std::size_t v = 0; v < nv; ++v) {
      const double r = cp.radius[v] * std::exp(u[v]);
      radius_[v] = r;
      power_[v] = cp.epsilon * r * r;
    }
    for_each_block(itr_.number_of_edges(), parallel_, [this, &cp](std::size_t b, std::size_t e) {
      for(Index i = Index(b); i < Index(e); ++i) {
        const Index h = itr_.edge_halfedge(i);
        const Index a = itr_.origin(h), c = itr_.target(h);
        const double ra = radius_[a], rc = radius_[c];
        const double l2 = cp.squared_length(ra, rc, i);
        length_[i] = l2 > 0 ? std::sqrt(l2) : std::numeric_limits<double>::quiet_NaN();
      }
    });
  }

  /// circle packing: the power-centre weights of the halfedges of face f (see the top of the file)
  void packing_weights(Index f, const double l[3], const Euclidean_triangle_angles& t)
  {
    for(int m = 0; m < 3; ++m) {
      // halfedge 3f+m = ij: i is corner m, k corner m+2 (j corner m+1); l_ij is opposite k
      const int ci = m, ck = (m + 2) % 3;
      const Index h = 3 * f + Index(m);
      const double ai = power_[itr_.origin(h)], aj = power_[itr_.target(h)], ak = power_[itr_.apex(h)];
      const double x = l[ck] * l[ck];
      weight_[h] = 0.5 * t.cot[ck] + (ai - ak) / t.four_area - (ai - aj) * t.cot[ci] / (2 * x);
    }
  }

  const Intrinsic_triangulation& itr_;
  std::vector<double> length_, angle_, cot_, curvature_;
  Index first_invalid_face_ = Intrinsic_triangulation::null();
  std::vector<int> free_index_, diag_slot_, off_slot_;
  std::vector<int> pattern_start_, pattern_rows_, pattern_fill_; // build_pattern()'s buffers (kept)
  bool parallel_;
  std::vector<Index> vertex_corner_begin_, vertex_corner_; // corners per vertex, increasing (parallel only)
  const Circle_packing* packing_ = nullptr;  // circle-packing scheme, or vertex scaling
  bool thurston_type_ = false;               // packing with eta in [0, 1]: angles from the radii
  std::vector<double> power_, radius_, weight_; // packing: eps r^2 and r per vertex, Hessian weight per halfedge
};

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_VERTEX_SCALING_METRIC_H
