// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_SPARSE_SYMMETRIC_SOLVER_H
#define CGAL_RICCI_FLOW_SPARSE_SYMMETRIC_SOLVER_H

/// \file Sparse_symmetric_solver.h
/// The interface of the sparse solver the flows factor their matrices with, and its default model.

#include <CGAL/Ricci_flow/internal/Sparse_cholesky.h>

#include <Eigen/Sparse>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef

The sparse symmetric solver of the flows, built for reuse: the pattern of the matrices (the
1-ring graph of the free vertices) is analysed once, then every factorization is numerical only,
and one factor at a time is kept. The flows call, in this order, `analyze()` once, then
`factorize()` and `solve()` as often as they need; after a change of the pattern (intrinsic edge
flips) they call `pattern_changed()`, and the next `factorize()` analyses again.

The flows are compiled once, independently of the solver: a solver is a class derived from this
one, passed to a flow by pointer (`Flow_settings::solver`, named parameter `sparse_solver`) and
never owned by it. Only the lower triangle of the matrices is meaningful. Without a user solver
the flows use `Sparse_cholesky_solver` (Eigen's SimplicialLDLT with AMD ordering, or CHOLMOD's
supernodal Cholesky when `CGAL_RICCI_FLOW_USE_CHOLMOD` is defined, for positive definite
matrices).

CGAL's `Eigen_solver_traits` does not fit: it repeats the symbolic analysis at every `factor()`.
*/
class Sparse_symmetric_solver
{
public:
  /// the matrix type (column major, `int` indices; only the lower triangle is read)
  typedef Eigen::SparseMatrix<double, Eigen::ColMajor, int> Matrix;
  /// the vector type
  typedef Eigen::VectorXd Vector;

  virtual ~Sparse_symmetric_solver() {}
  /// symbolic analysis of the pattern of `A`; with `indefinite` the matrices to factor may be
  /// symmetric indefinite (an LDL^T without pivoting is enough: the flows check the result)
  virtual bool analyze(const Matrix& A, bool indefinite) = 0;
  /// numerical factorization of `A` (same pattern as analysed); `false` if it fails (not positive
  /// definite, or for an indefinite analysis a zero pivot)
  virtual bool factorize(const Matrix& A) = 0;
  /// solves with the current factor; `false` if the result is not finite
  virtual bool solve(const Vector& b, Vector& x) = 0;
  /// the pattern has changed: the next `factorize()` must analyse it first
  virtual void pattern_changed() = 0;
  /// a name for reports
  virtual const char* name() const = 0;
};

/*!
\ingroup PkgRicciFlowRef
\cgalModels `Sparse_symmetric_solver`

The default solver: Eigen's SimplicialLDLT (AMD ordering), or CHOLMOD's supernodal LL^T for
positive definite matrices of at least 200000 rows when `CGAL_RICCI_FLOW_USE_CHOLMOD` is defined
(the CMake target defines it when SuiteSparse is found; below that size the simplicial
factorization was measured faster).
*/
class Sparse_cholesky_solver : public Sparse_symmetric_solver
{
public:
  bool analyze(const Matrix& A, bool indefinite) override { indefinite_ = indefinite; return impl_.analyze(A, indefinite); }
  bool factorize(const Matrix& A) override
  {
    if(stale_) { if(!impl_.analyze(A, indefinite_)) return false; stale_ = false; }
    return impl_.factorize(A);
  }
  bool solve(const Vector& b, Vector& x) override { return impl_.solve(b, x); }
  void pattern_changed() override { stale_ = true; }
  const char* name() const override { return impl_.name(); }

private:
  internal::Sparse_cholesky impl_;
  bool indefinite_ = false, stale_ = false;
};

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_SPARSE_SYMMETRIC_SOLVER_H
