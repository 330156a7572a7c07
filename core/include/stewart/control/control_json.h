#pragma once
//! JSON views of the dynamics and control results, shared by `stewart-cli modes|response|simulate|tune
//! --json` and the Python module (docs/python.md): SI units, snake_case keys, matrices as arrays of rows,
//! `null` for a value that does not exist (analysis_json.h's jsonNumber, jsonVector, jsonMatrix).

#include "stewart/control/response.h"
#include "stewart/control/simulation.h"
#include "stewart/control/tuning.h"
#include "stewart/dynamics/modes.h"

#include <nlohmann/json.hpp>

#include <vector>

namespace stewart::control {

//! The `modes` object: pose [m, rad], frequencies [Hz], damping_ratios, mode_shapes (one row per mode),
//! mass_matrix, stiffness_matrix, geometric_stiffness, damping_matrix (SI), closed_loop_poles [{frequency
//! [Hz], damping_ratio}].
nlohmann::ordered_json modesToJson(const Pose& pose, const dynamics::LinearModel& model,
                                   const dynamics::Modes& modes, const std::vector<Pole>& poles);

//! The simulated run's summary figures: axis, rise_time [s], settling_time [s], overshoot,
//! steady_state_error, rms_tracking_error, rms_leg_length_error [m], peak_actuator_force [N], force_max [N],
//! saturated_samples, peak_stroke.
nlohmann::ordered_json simulationSummaryToJson(const SimulationSummary& summary);

//! The `simulate` object, one row per output sample: time [s], pose and pose_reference [m, rad],
//! leg_lengths and leg_length_errors [m], actuator_forces [N], saturated; then summary, status, message,
//! stop_time [s], integration_step [s].
nlohmann::ordered_json simulationToJson(const SimulationResult& result);

//! The `response` object: kind, frequency [Hz], magnitude, phase [rad] (one row per frequency),
//! full_magnitude (one 6×6 per frequency), bandwidth [Hz] per axis, bandwidth_requirement [Hz],
//! meets_bandwidth_requirement (null unless kind is reference).
nlohmann::ordered_json responseToJson(const Design& design, const FrequencyResponse& response);

//! The `tune` object: target_bandwidth [Hz], kp [N/m], ki [N/(m s)], kd [N s/m], linear_bandwidth [Hz],
//! minimum_damping_ratio, damping_margin, limited_by_damping, simulated_amplitude_ratio,
//! simulation_meets_target, note.
nlohmann::ordered_json tuningToJson(const TuningResult& tuning);

} // namespace stewart::control
