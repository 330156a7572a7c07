#pragma once
//! Requirements and actuator sizing (the study's section 1 and Table 1; docs/conventions.md).
//!
//! Peak net force ½ m Δx_pp (2πf)² and peak net torque ½ I Δφ_pp (2πf)²: the force and torque that move the
//! payload sinusoidally through the peak-to-peak travel at the bandwidth. Actuator forces come from the net
//! wrench through u = J⁻ᵀ [F; N] (the leg forces that produce exactly that wrench). Two wrench models:
//!   box  — every Cartesian component at its peak at once: |u_i| ≤ Σ_j |(J⁻ᵀ)_ij| peak_j (the study's);
//!   ball — a force (torque) of bounded magnitude in any direction: |u_i| ≤ ‖row i of the block‖ · peak.

#include "stewart/model/design.h"
#include "stewart/support/enum_names.h"
#include "stewart/support/units.h"

#include <array>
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
