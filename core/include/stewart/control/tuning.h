#pragma once
//! Tuning aid (docs/dynamics.md): PID gains for a target bandwidth on the linear model, then checked by the
//! nonlinear simulation.
//! Rule: kp = 0 (a stiff strut needs no proportional stiffness); the damping margin is the smaller of 0.2
//! and half the least-damped open-loop mode's ratio; kd gives the lowest open-loop mode a modal damping ratio
//! of 0.5 (D = (c + kd) Jᵀ J), or less where the margin demands it (delay turns derivative action on high
//! modes into negative damping); ki is the largest gain, found by bisection, for which the smallest −3 dB
//! bandwidth over the six axes does not exceed 1.1 × the target and every closed-loop pole keeps the margin.
//! The simulation then drives a sine at the target frequency on each axis and measures the amplitude ratio
//! (least-squares fit over the last half of 20 periods): the bandwidth is met only where that ratio is ≥
//! 1/√2.

#include "stewart/control/simulation.h"

namespace stewart::control {

//! The largest damping margin the tuning asks for [unitless].
inline constexpr double kDampingRatioCap = 0.2;

struct TuningResult {
    Controller controller;       //!< the proposed gains (other fields as in the design)
    double target_bandwidth = 0; //!< [Hz]
    std::array<std::optional<double>, 6> linear_bandwidth{}; //!< −3 dB per axis of the linear model [Hz]
    double minimum_damping_ratio = 0; //!< smallest closed-loop damping ratio [unitless]
    //! The damping ratio every closed-loop pole must keep: min(kDampingRatioCap, half the least-damped
    //! open-loop mode's ratio) [unitless].
    double damping_margin = 0;
    bool limited_by_damping = false; //!< ki stopped by the damping margin before the target
    Vector6 simulated_amplitude_ratio = Vector6::Zero(); //!< nonlinear |q|/|q_ref| at the target, per axis
    bool simulation_meets_target = false;                //!< every ratio ≥ 1/√2 and every run completed
    std::string note; //!< for people: what limited the tuning, or the run status
};

//! Tune the design's controller for `bandwidth` [Hz] (> 0) at its home pose; the sine amplitude per axis is
//! a tenth of the requirements' peak-to-peak travel.
Result<TuningResult> tune(const Design& design, double bandwidth);

} // namespace stewart::control
