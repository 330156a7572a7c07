#include "stewart/support/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace stewart {

namespace {

constexpr int kMantissas[3] = {1, 2, 5};
constexpr double kTolerance = 1e-9; //!< of a step: a tick this close outside [lo, hi] still counts

//! 10^e for an integer e, exact where a double can hold it.
double powerOfTen(int e) {
    return std::pow(10.0, static_cast<double>(e));
}

//! k·m·10^e rounded once: 3·10^-1 is the double nearest 0.3, where k·(m·10^e) would give 0.30000000000000004.
double tickValue(std::int64_t k, int m, int e) {
    const double km = static_cast<double>(k) * m;
    return e >= 0 ? km * powerOfTen(e) : km / powerOfTen(-e);
}

//! The first and last multiple k of `step` in [lo, hi] (first > last: none).
std::pair<double, double> multiples(double lo, double hi, double step) {
    return {std::ceil(lo / step - kTolerance), std::floor(hi / step + kTolerance)};
}

NiceTicks ticksOf(double lo, double hi, int m, int e) {
    NiceTicks out{.values = {}, .step = m * powerOfTen(e), .mantissa = m, .exponent = e};
    const auto [first, last] = multiples(lo, hi, out.step);
    for (double k = first; k <= last; k += 1.0)
        out.values.push_back(tickValue(static_cast<std::int64_t>(k), m, e));
    return out;
}

//! The 1-2-5 step nearest below or at `x` > 0, as (m, e).
std::pair<int, int> niceStepBelow(double x) {
    int e = static_cast<int>(std::floor(std::log10(x)));
    const double f = x / powerOfTen(e);
    if (f >= 10.0) // log10 rounded down a power of ten
        return {1, e + 1};
    return f >= 5.0 ? std::pair{5, e} : f >= 2.0 ? std::pair{2, e} : std::pair{1, e};
}

} // namespace

NiceTicks niceTicks(double lo, double hi, int max_count) {
    if (!std::isfinite(lo) || !std::isfinite(hi) || max_count < 1)
        return {};
    if (hi < lo)
        std::swap(lo, hi);
    const double span = hi - lo;
    const double magnitude = std::max(std::abs(lo), std::abs(hi));
    if (!std::isfinite(span))
        return {};
    if (span <= 1e-12 * magnitude || span == 0.0) {
        const auto [m, e] = lo == 0.0 ? std::pair{1, 0} : niceStepBelow(std::abs(lo) / 10.0);
        return NiceTicks{.values = {lo}, .step = m * powerOfTen(e), .mantissa = m, .exponent = e};
    }
    // Start one decade below the step that would put max_count ticks in the range (more than max_count
    // there), and grow through 1, 2, 5 × 10^e until the count fits: a few steps at most.
    int e = niceStepBelow(span / max_count).second - 1;
    for (;;) {
        for (int m : kMantissas) {
            const double step = m * powerOfTen(e);
            const auto [first, last] = multiples(lo, hi, step);
            if (last - first + 1.0 <= max_count)
                return ticksOf(lo, hi, m, e);
        }
        ++e;
    }
}

} // namespace stewart
