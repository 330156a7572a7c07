// Benchmarks of the general optimiser. Not run by ctest:
//   build/release/tests/benchmarks/stewart-benchmarks --benchmark_filter=Optimisation
// - evaluations per second of each objective alone (evaluateCandidate of the shipped design, one term, no
//   constraint) and of the travel constraint;
// - the time to the study's optimum (h = √3 r_a; evaluation budget only, so reproducible) and to the
//   realistic problem's result (tests/support optimisation_problems.h, docs/optimisation.md; target < 30 s).
#include "stewart/optimisation/optimiser.h"
#include "stewart/test/optimisation_problems.h"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace stewart;
using namespace stewart::optimisation;

void OptimisationObjective(benchmark::State& state) {
    const auto kind = static_cast<ObjectiveKind>(state.range(0));
    const Design d = tabletopDesign();
    WorkerPool pool(1);
    const std::vector<ObjectiveTerm> terms{{kind, 1.0}};
    for (auto _ : state)
        benchmark::DoNotOptimize(evaluateCandidate(d, terms, {}, &pool));
    state.SetLabel(std::string(enumName(kind)));
    state.counters["evaluations_per_s"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(OptimisationObjective)
    ->DenseRange(0, int(std::size(kObjectiveKindNames)) - 1)
    ->Unit(benchmark::kMicrosecond);

void OptimisationTravelConstraint(benchmark::State& state) {
    const Design d = tabletopDesign();
    const std::vector<Constraint> c{{ConstraintKind::Travel, 0.05}};
    for (auto _ : state)
        benchmark::DoNotOptimize(evaluateCandidate(d, {}, c));
    state.counters["evaluations_per_s"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(OptimisationTravelConstraint)->Unit(benchmark::kMicrosecond);

void OptimisationStudyOptimum(benchmark::State& state) {
    const OptimisationProblem p = test::studyProblem(std::sqrt(3.0) * 0.15);
    OptimisationOptions o;
    o.time_budget = 0.0;
    o.global_evaluations = 1000;
    OptimisationResult r;
    for (auto _ : state)
        r = optimise(p, o);
    state.counters["evaluations"] = r.evaluations;
    state.counters["r_b_error"] = std::abs(r.design.symmetric.base_radius - 0.30);
}
BENCHMARK(OptimisationStudyOptimum)->Unit(benchmark::kMillisecond)->Iterations(3);

void OptimisationRealisticProblem(benchmark::State& state) {
    const OptimisationProblem p = test::realisticProblem();
    OptimisationOptions o;
    o.time_budget = 0.0;
    o.max_evaluations = static_cast<int>(state.range(0));
    o.global_evaluations = static_cast<int>(state.range(0)) / 2;
    OptimisationResult r;
    for (auto _ : state)
        r = optimise(p, o);
    state.counters["evaluations"] = r.evaluations;
    state.counters["feasible"] = r.feasible;
    state.counters["score"] = r.score;
    state.counters["lowest_mode_Hz"] = r.objectives[0].final;
    state.counters["gci"] = r.objectives[1].final;
}
BENCHMARK(OptimisationRealisticProblem)->Arg(3000)->Arg(20000)->Unit(benchmark::kMillisecond)->Iterations(1);

} // namespace
