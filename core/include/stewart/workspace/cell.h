#pragma once
//! One cell of a workspace map: the metric at one pose of one design, and why the pose is not reachable.
//!
//! Metric names (files and command line):
//!   inverse_condition_number_2          1/κ_2 = σ_min/σ_max of J' ∈ [0, 1]; 0 at a singularity
//!   inverse_condition_number_frobenius  1/κ_F = 1/(‖J'‖_F ‖J'⁻¹‖_F) ∈ [0, 1/6]; 0 at a singularity
//!   det_weighted_jacobian               |det J'| [unitless]
//!   actuator_force_box                  peak actuator force when the force and torque requirements act at
//!   actuator_force_ball                 once (ActuatorForcePeak::combined_box / combined_ball) [N];
//!                                       does not exist at a singular pose
//!   stroke_used                         max_i of the stroke fraction (ℓ_i − ℓ_min)/(ℓ_max − ℓ_min): 0 =
//!   every
//!                                       leg at its shortest, 1 = a leg at its longest [unitless]
//!   leg_clearance                       smallest distance between two leg segments [m]
//! Every metric is computed at every cell of a valid design, reachable or not, so a plot can show it across
//! the limits; the reasons say which cells are reachable.

#include "stewart/kinematics/jacobian.h"
#include "stewart/kinematics/limits.h"
#include "stewart/statics/sizing.h"
#include "stewart/support/enum_names.h"
#include "stewart/support/units.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace stewart::workspace {

enum class MapMetric {
    InverseConditionNumber2,
    InverseConditionNumberFrobenius,
    DetWeightedJacobian,
    ActuatorForceBox,
    ActuatorForceBall,
    StrokeUsed,
    LegClearance,
};

//! The metrics' names (files and command line), in display order.
inline constexpr EnumName<MapMetric> kMapMetricNames[]{
    {MapMetric::InverseConditionNumber2, "inverse_condition_number_2"},
    {MapMetric::InverseConditionNumberFrobenius, "inverse_condition_number_frobenius"},
    {MapMetric::DetWeightedJacobian, "det_weighted_jacobian"},
    {MapMetric::ActuatorForceBox, "actuator_force_box"},
    {MapMetric::ActuatorForceBall, "actuator_force_ball"},
    {MapMetric::StrokeUsed, "stroke_used"},
    {MapMetric::LegClearance, "leg_clearance"},
};
constexpr std::span<const EnumName<MapMetric>> enumNames(MapMetric) {
    return kMapMetricNames;
}
//! Every metric, in the table's order.
inline constexpr auto kMapMetrics = enumValueArray<MapMetric, std::size(kMapMetricNames)>();

//! `inverse_condition_number_2`, ... as listed above.
inline std::string_view metricName(MapMetric metric) {
    return enumName(metric);
}
//! What a map metric means, for every face (GUI heat map, `stewart-cli map`, the report, docs/heatmaps.md).
struct MapMetricSpec {
    MapMetric metric;
    std::string_view name;        //!< as kMapMetricNames: "inverse_condition_number_2"
    std::string_view symbol;      //!< short, for axes and legends: "1/κ₂"
    std::string_view label;       //!< one line: "Inverse condition number 1/κ₂ of J′ (2-norm)"
    Dimension dimension;          //!< of its SI value
    std::string_view description; //!< one sentence: what it is and its range
    Sense sense;                  //!< which way is better
};

//! Every metric, one row each in kMapMetricNames order (core/src/workspace/cell.cpp).
extern const std::array<MapMetricSpec, std::size(kMapMetricNames)> kMapMetricSpecs;
//! The row of `metric`.
const MapMetricSpec& metricSpec(MapMetric metric);

//! SI unit of the metric: "" (unitless), "N" or "m" (its spec's dimension).
std::string_view metricUnit(MapMetric metric);
//! The metric named `name`, or nullopt.
inline std::optional<MapMetric> metricFromName(std::string_view name) {
    return enumFromName<MapMetric>(name);
}

//! Why a cell is not reachable: a bit mask. Several bits may be set.
enum Reason : std::uint8_t {
    kReachable = 0,
    kInvalidDesign = 1 << 0,   //!< the cell's design parameters make an invalid design (no value exists)
    kLegTooShort = 1 << 1,     //!< a leg shorter than limits.leg_length_min
    kLegTooLong = 1 << 2,      //!< a leg longer than limits.leg_length_max
    kJointAngle = 1 << 3,      //!< a base or platform joint angle beyond limits.joint_angle_max
    kLegInterference = 1 << 4, //!< two leg segments closer than limits.leg_diameter
    kSingular = 1 << 5,        //!< J' singular (1/κ_F < kSingularReciprocalCondition)
};
using ReasonMask = std::uint8_t;

//! The reasons' names, in the order `primaryReason` picks them (kReachable has none).
inline constexpr EnumName<Reason> kReasonNames[]{
    {kInvalidDesign, "invalid_design"}, {kLegTooShort, "leg_too_short"},        {kLegTooLong, "leg_too_long"},
    {kJointAngle, "joint_angle"},       {kLegInterference, "leg_interference"}, {kSingular, "singular"},
};
constexpr std::span<const EnumName<Reason>> enumNames(Reason) {
    return kReasonNames;
}
//! The reasons in the order `primaryReason` picks them.
inline constexpr auto kReasons = enumValueArray<Reason, std::size(kReasonNames)>();

//! `invalid_design`, `leg_too_short`, `leg_too_long`, `joint_angle`, `leg_interference`, `singular`; empty
//! for kReachable.
inline std::string_view reasonName(Reason reason) {
    return enumName(reason);
}
//! The design-file limit a reason is about (its `limitName` is the parameter: leg_length_min, leg_length_max,
//! joint_angle_max, leg_diameter); nullopt for reasons that are no limit (invalid_design, singular).
std::optional<LimitKind> reasonLimit(Reason reason);
//! The first reason of `mask` in kReasons order (kReachable when none).
Reason primaryReason(ReasonMask mask);
//! True when no limit is violated (the singular bit is ignored: reachability is decided by the limits).
inline bool reachableByLimits(ReasonMask mask) {
    return (mask & ~ReasonMask{kSingular}) == 0;
}

//! Per-thread scratch of `evaluateCell`; reuse one per thread (no allocation per cell).
struct CellScratch {
    CellScratch();
    //! legs, J, J', det, 1/κ_F (1/κ_2 when the metric needs it). The joint angles are filled only at
    //! cells that may violate a limit (the others are screened through cosines, without acos).
    PoseEvaluation evaluation;
    std::vector<Violation> violations; //!< the violated limits of the last cell (capacity reserved)
    double leg_clearance = 0.0;        //!< smallest leg–leg distance of the last cell, when computed [m]
    //! Wrench requirement of the design last given to `prepareDesign` [N, N m].
    WrenchRequirement requirement;
};

//! Compute what `evaluateCell` needs once per design (the wrench requirement). Call it whenever the design
//! passed to evaluateCell changes.
void prepareDesign(const Design& design, CellScratch& scratch);

//! Value of one map cell.
struct CellValue {
    double value = 0.0; //!< the metric [SI]; NaN when it does not exist there
    ReasonMask reasons = kReachable;
};

//! The metric and the reasons at `pose` of `design` (prepared with prepareDesign). No allocation.
CellValue evaluateCell(const Design& design, const Pose& pose, MapMetric metric, CellScratch& scratch);

//! Reasons only (limits, interference, singular): the reachability test of the workspace integrals.
//! Fills scratch.evaluation with 1/κ_F always and 1/κ_2 when `with_condition_2`. No allocation.
ReasonMask evaluateReachability(const Design& design, const Pose& pose, CellScratch& scratch,
                                bool with_condition_2 = false);

//! True when a design whose per-field ranges are valid (checkParameter) passes the cross-field checks of
//! `validate` (coincident joints, limits in order): a check without allocation for design-parameter maps.
bool crossFieldValid(const Design& design);

} // namespace stewart::workspace
