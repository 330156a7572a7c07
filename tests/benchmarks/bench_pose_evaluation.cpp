// Benchmarks of one full pose evaluation on the shipped design (the core model). Not run by ctest:
//   build/release/tests/benchmarks/stewart-benchmarks --benchmark_filter=PoseEvaluation
#include "stewart/kinematics/jacobian.h"
#include "stewart/model/design.h"

#include <benchmark/benchmark.h>

namespace {

using namespace stewart;

//! A reproducible off-centre, rotated pose that changes every iteration (defeats caching) [m, rad].
Pose poseFor(const Design& d, int k) {
    const double s = 1e-3 * (k % 97);
    return Pose{0.01 * s, -0.02 * s, d.home_height + 0.005 * s, 0.02 * s, -0.015 * s, 0.03 * s};
}

void evaluate(benchmark::State& state, ConditionMetric metric) {
    const Design d = tabletopDesign();
    PoseEvaluation e;
    int k = 0;
    for (auto _ : state) {
        evaluatePose(d, poseFor(d, k++), e, metric);
        benchmark::DoNotOptimize(e.inverse_condition_number_frobenius);
        benchmark::DoNotOptimize(e.inverse_condition_number_2);
    }
}

void BM_PoseEvaluationFrobenius(benchmark::State& s) {
    evaluate(s, ConditionMetric::Frobenius);
}
void BM_PoseEvaluationBoth(benchmark::State& s) {
    evaluate(s, ConditionMetric::Both);
}
BENCHMARK(BM_PoseEvaluationFrobenius);
BENCHMARK(BM_PoseEvaluationBoth);

} // namespace

BENCHMARK_MAIN();
