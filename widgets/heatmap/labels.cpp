#include "stewart/widgets/heatmap_labels.h"

#include "stewart/widgets/design_document.h"

#include <QCoreApplication>
#include <QStringList>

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

DisplayUnit heatmapAxisUnit(const MapAxis& axis) {
    if (axis.kind == MapAxis::Kind::DesignParameter && axis.parameter != nullptr)
        return displayUnit(*axis.parameter);
    return axis.pose_index < 3 ? millimetres(3) : degrees(3);
}

QString heatmapAxisLabel(const MapAxis& axis) {
    if (axis.kind == MapAxis::Kind::DesignParameter && axis.parameter != nullptr)
        return toQString(axis.parameter->label);
    return toQString(axis.name());
}

QString heatmapAxisTitle(const MapAxis& axis) {
    const DisplayUnit unit = heatmapAxisUnit(axis);
    QString label = heatmapAxisLabel(axis);
    if (axis.kind == MapAxis::Kind::PoseCoordinate && axis.pose_index == 2)
        label += tr(" (absolute)");
    return unit.symbol.isEmpty() ? label : QStringLiteral("%1 [%2]").arg(label, unit.symbol);
}

QString metricSymbol(MapMetric metric) {
    switch (metric) {
    case MapMetric::InverseConditionNumber2:
        return QStringLiteral("1/κ₂");
    case MapMetric::InverseConditionNumberFrobenius:
        return QStringLiteral("1/κ_F");
    case MapMetric::DetWeightedJacobian:
        return QStringLiteral("|det J′|");
    case MapMetric::ActuatorForceBox:
        return tr("F_max (box)");
    case MapMetric::ActuatorForceBall:
        return tr("F_max (ball)");
    case MapMetric::StrokeUsed:
        return tr("stroke used");
    case MapMetric::LegClearance:
        return tr("leg clearance");
    }
    return {};
}

QString metricTitle(MapMetric metric) {
    switch (metric) {
    case MapMetric::InverseConditionNumber2:
        return tr("Inverse condition number 1/κ₂ of J′ (2-norm)");
    case MapMetric::InverseConditionNumberFrobenius:
        return tr("Inverse condition number 1/κ_F of J′ (Frobenius)");
    case MapMetric::DetWeightedJacobian:
        return tr("Determinant |det J′| of the weighted Jacobian");
    case MapMetric::ActuatorForceBox:
        return tr("Peak actuator force, box of wrenches");
    case MapMetric::ActuatorForceBall:
        return tr("Peak actuator force, ball of wrenches");
    case MapMetric::StrokeUsed:
        return tr("Stroke used by the longest leg");
    case MapMetric::LegClearance:
        return tr("Smallest leg–leg clearance");
    }
    return {};
}

QString metricDescription(MapMetric metric) {
    const QString key = toQString(workspace::metricName(metric));
    switch (metric) {
    case MapMetric::InverseConditionNumber2:
        return tr("%1: σ_min/σ_max of the weighted Jacobian J′, from 0 (singular) to 1 (isotropic).")
            .arg(key);
    case MapMetric::InverseConditionNumberFrobenius:
        return tr("%1: 1/(‖J′‖_F ‖J′⁻¹‖_F), the study's definition, from 0 (singular) to 1/6 (isotropic).")
            .arg(key);
    case MapMetric::DetWeightedJacobian:
        return tr("%1: |det J′| = |det J| / w³, zero at a singularity.").arg(key);
    case MapMetric::ActuatorForceBox:
        return tr("%1: peak leg force when every force and torque component of the requirement peaks at "
                  "once (sum of absolute values of a pseudoinverse row).")
            .arg(key);
    case MapMetric::ActuatorForceBall:
        return tr("%1: peak leg force for a force and a torque of the required magnitudes in any direction "
                  "(Euclidean norm of a pseudoinverse row).")
            .arg(key);
    case MapMetric::StrokeUsed:
        return tr("%1: the largest stroke fraction (ℓ − ℓ_min)/(ℓ_max − ℓ_min) of the six legs.").arg(key);
    case MapMetric::LegClearance:
        return tr("%1: the smallest distance between two leg segments (joint centre to joint centre).")
            .arg(key);
    }
    return key;
}

DisplayUnit metricDisplayUnit(MapMetric metric, double largest) {
    switch (metric) {
    case MapMetric::ActuatorForceBox:
    case MapMetric::ActuatorForceBall:
        if (std::isfinite(largest) && std::abs(largest) >= 1e3)
            return {QStringLiteral("kN"), 1e-3, 3};
        return {QStringLiteral("N"), 1.0, 3};
    case MapMetric::StrokeUsed:
        return {QStringLiteral("%"), 100.0, 1};
    case MapMetric::LegClearance:
        return millimetres(2);
    default:
        return {QString(), 1.0, 4};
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

QString reasonDescription(Reason reason, const Design* design) {
    // "leg_length_max = 400.0 mm" from the parameter table, or the limit's label without a design.
    auto limit = [design](const char* name) {
        const ParameterSpec* spec = findParameter(name);
        if (spec == nullptr)
            return QString::fromLatin1(name);
        if (design == nullptr)
            return tr("the %1 limit (%2)").arg(toQString(spec->label).toLower(), toQString(spec->name));
        return QStringLiteral("%1 = %2").arg(toQString(spec->name),
                                             formatQuantity(spec->get(*design), displayUnit(*spec)));
    };
    switch (reason) {
    case workspace::kReachable:
        return tr("every limit is met");
    case workspace::kInvalidDesign:
        return tr("these parameters make no valid design (coincident joints or limits out of order)");
    case workspace::kLegTooShort:
        return tr("a leg is shorter than %1").arg(limit("leg_length_min"));
    case workspace::kLegTooLong:
        return tr("a leg is longer than %1").arg(limit("leg_length_max"));
    case workspace::kJointAngle:
        return tr("a base or platform joint angle exceeds %1").arg(limit("joint_angle_max"));
    case workspace::kLegInterference:
        return tr("two legs come closer than %1").arg(limit("leg_diameter"));
    case workspace::kSingular:
        return tr("J′ is singular (1/κ_F < 1e−10): the platform loses stiffness in some direction");
    }
    return {};
}

QString reasonList(workspace::ReasonMask mask) {
    QStringList parts;
    for (Reason reason : workspace::kReasons)
        if ((mask & reason) != 0)
            parts << reasonLabel(reason);
    return parts.join(QStringLiteral(", "));
}

} // namespace stewart::widgets
