#include "stewart/workspace/dexterity.h"

#include "sampler.h"
#include "stewart/workspace/cell.h"

#include <cmath>
#include <limits>
#include <memory>

namespace stewart::workspace {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

//! 1/κ of the last evaluation in `scratch`, of the requested kind (0 when singular).
double inverseKappa(const CellScratch& scratch, ConditionKind kind) {
    return kind == ConditionKind::Frobenius ? scratch.evaluation.inverse_condition_number_frobenius
                                            : scratch.evaluation.inverse_condition_number_2;
}

struct Acc {
    std::int64_t n = 0, reachable = 0, singular = 0;
    double sum_kappa = 0.0;             // over all samples (infinite once one is singular)
    double sum_inverse_reachable = 0.0; // 1/κ over the reachable samples
    void add(const Acc& o) {
        n += o.n, reachable += o.reachable, singular += o.singular;
        sum_kappa += o.sum_kappa;
        sum_inverse_reachable += o.sum_inverse_reachable;
    }
};

//! Runs doubling rounds of `visit` over the box until done(total) says so; returns false when stopped.
template <class Visit, class Done>
bool sampleUntil(WorkerPool& pool, int dim,
                 const std::vector<std::array<double, kMaxSamplingDimension>>& shifts,
                 std::int64_t min_samples, std::int64_t max_samples, const std::stop_token& stop,
                 std::vector<Acc>& total, Visit&& visit, Done&& done) {
    const std::int64_t R = static_cast<std::int64_t>(shifts.size());
    std::int64_t per_replica = (min_samples + R - 1) / R;
    std::uint64_t first = 1;
    total.assign(shifts.size(), Acc{});
    while (true) {
        bool stopped = false;
        const auto round =
            detail::sampleReplicas<Acc>(pool, dim, shifts, first, per_replica, stop, stopped, visit);
        if (stopped)
            return false;
        for (size_t i = 0; i < total.size(); ++i)
            total[i].add(round[i]);
        first += static_cast<std::uint64_t>(per_replica);
        per_replica = static_cast<std::int64_t>(first - 1);
        if (done(total) || 2 * static_cast<std::int64_t>(first - 1) * R > max_samples)
            return true;
    }
}

struct RatioEstimate {
    std::optional<double> value;
    double error = 0.0;
};

//! Σ sum_inverse_reachable / Σ reachable, error from the spread of the replica ratios.
RatioEstimate gciEstimate(const std::vector<Acc>& total) {
    RatioEstimate e;
    double sum = 0.0;
    std::int64_t count = 0;
    std::vector<double> ratios;
    for (const Acc& a : total) {
        sum += a.sum_inverse_reachable;
        count += a.reachable;
        if (a.reachable > 0)
            ratios.push_back(a.sum_inverse_reachable / static_cast<double>(a.reachable));
    }
    if (count > 0) {
        e.value = sum / static_cast<double>(count);
        e.error = replicaEstimate(ratios).standard_error;
    }
    return e;
}

} // namespace

Result<DexterityResult> dexterity(const Design& design, const DexterityOptions& options, std::stop_token stop,
                                  WorkerPool* pool) {
    Result<DexterityResult> r;
    r.problems = detail::samplingProblems(design, options.pose, options.tolerance, options.replicas,
                                          options.min_samples, options.max_samples, options.threads);
    auto problem = [&](const std::string& path, const std::string& message) {
        r.problems.push_back(Problem{"", path, message});
    };
    for (int k = 0; k < 6; ++k)
        if (!(options.half_ranges[k] >= 0.0) || !std::isfinite(options.half_ranges[k]))
            problem("region", std::string(kPoseCoordinateNames[static_cast<size_t>(k)]) +
                                  ": a half-range must be finite and >= 0, got " +
                                  formatValue(options.half_ranges[k]));
    // (Below 2 it is taken as 2.)
    if (options.face_resolution > kMaxFaceResolution)
        r.problems.push_back(
            *countProblem("face_resolution", options.face_resolution, 2, kMaxFaceResolution));
    if (!r.problems.empty())
        return r;
    detail::Workers workers(design, pool, options.threads);
    pool = workers.pool;
    std::vector<CellScratch>& scratches = workers.scratches;
    const bool two = options.kappa == ConditionKind::Two;

    DexterityResult d;
    d.pose = options.pose;
    d.half_ranges = options.half_ranges;
    d.kappa = options.kappa;
    d.gci_domain = options.gci_domain;
    d.replicas = options.replicas;
    d.seed = options.seed;
    d.tolerance = options.tolerance;

    std::vector<int> coords; // coordinates with a non-zero half-range
    for (int k = 0; k < 6; ++k)
        if (options.half_ranges[k] > 0.0)
            coords.push_back(k);
    const int D = static_cast<int>(coords.size());
    const auto shifts = replicaShifts(options.seed, D == 0 ? 2 : options.replicas);
    auto visitRegion = [&](int worker, const double* u, Acc& a) {
        Pose p = options.pose;
        for (int k = 0; k < D; ++k) {
            const int c = coords[static_cast<size_t>(k)];
            p[c] += (2.0 * u[k] - 1.0) * options.half_ranges[c];
        }
        CellScratch& scratch = scratches[static_cast<size_t>(worker)];
        const ReasonMask m = evaluateReachability(design, p, scratch, two);
        const double inverse = inverseKappa(scratch, options.kappa);
        ++a.n;
        if (m & kSingular || !(inverse > 0.0)) {
            ++a.singular;
            a.sum_kappa = kInf;
        } else {
            a.sum_kappa += 1.0 / inverse;
        }
        if (reachableByLimits(m)) {
            ++a.reachable;
            a.sum_inverse_reachable += (m & kSingular) ? 0.0 : inverse;
        }
    };
    auto diEstimate = [&](const std::vector<Acc>& total) {
        std::vector<double> means;
        for (const Acc& a : total)
            means.push_back(a.sum_kappa / static_cast<double>(a.n));
        const ReplicaEstimate e = replicaEstimate(means);
        d.mean_condition_number = e.mean;
        if (!std::isfinite(e.mean)) {
            d.dexterity_index = 0.0;
            d.dexterity_index_error = 0.0;
        } else {
            d.dexterity_index = 1.0 / e.mean;
            d.dexterity_index_error = e.standard_error / (e.mean * e.mean); // delta method
        }
    };
    auto relativeOk = [&](double value, double error) {
        return value == 0.0 ? error == 0.0 : error <= options.tolerance * std::abs(value);
    };

    std::vector<Acc> total;
    const bool region_gci = options.gci_domain == GciDomain::ReachableRegion;
    const std::int64_t min_samples = D == 0 ? 2 : options.min_samples;
    const std::int64_t max_samples = D == 0 ? 2 : options.max_samples;
    const bool finished = sampleUntil(*pool, std::max(D, 1), shifts, min_samples, max_samples, stop, total,
                                      visitRegion, [&](const std::vector<Acc>& t) {
                                          diEstimate(t);
                                          bool ok = relativeOk(d.dexterity_index, d.dexterity_index_error);
                                          if (region_gci) {
                                              const RatioEstimate g = gciEstimate(t);
                                              ok = ok && (!g.value || relativeOk(*g.value, g.error));
                                          }
                                          return ok;
                                      });
    if (!finished) {
        d.cancelled = true;
        r.value = d;
        return r;
    }
    diEstimate(total);
    Acc all;
    for (const Acc& a : total)
        all.add(a);
    d.samples = all.n;
    d.singular_samples = all.singular;
    d.reachable_fraction = all.n > 0 ? static_cast<double>(all.reachable) / static_cast<double>(all.n) : 0.0;
    d.converged = relativeOk(d.dexterity_index, d.dexterity_index_error);

    if (region_gci) {
        const RatioEstimate g = gciEstimate(total);
        d.global_conditioning_index = g.value;
        d.global_conditioning_index_error = g.error;
        d.converged = d.converged && (!g.value || relativeOk(*g.value, g.error));
    } else {
        if (!reachableByLimits(evaluateReachability(design, options.pose, scratches[0]))) {
            problem("pose", "not reachable: the reachable workspace is grown from a reachable pose");
            return r;
        }
        std::int64_t evaluations = 0;
        d.gci_box = findWorkspaceBox(design, WorkspaceKind::Full, options.pose,
                                     std::max(2, options.face_resolution), evaluations, *pool);
        const CoordinateBox& box = d.gci_box;
        auto visitWorkspace = [&](int worker, const double* u, Acc& a) {
            Pose p = options.pose;
            for (int k = 0; k < 6; ++k)
                p[k] = box.minimum[static_cast<size_t>(k)] +
                       u[k] * (box.maximum[static_cast<size_t>(k)] - box.minimum[static_cast<size_t>(k)]);
            CellScratch& scratch = scratches[static_cast<size_t>(worker)];
            const ReasonMask m = evaluateReachability(design, p, scratch, two);
            ++a.n;
            if (reachableByLimits(m)) {
                ++a.reachable;
                a.sum_inverse_reachable += (m & kSingular) ? 0.0 : inverseKappa(scratch, options.kappa);
            }
        };
        const auto ws_shifts = replicaShifts(options.seed + 1, options.replicas);
        std::vector<Acc> ws_total;
        const bool done = sampleUntil(*pool, 6, ws_shifts, options.min_samples, options.max_samples, stop,
                                      ws_total, visitWorkspace, [&](const std::vector<Acc>& t) {
                                          const RatioEstimate g = gciEstimate(t);
                                          return g.value && relativeOk(*g.value, g.error);
                                      });
        const RatioEstimate g = gciEstimate(ws_total);
        d.global_conditioning_index = g.value;
        d.global_conditioning_index_error = g.error;
        Acc w;
        for (const Acc& a : ws_total)
            w.add(a);
        d.gci_samples = w.n;
        d.gci_reachable_samples = w.reachable;
        d.cancelled = !done;
        d.converged = d.converged && done && g.value && relativeOk(*g.value, g.error);
    }
    r.value = d;
    return r;
}

} // namespace stewart::workspace
