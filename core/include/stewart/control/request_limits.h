#pragma once
//! Limits of a dynamics request (docs/dynamics.md "Limits", docs/reliability.md "Large inputs"). Beyond them
//! a run or a response would take hours or gigabytes; such a request is refused up front with a problem that
//! names the limit and the value, never started.

#include "stewart/support/problems.h"

#include <cstddef>
#include <cstdint>
#include <optional>

namespace stewart::control {

inline constexpr double kMaxSimulationDuration = 100.0; //!< simulated time of one run [s]
inline constexpr double kMaxOutputRate = 1e6;           //!< output samples per second [Hz]
//! Output samples of one run (duration × output rate + 1): ~400 bytes each in memory, ~1 kB in the JSON.
inline constexpr double kMaxOutputSamples = 200000;
inline constexpr int kMaxResponsePoints = 100000;    //!< frequencies of one response
inline constexpr double kMaxResponseFrequency = 1e7; //!< highest frequency of a response [Hz]
//! Lowest tuning target [Hz]: its check runs 20 periods, which must fit in kMaxSimulationDuration.
inline constexpr double kMinTuneBandwidth = 20.0 / kMaxSimulationDuration;
inline constexpr double kMaxTuneBandwidth = 1e5;                     //!< highest tuning target [Hz]
inline constexpr std::uintmax_t kMaxReferenceCsvBytes = 64ull << 20; //!< size of a reference CSV file [bytes]
inline constexpr std::size_t kMaxReferenceCsvRows = 1000000;         //!< rows of a reference CSV file
inline constexpr std::size_t kMaxReferenceCsvProblems =
    20; //!< problems listed for one CSV file (then a count)

//! A problem when a run of `duration` [s] at `output_rate` [Hz] is beyond the limits (path `duration`,
//! `output_rate`), else nullopt. Both must be finite and > 0.
std::optional<Problem> checkSimulationRequest(double duration, double output_rate);

//! A problem when a response from `from` to `to` [Hz] at `points` frequencies is outside 0 < from < to ≤
//! kMaxResponseFrequency or 2 ≤ points ≤ kMaxResponsePoints (paths `from`, `to`, `points`), else nullopt.
std::optional<Problem> checkResponseRequest(double from, double to, int points);

//! A problem when a tuning target `bandwidth` [Hz] is outside [kMinTuneBandwidth, kMaxTuneBandwidth].
std::optional<Problem> checkTuneRequest(double bandwidth);

} // namespace stewart::control
