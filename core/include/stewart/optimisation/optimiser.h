#pragma once
//! The general geometry optimiser (NLopt): maximise a weighted sum of objectives (criteria.h) over some
//! variables (variables.h) under constraints, in two stages.
//!
//! The search runs in the unit cube u ∈ [0, 1]ⁿ (x = min + u (max − min)), so one tolerance fits every unit.
//! Score S(x) = Σ_k w_k s_k f_k(x) / |f_k(x0)|, s_k = +1 for a maximised objective and −1 for a minimised
//! one, x0 the starting design (a zero or invalid start value scales by 1): the weights compare relative
//! changes. S is maximised subject to g_j(x) ≥ 0 (the constraint margins).
//!
//! 1. Global: GN_ISRES (Runarsson & Yao's improved stochastic ranking evolution strategy): one of the few
//!    NLopt global algorithms that take nonlinear inequality constraints (GN_ORIG_DIRECT treats them as
//!    a pass/fail of each point, GN_AGS allows at most 10 variables), derivative-free (DI and GCI are
//!    sampled, so gradients are not at hand), seeded through nlopt::srand for a reproducible run (NLopt's
//!    generator is process-wide: two runs at once in one process are not reproducible).
//! 2. Local: from the best point found (or the start, if better), LN_COBYLA when there are constraints
//!    (derivative-free, linear approximations of objective and constraints in a trust region, handles
//!    inequality constraints) or LN_BOBYQA when there are none (quadratic models: converges much faster to
//!    the tight tolerances the study's optimum needs). SLSQP would need finite-difference gradients of
//!    every constraint: 2n more evaluations per step for no better result here.
//! A candidate the design rules refuse (validate fails, J' singular at home, a non-finite figure) scores a
//! penalty far below any real score and violates every constraint by 10: never NaN.
//!
//! Best so far: a feasible candidate (every margin ≥ −feasibility_tolerance) beats an infeasible one; two
//! feasible ones compare by score, two infeasible ones by their worst margin. It is kept through every
//! evaluation, so a cancelled or budget-limited run returns it.

#include "stewart/optimisation/criteria.h"
#include "stewart/optimisation/variables.h"

#include <cstdint>
#include <functional>
#include <stop_token>

namespace stewart::optimisation {

struct OptimisationProblem {
    Design design; //!< the starting design (valid)
    std::vector<Variable> variables;
    std::vector<ObjectiveTerm> objectives; //!< at least one
    std::vector<Constraint> constraints;
    bool keep_symmetry = false; //!< joint coordinates: keep the three-fold symmetry (variables.h)
};

struct OptimisationOptions {
    std::uint64_t seed = 1;              //!< seed of the global stage (nlopt::srand)
    double time_budget = 20.0;           //!< wall-clock budget of both stages together [s]; ≤ 0 = none
    int max_evaluations = 20000;         //!< both stages together; ≤ 0 = none
    double global_share = 0.5;           //!< share of each budget given to the global stage [unitless]
    int global_evaluations = 2000;       //!< cap of the global stage; 0 = skip it
    double tolerance = 1e-10;            //!< local stage: xtol_abs in the unit cube [unitless]
    double feasibility_tolerance = 1e-6; //!< a margin ≥ −this counts as met [unitless]
    double active_tolerance = 1e-3;      //!< a met margin ≤ this is reported as active [unitless]
};

//! What progress callbacks see.
struct OptimisationProgress {
    int evaluations = 0;
    int stage = 0;                  //!< 1 global, 2 local
    double best_score = 0.0;        //!< the best candidate's score S [unitless]
    bool best_feasible = false;     //!< whether the best candidate meets every constraint
    double best_worst_margin = 0.0; //!< its smallest margin [unitless]
};

//! Called from the optimising thread whenever the best candidate improves, and every 100 evaluations.
using OptimisationCallback = std::function<void(const OptimisationProgress&)>;

struct VariableResult {
    Variable variable;
    double initial = 0.0; //!< [SI]
    double final = 0.0;   //!< [SI]
};

struct ObjectiveResult {
    ObjectiveTerm term;
    double initial = 0.0; //!< [unit of the objective]
    double final = 0.0;
};

struct ConstraintResult {
    ConstraintValue initial; //!< at the starting design (margin NaN-free; a refused start has margin −10)
    ConstraintValue final;
    bool met = false;
    bool active = false; //!< met, margin ≤ active_tolerance
};

struct OptimisationResult {
    Design design; //!< the best design found (the start when nothing better was found)
    std::vector<VariableResult> variables;
    std::vector<ObjectiveResult> objectives;
    std::vector<ConstraintResult> constraints;
    double initial_score = 0.0; //!< S at the start [unitless]
    double score = 0.0;         //!< S at the result
    bool feasible = false;      //!< the result meets every constraint
    //! When infeasible: the constraint that cannot be met (the one whose largest margin over every candidate
    //! tried stayed most negative) and a sentence saying so with its margin.
    std::string infeasible_constraint;
    std::string infeasible_message;
    int evaluations = 0;
    int global_evaluations = 0;
    int refused_evaluations = 0; //!< candidates the design rules refused
    double seconds = 0.0;        //!< wall-clock time [s]
    bool cancelled = false;
    std::vector<double> history; //!< best score after each progress report (for a plot)
};

//! Problems of a problem before any run: no variables or objectives, a weight ≤ 0 or not finite, a
//! constraint parameter out of range (travel margin in [0, 1), joint spacing > 0, multiple > 0), an invalid
//! starting design, a variable given twice.
Problems validateProblem(const OptimisationProblem& problem);

//! Run the optimisation. Stops early when `stop` is requested (result.cancelled, the best so far). Throws
//! StewartError for a problem validateProblem rejects.
OptimisationResult optimise(const OptimisationProblem& problem, const OptimisationOptions& options = {},
                            std::stop_token stop = {}, const OptimisationCallback& progress = {});

} // namespace stewart::optimisation
