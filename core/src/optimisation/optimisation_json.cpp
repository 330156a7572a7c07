#include "stewart/optimisation/optimisation_json.h"

namespace stewart::optimisation {

using Json = nlohmann::ordered_json;

namespace {

Json constraintJson(const ConstraintResult& c) {
    Json j;
    j["name"] = c.final.name;
    j["unit"] = c.final.unit;
    j["bound"] = c.final.bound;
    j["initial_value"] = c.initial.value;
    j["value"] = c.final.value;
    j["initial_margin"] = c.initial.margin;
    j["margin"] = c.final.margin;
    j["met"] = c.met;
    j["active"] = c.active;
    return j;
}

} // namespace

Json optimisationToJson(const OptimisationProblem& problem, const OptimisationOptions& options,
                        const OptimisationResult& r) {
    Json j;
    Json vars = Json::array();
    for (const VariableResult& v : r.variables)
        vars.push_back({{"name", v.variable.name},
                        {"unit", std::string(v.variable.unit())},
                        {"minimum", v.variable.minimum},
                        {"maximum", v.variable.maximum},
                        {"initial", v.initial},
                        {"final", v.final}});
    j["variables"] = vars;
    Json obs = Json::array();
    for (const ObjectiveResult& ob : r.objectives)
        obs.push_back({{"name", std::string(enumName(ob.term.kind))},
                       {"sense", maximised(ob.term.kind) ? "maximise" : "minimise"},
                       {"unit", std::string(objectiveUnit(ob.term.kind))},
                       {"weight", ob.term.weight},
                       {"initial", ob.initial},
                       {"final", ob.final}});
    j["objectives"] = obs;
    j["initial_score"] = r.initial_score;
    j["score"] = r.score;
    Json cs = Json::array();
    for (const ConstraintResult& c : r.constraints)
        cs.push_back(constraintJson(c));
    j["constraints"] = cs;
    j["feasible"] = r.feasible;
    if (!r.feasible) {
        j["infeasible_constraint"] = r.infeasible_constraint;
        j["infeasible_message"] = r.infeasible_message;
    }
    j["global_algorithm"] = "GN_ISRES";
    j["local_algorithm"] = problem.constraints.empty() ? "LN_BOBYQA" : "LN_COBYLA";
    j["seed"] = options.seed;
    j["evaluations"] = r.evaluations;
    j["global_evaluations"] = r.global_evaluations;
    j["refused_evaluations"] = r.refused_evaluations;
    return j;
}

} // namespace stewart::optimisation
