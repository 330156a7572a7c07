#include "stewart/statics/sizing.h"

#include "stewart/kinematics/jacobian.h"

#include <Eigen/LU>

#include <cmath>
#include <numbers>

namespace stewart {

namespace {
double omegaSquared(double bandwidth) {
    const double omega = 2.0 * std::numbers::pi * bandwidth;
    return omega * omega;
}
} // namespace

WrenchRequirement wrenchRequirement(const Payload& payload, const Requirements& req) {
    WrenchRequirement w;
    const double w2 = omegaSquared(req.bandwidth);
    w.net_force_peak = 0.5 * payload.mass * req.linear_travel_pp * w2;
    // The torque that swings the payload about axis k alone is I_c e_k α: its size is column k's norm (I_kk
    // for a diagonal inertia).
    w.net_torque_peak_axes = 0.5 * payload.inertia.colwise().norm().transpose() * req.angular_travel_pp * w2;
    w.net_torque_peak = w.net_torque_peak_axes.maxCoeff();
    w.torque_to_force_ratio = w.net_force_peak > 0.0 ? w.net_torque_peak / w.net_force_peak : 0.0;
    return w;
}

std::optional<ActuatorForcePeak> actuatorForcePeak(const Matrix6& J, const WrenchRequirement& req) {
    const Eigen::FullPivLU<Matrix6> lu(J.transpose());
    if (!lu.isInvertible())
        return std::nullopt;
    const Matrix6 W = lu.inverse(); // u = J⁻ᵀ [F; N]
    if (!W.allFinite())
        return std::nullopt;
    const Vector3 force_peak = Vector3::Constant(req.net_force_peak);
    const Vector3& torque_peak = req.net_torque_peak_axes;
    ActuatorForcePeak a;
    for (int i = 0; i < kLegCount; ++i) {
        const auto f = W.block<1, 3>(i, 0);
        const auto n = W.block<1, 3>(i, 3);
        const double fb = f.cwiseAbs().dot(force_peak.transpose());
        const double nb = n.cwiseAbs().dot(torque_peak.transpose());
        const double fl = f.norm() * req.net_force_peak;
        const double nl = n.norm() * req.net_torque_peak;
        a.force_box = std::max(a.force_box, fb);
        a.torque_box = std::max(a.torque_box, nb);
        a.combined_box = std::max(a.combined_box, fb + nb);
        a.force_ball = std::max(a.force_ball, fl);
        a.torque_ball = std::max(a.torque_ball, nl);
        a.combined_ball = std::max(a.combined_ball, fl + nl);
    }
    return a;
}

SizingReport sizeActuators(const Design& design, const Pose& pose) {
    SizingReport r;
    r.requirement = wrenchRequirement(design.payload, design.requirements);
    PoseEvaluation e;
    evaluatePose(design, pose, e, ConditionMetric::Frobenius);
    if (!e.singular)
        r.actuator_force_peak = actuatorForcePeak(e.jacobian, r.requirement);
    if (r.actuator_force_peak && r.actuator_force_peak->force_box > 0.0) {
        // Scaling the design by k leaves n_i unchanged and multiplies the rotational columns of J by k, so
        // the torque-driven actuator force scales as 1/k.
        const double radius = design.platform_joints.colwise().norm().mean();
        r.platform_radius_for_torque =
            radius * r.actuator_force_peak->torque_box / r.actuator_force_peak->force_box;
    }

    // Travel box: ±Δ/2 on each axis about the pose; its 64 corners.
    const double dx = design.requirements.linear_travel_pp / 2.0;
    const double dphi = design.requirements.angular_travel_pp / 2.0;
    Vector6 lo = Vector6::Constant(std::numeric_limits<double>::infinity());
    Vector6 hi = -lo;
    LegState legs;
    for (int corner = 0; corner < 64; ++corner) {
        Pose p = pose;
        for (int k = 0; k < 6; ++k)
            p[k] += ((corner >> k) & 1 ? 1.0 : -1.0) * (k < 3 ? dx : dphi);
        inverseKinematics(design, p, legs);
        lo = lo.cwiseMin(legs.lengths);
        hi = hi.cwiseMax(legs.lengths);
    }
    r.leg_stroke = (hi - lo).maxCoeff();

    // Peak velocity of a sinusoid of peak-to-peak amplitude Δ at frequency f is π f Δ.
    const double f = design.requirements.bandwidth;
    Vector6 v_peak;
    v_peak << Vector3::Constant(std::numbers::pi * f * design.requirements.linear_travel_pp),
        Vector3::Constant(std::numbers::pi * f * design.requirements.angular_travel_pp);
    r.leg_speed_peak = (e.jacobian.cwiseAbs() * v_peak).maxCoeff();
    return r;
}

} // namespace stewart
