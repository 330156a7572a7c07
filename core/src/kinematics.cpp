#include "stewart/kinematics.h"

#include "stewart/workspace/interference.h"

#include <algorithm>
#include <cmath>

namespace stewart {

std::string_view limitName(LimitKind kind) {
    switch (kind) {
    case LimitKind::LegLengthMin:
        return "leg_length_min";
    case LimitKind::LegLengthMax:
        return "leg_length_max";
    case LimitKind::BaseJointAngle:
    case LimitKind::PlatformJointAngle:
        return "joint_angle_max";
    case LimitKind::LegInterference:
        return "leg_diameter";
    }
    return "";
}

std::string_view limitSide(LimitKind kind) {
    switch (kind) {
    case LimitKind::BaseJointAngle:
        return "base";
    case LimitKind::PlatformJointAngle:
        return "platform";
    default:
        return "";
    }
}

namespace {
//! Angle between unit vectors from their dot product, clamped against rounding [rad].
double angleBetweenUnit(double dot) {
    return std::acos(std::clamp(dot, -1.0, 1.0));
}
} // namespace

void legVectors(const Design& design, const Matrix3& R, const Vector3& t, LegState& legs) {
    legs.rotated_platform_joints.noalias() = R * design.platform_joints;
    legs.platform_joints_in_base = legs.rotated_platform_joints.colwise() + t;
    legs.vectors = legs.platform_joints_in_base - design.base_joints;
    for (int i = 0; i < kLegCount; ++i) {
        const double l = legs.vectors.col(i).norm();
        legs.lengths[i] = l;
        if (l > 0.0)
            legs.unit_vectors.col(i) = legs.vectors.col(i) / l;
        else
            legs.unit_vectors.col(i).setZero();
    }
}

void inverseKinematics(const Design& design, const Pose& pose, LegState& legs) {
    const Matrix3 R = pose.rotation();
    legVectors(design, R, pose.translation(), legs);
    const Vector3 platform_normal = R.col(2);
    for (int i = 0; i < kLegCount; ++i) {
        legs.base_joint_angles[i] = angleBetweenUnit(legs.unit_vectors(2, i));
        legs.platform_joint_angles[i] = angleBetweenUnit(platform_normal.dot(legs.unit_vectors.col(i)));
    }
}

Vector6 legLengths(const Design& design, const Pose& pose) {
    LegState legs;
    inverseKinematics(design, pose, legs);
    return legs.lengths;
}

namespace {
template <class Visit> void forEachViolation(const Design& design, const LegState& legs, Visit&& visit) {
    const Limits& lim = design.limits;
    for (int i = 0; i < kLegCount; ++i) {
        const double l = legs.lengths[i];
        if (l < lim.leg_length_min)
            visit(Violation{i + 1, LimitKind::LegLengthMin, l, lim.leg_length_min});
        if (l > lim.leg_length_max)
            visit(Violation{i + 1, LimitKind::LegLengthMax, l, lim.leg_length_max});
        if (legs.base_joint_angles[i] > lim.joint_angle_max)
            visit(
                Violation{i + 1, LimitKind::BaseJointAngle, legs.base_joint_angles[i], lim.joint_angle_max});
        if (legs.platform_joint_angles[i] > lim.joint_angle_max)
            visit(Violation{i + 1, LimitKind::PlatformJointAngle, legs.platform_joint_angles[i],
                            lim.joint_angle_max});
    }
    if (lim.leg_diameter > 0.0)
        for (int i = 0; i < kLegCount; ++i)
            for (int j = i + 1; j < kLegCount; ++j) {
                const double d = workspace::segmentDistance(
                    design.base_joints.col(i), legs.platform_joints_in_base.col(i), design.base_joints.col(j),
                    legs.platform_joints_in_base.col(j));
                if (d < lim.leg_diameter)
                    visit(Violation{i + 1, LimitKind::LegInterference, d, lim.leg_diameter, j + 1});
            }
}
} // namespace

void collectViolations(const Design& design, const LegState& legs, std::vector<Violation>& out) {
    forEachViolation(design, legs, [&](const Violation& v) { out.push_back(v); });
}

int countViolations(const Design& design, const LegState& legs) {
    int n = 0;
    forEachViolation(design, legs, [&](const Violation&) { ++n; });
    return n;
}

Vector6 strokeFraction(const Design& design, const LegState& legs) {
    const double stroke = design.limits.leg_length_max - design.limits.leg_length_min;
    return (legs.lengths.array() - design.limits.leg_length_min) / stroke;
}

} // namespace stewart
