#pragma once
//! The closed loop at home as the dynamics and requirements sections need it: the linear model, the poles,
//! the reference frequency response and its −3 dB bandwidths (control/response.h), or a sentence saying why
//! they cannot be computed (a singular home pose, no controller, an unstable loop).
#include "stewart/control/response.h"

#include <optional>
#include <string>
#include <vector>

namespace stewart::report {

struct ClosedLoopAtHome {
    std::optional<dynamics::LinearModel> model{};         //!< nullopt: J singular at home
    std::vector<control::Pole> poles{};                   //!< closed-loop poles (empty without a controller)
    std::optional<control::FrequencyResponse> response{}; //!< reference → pose, when the loop is stable
    std::string why{};                                    //!< why `response` (or `model`) is absent
};

//! Lowest and highest frequency of the report's Bode plots [Hz].
inline constexpr double kResponseFrom = 1.0;
inline constexpr double kResponseTo = 1e4;

//! The closed loop of `design` at its home pose, the response at `points` frequencies.
ClosedLoopAtHome closedLoopAtHome(const Design& design, int points);

//! The smallest −3 dB bandwidth over the six axes [Hz]; nullopt when an axis has none in the range.
std::optional<double> smallestBandwidth(const control::FrequencyResponse& response);

} // namespace stewart::report
