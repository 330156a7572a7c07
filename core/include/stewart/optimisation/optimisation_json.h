#pragma once
//! The JSON view of an optimisation (`stewart-cli optimize --json` and the Python module's optimize,
//! docs/optimisation.md): SI units, snake_case keys.

#include "stewart/optimisation/optimiser.h"

#include <nlohmann/json.hpp>

namespace stewart::optimisation {

//! variables [{name, unit, minimum, maximum, initial, final}] (SI), objectives [{name, sense, unit, weight,
//! initial, final}], initial_score, score, constraints [{name, unit, bound, initial_value, value,
//! initial_margin, margin, met, active}], feasible (and, when not, infeasible_constraint and
//! infeasible_message), global_algorithm, local_algorithm, seed, evaluations, global_evaluations,
//! refused_evaluations. (The CLI appends `written`.)
nlohmann::ordered_json optimisationToJson(const OptimisationProblem& problem,
                                          const OptimisationOptions& options,
                                          const OptimisationResult& result);

} // namespace stewart::optimisation
