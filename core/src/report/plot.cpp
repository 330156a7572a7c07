#include "stewart/report/plot.h"

#include "stewart/report/format.h"
#include "stewart/support/ticks.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stewart::report {
namespace {

constexpr Colour kAxisColour{60, 60, 60};
constexpr Colour kGridColour{220, 220, 220};
constexpr Colour kNoValueColour{200, 200, 200};

//! At most six 1-2-5 tick values in [lo, hi] (support/ticks.h, as every plot of the GUI).
std::vector<double> linearTicks(double lo, double hi) {
    return niceTicks(lo, hi, 6).values;
}

struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    void settle() {
        if (!std::isfinite(lo)) {
            lo = 0.0;
            hi = 1.0;
        }
        if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) {
            lo -= 0.5 * std::max(1e-12, std::abs(lo));
            hi += 0.5 * std::max(1e-12, std::abs(hi));
        }
    }
};

} // namespace

Colour heatColour(double t) {
    // Five stops of viridis, linearly interpolated.
    static constexpr double stops[5][3]{
        {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4.0;
    const int k = std::min(3, static_cast<int>(t));
    const double f = t - k;
    auto mix = [&](int c) {
        return static_cast<std::uint8_t>(std::lround(stops[k][c] + f * (stops[k + 1][c] - stops[k][c])));
    };
    return {mix(0), mix(1), mix(2)};
}

Figure linePlotFigure(const LinePlot& plot, double width, double height, std::string caption) {
    Figure figure{.width = width, .height = height, .caption = std::move(caption)};
    const double left = 62, right = 12, top = 12, bottom = 38;
    const double w = width - left - right, h = height - top - bottom;
    auto xv = [&](double x) { return plot.log_x ? (x > 0 ? std::log10(x) : std::nan("")) : x; };
    Range xr, yr;
    for (const auto& s : plot.series) {
        for (double x : s.x)
            xr.add(xv(x));
        for (double y : s.y)
            yr.add(y);
    }
    for (double y : plot.y_markers)
        yr.add(y);
    xr.settle();
    yr.settle();
    const double pad = 0.05 * (yr.hi - yr.lo);
    yr.lo -= pad;
    yr.hi += pad;
    auto px = [&](double x) { return left + (xv(x) - xr.lo) / (xr.hi - xr.lo) * w; };
    auto py = [&](double y) { return top + (yr.hi - y) / (yr.hi - yr.lo) * h; };

    // Grid and ticks.
    std::vector<double> xticks;
    if (plot.log_x) {
        for (double e = std::ceil(xr.lo); e <= xr.hi + 1e-9; e += 1.0)
            xticks.push_back(std::pow(10.0, e));
    } else {
        xticks = linearTicks(xr.lo, xr.hi);
    }
    for (double t : xticks) {
        figure.shapes.push_back(Line{{px(t), top}, {px(t), top + h}, {kGridColour, 0.5}});
        figure.shapes.push_back(
            Text{{px(t), top + h + 12}, formatNumber(t, 4), 8.0, TextAnchor::Middle, kAxisColour});
    }
    for (double t : linearTicks(yr.lo, yr.hi)) {
        figure.shapes.push_back(Line{{left, py(t)}, {left + w, py(t)}, {kGridColour, 0.5}});
        figure.shapes.push_back(
            Text{{left - 4, py(t) + 3}, formatNumber(t, 4), 8.0, TextAnchor::End, kAxisColour});
    }
    figure.shapes.push_back(
        Polyline{{{left, top}, {left + w, top}, {left + w, top + h}, {left, top + h}, {left, top}},
                 {kAxisColour, 0.8}});
    figure.shapes.push_back(
        Text{{left + w / 2, height - 6}, plot.x_label, 9.0, TextAnchor::Middle, kAxisColour});
    figure.shapes.push_back(Text{{4, top - 2}, plot.y_label, 9.0, TextAnchor::Start, kAxisColour});

    for (double y : plot.y_markers)
        if (std::isfinite(y))
            figure.shapes.push_back(Line{{left, py(y)}, {left + w, py(y)}, {{120, 120, 120}, 0.8, true}});
    for (double x : plot.x_markers)
        if (std::isfinite(xv(x)) && xv(x) >= xr.lo && xv(x) <= xr.hi)
            figure.shapes.push_back(Line{{px(x), top}, {px(x), top + h}, {{200, 30, 30}, 0.8, true}});

    // Series, broken at non-finite points.
    for (size_t k = 0; k < plot.series.size(); ++k) {
        const auto& s = plot.series[k];
        Polyline line{{}, {s.colour, 1.2}};
        for (size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
            const double x = px(s.x[i]), y = py(s.y[i]);
            if (std::isfinite(x) && std::isfinite(y)) {
                line.points.push_back({x, y});
            } else if (!line.points.empty()) {
                figure.shapes.push_back(line);
                line.points.clear();
            }
        }
        if (line.points.size() > 1)
            figure.shapes.push_back(line);
        const double ly = top + 12 + 11.0 * static_cast<double>(k);
        figure.shapes.push_back(Line{{left + w - 70, ly - 3}, {left + w - 56, ly - 3}, {s.colour, 1.5}});
        figure.shapes.push_back(Text{{left + w - 52, ly}, s.label, 8.0, TextAnchor::Start, kAxisColour});
    }
    return figure;
}

Figure heatMapFigure(const HeatMap& map, double width, double height, std::string caption) {
    Figure figure{.width = width, .height = height, .caption = std::move(caption)};
    const double left = 62, right = 90, top = 16, bottom = 38;
    const double w = width - left - right, h = height - top - bottom;
    Range vr;
    for (double v : map.values)
        vr.add(v);
    vr.settle();
    const double cw = w / std::max(1, map.columns), ch = h / std::max(1, map.rows);
    for (int r = 0; r < map.rows; ++r)
        for (int c = 0; c < map.columns; ++c) {
            const double v = map.values[static_cast<size_t>(r) * static_cast<size_t>(map.columns) +
                                        static_cast<size_t>(c)];
            const Colour colour =
                std::isfinite(v) ? heatColour((v - vr.lo) / (vr.hi - vr.lo)) : kNoValueColour;
            // Slightly oversized cells so no hairline gaps show between them.
            figure.shapes.push_back(
                FilledRect{{left + c * cw, top + (map.rows - 1 - r) * ch}, cw + 0.3, ch + 0.3, colour});
        }
    figure.shapes.push_back(
        Polyline{{{left, top}, {left + w, top}, {left + w, top + h}, {left, top + h}, {left, top}},
                 {kAxisColour, 0.8}});
    auto px = [&](double x) { return left + (x - map.x_minimum) / (map.x_maximum - map.x_minimum) * w; };
    auto py = [&](double y) { return top + (map.y_maximum - y) / (map.y_maximum - map.y_minimum) * h; };
    for (double t : linearTicks(map.x_minimum, map.x_maximum)) {
        figure.shapes.push_back(Line{{px(t), top + h}, {px(t), top + h + 3}, {kAxisColour, 0.8}});
        figure.shapes.push_back(
            Text{{px(t), top + h + 13}, formatNumber(t, 4), 8.0, TextAnchor::Middle, kAxisColour});
    }
    for (double t : linearTicks(map.y_minimum, map.y_maximum)) {
        figure.shapes.push_back(Line{{left - 3, py(t)}, {left, py(t)}, {kAxisColour, 0.8}});
        figure.shapes.push_back(
            Text{{left - 5, py(t) + 3}, formatNumber(t, 4), 8.0, TextAnchor::End, kAxisColour});
    }
    figure.shapes.push_back(
        Text{{left + w / 2, height - 6}, map.x_label, 9.0, TextAnchor::Middle, kAxisColour});
    figure.shapes.push_back(Text{{4, top - 2}, map.y_label, 9.0, TextAnchor::Start, kAxisColour});

    // Colour bar: 32 steps from the smallest value (bottom) to the largest (top), and a grey swatch.
    const double bx = left + w + 14, bw = 14;
    constexpr int steps = 32;
    for (int k = 0; k < steps; ++k)
        figure.shapes.push_back(FilledRect{
            {bx, top + h - (k + 1) * h / steps}, bw, h / steps + 0.3, heatColour((k + 0.5) / steps)});
    figure.shapes.push_back(Polyline{
        {{bx, top}, {bx + bw, top}, {bx + bw, top + h}, {bx, top + h}, {bx, top}}, {kAxisColour, 0.6}});
    for (double t : linearTicks(vr.lo, vr.hi)) {
        const double y = top + (vr.hi - t) / (vr.hi - vr.lo) * h;
        figure.shapes.push_back(Line{{bx + bw, y}, {bx + bw + 3, y}, {kAxisColour, 0.8}});
        figure.shapes.push_back(
            Text{{bx + bw + 5, y + 3}, formatNumber(t, 4), 8.0, TextAnchor::Start, kAxisColour});
    }
    figure.shapes.push_back(
        Text{{bx - 4, top + h + 26}, map.value_label, 8.0, TextAnchor::Start, kAxisColour});
    figure.shapes.push_back(FilledRect{{bx - 4, top + h + 6}, 8, 8, kNoValueColour});
    figure.shapes.push_back(Text{{bx + 7, top + h + 13}, "unreachable", 8.0, TextAnchor::Start, kAxisColour});
    return figure;
}

} // namespace stewart::report
