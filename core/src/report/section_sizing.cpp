// Requirements and actuator sizing in the style of the study's Table 1 (statics/sizing.h).
#include "stewart/report/format.h"
#include "stewart/report/sections.h"
#include "stewart/statics/sizing.h"

#include <numbers>
#include <utility>
#include <vector>

namespace stewart::report {

Section sizingSection(const ReportInput& input) {
    const Design& design = input.design;
    Section section;
    const auto& q = design.requirements;
    const auto& p = design.payload;
    // The study's Table 1 in the report's units: lengths from the unit table (support/units.h, mm as in every
    // other section), the angular travel in the parameter table's mrad (as the Design section shows it).
    Table table1{.header = {"quantity", "value"}, .caption = "Design parameters (study's Table 1)"};
    table1.rows.push_back({textCell("payload mass m"), numberCell(p.mass, Dimension::Mass)});
    table1.rows.push_back({textCell("moment of inertia I (largest principal)"),
                           numberCell(p.inertia.maxCoeff(), Dimension::Inertia)});
    table1.rows.push_back(
        {textCell("linear travel Δx_pp"), numberCell(q.linear_travel_pp, Dimension::SmallLength)});
    table1.rows.push_back({textCell("angular travel Δφ_pp"), numberCell(q.angular_travel_pp, 1e3, "mrad")});
    table1.rows.push_back({textCell("bandwidth f"), numberCell(q.bandwidth, Dimension::Frequency)});
    if (design.kind == GeometryKind::Symmetric) {
        table1.rows.push_back({textCell("radius of top platform r_a"),
                               numberCell(design.symmetric.platform_radius, Dimension::Length)});
        table1.rows.push_back({textCell("radius of bottom platform r_b"),
                               numberCell(design.symmetric.base_radius, Dimension::Length)});
    }
    table1.rows.push_back(
        {textCell("height of platform h"), numberCell(design.home_height, Dimension::Length)});
    section.blocks.push_back(std::move(table1));

    const SizingReport r = sizeActuators(design, design.homePose());
    const auto figureRow = [&r](SizingFigure figure) {
        const SizingFigureSpec& spec = sizingFigureSpec(figure);
        return std::vector<Cell>{textCell(std::string(spec.phrase)),
                                 numberCell(sizingFigureValue(figure, r), spec.dimension)};
    };
    Table need{.header = {"requirement", "value"}, .caption = "Net wrench the payload requires"};
    for (SizingFigure f :
         {SizingFigure::NetForcePeak, SizingFigure::NetTorquePeak, SizingFigure::TorqueToForceRatio})
        need.rows.push_back(figureRow(f));
    section.blocks.push_back(std::move(need));

    Table force{.header = {"peak actuator force", "box model", "ball model"},
                .caption = "Peak force of one actuator at home, u = J⁻ᵀ [F; N]"};
    for (const auto& [box, ball] : {std::pair{SizingFigure::ForceBox, SizingFigure::ForceBall},
                                    std::pair{SizingFigure::TorqueBox, SizingFigure::TorqueBall},
                                    std::pair{SizingFigure::CombinedBox, SizingFigure::CombinedBall}}) {
        std::vector<Cell> row = figureRow(box);
        row.push_back(numberCell(sizingFigureValue(ball, r), sizingFigureSpec(ball).dimension));
        force.rows.push_back(std::move(row));
    }
    section.blocks.push_back(std::move(force));
    if (!r.actuator_force_peak)
        section.blocks.push_back(
            Paragraph{"The home pose is singular: no finite leg forces produce every wrench, "
                      "so the actuator forces do not exist."});
    Table motion{.header = {"quantity", "value"}, .caption = "Stroke and speed"};
    for (SizingFigure f :
         {SizingFigure::PlatformRadiusForTorque, SizingFigure::LegStroke, SizingFigure::LegSpeedPeak})
        motion.rows.push_back(figureRow(f));
    section.blocks.push_back(std::move(motion));
    section.blocks.push_back(Paragraph{"Box model: every wrench component at its peak at once (the study's); "
                                       "ball model: a force or torque of "
                                       "bounded magnitude in any direction."});
    return section;
}

} // namespace stewart::report
