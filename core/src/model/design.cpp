#include "stewart/model/design.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace stewart {

double plateRadius(const Plate& plate, const Joints& joints) {
    double r = 0.0;
    for (int i = 0; i < joints.cols(); ++i)
        r = std::max(r, std::hypot(joints(0, i), joints(1, i)));
    return r + plate.rim;
}

double platformJointAngle(int i, double platform_half_angle) {
    const double sign = (i % 2 == 0) ? 1.0 : -1.0; // (−1)^i
    return std::floor(i / 2.0) * 2.0 * std::numbers::pi / 3.0 - sign * platform_half_angle;
}

double baseJointAngle(int i, double base_half_angle) {
    const double sign = (i % 2 == 0) ? 1.0 : -1.0;
    return std::ceil(i / 2.0) * 2.0 * std::numbers::pi / 3.0 + sign * base_half_angle -
           std::numbers::pi / 3.0;
}

std::pair<Joints, Joints> symmetricJoints(const SymmetricGeometry& g) {
    Joints base, platform;
    for (int i = 1; i <= kLegCount; ++i) {
        const double ga = platformJointAngle(i, g.platform_half_angle);
        const double gb = baseJointAngle(i, g.base_half_angle);
        platform.col(i - 1) << g.platform_radius * std::cos(ga), g.platform_radius * std::sin(ga), 0.0;
        base.col(i - 1) << g.base_radius * std::cos(gb), g.base_radius * std::sin(gb), 0.0;
    }
    return {base, platform};
}

void Design::updateJoints() {
    if (kind != GeometryKind::Symmetric)
        return;
    auto [base, platform] = symmetricJoints(symmetric);
    base_joints = base;
    platform_joints = platform;
}

Design tabletopDesign() {
    Design d;
    d.name = "Tabletop platform for a small optic suspension";
    d.kind = GeometryKind::Symmetric;
    d.symmetric.platform_radius = 0.15;
    d.symmetric.base_radius = 0.30;
    d.symmetric.platform_half_angle = kTabletopPlatformHalfAngle;
    d.symmetric.base_half_angle = kTabletopBaseHalfAngle;
    d.home_height = std::sqrt(3.0) * 0.15;
    d.weighting_length = 0.15;
    // Legs are 362.2 mm long and stand 44.2° off both plates' normals at home; Limits' defaults allow
    // 320..400 mm and 0.9 rad (51.6°).
    d.updateJoints();
    return d;
}

} // namespace stewart
