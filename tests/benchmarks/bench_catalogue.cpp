// Benchmarks of the catalogues (issue 13). Not run by ctest:
//   build/release/tests/benchmarks/stewart-benchmarks --benchmark_filter=Catalogue
// - loading the shipped catalogue (four files, 36 entries) from resources/catalogue;
// - the verdicts of every shipped entry on the study's design (componentVerdicts: the design's figures once,
//   then each entry; an actuator with a stiffness and a joint with an axial stiffness each cost one
//   linearisation and modes), what the Components view recomputes on every design edit.
#include "stewart/catalogue/catalogue.h"
#include "stewart/catalogue/verdicts.h"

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

} // namespace
