// stewart-cli tune: PID gains for a target bandwidth, checked by the nonlinear simulation.
#include "command.h"
#include "dynamics_output.h"
#include "options.h"
#include "output.h"
#include "stewart/control/control_json.h"

#include <ostream>

namespace stewart::cli {
namespace {

int run(const Invocation& in) {
    const UnitSystem units = in.units;
    const Design& design = in.file.design;
    OptionReader read(in.args, in.err);
    double bandwidth = design.requirements.bandwidth;
    read.number("bandwidth", 0.0, bandwidth);
    if (!read.ok())
        return kExitInvalid;
    const auto write = in.args.value("write");
    const bool force = in.args.flag("force");
    if (write && !mayOverwrite(in.args, in.err, "write", *write))
        return kExitInvalid;
    const auto result = control::tune(design, bandwidth);
    if (!result.ok()) {
        printOptionProblems(in.err, in.design_path, result.problems, "bandwidth");
        return kExitInvalid;
    }
    const control::TuningResult& t = *result.value;
    if (write) {
        DesignFile file = in.file;
        file.design.control = t.controller;
        const Problems problems = writeDesignFile(*write, file, force);
        printProblems(in.err, problems, "--write: ");
        if (!problems.empty())
            return kExitInvalid;
    }
    if (in.args.flag("json")) {
        in.out << control::tuningToJson(t).dump(2) << "\n";
    } else {
        in.out << "design: " << design.name
               << "\ntarget bandwidth: " << human(bandwidth, Dimension::Frequency, units) << "\n";
        in.out << "rule: kp = 0; kd for modal damping 0.5 of the lowest mode; largest ki keeping every "
                  "closed-loop damping ratio >= the damping margin and the linear bandwidth <= the target\n"
               << "damping margin: " << plain(t.damping_margin, 3) << " (the smaller of "
               << plain(control::kDampingRatioCap, 3)
               << " and half the least-damped open-loop mode's damping ratio)\n\n";
        in.out << "kp: " << human(t.controller.kp, Dimension::Stiffness, units)
               << "\nki: " << human(t.controller.ki, Dimension::IntegralGain, units)
               << "\nkd: " << human(t.controller.kd, Dimension::Damping, units) << "\n";
        in.out << "smallest closed-loop damping ratio: " << plain(t.minimum_damping_ratio, 3) << "\n\n";
        in.out << "axis  linear -3 dB    simulated |q|/|q_ref| at the target\n";
        for (int k = 0; k < 6; ++k)
            in.out << kPoseCoordinateNames[static_cast<size_t>(k)]
                   << std::string(6 - kPoseCoordinateNames[static_cast<size_t>(k)].size(), ' ')
                   << human(t.linear_bandwidth[static_cast<size_t>(k)], Dimension::Frequency, units, 4)
                   << "      " << plain(t.simulated_amplitude_ratio[k], 4) << "\n";
        in.out << "\nsimulation " << (t.simulation_meets_target ? "shows" : "does NOT show")
               << " the target on every axis (" << t.note << ")\n";
        if (write)
            in.out << "wrote " << *write << "\n";
    }
    return kExitSuccess;
}

constexpr const char* kDetails =
    R"(output (--json keys): target_bandwidth [Hz], kp [N/m], ki [N/(m s)], kd [N s/m], linear_bandwidth (-3 dB
per axis of the linear model [Hz]), minimum_damping_ratio, damping_margin (the damping ratio every
closed-loop pole must keep), limited_by_damping, simulated_amplitude_ratio (per axis, nonlinear simulation
of a sine at the target), simulation_meets_target (every ratio >= 1/sqrt 2), note. --write NEW.stewart.json: the design with the proposed gains (never over an existing file unless
--force).

exit status: 0 success; 2 bad usage; 3 invalid design file or --bandwidth.
)";

} // namespace

Command tuneCommand() {
    return {
        .name = "tune",
        .synopsis = "DESIGN [--bandwidth HZ] [--json] [--write NEW.stewart.json [--force]]",
        .summary =
            "Propose PID gains for a target bandwidth (default requirements.bandwidth) and report what "
            "the nonlinear simulation achieves with them.",
        .details = kDetails,
        .options = {{"bandwidth", "HZ", "target bandwidth [Hz] (default: requirements.bandwidth)"},
                    {"write", "FILE", "write the design with the proposed gains to FILE"},
                    {"force", "", "replace an existing --write FILE"},
                    jsonOption()},
        .run = run,
    };
}

} // namespace stewart::cli
