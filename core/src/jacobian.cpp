#include "stewart/jacobian.h"

#include "dense6.h"

#include <Eigen/Geometry>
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

    out.inverse_condition_number_2 = 0.0;
    out.singular_values.setZero();

    // A zero pivot (a zero-length leg, coincident legs) makes J' exactly singular.
    detail::Lu6 lu;
    const bool invertible = lu.factor(out.weighted_jacobian);
    out.det_weighted_jacobian = invertible ? lu.determinant() : 0.0;
    const double inverse_norm = invertible ? lu.inverseFrobeniusNorm() : 0.0;
    const double norm = out.weighted_jacobian.norm();
    const double rcond =
        (inverse_norm > 0.0 && std::isfinite(inverse_norm)) ? 1.0 / (norm * inverse_norm) : 0.0;
    out.singular = !(rcond >= kSingularReciprocalCondition);
    out.inverse_condition_number_frobenius = out.singular ? 0.0 : rcond;

    if (metric == ConditionMetric::Frobenius)
        return;
    Vector6 eigenvalues;
    if (!out.singular && rcond > 1.0 / kEigenSingularValueConditionLimit &&
        detail::symmetricEigenvalues(out.weighted_jacobian.transpose() * out.weighted_jacobian,
                                     eigenvalues)) {
        // Eigenvalues of J'ᵀJ' ascend; singular values are reported descending.
        out.singular_values = eigenvalues.cwiseMax(0.0).cwiseSqrt().reverse();
    } else {
        out.singular_values = singularValues(out.weighted_jacobian);
    }
    if (!out.singular && out.singular_values[0] > 0.0)
        out.inverse_condition_number_2 = out.singular_values[5] / out.singular_values[0];
}

} // namespace stewart
