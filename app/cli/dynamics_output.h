#pragma once
//! What the dynamics commands (simulate, modes, response, tune) share: JSON of vectors and matrices (SI,
//! arrays of rows, null for a value that does not exist) and the readable summary of a simulated run.

#include "stewart/control/response.h"
#include "stewart/control/tuning.h"
#include "stewart/dynamics/modes.h"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <optional>

namespace stewart::cli {

struct Invocation;

//! The design's linear model at `pose`, or nullopt after writing "DESIGN: --pose: why" to the invocation's
//! error stream (a singular pose).
std::optional<dynamics::LinearModel> linearModelAt(const Invocation& in, const Pose& pose);

nlohmann::ordered_json toJson(const Vector6& v);
nlohmann::ordered_json toJson(const Matrix6& m);
nlohmann::ordered_json toJson(const std::optional<double>& v);
nlohmann::ordered_json toJson(const Pose& p);
//! The simulation's summary figures, snake_case.
nlohmann::ordered_json toJson(const control::SimulationSummary& s);

//! The summary as a table with units (the figures' phrases and dimensions: control::kSimulationFigures).
void printSummary(std::ostream& out, const control::SimulationSummary& s, UnitSystem units);

} // namespace stewart::cli
