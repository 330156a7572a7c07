#pragma once
//! How numbers reach the screen: in the unit system given (engineering or SI, as DisplayUnits says), with the
//! unit always printed, and never "nan" or "inf" (a value that does not exist is shown as such). Units of
//! figures come from the core's unit table (support/units.h), those of design parameters from its parameter
//! table (display_unit, display_scale, display_decimals).

#include "stewart/kinematics/limits.h"
#include "stewart/model/parameters.h"
#include "stewart/support/units.h"

#include <QString>

#include <optional>
#include <string_view>

namespace stewart::widgets {

//! A unit shown to people: display value = SI value × scale.
struct DisplayUnit {
    QString symbol;   //!< "mm", "µm", "deg", "mrad", ...
    double scale = 1; //!< display value per SI unit
    int decimals = 3; //!< decimals shown
};

//! The units of figures for a given unit system (the DisplayUnits object says which one the GUI shows).
//! Under SI, millimetres() and micrometres() are metres, degrees() and milliradians() radians,
//! displayUnit(spec) the row's SI unit, with the decimals that keep the same resolution.
DisplayUnit millimetres(UnitSystem system, int decimals = 3);
DisplayUnit micrometres(UnitSystem system, int decimals = 2);
DisplayUnit degrees(UnitSystem system, int decimals = 3);
DisplayUnit milliradians(UnitSystem system, int decimals = 3);
//! `dimension`'s unit from the core's unit table (support/units.h) under `system`, with the decimals that
//! keep the resolution of `decimals` in its engineering unit (mm with 3 → m with 6).
DisplayUnit displayUnit(Dimension dimension, UnitSystem system, int decimals);
//! The display unit of a parameter-table row.
DisplayUnit displayUnit(const ParameterSpec& spec, UnitSystem system);

//! UTF-8 string_view to QString.
QString toQString(std::string_view text);

//! "12.345 mm" ("0.123" for a unit without a symbol); "—" when `si_value` is not finite (never "nan"/"inf").
QString formatQuantity(double si_value, const DisplayUnit& unit);
//! A unitless number with `significant` significant digits, trailing zeros kept ("1.260"); scientific below
//! 1e-3 and from 1e6 ("1.234e-05"); "—" when not finite.
QString formatNumber(double value, int significant = 5);
//! `value` formatted, or `missing` when it does not exist.
QString formatOptional(const std::optional<double>& value, const QString& missing, int significant = 5);

//! "Leg 3: ℓ 362.161 mm > leg_length_max 355.0 mm by 7.161 mm": the leg, the limit (its design-file
//! key) and by how much, in the parameter table's display units of `system`.
QString describeViolation(const Violation& violation, UnitSystem system);

} // namespace stewart::widgets
