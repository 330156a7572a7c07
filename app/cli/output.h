#pragma once
//! What the commands print for people: numbers with units, elapsed times, problems (one line each on stderr).
//! Units come from the core's unit table (support/units.h) in the run's UnitSystem (`--units`, in the
//! Invocation): engineering (default) lengths in mm (µm where the figure is small), angles in deg, volumes in
//! cm³; SI: every figure in its SI unit. `--json` is SI whatever the choice.

#include "stewart/support/problems.h"
#include "stewart/support/units.h"

#include <chrono>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

namespace stewart::cli {

//! A figure for people: `si_value` in `dimension`'s unit under `units` with `digits` significant digits
//! ("362.161 mm", "0.362161 m"), or "n/a" when it is absent or not finite (formatQuantity).
std::string human(std::optional<double> si_value, Dimension dimension, UnitSystem units, int digits = 6);

//! A unitless number with `digits` significant digits, or "n/a".
std::string plain(std::optional<double> value, int digits = 6);

//! `si_value` stored in the SI unit `si_unit` ("m", "rad", "m/s", "m^3", "N", ...) shown under `units`:
//! "362.2 mm" (engineering) or "0.3622 m" (si); a unit the unit table does not know is printed as it is.
std::string humanSi(std::optional<double> si_value, std::string_view si_unit, UnitSystem units,
                    int digits = 6);

//! Wall-clock time of a computation, from construction.
class Stopwatch {
public:
    [[nodiscard]] double seconds() const;

private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

//! An elapsed time as the summaries print it: "12.34 ms" (4 significant digits, whatever the unit system:
//! the snapshot tests mask exactly this form).
std::string milliseconds(double seconds);

//! Each problem on its own line of `err`: `prefix`, then formatProblem ("file:line, column: path: message").
void printProblems(std::ostream& err, const Problems& problems, std::string_view prefix = "");

//! Problems the core found in a command's options, one line each: "DESIGN: --OPTION: message", OPTION being
//! the problem's path, or `default_option` when it has none.
void printOptionProblems(std::ostream& err, std::string_view design_path, const Problems& problems,
                         std::string_view default_option);

} // namespace stewart::cli
