//! Nice axis ticks (support/ticks.h): closed-form cases (the 4.2, 3.1, 2.0 and 510, 1020 ranges, a
//! range across zero, a decade below 1), and at seeded random ranges from 1e-9 to 1e9 wide and offset up to
//! 1e6 spans: every tick inside the range to 1e-9 of a step, equally spaced by a step m·10^e with m ∈ {1, 2,
//! 5}, a multiple of it, at most max_count of them and (max_count ≥ 3) at least ⌊max_count / 2.5⌋ and one,
//! the next smaller 1-2-5 step giving too many; degenerate and non-finite ranges give one tick or none, never
//! NaN.
#include "stewart/support/ticks.h"

#include <QtTest/QtTest>

#include <cmath>
#include <limits>
#include <random>

using namespace stewart;

namespace {

//! The 1-2-5 step just below (m, e): 5 → 2 → 1 → 5·10^-1.
double smallerStep(int m, int e) {
    return m == 5 ? 2 * std::pow(10.0, e) : m == 2 ? std::pow(10.0, e) : 5 * std::pow(10.0, e - 1);
}

int multiplesIn(double lo, double hi, double step) {
    return static_cast<int>(std::floor(hi / step + 1e-9) - std::ceil(lo / step - 1e-9) + 1.0);
}

//! Every invariant of the header for the ticks of [lo, hi], max_count; empty when all hold.
QString violation(double lo, double hi, int max_count) {
    const NiceTicks t = niceTicks(lo, hi, max_count);
    const QString where =
        QStringLiteral("[%1, %2] max %3: ").arg(lo, 0, 'g', 17).arg(hi, 0, 'g', 17).arg(max_count);
    if (!(t.mantissa == 1 || t.mantissa == 2 || t.mantissa == 5))
        return where + QStringLiteral("mantissa %1").arg(t.mantissa);
    if (std::abs(t.step / (t.mantissa * std::pow(10.0, t.exponent)) - 1.0) > 1e-12)
        return where + QStringLiteral("step %1 is not m·10^e").arg(t.step);
    if (static_cast<int>(t.values.size()) > max_count)
        return where + QStringLiteral("%1 ticks").arg(t.values.size());
    if (max_count >= 3 && static_cast<double>(t.values.size()) < std::max(1.0, std::floor(max_count / 2.5)))
        return where + QStringLiteral("only %1 ticks").arg(t.values.size());
    if (multiplesIn(lo, hi, smallerStep(t.mantissa, t.exponent)) <= max_count)
        return where + QStringLiteral("a smaller step would fit");
    for (std::size_t i = 0; i < t.values.size(); ++i) {
        const double v = t.values[i];
        if (!std::isfinite(v))
            return where + QStringLiteral("tick %1 not finite").arg(i);
        if (v < lo - 1e-9 * t.step || v > hi + 1e-9 * t.step)
            return where + QStringLiteral("tick %1 outside").arg(v, 0, 'g', 17);
        // Rounding of a value ~|v| costs a few of its ulps: the tolerances below allow for them.
        const double ulps = 4 * std::numeric_limits<double>::epsilon() * std::abs(v);
        const double k = v / t.step;
        if (std::abs(k - std::round(k)) > 1e-6 + ulps / t.step)
            return where + QStringLiteral("tick %1 is not a multiple of the step").arg(v, 0, 'g', 17);
        if (i > 0 && std::abs(v - t.values[i - 1] - t.step) > 1e-6 * t.step + 2 * ulps)
            return where + QStringLiteral("ticks %1 apart").arg(v - t.values[i - 1]);
    }
    return {};
}

void compareTicks(const NiceTicks& t, const std::vector<double>& expected, double step) {
    QCOMPARE(t.step, step);
    QCOMPARE(t.values.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
        QCOMPARE(t.values[i], expected[i]); // exactly: 0.3 is 3/10, not 3·0.1
}

} // namespace

class TestTicks : public QObject {
    Q_OBJECT
private slots:
    void closedForms() {
        // The charts: 5 evenly spaced ticks over [2.0, 4.2] and [0, 2040] gave 2.0, 2.55, 3.1, ...
        compareTicks(niceTicks(2.0, 4.2, 5), {2.0, 2.5, 3.0, 3.5, 4.0}, 0.5);
        compareTicks(niceTicks(0.0, 2040.0, 5), {0.0, 500.0, 1000.0, 1500.0, 2000.0}, 500.0);
        compareTicks(niceTicks(0.0, 2040.0, 8), {0.0, 500.0, 1000.0, 1500.0, 2000.0}, 500.0);
        compareTicks(niceTicks(0.0, 2040.0, 11), {0, 200, 400, 600, 800, 1000, 1200, 1400, 1600, 1800, 2000},
                     200.0);
        compareTicks(niceTicks(-1.05, 1.05, 5), {-1.0, -0.5, 0.0, 0.5, 1.0}, 0.5);
        compareTicks(niceTicks(0.1, 0.9, 5), {0.2, 0.4, 0.6, 0.8}, 0.2);
        compareTicks(niceTicks(0.0, 0.3, 4), {0.0, 0.1, 0.2, 0.3}, 0.1);
        compareTicks(niceTicks(4.2, 2.0, 5), {2.0, 2.5, 3.0, 3.5, 4.0}, 0.5); // swapped
        compareTicks(niceTicks(-42.0, -38.0, 5), {-42.0, -41.0, -40.0, -39.0, -38.0}, 1.0);
        compareTicks(niceTicks(0.0, 1e-6, 6), {0.0, 2e-7, 4e-7, 6e-7, 8e-7, 1e-6}, 2e-7);
        QCOMPARE(niceTicks(2.0, 4.2, 5).decimals(), 1);
        QCOMPARE(niceTicks(0.0, 0.05, 6).decimals(), 2);
        QCOMPARE(niceTicks(0.0, 2040.0, 5).decimals(), 0);
        const NiceTicks zero = niceTicks(-0.5, 0.5, 3);
        QCOMPARE(zero.values.size(), std::size_t{3});
        QVERIFY(!std::signbit(zero.values[1])); // 0, not −0
    }

    void degenerateAndNonFinite() {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        const double big = std::numeric_limits<double>::max();
        for (auto [lo, hi] : {std::pair{nan, 1.0}, {0.0, nan}, {-inf, 1.0}, {0.0, inf}, {-big, big}}) {
            const NiceTicks t = niceTicks(lo, hi, 5);
            QVERIFY(t.values.empty());
            QVERIFY(std::isfinite(t.step) && t.step > 0);
        }
        QVERIFY(niceTicks(0.0, 1.0, 0).values.empty());
        QVERIFY(niceTicks(0.0, 1.0, -3).values.empty());
        for (double v : {0.0, 3.7, -250.0, 1e-300, 1e300}) {
            const NiceTicks t = niceTicks(v, v, 5);
            QCOMPARE(t.values.size(), std::size_t{1});
            QCOMPARE(t.values.front(), v);
            QVERIFY(std::isfinite(t.step) && t.step > 0);
            QVERIFY(t.mantissa == 1 || t.mantissa == 2 || t.mantissa == 5);
        }
        QCOMPARE(niceTicks(3.7, 3.7, 5).step, 0.2); // a tenth of 3.7, rounded down to 1-2-5
        // Narrower than 1e-12 of its magnitude: one tick.
        QCOMPARE(niceTicks(1e9, 1e9 + 1e-4, 5).values.size(), std::size_t{1});
        // One tick allowed: the widest step with at most one multiple in the range.
        const NiceTicks one = niceTicks(0.1, 0.9, 1);
        QCOMPARE(one.values.size(), std::size_t{1});
        QCOMPARE(one.values.front(), 0.5);
    }

    void invariantsAtRandomRanges() {
        std::mt19937_64 rng(22);
        std::uniform_real_distribution<double> decades(-9.0, 9.0), offset(-1e6, 1e6), unit(0.0, 1.0);
        std::uniform_int_distribution<int> counts(1, 12);
        int checked = 0;
        for (int i = 0; i < 20000; ++i) {
            const double span = std::pow(10.0, decades(rng));
            const double lo = unit(rng) < 0.3 ? -span * unit(rng) : offset(rng) * unit(rng) * unit(rng);
            const double hi = lo + span;
            if (span <= 1e-12 * std::max(std::abs(lo), std::abs(hi)) * 10)
                continue; // near the degenerate rule; checked above
            const int count = counts(rng);
            const QString why = violation(lo, hi, count);
            QVERIFY2(why.isEmpty(), qPrintable(why));
            ++checked;
        }
        QVERIFY(checked > 15000);
    }
};

QTEST_APPLESS_MAIN(TestTicks)
#include "test_ticks.moc"
