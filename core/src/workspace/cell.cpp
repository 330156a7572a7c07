#include "stewart/workspace/cell.h"
#include "stewart/model/validation.h"

#include "stewart/kinematics/conditioning.h"
#include "stewart/kinematics/interference.h"

#include <cmath>
#include <limits>

namespace stewart::workspace {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
} // namespace

const std::array<MapMetricSpec, std::size(kMapMetricNames)> kMapMetricSpecs{{
    {.metric = MapMetric::InverseConditionNumber2,
     .name = "inverse_condition_number_2",
     .symbol = "1/κ₂",
     .label = "Inverse condition number 1/κ₂ of J′ (2-norm)",
     .dimension = Dimension::Dimensionless,
     .description = "σ_min/σ_max of the weighted Jacobian J′, from 0 (singular) to 1 (isotropic).",
     .sense = Sense::HigherIsBetter},
    {.metric = MapMetric::InverseConditionNumberFrobenius,
     .name = "inverse_condition_number_frobenius",
     .symbol = "1/κ_F",
     .label = "Inverse condition number 1/κ_F of J′ (Frobenius)",
     .dimension = Dimension::Dimensionless,
     .description = "1/(‖J′‖_F ‖J′⁻¹‖_F), the study's definition, from 0 (singular) to 1/6 (isotropic).",
     .sense = Sense::HigherIsBetter},
    {.metric = MapMetric::DetWeightedJacobian,
     .name = "det_weighted_jacobian",
     .symbol = "|det J′|",
     .label = "Determinant |det J′| of the weighted Jacobian",
     .dimension = Dimension::Dimensionless,
     .description = "|det J′| = |det J| / w³, zero at a singularity.",
     .sense = Sense::HigherIsBetter},
    {.metric = MapMetric::ActuatorForceBox,
     .name = "actuator_force_box",
     .symbol = "F_max (box)",
     .label = "Peak actuator force, box of wrenches",
     .dimension = Dimension::Force,
     .description = "peak leg force when every force and torque component of the requirement peaks at once "
                    "(sum of absolute values of a pseudoinverse row).",
     .sense = Sense::LowerIsBetter},
    {.metric = MapMetric::ActuatorForceBall,
     .name = "actuator_force_ball",
     .symbol = "F_max (ball)",
     .label = "Peak actuator force, ball of wrenches",
     .dimension = Dimension::Force,
     .description = "peak leg force for a force and a torque of the required magnitudes in any direction "
                    "(Euclidean norm of a pseudoinverse row).",
     .sense = Sense::LowerIsBetter},
    {.metric = MapMetric::StrokeUsed,
     .name = "stroke_used",
     .symbol = "stroke used",
     .label = "Stroke used by the longest leg",
     .dimension = Dimension::Fraction,
     .description = "the largest stroke fraction (ℓ − ℓ_min)/(ℓ_max − ℓ_min) of the six legs.",
     .sense = Sense::LowerIsBetter},
    {.metric = MapMetric::LegClearance,
     .name = "leg_clearance",
     .symbol = "leg clearance",
     .label = "Smallest leg–leg clearance",
     .dimension = Dimension::Length,
     .description = "the smallest distance between two leg segments (joint centre to joint centre).",
     .sense = Sense::HigherIsBetter},
}};

const MapMetricSpec& metricSpec(MapMetric metric) {
    return kMapMetricSpecs[static_cast<size_t>(metric)];
}

std::string_view metricUnit(MapMetric metric) {
    return unitSpec(metricSpec(metric).dimension).si_unit;
}

std::optional<LimitKind> reasonLimit(Reason reason) {
    switch (reason) {
    case kLegTooShort:
        return LimitKind::LegLengthMin;
    case kLegTooLong:
        return LimitKind::LegLengthMax;
    case kJointAngle:
        return LimitKind::BaseJointAngle;
    case kLegInterference:
        return LimitKind::LegInterference;
    default:
        return std::nullopt;
    }
}

Reason primaryReason(ReasonMask mask) {
    for (Reason r : kReasons)
        if (mask & r)
            return r;
    return kReachable;
}

CellScratch::CellScratch() {
    // At most four limits per leg and one per pair of legs (interference): no allocation per cell.
    violations.reserve(4 * kLegCount + kLegCount * (kLegCount - 1) / 2);
}

void prepareDesign(const Design& design, CellScratch& scratch) {
    scratch.requirement = wrenchRequirement(design.payload, design.requirements);
}

namespace {

//! The limits violated at `pose`. Leg lengths are compared as collectViolations does; joint angles first
//! through their cosines (angle > max ⇔ cos angle < cos max), with a margin far above rounding. A cell that
//! may violate a limit gets the joint angles and the core's collectViolations, so the reasons are exactly
//! the core's; the common reachable cell needs no acos.
ReasonMask limitReasons(const Design& design, const Pose& pose, const Matrix3& R, CellScratch& scratch) {
    PoseEvaluation& e = scratch.evaluation;
    scratch.violations.clear();
    const Limits& lim = design.limits;
    const double cos_max = std::cos(lim.joint_angle_max) + 1e-12;
    bool suspect = false;
    for (int i = 0; i < kLegCount; ++i) {
        const double l = e.legs.lengths[i];
        const double base_cos = e.legs.unit_vectors(2, i);
        const double platform_cos = R.col(2).dot(e.legs.unit_vectors.col(i));
        suspect |= (l < lim.leg_length_min) | (l > lim.leg_length_max) | (base_cos < cos_max) |
                   (platform_cos < cos_max);
    }
    if (!suspect) {
        e.violation_count = 0;
        return kReachable;
    }
    inverseKinematics(design, pose, e.legs);
    collectViolations(design, e.legs, scratch.violations);
    e.violation_count = static_cast<int>(scratch.violations.size());
    ReasonMask mask = kReachable;
    for (const Violation& v : scratch.violations) {
        switch (v.kind) {
        case LimitKind::LegLengthMin:
            mask |= kLegTooShort;
            break;
        case LimitKind::LegLengthMax:
            mask |= kLegTooLong;
            break;
        case LimitKind::BaseJointAngle:
        case LimitKind::PlatformJointAngle:
            mask |= kJointAngle;
            break;
        case LimitKind::LegInterference:
            mask |= kLegInterference; // also found by evaluateCommon for every cell
            break;
        }
    }
    return mask;
}

//! Kinematics, limits, J, J' and 1/κ_F: everything but the metric. Leaves scratch.evaluation filled as
//! evaluatePose(..., Frobenius) would, with the fast 6×6 condition number.
ReasonMask evaluateCommon(const Design& design, const Pose& pose, CellScratch& scratch, bool need_clearance) {
    PoseEvaluation& e = scratch.evaluation;
    const Matrix3 R = pose.rotation();
    legVectors(design, R, pose.translation(), e.legs);
    ReasonMask mask = limitReasons(design, pose, R, scratch);
    jacobian(e.legs, e.jacobian);
    weightedJacobian(e.jacobian, design.weighting_length, e.weighted_jacobian);
    const FrobeniusCondition c = frobeniusCondition(e.weighted_jacobian);
    e.det_weighted_jacobian = c.determinant;
    e.singular = c.singular;
    e.inverse_condition_number_frobenius = c.inverse_condition_number;
    e.inverse_condition_number_2 = 0.0;
    if (c.singular)
        mask |= kSingular;
    if (need_clearance || design.limits.leg_diameter > 0.0) {
        scratch.leg_clearance = legClearance(design, e.legs).distance;
        if (scratch.leg_clearance < design.limits.leg_diameter) {
            mask |= kLegInterference;
            if (scratch.violations.empty()) { // screened as reachable above: count as evaluatePose does
                inverseKinematics(design, pose, e.legs);
                collectViolations(design, e.legs, scratch.violations);
                e.violation_count = static_cast<int>(scratch.violations.size());
            }
        }
    }
    return mask;
}

} // namespace

CellValue evaluateCell(const Design& design, const Pose& pose, MapMetric metric, CellScratch& scratch) {
    CellValue out;
    out.reasons = evaluateCommon(design, pose, scratch, metric == MapMetric::LegClearance);
    PoseEvaluation& e = scratch.evaluation;
    switch (metric) {
    case MapMetric::InverseConditionNumber2:
        e.inverse_condition_number_2 =
            inverseConditionNumber2(e.weighted_jacobian, e.inverse_condition_number_frobenius);
        out.value = e.inverse_condition_number_2;
        break;
    case MapMetric::InverseConditionNumberFrobenius:
        out.value = e.inverse_condition_number_frobenius;
        break;
    case MapMetric::DetWeightedJacobian:
        out.value = std::abs(e.det_weighted_jacobian);
        break;
    case MapMetric::ActuatorForceBox:
    case MapMetric::ActuatorForceBall: {
        const auto peak = e.singular ? std::nullopt : actuatorForcePeak(e.jacobian, scratch.requirement);
        out.value =
            !peak ? kNaN : (metric == MapMetric::ActuatorForceBox ? peak->combined_box : peak->combined_ball);
        break;
    }
    case MapMetric::StrokeUsed:
        out.value = strokeFraction(design, e.legs).maxCoeff();
        break;
    case MapMetric::LegClearance:
        out.value = scratch.leg_clearance;
        break;
    }
    return out;
}

ReasonMask evaluateReachability(const Design& design, const Pose& pose, CellScratch& scratch,
                                bool with_condition_2) {
    const ReasonMask mask = evaluateCommon(design, pose, scratch, false);
    if (with_condition_2)
        scratch.evaluation.inverse_condition_number_2 = inverseConditionNumber2(
            scratch.evaluation.weighted_jacobian, scratch.evaluation.inverse_condition_number_frobenius);
    return mask;
}

bool crossFieldValid(const Design& design) {
    // The cross-field checks of validate() (design.cpp); per-field ranges are checked once per map axis.
    if (!(design.limits.leg_length_min < design.limits.leg_length_max))
        return false;
    for (const Joints* joints : {&design.base_joints, &design.platform_joints}) {
        if (!joints->allFinite())
            return false;
        for (int i = 0; i < kLegCount; ++i)
            for (int j = i + 1; j < kLegCount; ++j)
                if ((joints->col(i) - joints->col(j)).norm() < kCoincidentJointDistance)
                    return false;
    }
    return true;
}

} // namespace stewart::workspace
