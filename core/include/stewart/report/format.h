#pragma once
//! Numbers for the report: significant digits, never "nan" or "inf" (an absent or non-finite value is
//! "n/a"), and table cells that keep the SI value beside the text.
#include "stewart/report/document.h"

#include <optional>
#include <string>

namespace stewart::report {

//! `value` with `digits` significant digits ("6.71532", "1.2e-05"), or "n/a" when absent or not finite.
std::string formatNumber(std::optional<double> value, int digits = 6);

//! A cell showing `si_value` × `scale` in `unit` (formatNumber), keeping the SI value.
Cell numberCell(std::optional<double> si_value, double scale, std::string unit, int digits = 6);

//! A text cell.
Cell textCell(std::string text);

//! A pass/fail cell: "pass" or "fail" (or `text` when given), with the verdict.
Cell verdictCell(bool pass, std::string text = {});

} // namespace stewart::report
