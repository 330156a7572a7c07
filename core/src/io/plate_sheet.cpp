#include "stewart/io/plate_sheet.h"

#include "stewart/io/platform_mesh.h"
#include "stewart/kinematics/inverse.h"
#include "stewart/support/version.h"
#include "stewart/support/xml.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string_view>

namespace stewart {
namespace {

constexpr double kMm = 1000.0;   // mm per m
constexpr double kMargin = 15.0; // page margin [mm]
constexpr double kFont = 3.5;    // text height [mm]
constexpr double kRow = 5.5;     // table row pitch [mm]
constexpr double kTableWidth = 140.0;
constexpr double kDeg = 180.0 / std::numbers::pi;

template <class... A> std::string format(const char* f, A... a) {
    char buffer[512];
    const int n = std::snprintf(buffer, sizeof buffer, f, a...);
    return std::string(buffer,
                       static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof buffer) - 1)));
}

char jointLetter(PlateSide side) {
    return side == PlateSide::Base ? 'b' : 'a';
}

// The lines of both tables, in the order drawn: first the hole table, then the assembly table.
std::vector<std::string> tableLines(const PlateSheet& sheet) {
    std::vector<std::string> lines;
    lines.push_back(plateSheetTitle(sheet));
    lines.push_back(format("Diameter %.3f mm, thickness %.3f mm; scale 1:1, units mm", 2 * sheet.radius * kMm,
                           sheet.thickness * kMm));
    lines.push_back("Datum: plate centre, x axis as drawn; joint face up");
    lines.push_back("");
    lines.push_back("Hole    x [mm]       y [mm]       z [mm]    r [mm]     angle [deg]");
    for (const SheetHole& h : sheet.holes) {
        const Vector3& p = h.position;
        lines.push_back(format("%c%d  %11.4f  %11.4f  %9.4f  %9.4f  %10.4f", jointLetter(sheet.side), h.joint,
                               p.x() * kMm, p.y() * kMm, p.z() * kMm, p.head<2>().norm() * kMm,
                               std::atan2(p.y(), p.x()) * kDeg));
    }
    lines.push_back("");
    lines.push_back("Assembly at home: leg i joins b_i to a_i");
    lines.push_back("Leg  length [mm]  angle at base [deg]  angle at top [deg]");
    for (const AssemblyRow& row : sheet.assembly) {
        lines.push_back(format("%d    %10.4f   %12.4f        %12.4f", row.leg, row.home_length * kMm,
                               row.base_joint_angle * kDeg, row.platform_joint_angle * kDeg));
    }
    lines.push_back("(angles between the leg and the plate's normal)");
    lines.push_back(std::string("stewart-designer ") + std::string(kVersion));
    return lines;
}

} // namespace

std::string plateSheetTitle(const PlateSheet& sheet) {
    return std::string(sheet.side == PlateSide::Base ? "Base plate" : "Top plate") + " of " +
           sheet.design_name;
}

PlateSheet plateSheet(const Design& design, PlateSide side) {
    PlateSheet sheet;
    sheet.side = side;
    sheet.design_name = design.name;
    const bool base = side == PlateSide::Base;
    const Plate& plate = base ? design.plates.base : design.plates.platform;
    const Joints& joints = base ? design.base_joints : design.platform_joints;
    sheet.radius = plateRadius(plate, joints);
    sheet.thickness = plate.thickness;
    // The joint sphere's radius, but at most 40 % of the closest two holes' distance, so marks stay apart.
    double closest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < kLegCount; ++i)
        for (int j = i + 1; j < kLegCount; ++j)
            closest = std::min(closest, (joints.col(i) - joints.col(j)).head<2>().norm());
    sheet.mark_radius = std::min(partSizes(design).joint_radius, 0.4 * closest);
    LegState home;
    inverseKinematics(design, design.homePose(), home);
    for (int i = 0; i < kLegCount; ++i) {
        sheet.holes[i] = {i + 1, joints.col(i)};
        sheet.assembly[i] = {i + 1, home.lengths[i], home.base_joint_angles[i],
                             home.platform_joint_angles[i]};
    }
    return sheet;
}

std::string plateSheetSvg(const PlateSheet& sheet) {
    const double r = sheet.radius * kMm;
    const std::vector<std::string> lines = tableLines(sheet);
    const double table_height = kRow * static_cast<double>(lines.size());
    const double width = 2 * kMargin + 2 * r + kMargin + kTableWidth;
    const double height = 2 * kMargin + std::max(2 * r + 2 * kRow, table_height);
    const double cx = kMargin + r;
    const double cy = kMargin + std::max(r, 0.0) + kRow;
    std::string out;
    out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.3fmm\" height=\"%.3fmm\" "
                  "viewBox=\"0 0 %.3f %.3f\" font-family=\"monospace\" font-size=\"%.2f\">\n",
                  width, height, width, height, kFont);
    out += "<title>" + xmlEscape(plateSheetTitle(sheet)) + " (1:1, mm)</title>\n";
    out += format("<rect x=\"0\" y=\"0\" width=\"%.3f\" height=\"%.3f\" fill=\"white\"/>\n", width, height);
    // The plate in its own frame: origin at the centre, y up, 1 unit = 1 mm.
    out += format("<g id=\"plate\" transform=\"translate(%.6f %.6f) scale(1 -1)\" fill=\"none\" "
                  "stroke=\"black\" stroke-width=\"0.25\">\n",
                  cx, cy);
    out += format("<circle class=\"outline\" cx=\"0\" cy=\"0\" r=\"%.9f\" stroke-width=\"0.5\"/>\n", r);
    const double axis = 0.35 * std::max(r, 10.0);
    out += format("<g class=\"datum\" stroke=\"#1050c0\"><line x1=\"-3\" y1=\"0\" x2=\"%.3f\" y2=\"0\"/>"
                  "<line x1=\"0\" y1=\"-3\" x2=\"0\" y2=\"3\"/>"
                  "<path d=\"M %.3f 0 l -3 1.2 l 0 -2.4 z\" fill=\"#1050c0\"/></g>\n",
                  axis, axis);
    const double m = sheet.mark_radius * kMm;
    for (const SheetHole& h : sheet.holes) {
        const double x = h.position.x() * kMm;
        const double y = h.position.y() * kMm;
        out += format("<circle class=\"hole\" data-joint=\"%d\" cx=\"%.9f\" cy=\"%.9f\" r=\"%.6f\"/>",
                      h.joint, x, y, m);
        out += format("<path d=\"M %.6f %.6f h %.6f M %.6f %.6f v %.6f\" stroke-width=\"0.15\"/>\n",
                      x - 1.5 * m, y, 3 * m, x, y - 1.5 * m, 3 * m);
    }
    out += "</g>\n";
    // Labels outside the flipped group so that they read the right way up.
    out += format("<text x=\"%.3f\" y=\"%.3f\" fill=\"#1050c0\">x</text>\n", cx + axis + 1.0, cy + 1.2);
    for (const SheetHole& h : sheet.holes) {
        const Eigen::Vector2d p = h.position.head<2>() * kMm;
        const Eigen::Vector2d out_dir =
            p.norm() > 0 ? Eigen::Vector2d(p.normalized()) : Eigen::Vector2d(1, 0);
        const Eigen::Vector2d at = p - out_dir * (m + 2.5 * kFont);
        out += format("<text x=\"%.3f\" y=\"%.3f\" text-anchor=\"middle\">%c%d</text>\n", cx + at.x(),
                      cy - at.y() + 0.35 * kFont, jointLetter(sheet.side), h.joint);
    }
    // A 50 mm bar to check the print's scale.
    const double bar_y = height - kMargin * 0.5;
    out += format("<path d=\"M %.3f %.3f h 50 M %.3f %.3f v -2 M %.3f %.3f v -2\" stroke=\"black\" "
                  "stroke-width=\"0.3\" fill=\"none\"/><text x=\"%.3f\" y=\"%.3f\">50 mm (check the print "
                  "scale)</text>\n",
                  kMargin, bar_y, kMargin, bar_y, kMargin + 50, bar_y, kMargin + 52, bar_y);
    const double tx = 2 * kMargin + 2 * r;
    for (std::size_t k = 0; k < lines.size(); ++k) {
        if (lines[k].empty())
            continue;
        out += format("<text x=\"%.3f\" y=\"%.3f\" xml:space=\"preserve\"%s>", tx,
                      kMargin + kRow * static_cast<double>(k + 1), k == 0 ? " font-weight=\"bold\"" : "");
        out += xmlEscape(lines[k]) + "</text>\n";
    }
    out += "</svg>\n";
    return out;
}

std::string plateSheetDxf(const PlateSheet& sheet) {
    const double r = sheet.radius * kMm;
    std::string out;
    auto group = [&out](int code, const std::string& value) {
        out += std::to_string(code) + "\n" + value + "\n";
    };
    auto number = [](double v) { return format("%.9f", v); };
    auto point = [&](int code, double x, double y) {
        group(code, number(x));
        group(code + 10, number(y));
        group(code + 20, number(0.0));
    };
    auto text = [&](double x, double y, double h, const std::string& s) {
        group(0, "TEXT");
        group(8, "TEXT");
        point(10, x, y);
        group(40, number(h));
        group(1, s);
    };
    const std::vector<std::string> lines = tableLines(sheet);
    const double tx = r + kMargin;
    const double table_top = std::max(r, kRow * static_cast<double>(lines.size()) * 0.5);
    group(0, "SECTION");
    group(2, "HEADER");
    group(9, "$ACADVER");
    group(1, "AC1009");
    group(9, "$INSBASE");
    point(10, 0, 0);
    group(9, "$EXTMIN");
    point(10, -r, -table_top);
    group(9, "$EXTMAX");
    point(10, tx + kTableWidth, table_top);
    group(0, "ENDSEC");
    group(0, "SECTION");
    group(2, "ENTITIES");
    group(0, "CIRCLE");
    group(8, "OUTLINE");
    point(10, 0, 0);
    group(40, number(r));
    const double axis = 0.35 * std::max(r, 10.0);
    for (const auto& [x1, y1, x2, y2] :
         {std::array<double, 4>{-3, 0, axis, 0}, std::array<double, 4>{0, -3, 0, 3}}) {
        group(0, "LINE");
        group(8, "DATUM");
        point(10, x1, y1);
        point(11, x2, y2);
    }
    text(axis + 1, -0.5 * kFont, kFont, "x");
    const double m = sheet.mark_radius * kMm;
    for (const SheetHole& h : sheet.holes) {
        const double x = h.position.x() * kMm;
        const double y = h.position.y() * kMm;
        group(0, "CIRCLE");
        group(8, "HOLES");
        point(10, x, y);
        group(40, number(m));
        group(0, "POINT");
        group(8, "HOLES");
        point(10, x, y);
        const Eigen::Vector2d p(x, y);
        const Eigen::Vector2d dir = p.norm() > 0 ? Eigen::Vector2d(p.normalized()) : Eigen::Vector2d(1, 0);
        const Eigen::Vector2d at = p - dir * (m + 2.5 * kFont);
        text(at.x() - kFont, at.y() - 0.5 * kFont, kFont,
             std::string(1, jointLetter(sheet.side)) + std::to_string(h.joint));
    }
    for (std::size_t k = 0; k < lines.size(); ++k) {
        if (!lines[k].empty())
            text(tx, table_top - kRow * static_cast<double>(k + 1), kFont * 0.8, lines[k]);
    }
    group(0, "ENDSEC");
    group(0, "EOF");
    return out;
}

} // namespace stewart
