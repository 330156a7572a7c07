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
                           quantity(design.weighting_length, Dimension::Length)};
    merit.rows.push_back(
        {textCell("|det J'|"), numberCell(std::abs(e.det_weighted_jacobian), Dimension::Dimensionless)});
    merit.rows.push_back(
        {textCell("condition number κ_2 of J'"), numberCell(e.conditionNumber2(), Dimension::Dimensionless)});
    merit.rows.push_back({textCell("condition number κ_F of J' (Frobenius)"),
                          numberCell(e.conditionNumberFrobenius(), Dimension::Dimensionless)});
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
                          quantity(design.limits.leg_length_min, Dimension::Length) + " to " +
                          quantity(design.limits.leg_length_max, Dimension::Length) + ", joint angle ≤ " +
                          quantity(design.limits.joint_angle_max, Dimension::Angle, 4) + ")"};
    for (int i = 0; i < 6; ++i)
        legs.rows.push_back({textCell(std::to_string(i + 1)),
                             numberCell(e.legs.lengths[i], Dimension::Length),
                             numberCell(e.legs.base_joint_angles[i], Dimension::Angle, 5),
                             numberCell(e.legs.platform_joint_angles[i], Dimension::Angle, 5)});
    section.blocks.push_back(std::move(legs));
    return section;
}

} // namespace stewart::report
