// stewart-cli workspace: volume of the reachable workspace (docs/workspace.md).
#include "command.h"
#include "options.h"
#include "output.h"

#include "stewart/io/workspace_json.h"

#include <ostream>

namespace stewart::cli {
namespace {

using namespace stewart::workspace;

void printTable(std::ostream& out, const Design& design, const WorkspaceVolume& v, double seconds,
                UnitSystem units) {
    const bool position = v.kind == WorkspaceKind::Position;
    out << "design: " << design.name << "\n";
    out << "workspace: " << workspaceKindName(v.kind)
        << (position                               ? " (positions at the orientation of the pose)"
            : v.kind == WorkspaceKind::Orientation ? " (orientations rx, ry, rz at the position of the pose)"
                                                   : " (6D)")
        << "\n";
    const std::string unit(workspaceVolumeUnit(v.kind));
    out << "volume: " << humanSi(v.volume, unit, units) << " ± " << humanSi(v.volume_error, unit, units)
        << " (standard error)\n";
    const auto coords = workspaceCoordinates(v.kind);
    out << "extent of the workspace (to " << v.extent_tolerance << " m or rad in each coordinate):\n";
    for (size_t k = 0; k < coords.size(); ++k) {
        const bool metres = coords[k] < 3;
        out << "  " << kPoseCoordinateNames[static_cast<size_t>(coords[k])] << ": "
            << human(v.extent.minimum[k], metres ? Dimension::Length : Dimension::Angle, units) << " to "
            << human(v.extent.maximum[k], metres ? Dimension::Length : Dimension::Angle, units) << "\n";
    }
    out << "singular fraction of the reachable samples: " << plain(v.singular_fraction) << "\n";
    out << "samples: " << v.samples << " (" << v.reachable_samples << " reachable), " << v.replicas
        << " replicas, seed " << v.seed << (v.converged ? ", converged" : ", NOT converged") << ", "
        << milliseconds(seconds) << "\n";
}

int run(const Invocation& in) {
    const Design& design = in.file.design;
    WorkspaceOptions options;
    OptionReader read(in.args, in.err);
    read.choice("kind", options.kind);
    if (!readSamplingOptions(read, design, 16384, options))
        return kExitInvalid;
    const Stopwatch stopwatch;
    const auto result = reachableWorkspace(design, options);
    const double seconds = stopwatch.seconds();
    if (!result.ok()) {
        printOptionProblems(in.err, in.design_path, result.problems, "pose");
        return kExitInvalid;
    }
    if (in.args.flag("json"))
        in.out << workspaceToJson(*result.value).dump(2) << "\n";
    else
        printTable(in.out, design, *result.value, seconds, in.units);
    if (!result.value->converged)
        in.err << in.design_path
               << ": warning: the volume did not reach the tolerance within --max-samples\n";
    return kExitSuccess;
}

//! What `--help` prints after the option list.
constexpr const char* kDetails =
    R"(Reachable: within the design's limits (leg lengths, joint angles, leg-leg interference with
limits.leg_diameter). Singular poses inside are counted (singular_fraction), not cut out. The box is
grown from --pose (which must be reachable) until no sample on its faces is reachable; the volume is
the box volume times the reachable fraction of randomised quasi-Monte-Carlo samples (16 replicas);
the sample count doubles until the standard error is below --tolerance times the volume.
--kind orientation measures volume in the coordinates (rx, ry, rz) [rad³]; full is the 6D workspace.

output (--json keys, SI): kind, pose, volume [m^3, rad^3 or m^3 rad^3], volume_unit, volume_error
(standard error), extent {coordinates, minimum, maximum} of the workspace (each coordinate's
extreme over the reachable set, maximised locally from the outermost sample to extent_tolerance),
extent_tolerance, bounding_box {coordinates, minimum, maximum} of the reachable samples, sampling_box, singular_fraction, singular_fraction_error, samples, reachable_samples,
singular_samples, evaluations, replicas, seed, tolerance, converged, cancelled.

exit status: 0 success; 2 bad usage; 3 invalid design file or argument, or an unreachable --pose.
)";

} // namespace

Command workspaceCommand() {
    return {
        .name = "workspace",
        .synopsis = "DESIGN --kind position|orientation [--pose x,y,z,rx,ry,rz] [--tolerance T] [--json]",
        .summary =
            "Volume of the reachable workspace: positions at a fixed orientation, or orientations at a fixed "
            "position.",
        .details = kDetails,
        .options = {{.name = "kind",
                     .value_name = "position|orientation",
                     .help = "which workspace (also: full, the 6D workspace)",
                     .required = true},
                    poseOption(),
                    toleranceOption(),
                    {"seed", "N",
                     "seed of the random shifts (default 1; the same seed gives the same result)"},
                    {"max-samples", "N", "stop doubling the sample count here (default 8388608)"},
                    threadsOption(),
                    jsonOption()},
        .run = run,
    };
}

} // namespace stewart::cli
