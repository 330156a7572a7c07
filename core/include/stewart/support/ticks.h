#pragma once
//! "Nice" axis ticks: the values every plot and colour bar marks (the report's figures, the Dynamics dock's
//! charts and their SVG/PNG exports, the heat map's axes and colour bar), so a reader sees 0, 0.5, 1, 1.5 or
//! 0, 200, 400, never 4.2, 3.1, 2.0.
//!
//! The ticks of [lo, hi] are the multiples k·s of one step s = m·10^e with m ∈ {1, 2, 5} and e an integer
//! (Heckbert, "Nice numbers for graph labels", Graphics Gems, 1990), s the smallest such step that puts at
//! most `max_count` ticks in the range. Values are in the caller's unit: the ticks are unitless numbers.

#include <vector>

namespace stewart {

//! The ticks of one axis.
struct NiceTicks {
    std::vector<double> values{}; //!< ascending, k·step, each in [lo, hi] to within 1e-9 of a step; 0 is 0
    double step = 1.0;            //!< m·10^e, m ∈ {1, 2, 5} [the axis unit]; finite and > 0
    int mantissa = 1;             //!< m ∈ {1, 2, 5}
    int exponent = 0;             //!< e
    //! Decimals that print every tick exactly and no more ("0.25" needs 2 only when step = 0.05 or less):
    //! max(0, −e) for m ∈ {1, 2, 5} [count].
    [[nodiscard]] int decimals() const { return exponent < 0 ? -exponent : 0; }
};

//! The ticks of [lo, hi] (swapped when hi < lo) with at most `max_count` values, the largest count the
//! 1-2-5 steps allow. For max_count ≥ 3 and a range wider than 1e-12 of its magnitude there is at least one
//! tick (at least ⌊max_count / 2.5⌋). A degenerate range (lo = hi, or narrower than 1e-12 of its magnitude)
//! gives the one tick lo, with the 1-2-5 step at a tenth of |lo| (1 for 0). Non-finite bounds, a span that
//! overflows, or max_count < 1 give no ticks (and step 1): never NaN.
NiceTicks niceTicks(double lo, double hi, int max_count);

} // namespace stewart
