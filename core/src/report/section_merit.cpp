// The figures of merit at the home pose: |det J'|, κ_2, κ_F, the singular values, the leg lengths.
#include "stewart/kinematics/jacobian.h"
#include "stewart/report/format.h"
#include "stewart/report/sections.h"

#include <cmath>
#include <numbers>

namespace stewart::report {

Section meritSection(const ReportInput& input) {
    const Design& design = input.design;
    Section section;
    PoseEvaluation e;
    evaluatePose(design, design.homePose(), e, ConditionMetric::Both);
    Table merit{.header = {"figure of merit", "value"},
                .caption = "At the home pose (0, 0, h, 0, 0, 0), weighting length w = " +
                           formatNumber(design.weighting_length * 1e3) + " mm"};
    merit.rows.push_back({textCell("|det J'|"), numberCell(std::abs(e.det_weighted_jacobian), 1.0, "")});
    merit.rows.push_back({textCell("condition number κ_2 of J'"), numberCell(e.conditionNumber2(), 1.0, "")});
    merit.rows.push_back({textCell("condition number κ_F of J' (Frobenius)"),
                          numberCell(e.conditionNumberFrobenius(), 1.0, "")});
    std::string sv;
    for (int k = 0; k < 6; ++k)
        sv += (k ? "  " : "") + formatNumber(e.singular ? std::nullopt : std::optional(e.singular_values[k]));
    merit.rows.push_back({textCell("singular values of J'"), textCell(sv)});
    merit.rows.push_back({textCell("reachable (every limit)"), textCell(e.reachable() ? "yes" : "no")});
    section.blocks.push_back(std::move(merit));
    if (e.singular)
        section.blocks.push_back(
            Paragraph{"The home pose is singular (1/κ_F of J' below 1e-10): the condition "
                      "numbers and singular values do not exist there, and no finite leg "
                      "forces produce every wrench."});

    Table legs{.header = {"leg", "length", "base joint angle", "platform joint angle"},
               .caption = "Leg lengths and joint angles at home (limits " +
                          formatNumber(design.limits.leg_length_min * 1e3) + " mm to " +
                          formatNumber(design.limits.leg_length_max * 1e3) + " mm, joint angle ≤ " +
                          formatNumber(design.limits.joint_angle_max * 180 / std::numbers::pi, 4) + " deg)"};
    for (int i = 0; i < 6; ++i)
        legs.rows.push_back({textCell(std::to_string(i + 1)), numberCell(e.legs.lengths[i], 1e3, "mm"),
                             numberCell(e.legs.base_joint_angles[i], 180 / std::numbers::pi, "deg", 5),
                             numberCell(e.legs.platform_joint_angles[i], 180 / std::numbers::pi, "deg", 5)});
    section.blocks.push_back(std::move(legs));
    return section;
}

} // namespace stewart::report
