#pragma once
//! What a geometry optimisation maximises or minimises (objectives) and what it must keep (constraints),
//! evaluated for one candidate design. Names reuse the map metrics' (workspace/cell.h) where one exists.
//!
//! The pose region is the requirement travel box V* = home ± (Δx_pp/2, Δφ_pp/2) on all six axes
//! (requirements.linear_travel_pp, angular_travel_pp). Its evaluation points (`travelPoints`) are the home
//! pose, the 12 points ± half the travel on one axis at a time, and the 64 corners: 77 poses. The limits are
//! monotone along a straight line only approximately, so the interior points guard the faces' middles.
//!
//! Objectives (sense; SI unit):
//!   det_weighted_jacobian              |det J'| at home (maximise; unitless)
//!   min_inverse_condition_number_2     min over the travel points of 1/κ_2 (maximise; unitless)
//!   mean_inverse_condition_number_2    mean over the travel points of 1/κ_2 (maximise; unitless)
//!   min_inverse_condition_number_frobenius, mean_inverse_condition_number_frobenius   the same for 1/κ_F
//!   dexterity_index                    DI over V* (workspace/dexterity.h, κ_F; maximise; unitless)
//!   global_conditioning_index          GCI over the reachable part of V* (maximise; unitless)
//!   actuator_force_box                 peak actuator force at home, force and torque requirement at once,
//!                                      box model (statics/sizing.h; minimise; N)
//!   actuator_force_ball                the same, ball model (minimise; N)
//!   leg_stroke                         largest leg-length change over the travel box's corners (minimise; m)
//!   lowest_natural_frequency           the lowest open-loop mode at home (dynamics/modes.h; maximise; Hz)
//! DI and GCI use a fixed randomised-QMC sample of 512 poses with a fixed seed (the same sample for every
//! candidate, so the objective is a smooth function of the design).
//!
//! Constraints, each a normalised margin g ≥ 0 (met), g < 0 (violated):
//!   travel              every travel point within every limit with margin m [unitless]: one row per limit
//!                       kind, g = min over the points of limitMargins (workspace/margin.h) − m
//!                       (travel.leg_length, travel.joint_angle, travel.leg_interference when leg_diameter >
//!                       0)
//!   joint_spacing       the closest two joints on either plate at least s apart [m]: g = d_min/s − 1
//!   actuator_force      peak actuator force (actuator_force_box) ≤ struts.force_max: g = 1 − F/F_max
//!   lowest_mode         lowest natural frequency ≥ k × requirements.bandwidth: g = f_1/(k f) − 1

#include "stewart/model/design.h"
#include "stewart/support/enum_names.h"
#include "stewart/support/worker_pool.h"

#include <optional>
#include <string>
#include <vector>

namespace stewart::optimisation {

enum class ObjectiveKind {
    DetWeightedJacobian,
    MinInverseConditionNumber2,
    MeanInverseConditionNumber2,
    MinInverseConditionNumberFrobenius,
    MeanInverseConditionNumberFrobenius,
    DexterityIndex,
    GlobalConditioningIndex,
    ActuatorForceBox,
    ActuatorForceBall,
    LegStroke,
    LowestNaturalFrequency,
};
inline constexpr EnumName<ObjectiveKind> kObjectiveKindNames[]{
    {ObjectiveKind::DetWeightedJacobian, "det_weighted_jacobian"},
    {ObjectiveKind::MinInverseConditionNumber2, "min_inverse_condition_number_2"},
    {ObjectiveKind::MeanInverseConditionNumber2, "mean_inverse_condition_number_2"},
    {ObjectiveKind::MinInverseConditionNumberFrobenius, "min_inverse_condition_number_frobenius"},
    {ObjectiveKind::MeanInverseConditionNumberFrobenius, "mean_inverse_condition_number_frobenius"},
    {ObjectiveKind::DexterityIndex, "dexterity_index"},
    {ObjectiveKind::GlobalConditioningIndex, "global_conditioning_index"},
    {ObjectiveKind::ActuatorForceBox, "actuator_force_box"},
    {ObjectiveKind::ActuatorForceBall, "actuator_force_ball"},
    {ObjectiveKind::LegStroke, "leg_stroke"},
    {ObjectiveKind::LowestNaturalFrequency, "lowest_natural_frequency"},
};
constexpr std::span<const EnumName<ObjectiveKind>> enumNames(ObjectiveKind) {
    return kObjectiveKindNames;
}
inline constexpr auto kObjectiveKinds = enumValueArray<ObjectiveKind, std::size(kObjectiveKindNames)>();

//! True when larger is better.
bool maximised(ObjectiveKind kind);
//! SI unit: "", "N", "m" or "Hz".
std::string_view objectiveUnit(ObjectiveKind kind);

enum class ConstraintKind { Travel, JointSpacing, ActuatorForce, LowestMode };
inline constexpr EnumName<ConstraintKind> kConstraintKindNames[]{
    {ConstraintKind::Travel, "travel"},
    {ConstraintKind::JointSpacing, "joint_spacing"},
    {ConstraintKind::ActuatorForce, "actuator_force"},
    {ConstraintKind::LowestMode, "lowest_mode"},
};
constexpr std::span<const EnumName<ConstraintKind>> enumNames(ConstraintKind) {
    return kConstraintKindNames;
}

//! One term of the objective: weight × (±) value / scale, summed over the terms and maximised.
struct ObjectiveTerm {
    ObjectiveKind kind = ObjectiveKind::DetWeightedJacobian;
    double weight = 1.0; //!< > 0 [unitless]
};

//! One constraint with its parameter: travel margin m [unitless] (default 0), joint spacing s [m] (default
//! 0.01), the frequency multiple k [unitless] (default 2); unused for actuator_force.
struct Constraint {
    ConstraintKind kind = ConstraintKind::Travel;
    double parameter = 0.0;
};

//! The default parameter of a constraint kind (see Constraint).
double defaultConstraintParameter(ConstraintKind kind);

//! The 77 travel points of `design` (see the header comment) [m, rad].
std::vector<Pose> travelPoints(const Design& design);

//! One constraint row of an evaluation.
struct ConstraintValue {
    std::string name;    //!< `travel.leg_length`, `joint_spacing`, ...
    double margin = 0.0; //!< normalised g (≥ 0 met) [unitless]
    double value = 0.0;  //!< the quantity constrained [unit]
    double bound = 0.0;  //!< its bound [unit]
    std::string unit;    //!< unit of value and bound
};

//! Everything known about one candidate.
struct CandidateEvaluation {
    bool valid = false;                //!< false: invalid or singular design; see `problem`
    std::string problem;               //!< why it is not valid
    std::vector<double> objectives;    //!< per term, raw value [unit of the objective]
    std::vector<ConstraintValue> rows; //!< per constraint row, in the order of the constraints
};

//! The constraint rows `constraints` produce for `design` (travel expands into its limit kinds).
std::vector<std::string> constraintRowNames(const Design& design, const std::vector<Constraint>& constraints);

//! Evaluate the objective terms and the constraints of a design that passed validate(). A singular J' at
//! home, or a non-finite figure, makes the candidate invalid (never NaN). `pool` runs DI and GCI (one is made
//! when nullptr).
CandidateEvaluation evaluateCandidate(const Design& design, const std::vector<ObjectiveTerm>& objectives,
                                      const std::vector<Constraint>& constraints, WorkerPool* pool = nullptr);

} // namespace stewart::optimisation
