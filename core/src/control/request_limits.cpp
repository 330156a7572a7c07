#include "stewart/control/request_limits.h"

#include <cmath>
#include <string>

namespace stewart::control {

std::optional<Problem> checkSimulationRequest(double duration, double output_rate) {
    if (!(duration > 0) || !std::isfinite(duration))
        return Problem{"", "duration", "must be > 0 s, got " + formatValue(duration)};
    if (duration > kMaxSimulationDuration)
        return Problem{"", "duration",
                       "must be at most " + formatValue(kMaxSimulationDuration) +
                           " s (the limit of one run), got " + formatValue(duration)};
    if (!(output_rate > 0) || !std::isfinite(output_rate))
        return Problem{"", "output_rate", "must be > 0 Hz, got " + formatValue(output_rate)};
    if (output_rate > kMaxOutputRate)
        return Problem{"", "output_rate",
                       "must be at most " + formatValue(kMaxOutputRate) +
                           " Hz (the output rate limit), got " + formatValue(output_rate)};
    const double samples = std::floor(duration * output_rate) + 1;
    if (samples > kMaxOutputSamples)
        return Problem{"", "output_rate",
                       formatValue(duration) + " s at " + formatValue(output_rate) + " Hz is " +
                           formatValue(samples) + " output samples, beyond the limit of " +
                           formatValue(kMaxOutputSamples) + "; lower the output rate or the duration"};
    return std::nullopt;
}

std::optional<Problem> checkResponseRequest(double from, double to, int points) {
    if (!(from > 0) || !std::isfinite(from))
        return Problem{"", "from", "must be > 0 Hz, got " + formatValue(from)};
    if (!(to > from) || !std::isfinite(to))
        return Problem{"", "to",
                       "must be greater than from (" + formatValue(from) + " Hz), got " + formatValue(to)};
    if (to > kMaxResponseFrequency)
        return Problem{"", "to",
                       "must be at most " + formatValue(kMaxResponseFrequency) +
                           " Hz (the highest response frequency), got " + formatValue(to)};
    if (points < 2 || points > kMaxResponsePoints)
        return Problem{"", "points",
                       "must be from 2 to " + std::to_string(kMaxResponsePoints) +
                           " (the response points limit), got " + std::to_string(points)};
    return std::nullopt;
}

std::optional<Problem> checkTuneRequest(double bandwidth) {
    if (!(bandwidth > 0) || !std::isfinite(bandwidth))
        return Problem{"", "bandwidth", "must be > 0 Hz, got " + formatValue(bandwidth)};
    if (bandwidth < kMinTuneBandwidth || bandwidth > kMaxTuneBandwidth)
        return Problem{"", "bandwidth",
                       "must be from " + formatValue(kMinTuneBandwidth) + " to " +
                           formatValue(kMaxTuneBandwidth) +
                           " Hz (the tuning limits: its check simulates 20 periods, at most " +
                           formatValue(kMaxSimulationDuration) + " s), got " + formatValue(bandwidth)};
    return std::nullopt;
}

} // namespace stewart::control
