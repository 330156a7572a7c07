#include "stewart/catalogue/plate.h"

#include "stewart/kinematics/inverse.h"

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

double thermalLegLengthError(const Design& design, const Pose& pose, double platform_cte, double base_cte,
                             double temperature_change) {
    LegState legs;
    inverseKinematics(design, pose, legs);
    double worst = 0.0;
    for (int i = 0; i < kLegCount; ++i) {
        const Vector3 move = platform_cte * temperature_change * legs.rotated_platform_joints.col(i) -
                             base_cte * temperature_change * design.base_joints.col(i);
        worst = std::max(worst, std::abs(legs.unit_vectors.col(i).dot(move)));
    }
    return worst;
}

} // namespace stewart::catalogue
