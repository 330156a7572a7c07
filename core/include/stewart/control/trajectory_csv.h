#pragma once
//! A simulated run as a trajectory CSV: what `stewart-cli simulate --csv` and the Dynamics dock's
//! Export trajectory write, the same bytes for the same run (docs/exports.md).
//!
//! Header `time,x,y,z,rx,ry,rz,ref_x,...,ref_rz,leg_length_1..6,leg_length_error_1..6,actuator_force_1..6,
//! saturated_1..6`, then one row per output sample: the time [s], the pose q (x, y, z [m]; rx, ry, rz [rad],
//! docs/conventions.md), the reference pose q_ref, the leg lengths ℓ_i = |R a_i + t − b_i| of the simulated
//! state [m], the errors ℓ_ref − ℓ [m], the actuator forces [N] and 0/1 for a command clipped at
//! ±struts.force_max. Numbers in the shortest form that reads back exactly; SI throughout.

#include "stewart/control/simulation.h"

#include <string>

namespace stewart::control {

//! The run's samples as CSV (see above).
std::string simulationCsv(const SimulationResult& run);

} // namespace stewart::control
