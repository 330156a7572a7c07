#include "stewart/study/optimum.h"

#include "stewart/kinematics/jacobian.h"

#include <nlopt.hpp>

#include <cmath>
#include <numbers>

namespace stewart::study {

namespace {

struct Problem2 {
    double platform_radius, height, weighting_length;
    int evaluations = 0;
};

//! |det J'| at the home pose of the symmetric platform with α_a = α_b = s/2, from the joints [unitless].
double detAt(const Problem2& p, double base_radius, double s) {
    Design d;
    d.symmetric = {base_radius, p.platform_radius, s / 2.0, s / 2.0};
    d.home_height = p.height;
    d.weighting_length = p.weighting_length;
    d.updateJoints();
    PoseEvaluation e;
    evaluatePose(d, d.homePose(), e, ConditionMetric::Frobenius);
    return std::abs(e.det_weighted_jacobian);
}

double objective(unsigned, const double* x, double*, void* data) {
    auto* p = static_cast<Problem2*>(data);
    ++p->evaluations;
    return detAt(*p, x[0], x[1]);
}

} // namespace

DetOptimum maximiseDetWeightedJacobian(double platform_radius, double height, double weighting_length,
                                       double tolerance) {
    Problem2 p{platform_radius, height, weighting_length};
    const double rb_lo = 0.05 * platform_radius, rb_hi = 10.0 * platform_radius;
    const double s_lim = std::numbers::pi / 3.0 - 1e-3;

    // A coarse scan picks the basin; a local derivative-free search polishes it.
    std::vector<double> x{rb_lo, 0.0};
    double best = -1.0;
    constexpr int n = 60;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            const double rb = rb_lo + (rb_hi - rb_lo) * i / n;
            const double s = -s_lim + 2.0 * s_lim * j / n;
            const double v = detAt(p, rb, s);
            ++p.evaluations;
            if (v > best)
                best = v, x = {rb, s};
        }

    nlopt::opt opt(nlopt::LN_BOBYQA, 2);
    opt.set_lower_bounds({rb_lo, -s_lim});
    opt.set_upper_bounds({rb_hi, s_lim});
    opt.set_max_objective(objective, &p);
    opt.set_xtol_rel(tolerance);
    opt.set_ftol_rel(0.0);
    opt.set_maxeval(20000);
    opt.set_initial_step({0.05 * platform_radius, 0.05});
    double value = best;
    try {
        opt.optimize(x, value);
    } catch (const std::exception&) {
        // nlopt throws on roundoff-limited termination; x and value hold the best point found.
    }
    return DetOptimum{x[0], x[1], detAt(p, x[0], x[1]), p.evaluations};
}

} // namespace stewart::study
