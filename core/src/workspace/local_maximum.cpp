#include "local_maximum.h"

#include "stewart/kinematics/inverse.h"
#include "stewart/workspace/margin.h"

#include <nlopt.hpp>

#include <array>
#include <cmath>

namespace stewart::workspace::detail {

LocalMaximum maximiseOnReachable(const Design& design, const std::vector<int>& coords,
                                 const PoseObjective& objective, const Pose& start,
                                 const std::vector<double>& lower, const std::vector<double>& upper,
                                 double tolerance, std::int64_t& evaluations) {
    const std::size_t D = coords.size();
    LegState legs;
    auto poseOf = [&](const double* x) {
        Pose p = start;
        for (std::size_t c = 0; c < D; ++c)
            p[coords[c]] = x[c];
        return p;
    };
    auto margin = [&](const Pose& p) {
        ++evaluations;
        inverseKinematics(design, p, legs);
        const double m = limitMargin(design, legs);
        return std::isnan(m) ? -1.0 : m; // a margin that cannot be computed is outside
    };
    std::vector<double> x(D), step(D);
    for (std::size_t c = 0; c < D; ++c) {
        x[c] = start[coords[c]];
        step[c] = 0.02 * (upper[c] - lower[c]);
    }
    struct Objective {
        const PoseObjective* objective;
        std::function<Pose(const double*)> poseOf;
    } goal{&objective, poseOf};
    nlopt::opt opt(nlopt::LN_COBYLA, static_cast<unsigned>(D));
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_initial_step(step);
    opt.set_xtol_abs(tolerance);
    opt.set_maxeval(4000);
    opt.set_max_objective(
        [](const std::vector<double>& q, std::vector<double>&, void* data) {
            const auto* g = static_cast<const Objective*>(data);
            const double v = (*g->objective)(g->poseOf(q.data()));
            return std::isfinite(v) ? v : -HUGE_VAL;
        },
        &goal);
    // Each limit margin is its own constraint: every one is smooth, while their minimum has corners where
    // two limits meet (the extremes of a workspace lie on such corners), on which COBYLA stalls.
    struct Constraints {
        const Design* design;
        std::function<Pose(const double*)> poseOf;
        std::int64_t* evaluations;
        LegState legs;
        std::array<double, kLimitMarginCount> margins{};
    } constraints{&design, poseOf, &evaluations, {}, {}};
    opt.add_inequality_mconstraint(
        [](unsigned m, double* result, unsigned, const double* q, double*, void* data) {
            auto* c = static_cast<Constraints*>(data);
            ++*c->evaluations;
            inverseKinematics(*c->design, c->poseOf(q), c->legs);
            limitMargins(*c->design, c->legs, c->margins);
            // ≤ 0 inside the limit; +∞ (no leg diameter) is no limit, NaN or −∞ is outside.
            for (unsigned i = 0; i < m; ++i) {
                const double value = c->margins[i];
                result[i] = std::isfinite(value) ? -value : (value > 0.0 ? -1.0 : 1.0);
            }
        },
        &constraints, std::vector<double>(kLimitMarginCount, 0.0));
    LocalMaximum out{start, objective(start), false};
    std::vector<double> best = x;
    double value = 0.0;
    try {
        const nlopt::result status = opt.optimize(best, value);
        out.converged = status == nlopt::XTOL_REACHED || status == nlopt::FTOL_REACHED;
    } catch (const std::exception&) {
        // nlopt throws on roundoff-limited termination; `best` holds the best point found.
        out.converged = false;
    }
    for (double b : best)
        if (!std::isfinite(b))
            return out;
    // COBYLA's answer may lie just outside a limit: bisect back to the feasible start.
    const Pose from = start;
    Pose to = poseOf(best.data());
    if (!(margin(to) >= 0.0)) {
        double a = 0.0, b = 1.0; // margin(from + a (to − from)) ≥ 0 > margin(from + b (to − from))
        for (int i = 0; i < 60 && b - a > 1e-15; ++i) {
            const double m = 0.5 * (a + b);
            Pose p = from;
            for (std::size_t c = 0; c < D; ++c)
                p[coords[c]] = from[coords[c]] + m * (to[coords[c]] - from[coords[c]]);
            (margin(p) >= 0.0 ? a : b) = m;
        }
        for (std::size_t c = 0; c < D; ++c)
            to[coords[c]] = from[coords[c]] + a * (to[coords[c]] - from[coords[c]]);
    }
    const double reached = objective(to);
    if (reached > out.value) {
        out.pose = to;
        out.value = reached;
    }
    return out;
}

} // namespace stewart::workspace::detail
