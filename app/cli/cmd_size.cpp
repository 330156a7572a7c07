// stewart-cli size: the study's requirements and actuator sizing (section 1, Table 1).
#include "command.h"
#include "options.h"
#include "output.h"

#include "stewart/io/analysis_json.h"

#include <algorithm>
#include <ostream>
#include <string_view>
#include <utility>

namespace stewart::cli {
namespace {

//! Characters of UTF-8 `text` (its width in a terminal for the phrases of kSizingFigures).
size_t width(std::string_view text) {
    return static_cast<size_t>(std::count_if(
        text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

//! `text` padded with spaces to `columns` characters (at least one space after it).
std::string padded(std::string text, size_t columns) {
    const size_t w = width(text);
    text.append(w < columns ? columns - w : 1, ' ');
    return text;
}

//! One figure of `r` in its unit: the phrase and a colon padded to `columns`, then the value.
std::string line(SizingFigure figure, const SizingReport& r, UnitSystem units, size_t columns) {
    const SizingFigureSpec& spec = sizingFigureSpec(figure);
    return padded(std::string(spec.phrase) + ":", columns) +
           human(sizingFigureValue(figure, r), spec.dimension, units) + "\n";
}

void printTable(std::ostream& out, const Design& design, const SizingReport& r, UnitSystem units) {
    out << "design: " << design.name << "\n\nrequirements\n";
    for (SizingFigure f :
         {SizingFigure::NetForcePeak, SizingFigure::NetTorquePeak, SizingFigure::TorqueToForceRatio})
        out << "  " << line(f, r, units, 41);
    out << "\npeak actuator force            box model      ball model\n";
    for (const auto& [box, ball] : {std::pair{SizingFigure::ForceBox, SizingFigure::ForceBall},
                                    std::pair{SizingFigure::TorqueBox, SizingFigure::TorqueBall},
                                    std::pair{SizingFigure::CombinedBox, SizingFigure::CombinedBall}}) {
        const auto& spec = sizingFigureSpec(box);
        out << "  " << padded(std::string(spec.phrase), 29)
            << padded(human(sizingFigureValue(box, r), spec.dimension, units), 15)
            << human(sizingFigureValue(ball, r), sizingFigureSpec(ball).dimension, units) << "\n";
    }
    if (!r.actuator_force_peak)
        out << "  (singular pose: no finite leg forces produce every wrench)\n";
    out << "\n";
    for (SizingFigure f :
         {SizingFigure::PlatformRadiusForTorque, SizingFigure::LegStroke, SizingFigure::LegSpeedPeak})
        out << line(f, r, units, 50);
}

int run(const Invocation& in) {
    const UnitSystem units = in.units;
    const Design& design = in.file.design;
    OptionReader read(in.args, in.err);
    const auto pose = read.pose(design);
    if (!pose)
        return kExitInvalid;
    const SizingReport report = sizeActuators(design, *pose);
    if (in.args.flag("json"))
        in.out << sizingToJson(report).dump(2) << "\n";
    else
        printTable(in.out, design, report, units);
    if (!report.actuator_force_peak) {
        in.err << in.design_path << ": singular pose: actuator forces do not exist\n";
        return kExitInvalid;
    }
    return kExitSuccess;
}

//! What `--help` prints after the option list.
constexpr const char* kDetails =
    R"(output (--json keys, SI): net_force_peak [N], net_torque_peak [N m], net_torque_peak_axes [N m],
torque_to_force_ratio [m], actuator_force_peak {force_box, force_ball, torque_box, torque_ball,
combined_box, combined_ball} [N] (null at a singular pose), platform_radius_for_torque [m],
leg_stroke [m], leg_speed_peak [m/s].
box: every wrench component at its peak at once (the study's model); ball: a force or torque of bounded
magnitude in any direction; combined: force and torque requirements at once.

exit status: 0 success; 2 bad usage; 3 invalid design file or argument, or a singular pose.
)";

} // namespace

Command sizeCommand() {
    return {
        .name = "size",
        .synopsis = "DESIGN [--pose x,y,z,rx,ry,rz] [--json]",
        .summary = "Requirements and actuator sizing: net force and torque, peak actuator force, leg stroke "
                   "and speed.",
        .details = kDetails,
        .options = {poseOption(), jsonOption()},
        .run = run,
    };
}

} // namespace stewart::cli
