// Benchmarks of the forward kinematics. Not run by ctest:
//   build/release/tests/benchmarks/stewart-benchmarks --benchmark_filter=Forward
// Tracking from a nearby guess (the previous pose of a 1 kHz sensor loop: the truth moved by ~0.1 mm and
// ~0.1 mrad), tracking from home, and every assembly mode of a general design (Dietmaier's 40-real platform
// and a random general design), the start system solved before timing.
#include "stewart/kinematics/assembly_modes.h"
#include "stewart/kinematics/forward.h"
#include "stewart/model/validation.h"

#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <vector>

namespace {

using namespace stewart;

//! Reproducible poses of the tabletop design within its workspace, and their leg lengths [m, rad].
struct Samples {
    Design design = tabletopDesign();
    std::vector<Pose> poses;
    std::vector<Vector6> lengths;
    Samples() {
        std::mt19937_64 rng(14);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int k = 0; k < 256; ++k) {
            Pose p = design.homePose();
            p.x = 0.02 * u(rng);
            p.y = 0.02 * u(rng);
            p.z += 0.02 * u(rng);
            p.rx = 0.05 * u(rng);
            p.ry = 0.05 * u(rng);
            p.rz = 0.1 * u(rng);
            poses.push_back(p);
            lengths.push_back(legLengths(design, p));
        }
    }
};

void BM_ForwardTrackingNearbyGuess(benchmark::State& state) {
    const Samples s;
    ForwardScratch scratch;
    std::size_t k = 0;
    for (auto _ : state) {
        const std::size_t i = k++ % s.poses.size();
        Pose guess = s.poses[i];
        guess.x += 1e-4;
        guess.rz -= 1e-4;
        const ForwardResult r = forwardKinematics(s.design, s.lengths[i], guess, scratch);
        benchmark::DoNotOptimize(r.pose.x);
    }
}
BENCHMARK(BM_ForwardTrackingNearbyGuess);

void BM_ForwardTrackingFromHome(benchmark::State& state) {
    const Samples s;
    ForwardScratch scratch;
    std::size_t k = 0;
    for (auto _ : state) {
        const std::size_t i = k++ % s.poses.size();
        const ForwardResult r = forwardKinematics(s.design, s.lengths[i], s.design.homePose(), scratch);
        benchmark::DoNotOptimize(r.pose.x);
    }
}
BENCHMARK(BM_ForwardTrackingFromHome);

// One step of the GUI's leg-length drive (DesignDocument::driveLegLengths): follow the assembly mode from a
// sample pose along the straight path to the lengths with leg 1 changed by state.range(0) µm (a slider tick
// is 50 µm at the default ±50 mm range, a typed value may be millimetres).
void BM_ForwardLegDrive(benchmark::State& state) {
    const Samples s;
    const double change = 1e-6 * static_cast<double>(state.range(0));
    std::size_t k = 0;
    for (auto _ : state) {
        const std::size_t i = k++ % s.poses.size();
        std::array<Vector6, 2> path{s.lengths[i], s.lengths[i]};
        path[1][0] += change;
        const ContinuationResult r = followAssemblyMode(s.design, path, s.poses[i]);
        benchmark::DoNotOptimize(r.s_stop);
    }
}
BENCHMARK(BM_ForwardLegDrive)->Arg(50)->Arg(5000)->Unit(benchmark::kMicrosecond);

//! Dietmaier (1998): 40 real postures (tests/core/test_forward.cpp has the data and its source).
void BM_ForwardAllModesDietmaier(benchmark::State& state) {
    Design d;
    d.kind = GeometryKind::General;
    d.base_joints << 0, 1.107915, 0.549094, 0.735077, 0.514188, 0.590473, //
        0, 0, 0.756063, -0.223935, -0.526063, 0.094733,                   //
        0, 0, 0, 0.525991, -0.368418, -0.205018;
    d.platform_joints << 0, 0.542805, 0.956919, 0.665885, 0.478359, -0.137087, //
        0, 0, -0.528915, -0.353482, 1.158742, -0.235121,                       //
        0, 0, 0, 1.402538, 0.107672, 0.353913;
    d.home_height = 1.0;
    d.weighting_length = 1.0;
    Vector6 l;
    l << 1, 0.645275, 1.086284, 1.503439, 1.281933, 0.771071;
    benchmark::DoNotOptimize(assemblyModesStartSolutionCount());
    for (auto _ : state) {
        const AssemblyModesResult r = assemblyModes(d, l);
        benchmark::DoNotOptimize(r.solutions.data());
    }
}
BENCHMARK(BM_ForwardAllModesDietmaier)->Unit(benchmark::kMillisecond);

void BM_ForwardAllModesRandomGeneral(benchmark::State& state) {
    std::mt19937_64 rng(1998);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Joints b, a;
    for (int i = 0; i < 6; ++i) {
        b.col(i) << 0.4 * u(rng), 0.4 * u(rng), 0.08 * u(rng);
        a.col(i) << 0.2 * u(rng), 0.2 * u(rng), 0.08 * u(rng);
    }
    const Design d = *makeGeneralDesign(b, a, 0.45, 0.2).value;
    const Vector6 l = legLengths(d, Pose{0.02, -0.01, 0.47, 0.1, -0.05, 0.2});
    benchmark::DoNotOptimize(assemblyModesStartSolutionCount());
    for (auto _ : state) {
        const AssemblyModesResult r = assemblyModes(d, l);
        benchmark::DoNotOptimize(r.solutions.data());
    }
}
BENCHMARK(BM_ForwardAllModesRandomGeneral)->Unit(benchmark::kMillisecond);

} // namespace
