#include "stewart/widgets/heatmap/labels.h"

#include "stewart/widgets/document/design_document.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stewart::widgets {

using workspace::MapAxis;
using workspace::MapMetric;
using workspace::Reason;

namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("HeatmapPanel", text);
}

constexpr double kLinearHalfSpan = 0.100;                          // [m]
constexpr double kAngularHalfSpan = 20.0 * std::numbers::pi / 180; // [rad]

} // namespace

std::vector<MapAxis> heatmapAxisChoices(const Design& design) {
    std::vector<MapAxis> out;
    for (int k = 0; k < 6; ++k) {
        MapAxis axis;
        axis.kind = MapAxis::Kind::PoseCoordinate;
        axis.pose_index = k;
        out.push_back(axis);
    }
    for (const ParameterSpec& spec : designParameters()) {
        if (spec.symmetric_only && design.kind != GeometryKind::Symmetric)
            continue;
        MapAxis axis;
        axis.kind = MapAxis::Kind::DesignParameter;
        axis.parameter = &spec;
        out.push_back(axis);
    }
    return out;
}

double currentAxisValue(const MapAxis& axis, const DesignDocument& document) {
    if (axis.kind == MapAxis::Kind::DesignParameter)
        return axis.parameter != nullptr ? axis.parameter->get(document.design()) : 0.0;
    return document.pose()[axis.pose_index];
}

std::optional<MapAxis> defaultHeatmapAxis(std::string_view name, const DesignDocument& document, int count) {
    MapAxis axis;
    if (const int k = poseCoordinateIndex(name); k >= 0) {
        axis.kind = MapAxis::Kind::PoseCoordinate;
        axis.pose_index = k;
        const double centre = currentAxisValue(axis, document);
        const double half = k < 3 ? kLinearHalfSpan : kAngularHalfSpan;
        axis.minimum = centre - half;
        axis.maximum = centre + half;
    } else if (const ParameterSpec* spec = findParameter(name)) {
        axis.kind = MapAxis::Kind::DesignParameter;
        axis.parameter = spec;
        // Centred on the current value with half the value (or a twentieth of the slider range, if more)
        // either side, inside the slider range: the table's whole range (base radius 20–2000 mm) squeezes
        // the reachable designs into a sliver.
        const double value = spec->get(document.design());
        const double range = spec->slider_maximum - spec->slider_minimum;
        const double half = std::min(0.5 * range, std::max(0.5 * std::abs(value), 0.05 * range));
        const double centre = std::clamp(value, spec->slider_minimum + half, spec->slider_maximum - half);
        axis.minimum = std::max(spec->slider_minimum, centre - half);
        axis.maximum = std::min(spec->slider_maximum, centre + half);
    } else {
        return std::nullopt;
    }
    axis.count = std::clamp(count, 1, workspace::kMaxMapAxisCount);
    return axis;
}

DisplayUnit heatmapAxisUnit(const MapAxis& axis, UnitSystem system) {
    if (axis.kind == MapAxis::Kind::DesignParameter && axis.parameter != nullptr)
        return displayUnit(*axis.parameter, system);
    return axis.pose_index < 3 ? millimetres(system, 3) : degrees(system, 3);
}

QString heatmapAxisLabel(const MapAxis& axis) {
    if (axis.kind == MapAxis::Kind::DesignParameter && axis.parameter != nullptr)
        return toQString(axis.parameter->label);
    return toQString(axis.name());
}

QString heatmapAxisTitle(const MapAxis& axis, UnitSystem system) {
    const DisplayUnit unit = heatmapAxisUnit(axis, system);
    QString label = heatmapAxisLabel(axis);
    if (axis.kind == MapAxis::Kind::PoseCoordinate && axis.pose_index == 2)
        label += tr(" (absolute)");
    return unit.symbol.isEmpty() ? label : QStringLiteral("%1 [%2]").arg(label, unit.symbol);
}

// The specs' texts are literals of the core (null-terminated), translated in the HeatmapPanel context.
QString metricSymbol(MapMetric metric) {
    return tr(workspace::metricSpec(metric).symbol.data());
}

QString metricTitle(MapMetric metric) {
    return tr(workspace::metricSpec(metric).label.data());
}

QString metricDescription(MapMetric metric) {
    const workspace::MapMetricSpec& spec = workspace::metricSpec(metric);
    return QStringLiteral("%1: %2").arg(toQString(spec.name), tr(spec.description.data()));
}

DisplayUnit metricDisplayUnit(MapMetric metric, double largest, UnitSystem system) {
    const Dimension dimension = workspace::metricSpec(metric).dimension;
    const ShownUnit unit = shownUnit(dimension, UnitSystem::Engineering);
    switch (dimension) {
    case Dimension::Force:
        if (std::isfinite(largest) && std::abs(largest) >= 1e3)
            return {QStringLiteral("k") + toQString(unit.symbol), 1e-3 * unit.scale, 3};
        return {toQString(unit.symbol), unit.scale, 3};
    case Dimension::Fraction:
        return {toQString(unit.symbol), unit.scale, unitSpec(dimension).decimals};
    case Dimension::Length:
        return millimetres(system, 2);
    default:
        return {toQString(unit.symbol), unit.scale, unitSpec(dimension).decimals};
    }
}

QString formatMetricValue(double value, const DisplayUnit& unit, const QString& missing) {
    if (!std::isfinite(value) || !std::isfinite(value * unit.scale))
        return missing;
    const QString number = formatNumber(value * unit.scale, 4);
    return unit.symbol.isEmpty() ? number : QStringLiteral("%1 %2").arg(number, unit.symbol);
}

QString reasonLabel(Reason reason) {
    switch (reason) {
    case workspace::kReachable:
        return tr("reachable");
    case workspace::kInvalidDesign:
        return tr("invalid design");
    case workspace::kLegTooShort:
        return tr("leg too short");
    case workspace::kLegTooLong:
        return tr("leg too long");
    case workspace::kJointAngle:
        return tr("joint angle");
    case workspace::kLegInterference:
        return tr("leg interference");
    case workspace::kSingular:
        return tr("singular");
    }
    return toQString(workspace::reasonName(reason));
}

QString reasonDescription(Reason reason, const Design* design, UnitSystem system) {
    if (reason == workspace::kReachable)
        return tr("every limit is met");
    if (reason == workspace::kInvalidDesign)
        return tr("these parameters make no valid design (coincident joints or limits out of order)");
    if (reason == workspace::kSingular)
        return tr("J′ is singular (1/κ_F < 1e−10): the platform loses stiffness in some direction");
    const std::optional<LimitKind> kind = workspace::reasonLimit(reason);
    if (!kind)
        return {};
    // "leg_length_max = 400.0 mm" from the parameter table, or the limit's label without a design.
    const std::string name = std::string(limitName(*kind));
    QString limit = QString::fromStdString(name);
    if (const ParameterSpec* spec = findParameter(name)) {
        limit =
            design == nullptr
                ? tr("the %1 limit (%2)").arg(toQString(spec->label).toLower(), toQString(spec->name))
                : QStringLiteral("%1 = %2").arg(
                      toQString(spec->name), formatQuantity(spec->get(*design), displayUnit(*spec, system)));
    }
    switch (reason) {
    case workspace::kLegTooShort:
        return tr("a leg is shorter than %1").arg(limit);
    case workspace::kLegTooLong:
        return tr("a leg is longer than %1").arg(limit);
    case workspace::kJointAngle:
        return tr("a base or platform joint angle exceeds %1").arg(limit);
    default:
        return tr("two legs come closer than %1").arg(limit);
    }
}

} // namespace stewart::widgets
