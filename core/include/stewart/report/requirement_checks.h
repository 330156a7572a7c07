#pragma once
//! The requirement checks people read as pass/fail with a margin: the report's requirements table (at the
//! home pose) and the GUI's sizing panel (at the current pose, over the travel box). One row each: its
//! name, the label it is shown with, the dimension of its value and margin, and how it is checked.

#include "stewart/support/enum_names.h"
#include "stewart/support/units.h"

#include <array>
#include <string_view>

namespace stewart::report {

enum class RequirementCheck {
    HomeInsideLimits,
    HomeNotSingular,
    TravelBoxReachable,
    ActuatorForceWithinMax,
    ClosedLoopStable,
    BandwidthMet,
    TravelBoxLegLengths,
    TravelBoxJointAngles,
    TravelBoxClearance,
    ActuatorForcesExist,
};
inline constexpr EnumName<RequirementCheck> kRequirementCheckNames[]{
    {RequirementCheck::HomeInsideLimits, "home_inside_limits"},
    {RequirementCheck::HomeNotSingular, "home_not_singular"},
    {RequirementCheck::TravelBoxReachable, "travel_box_reachable"},
    {RequirementCheck::ActuatorForceWithinMax, "actuator_force_within_max"},
    {RequirementCheck::ClosedLoopStable, "closed_loop_stable"},
    {RequirementCheck::BandwidthMet, "bandwidth_met"},
    {RequirementCheck::TravelBoxLegLengths, "travel_box_leg_lengths"},
    {RequirementCheck::TravelBoxJointAngles, "travel_box_joint_angles"},
    {RequirementCheck::TravelBoxClearance, "travel_box_clearance"},
    {RequirementCheck::ActuatorForcesExist, "actuator_forces_exist"},
};
constexpr std::span<const EnumName<RequirementCheck>> enumNames(RequirementCheck) {
    return kRequirementCheckNames;
}

struct RequirementCheckSpec {
    RequirementCheck check;
    std::string_view name;        //!< as kRequirementCheckNames
    std::string_view label;       //!< as shown: "home pose inside every limit (normalised margin)"
    Dimension dimension;          //!< of the value, the bound and the margin
    std::string_view description; //!< how it is checked
    Sense sense;                  //!< of the margin: higher is better for every check
};

//! Every check, one row each in RequirementCheck order (core/src/report/requirement_checks.cpp).
extern const std::array<RequirementCheckSpec, std::size(kRequirementCheckNames)> kRequirementChecks;
//! The row of `check`.
const RequirementCheckSpec& requirementCheckSpec(RequirementCheck check);

} // namespace stewart::report
