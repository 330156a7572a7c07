// stewart-cli response: frequency responses of the linearised closed loop.
#include "command.h"
#include "dynamics_output.h"
#include "options.h"
#include "output.h"
#include "stewart/control/control_json.h"
#include "stewart/control/request_limits.h"

#include <iomanip>
#include <numbers>
#include <ostream>
#include <sstream>

namespace stewart::cli {
namespace {

std::string toCsv(const control::FrequencyResponse& r) {
    std::ostringstream out;
    out.precision(17);
    out << "frequency";
    for (const char* part : {"magnitude_", "phase_"})
        for (auto n : kPoseCoordinateNames)
            out << "," << part << n;
    out << "\n";
    for (size_t p = 0; p < r.frequency.size(); ++p) {
        out << r.frequency[p];
        for (int k = 0; k < 6; ++k)
            out << "," << r.magnitude[p][k];
        for (int k = 0; k < 6; ++k)
            out << "," << r.phase[p][k];
        out << "\n";
    }
    return out.str();
}

int run(const Invocation& in) {
    const UnitSystem units = in.units;
    const Design& design = in.file.design;
    OptionReader read(in.args, in.err);
    const auto pose = read.pose(design);
    double from = control::kDefaultResponseRange.from, to = control::kDefaultResponseRange.to;
    int points = 500;
    control::ResponseKind kind = control::ResponseKind::Reference;
    read.number("from", 0.0, from);
    read.number("to", 0.0, to);
    read.integer("points",
                 IntegerRange{2, control::kMaxResponsePoints, "an integer from 2 to 100000 (the limit)"},
                 points);
    read.choice("kind", kind);
    if (!pose || !read.ok())
        return kExitInvalid;
    if (auto p = control::checkResponseRequest(from, to, points)) {
        printOptionProblems(in.err, in.design_path, {*p}, "from");
        return kExitInvalid;
    }
    const auto csv = in.args.value("csv");
    const bool force = in.args.flag("force");
    if (csv && !mayOverwrite(in.args, in.err, "csv", *csv))
        return kExitInvalid;
    const std::optional<dynamics::LinearModel> linear = linearModelAt(in, *pose);
    if (!linear)
        return kExitInvalid;
    const dynamics::LinearModel& model = *linear;
    if (auto p = control::checkClosedLoopStable(design, model)) {
        printOptionProblems(in.err, in.design_path, {*p}, "control");
        return kExitInvalid;
    }
    const auto r = control::frequencyResponse(design, model, kind, from, to, points);
    if (csv) {
        const Problems problems = writeFileAtomically(*csv, toCsv(r), force);
        printProblems(in.err, problems, "--csv: ");
        if (!problems.empty())
            return kExitInvalid;
    }
    if (in.args.flag("json")) {
        in.out << control::responseToJson(design, r).dump(2) << "\n";
        return kExitSuccess;
    }
    in.out << "design: " << design.name << "\n"
           << enumName(kind) << " response, " << points << " points from "
           << human(from, Dimension::Frequency, units) << " to " << human(to, Dimension::Frequency, units)
           << "\n";
    const bool ratio = kind != control::ResponseKind::Compliance;
    in.out << "frequency [Hz]";
    for (auto n : kPoseCoordinateNames)
        in.out << std::setw(15) << ("|" + std::string(n) + "|" + (ratio ? " [dB]" : ""));
    in.out << "\n";
    const size_t every = std::max<size_t>(1, r.frequency.size() / 20);
    for (size_t p = 0; p < r.frequency.size(); p += every) {
        in.out << std::left << std::setw(14) << plain(r.frequency[p], 5) << std::right;
        for (int k = 0; k < 6; ++k) {
            if (ratio)
                in.out << std::setw(15) << std::fixed << std::setprecision(2)
                       << 20 * std::log10(r.magnitude[p][k]);
            else
                in.out << std::setw(15) << std::scientific << std::setprecision(3) << r.magnitude[p][k];
            in.out << std::defaultfloat;
        }
        in.out << "\n";
    }
    if (!ratio)
        in.out << "(compliance: x y z in m/N, rx ry rz in rad/(N·m))\n";
    if (kind == control::ResponseKind::Reference) {
        in.out << "\n-3 dB bandwidth:";
        for (int k = 0; k < 6; ++k)
            in.out << " " << kPoseCoordinateNames[static_cast<size_t>(k)] << " "
                   << (r.bandwidth[static_cast<size_t>(k)]
                           ? human(r.bandwidth[static_cast<size_t>(k)], Dimension::Frequency, units, 4)
                           : "> " + human(to, Dimension::Frequency, units));
        in.out << "\nrequirement " << human(design.requirements.bandwidth, Dimension::Frequency, units)
               << ": " << (r.meets_bandwidth_requirement ? "met on every axis" : "NOT met")
               << " (linear model)\n";
    }
    return kExitSuccess;
}

constexpr const char* kDetails =
    R"(kinds: reference (reference pose -> pose, unitless), transmissibility (base motion -> platform motion,
unitless), compliance (wrench on the platform -> pose: m/N, rad/(N m))); linearised at --pose (default home).

output (--json keys): kind, frequency [Hz] (log-spaced), magnitude and phase [rad] (one row per frequency,
the six axes' diagonal terms), full_magnitude (the 6x6 |T| per frequency), bandwidth (-3 dB per axis [Hz],
null when not reached in range; reference kind), bandwidth_requirement [Hz], meets_bandwidth_requirement.
--csv FILE: frequency, magnitude_AXIS, phase_AXIS columns; never over an existing file unless --force.

exit status: 0 success; 2 bad usage; 3 invalid design file or option, or an unstable closed loop.
)";

} // namespace

Command responseCommand() {
    return {
        .name = "response",
        .synopsis =
            "DESIGN [--from HZ] [--to HZ] [--points N] [--kind reference|transmissibility|compliance] "
            "[--pose x,y,z,rx,ry,rz] [--json | --csv FILE [--force]]",
        .summary = "Frequency response of the linearised closed loop, the -3 dB bandwidth per axis and the "
                   "bandwidth requirement.",
        .details = kDetails,
        .options =
            {{"from", "HZ",
              "lowest frequency [Hz] (default " + formatValue(control::kDefaultResponseRange.from) + ")"},
             {"to", "HZ",
              "highest frequency [Hz] (default " + formatValue(control::kDefaultResponseRange.to) + ")"},
             {"points", "N", "number of frequencies (default 500)"},
             {"kind", "KIND", "reference, transmissibility or compliance (default reference)"},
             poseOption(),
             {"csv", "FILE", "write the response as CSV to FILE"},
             {"force", "", "replace an existing --csv FILE"},
             jsonOption()},
        .run = run,
    };
}

} // namespace stewart::cli
