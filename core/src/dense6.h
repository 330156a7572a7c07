#pragma once
//! Allocation-free 6×6 linear algebra for the per-pose hot path (internal to the core).
//!
//! Eigen's fixed-size PartialPivLU::inverse() and SelfAdjointEigenSolver route a 6×6 problem through their
//! blocked general-size kernels; these loops with compile-time bounds do the same arithmetic in a fraction
//! of the instructions. Both are checked against Eigen's JacobiSVD in tests/core/test_jacobian.cpp.

#include "stewart/types.h"

namespace stewart::detail {

//! LU factorisation with partial pivoting, P A = L U (L unit lower, U upper, stored together).
class Lu6 {
public:
    //! Factor `A`; false when a pivot is exactly zero (A singular).
    bool factor(const Matrix6& A);
    //! det A (valid after a successful factor).
    [[nodiscard]] double determinant() const;
    //! ‖A⁻¹‖_F = ‖U⁻¹ L⁻¹‖_F (the permutation does not change the Frobenius norm).
    [[nodiscard]] double inverseFrobeniusNorm() const;

private:
    double m_[6][6]{};
    double sign_ = 1.0;
};

//! Eigenvalues of a symmetric 6×6 matrix, ascending: Householder reduction to tridiagonal form, then the
//! implicit QL algorithm with Wilkinson-type shifts. Returns false if QL did not converge (never seen in
//! practice; the caller then falls back to an SVD).
bool symmetricEigenvalues(const Matrix6& A, Vector6& eigenvalues);

} // namespace stewart::detail
