#include "stewart/widgets/format.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace stewart::widgets {

DisplayUnit millimetres(int decimals) {
    return {QStringLiteral("mm"), 1e3, decimals};
}
DisplayUnit micrometres(int decimals) {
    return {QStringLiteral("µm"), 1e6, decimals};
}
DisplayUnit degrees(int decimals) {
    return {QStringLiteral("deg"), 180.0 / std::numbers::pi, decimals};
}
DisplayUnit milliradians(int decimals) {
    return {QStringLiteral("mrad"), 1e3, decimals};
}

DisplayUnit displayUnit(const ParameterSpec& spec) {
    return {toQString(spec.display_unit), spec.display_scale, spec.display_decimals};
}

QString toQString(std::string_view text) {
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

QString formatQuantity(double si_value, const DisplayUnit& unit) {
    const double shown = si_value * unit.scale;
    if (!std::isfinite(shown))
        return QStringLiteral("—");
    // Avoid "-0.000".
    const double rounding = 0.5 * std::pow(10.0, -unit.decimals);
    const double value = std::abs(shown) < rounding ? 0.0 : shown;
    return QStringLiteral("%1 %2").arg(QString::number(value, 'f', unit.decimals), unit.symbol);
}

QString formatNumber(double value, int significant) {
    if (!std::isfinite(value))
        return QStringLiteral("—");
    return QString::number(value, 'g', significant);
}

QString formatOptional(const std::optional<double>& value, const QString& missing, int significant) {
    if (!value || !std::isfinite(*value))
        return missing;
    return formatNumber(*value, significant);
}

QString describeViolation(const Violation& violation) {
    const std::string key = "limits." + std::string(limitName(violation.kind));
    const ParameterSpec* spec = findParameter(key);
    const bool angle =
        violation.kind == LimitKind::BaseJointAngle || violation.kind == LimitKind::PlatformJointAngle;
    const DisplayUnit unit = spec != nullptr ? displayUnit(*spec) : (angle ? degrees(2) : millimetres(3));
    const QString label = spec != nullptr ? toQString(spec->label) : toQString(limitName(violation.kind));
    const QString side = toQString(limitSide(violation.kind));
    const double excess = std::abs(violation.value - violation.bound);
    const QString limit =
        QStringLiteral("%1 (%2 = %3)")
            .arg(label, toQString(limitName(violation.kind)), formatQuantity(violation.bound, unit));
    // Report the excess with more decimals than the limit itself, so a small violation does not read "0".
    DisplayUnit fine = unit;
    fine.decimals = std::max(unit.decimals, 3);
    QString what;
    switch (violation.kind) {
    case LimitKind::LegLengthMin:
        what = QCoreApplication::translate("stewart", "shorter than %1 by %2");
        break;
    case LimitKind::LegLengthMax:
        what = QCoreApplication::translate("stewart", "longer than %1 by %2");
        break;
    case LimitKind::BaseJointAngle:
    case LimitKind::PlatformJointAngle:
        what = QCoreApplication::translate("stewart", "%3 joint angle %4 exceeds %1 by %2");
        break;
    }
    QString text = what.arg(limit, formatQuantity(excess, fine));
    if (angle)
        text = text.arg(side, formatQuantity(violation.value, unit));
    return QCoreApplication::translate("stewart", "Leg %1: %2").arg(violation.leg).arg(text);
}

} // namespace stewart::widgets
