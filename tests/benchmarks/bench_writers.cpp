// Throughput of the writers of results (docs/reliability.md, "Large inputs"; the target is >= 300 MB/s for
// CSV and JSON): the map's CSV (writeMapCsv, what `stewart-cli map --csv` and the heat map's Export CSV
// write), the map's JSON (`stewart-cli map --json`), a design file (serializeDesign), and a simulated run's
// trajectory CSV (control::simulationCsv: `simulate --csv` and the Dynamics dock's Export trajectory). Not
// run by ctest:
//   build/release/tests/benchmarks/stewart-benchmarks --benchmark_filter='Write'
// bytes_per_second is the text made per second on one thread, into a sink that only counts (no disk).
#include "stewart/control/reference.h"
#include "stewart/control/trajectory_csv.h"
#include "stewart/io/design_file.h"
#include "stewart/io/workspace_json.h"
#include "stewart/workspace/map.h"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>

namespace {

using namespace stewart;
using namespace stewart::workspace;

//! A computed `n`×`n` x–y map of the study's design (±50 mm, inverse_condition_number_2): a realistic mix of
//! numbers and empty cells with reasons.
const MapResult& computedMap(int n) {
    static std::map<int, std::unique_ptr<MapResult>> cache;
    auto& slot = cache[n];
    if (!slot) {
        const Design d = tabletopDesign();
        MapSpec spec{d, *makeMapAxis("x", -0.08, 0.08, n).value, *makeMapAxis("y", -0.08, 0.08, n).value,
                     MapMetric::InverseConditionNumber2, std::nullopt};
        slot = std::make_unique<MapResult>(spec);
        MapOptions options;
        options.coarsest_stride = 1;
        computeMap(*slot, options);
    }
    return *slot;
}

void BM_WriteMapCsv(benchmark::State& state) {
    const MapResult& map = computedMap(static_cast<int>(state.range(0)));
    std::int64_t bytes = 0;
    for (auto _ : state) {
        writeMapCsv(map, [&bytes](std::string_view piece) {
            bytes += static_cast<std::int64_t>(piece.size());
            benchmark::DoNotOptimize(piece.data());
            return true;
        });
    }
    state.SetBytesProcessed(bytes);
    state.counters["file_MB"] = static_cast<double>(bytes) / static_cast<double>(state.iterations()) / 1e6;
}
BENCHMARK(BM_WriteMapCsv)->Arg(512)->Unit(benchmark::kMillisecond);

//! As `stewart-cli map --json` prints it: mapToJson(result).dump(-1).
void BM_WriteMapJson(benchmark::State& state) {
    const MapResult& map = computedMap(static_cast<int>(state.range(0)));
    std::int64_t bytes = 0;
    for (auto _ : state) {
        const std::string text = mapToJson(map).dump(-1);
        bytes += static_cast<std::int64_t>(text.size());
        benchmark::DoNotOptimize(text.data());
    }
    state.SetBytesProcessed(bytes);
    state.counters["file_MB"] = static_cast<double>(bytes) / static_cast<double>(state.iterations()) / 1e6;
}
BENCHMARK(BM_WriteMapJson)->Arg(512)->Unit(benchmark::kMillisecond);

//! The streaming map JSON writer (writeMapJson), the same document.
void BM_WriteMapJsonStreaming(benchmark::State& state) {
    const MapResult& map = computedMap(static_cast<int>(state.range(0)));
    std::int64_t bytes = 0;
    for (auto _ : state) {
        writeMapJson(map, [&bytes](std::string_view piece) {
            bytes += static_cast<std::int64_t>(piece.size());
            benchmark::DoNotOptimize(piece.data());
            return true;
        });
    }
    state.SetBytesProcessed(bytes);
    state.counters["file_MB"] = static_cast<double>(bytes) / static_cast<double>(state.iterations()) / 1e6;
}
BENCHMARK(BM_WriteMapJsonStreaming)->Arg(512)->Unit(benchmark::kMillisecond);

//! A design file as Save writes it (serializeDesign of the study's design).
void BM_WriteDesignFile(benchmark::State& state) {
    DesignFile file;
    file.design = tabletopDesign();
    std::int64_t bytes = 0;
    for (auto _ : state) {
        const std::string text = serializeDesign(file);
        bytes += static_cast<std::int64_t>(text.size());
        benchmark::DoNotOptimize(text.data());
    }
    state.SetBytesProcessed(bytes);
}
BENCHMARK(BM_WriteDesignFile)->Unit(benchmark::kMicrosecond);

//! The trajectory CSV of a 0.2 s step run of the study's design (simulated once; 37 fields a sample).
void BM_WriteTrajectoryCsv(benchmark::State& state) {
    static const control::SimulationResult run = [] {
        const Design d = tabletopDesign();
        control::SimulationOptions options;
        options.duration = 0.2;
        const auto reference = control::parseReference("step:z:1e-5:0.001", d.homePose(), options.duration);
        return *control::simulate(d, *reference.value, options).value;
    }();
    std::int64_t bytes = 0;
    for (auto _ : state) {
        const std::string text = control::simulationCsv(run);
        bytes += static_cast<std::int64_t>(text.size());
        benchmark::DoNotOptimize(text.data());
    }
    state.SetBytesProcessed(bytes);
    state.counters["file_MB"] = static_cast<double>(bytes) / static_cast<double>(state.iterations()) / 1e6;
    state.counters["samples"] = static_cast<double>(run.samples.size());
}
BENCHMARK(BM_WriteTrajectoryCsv)->Unit(benchmark::kMillisecond);

} // namespace
