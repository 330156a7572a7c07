// The plan view of both plates in the style of the study's Figure 1, and the 3D view.
#include "stewart/report/format.h"
#include "stewart/report/sections.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <vector>

namespace stewart::report {
namespace {

constexpr Colour kBaseColour{31, 90, 180};
constexpr Colour kPlatformColour{200, 60, 30};
constexpr Colour kLegColour{120, 120, 120};
constexpr Colour kInk{40, 40, 40};
constexpr double kDegree = 180.0 / std::numbers::pi;

// --- Labels that do not overlap --------------------------------------------------------------------
// A label's box is approximated from its font size and character count (the report's fonts, DejaVu Sans
// and Qt's default sans, average below 0.6 em per character; kCharWidth adds a margin). Each label is put
// at the first of its candidate positions whose box meets no label placed before it and no joint marker.

constexpr double kCharWidth = 0.62; //!< a character's width [em]
constexpr double kGap = 1.0;        //!< space kept around each box [pt]

struct Box {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0; //!< [pt], y down
};

bool intersects(const Box& a, const Box& b) {
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

//! Characters of UTF-8 `text` (continuation bytes not counted).
double characters(const std::string& text) {
    return static_cast<double>(std::count_if(
        text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

//! The box of `t` with the gap around it: the baseline at position.y, ascent 0.8 em, descent 0.25 em.
Box textBox(const Text& t) {
    const double w = kCharWidth * t.size * characters(t.text);
    const double x0 = t.anchor == TextAnchor::Start    ? t.position.x
                      : t.anchor == TextAnchor::Middle ? t.position.x - w / 2
                                                       : t.position.x - w;
    return {x0 - kGap, t.position.y - 0.8 * t.size - kGap, x0 + w + kGap,
            t.position.y + 0.25 * t.size + kGap};
}

class LabelPlacer {
public:
    void block(const Box& b) { m_taken.push_back(b); }
    //! `t` at the first of `positions` whose box meets nothing placed (else at the one that meets the
    //! fewest), its box then taken.
    Text place(Text t, const std::vector<Point>& positions) {
        size_t best_hits = std::numeric_limits<size_t>::max();
        Point best = t.position;
        for (const Point& p : positions) {
            t.position = p;
            const Box b = textBox(t);
            const auto hits = static_cast<size_t>(std::count_if(
                m_taken.begin(), m_taken.end(), [&](const Box& other) { return intersects(b, other); }));
            if (hits < best_hits) {
                best_hits = hits;
                best = p;
            }
            if (hits == 0)
                break;
        }
        t.position = best;
        m_taken.push_back(textBox(t));
        return t;
    }

private:
    std::vector<Box> m_taken;
};

//! `first`, then points around `centre` at the radii `radii` [pt], 16 directions each, starting from the
//! direction of `first`.
std::vector<Point> around(const Point& first, const Point& centre, std::initializer_list<double> radii) {
    std::vector<Point> out{first};
    const double start = std::atan2(first.y - centre.y, first.x - centre.x);
    for (const double r : radii)
        for (int k = 0; k < 16; ++k) {
            // Alternate sides of the preferred direction: 0, +1, −1, +2, −2, ...
            const int step = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);
            const double angle = start + step * std::numbers::pi / 8;
            out.push_back({centre.x + r * std::cos(angle), centre.y + r * std::sin(angle)});
        }
    return out;
}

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
    LabelPlacer labels;
    // The joints' markers are obstacles for every label.
    const Pose home = design.homePose();
    const Matrix3 R = home.rotation();
    std::array<Point, 6> base_at{}, platform_at{};
    for (int i = 0; i < 6; ++i) {
        const Vector3 b = design.base_joints.col(i);
        const Vector3 a = R * design.platform_joints.col(i) + home.translation();
        base_at[static_cast<size_t>(i)] = {px(b.x()), py(b.y())};
        platform_at[static_cast<size_t>(i)] = {px(a.x()), py(a.y())};
    }
    for (const auto* joints : {&base_at, &platform_at})
        for (const Point& p : *joints)
            labels.block({p.x - 4, p.y - 4, p.x + 4, p.y + 4});
    std::vector<Text> texts;
    // Joint labels first (their places are the tightest), pushed outwards along the joint's direction and
    // sideways away from the pair's other joint (b_i with odd i lies clockwise of its vertex, a_i with odd i
    // anticlockwise: the study's γ formulas); the other candidates circle the joint.
    for (int i = 0; i < 6; ++i) {
        const double odd = (i + 1) % 2 == 1 ? 1.0 : -1.0;
        auto label = [&](const Vector3& p, const Point& at, const std::string& text, const Colour& c,
                         double out, double side) {
            const double r = std::max(1e-12, p.head<2>().norm());
            const double ux = p.x() / r, uy = p.y() / r;
            const Point first{at.x + out * ux - side * uy, at.y - out * uy - side * ux + 3};
            const Point joint{at.x, at.y + 3};
            texts.push_back(labels.place(Text{first, text, 8.5, TextAnchor::Middle, c, true},
                                         around(first, joint, {11.0, 15.0, 20.0, 26.0})));
        };
        const Vector3 b = design.base_joints.col(i);
        const Vector3 a = R * design.platform_joints.col(i) + home.translation();
        label(b, base_at[static_cast<size_t>(i)], "b" + std::to_string(i + 1), kBaseColour, 13.0, -8.0 * odd);
        label(a, platform_at[static_cast<size_t>(i)], "a" + std::to_string(i + 1), kPlatformColour, -12.0,
              8.0 * odd);
    }
    auto free = [&](const Text& t, std::initializer_list<double> radii) {
        texts.push_back(labels.place(t, around(t.position, t.position, radii)));
    };
    free(Text{{px(1.1 * extent) + 3, py(0) + 3}, "x", 9.0, TextAnchor::Start, kInk}, {6.0, 12.0});
    free(Text{{px(0) + 3, py(1.1 * extent) - 2}, "y", 9.0, TextAnchor::Start, kInk}, {6.0, 12.0});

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
        const std::initializer_list<double> radii{8.0, 14.0, 20.0, 28.0, 36.0};
        free(Text{{px(0.7 * g.base_radius * std::cos(vb)) - 6, py(0.7 * g.base_radius * std::sin(vb))},
                  "r_b = " + quantity(g.base_radius, Dimension::Length, 5),
                  8.5,
                  TextAnchor::End,
                  kBaseColour},
             radii);
        free(Text{{px(0.45 * g.platform_radius), py(0) + 11},
                  "r_a = " + quantity(g.platform_radius, Dimension::Length, 5),
                  8.5,
                  TextAnchor::Middle,
                  kPlatformColour},
             radii);
        free(Text{{px(g.base_radius * std::cos(vb)) + 22, py(g.base_radius * std::sin(vb)) - 2},
                  "α_b = " + formatNumber(g.base_half_angle * kDegree, 4) + "°",
                  8.5,
                  TextAnchor::Start,
                  kBaseColour},
             radii);
        free(Text{{px(g.platform_radius) + 12, py(0) - 18},
                  "α_a = " + formatNumber(g.platform_half_angle * kDegree, 4) + "°",
                  8.5,
                  TextAnchor::Start,
                  kPlatformColour},
             radii);
    }
    for (int i = 0; i < 6; ++i)
        f.shapes.push_back(
            Line{base_at[static_cast<size_t>(i)], platform_at[static_cast<size_t>(i)], {kLegColour, 1.0}});
    for (int i = 0; i < 6; ++i) {
        f.shapes.push_back(Circle{base_at[static_cast<size_t>(i)], 3.0, {kBaseColour, 0.8}, kBaseColour});
        f.shapes.push_back(
            Circle{platform_at[static_cast<size_t>(i)], 3.0, {kPlatformColour, 1.0}, Colour{255, 255, 255}});
    }
    for (Text& t : texts)
        f.shapes.push_back(std::move(t));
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
