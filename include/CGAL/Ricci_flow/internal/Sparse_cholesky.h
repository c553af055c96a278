// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_INTERNAL_SPARSE_CHOLESKY_H
#define CGAL_RICCI_FLOW_INTERNAL_SPARSE_CHOLESKY_H

// A sparse symmetric factorization that analyses the pattern once and refactors numerically.
// Eigen's SimplicialLDLT by default; CHOLMOD's supernodal LLT when CGAL_RICCI_FLOW_USE_CHOLMOD
// is defined (the CMake target defines it when SuiteSparse is found).
// Only the lower triangle of the matrix is read.

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#ifdef CGAL_RICCI_FLOW_USE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <cmath>

namespace CGAL {
namespace Ricci_flow {
namespace internal {

class Sparse_cholesky
{
public:
  typedef Eigen::SparseMatrix<double, Eigen::ColMajor, int> Matrix;
  typedef Eigen::VectorXd Vector;

  /// symbolic analysis of the pattern of `A` (lower triangle)
  bool analyze(const Matrix& A)
  {
    solver_.analyzePattern(A);
    analyzed_ = (solver_.info() == Eigen::Success);
    return analyzed_;
  }
  /// numerical factorization with the analysed pattern; false if not positive definite
  bool factorize(const Matrix& A)
  {
    if(!analyzed_ && !analyze(A)) return false;
    solver_.factorize(A);
    if(solver_.info() != Eigen::Success) return false;
#ifndef CGAL_RICCI_FLOW_USE_CHOLMOD
    const Vector d = solver_.vectorD();
    for(Eigen::Index i = 0; i < d.size(); ++i) if(!(d[i] > 0) || !std::isfinite(d[i])) return false;
#endif
    return true;
  }
  /// solves with the current factor; false if the result is not finite
  bool solve(const Vector& b, Vector& x)
  {
    x = solver_.solve(b);
    if(solver_.info() != Eigen::Success) return false;
    return x.allFinite();
  }
  /// the name of the back end, for reports
  static const char* name()
  {
#ifdef CGAL_RICCI_FLOW_USE_CHOLMOD
    return "CHOLMOD supernodal LLT";
#else
    return "Eigen SimplicialLDLT";
#endif
  }

private:
#ifdef CGAL_RICCI_FLOW_USE_CHOLMOD
  Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower> solver_;
#else
  Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Eigen::AMDOrdering<int> > solver_;
#endif
  bool analyzed_ = false;
};

} // namespace internal
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_INTERNAL_SPARSE_CHOLESKY_H
