// Heat maps of 1/κ_F over x–y (home orientation) and rx–ry (home position) (workspace/map.h).
#include "stewart/model/pose.h"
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

constexpr auto kMetric = workspace::MapMetric::InverseConditionNumberFrobenius;

struct MapChoice {
    int x;               //!< pose coordinate of the columns, 0..5 (x y z rx ry rz)
    int y;               //!< of the rows
    double half_range;   //!< [m or rad]
    Dimension dimension; //!< of both axes
};

Block mapBlock(const Design& design, const MapChoice& c, const ReportOptions& o) {
    const Pose home = design.homePose();
    const std::string xn(kPoseCoordinates[static_cast<size_t>(c.x)].name);
    const std::string yn(kPoseCoordinates[static_cast<size_t>(c.y)].name);
    const double cx = home.vector()[c.x], cy = home.vector()[c.y];
    auto x = workspace::makeMapAxis(xn, cx - c.half_range, cx + c.half_range, o.map_resolution);
    auto y = workspace::makeMapAxis(yn, cy - c.half_range, cy + c.half_range, o.map_resolution);
    if (!x.ok() || !y.ok())
        return Paragraph{"The " + xn + "–" + yn + " map cannot be computed: its axes are invalid."};
    workspace::MapSpec spec{design, *x.value, *y.value, kMetric, home};
    if (!workspace::validateMapSpec(spec).empty())
        return Paragraph{"The " + xn + "–" + yn + " map cannot be computed: its spec is invalid."};
    workspace::MapResult result(spec);
    workspace::computeMap(result, {.coarsest_stride = 1, .threads = o.threads});
    const ShownUnit unit = shownUnit(c.dimension, UnitSystem::Engineering);
    const workspace::MapMetricSpec& metric = workspace::metricSpec(kMetric);
    const std::string metric_unit(unitSpec(metric.dimension).si_unit);
    const std::string symbol(metric.symbol);
    HeatMap map{.columns = result.columns(),
                .rows = result.rows(),
                .x_minimum = (cx - c.half_range) * unit.scale,
                .x_maximum = (cx + c.half_range) * unit.scale,
                .y_minimum = (cy - c.half_range) * unit.scale,
                .y_maximum = (cy + c.half_range) * unit.scale,
                .x_label = xn + " [" + std::string(unit.symbol) + "]",
                .y_label = yn + " [" + std::string(unit.symbol) + "]",
                .value_label = symbol + " [" + (metric_unit.empty() ? "1" : metric_unit) + "]"};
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
                         symbol + " of J' over " + xn + "–" + yn + " (the other coordinates at home), " +
                             std::to_string(map.columns) + " × " + std::to_string(map.rows) + " cells, " +
                             std::to_string(reachable) + " reachable; grey: unreachable.");
}

} // namespace

Section mapsSection(const ReportInput& input) {
    const Design& design = input.design;
    Section section;
    double radius = 0.0;
    for (int i = 0; i < 6; ++i)
        radius = std::max(radius, design.platform_joints.col(i).head<2>().norm());
    const double position_range = std::max(1e-3, 0.55 * radius);
    section.blocks.push_back(mapBlock(design, {0, 1, position_range, Dimension::Length}, input.options));
    section.blocks.push_back(mapBlock(design, {3, 4, 0.2, Dimension::Angle}, input.options));
    return section;
}

} // namespace stewart::report
