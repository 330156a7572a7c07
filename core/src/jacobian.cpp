#include "stewart/jacobian.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <cmath>

namespace stewart {

void jacobian(const LegState& legs, Matrix6& J) {
    for (int i = 0; i < kLegCount; ++i) {
        const Vector3 n = legs.unit_vectors.col(i);
        J.block<1, 3>(i, 0) = n.transpose();
        J.block<1, 3>(i, 3) = legs.rotated_platform_joints.col(i).cross(n).transpose();
    }
}

void weightedJacobian(const Matrix6& J, double weighting_length, Matrix6& Jw) {
    Jw.leftCols<3>() = J.leftCols<3>();
    Jw.rightCols<3>() = J.rightCols<3>() / weighting_length;
}

std::optional<double> PoseEvaluation::conditionNumberFrobenius() const {
    if (singular || inverse_condition_number_frobenius <= 0.0)
        return std::nullopt;
    return 1.0 / inverse_condition_number_frobenius;
}

std::optional<double> PoseEvaluation::conditionNumber2() const {
    if (singular || inverse_condition_number_2 <= 0.0)
        return std::nullopt;
    return 1.0 / inverse_condition_number_2;
}

Vector6 singularValues(const Matrix6& A) {
    Eigen::JacobiSVD<Matrix6> svd(A);
    return svd.singularValues();
}

void evaluatePose(const Design& design, const Pose& pose, PoseEvaluation& out, ConditionMetric metric) {
    inverseKinematics(design, pose, out.legs);
    out.violation_count = countViolations(design, out.legs);
    jacobian(out.legs, out.jacobian);
    weightedJacobian(out.jacobian, design.weighting_length, out.weighted_jacobian);

    const Eigen::PartialPivLU<Matrix6> lu(out.weighted_jacobian);
    out.det_weighted_jacobian = lu.determinant();
    out.inverse_condition_number_2 = 0.0;
    out.singular_values.setZero();

    // An exactly zero pivot (a zero-length leg, coincident legs) makes the inverse meaningless.
    const auto pivots = lu.matrixLU().diagonal().cwiseAbs();
    const double norm = out.weighted_jacobian.norm();
    double inverse_norm = 0.0;
    if (pivots.minCoeff() > 0.0 && std::isfinite(out.det_weighted_jacobian))
        inverse_norm = lu.inverse().norm();
    const double rcond =
        (inverse_norm > 0.0 && std::isfinite(inverse_norm)) ? 1.0 / (norm * inverse_norm) : 0.0;
    out.singular = !(rcond >= kSingularReciprocalCondition);
    out.inverse_condition_number_frobenius = out.singular ? 0.0 : rcond;

    if (metric == ConditionMetric::Frobenius)
        return;
    if (!out.singular && rcond > 1.0 / kEigenSingularValueConditionLimit) {
        const Matrix6 gram = out.weighted_jacobian.transpose() * out.weighted_jacobian;
        const Eigen::SelfAdjointEigenSolver<Matrix6> eig(gram, Eigen::EigenvaluesOnly);
        // Eigenvalues ascend; singular values are reported descending.
        out.singular_values = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().reverse();
    } else {
        out.singular_values = singularValues(out.weighted_jacobian);
    }
    if (!out.singular && out.singular_values[0] > 0.0)
        out.inverse_condition_number_2 = out.singular_values[5] / out.singular_values[0];
}

} // namespace stewart
