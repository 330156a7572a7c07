#include "sampler.h"

#include "stewart/model/validation.h"

#include <cmath>
#include <optional>
#include <string>

namespace stewart::workspace::detail {

Workers::Workers(const Design& design, WorkerPool* given, int threads) : pool(given) {
    if (!pool) {
        own = std::make_unique<WorkerPool>(threads);
        pool = own.get();
    }
    scratches.resize(static_cast<size_t>(pool->size()));
    for (auto& scratch : scratches)
        prepareDesign(design, scratch);
}

std::optional<Problem> coordinateToleranceProblem(const std::string& path, double value) {
    if (value > 0.0 && std::isfinite(value))
        return std::nullopt;
    return Problem{"", path, "must be a finite number > 0 m or rad, got " + formatValue(value)};
}

Problems samplingProblems(const Design& design, const Pose& pose, double tolerance, int replicas,
                          std::int64_t min_samples, std::int64_t max_samples, int threads) {
    Problems out = validate(design);
    auto problem = [&](const char* path, const std::string& message) {
        out.push_back(Problem{"", path, message});
    };
    if (!isFinite(pose))
        problem("pose", "must be finite");
    if (!(tolerance >= 0.0))
        problem("tolerance", "must be >= 0, got " + formatValue(tolerance));
    if (auto p = countProblem("replicas", replicas, 2, kMaxReplicas))
        out.push_back(*p);
    if (min_samples < replicas || max_samples < min_samples)
        problem("samples", "need replicas <= min_samples <= max_samples, got " + std::to_string(replicas) +
                               ", " + std::to_string(min_samples) + ", " + std::to_string(max_samples));
    if (auto p = countProblem("max_samples", max_samples, 1, kMaxSamples))
        out.push_back(*p);
    if (auto p = countProblem("threads", threads, 0, kMaxWorkerThreads))
        out.push_back(*p);
    return out;
}

} // namespace stewart::workspace::detail
