#pragma once
//! Requirements and actuator sizing (the study's section 1 and Table 1; docs/conventions.md).
//!
//! Peak net force ½ m Δx_pp (2πf)² and peak net torque ½ I Δφ_pp (2πf)²: the force and torque that move the
//! payload sinusoidally through the peak-to-peak travel at the bandwidth. Actuator forces come from the net
//! wrench through u = J⁻ᵀ [F; N] (the leg forces that produce exactly that wrench). Two wrench models:
//!   box  — every Cartesian component at its peak at once: |u_i| ≤ Σ_j |(J⁻ᵀ)_ij| peak_j (the study's);
//!   ball — a force (torque) of bounded magnitude in any direction: |u_i| ≤ ‖row i of the block‖ · peak.

#include "stewart/kinematics/inverse.h"
#include "stewart/model/design.h"
#include "stewart/support/enum_names.h"
#include "stewart/support/units.h"

#include <array>
#include <functional>
#include <optional>
#include <string_view>

namespace stewart {

//! Net wrench the payload requires.
struct WrenchRequirement {
    double net_force_peak = 0.0;                    //!< ½ m Δx_pp (2πf)² [N]
    Vector3 net_torque_peak_axes = Vector3::Zero(); //!< ½ |I_c e_k| Δφ_pp (2πf)² about each P axis k [N m]
    double net_torque_peak = 0.0;                   //!< the largest of net_torque_peak_axes [N m]
    double torque_to_force_ratio =
        0.0; //!< net_torque_peak / net_force_peak, the study's first guess for w [m]
};

//! From the payload and the requirements.
WrenchRequirement wrenchRequirement(const Payload& payload, const Requirements& requirements);

//! Peak force one actuator must deliver, by requirement and wrench model [N].
struct ActuatorForcePeak {
    double force_box = 0.0;     //!< pure net force, box model [N]
    double force_ball = 0.0;    //!< pure net force, ball model [N]
    double torque_box = 0.0;    //!< pure net torque, box model [N]
    double torque_ball = 0.0;   //!< pure net torque, ball model [N]
    double combined_box = 0.0;  //!< force and torque at their peaks at once, box model [N]
    double combined_ball = 0.0; //!< force ball and torque ball at once: ‖row_F‖ F + ‖row_N‖ N [N]
};

//! Everything `stewart-cli size` reports.
struct SizingReport {
    WrenchRequirement requirement;
    //! nullopt when the pose is singular (no finite leg forces produce every wrench).
    std::optional<ActuatorForcePeak> actuator_force_peak;
    //! Platform radius at which the torque requirement needs no more actuator force than the force
    //! requirement (box model), scaling the whole design uniformly; nullopt at a singular pose [m].
    std::optional<double> platform_radius_for_torque;
    //! Largest change of any leg length over the 64 corners of the travel box (±Δx_pp/2, ±Δφ_pp/2 about the
    //! pose) [m].
    double leg_stroke = 0.0;
    //! Largest leg speed when every axis moves sinusoidally at the bandwidth with its peak velocity
    //! π f Δ_pp, over the 64 sign combinations: max_i Σ_j |J_ij| π f Δ_pp,j [m/s].
    double leg_speed_peak = 0.0;
};

//! The corners of the travel box (2⁶).
inline constexpr int kTravelBoxCorners = 64;

//! Corner `corner` (0..63) of the travel box about `pose`: axis k of (x, y, z, rx, ry, rz) at +Δ/2 when bit k
//! of `corner` is set, at −Δ/2 otherwise (Δ = requirements.linear_travel_pp [m] on x, y, z,
//! requirements.angular_travel_pp [rad] on rx, ry, rz).
Pose travelBoxCorner(const Design& design, const Pose& pose, int corner);

//! Calls `visit(corner_pose, legs)` with the inverse kinematics of each of the 64 corners of the travel box
//! about `pose`, in corner order (the one loop every travel-box figure is computed by).
void forEachTravelBoxCorner(const Design& design, const Pose& pose,
                            const std::function<void(const Pose&, const LegState&)>& visit);

//! What the legs do over the 64 corners of the travel box about a pose: the limits' margins (positive:
//! inside) and the extremes they are taken from.
struct TravelBoxMargins {
    Vector6 length_min = Vector6::Zero(); //!< each leg's shortest length over the corners [m]
    Vector6 length_max = Vector6::Zero(); //!< each leg's longest length [m]
    double leg_stroke = 0.0;              //!< max_i (length_max − length_min) [m]
    double joint_angle_max = 0.0;         //!< the largest base or platform joint angle [rad]
    //! min over corners and legs of min(ℓ_max − ℓ_i, ℓ_i − ℓ_min) (limits.leg_length_min/max) [m]
    double leg_length_margin = 0.0;
    //! min over corners and legs of θ_max − max(base angle, platform angle) (limits.joint_angle_max) [rad]
    double joint_angle_margin = 0.0;
    //! min over corners of the legs' clearance − limits.leg_diameter; nullopt when leg_diameter is 0 [m]
    std::optional<double> clearance_margin;
};

//! The travel-box figures of `design` about `pose` (forEachTravelBoxCorner).
TravelBoxMargins travelBoxMargins(const Design& design, const Pose& pose);

//! Peak actuator forces at `pose` for the wrench requirement; nullopt at a singular pose.
std::optional<ActuatorForcePeak> actuatorForcePeak(const Matrix6& jacobian,
                                                   const WrenchRequirement& requirement);

//! Full sizing of `design` at `pose` (usually the home pose).
SizingReport sizeActuators(const Design& design, const Pose& pose);

//! The figures of a SizingReport (the study's Table 1 output), in display order.
enum class SizingFigure {
    NetForcePeak,
    NetTorquePeak,
    TorqueToForceRatio,
    ForceBox,
    ForceBall,
    TorqueBox,
    TorqueBall,
    CombinedBox,
    CombinedBall,
    PlatformRadiusForTorque,
    LegStroke,
    LegSpeedPeak,
};
inline constexpr EnumName<SizingFigure> kSizingFigureNames[]{
    {SizingFigure::NetForcePeak, "net_force_peak"},
    {SizingFigure::NetTorquePeak, "net_torque_peak"},
    {SizingFigure::TorqueToForceRatio, "torque_to_force_ratio"},
    {SizingFigure::ForceBox, "force_box"},
    {SizingFigure::ForceBall, "force_ball"},
    {SizingFigure::TorqueBox, "torque_box"},
    {SizingFigure::TorqueBall, "torque_ball"},
    {SizingFigure::CombinedBox, "combined_box"},
    {SizingFigure::CombinedBall, "combined_ball"},
    {SizingFigure::PlatformRadiusForTorque, "platform_radius_for_torque"},
    {SizingFigure::LegStroke, "leg_stroke"},
    {SizingFigure::LegSpeedPeak, "leg_speed_peak"},
};
constexpr std::span<const EnumName<SizingFigure>> enumNames(SizingFigure) {
    return kSizingFigureNames;
}
inline constexpr auto kSizingFigureList = enumValueArray<SizingFigure, std::size(kSizingFigureNames)>();

//! What a sizing figure means, for every face (the GUI's sizing panel, `stewart-cli size`, the report's
//! sizing section, docs/sizing.md).
struct SizingFigureSpec {
    SizingFigure figure;
    std::string_view name;   //!< as kSizingFigureNames (the `--json` key: "net_force_peak")
    std::string_view group;  //!< the group it is shown in: "Requirements", "Peak actuator force", ...
    std::string_view label;  //!< capitalised, for a form: "Peak net force F"
    std::string_view phrase; //!< lower case, for a table row: "net force (peak) ½ m Δx_pp (2πf)²"; the
                             //!< box and ball figures of one requirement share it (the columns say which)
    Dimension dimension;     //!< of its SI value
    std::string_view description; //!< how it is computed (a tooltip)
};

//! Every sizing figure, one row each in SizingFigure order (core/src/statics/sizing.cpp).
extern const std::array<SizingFigureSpec, std::size(kSizingFigureNames)> kSizingFigures;
//! The row of `figure`.
const SizingFigureSpec& sizingFigureSpec(SizingFigure figure);
//! `figure` of `report` [SI]; nullopt when it does not exist (the actuator forces at a singular pose).
std::optional<double> sizingFigureValue(SizingFigure figure, const SizingReport& report);

} // namespace stewart
