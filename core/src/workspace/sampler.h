#pragma once
// Private to the workspace module: randomised-QMC sampling of a box on a WorkerPool, reproducible whatever
// the number of workers (fixed chunks, reduced in order).

#include "stewart/support/limits.h"
#include "stewart/support/sampling.h"
#include "stewart/support/worker_pool.h"
#include "stewart/workspace/cell.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <stop_token>
#include <vector>

namespace stewart::workspace::detail {

//! The workers of one computation: the given pool, or one of `threads` workers owned here, and one
//! CellScratch per worker prepared for `design`.
struct Workers {
    Workers(const Design& design, WorkerPool* given, int threads);
    std::unique_ptr<WorkerPool> own;
    WorkerPool* pool = nullptr;
    std::vector<CellScratch> scratches;
};

//! The checks every sampled integral makes: the design's (validate), then a finite pose, tolerance ≥ 0,
//! 2 .. kMaxReplicas replicas, replicas ≤ min_samples ≤ max_samples ≤ kMaxSamples, 0 .. kMaxWorkerThreads
//! threads (support/limits.h).
Problems samplingProblems(const Design& design, const Pose& pose, double tolerance, int replicas,
                          std::int64_t min_samples, std::int64_t max_samples, int threads);

//! A problem at `path` unless `value` is a finite number > 0: a search's tolerance on a pose coordinate
//! [m or rad].
std::optional<Problem> coordinateToleranceProblem(const std::string& path, double value);

inline constexpr std::int64_t kChunk = 256;

//! For each replica r, points index first .. first+count-1 of its shifted Halton sequence in [0,1)^dim:
//! visit(worker, u, acc) accumulates into an Acc (which has `void add(const Acc&)`). Returns one Acc per
//! replica; `stopped` is set (and the result incomplete) when the stop token fires.
template <class Acc, class Visit>
std::vector<Acc> sampleReplicas(WorkerPool& pool, int dim,
                                const std::vector<std::array<double, kMaxSamplingDimension>>& shifts,
                                std::uint64_t first, std::int64_t count, const std::stop_token& stop,
                                bool& stopped, Visit&& visit) {
    const std::int64_t chunks = (count + kChunk - 1) / kChunk;
    const std::int64_t replicas = static_cast<std::int64_t>(shifts.size());
    const std::int64_t tasks = chunks * replicas;
    std::vector<Acc> partial(static_cast<size_t>(tasks));
    std::atomic<std::int64_t> next{0};
    std::atomic<bool> halt{false};
    pool.run([&](int worker) {
        double u[kMaxSamplingDimension];
        while (true) {
            const std::int64_t task = next.fetch_add(1, std::memory_order_relaxed);
            if (task >= tasks)
                return;
            if (stop.stop_requested()) {
                halt.store(true);
                return;
            }
            const std::int64_t replica = task / chunks;
            const std::int64_t chunk = task % chunks;
            const std::int64_t begin = chunk * kChunk;
            const std::int64_t end = std::min(count, begin + kChunk);
            Acc& acc = partial[static_cast<size_t>(task)];
            for (std::int64_t i = begin; i < end; ++i) {
                shiftedHaltonPoint(first + static_cast<std::uint64_t>(i), dim,
                                   shifts[static_cast<size_t>(replica)], u);
                visit(worker, u, acc);
            }
        }
    });
    stopped = halt.load();
    std::vector<Acc> out(static_cast<size_t>(replicas));
    for (std::int64_t t = 0; t < tasks; ++t)
        out[static_cast<size_t>(t / chunks)].add(partial[static_cast<size_t>(t)]);
    return out;
}

} // namespace stewart::workspace::detail
