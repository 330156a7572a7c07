#include "stewart/report/format.h"

#include <cmath>
#include <cstdio>

namespace stewart::report {

std::string formatNumber(std::optional<double> value, int digits) {
    if (!value || !std::isfinite(*value))
        return "n/a";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, *value);
    return buffer;
}

Cell numberCell(std::optional<double> si_value, double scale, std::string unit, int digits) {
    Cell cell;
    if (si_value && std::isfinite(*si_value))
        cell.value = *si_value;
    cell.text = formatNumber(cell.value ? std::optional(*cell.value * scale) : std::nullopt, digits);
    cell.unit = std::move(unit);
    return cell;
}

Cell numberCell(std::optional<double> si_value, Dimension dimension, int digits) {
    const ShownUnit unit = shownUnit(dimension, UnitSystem::Engineering);
    return numberCell(si_value, unit.scale, std::string(unit.symbol), digits);
}

std::string quantity(std::optional<double> si_value, Dimension dimension, int digits) {
    return formatQuantity(si_value, dimension, UnitSystem::Engineering, digits);
}

Cell textCell(std::string text) {
    return Cell{.text = std::move(text)};
}

Cell verdictCell(bool pass, std::string text) {
    return Cell{.text = text.empty() ? std::string(pass ? "pass" : "fail") : std::move(text), .pass = pass};
}

} // namespace stewart::report
