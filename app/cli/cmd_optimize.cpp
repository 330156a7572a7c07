// stewart-cli optimize: the general geometry optimiser (core/optimisation) on a design file.
#include "command.h"
#include "options.h"
#include "output.h"

#include "stewart/optimisation/optimisation_json.h"
#include "stewart/optimisation/optimiser.h"

#include <iomanip>
#include <ostream>
#include <sstream>

namespace stewart::cli {
namespace {

using namespace stewart::optimisation;

//! One number of an item, or nullopt with `why` set.
std::optional<double> number(const std::string& text, std::string& why) {
    std::string error;
    const auto v = parseNumberList(text, error);
    if (!v || v->size() != 1) {
        why = error.empty() ? "'" + text + "' is not one number" : error;
        return std::nullopt;
    }
    return v->front();
}

//! --vary NAME[:MIN:MAX],...
std::optional<std::vector<Variable>> readVariables(OptionReader& read, const Arguments& args,
                                                   const Design& design, bool keep_symmetry) {
    std::vector<Variable> out;
    bool ok = true;
    for (const std::string& item : split(*args.value("vary"), ',')) {
        const auto parts = split(item, ':');
        std::optional<double> lo, hi;
        std::string why;
        if (parts.size() == 3) {
            lo = number(parts[1], why);
            if (lo)
                hi = number(parts[2], why);
            if (!lo || !hi) {
                read.invalid("vary", item + ": " + why);
                ok = false;
                continue;
            }
        } else if (parts.size() != 1) {
            read.invalid("vary", item + ": expected NAME or NAME:MIN:MAX (SI units)");
            ok = false;
            continue;
        }
        const auto v = makeVariable(design, parts[0], lo, hi, keep_symmetry);
        if (!v.ok()) {
            const Problem& q = v.problems.front();
            read.invalid("vary", (item == q.path ? "" : item + ": ") + q.path + " " + q.message);
            ok = false;
            continue;
        }
        out.push_back(*v.value);
    }
    if (!ok)
        return std::nullopt;
    return out;
}

//! --objective NAME[*WEIGHT],...
std::optional<std::vector<ObjectiveTerm>> readObjectives(OptionReader& read, const Arguments& args) {
    std::vector<ObjectiveTerm> out;
    bool ok = true;
    for (const std::string& item : split(*args.value("objective"), ',')) {
        const auto parts = split(item, '*');
        const auto kind = enumFromName<ObjectiveKind>(parts[0]);
        std::string why;
        std::optional<double> weight = 1.0;
        if (parts.size() == 2)
            weight = number(parts[1], why);
        if (!kind || parts.size() > 2 || !weight || !(*weight > 0.0)) {
            read.invalid("objective", item + ": expected NAME[*WEIGHT], WEIGHT > 0, NAME one of " +
                                          enumNameList<ObjectiveKind>(", ", " or "));
            ok = false;
            continue;
        }
        out.push_back({*kind, *weight});
    }
    if (!ok)
        return std::nullopt;
    return out;
}

//! --constraint NAME[:VALUE],...
std::optional<std::vector<Constraint>> readConstraints(OptionReader& read, const Arguments& args) {
    std::vector<Constraint> out;
    const auto text = args.value("constraint");
    if (!text)
        return out;
    bool ok = true;
    for (const std::string& item : split(*text, ',')) {
        const auto parts = split(item, ':');
        const auto kind = enumFromName<ConstraintKind>(parts[0]);
        std::string why;
        std::optional<double> value = kind ? defaultConstraintParameter(*kind) : 0.0;
        if (parts.size() == 2)
            value = number(parts[1], why);
        if (!kind || parts.size() > 2 || !value) {
            read.invalid("constraint", item + ": expected NAME[:VALUE], NAME one of " +
                                           enumNameList<ConstraintKind>(", ", " or "));
            ok = false;
            continue;
        }
        out.push_back({*kind, *value});
    }
    if (!ok)
        return std::nullopt;
    return out;
}

std::string pad(std::string s, size_t width) {
    if (s.size() < width)
        s += std::string(width - s.size(), ' ');
    return s + " ";
}

void printHuman(std::ostream& out, const Design& start, const OptimisationResult& r,
                const OptimisationOptions& o, bool constrained, UnitSystem units) {
    out << "design: " << start.name << "\n\n";
    out << pad("variable", 26) << pad("initial", 16) << pad("final", 16) << "bounds\n";
    for (const VariableResult& v : r.variables) {
        const std::string unit(v.variable.unit());
        out << pad(v.variable.name, 26) << pad(humanSi(v.initial, unit, units), 16)
            << pad(humanSi(v.final, unit, units), 16) << "[" << humanSi(v.variable.minimum, unit, units)
            << ", " << humanSi(v.variable.maximum, unit, units) << "]\n";
    }
    out << "\n" << pad("objective", 40) << pad("weight", 8) << pad("initial", 16) << "final\n";
    for (const ObjectiveResult& ob : r.objectives) {
        const std::string unit(objectiveUnit(ob.term.kind));
        out << pad(std::string(enumName(ob.term.kind)) + (maximised(ob.term.kind) ? " (max)" : " (min)"), 40)
            << pad(plain(ob.term.weight, 4), 8) << pad(humanSi(ob.initial, unit, units), 16)
            << humanSi(ob.final, unit, units) << "\n";
    }
    out << "score (weighted sum relative to the start): " << plain(r.initial_score) << " -> "
        << plain(r.score) << "\n";
    if (!r.constraints.empty()) {
        out << "\n"
            << pad("constraint", 26) << pad("value", 14) << pad("bound", 14) << pad("margin", 24)
            << "initial margin\n";
        for (const ConstraintResult& c : r.constraints) {
            const std::string status = !c.met     ? "VIOLATED " + plain(c.final.margin, 3)
                                       : c.active ? "active (" + plain(c.final.margin, 3) + ")"
                                                  : "met by " + plain(c.final.margin, 3);
            out << pad(c.final.name, 26) << pad(humanSi(c.final.value, c.final.unit, units, 5), 14)
                << pad(humanSi(c.final.bound, c.final.unit, units, 5), 14) << pad(status, 24)
                << plain(c.initial.margin, 3) << "\n";
        }
        out << "(margins are normalised: travel in fractions of each limit's range, the others relative to "
               "their bound)\n";
    }
    out << "\n" << (r.feasible ? "feasible" : "INFEASIBLE: " + r.infeasible_message) << "\n";
    out << "evaluations: " << r.evaluations << " (" << r.global_evaluations << " global GN_ISRES, "
        << r.evaluations - r.global_evaluations << " local " << (constrained ? "LN_COBYLA" : "LN_BOBYQA")
        << "), refused " << r.refused_evaluations << "; seed " << o.seed << "; " << milliseconds(r.seconds)
        << (r.cancelled ? "; cancelled" : "") << "\n";
}

int run(const Invocation& in) {
    const UnitSystem units = in.units;
    const Design& design = in.file.design;
    OptionReader read(in.args, in.err);
    OptimisationProblem problem;
    problem.design = design;
    problem.keep_symmetry = in.args.flag("symmetric");
    OptimisationOptions options;
    read.number("budget", 0.0, options.time_budget);
    read.integer("evaluations", 0, options.max_evaluations);
    read.integer("seed", 0, options.seed);
    const auto variables = readVariables(read, in.args, design, problem.keep_symmetry);
    const auto objectives = readObjectives(read, in.args);
    const auto constraints = readConstraints(read, in.args);
    if (!read.ok() || !variables || !objectives || !constraints)
        return kExitInvalid;
    problem.variables = *variables;
    problem.objectives = *objectives;
    problem.constraints = *constraints;
    Problems problems = validateProblem(problem);
    // A problem of a constraint or an objective term names it by its kind: say which option gave it.
    for (Problem& p : problems) {
        const bool constraint = enumFromName<ConstraintKind>(p.path).has_value();
        if (constraint || enumFromName<ObjectiveKind>(p.path)) {
            p.message = p.path + ": " + p.message;
            p.path = constraint ? "constraint" : "objective";
        }
    }
    if (!problems.empty()) {
        printOptionProblems(in.err, in.design_path, problems, "vary");
        return kExitInvalid;
    }
    const auto write = in.args.value("write");
    const bool force = in.args.flag("force");
    if (write && !mayOverwrite(in.args, in.err, "write", *write))
        return kExitInvalid;
    const OptimisationResult r = optimise(problem, options);
    if (write && r.feasible) {
        DesignFile file = in.file;
        file.design = r.design;
        const Problems wp = writeDesignFile(*write, file, force);
        printProblems(in.err, wp, "--write: ");
        if (!wp.empty())
            return kExitInvalid;
    }
    if (in.args.flag("json")) {
        nlohmann::ordered_json j = optimisationToJson(problem, options, r);
        j["written"] = write && r.feasible ? nlohmann::ordered_json(*write) : nlohmann::ordered_json(nullptr);
        in.out << j.dump(2) << "\n";
    } else {
        printHuman(in.out, design, r, options, !problem.constraints.empty(), units);
        if (write)
            in.out << (r.feasible ? "wrote " + *write : "not written (infeasible): " + *write) << "\n";
    }
    if (!r.feasible) {
        in.err << in.design_path << ": " << r.infeasible_message << "\n";
        return kExitInvalid;
    }
    return kExitSuccess;
}

constexpr const char* kDetails =
    R"(NAME of --vary: a real design parameter (the names of `stewart-cli map`; docs/design-file.md) or, for a
general design, a joint coordinate base_joint_I_C / platform_joint_I_C (I = 1..6, C = x, y, z); MIN:MAX in SI
units (default: the parameter's slider range, or ± max(50 mm, half the plate's radius) for a joint). With
--symmetric a plate's joints 3..6 follow joints 1 and 2 by 120° turns.
--objective NAME[*WEIGHT],...: det_weighted_jacobian, min_/mean_inverse_condition_number_2,
min_/mean_inverse_condition_number_frobenius (over the travel box), dexterity_index, global_conditioning_index,
lowest_natural_frequency (maximised), actuator_force_box, actuator_force_ball, leg_stroke (minimised); the
weighted sum of each relative to its value at the start is maximised.
--constraint NAME[:VALUE],...: travel[:MARGIN] (the requirement travel box's 77 points inside every limit
by MARGIN, default 0), joint_spacing[:METRES] (default 0.01), actuator_force (peak <= struts.force_max),
lowest_mode[:MULTIPLE] (lowest natural frequency >= MULTIPLE x requirements.bandwidth, default 2).
Algorithms: GN_ISRES (global, seeded), then LN_COBYLA (constraints) or LN_BOBYQA (none); docs/optimisation.md.

output (--json keys): variables (name, unit, minimum, maximum, initial, final), objectives (name, sense, unit,
weight, initial, final), initial_score, score, constraints (name, unit, bound, initial_value, value,
initial_margin, margin, met, active), feasible, infeasible_constraint, infeasible_message, global_algorithm,
local_algorithm, seed, evaluations, global_evaluations, refused_evaluations, written (the JSON
has no time, so a run with --budget 0 is reproducible byte for byte; the table prints it). --write
NEW.stewart.json: the optimised design, when feasible (never over an existing file unless --force).

exit status: 0 success; 2 bad usage; 3 invalid design file, bad option value, or an infeasible problem (stderr
names the constraint that cannot be met).
)";

} // namespace

Command optimizeCommand() {
    return {
        .name = "optimize",
        .synopsis =
            "DESIGN --vary NAME[:MIN:MAX],... --objective NAME[*W],... [--constraint NAME[:VALUE],...] "
            "[--budget S] [--evaluations N] [--seed N] [--symmetric] [--json] [--write NEW.stewart.json "
            "[--force]]",
        .summary = "Optimise the geometry: NLopt's ISRES, then COBYLA under constraints or BOBYQA without, "
                   "over chosen parameters.",
        .details = kDetails,
        .options = {{"vary", "NAME[:MIN:MAX],...", "the variables and their bounds [SI]", true},
                    {"objective", "NAME[*W],...", "the objective, or a weighted sum", true},
                    {"constraint", "NAME[:VALUE],...", "travel, joint_spacing, actuator_force, lowest_mode"},
                    {"budget", "S", "wall-clock budget [s] (default 20; 0 = none)"},
                    {"evaluations", "N", "evaluation budget (default 20000; 0 = none)"},
                    {"seed", "N", "seed of the global stage (default 1)"},
                    {"symmetric", "", "keep the three-fold symmetry of varied joints"},
                    {"write", "FILE", "write the optimised design to FILE"},
                    {"force", "", "replace an existing --write FILE"},
                    jsonOption()},
        .run = run,
    };
}

} // namespace stewart::cli
