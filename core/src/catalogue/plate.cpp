#include "stewart/catalogue/plate.h"

#include "stewart/kinematics/inverse.h"
#include "stewart/kinematics/jacobian.h"

#include <Eigen/LU>

#include <cmath>
#include <numbers>

namespace stewart::catalogue {

double bendingCoefficient(PlateEdge edge) {
    switch (edge) {
    case PlateEdge::Free:
        return 6.09;
    case PlateEdge::SimplySupported:
        return 5.90;
    case PlateEdge::Clamped:
        return 11.84;
    case PlateEdge::ClampedAtCentre:
        return 4.35;
    }
    return 6.09;
}

double plateBendingFrequency(double radius, double thickness, double youngs_modulus, double density,
                             double poissons_ratio, PlateEdge edge) {
    const double a = 2.0 * radius; // the table's a is the diameter
    const double omega = bendingCoefficient(edge) *
                         std::sqrt(youngs_modulus * thickness * thickness /
                                   (density * a * a * a * a * (1.0 - poissons_ratio * poissons_ratio)));
    return omega / (2.0 * std::numbers::pi);
}

Vector6 thermalLegLengthErrors(const Design& design, const Pose& pose, double platform_cte, double base_cte,
                               double temperature_change) {
    LegState legs;
    inverseKinematics(design, pose, legs);
    Vector6 out;
    for (int i = 0; i < kLegCount; ++i) {
        const Vector3 move = platform_cte * temperature_change * legs.rotated_platform_joints.col(i) -
                             base_cte * temperature_change * design.base_joints.col(i);
        out[i] = legs.unit_vectors.col(i).dot(move);
    }
    return out;
}

double thermalLegLengthError(const Design& design, const Pose& pose, double platform_cte, double base_cte,
                             double temperature_change) {
    return thermalLegLengthErrors(design, pose, platform_cte, base_cte, temperature_change)
        .cwiseAbs()
        .maxCoeff();
}

std::optional<ThermalPoseError> thermalPoseError(const Design& design, const Pose& pose, double platform_cte,
                                                 double base_cte, double leg_cte, double temperature_change) {
    LegState legs;
    inverseKinematics(design, pose, legs);
    Matrix6 J;
    jacobian(legs, J);
    const Eigen::FullPivLU<Matrix6> lu(J);
    if (!lu.isInvertible())
        return std::nullopt;
    ThermalPoseError e;
    e.leg_errors = thermalLegLengthErrors(design, pose, platform_cte, base_cte, temperature_change);
    e.delta = lu.solve(leg_cte * temperature_change * legs.lengths - e.leg_errors);
    if (!e.delta.allFinite())
        return std::nullopt;
    e.translation = e.delta.head<3>().norm();
    e.rotation = e.delta.tail<3>().norm();
    return e;
}

} // namespace stewart::catalogue
