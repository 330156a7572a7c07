#include "stewart/widgets/panels/format.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace stewart::widgets {

DisplayUnit displayUnit(Dimension dimension, UnitSystem system, int decimals) {
    const ShownUnit unit = shownUnit(dimension, system);
    return {toQString(unit.symbol), unit.scale, shownDecimals(dimension, system, decimals)};
}

DisplayUnit millimetres(UnitSystem system, int decimals) {
    return displayUnit(Dimension::Length, system, decimals);
}
DisplayUnit micrometres(UnitSystem system, int decimals) {
    return displayUnit(Dimension::SmallLength, system, decimals);
}
DisplayUnit degrees(UnitSystem system, int decimals) {
    return displayUnit(Dimension::Angle, system, decimals);
}
DisplayUnit milliradians(UnitSystem system, int decimals) {
    // mrad is no dimension's engineering unit (angles are shown in deg); under SI it is the angle's rad with
    // three more decimals.
    if (system == UnitSystem::SI)
        return {toQString(unitSpec(Dimension::Angle).si_unit), 1.0, decimals + 3};
    return {QStringLiteral("mrad"), 1e3, decimals};
}

DisplayUnit displayUnit(const ParameterSpec& spec, UnitSystem system) {
    const DisplayUnit unit{toQString(spec.display_unit), spec.display_scale, spec.display_decimals};
    if (system != UnitSystem::SI || spec.si_unit.empty())
        return unit;
    if (spec.display_scale < 1.0) // an SI unit shown smaller (none today): keep it
        return unit;
    const int extra =
        spec.display_scale > 1.0 ? static_cast<int>(std::ceil(std::log10(spec.display_scale) - 1e-9)) : 0;
    return {toQString(spec.si_unit), 1.0, spec.display_decimals + extra};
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
    const QString number = QString::number(value, 'f', unit.decimals);
    return unit.symbol.isEmpty() ? number : QStringLiteral("%1 %2").arg(number, unit.symbol);
}

QString formatNumber(double value, int significant) {
    if (!std::isfinite(value))
        return QStringLiteral("—");
    if (value == 0.0)
        return QStringLiteral("0");
    // Fixed notation with `significant` digits (trailing zeros kept, so columns of numbers line up) between
    // 1e-3 and 1e6, scientific outside.
    const int exponent = static_cast<int>(std::floor(std::log10(std::abs(value))));
    if (exponent >= -3 && exponent < 6)
        return QString::number(value, 'f', std::max(0, significant - 1 - exponent));
    return QString::number(value, 'e', std::max(0, significant - 1));
}

QString formatOptional(const std::optional<double>& value, const QString& missing, int significant) {
    if (!value || !std::isfinite(*value))
        return missing;
    return formatNumber(*value, significant);
}

QString describeViolation(const Violation& violation, UnitSystem system) {
    const std::string key = "limits." + std::string(limitName(violation.kind));
    const ParameterSpec* spec = findParameter(key);
    const bool angle =
        violation.kind == LimitKind::BaseJointAngle || violation.kind == LimitKind::PlatformJointAngle;
    const DisplayUnit unit =
        spec != nullptr ? displayUnit(*spec, system) : (angle ? degrees(system, 2) : millimetres(system, 3));
    // The value and the excess with at least three decimals, so a small violation does not read "0".
    DisplayUnit fine = unit;
    fine.decimals = std::max(unit.decimals, 3);
    const QString name = toQString(limitName(violation.kind));
    const QString bound = formatQuantity(violation.bound, unit);
    const QString value = formatQuantity(violation.value, fine);
    const QString excess = formatQuantity(std::abs(violation.value - violation.bound), fine);
    QString text;
    switch (violation.kind) {
    case LimitKind::LegLengthMin:
        text = QCoreApplication::translate("stewart", "ℓ %1 < %2 %3 by %4").arg(value, name, bound, excess);
        break;
    case LimitKind::LegLengthMax:
        text = QCoreApplication::translate("stewart", "ℓ %1 > %2 %3 by %4").arg(value, name, bound, excess);
        break;
    case LimitKind::BaseJointAngle:
    case LimitKind::PlatformJointAngle:
        text = QCoreApplication::translate("stewart", "%1 joint %2 > %3 %4 by %5")
                   .arg(toQString(limitSide(violation.kind)), value, name, bound, excess);
        break;
    case LimitKind::LegInterference:
        return QCoreApplication::translate("stewart", "Legs %1 and %2: %3 apart < %4 %5 by %6")
            .arg(violation.leg)
            .arg(violation.other_leg)
            .arg(value, name, bound, excess);
    }
    return QCoreApplication::translate("stewart", "Leg %1: %2").arg(violation.leg).arg(text);
}

} // namespace stewart::widgets
