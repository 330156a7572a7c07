#pragma once
//! The JSON view of the catalogue verdicts on a design (`stewart-cli choose --json` and the Python module's
//! choose, docs/catalogue.md): SI units, snake_case keys.

#include "stewart/catalogue/verdicts.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace stewart::catalogue {

//! design (its name), figures {force_box, force_ball [N], stroke [m], speed [m/s], bandwidth [Hz],
//! joint_angle [rad], joint_angle_set, ..., lowest_mode [Hz]}, chosen (the entry id written into the design,
//! or null), changes (what that changed, for people), entries [{kind, id, name, technology, level,
//! catalogue, verdict, reasons [{check, figure, worst, best, relation, requirement_name, requirement, unit,
//! verdict, note, source, text, shortfall, margin}], info}] in catalogue order, rankings [{kind, summary,
//! advice, passing, possible, unknown, failing, candidates [{id, verdict, shortfall, binding, unknown}]}]
//! (rankAllKinds, best first; shortfall [unitless] null when unknown or infinite), catalogue_errors
//! (formatted problems).
nlohmann::ordered_json chooseToJson(const Design& design, const DesignFigures& figures,
                                    const std::optional<std::string>& chosen,
                                    const std::vector<std::string>& changes,
                                    const std::vector<Verdict>& verdicts, const Problems& catalogue_errors);

} // namespace stewart::catalogue
