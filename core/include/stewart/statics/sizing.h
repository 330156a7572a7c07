#pragma once
//! Requirements and actuator sizing (the study's section 1 and Table 1; docs/conventions.md).
//!
//! Peak net force ½ m Δx_pp (2πf)² and peak net torque ½ I Δφ_pp (2πf)²: the force and torque that move the
//! payload sinusoidally through the peak-to-peak travel at the bandwidth. Actuator forces come from the net
//! wrench through u = J⁻ᵀ [F; N] (the leg forces that produce exactly that wrench). Two wrench models:
//!   box  — every Cartesian component at its peak at once: |u_i| ≤ Σ_j |(J⁻ᵀ)_ij| peak_j (the study's);
//!   ball — a force (torque) of bounded magnitude in any direction: |u_i| ≤ ‖row i of the block‖ · peak.

#include "stewart/model/design.h"

#include <optional>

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

} // namespace stewart
