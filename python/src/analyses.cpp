// The analyses of stewart_designer, one per stewart-cli command: each computes with the core (GIL released)
// and returns the core's JSON view of its result (the keys `stewart-cli COMMAND --json` prints) as a dict.
#include "bindings.h"

#include "stewart/control/control_json.h"
#include "stewart/control/request_limits.h"
#include "stewart/io/analysis_json.h"
#include "stewart/io/workspace_json.h"
#include "stewart/kinematics/limits.h"
#include "stewart/support/limits.h"

#include <pybind11/stl.h>

#include <cmath>

namespace stewart::python {
namespace {

using Json = nlohmann::ordered_json;

void checkThreads(int threads) {
    if (threads < 0 || threads > kMaxWorkerThreads)
        refuse("threads", "must be 0 (all cores) to " + std::to_string(kMaxWorkerThreads) + ", got " +
                              std::to_string(threads));
}

void throwIf(const std::optional<Problem>& problem) {
    if (problem)
        throw ProblemsError{{*problem}};
}

template <class T> T valueOrThrow(Result<T> result) {
    if (!result.ok())
        throw ProblemsError{std::move(result.problems)};
    return std::move(*result.value);
}

Vector6 sixNumbers(const py::object& value, const std::string& option, const std::string& what) {
    std::vector<double> numbers;
    try {
        numbers = value.cast<std::vector<double>>();
    } catch (const py::cast_error&) {
        refuse(option, "expected six numbers " + what);
    }
    if (numbers.size() != 6)
        refuse(option, "expected six numbers " + what + ", got " + std::to_string(numbers.size()));
    for (double x : numbers)
        if (!std::isfinite(x))
            refuse(option, "expected six finite numbers " + what + ", got " + formatValue(x));
    return Vector6(numbers.data());
}

py::object analyze(PyDesign& self, const py::object& pose_argument) {
    const Design& design = validDesign(self);
    const Pose pose = poseArgument(design, pose_argument);
    Json json;
    {
        const py::gil_scoped_release release;
        PoseEvaluation e;
        evaluatePose(design, pose, e, ConditionMetric::Both);
        std::vector<Violation> violations;
        collectViolations(design, e.legs, violations);
        json = analysisToJson(design, pose, e, violations);
    }
    return toPython(json);
}

py::object size(PyDesign& self, const py::object& pose_argument) {
    const Design& design = validDesign(self);
    const Pose pose = poseArgument(design, pose_argument);
    Json json;
    {
        const py::gil_scoped_release release;
        json = sizingToJson(sizeActuators(design, pose));
    }
    return toPython(json);
}

//! The sampling options workspace and dexterity share (the CLI's --pose --tolerance --seed --max-samples
//! --threads).
template <class Options>
void samplingArguments(const Design& design, const py::object& pose, double tolerance, std::uint64_t seed,
                       const py::object& max_samples, int threads, Options& options) {
    options.pose = poseArgument(design, pose);
    if (!(tolerance > 0.0) || !std::isfinite(tolerance))
        refuse("tolerance", "must be > 0, got " + formatValue(tolerance));
    options.tolerance = tolerance;
    options.seed = seed;
    if (!max_samples.is_none()) {
        const auto n = max_samples.cast<std::int64_t>();
        if (n < options.min_samples || n > kMaxSamples)
            refuse("max_samples", "must be " + std::to_string(options.min_samples) + " to " +
                                      std::to_string(kMaxSamples) + ", got " + std::to_string(n));
        options.max_samples = n;
    }
    checkThreads(threads);
    options.threads = threads;
}

py::object workspace(PyDesign& self, const std::string& kind, const py::object& pose, double tolerance,
                     std::uint64_t seed, const py::object& max_samples, int threads) {
    const Design& design = validDesign(self);
    workspace::WorkspaceOptions options;
    options.kind = choiceArgument<workspace::WorkspaceKind>("kind", kind);
    samplingArguments(design, pose, tolerance, seed, max_samples, threads, options);
    const auto volume = runInterruptible<Result<workspace::WorkspaceVolume>>(
        [&](std::stop_token stop) { return workspace::reachableWorkspace(design, options, stop); },
        [] { return 0.0; }, py::none());
    return toPython(workspaceToJson(valueOrThrow(volume)));
}

py::object dexterity(PyDesign& self, const py::object& region, const py::object& pose,
                     const std::string& kappa, const std::string& gci_over, double tolerance,
                     std::uint64_t seed, const py::object& max_samples, int threads) {
    const Design& design = validDesign(self);
    workspace::DexterityOptions options;
    options.half_ranges = sixNumbers(region, "region", "dx,dy,dz,drx,dry,drz [m, m, m, rad, rad, rad]");
    for (int k = 0; k < 6; ++k)
        if (options.half_ranges[k] < 0.0)
            refuse("region", "half-range " + std::string(kPoseCoordinateNames[static_cast<size_t>(k)]) +
                                 " must be >= 0");
    options.kappa = choiceArgument<workspace::ConditionKind>("kappa", kappa);
    options.gci_domain = choiceArgument<workspace::GciDomain>("gci_over", gci_over);
    samplingArguments(design, pose, tolerance, seed, max_samples, threads, options);
    const auto result = runInterruptible<Result<workspace::DexterityResult>>(
        [&](std::stop_token stop) { return workspace::dexterity(design, options, stop); }, [] { return 0.0; },
        py::none());
    return toPython(dexterityToJson(valueOrThrow(result)));
}

py::object fk(PyDesign& self, const py::object& lengths_argument, const py::object& guess_argument,
              bool all) {
    const Design& design = validDesign(self);
    const Vector6 lengths = sixNumbers(lengths_argument, "lengths", "L1,...,L6 [m]");
    const Pose guess = poseArgument(design, guess_argument, "guess");
    Json json;
    {
        const py::gil_scoped_release release;
        if (all) {
            json = assemblyModesToJson(assemblyModes(design, lengths));
        } else {
            ForwardScratch scratch;
            ForwardOptions options;
            options.check_length_limits = false; // solve, then report the limits the pose violates
            const ForwardResult r = forwardKinematics(design, lengths, guess, scratch, options);
            std::optional<AssemblyMode> mode;
            if (r.converged()) {
                PoseEvaluation evaluation;
                mode = describeAssemblyMode(design, r.pose, r.residual, evaluation);
            }
            json = trackingToJson(r, mode);
        }
    }
    return toPython(json);
}

//! The linear model at `pose`, or DesignError naming the pose (a singular pose).
dynamics::LinearModel linearModel(const Design& design, const Pose& pose) {
    try {
        return dynamics::linearise(design, pose);
    } catch (const StewartError& e) {
        refuse("pose", e.what());
    }
}

py::object modes(PyDesign& self, const py::object& pose_argument) {
    const Design& design = validDesign(self);
    const Pose pose = poseArgument(design, pose_argument);
    const dynamics::LinearModel model = linearModel(design, pose);
    Json json;
    {
        const py::gil_scoped_release release;
        json = control::modesToJson(pose, model, dynamics::naturalModes(model),
                                    control::closedLoopPoles(design, model));
    }
    return toPython(json);
}

py::object response(PyDesign& self, const std::string& kind_name, double from, double to, int points,
                    const py::object& pose_argument) {
    const Design& design = validDesign(self);
    const Pose pose = poseArgument(design, pose_argument);
    const auto kind = choiceArgument<control::ResponseKind>("kind", kind_name);
    throwIf(control::checkResponseRequest(from, to, points));
    const dynamics::LinearModel model = linearModel(design, pose);
    throwIf(control::checkClosedLoopStable(design, model));
    Json json;
    {
        const py::gil_scoped_release release;
        json = control::responseToJson(design,
                                       control::frequencyResponse(design, model, kind, from, to, points));
    }
    return toPython(json);
}

py::object simulate(PyDesign& self, const std::string& reference_spec, double duration, double output_rate,
                    std::uint64_t seed, const py::object& pose_argument, const py::object& progress) {
    const Design& design = validDesign(self);
    const Pose pose = poseArgument(design, pose_argument);
    throwIf(control::checkSimulationRequest(duration, output_rate));
    const control::Reference reference =
        valueOrThrow(control::parseReference(reference_spec, pose, duration));
    std::atomic<double> done{0.0};
    std::atomic<bool> cancel{false};
    control::SimulationOptions options;
    options.duration = duration;
    options.output_rate = output_rate;
    options.seed = seed;
    options.progress = [&done](double fraction) { done.store(fraction, std::memory_order_relaxed); };
    options.cancel = &cancel;
    const auto result = runInterruptible<Result<control::SimulationResult>>(
        [&](std::stop_token stop) {
            const std::stop_callback on_stop(stop, [&cancel] { cancel.store(true); });
            return control::simulate(design, reference, options);
        },
        [&done] { return done.load(std::memory_order_relaxed); }, progress);
    return toPython(control::simulationToJson(valueOrThrow(result)));
}

py::object tune(PyDesign& self, const py::object& bandwidth_argument) {
    const Design& design = validDesign(self);
    const double bandwidth =
        bandwidth_argument.is_none() ? design.requirements.bandwidth : bandwidth_argument.cast<double>();
    std::optional<Result<control::TuningResult>> result;
    {
        const py::gil_scoped_release release;
        result = control::tune(design, bandwidth);
    }
    return toPython(control::tuningToJson(valueOrThrow(std::move(*result))));
}

} // namespace

py::tuple poseToTuple(const Pose& pose) {
    return py::make_tuple(pose.x, pose.y, pose.z, pose.rx, pose.ry, pose.rz);
}

Pose poseArgument(const Design& design, const py::object& value, const std::string& option) {
    if (value.is_none())
        return design.homePose();
    const Vector6 v = sixNumbers(value, option, "x,y,z,rx,ry,rz [m, m, m, rad, rad, rad]");
    return Pose{v[0], v[1], v[2], v[3], v[4], v[5]};
}

void bindAnalyses(py::module_& m) {
    const auto none = py::none();
    m.def("_analyze", &analyze, py::arg("design"), py::arg("pose") = none);
    m.def("_size", &size, py::arg("design"), py::arg("pose") = none);
    m.def("_workspace", &workspace, py::arg("design"), py::arg("kind"), py::arg("pose"), py::arg("tolerance"),
          py::arg("seed"), py::arg("max_samples"), py::arg("threads"));
    m.def("_dexterity", &dexterity, py::arg("design"), py::arg("region"), py::arg("pose"), py::arg("kappa"),
          py::arg("gci_over"), py::arg("tolerance"), py::arg("seed"), py::arg("max_samples"),
          py::arg("threads"));
    m.def("_fk", &fk, py::arg("design"), py::arg("lengths"), py::arg("guess"), py::arg("all"));
    m.def("_modes", &modes, py::arg("design"), py::arg("pose") = none);
    m.def("_response", &response, py::arg("design"), py::arg("kind"), py::arg("from_hz"), py::arg("to_hz"),
          py::arg("points"), py::arg("pose"));
    m.def("_simulate", &simulate, py::arg("design"), py::arg("reference"), py::arg("duration"),
          py::arg("output_rate"), py::arg("seed"), py::arg("pose"), py::arg("progress"));
    m.def("_tune", &tune, py::arg("design"), py::arg("bandwidth"));
}

} // namespace stewart::python
