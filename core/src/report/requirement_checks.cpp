#include "stewart/report/requirement_checks.h"

namespace stewart::report {

const std::array<RequirementCheckSpec, std::size(kRequirementCheckNames)> kRequirementChecks{{
    {.check = RequirementCheck::HomeInsideLimits,
     .name = "home_inside_limits",
     .label = "home pose inside every limit (normalised margin)",
     .dimension = Dimension::Dimensionless,
     .description = "The smallest normalised margin of the home pose to the leg-length, joint-angle and "
                    "interference limits (workspace::limitMargin); met when ≥ 0.",
     .sense = Sense::HigherIsBetter},
    {.check = RequirementCheck::HomeNotSingular,
     .name = "home_not_singular",
     .label = "home pose not singular (1/κ_F of J')",
     .dimension = Dimension::Dimensionless,
     .description = "1/κ_F of the weighted Jacobian at the home pose; met when above 1e-10.",
     .sense = Sense::HigherIsBetter},
    {.check = RequirementCheck::TravelBoxReachable,
     .name = "travel_box_reachable",
     .label = "travel box ±Δx_pp/2, ±Δφ_pp/2 reachable (normalised margin)",
     .dimension = Dimension::Dimensionless,
     .description = "The smallest normalised limit margin over the 64 corners of the travel box about home; "
                    "met when ≥ 0.",
     .sense = Sense::HigherIsBetter},
    {.check = RequirementCheck::ActuatorForceWithinMax,
     .name = "actuator_force_within_max",
     .label = "peak actuator force, force and torque at once (box) ≤ struts.force_max",
     .dimension = Dimension::Force,
     .description = "The combined box actuator force at home against struts.force_max.",
     .sense = Sense::HigherIsBetter},
    {.check = RequirementCheck::ClosedLoopStable,
     .name = "closed_loop_stable",
     .label = "closed loop stable (smallest pole damping ratio)",
     .dimension = Dimension::Dimensionless,
     .description = "The smallest damping ratio of the linearised closed loop's poles at home; met when > 0.",
     .sense = Sense::HigherIsBetter},
    {.check = RequirementCheck::BandwidthMet,
     .name = "bandwidth_met",
     .label = "−3 dB bandwidth, smallest axis ≥ requirements.bandwidth",
     .dimension = Dimension::Frequency,
     .description = "The smallest −3 dB bandwidth of the six axes' closed-loop responses at home against "
                    "requirements.bandwidth.",
     .sense = Sense::HigherIsBetter},
    {.check = RequirementCheck::TravelBoxLegLengths,
     .name = "travel_box_leg_lengths",
     .label = "Travel box within the leg lengths",
     .dimension = Dimension::Length,
     .description = "Every leg length at the 64 corners of the travel box (±Δx_pp/2, ±Δφ_pp/2 about the "
                    "current pose) lies in [leg_length_min, leg_length_max]; the margin is the smallest "
                    "distance to either limit.",
     .sense = Sense::HigherIsBetter},
    {.check = RequirementCheck::TravelBoxJointAngles,
     .name = "travel_box_joint_angles",
     .label = "Travel box within the joint angles",
     .dimension = Dimension::Angle,
     .description = "Every joint angle at the 64 corners of the travel box is at most joint_angle_max; the "
                    "margin is the smallest distance to it.",
     .sense = Sense::HigherIsBetter},
    {.check = RequirementCheck::TravelBoxClearance,
     .name = "travel_box_clearance",
     .label = "Travel box clear of leg interference",
     .dimension = Dimension::Length,
     .description = "The legs (cylinders of leg_diameter) do not touch at any corner of the travel box; the "
                    "margin is the smallest gap.",
     .sense = Sense::HigherIsBetter},
    {.check = RequirementCheck::ActuatorForcesExist,
     .name = "actuator_forces_exist",
     .label = "Actuator forces exist",
     .dimension = Dimension::Dimensionless,
     .description = "J is not singular at the pose, so finite leg forces produce every required wrench.",
     .sense = Sense::HigherIsBetter},
}};

const RequirementCheckSpec& requirementCheckSpec(RequirementCheck check) {
    return kRequirementChecks[static_cast<size_t>(check)];
}

} // namespace stewart::report
