// stewart-cli analyze: one pose of a design.
#include "command.h"
#include "options.h"
#include "output.h"

#include "stewart/io/analysis_json.h"

#include <iomanip>
#include <numbers>
#include <ostream>

namespace stewart::cli {
namespace {

//! True for the joint-angle limits (values in rad), false for lengths (m).
bool angleLimit(LimitKind kind) {
    return kind == LimitKind::BaseJointAngle || kind == LimitKind::PlatformJointAngle;
}

void printTable(std::ostream& out, const Design& design, const Pose& pose, const PoseEvaluation& e,
                const std::vector<Violation>& violations, UnitSystem units) {
    out << "design: " << design.name << "\n";
    out << "pose: x " << human(pose.x, Dimension::Length, units) << ", y "
        << human(pose.y, Dimension::Length, units) << ", z " << human(pose.z, Dimension::Length, units)
        << ", rx " << human(pose.rx, Dimension::Angle, units) << ", ry "
        << human(pose.ry, Dimension::Angle, units) << ", rz " << human(pose.rz, Dimension::Angle, units)
        << "\n\n";
    out << "leg  length         base angle   platform angle\n";
    for (int i = 0; i < kLegCount; ++i)
        out << std::left << std::setw(5) << i + 1 << std::setw(15)
            << human(e.legs.lengths[i], Dimension::Length, units, 8) << std::setw(13)
            << human(e.legs.base_joint_angles[i], Dimension::Angle, units, 5)
            << human(e.legs.platform_joint_angles[i], Dimension::Angle, units, 5) << "\n";
    out << "\nJacobian J (rows: legs 1-6; columns: x y z [1], rx ry rz [m]):\n";
    out << std::right;
    for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c)
            out << std::setw(13) << std::setprecision(6) << e.jacobian(r, c);
        out << "\n";
    }
    out << "\nweighting length w:          " << human(design.weighting_length, Dimension::Length, units)
        << "\n";
    out << "|det J'|:                     " << plain(std::abs(e.det_weighted_jacobian)) << "\n";
    out << "condition number (2-norm):    "
        << (e.singular ? std::string("none (singular pose)") : plain(e.conditionNumber2())) << "\n";
    out << "condition number (Frobenius): "
        << (e.singular ? std::string("none (singular pose)") : plain(e.conditionNumberFrobenius())) << "\n";
    out << "singular values of J':       ";
    for (int k = 0; k < 6; ++k)
        out << " " << std::setprecision(6) << e.singular_values[k];
    out << "\nreachable:                    " << (violations.empty() ? "yes" : "no") << "\n";
    for (const auto& v : violations) {
        const bool angle = v.kind == LimitKind::BaseJointAngle || v.kind == LimitKind::PlatformJointAngle;
        if (v.kind == LimitKind::LegInterference) {
            out << "  legs " << v.leg << " and " << v.other_leg << ": "
                << human(v.value, Dimension::Length, units) << " apart, closer than leg_diameter "
                << human(v.bound, Dimension::Length, units) << "\n";
            continue;
        }
        out << "  leg " << v.leg << ": " << limitName(v.kind);
        if (!limitSide(v.kind).empty())
            out << " (" << limitSide(v.kind) << " joint)";
        out << " "
            << (angle ? human(v.value, Dimension::Angle, units) : human(v.value, Dimension::Length, units))
            << " vs "
            << (angle ? human(v.bound, Dimension::Angle, units) : human(v.bound, Dimension::Length, units))
            << "\n";
    }
}

int run(const Invocation& in) {
    const UnitSystem units = in.units;
    const Design& design = in.file.design;
    OptionReader read(in.args, in.err);
    const auto pose = read.pose(design);
    if (!pose)
        return kExitInvalid;

    PoseEvaluation e;
    evaluatePose(design, *pose, e, ConditionMetric::Both);
    std::vector<Violation> violations;
    collectViolations(design, e.legs, violations);

    if (in.args.flag("json"))
        in.out << analysisToJson(design, *pose, e, violations).dump(2) << "\n";
    else
        printTable(in.out, design, *pose, e, violations, units);

    int status = kExitSuccess;
    for (const auto& v : violations) {
        status = kExitInvalid;
        if (v.kind == LimitKind::LegInterference) {
            in.err << in.design_path << ": --pose: not reachable: legs " << v.leg << " and " << v.other_leg
                   << " are " << humanSi(v.value, "m", units, 10)
                   << " apart, closer than limits.leg_diameter " << humanSi(v.bound, "m", units, 10) << "\n";
            continue;
        }
        in.err << in.design_path << ": --pose: not reachable: leg " << v.leg << " " << limitName(v.kind)
               << (limitSide(v.kind).empty() ? "" : " (" + std::string(limitSide(v.kind)) + " joint)") << ": "
               << humanSi(v.value, angleLimit(v.kind) ? "rad" : "m", units, 10) << " beyond the bound "
               << humanSi(v.bound, angleLimit(v.kind) ? "rad" : "m", units, 10) << "\n";
    }
    if (e.singular) {
        in.err
            << in.design_path
            << ": --pose: singular pose: J' is not invertible (1/κ_F below 1e-10); condition numbers do not "
               "exist\n";
        status = kExitInvalid;
    }
    return status;
}

//! What `--help` prints after the option list.
constexpr const char* kDetails =
    R"(output (--json keys): pose, leg_lengths [m], leg_vectors [m], unit_vectors, base_joint_angles and
platform_joint_angles [rad], jacobian, weighted_jacobian (arrays of rows), weighting_length [m],
det_weighted_jacobian (|det J'|), singular_values (of J'), condition_number_2 (σmax/σmin of J'),
condition_number_frobenius (‖J'‖F ‖J'⁻¹‖F), singular, reachable, violations [{leg, limit, joint, value,
bound, excess}] (limit leg_diameter: two legs closer than limits.leg_diameter, with other_leg and value
their distance [m]). A value that does not exist (κ at a singular pose) is null.

exit status: 0 reachable, non-singular pose; 2 bad usage; 3 invalid design file or --pose, or a pose that
is not reachable or singular (the analysis is still printed; stderr names each violated limit).
)";

} // namespace

Command analyzeCommand() {
    return {
        .name = "analyze",
        .synopsis = "DESIGN [--pose x,y,z,rx,ry,rz] [--json]",
        .summary =
            "Analyse one pose (default: home): leg lengths, J, J', |det J'|, both condition numbers, limit "
            "violations.",
        .details = kDetails,
        .options = {poseOption(), jsonOption()},
        .run = run,
    };
}

} // namespace stewart::cli
