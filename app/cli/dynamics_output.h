#pragma once
//! What the dynamics commands (simulate, modes, response, tune) share: the linear model at --pose and the
//! readable summary of a simulated run (their JSON is the core's: stewart/control/control_json.h).

#include "stewart/control/response.h"
#include "stewart/control/tuning.h"
#include "stewart/dynamics/modes.h"

#include <iosfwd>
#include <optional>

namespace stewart::cli {

struct Invocation;

//! The design's linear model at `pose`, or nullopt after writing "DESIGN: --pose: why" to the invocation's
//! error stream (a singular pose).
std::optional<dynamics::LinearModel> linearModelAt(const Invocation& in, const Pose& pose);

//! The summary as a table with units (the figures' phrases and dimensions: control::kSimulationFigures).
void printSummary(std::ostream& out, const control::SimulationSummary& s, UnitSystem units);

} // namespace stewart::cli
