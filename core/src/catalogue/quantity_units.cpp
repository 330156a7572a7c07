#include "stewart/catalogue/quantity_units.h"

#include <numbers>

namespace stewart::catalogue {

namespace {

struct UnitRow {
    std::string_view name;
    Dimension dimension;
    double to_si;
    bool listed = true; //!< false: an alternative spelling, not repeated in messages
};

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kGn = 9.80665;

// docs/catalogue.md "Units the reader accepts", row by row (µ as U+00B5 first, then the alternatives).
const UnitRow kUnits[] = {
    {"m", Dimension::Length, 1},
    {"mm", Dimension::Length, 1e-3},
    {"µm", Dimension::Length, 1e-6},
    {"um", Dimension::Length, 1e-6, false},
    {"μm", Dimension::Length, 1e-6, false},
    {"nm", Dimension::Length, 1e-9},
    {"pm", Dimension::Length, 1e-12},
    {"in", Dimension::Length, 0.0254},
    {"rad", Dimension::Angle, 1},
    {"mrad", Dimension::Angle, 1e-3},
    {"µrad", Dimension::Angle, 1e-6},
    {"urad", Dimension::Angle, 1e-6, false},
    {"μrad", Dimension::Angle, 1e-6, false},
    {"nrad", Dimension::Angle, 1e-9},
    {"deg", Dimension::Angle, kDeg},
    {"N", Dimension::Force, 1},
    {"mN", Dimension::Force, 1e-3},
    {"kN", Dimension::Force, 1e3},
    {"N·m", Dimension::Torque, 1},
    {"N*m", Dimension::Torque, 1, false},
    {"Nm", Dimension::Torque, 1, false},
    {"N/m", Dimension::Stiffness, 1},
    {"N/mm", Dimension::Stiffness, 1e3},
    {"N/µm", Dimension::Stiffness, 1e6},
    {"N/um", Dimension::Stiffness, 1e6, false},
    {"N/μm", Dimension::Stiffness, 1e6, false},
    {"kN/mm", Dimension::Stiffness, 1e6},
    {"N·m/rad", Dimension::AngularStiffness, 1},
    {"N*m/rad", Dimension::AngularStiffness, 1, false},
    {"Nm/rad", Dimension::AngularStiffness, 1, false},
    {"Hz", Dimension::Frequency, 1},
    {"kHz", Dimension::Frequency, 1e3},
    {"m/s", Dimension::Speed, 1},
    {"mm/s", Dimension::Speed, 1e-3},
    {"µm/s", Dimension::Speed, 1e-6},
    {"um/s", Dimension::Speed, 1e-6, false},
    {"μm/s", Dimension::Speed, 1e-6, false},
    {"rad/s", Dimension::AngularRate, 1},
    {"deg/s", Dimension::AngularRate, kDeg},
    {"deg/h", Dimension::AngularRate, kDeg / 3600.0},
    {"m/s²", Dimension::Acceleration, 1},
    {"m/s^2", Dimension::Acceleration, 1, false},
    {"gn", Dimension::Acceleration, kGn},
    {"kg", Dimension::Mass, 1},
    {"g", Dimension::Mass, 1e-3},
    {"kg/m³", Dimension::Density, 1},
    {"kg/m^3", Dimension::Density, 1, false},
    {"g/cm³", Dimension::Density, 1e3},
    {"g/cm^3", Dimension::Density, 1e3, false},
    {"Pa", Dimension::Pressure, 1},
    {"kPa", Dimension::Pressure, 1e3},
    {"MPa", Dimension::Pressure, 1e6},
    {"GPa", Dimension::Pressure, 1e9},
    {"bar", Dimension::Pressure, 1e5},
    {"mbar", Dimension::Pressure, 100},
    {"Torr", Dimension::Pressure, 133.322},
    {"1/K", Dimension::ThermalExpansion, 1},
    {"ppm/K", Dimension::ThermalExpansion, 1e-6},
    {"µm/(m·K)", Dimension::ThermalExpansion, 1e-6},
    {"um/(m*K)", Dimension::ThermalExpansion, 1e-6, false},
    {"μm/(m·K)", Dimension::ThermalExpansion, 1e-6, false},
    {"µm/(m*K)", Dimension::ThermalExpansion, 1e-6, false},
    {"um/(m·K)", Dimension::ThermalExpansion, 1e-6, false},
    {"µm/m", Dimension::Strain, 1e-6},
    {"um/m", Dimension::Strain, 1e-6, false},
    {"μm/m", Dimension::Strain, 1e-6, false},
    {"V", Dimension::Voltage, 1},
    {"kV", Dimension::Voltage, 1e3},
    {"µF", Dimension::Capacitance, 1e-6},
    {"uF", Dimension::Capacitance, 1e-6, false},
    {"μF", Dimension::Capacitance, 1e-6, false},
    {"m³/s", Dimension::Flow, 1},
    {"m^3/s", Dimension::Flow, 1, false},
    {"L/min", Dimension::Flow, 1.0 / 60000.0},
    {"m/√Hz", Dimension::LengthNoiseDensity, 1},
    {"m/sqrt(Hz)", Dimension::LengthNoiseDensity, 1, false},
    {"nm/√Hz", Dimension::LengthNoiseDensity, 1e-9},
    {"nm/sqrt(Hz)", Dimension::LengthNoiseDensity, 1e-9, false},
    {"pm/√Hz", Dimension::LengthNoiseDensity, 1e-12},
    {"pm/sqrt(Hz)", Dimension::LengthNoiseDensity, 1e-12, false},
    {"rad/√Hz", Dimension::AngleNoiseDensity, 1},
    {"rad/sqrt(Hz)", Dimension::AngleNoiseDensity, 1, false},
    {"nrad/√Hz", Dimension::AngleNoiseDensity, 1e-9},
    {"nrad/sqrt(Hz)", Dimension::AngleNoiseDensity, 1e-9, false},
    {"rad/s/√Hz", Dimension::RateNoiseDensity, 1},
    {"rad/s/sqrt(Hz)", Dimension::RateNoiseDensity, 1, false},
    {"deg/s/√Hz", Dimension::RateNoiseDensity, kDeg},
    {"deg/s/sqrt(Hz)", Dimension::RateNoiseDensity, kDeg, false},
    {"m/s²/√Hz", Dimension::AccelerationNoiseDensity, 1},
    {"m/s^2/sqrt(Hz)", Dimension::AccelerationNoiseDensity, 1, false},
    {"µgn/√Hz", Dimension::AccelerationNoiseDensity, kGn * 1e-6},
    {"ugn/√Hz", Dimension::AccelerationNoiseDensity, kGn * 1e-6, false},
    {"μgn/√Hz", Dimension::AccelerationNoiseDensity, kGn * 1e-6, false},
    {"ugn/sqrt(Hz)", Dimension::AccelerationNoiseDensity, kGn * 1e-6, false},
    {"V/(m/s²)", Dimension::Sensitivity, 1},
    {"V/(m/s^2)", Dimension::Sensitivity, 1, false},
    {"1", Dimension::Dimensionless, 1},
    {"%", Dimension::Dimensionless, 0.01},
};

struct DimensionRow {
    Dimension dimension;
    std::string_view si;
    std::string_view name;
};

const DimensionRow kDimensions[] = {
    {Dimension::Length, "m", "a length"},
    {Dimension::Angle, "rad", "an angle"},
    {Dimension::Force, "N", "a force"},
    {Dimension::Torque, "N·m", "a torque"},
    {Dimension::Stiffness, "N/m", "a stiffness"},
    {Dimension::AngularStiffness, "N·m/rad", "an angular stiffness"},
    {Dimension::Frequency, "Hz", "a frequency"},
    {Dimension::Speed, "m/s", "a speed"},
    {Dimension::AngularRate, "rad/s", "an angular rate"},
    {Dimension::Acceleration, "m/s²", "an acceleration"},
    {Dimension::Mass, "kg", "a mass"},
    {Dimension::Density, "kg/m³", "a density"},
    {Dimension::Pressure, "Pa", "a pressure or modulus"},
    {Dimension::ThermalExpansion, "1/K", "a thermal expansion coefficient"},
    {Dimension::Strain, "1", "a strain"},
    {Dimension::Voltage, "V", "a voltage"},
    {Dimension::Capacitance, "F", "a capacitance"},
    {Dimension::Flow, "m³/s", "a flow"},
    {Dimension::LengthNoiseDensity, "m/√Hz", "a length noise density"},
    {Dimension::AngleNoiseDensity, "rad/√Hz", "an angle noise density"},
    {Dimension::RateNoiseDensity, "rad/s/√Hz", "an angular-rate noise density"},
    {Dimension::AccelerationNoiseDensity, "m/s²/√Hz", "an acceleration noise density"},
    {Dimension::Sensitivity, "V/(m/s²)", "a sensitivity"},
    {Dimension::Dimensionless, "1", "a dimensionless number"},
};

const DimensionRow& row(Dimension dimension) {
    for (const DimensionRow& r : kDimensions)
        if (r.dimension == dimension)
            return r;
    return kDimensions[std::size(kDimensions) - 1];
}

} // namespace

std::optional<Unit> findUnit(std::string_view name) {
    for (const UnitRow& u : kUnits)
        if (u.name == name)
            return Unit{u.dimension, u.to_si};
    return std::nullopt;
}

std::string_view siUnit(Dimension dimension) {
    return row(dimension).si;
}

std::string_view dimensionName(Dimension dimension) {
    return row(dimension).name;
}

std::string unitList(Dimension dimension) {
    std::string out;
    for (const UnitRow& u : kUnits) {
        if (u.dimension != dimension || !u.listed)
            continue;
        if (!out.empty())
            out += ", ";
        out += u.name;
    }
    return out;
}

} // namespace stewart::catalogue
