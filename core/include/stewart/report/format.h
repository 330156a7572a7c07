#pragma once
//! Numbers for the report: significant digits, never "nan" or "inf" (an absent or non-finite value is
//! "n/a"), and table cells that keep the SI value beside the text.
#include "stewart/report/document.h"
#include "stewart/support/units.h"

#include <optional>
#include <string>

namespace stewart::report {

//! `value` with `digits` significant digits ("6.71532", "1.2e-05"), or "n/a" when absent or not finite.
std::string formatNumber(std::optional<double> value, int digits = 6);

//! A cell showing `si_value` in `dimension`'s engineering unit (support/units.h), keeping the SI value.
Cell numberCell(std::optional<double> si_value, Dimension dimension, int digits = 6);

//! A cell showing `si_value` × `scale` in `unit`, keeping the SI value: for the few figures the report
//! shows in the study's own units (cm and mrad in its Table 1) or with the unit in the column header.
Cell numberCell(std::optional<double> si_value, double scale, std::string unit, int digits = 6);

//! `si_value` in `dimension`'s engineering unit for running text: "362.161 mm", "n/a".
std::string quantity(std::optional<double> si_value, Dimension dimension, int digits = 6);

//! A text cell.
Cell textCell(std::string text);

//! A pass/fail cell: "pass" or "fail" (or `text` when given), with the verdict.
Cell verdictCell(bool pass, std::string text = {});

} // namespace stewart::report
