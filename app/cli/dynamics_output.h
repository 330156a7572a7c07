#pragma once
//! What the dynamics commands (simulate, modes, response, tune) share: JSON of vectors and matrices (SI,
//! arrays of rows, null for a value that does not exist) and the readable summary of a simulated run.

#include "stewart/control/response.h"
#include "stewart/control/tuning.h"

#include <nlohmann/json.hpp>

#include <iosfwd>

namespace stewart::cli {

nlohmann::ordered_json toJson(const Vector6& v);
nlohmann::ordered_json toJson(const Matrix6& m);
nlohmann::ordered_json toJson(const std::optional<double>& v);
nlohmann::ordered_json toJson(const Pose& p);
//! The simulation's summary figures, snake_case.
nlohmann::ordered_json toJson(const control::SimulationSummary& s);

//! The summary as a table with units (the figures' phrases and dimensions: control::kSimulationFigures).
void printSummary(std::ostream& out, const control::SimulationSummary& s, UnitSystem units);

} // namespace stewart::cli
