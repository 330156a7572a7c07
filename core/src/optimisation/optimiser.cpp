#include "stewart/optimisation/optimiser.h"

#include "stewart/model/validation.h"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

namespace stewart::optimisation {

namespace {

//! Score of a refused candidate: far below any real score (scores are relative changes, O(1)).
constexpr double kRefusedScore = -1e6;
//! Margin of every constraint at a refused candidate.
constexpr double kRefusedMargin = -10.0;

using Clock = std::chrono::steady_clock;

struct Candidate {
    std::vector<double> u; // point in the unit cube
    bool valid = false;
    double score = kRefusedScore;
    double worst_margin = kRefusedMargin; // +inf when there are no constraints
    CandidateEvaluation evaluation;
    Design design;
};

class Run {
public:
    Run(const OptimisationProblem& problem, const OptimisationOptions& options, std::stop_token stop,
        const OptimisationCallback& progress)
        : p_(problem), o_(options), stop_(std::move(stop)), progress_(progress), start_(Clock::now()),
          rows_(constraintRowNames(problem.design, problem.constraints)) {
        best_margin_seen_.assign(rows_.size(), kRefusedMargin);
    }

    OptimisationResult run();

private:
    [[nodiscard]] size_t dim() const { return p_.variables.size(); }
    [[nodiscard]] double elapsed() const {
        return std::chrono::duration<double>(Clock::now() - start_).count();
    }
    [[nodiscard]] bool feasible(const Candidate& c) const {
        return c.valid && c.worst_margin >= -o_.feasibility_tolerance;
    }
    [[nodiscard]] bool better(const Candidate& a, const Candidate& b) const {
        if (feasible(a) != feasible(b))
            return feasible(a);
        if (feasible(a))
            return a.score > b.score;
        return a.worst_margin > b.worst_margin || (a.worst_margin == b.worst_margin && a.score > b.score);
    }
    const Candidate& evaluate(const double* u);
    void report(bool force);
    void stage(nlopt::algorithm algorithm, const std::vector<double>& start, int max_evaluations,
               double seconds);
    static double objective(unsigned n, const double* u, double* grad, void* data);
    static void constraints(unsigned m, double* result, unsigned n, const double* u, double* grad,
                            void* data);

    const OptimisationProblem& p_;
    const OptimisationOptions& o_;
    std::stop_token stop_;
    const OptimisationCallback& progress_;
    Clock::time_point start_;
    std::vector<std::string> rows_;
    WorkerPool pool_{1};
    std::vector<double> scales_;
    Candidate last_, best_;
    bool have_best_ = false;
    std::vector<double> best_margin_seen_;
    int evaluations_ = 0, refused_ = 0, stage_ = 0, global_evaluations_ = 0;
    bool cancelled_ = false;
    nlopt::opt* current_ = nullptr;
    std::vector<double> history_;
};

const Candidate& Run::evaluate(const double* u) {
    if (!last_.u.empty() && std::equal(last_.u.begin(), last_.u.end(), u))
        return last_; // NLopt asks for the objective and the constraints of one point separately
    Candidate c;
    c.u.assign(u, u + dim());
    std::vector<double> x(dim());
    for (size_t k = 0; k < dim(); ++k) {
        const Variable& v = p_.variables[k];
        x[k] = v.minimum + std::clamp(u[k], 0.0, 1.0) * (v.maximum - v.minimum);
    }
    c.design = p_.design;
    ++evaluations_;
    if (!applyVariables(c.design, p_.variables, x, p_.keep_symmetry)) {
        c.evaluation = evaluateCandidate(c.design, p_.objectives, p_.constraints, &pool_);
        c.valid = c.evaluation.valid;
    }
    if (c.valid) {
        c.score = 0.0;
        for (size_t k = 0; k < p_.objectives.size(); ++k) {
            const ObjectiveTerm& t = p_.objectives[k];
            c.score += t.weight * (maximised(t.kind) ? 1.0 : -1.0) * c.evaluation.objectives[k] / scales_[k];
        }
        c.worst_margin = std::numeric_limits<double>::infinity();
        for (size_t j = 0; j < c.evaluation.rows.size(); ++j) {
            c.worst_margin = std::min(c.worst_margin, c.evaluation.rows[j].margin);
            best_margin_seen_[j] = std::max(best_margin_seen_[j], c.evaluation.rows[j].margin);
        }
    } else {
        ++refused_;
    }
    last_ = std::move(c);
    const bool improved = !have_best_ || better(last_, best_);
    if (improved)
        best_ = last_, have_best_ = true;
    if (stop_.stop_requested())
        cancelled_ = true;
    const bool out_of_budget = (o_.time_budget > 0.0 && elapsed() > o_.time_budget) ||
                               (o_.max_evaluations > 0 && evaluations_ >= o_.max_evaluations);
    if ((cancelled_ || out_of_budget) && current_)
        current_->force_stop();
    report(improved || evaluations_ % 100 == 0);
    return last_;
}

void Run::report(bool force) {
    if (!force)
        return;
    history_.push_back(best_.score);
    if (!progress_)
        return;
    progress_(OptimisationProgress{evaluations_, stage_, best_.score, feasible(best_), best_.worst_margin});
}

double Run::objective(unsigned, const double* u, double*, void* data) {
    return static_cast<Run*>(data)->evaluate(u).score;
}

void Run::constraints(unsigned m, double* result, unsigned, const double* u, double*, void* data) {
    const Candidate& c = static_cast<Run*>(data)->evaluate(u);
    for (unsigned j = 0; j < m; ++j)
        result[j] = c.valid ? -c.evaluation.rows[j].margin : -kRefusedMargin; // NLopt: c(x) ≤ 0
}

void Run::stage(nlopt::algorithm algorithm, const std::vector<double>& start, int max_evaluations,
                double seconds) {
    if (cancelled_ || max_evaluations <= 0 || (o_.time_budget > 0.0 && seconds <= 0.0))
        return;
    nlopt::opt opt(algorithm, static_cast<unsigned>(dim()));
    opt.set_lower_bounds(std::vector<double>(dim(), 0.0));
    opt.set_upper_bounds(std::vector<double>(dim(), 1.0));
    opt.set_max_objective(&Run::objective, this);
    if (!rows_.empty())
        opt.add_inequality_mconstraint(&Run::constraints, this,
                                       std::vector<double>(rows_.size(), o_.feasibility_tolerance));
    opt.set_maxeval(max_evaluations);
    if (o_.time_budget > 0.0)
        opt.set_maxtime(seconds);
    opt.set_xtol_abs(o_.tolerance);
    opt.set_ftol_rel(0.0);
    if (algorithm != nlopt::GN_ISRES)
        opt.set_initial_step(0.05);
    std::vector<double> x = start;
    double value = 0.0;
    current_ = &opt;
    try {
        opt.optimize(x, value);
    } catch (const nlopt::forced_stop&) {
        // cancelled or out of budget: best_ holds the best candidate
    } catch (const nlopt::roundoff_limited&) {
        // converged as far as rounding allows: best_ holds the best candidate
    }
    current_ = nullptr;
}

OptimisationResult Run::run() {
    // The start fixes the scales of the objective terms.
    const CandidateEvaluation start = evaluateCandidate(p_.design, p_.objectives, p_.constraints, &pool_);
    scales_.assign(p_.objectives.size(), 1.0);
    if (start.valid)
        for (size_t k = 0; k < scales_.size(); ++k)
            if (std::abs(start.objectives[k]) > 0.0)
                scales_[k] = std::abs(start.objectives[k]);
    std::vector<double> u0(dim());
    for (size_t k = 0; k < dim(); ++k) {
        const Variable& v = p_.variables[k];
        u0[k] = (v.get(p_.design) - v.minimum) / (v.maximum - v.minimum);
    }
    const Candidate initial = evaluate(u0.data());

    const int total_evaluations =
        o_.max_evaluations > 0 ? o_.max_evaluations : std::numeric_limits<int>::max();
    int global_cap = std::min(o_.global_evaluations,
                              static_cast<int>(o_.global_share * static_cast<double>(total_evaluations)));
    stage_ = 1;
    if (global_cap > 0) {
        nlopt::srand(o_.seed);
        stage(nlopt::GN_ISRES, u0, global_cap, o_.global_share * o_.time_budget);
    }
    global_evaluations_ = evaluations_;
    stage_ = 2;
    stage(rows_.empty() ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA, best_.u, total_evaluations - evaluations_,
          o_.time_budget - elapsed());

    OptimisationResult r;
    r.design = best_.valid ? best_.design : p_.design;
    r.initial_score = initial.score;
    r.score = best_.score;
    r.feasible = feasible(best_);
    r.evaluations = evaluations_;
    r.global_evaluations = global_evaluations_;
    r.refused_evaluations = refused_;
    r.cancelled = cancelled_;
    r.history = history_;
    for (const Variable& v : p_.variables)
        r.variables.push_back({v, v.get(p_.design), v.get(r.design)});
    for (size_t k = 0; k < p_.objectives.size(); ++k)
        r.objectives.push_back({p_.objectives[k], start.valid ? start.objectives[k] : 0.0,
                                best_.valid ? best_.evaluation.objectives[k] : 0.0});
    for (size_t j = 0; j < rows_.size(); ++j) {
        ConstraintResult c;
        c.initial = start.valid ? start.rows[j] : ConstraintValue{rows_[j], kRefusedMargin, 0.0, 0.0, ""};
        c.final =
            best_.valid ? best_.evaluation.rows[j] : ConstraintValue{rows_[j], kRefusedMargin, 0.0, 0.0, ""};
        c.met = c.final.margin >= -o_.feasibility_tolerance;
        c.active = c.met && c.final.margin <= o_.active_tolerance;
        r.constraints.push_back(c);
    }
    if (!r.feasible) {
        if (!best_.valid) {
            r.infeasible_constraint = rows_.empty() ? "design" : rows_.front();
            r.infeasible_message = "no candidate tried was a valid design";
        } else {
            const auto worst = std::ranges::min_element(best_margin_seen_);
            const size_t j = static_cast<size_t>(worst - best_margin_seen_.begin());
            r.infeasible_constraint = rows_[j];
            if (*worst < -o_.feasibility_tolerance)
                r.infeasible_message = "constraint " + rows_[j] + " cannot be met: its best margin over " +
                                       std::to_string(evaluations_) + " candidates was " +
                                       formatValue(*worst);
            else {
                const auto final_worst = std::ranges::min_element(
                    r.constraints, {}, [](const ConstraintResult& c) { return c.final.margin; });
                r.infeasible_constraint = final_worst->final.name;
                r.infeasible_message = "constraint " + final_worst->final.name +
                                       " cannot be met together with the others: its margin is " +
                                       formatValue(final_worst->final.margin);
            }
        }
    }
    r.seconds = elapsed();
    return r;
}

} // namespace

Problems validateProblem(const OptimisationProblem& problem) {
    Problems out;
    auto add = [&](std::string path, std::string message) {
        out.push_back({"", std::move(path), std::move(message)});
    };
    for (Problem& q : validate(problem.design))
        out.push_back(std::move(q));
    if (problem.variables.empty())
        add("vary", "at least one variable is needed");
    std::set<std::string> seen;
    for (const Variable& v : problem.variables) {
        if (!seen.insert(v.name).second)
            add(v.name, "is given twice");
        if (!(v.minimum < v.maximum) || !std::isfinite(v.minimum) || !std::isfinite(v.maximum))
            add(v.name, "bounds must be finite with minimum < maximum, got [" + formatValue(v.minimum) +
                            ", " + formatValue(v.maximum) + "]");
    }
    if (problem.objectives.empty())
        add("objective", "at least one objective is needed");
    for (const ObjectiveTerm& t : problem.objectives)
        if (!(t.weight > 0.0) || !std::isfinite(t.weight))
            add(std::string(enumName(t.kind)),
                "weight must be a finite number > 0, got " + formatValue(t.weight));
    for (const Constraint& c : problem.constraints) {
        const std::string name(enumName(c.kind));
        const double v = c.parameter;
        switch (c.kind) {
        case ConstraintKind::Travel:
            if (!(v >= 0.0 && v < 1.0))
                add(name, "margin must be in [0, 1), got " + formatValue(v));
            break;
        case ConstraintKind::JointSpacing:
            if (!(v > 0.0) || !std::isfinite(v))
                add(name, "spacing must be a finite number > 0 m, got " + formatValue(v));
            break;
        case ConstraintKind::LowestMode:
            if (!(v > 0.0) || !std::isfinite(v))
                add(name, "multiple of the bandwidth must be a finite number > 0, got " + formatValue(v));
            break;
        case ConstraintKind::ActuatorForce:
            break;
        }
    }
    return out;
}

OptimisationResult optimise(const OptimisationProblem& problem, const OptimisationOptions& options,
                            std::stop_token stop, const OptimisationCallback& progress) {
    const Problems problems = validateProblem(problem);
    if (!problems.empty())
        throw StewartError("optimise: " + formatProblem(problems.front()));
    Run run(problem, options, std::move(stop), progress);
    return run.run();
}

} // namespace stewart::optimisation
