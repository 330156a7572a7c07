// The plan view of both plates in the style of the study's Figure 1, and the 3D view.
#include "stewart/report/format.h"
#include "stewart/report/sections.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stewart::report {
namespace {

constexpr Colour kBaseColour{31, 90, 180};
constexpr Colour kPlatformColour{200, 60, 30};
constexpr Colour kLegColour{120, 120, 120};
constexpr Colour kInk{40, 40, 40};
constexpr double kDegree = 180.0 / std::numbers::pi;

Figure planFigure(const Design& design) {
    const double size = 400.0, centre = size / 2;
    double extent = 1e-9;
    for (int i = 0; i < 6; ++i)
        extent = std::max({extent, design.base_joints.col(i).head<2>().norm(),
                           design.platform_joints.col(i).head<2>().norm()});
    const double scale = 150.0 / extent; // [pt/m]
    auto px = [&](double x) { return centre + x * scale; };
    auto py = [&](double y) { return centre - y * scale; };
    Figure f{.width = size,
             .height = size,
             .caption =
                 "Plan view at home, seen from above (study's Figure 1): base joints b_i (blue), platform "
                 "joints a_i (red), legs in grey; x to the right, y up."};
    // Axes of B.
    f.shapes.push_back(
        Line{{px(-1.1 * extent), py(0)}, {px(1.1 * extent), py(0)}, {{170, 170, 170}, 0.5, true}});
    f.shapes.push_back(
        Line{{px(0), py(-1.1 * extent)}, {px(0), py(1.1 * extent)}, {{170, 170, 170}, 0.5, true}});
    f.shapes.push_back(Text{{px(1.1 * extent) + 3, py(0) + 3}, "x", 9.0, TextAnchor::Start, kInk});
    f.shapes.push_back(Text{{px(0) + 3, py(1.1 * extent) - 2}, "y", 9.0, TextAnchor::Start, kInk});

    const Pose home = design.homePose();
    const Matrix3 R = home.rotation();
    const bool symmetric = design.kind == GeometryKind::Symmetric;
    if (symmetric) {
        const auto& g = design.symmetric;
        f.shapes.push_back(
            Circle{{px(0), py(0)}, g.base_radius * scale, {kBaseColour, 0.5, true}, std::nullopt});
        f.shapes.push_back(
            Circle{{px(0), py(0)}, g.platform_radius * scale, {kPlatformColour, 0.5, true}, std::nullopt});
        // Radii to a vertex of each triangle, with their dimensions.
        const double vb = std::numbers::pi / 3; // a vertex of the base triangle; the platform's is at 0
        f.shapes.push_back(Line{{px(0), py(0)},
                                {px(g.base_radius * std::cos(vb)), py(g.base_radius * std::sin(vb))},
                                {kBaseColour, 0.8}});
        f.shapes.push_back(Line{{px(0), py(0)}, {px(g.platform_radius), py(0)}, {kPlatformColour, 0.8}});
        f.shapes.push_back(
            Text{{px(0.7 * g.base_radius * std::cos(vb)) - 6, py(0.7 * g.base_radius * std::sin(vb))},
                 "r_b = " + quantity(g.base_radius, Dimension::Length, 5),
                 8.5,
                 TextAnchor::End,
                 kBaseColour});
        f.shapes.push_back(Text{{px(0.4 * g.platform_radius), py(0) + 11},
                                "r_a = " + quantity(g.platform_radius, Dimension::Length, 5),
                                8.5,
                                TextAnchor::Middle,
                                kPlatformColour});
        f.shapes.push_back(Text{{px(g.base_radius * std::cos(vb)) + 22, py(g.base_radius * std::sin(vb)) - 2},
                                "α_b = " + formatNumber(g.base_half_angle * kDegree, 4) + "°",
                                8.5,
                                TextAnchor::Start,
                                kBaseColour});
        f.shapes.push_back(Text{{px(g.platform_radius) + 12, py(0) - 18},
                                "α_a = " + formatNumber(g.platform_half_angle * kDegree, 4) + "°",
                                8.5,
                                TextAnchor::Start,
                                kPlatformColour});
    }
    for (int i = 0; i < 6; ++i) {
        const Vector3 b = design.base_joints.col(i);
        const Vector3 a = R * design.platform_joints.col(i) + home.translation();
        f.shapes.push_back(Line{{px(b.x()), py(b.y())}, {px(a.x()), py(a.y())}, {kLegColour, 1.0}});
    }
    for (int i = 0; i < 6; ++i) {
        const Vector3 b = design.base_joints.col(i);
        const Vector3 a = R * design.platform_joints.col(i) + home.translation();
        f.shapes.push_back(Circle{{px(b.x()), py(b.y())}, 3.0, {kBaseColour, 0.8}, kBaseColour});
        f.shapes.push_back(
            Circle{{px(a.x()), py(a.y())}, 3.0, {kPlatformColour, 1.0}, Colour{255, 255, 255}});
        // Labels pushed outwards along the joint's direction and sideways away from the pair's other joint
        // (b_i with odd i lies clockwise of its vertex, a_i with odd i anticlockwise: the study's γ
        // formulas).
        auto label = [&](const Vector3& p, const std::string& text, const Colour& c, double out,
                         double side) {
            const double r = std::max(1e-12, p.head<2>().norm());
            const double ux = p.x() / r, uy = p.y() / r;
            f.shapes.push_back(Text{{px(p.x()) + out * ux - side * uy, py(p.y()) - out * uy - side * ux + 3},
                                    text,
                                    8.5,
                                    TextAnchor::Middle,
                                    c,
                                    true});
        };
        const double odd = (i + 1) % 2 == 1 ? 1.0 : -1.0;
        label(b, "b" + std::to_string(i + 1), kBaseColour, 13.0, -8.0 * odd);
        label(a, "a" + std::to_string(i + 1), kPlatformColour, -12.0, 8.0 * odd);
    }
    return f;
}

} // namespace

Section planSection(const ReportInput& input) {
    const Design& design = input.design;
    Section section;
    section.blocks.push_back(planFigure(design));
    Table dims{.header = {"dimension", "value"}, .caption = "Dimensions"};
    if (design.kind == GeometryKind::Symmetric) {
        const auto& g = design.symmetric;
        dims.rows.push_back({textCell("base radius r_b"), numberCell(g.base_radius, Dimension::Length)});
        dims.rows.push_back(
            {textCell("platform radius r_a"), numberCell(g.platform_radius, Dimension::Length)});
        dims.rows.push_back(
            {textCell("base half-angle α_b"), numberCell(g.base_half_angle, Dimension::Angle)});
        dims.rows.push_back(
            {textCell("platform half-angle α_a"), numberCell(g.platform_half_angle, Dimension::Angle)});
        dims.rows.push_back({textCell("base pair spacing 2 r_b sin α_b"),
                             numberCell(2 * g.base_radius * std::sin(g.base_half_angle), Dimension::Length)});
        dims.rows.push_back(
            {textCell("platform pair spacing 2 r_a sin α_a"),
             numberCell(2 * g.platform_radius * std::sin(g.platform_half_angle), Dimension::Length)});
    } else {
        section.blocks.push_back(
            Paragraph{"A general design: the joints are given one by one (Design section), so "
                      "there are no radii or half-angles to dimension."});
    }
    dims.rows.push_back({textCell("home height h"), numberCell(design.home_height, Dimension::Length)});
    section.blocks.push_back(std::move(dims));
    section.blocks.push_back(Heading{"3D view"});
    if (!input.options.view_image.png.empty())
        section.blocks.push_back(input.options.view_image);
    else
        section.blocks.push_back(
            Paragraph{"3D view not included: " + (input.options.view_note.empty()
                                                      ? std::string("no renderer was given for it.")
                                                      : input.options.view_note)});
    return section;
}

} // namespace stewart::report
