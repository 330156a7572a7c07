#pragma once
//! The one display-unit choice for every human-readable text, and the one unit table: the GUI's View > Units
//! preference and `stewart-cli --units`. Engineering (the default): mm, µm, deg, N, mm/s, cm³, ms; SI: the
//! SI unit of each dimension at scale 1 (m, rad, N, m/s, m³, s). Files and `--json` are SI whatever the
//! choice.
//!
//! Every figure a face prints has a Dimension; `kUnitSpecs` gives, per dimension, its SI unit, its
//! engineering unit and scale, and the digits it is printed with. The CLI and the report format through
//! `formatQuantity`; the GUI builds its DisplayUnit values from the same rows (widgets/panels/format.h).

#include "stewart/support/enum_names.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace stewart {

enum class UnitSystem { Engineering, SI };
inline constexpr EnumName<UnitSystem> kUnitSystemNames[]{{UnitSystem::Engineering, "engineering"},
                                                         {UnitSystem::SI, "si"}};
constexpr std::span<const EnumName<UnitSystem>> enumNames(UnitSystem) {
    return kUnitSystemNames;
}

//! What a printed figure measures. A dimension with a smaller engineering unit (SmallLength in µm beside
//! Length in mm) exists where a face shows figures of that size: travel and stroke in µm, leg lengths in mm.
enum class Dimension {
    Dimensionless, //!< a ratio or a count: no unit
    Fraction,      //!< a ratio shown in % (engineering)
    Length,        //!< m; mm
    SmallLength,   //!< m; µm (travel, stroke, tracking errors)
    TinyLength,    //!< m; nm (solver residuals)
    Angle,         //!< rad; deg
    SmallAngle,    //!< rad; µrad (tracking errors)
    Force,         //!< N
    Torque,        //!< N m
    Mass,          //!< kg
    Inertia,       //!< kg m²
    Velocity,      //!< m/s; mm/s
    Frequency,     //!< Hz
    Duration,      //!< s; ms
    ShortDuration, //!< s; µs (integration steps)
    Volume,        //!< m³; cm³
    Stiffness,     //!< N/m (a proportional gain)
    IntegralGain,  //!< N/(m·s)
    Damping,       //!< N·s/m (a derivative gain)
};

inline constexpr EnumName<Dimension> kDimensionNames[]{
    {Dimension::Dimensionless, "dimensionless"},
    {Dimension::Fraction, "fraction"},
    {Dimension::Length, "length"},
    {Dimension::SmallLength, "small_length"},
    {Dimension::TinyLength, "tiny_length"},
    {Dimension::Angle, "angle"},
    {Dimension::SmallAngle, "small_angle"},
    {Dimension::Force, "force"},
    {Dimension::Torque, "torque"},
    {Dimension::Mass, "mass"},
    {Dimension::Inertia, "inertia"},
    {Dimension::Velocity, "velocity"},
    {Dimension::Frequency, "frequency"},
    {Dimension::Duration, "duration"},
    {Dimension::ShortDuration, "short_duration"},
    {Dimension::Volume, "volume"},
    {Dimension::Stiffness, "stiffness"},
    {Dimension::IntegralGain, "integral_gain"},
    {Dimension::Damping, "damping"},
};
constexpr std::span<const EnumName<Dimension>> enumNames(Dimension) {
    return kDimensionNames;
}
inline constexpr auto kDimensions = enumValueArray<Dimension, std::size(kDimensionNames)>();

//! Whether a larger value of a result is the better one (result tables: map metrics, checks).
enum class Sense { HigherIsBetter, LowerIsBetter };
inline constexpr EnumName<Sense> kSenseNames[]{{Sense::HigherIsBetter, "higher"},
                                               {Sense::LowerIsBetter, "lower"}};
constexpr std::span<const EnumName<Sense>> enumNames(Sense) {
    return kSenseNames;
}

//! One row of the unit table.
struct UnitSpec {
    Dimension dimension;
    std::string_view si_unit;          //!< the unit values are stored in; "" for a ratio
    std::string_view engineering_unit; //!< the unit people read by default
    double scale = 1.0;                //!< engineering value per SI value
    int significant = 6;               //!< significant digits of the CLI and the report
    int decimals = 3;                  //!< decimals of the GUI's fixed notation (engineering unit)
};

//! The unit table, one row per Dimension in enum order (core/src/support/units.cpp).
extern const std::array<UnitSpec, std::size(kDimensionNames)> kUnitSpecs;

//! The row of `dimension`.
const UnitSpec& unitSpec(Dimension dimension);

//! The dimension a figure stored in `si_unit` is shown as: the first row of kUnitSpecs with that SI unit
//! ("m": Length, "rad": Angle, "m/s": Velocity, "m³" or "m^3": Volume, "N": Force), or nullopt for a unit
//! the table does not have ("kg·m²", "rad^3") or none ("").
std::optional<Dimension> dimensionOfSiUnit(std::string_view si_unit);

//! A unit as shown: value shown = SI value × scale.
struct ShownUnit {
    std::string_view symbol; //!< "mm", "deg", "m", ""
    double scale = 1.0;      //!< shown value per SI value
};

//! The unit `dimension` is shown in under `system`: the engineering unit and scale, or the SI unit at 1.
ShownUnit shownUnit(Dimension dimension, UnitSystem system);

//! Decimals under `system` that keep the resolution of `engineering_decimals` in the engineering unit
//! (mm with 3 → m with 6, deg with 3 → rad with 5).
int shownDecimals(Dimension dimension, UnitSystem system, int engineering_decimals);

//! The magnitude [SI unit of `dimension`] below which formatValue prints 0: half a unit in the last place
//! of the GUI's fixed notation (the row's `decimals` in its engineering unit), `significant` digits (0: the
//! row's) further down: what is left of a zero after rounding, far below anything the figure can resolve
//! (a length at 7 digits: 5e-11 mm, so a pose coordinate of 8.3e-15 mm prints as 0 mm). 0 for a ratio
//! (Dimensionless, Fraction): its size has no scale to be noise against (|det J'| = 1e-15 is a figure).
//! The same in either unit system.
double zeroBelow(Dimension dimension, int significant = 0);

//! `si_value` shown in `dimension`'s unit under `system` with `significant` significant digits (0: the
//! row's), like printf's %g, then a space and the unit when it has one: "362.161 mm", "0.362161 m". A
//! value smaller in magnitude than zeroBelow(dimension, significant), and −0, print as "0". "n/a" when
//! absent or not finite.
std::string formatQuantity(std::optional<double> si_value, Dimension dimension, UnitSystem system,
                           int significant = 0);

//! The number alone ("362.161"), as formatQuantity without the unit.
std::string formatValue(std::optional<double> si_value, Dimension dimension, UnitSystem system,
                        int significant = 0);

} // namespace stewart
