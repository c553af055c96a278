// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_SPARSE_CHOLESKY_H
#define CGAL_RICCI_FLOW_INTERNAL_SPARSE_CHOLESKY_H

// A sparse symmetric factorization that analyses the pattern once and refactors numerically.
// Eigen's SimplicialLDLT by default; CHOLMOD's supernodal LLT when CGAL_RICCI_FLOW_USE_CHOLMOD
// is defined (the CMake target defines it when SuiteSparse is found).
// Only the lower triangle of the matrix is read.

#include <CGAL/Ricci_flow/internal/constants.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#ifdef CGAL_RICCI_FLOW_USE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

class Sparse_cholesky
{
public:
  typedef Eigen::SparseMatrix<double, Eigen::ColMajor, int> Matrix;
  typedef Eigen::VectorXd Vector;

  /// symbolic analysis of the pattern of `A` (lower triangle). With `indefinite` the matrices to
  /// factor may be symmetric indefinite (LDL^T without pivoting, Eigen's back end); otherwise they
  /// are positive definite (CHOLMOD's supernodal LL^T when available).
  bool analyze(const Matrix& A, bool indefinite = false)
  {
#ifdef CGAL_RICCI_FLOW_USE_CHOLMOD
    // supernodal Cholesky pays off on large matrices only (measured with Debian's reference BLAS:
    // slower than SimplicialLDLT at 68k unknowns, about 1.6 times faster at 500k)
    use_cholmod_ = !indefinite && A.rows() >= cholmod_threshold;
    if(use_cholmod_) {
      cholmod_.cholmod().print = 0; // a library never prints: failures are reported by info()
      cholmod_.analyzePattern(A);
      analyzed_ = (cholmod_.info() == Eigen::Success);
      return analyzed_;
    }
#endif
    indefinite_ = indefinite;
    ldlt_.analyzePattern(A);
    analyzed_ = (ldlt_.info() == Eigen::Success);
    return analyzed_;
  }
  /// numerical factorization with the analysed pattern; false if it fails (not positive
  /// definite; or, for an indefinite analysis, a pivot that is zero or tiny)
  bool factorize(const Matrix& A)
  {
    if(!analyzed_ && !analyze(A, indefinite_)) return false;
#ifdef CGAL_RICCI_FLOW_USE_CHOLMOD
    if(use_cholmod_) {
      cholmod_.factorize(A);
      return cholmod_.info() == Eigen::Success;
    }
#endif
    ldlt_.factorize(A);
    if(ldlt_.info() != Eigen::Success) return false;
    const Vector d = ldlt_.vectorD();
    double dmax = 0;
    for(Eigen::Index i = 0; i < d.size(); ++i) {
      if(!std::isfinite(d[i])) return false;
      dmax = (std::max)(dmax, std::abs(d[i]));
    }
    for(Eigen::Index i = 0; i < d.size(); ++i) {
      if(indefinite_ ? !(std::abs(d[i]) > Tolerances::ldlt_pivot * dmax) : !(d[i] > 0)) return false;
    }
    return true;
  }
  /// solves with the current factor; false if the result is not finite
  bool solve(const Vector& b, Vector& x)
  {
#ifdef CGAL_RICCI_FLOW_USE_CHOLMOD
    if(use_cholmod_) {
      x = cholmod_.solve(b);
      return cholmod_.info() == Eigen::Success && x.allFinite();
    }
#endif
    x = ldlt_.solve(b);
    if(ldlt_.info() != Eigen::Success) return false;
    return x.allFinite();
  }
  /// the name of the back end in use, for reports
  const char* name() const
  {
#ifdef CGAL_RICCI_FLOW_USE_CHOLMOD
    if(use_cholmod_) return "CHOLMOD supernodal LLT";
#endif
    return "Eigen SimplicialLDLT";
  }

  /// matrices with at least this many rows use CHOLMOD (when compiled in and definite)
  static constexpr Eigen::Index cholmod_threshold = 200000;

private:
#ifdef CGAL_RICCI_FLOW_USE_CHOLMOD
  Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower> cholmod_;
  bool use_cholmod_ = false;
#endif
  Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Eigen::AMDOrdering<int> > ldlt_;
  bool analyzed_ = false, indefinite_ = false;
};

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_SPARSE_CHOLESKY_H
