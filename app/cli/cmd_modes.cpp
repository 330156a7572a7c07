// stewart-cli modes: the linearised open-loop modes and the closed-loop poles at one pose.
#include "command.h"
#include "dynamics_output.h"
#include "options.h"
#include "output.h"

#include "stewart/control/control_json.h"
#include "stewart/control/response.h"

#include <iomanip>
#include <ostream>

namespace stewart::cli {
namespace {

int run(const Invocation& in) {
    const UnitSystem units = in.units;
    const Design& design = in.file.design;
    OptionReader read(in.args, in.err);
    const auto pose = read.pose(design);
    if (!pose)
        return kExitInvalid;
    const std::optional<dynamics::LinearModel> linear = linearModelAt(in, *pose);
    if (!linear)
        return kExitInvalid;
    const dynamics::LinearModel& model = *linear;
    const dynamics::Modes modes = dynamics::naturalModes(model);
    const auto poles = control::closedLoopPoles(design, model);
    if (in.args.flag("json")) {
        in.out << control::modesToJson(*pose, model, modes, poles).dump(2) << "\n";
        return kExitSuccess;
    }
    in.out << "design: " << design.name << "\n";
    in.out << "open-loop modes (struts' springs and dampers, no control):\n";
    in.out << "mode  frequency      damping   shape (x y z [µm], rx ry rz [µrad], largest component 1 µm or "
              "1 µrad)\n";
    for (int k = 0; k < 6; ++k) {
        in.out << std::left << std::setw(6) << k + 1 << std::setw(15)
               << human(modes.frequencies[k], Dimension::Frequency, units) << std::setw(10)
               << plain(modes.damping_ratios[k], 3) << std::right;
        for (int a = 0; a < 6; ++a)
            in.out << std::setw(9) << std::fixed << std::setprecision(3) << modes.shapes(a, k);
        in.out << std::defaultfloat << "\n";
    }
    in.out << "\nclosed-loop poles (" << enumName(design.control.kind) << ", "
           << (design.control.sample_rate > 0
                   ? "digital at " + human(design.control.sample_rate, Dimension::Frequency, units) +
                         " as its analog prototype with a Padé delay"
                   : std::string("analog"))
           << "):\nfrequency      damping\n";
    for (const auto& pole : poles)
        in.out << std::left << std::setw(15) << human(pole.frequency, Dimension::Frequency, units)
               << plain(pole.damping_ratio, 4) << "\n";
    return kExitSuccess;
}

constexpr const char* kDetails =
    R"(output (--json keys): pose, frequencies (the six undamped natural frequencies, ascending [Hz]),
damping_ratios (modal), mode_shapes (one row per mode, a twist [m, rad] scaled so its largest component is 1),
mass_matrix, stiffness_matrix (K = Jᵀ diag(k) J + geometric stiffness of the preload), geometric_stiffness,
damping_matrix, closed_loop_poles [{frequency [Hz], damping_ratio}] (one per complex pair).

exit status: 0 success; 2 bad usage; 3 invalid design file or --pose (singular).
)";

} // namespace

Command modesCommand() {
    return {
        .name = "modes",
        .synopsis = "DESIGN [--pose x,y,z,rx,ry,rz] [--json]",
        .summary = "Natural frequencies, damping ratios and mode shapes at a pose (default: home), and the "
                   "closed-loop poles with the controller.",
        .details = kDetails,
        .options = {poseOption(), jsonOption()},
        .run = run,
    };
}

} // namespace stewart::cli
