// Benchmarks of the catalogues. Not run by ctest:
//   build/release/tests/benchmarks/stewart-benchmarks --benchmark_filter=Catalogue
// - loading the shipped catalogue (four files, 36 entries) from resources/catalogue;
// - the verdicts of every shipped entry on the study's design (componentVerdicts: the design's figures once,
//   then each entry; an actuator with a stiffness and a joint with an axial stiffness each cost one
//   linearisation and modes), what the Components view recomputes on every design edit;
// - θ_req over the reachable workspace (workspace/joint_angle.h) of each kind, and the verdicts with it
//   (the Components dock's "Joint angle over the reachable workspace");
// - the thermal pose error at home (catalogue/plate.h thermalPoseError).
#include "stewart/catalogue/catalogue.h"
#include "stewart/catalogue/verdicts.h"
#include "stewart/workspace/joint_angle.h"

#include <benchmark/benchmark.h>

namespace {

using namespace stewart;
using namespace stewart::catalogue;

const std::filesystem::path kShipped = std::filesystem::path(STEWART_SOURCE_DIR) / "resources" / "catalogue";

void BM_CatalogueLoad(benchmark::State& state) {
    for (auto _ : state) {
        Catalogue c;
        addCatalogueFolder(c, kShipped, "shipped", true);
        benchmark::DoNotOptimize(c.entries.data());
    }
}
BENCHMARK(BM_CatalogueLoad)->Unit(benchmark::kMillisecond);

void BM_CatalogueVerdicts(benchmark::State& state) {
    Catalogue c;
    addCatalogueFolder(c, kShipped, "shipped", true);
    const Design design = tabletopDesign();
    for (auto _ : state) {
        const auto verdicts = componentVerdicts(design, c);
        benchmark::DoNotOptimize(verdicts.data());
    }
    state.counters["entries"] = static_cast<double>(c.entries.size());
}
BENCHMARK(BM_CatalogueVerdicts)->Unit(benchmark::kMillisecond);

//! Argument: the WorkspaceKind (0 position, 1 orientation, 2 full).
void BM_CatalogueJointAngleWorkspace(benchmark::State& state) {
    const Design design = tabletopDesign();
    workspace::JointAngleOptions o;
    o.kind = static_cast<workspace::WorkspaceKind>(state.range(0));
    o.pose = design.homePose();
    std::int64_t evaluations = 0;
    for (auto _ : state) {
        const auto m = workspace::largestJointAngle(design, o);
        evaluations = m.value->evaluations;
        benchmark::DoNotOptimize(m.value->angle);
    }
    state.counters["evaluations"] = static_cast<double>(evaluations);
}
BENCHMARK(BM_CatalogueJointAngleWorkspace)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_CatalogueVerdictsJointAngleWorkspace(benchmark::State& state) {
    Catalogue c;
    addCatalogueFolder(c, kShipped, "shipped", true);
    const Design design = tabletopDesign();
    VerdictSettings settings;
    settings.joint_angle_workspace = workspace::WorkspaceKind::Full;
    for (auto _ : state) {
        const auto verdicts = componentVerdicts(design, c, settings);
        benchmark::DoNotOptimize(verdicts.data());
    }
}
BENCHMARK(BM_CatalogueVerdictsJointAngleWorkspace)->Unit(benchmark::kMillisecond);

void BM_CatalogueThermalPoseError(benchmark::State& state) {
    const Design design = tabletopDesign();
    for (auto _ : state) {
        const auto e = thermalPoseError(design, design.homePose(), 23.6e-6, 23.6e-6, 0.0, 1.0);
        benchmark::DoNotOptimize(e->translation);
    }
}
BENCHMARK(BM_CatalogueThermalPoseError);

} // namespace
