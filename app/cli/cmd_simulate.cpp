// stewart-cli simulate: the nonlinear simulated run under the leg PID.
#include "command.h"
#include "dynamics_output.h"
#include "options.h"
#include "output.h"
#include "stewart/control/control_json.h"
#include "stewart/control/request_limits.h"
#include "stewart/control/trajectory_csv.h"

#include <ostream>

namespace stewart::cli {
namespace {

int run(const Invocation& in) {
    const UnitSystem units = in.units;
    const Design& design = in.file.design;
    OptionReader read(in.args, in.err);
    const auto pose = read.pose(design);
    control::SimulationOptions options;
    read.number("duration", 0.0, options.duration);
    read.number("output-rate", 0.0, options.output_rate);
    read.integer("seed", 0, options.seed);
    if (!pose || !read.ok())
        return kExitInvalid;
    const auto csv = in.args.value("csv");
    const bool force = in.args.flag("force");
    if (csv && !mayOverwrite(in.args, in.err, "csv", *csv))
        return kExitInvalid;
    // The limits first: a run beyond them is refused before its reference file is read.
    if (auto p = control::checkSimulationRequest(options.duration, options.output_rate)) {
        if (p->path == "output_rate")
            p->path = "output-rate";
        printOptionProblems(in.err, in.design_path, {*p}, "duration");
        return kExitInvalid;
    }
    auto reference = control::parseReference(*in.args.value("reference"), *pose, options.duration);
    if (!reference.ok()) {
        // Problems in a CSV reference name its file and line; the others name --reference.
        Problems in_file, in_option;
        for (const Problem& p : reference.problems)
            (p.file.empty() ? in_option : in_file).push_back(p);
        printProblems(in.err, in_file, "--reference: ");
        printOptionProblems(in.err, in.design_path, in_option, "reference");
        return kExitInvalid;
    }
    const auto result = control::simulate(design, *reference.value, options);
    if (!result.ok()) {
        printOptionProblems(in.err, in.design_path, result.problems, "reference");
        return kExitInvalid;
    }
    const control::SimulationResult& r = *result.value;
    if (csv) {
        const Problems problems = writeFileAtomically(*csv, control::simulationCsv(r), force);
        printProblems(in.err, problems, "--csv: ");
        if (!problems.empty())
            return kExitInvalid;
    }
    if (in.args.flag("json")) {
        in.out << control::simulationToJson(r).dump(2) << "\n";
    } else {
        in.out << "design: " << design.name << "\n";
        in.out << "reference: " << *in.args.value("reference") << ", "
               << human(options.duration, Dimension::Duration, units) << ", control "
               << enumName(design.control.kind) << " "
               << (design.control.sample_rate > 0
                       ? "at " + human(design.control.sample_rate, Dimension::Frequency, units)
                       : std::string("analog"))
               << ", Runge-Kutta step " << human(r.integration_step, Dimension::ShortDuration, units) << "\n";
        in.out << "status: " << enumName(r.status) << " (" << r.message << ")\n\n";
        printSummary(in.out, r.summary, units);
        if (csv)
            in.out << "\nwrote " << *csv << ": " << r.samples.size() << " samples\n";
    }
    if (r.status == control::SimulationStatus::Diverged ||
        r.status == control::SimulationStatus::LeftWorkspace) {
        in.err << in.design_path << ": " << r.message << "\n";
        return kExitInvalid;
    }
    return kExitSuccess;
}

constexpr const char* kDetails =
    R"(SPEC: step:AXIS:AMPLITUDE[:START], sine:AXIS:AMPLITUDE:FREQUENCY, chirp:AXIS:AMPLITUDE:F0:F1 (swept over
--duration) or file:PATH.csv (rows t,x,y,z,rx,ry,rz, absolute poses). AXIS is x y z rx ry rz; amplitudes
are offsets from the start pose (--pose, default home) in m or rad, times in s, frequencies in Hz. A
reference that leaves the workspace is refused, naming the time and the limit.

output (--json keys, one row per output sample): time [s], pose and pose_reference [m, rad], leg_lengths
and leg_length_errors (ℓ_ref − ℓ) [m], actuator_forces [N], saturated (per leg); summary (axis, rise_time,
settling_time, overshoot, steady_state_error, settled, rms_tracking_error (per axis), rms_leg_length_error,
peak_actuator_force, force_max, saturated_samples, peak_stroke; null where a figure does not exist: settled
is false, and settling_time and steady_state_error null, when the main axis still moves by more than 2 % of
the step over the last 10 % of the run, which the readable output says as "not settled");
status (completed, diverged, left_workspace), message, stop_time, integration_step.
--csv FILE: the same samples as columns; written atomically, never over an existing file unless --force.

exit status: 0 completed; 2 bad usage; 3 invalid design file, option or reference, an unstable
linearised loop, or a run that diverged (stderr names the time and the quantity).
)";

} // namespace

Command simulateCommand() {
    return {
        .name = "simulate",
        .synopsis = "DESIGN --reference SPEC [--duration S] [--output-rate HZ] [--pose x,y,z,rx,ry,rz] "
                    "[--seed N] [--json | --csv FILE [--force]]",
        .summary = "Simulate the platform under its leg PID following a reference: pose, leg errors, "
                   "actuator forces, and the step and tracking figures.",
        .details = kDetails,
        .options = {{"reference", "SPEC", "the reference trajectory (see below)", true},
                    {"duration", "S", "simulated time [s] (default 0.05)"},
                    {"output-rate", "HZ", "output samples per second [Hz] (default 10000)"},
                    poseOption(),
                    {"seed", "N", "sensor-noise seed (default 1)"},
                    {"csv", "FILE", "write the samples as CSV to FILE"},
                    {"force", "", "replace an existing --csv FILE"},
                    jsonOption()},
        .run = run,
    };
}

} // namespace stewart::cli
