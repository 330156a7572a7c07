// stewart_designer.optimize: the core's geometry optimiser (docs/optimisation.md), as `stewart-cli optimize`.
#include "bindings.h"

#include "stewart/optimisation/optimisation_json.h"
#include "stewart/optimisation/optimiser.h"

#include <pybind11/stl.h>

#include <atomic>
#include <cmath>

namespace stewart::python {
namespace {

using namespace stewart::optimisation;

template <class E> std::optional<E> kindOf(const py::handle& item) {
    return enumFromName<E>(py::str(item).cast<std::string>());
}

//! vary: names or (name, min, max) [SI].
std::vector<Variable> variablesArgument(const Design& design, const py::list& vary, bool keep_symmetry) {
    std::vector<Variable> out;
    Problems problems;
    for (const py::handle item : vary) {
        std::string name;
        std::optional<double> lo, hi;
        if (py::isinstance<py::str>(item)) {
            name = item.cast<std::string>();
        } else {
            const auto t = item.cast<py::tuple>();
            if (t.size() != 3)
                refuse("vary", "expected NAME or (NAME, MIN, MAX) (SI units)");
            name = t[0].cast<std::string>();
            lo = t[1].cast<double>();
            hi = t[2].cast<double>();
        }
        auto v = makeVariable(design, name, lo, hi, keep_symmetry);
        if (!v.ok()) {
            for (Problem p : v.problems) {
                p.message = (p.path == name ? "" : name + ": ") + p.path + " " + p.message;
                p.path = "vary";
                problems.push_back(std::move(p));
            }
            continue;
        }
        out.push_back(*v.value);
    }
    if (!problems.empty())
        throw ProblemsError{std::move(problems)};
    return out;
}

std::string names(const auto& table) {
    std::string text;
    for (const auto& row : table)
        text += (text.empty() ? "" : ", ") + std::string(row.name);
    return text;
}

//! objectives: names or (name, weight).
std::vector<ObjectiveTerm> objectivesArgument(const py::list& objectives) {
    std::vector<ObjectiveTerm> out;
    for (const py::handle item : objectives) {
        const bool pair = py::isinstance<py::tuple>(item);
        const auto kind = kindOf<ObjectiveKind>(pair ? item.cast<py::tuple>()[0] : item);
        const double weight = pair ? item.cast<py::tuple>()[1].cast<double>() : 1.0;
        if (!kind || !(weight > 0.0) || !std::isfinite(weight))
            refuse("objective", std::string(py::str(item)) +
                                    ": expected NAME or (NAME, WEIGHT), WEIGHT > 0, NAME one of " +
                                    names(kObjectiveKindNames));
        out.push_back({*kind, weight});
    }
    return out;
}

//! constraints: names or (name, value).
std::vector<Constraint> constraintsArgument(const py::list& constraints) {
    std::vector<Constraint> out;
    for (const py::handle item : constraints) {
        const bool pair = py::isinstance<py::tuple>(item);
        const auto kind = kindOf<ConstraintKind>(pair ? item.cast<py::tuple>()[0] : item);
        if (!kind)
            refuse("constraint", std::string(py::str(item)) +
                                     ": expected NAME or (NAME, VALUE), NAME one of " +
                                     names(kConstraintKindNames));
        out.push_back(
            {*kind, pair ? item.cast<py::tuple>()[1].cast<double>() : defaultConstraintParameter(*kind)});
    }
    return out;
}

py::object optimize(PyDesign& self, const py::list& vary, const py::list& objectives,
                    const py::list& constraints, double budget, int evaluations, std::uint64_t seed,
                    bool symmetric, const py::object& progress) {
    OptimisationProblem problem;
    problem.design = validDesign(self);
    problem.keep_symmetry = symmetric;
    problem.variables = variablesArgument(problem.design, vary, symmetric);
    problem.objectives = objectivesArgument(objectives);
    problem.constraints = constraintsArgument(constraints);
    if (Problems problems = validateProblem(problem); !problems.empty())
        throw ProblemsError{std::move(problems)};
    OptimisationOptions options;
    options.time_budget = budget;
    options.max_evaluations = evaluations;
    options.seed = seed;
    // The fraction done by evaluations (or by time without an evaluation budget), reported every 20 ms.
    std::atomic<int> done{0};
    const auto started = std::chrono::steady_clock::now();
    const auto result = runInterruptible<OptimisationResult>(
        [&](std::stop_token stop) {
            return optimise(problem, options, stop,
                            [&done](const OptimisationProgress& p) { done.store(p.evaluations); });
        },
        [&] {
            if (evaluations > 0)
                return std::min(1.0, done.load() / static_cast<double>(evaluations));
            const std::chrono::duration<double> t = std::chrono::steady_clock::now() - started;
            return budget > 0 ? std::min(1.0, t.count() / budget) : 0.0;
        },
        progress);
    py::dict out = toPython(optimisationToJson(problem, options, result));
    PyDesign best{.file = self.file, .validated = false};
    best.file.design = result.design;
    out["design"] = py::cast(std::move(best));
    return out;
}

} // namespace

void bindOptimise(py::module_& m) {
    m.def("_optimize", &optimize, py::arg("design"), py::arg("vary"), py::arg("objectives"),
          py::arg("constraints"), py::arg("budget"), py::arg("evaluations"), py::arg("seed"),
          py::arg("symmetric"), py::arg("progress"));
    py::list objective_names, constraint_names;
    for (const auto& row : kObjectiveKindNames)
        objective_names.append(std::string(row.name));
    for (const auto& row : kConstraintKindNames)
        constraint_names.append(std::string(row.name));
    m.attr("OBJECTIVES") = objective_names;
    m.attr("CONSTRAINTS") = constraint_names;
}

} // namespace stewart::python
