// stewart-cli dexterity: dexterity index and global conditioning index (docs/workspace.md).
#include "command.h"
#include "options.h"
#include "output.h"

#include "stewart/io/workspace_json.h"

#include <ostream>

namespace stewart::cli {
namespace {

using namespace stewart::workspace;

void printTable(std::ostream& out, const Design& design, const DexterityResult& d, double seconds,
                UnitSystem units) {
    out << "design: " << design.name << "\n";
    out << "region V*: pose ±(" << human(d.half_ranges[0], Dimension::Length, units) << ", "
        << human(d.half_ranges[1], Dimension::Length, units) << ", "
        << human(d.half_ranges[2], Dimension::Length, units) << ", "
        << human(d.half_ranges[3], Dimension::Angle, units) << ", "
        << human(d.half_ranges[4], Dimension::Angle, units) << ", "
        << human(d.half_ranges[5], Dimension::Angle, units) << ")\n";
    const std::string kappa = d.kappa == ConditionKind::Frobenius ? "κ_F (Frobenius)" : "κ_2 (σmax/σmin)";
    out << "condition number: " << kappa << " of J'\n";
    out << "dexterity index 1/mean κ over V*:       " << plain(d.dexterity_index) << " ± "
        << plain(d.dexterity_index_error) << "\n";
    out << "global conditioning index mean 1/κ over "
        << (d.gci_domain == GciDomain::ReachableRegion ? "the reachable part of V*: "
                                                       : "the reachable workspace: ")
        << plain(d.global_conditioning_index) << " ± "
        << (d.global_conditioning_index ? plain(d.global_conditioning_index_error) : "n/a") << "\n";
    out << "reachable fraction of V*: " << plain(d.reachable_fraction) << "\n";
    out << "samples: " << d.samples << " of V*";
    if (d.gci_domain == GciDomain::ReachableWorkspace)
        out << ", " << d.gci_samples << " of the workspace box";
    out << ", " << d.replicas << " replicas, seed " << d.seed
        << (d.converged ? ", converged" : ", NOT converged") << ", " << milliseconds(seconds) << "\n";
}

//! --region dx,dy,dz,drx,dry,drz into `half_ranges`.
void readRegion(OptionReader& read, const std::string& text, Vector6& half_ranges) {
    std::string error;
    const auto region = parseNumberList(text, error);
    if (!region || region->size() != 6) {
        read.invalid("region", "expected six half-ranges dx,dy,dz,drx,dry,drz [m, m, m, rad, rad, rad]");
        return;
    }
    for (size_t k = 0; k < 6; ++k) {
        if ((*region)[k] < 0.0)
            read.invalid("region", "half-range " + std::string(kPoseCoordinateNames[k]) + " must be >= 0");
        half_ranges[static_cast<int>(k)] = (*region)[k];
    }
}

int run(const Invocation& in) {
    const UnitSystem units = in.units;
    const Design& design = in.file.design;
    DexterityOptions options;
    OptionReader read(in.args, in.err);
    readRegion(read, *in.args.value("region"), options.half_ranges);
    read.choice("kappa", options.kappa);
    read.choice("gci-over", options.gci_domain);
    if (!readSamplingOptions(read, design, 1024, options))
        return kExitInvalid;
    const Stopwatch stopwatch;
    const auto result = dexterity(design, options);
    const double seconds = stopwatch.seconds();
    if (!result.ok()) {
        printOptionProblems(in.err, in.design_path, result.problems, "region");
        return kExitInvalid;
    }
    if (in.args.flag("json"))
        in.out << dexterityToJson(*result.value).dump(2) << "\n";
    else
        printTable(in.out, design, *result.value, seconds, units);
    if (!result.value->converged)
        in.err << in.design_path << ": warning: the tolerance was not reached within --max-samples\n";
    return kExitSuccess;
}

//! What `--help` prints after the option list.
constexpr const char* kDetails =
    R"(V* = pose ± (dx, dy, dz, drx, dry, drz) [m, rad]. dexterity index = V* / ∫ κ dV = 1 / mean κ over V*
(Stoughton & Arai, the study's; 0 if V* holds a singular pose). global conditioning index = mean 1/κ
over the reachable part of V* (or, with --gci-over workspace, over the 6D reachable workspace grown
from --pose) (Gosselin & Angeles). κ of J': κ_F = ‖J'‖F ‖J'⁻¹‖F (default, the study's) or κ_2 =
σmax/σmin. Randomised quasi-Monte-Carlo, 16 replicas; the sample count doubles until both standard
errors are below --tolerance times the estimates.

output (--json keys): region {pose, half_ranges}, kappa, dexterity_index, dexterity_index_error,
mean_condition_number, global_conditioning_index, global_conditioning_index_error (standard errors),
gci_domain, reachable_fraction, samples, singular_samples, replicas, seed, tolerance, converged.

exit status: 0 success; 2 bad usage; 3 invalid design file or argument.
)";

} // namespace

Command dexterityCommand() {
    return {
        .name = "dexterity",
        .synopsis = "DESIGN --region dx,dy,dz,drx,dry,drz [--pose x,y,z,rx,ry,rz] [--tolerance T] [--json]",
        .summary = "Dexterity index over a central region V* and global conditioning index (mean 1/κ) over "
                   "the reachable workspace.",
        .details = kDetails,
        .options = {{.name = "region",
                     .value_name = "dx,dy,dz,drx,dry,drz",
                     .help = "half-ranges of V* about --pose [m, m, m, rad, rad, rad]",
                     .required = true},
                    poseOption(),
                    {"kappa", "frobenius|2", "the condition number κ (default frobenius)"},
                    {"gci-over", "region|workspace",
                     "where the GCI is averaged (default region: reachable part of V*)"},
                    toleranceOption(),
                    {"seed", "N", "seed of the random shifts (default 1)"},
                    {"max-samples", "N", "stop doubling the sample count here (default 4194304)"},
                    threadsOption(),
                    jsonOption()},
        .run = run,
    };
}

} // namespace stewart::cli
