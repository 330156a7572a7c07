#include "stewart/statics/sizing.h"

#include "stewart/kinematics/interference.h"
#include "stewart/kinematics/jacobian.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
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

    r.leg_stroke = travelBoxMargins(design, pose).leg_stroke;

    // Peak velocity of a sinusoid of peak-to-peak amplitude Δ at frequency f is π f Δ.
    const double f = design.requirements.bandwidth;
    Vector6 v_peak;
    v_peak << Vector3::Constant(std::numbers::pi * f * design.requirements.linear_travel_pp),
        Vector3::Constant(std::numbers::pi * f * design.requirements.angular_travel_pp);
    r.leg_speed_peak = (e.jacobian.cwiseAbs() * v_peak).maxCoeff();
    return r;
}

Pose travelBoxCorner(const Design& design, const Pose& pose, int corner) {
    Pose p = pose;
    for (int k = 0; k < 6; ++k)
        p[k] += ((corner >> k) & 1 ? 0.5 : -0.5) *
                (k < 3 ? design.requirements.linear_travel_pp : design.requirements.angular_travel_pp);
    return p;
}

void forEachTravelBoxCorner(const Design& design, const Pose& pose,
                            const std::function<void(const Pose&, const LegState&)>& visit) {
    LegState legs;
    for (int corner = 0; corner < kTravelBoxCorners; ++corner) {
        const Pose p = travelBoxCorner(design, pose, corner);
        inverseKinematics(design, p, legs);
        visit(p, legs);
    }
}

TravelBoxMargins travelBoxMargins(const Design& design, const Pose& pose) {
    const double inf = std::numeric_limits<double>::infinity();
    const Limits& limits = design.limits;
    TravelBoxMargins m;
    m.length_min = Vector6::Constant(inf);
    m.length_max = -m.length_min;
    m.leg_length_margin = inf;
    m.joint_angle_margin = inf;
    double clearance = inf;
    forEachTravelBoxCorner(design, pose, [&](const Pose&, const LegState& legs) {
        m.length_min = m.length_min.cwiseMin(legs.lengths);
        m.length_max = m.length_max.cwiseMax(legs.lengths);
        m.joint_angle_max = std::max(
            {m.joint_angle_max, legs.base_joint_angles.maxCoeff(), legs.platform_joint_angles.maxCoeff()});
        for (int i = 0; i < kLegCount; ++i) {
            m.leg_length_margin = std::min({m.leg_length_margin, limits.leg_length_max - legs.lengths[i],
                                            legs.lengths[i] - limits.leg_length_min});
            m.joint_angle_margin = std::min(
                m.joint_angle_margin,
                limits.joint_angle_max - std::max(legs.base_joint_angles[i], legs.platform_joint_angles[i]));
        }
        if (limits.leg_diameter > 0.0)
            clearance = std::min(clearance, legClearance(design, legs).distance - limits.leg_diameter);
    });
    m.leg_stroke = (m.length_max - m.length_min).maxCoeff();
    if (limits.leg_diameter > 0.0)
        m.clearance_margin = clearance;
    return m;
}

const std::array<SizingFigureSpec, std::size(kSizingFigureNames)> kSizingFigures{{
    {.figure = SizingFigure::NetForcePeak,
     .name = "net_force_peak",
     .group = "Requirements",
     .label = "Peak net force F",
     .phrase = "net force (peak) ½ m Δx_pp (2πf)²",
     .dimension = Dimension::Force,
     .description = "½ m Δx_pp (2πf)²: the force that moves the payload mass m sinusoidally through the "
                    "peak-to-peak linear travel Δx_pp at the bandwidth f."},
    {.figure = SizingFigure::NetTorquePeak,
     .name = "net_torque_peak",
     .group = "Requirements",
     .label = "Peak net torque N",
     .phrase = "net torque (peak) ½ I Δφ_pp (2πf)²",
     .dimension = Dimension::Torque,
     .description = "½ I Δφ_pp (2πf)², with the largest principal moment of inertia I: the torque that turns "
                    "the payload through the peak-to-peak angular travel Δφ_pp at the bandwidth f."},
    {.figure = SizingFigure::TorqueToForceRatio,
     .name = "torque_to_force_ratio",
     .group = "Requirements",
     .label = "Ratio N / F (suggested w)",
     .phrase = "torque / force (suggested w)",
     .dimension = Dimension::Length,
     .description =
         "Peak net torque over peak net force: the study's first guess for the weighting length w."},
    {.figure = SizingFigure::ForceBox,
     .name = "force_box",
     .group = "Peak actuator force",
     .label = "Force requirement, box",
     .phrase = "force requirement",
     .dimension = Dimension::Force,
     .description =
         "max_i Σ_j |(J⁻ᵀ)_ij| F over the force columns: every force component at its peak at once "
         "(the study's model)."},
    {.figure = SizingFigure::ForceBall,
     .name = "force_ball",
     .group = "Peak actuator force",
     .label = "Force requirement, ball",
     .phrase = "force requirement",
     .dimension = Dimension::Force,
     .description = "max_i ‖row i of the force block of J⁻ᵀ‖ F: a force of magnitude F in any direction."},
    {.figure = SizingFigure::TorqueBox,
     .name = "torque_box",
     .group = "Peak actuator force",
     .label = "Torque requirement, box",
     .phrase = "torque requirement",
     .dimension = Dimension::Force,
     .description = "max_i Σ_j |(J⁻ᵀ)_ij| N over the torque columns: every torque component at its peak at "
                    "once."},
    {.figure = SizingFigure::TorqueBall,
     .name = "torque_ball",
     .group = "Peak actuator force",
     .label = "Torque requirement, ball",
     .phrase = "torque requirement",
     .dimension = Dimension::Force,
     .description = "max_i ‖row i of the torque block of J⁻ᵀ‖ N: a torque of magnitude N about any axis."},
    {.figure = SizingFigure::CombinedBox,
     .name = "combined_box",
     .group = "Peak actuator force",
     .label = "Both at once, box",
     .phrase = "both at once",
     .dimension = Dimension::Force,
     .description = "Force and torque requirements at their peaks at once, box model (the study's Table 1 "
                    "figure)."},
    {.figure = SizingFigure::CombinedBall,
     .name = "combined_ball",
     .group = "Peak actuator force",
     .label = "Both at once, ball",
     .phrase = "both at once",
     .dimension = Dimension::Force,
     .description = "‖row_F‖ F + ‖row_N‖ N: a force and a torque of bounded magnitude in any directions at "
                    "once."},
    {.figure = SizingFigure::PlatformRadiusForTorque,
     .name = "platform_radius_for_torque",
     .group = "Geometry and motion",
     .label = "Platform radius for the torque",
     .phrase = "platform radius for the torque requirement (box)",
     .dimension = Dimension::Length,
     .description =
         "Platform radius r_a at which the torque requirement needs no more actuator force than the "
         "force requirement (box model), scaling the whole design uniformly."},
    {.figure = SizingFigure::LegStroke,
     .name = "leg_stroke",
     .group = "Geometry and motion",
     .label = "Leg stroke",
     .phrase = "leg stroke over the travel box",
     .dimension = Dimension::SmallLength,
     .description = "Largest change of any leg length over the 64 corners of the travel box (±Δx_pp/2, "
                    "±Δφ_pp/2 about the current pose)."},
    {.figure = SizingFigure::LegSpeedPeak,
     .name = "leg_speed_peak",
     .group = "Geometry and motion",
     .label = "Peak leg speed",
     .phrase = "peak leg speed at the bandwidth",
     .dimension = Dimension::Velocity,
     .description =
         "max_i Σ_j |J_ij| π f Δ_pp,j: the largest leg speed when every axis moves sinusoidally at "
         "the bandwidth with its peak velocity."},
}};

const SizingFigureSpec& sizingFigureSpec(SizingFigure figure) {
    return kSizingFigures[static_cast<size_t>(figure)];
}

std::optional<double> sizingFigureValue(SizingFigure figure, const SizingReport& r) {
    const auto& a = r.actuator_force_peak;
    const auto force = [&a](double ActuatorForcePeak::*member) {
        return a ? std::optional((*a).*member) : std::nullopt;
    };
    switch (figure) {
    case SizingFigure::NetForcePeak:
        return r.requirement.net_force_peak;
    case SizingFigure::NetTorquePeak:
        return r.requirement.net_torque_peak;
    case SizingFigure::TorqueToForceRatio:
        return r.requirement.torque_to_force_ratio;
    case SizingFigure::ForceBox:
        return force(&ActuatorForcePeak::force_box);
    case SizingFigure::ForceBall:
        return force(&ActuatorForcePeak::force_ball);
    case SizingFigure::TorqueBox:
        return force(&ActuatorForcePeak::torque_box);
    case SizingFigure::TorqueBall:
        return force(&ActuatorForcePeak::torque_ball);
    case SizingFigure::CombinedBox:
        return force(&ActuatorForcePeak::combined_box);
    case SizingFigure::CombinedBall:
        return force(&ActuatorForcePeak::combined_ball);
    case SizingFigure::PlatformRadiusForTorque:
        return r.platform_radius_for_torque;
    case SizingFigure::LegStroke:
        return r.leg_stroke;
    case SizingFigure::LegSpeedPeak:
        return r.leg_speed_peak;
    }
    return std::nullopt;
}

} // namespace stewart
