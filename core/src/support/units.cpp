#include "stewart/support/units.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace stewart {

namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
} // namespace

// One row per Dimension, in enum order (checked by test_result_specs).
const std::array<UnitSpec, std::size(kDimensionNames)> kUnitSpecs{{
    {.dimension = Dimension::Dimensionless,
     .si_unit = "",
     .engineering_unit = "",
     .scale = 1.0,
     .significant = 6,
     .decimals = 4},
    {.dimension = Dimension::Fraction,
     .si_unit = "",
     .engineering_unit = "%",
     .scale = 100.0,
     .significant = 6,
     .decimals = 1},
    {.dimension = Dimension::Length,
     .si_unit = "m",
     .engineering_unit = "mm",
     .scale = 1e3,
     .significant = 6,
     .decimals = 3},
    {.dimension = Dimension::SmallLength,
     .si_unit = "m",
     .engineering_unit = "µm",
     .scale = 1e6,
     .significant = 6,
     .decimals = 2},
    {.dimension = Dimension::TinyLength,
     .si_unit = "m",
     .engineering_unit = "nm",
     .scale = 1e9,
     .significant = 3,
     .decimals = 1},
    {.dimension = Dimension::Angle,
     .si_unit = "rad",
     .engineering_unit = "deg",
     .scale = kDegPerRad,
     .significant = 6,
     .decimals = 3},
    {.dimension = Dimension::SmallAngle,
     .si_unit = "rad",
     .engineering_unit = "µrad",
     .scale = 1e6,
     .significant = 6,
     .decimals = 2},
    {.dimension = Dimension::Force,
     .si_unit = "N",
     .engineering_unit = "N",
     .scale = 1.0,
     .significant = 6,
     .decimals = 3},
    {.dimension = Dimension::Torque,
     .si_unit = "N m",
     .engineering_unit = "N m",
     .scale = 1.0,
     .significant = 6,
     .decimals = 3},
    {.dimension = Dimension::Mass,
     .si_unit = "kg",
     .engineering_unit = "kg",
     .scale = 1.0,
     .significant = 6,
     .decimals = 3},
    {.dimension = Dimension::Inertia,
     .si_unit = "kg m²",
     .engineering_unit = "kg m²",
     .scale = 1.0,
     .significant = 6,
     .decimals = 5},
    {.dimension = Dimension::Velocity,
     .si_unit = "m/s",
     .engineering_unit = "mm/s",
     .scale = 1e3,
     .significant = 6,
     .decimals = 3},
    {.dimension = Dimension::Frequency,
     .si_unit = "Hz",
     .engineering_unit = "Hz",
     .scale = 1.0,
     .significant = 6,
     .decimals = 2},
    {.dimension = Dimension::Duration,
     .si_unit = "s",
     .engineering_unit = "ms",
     .scale = 1e3,
     .significant = 6,
     .decimals = 2},
    {.dimension = Dimension::ShortDuration,
     .si_unit = "s",
     .engineering_unit = "µs",
     .scale = 1e6,
     .significant = 6,
     .decimals = 2},
    {.dimension = Dimension::Volume,
     .si_unit = "m³",
     .engineering_unit = "cm³",
     .scale = 1e6,
     .significant = 6,
     .decimals = 3},
    {.dimension = Dimension::Stiffness,
     .si_unit = "N/m",
     .engineering_unit = "N/m",
     .scale = 1.0,
     .significant = 6,
     .decimals = 1},
    {.dimension = Dimension::IntegralGain,
     .si_unit = "N/(m·s)",
     .engineering_unit = "N/(m·s)",
     .scale = 1.0,
     .significant = 6,
     .decimals = 1},
    {.dimension = Dimension::Damping,
     .si_unit = "N·s/m",
     .engineering_unit = "N·s/m",
     .scale = 1.0,
     .significant = 6,
     .decimals = 1},
}};

const UnitSpec& unitSpec(Dimension dimension) {
    const auto index = static_cast<std::size_t>(dimension);
    if (index >= kUnitSpecs.size() || kUnitSpecs[index].dimension != dimension)
        throw std::logic_error("unitSpec: no row for dimension " + std::to_string(index));
    return kUnitSpecs[index];
}

std::optional<Dimension> dimensionOfSiUnit(std::string_view si_unit) {
    if (si_unit == "m^3")
        return Dimension::Volume;
    if (si_unit.empty())
        return std::nullopt;
    for (const UnitSpec& row : kUnitSpecs)
        if (row.si_unit == si_unit)
            return row.dimension;
    return std::nullopt;
}

ShownUnit shownUnit(Dimension dimension, UnitSystem system) {
    const UnitSpec& row = unitSpec(dimension);
    if (system == UnitSystem::SI)
        return {row.si_unit, 1.0};
    return {row.engineering_unit, row.scale};
}

int shownDecimals(Dimension dimension, UnitSystem system, int engineering_decimals) {
    const UnitSpec& row = unitSpec(dimension);
    if (system != UnitSystem::SI || row.scale <= 1.0)
        return engineering_decimals;
    return engineering_decimals + static_cast<int>(std::lround(std::log10(row.scale)));
}

double zeroBelow(Dimension dimension, int significant) {
    const UnitSpec& row = unitSpec(dimension);
    if (row.si_unit.empty() || row.dimension == Dimension::Fraction)
        return 0.0; // a ratio has no scale that its rounding noise is small against
    const int digits = significant > 0 ? significant : row.significant;
    return 0.5 * std::pow(10.0, -row.decimals - digits) / row.scale;
}

std::string formatValue(std::optional<double> si_value, Dimension dimension, UnitSystem system,
                        int significant) {
    if (!si_value || !std::isfinite(*si_value))
        return "n/a";
    const ShownUnit unit = shownUnit(dimension, system);
    const int digits = significant > 0 ? significant : unitSpec(dimension).significant;
    double shown = *si_value * unit.scale;
    if (std::abs(*si_value) < zeroBelow(dimension, digits) || shown == 0.0)
        shown = 0.0; // rounding noise ("8.337284e-15 mm") and -0 print as 0
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, shown);
    return buffer;
}

std::string formatQuantity(std::optional<double> si_value, Dimension dimension, UnitSystem system,
                           int significant) {
    std::string text = formatValue(si_value, dimension, system, significant);
    const ShownUnit unit = shownUnit(dimension, system);
    if (text != "n/a" && !unit.symbol.empty())
        text.append(" ").append(unit.symbol);
    return text;
}

} // namespace stewart
