// Heat maps of 1/κ_F over x–y (home orientation) and rx–ry (home position) (workspace/map.h).
#include "stewart/report/format.h"
#include "stewart/report/plot.h"
#include "stewart/report/sections.h"
#include "stewart/workspace/map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace stewart::report {
namespace {

struct MapChoice {
    const char* x;
    const char* y;
    double half_range; //!< [m or rad]
    double scale;      //!< display scale
    const char* unit;
};

Block mapBlock(const Design& design, const MapChoice& c, const ReportOptions& o) {
    const Pose home = design.homePose();
    const int xi = c.x[0] == 'r' ? (c.x[1] == 'x' ? 3 : 4) : (c.x[0] == 'x' ? 0 : 1);
    const int yi = xi + 1;
    const double cx = home.vector()[xi], cy = home.vector()[yi];
    auto x = workspace::makeMapAxis(c.x, cx - c.half_range, cx + c.half_range, o.map_resolution);
    auto y = workspace::makeMapAxis(c.y, cy - c.half_range, cy + c.half_range, o.map_resolution);
    if (!x.ok() || !y.ok())
        return Paragraph{std::string("The ") + c.x + "–" + c.y +
                         " map cannot be computed: its axes are invalid."};
    workspace::MapSpec spec{design, *x.value, *y.value, workspace::MapMetric::InverseConditionNumberFrobenius,
                            home};
    if (!workspace::validateMapSpec(spec).empty())
        return Paragraph{std::string("The ") + c.x + "–" + c.y +
                         " map cannot be computed: its spec is invalid."};
    workspace::MapResult result(spec);
    workspace::computeMap(result, {.coarsest_stride = 1, .threads = o.threads});
    HeatMap map{.columns = result.columns(),
                .rows = result.rows(),
                .x_minimum = (cx - c.half_range) * c.scale,
                .x_maximum = (cx + c.half_range) * c.scale,
                .y_minimum = (cy - c.half_range) * c.scale,
                .y_maximum = (cy + c.half_range) * c.scale,
                .x_label = std::string(c.x) + " [" + c.unit + "]",
                .y_label = std::string(c.y) + " [" + c.unit + "]",
                .value_label = "1/κ_F [1]"};
    map.values.resize(result.values().size());
    int reachable = 0;
    for (int r = 0; r < result.rows(); ++r)
        for (int k = 0; k < result.columns(); ++k) {
            const bool ok =
                workspace::reachableByLimits(result.reasons(k, r)) && std::isfinite(result.value(k, r));
            map.values[static_cast<size_t>(r) * static_cast<size_t>(result.columns()) +
                       static_cast<size_t>(k)] =
                ok ? result.value(k, r) : std::numeric_limits<double>::quiet_NaN();
            reachable += ok;
        }
    return heatMapFigure(map, 440, 330,
                         std::string("1/κ_F of J' over ") + c.x + "–" + c.y +
                             " (the other coordinates at home), " + std::to_string(map.columns) + " × " +
                             std::to_string(map.rows) + " cells, " + std::to_string(reachable) +
                             " reachable; grey: unreachable.");
}

} // namespace

Section mapsSection(const ReportInput& input) {
    const Design& design = input.design;
    Section section;
    double radius = 0.0;
    for (int i = 0; i < 6; ++i)
        radius = std::max(radius, design.platform_joints.col(i).head<2>().norm());
    const double position_range = std::max(1e-3, 0.55 * radius);
    section.blocks.push_back(mapBlock(design, {"x", "y", position_range, 1e3, "mm"}, input.options));
    section.blocks.push_back(
        mapBlock(design, {"rx", "ry", 0.2, 180 / std::numbers::pi, "deg"}, input.options));
    return section;
}

} // namespace stewart::report
