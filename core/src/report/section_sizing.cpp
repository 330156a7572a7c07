// Requirements and actuator sizing in the style of the study's Table 1 (statics/sizing.h).
#include "stewart/report/format.h"
#include "stewart/report/sections.h"
#include "stewart/statics/sizing.h"

#include <numbers>

namespace stewart::report {

Section sizingSection(const ReportInput& input) {
    const Design& design = input.design;
    Section section;
    const auto& q = design.requirements;
    const auto& p = design.payload;
    Table table1{.header = {"quantity", "value"}, .caption = "Design parameters (study's Table 1)"};
    table1.rows.push_back({textCell("payload mass m"), numberCell(p.mass, 1.0, "kg")});
    table1.rows.push_back({textCell("moment of inertia I (largest principal)"),
                           numberCell(p.inertia.maxCoeff(), 1.0, "kg m²")});
    table1.rows.push_back({textCell("linear travel Δx_pp"), numberCell(q.linear_travel_pp, 1e6, "µm")});
    table1.rows.push_back({textCell("angular travel Δφ_pp"), numberCell(q.angular_travel_pp, 1e3, "mrad")});
    table1.rows.push_back({textCell("bandwidth f"), numberCell(q.bandwidth, 1.0, "Hz")});
    if (design.kind == GeometryKind::Symmetric) {
        table1.rows.push_back({textCell("radius of top platform r_a"),
                               numberCell(design.symmetric.platform_radius, 1e2, "cm")});
        table1.rows.push_back(
            {textCell("radius of bottom platform r_b"), numberCell(design.symmetric.base_radius, 1e2, "cm")});
    }
    table1.rows.push_back({textCell("height of platform h"), numberCell(design.home_height, 1e2, "cm")});
    section.blocks.push_back(std::move(table1));

    const SizingReport r = sizeActuators(design, design.homePose());
    Table need{.header = {"requirement", "value"}, .caption = "Net wrench the payload requires"};
    need.rows.push_back(
        {textCell("net force (peak) ½ m Δx_pp (2πf)²"), numberCell(r.requirement.net_force_peak, 1.0, "N")});
    need.rows.push_back({textCell("net torque (peak) ½ I Δφ_pp (2πf)²"),
                         numberCell(r.requirement.net_torque_peak, 1.0, "N m")});
    need.rows.push_back({textCell("torque / force (first guess for w)"),
                         numberCell(r.requirement.torque_to_force_ratio, 1e3, "mm")});
    section.blocks.push_back(std::move(need));

    const auto& a = r.actuator_force_peak;
    Table force{.header = {"peak actuator force", "box model", "ball model"},
                .caption = "Peak force of one actuator at home, u = J⁻ᵀ [F; N]"};
    auto row = [&](const char* label, auto box, auto ball) {
        force.rows.push_back({textCell(label),
                              numberCell(a ? std::optional(box(*a)) : std::nullopt, 1.0, "N"),
                              numberCell(a ? std::optional(ball(*a)) : std::nullopt, 1.0, "N")});
    };
    row(
        "force requirement", [](const ActuatorForcePeak& x) { return x.force_box; },
        [](const ActuatorForcePeak& x) { return x.force_ball; });
    row(
        "torque requirement", [](const ActuatorForcePeak& x) { return x.torque_box; },
        [](const ActuatorForcePeak& x) { return x.torque_ball; });
    row(
        "both at once", [](const ActuatorForcePeak& x) { return x.combined_box; },
        [](const ActuatorForcePeak& x) { return x.combined_ball; });
    section.blocks.push_back(std::move(force));
    if (!a)
        section.blocks.push_back(
            Paragraph{"The home pose is singular: no finite leg forces produce every wrench, "
                      "so the actuator forces do not exist."});
    Table motion{.header = {"quantity", "value"}, .caption = "Stroke and speed"};
    motion.rows.push_back({textCell("platform radius for the torque requirement (box)"),
                           numberCell(r.platform_radius_for_torque, 1e3, "mm")});
    motion.rows.push_back({textCell("leg stroke over the travel box"), numberCell(r.leg_stroke, 1e6, "µm")});
    motion.rows.push_back(
        {textCell("peak leg speed at the bandwidth"), numberCell(r.leg_speed_peak, 1e3, "mm/s")});
    section.blocks.push_back(std::move(motion));
    section.blocks.push_back(Paragraph{"Box model: every wrench component at its peak at once (the study's); "
                                       "ball model: a force or torque of "
                                       "bounded magnitude in any direction."});
    return section;
}

} // namespace stewart::report
