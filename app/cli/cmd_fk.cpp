// stewart-cli fk: forward kinematics, the poses that have given leg lengths (docs/forward-kinematics.md).
#include "command.h"
#include "options.h"
#include "output.h"

#include "stewart/io/analysis_json.h"

#include <iomanip>
#include <numbers>
#include <ostream>

namespace stewart::cli {
namespace {

void printMode(std::ostream& out, int number, const AssemblyMode& m, UnitSystem units) {
    const Pose& p = m.pose;
    out << std::setw(3) << number << "  x " << human(p.x, Dimension::Length, units, 7) << ", y "
        << human(p.y, Dimension::Length, units, 7) << ", z " << human(p.z, Dimension::Length, units, 7)
        << ", rx " << human(p.rx, Dimension::Angle, units, 7) << ", ry "
        << human(p.ry, Dimension::Angle, units, 7) << ", rz " << human(p.rz, Dimension::Angle, units, 7)
        << "\n"
        << "     residual " << human(m.residual, Dimension::TinyLength, units, 3) << ", det J "
        << (m.det_jacobian_sign > 0   ? "> 0"
            : m.det_jacobian_sign < 0 ? "< 0"
                                      : "= 0 (singular)")
        << ", condition number (2-norm) "
        << (m.condition_number_2 ? plain(*m.condition_number_2, 5) : std::string("none (singular)")) << ", "
        << (m.reachable ? "reachable" : "NOT reachable") << "\n";
    for (const Violation& v : m.violations) {
        const bool angle = !limitSide(v.kind).empty();
        const Dimension dimension = angle ? Dimension::Angle : Dimension::Length;
        out << "     leg " << v.leg;
        if (v.kind == LimitKind::LegInterference)
            out << " and leg " << v.other_leg;
        out << ": " << (angle ? std::string(limitSide(v.kind)) + " joint angle " : std::string())
            << human(v.value, dimension, units, 5) << (v.value > v.bound ? " > " : " < ") << limitName(v.kind)
            << " " << human(v.bound, dimension, units, 5) << "\n";
    }
}

//! The lengths from --lengths, or nullopt after printing why.
std::optional<Vector6> lengthsOption(const Invocation& in, OptionReader& read) {
    const std::string text = *in.args.value("lengths");
    std::string error;
    const auto values = parseNumberList(text, error);
    if (!values) {
        read.invalid("lengths", error + "; expected six leg lengths L1,...,L6 [m]");
        return std::nullopt;
    }
    if (values->size() != kLegCount) {
        read.invalid("lengths",
                     "expected six leg lengths L1,...,L6 [m], got " + std::to_string(values->size()));
        return std::nullopt;
    }
    return Vector6(values->data());
}

int run(const Invocation& in) {
    const UnitSystem units = in.units;
    const Design& design = in.file.design;
    OptionReader read(in.args, in.err);
    const auto lengths = lengthsOption(in, read);
    const std::optional<Pose> guess = read.pose(design, "guess");
    if (!lengths || !read.ok())
        return kExitInvalid;
    const bool json = in.args.flag("json");

    if (in.args.flag("all")) {
        const AssemblyModesResult r = assemblyModes(design, *lengths);
        if (json) {
            in.out << assemblyModesToJson(r).dump(2) << "\n";
        } else {
            in.out << "design: " << design.name << "\nassembly modes: " << r.solutions.size() << " real, "
                   << r.complex_count << " complex, " << r.at_infinity_count << " at infinity of "
                   << r.path_count << " paths (" << r.method << ", " << enumName(r.status) << ")\n";
            for (size_t k = 0; k < r.solutions.size(); ++k)
                printMode(in.out, static_cast<int>(k + 1), r.solutions[k], units);
        }
        switch (r.status) {
        case AssemblyModesStatus::Complete:
        case AssemblyModesStatus::Incomplete:
            if (r.status == AssemblyModesStatus::Incomplete)
                in.err << in.design_path
                       << ": --all: some homotopy paths failed; assembly modes may be missing\n";
            if (!r.solutions.empty())
                return kExitSuccess;
            in.err << in.design_path << ": --lengths: no real pose has these leg lengths\n";
            return kExitInvalid;
        case AssemblyModesStatus::ArchitectureSingular:
            in.err << in.design_path
                   << ": this design is architecture-singular (det J = 0 everywhere): the poses with these "
                      "lengths form curves, not isolated assembly modes\n";
            return kExitInvalid;
        default:
            in.err << in.design_path << ": --lengths: " << enumName(r.status) << "\n";
            return kExitInvalid;
        }
    }

    ForwardScratch scratch;
    ForwardOptions options;
    options.check_length_limits = false; // solve, then report the limits the pose violates
    const ForwardResult r = forwardKinematics(design, *lengths, *guess, scratch, options);
    std::optional<AssemblyMode> mode;
    if (r.converged()) {
        PoseEvaluation evaluation;
        mode = describeAssemblyMode(design, r.pose, r.residual, evaluation);
    }
    if (json) {
        in.out << trackingToJson(r, mode).dump(2) << "\n";
    } else {
        in.out << "design: " << design.name << "\ntracking from x "
               << human(guess->x, Dimension::Length, units) << ", y "
               << human(guess->y, Dimension::Length, units) << ", z "
               << human(guess->z, Dimension::Length, units) << ", rx "
               << human(guess->rx, Dimension::Angle, units) << ", ry "
               << human(guess->ry, Dimension::Angle, units) << ", rz "
               << human(guess->rz, Dimension::Angle, units) << ": " << enumName(r.status) << " after "
               << r.iterations << " iterations\n";
        if (mode)
            printMode(in.out, 1, *mode, units);
    }
    if (mode)
        return kExitSuccess;
    in.err << in.design_path << ": --lengths: " << enumName(r.status)
           << (r.status == ForwardStatus::ImpossibleLengths ? " (no pose has these leg lengths)"
               : r.status == ForwardStatus::NoConvergence   ? " from the guess; try --all for every pose"
                                                            : "")
           << "\n";
    return kExitInvalid;
}

//! What `--help` prints after the option list.
constexpr const char* kDetails =
    R"(Without --all: the tracking forward kinematics, damped Newton from --guess (default: the home pose),
which stays in the guess's assembly mode. With --all: every real pose (assembly mode) of the design for
these lengths, by a Study-parameter homotopy (up to 40 for a general 6-6 platform), each with the sign of
det J (which side of the singularities it is on). Lengths outside the design's limits are solved; the pose
then lists the limits it violates.

output (--json keys, SI): solutions [{pose [m, rad], residual [m], det_jacobian_sign, condition_number_2
(null when singular), reachable, violations}], complex_count (null without --all), method
(tracking_newton or study_parameter_homotopy), status; with --all also at_infinity_count,
failed_path_count, path_count; without it iterations.

exit status: 0 a pose was found; 2 bad usage; 3 invalid design file or argument, lengths no pose can
have, no convergence from the guess, or an architecture-singular design.
)";

} // namespace

Command fkCommand() {
    return {
        .name = "fk",
        .synopsis = "DESIGN --lengths L1,...,L6 [--guess x,y,z,rx,ry,rz] [--all] [--json]",
        .summary = "Forward kinematics: the pose (or every assembly mode) with the given leg lengths.",
        .details = kDetails,
        .options = {{.name = "lengths",
                     .value_name = "L1,...,L6",
                     .help = "the six leg lengths, leg 1 to 6 [m]",
                     .required = true},
                    {.name = "guess",
                     .value_name = "x,y,z,rx,ry,rz",
                     .help = "start of the tracking iteration [m, m, m, rad, rad, rad] (default: home pose)"},
                    {.name = "all",
                     .value_name = "",
                     .help = "every real pose, not only the one near --guess"},
                    jsonOption()},
        .run = run,
    };
}

} // namespace stewart::cli
