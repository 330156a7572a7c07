#include "stewart/workspace/reachable.h"

#include "local_maximum.h"
#include "sampler.h"
#include "stewart/workspace/cell.h"
#include "stewart/workspace/margin.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>

namespace stewart::workspace {

std::vector<int> workspaceCoordinates(WorkspaceKind kind) {
    switch (kind) {
    case WorkspaceKind::Position:
        return {0, 1, 2};
    case WorkspaceKind::Orientation:
        return {3, 4, 5};
    case WorkspaceKind::Full:
        break;
    }
    return {0, 1, 2, 3, 4, 5};
}

std::string_view workspaceVolumeUnit(WorkspaceKind kind) {
    switch (kind) {
    case WorkspaceKind::Position:
        return "m^3";
    case WorkspaceKind::Orientation:
        return "rad^3";
    case WorkspaceKind::Full:
        break;
    }
    return "m^3 rad^3";
}

double CoordinateBox::volume() const {
    double v = 1.0;
    for (size_t k = 0; k < minimum.size(); ++k)
        v *= maximum[k] - minimum[k];
    return v;
}

namespace {

//! The largest `sign` × q[coords[k]] over the reachable set near `start` (a reachable pose), to `tolerance`
//! in the coordinates (local_maximum.h); never worse than `start`.
double extremeCoordinate(const Design& design, const std::vector<int>& coords, std::size_t k, double sign,
                         const Pose& start, const CoordinateBox& box, double tolerance,
                         std::int64_t& evaluations, bool& converged) {
    const int coordinate = coords[k];
    const detail::LocalMaximum m = detail::maximiseOnReachable(
        design, coords, [&](const Pose& p) { return sign * p[coordinate]; }, start, box.minimum, box.maximum,
        tolerance, evaluations);
    converged = m.converged;
    return m.pose[coordinate];
}

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Caps {
    std::vector<double> lo, hi;
};

//! Bounds no reachable pose can pass: |t| ≤ ℓ_max + max|a_i| + max|b_i| (every leg is at most ℓ_max
//! long); rx, rz within ±π and ry within ±π/2 cover every orientation once.
Caps coordinateCaps(const Design& design, const std::vector<int>& coords) {
    const double reach = design.limits.leg_length_max + design.platform_joints.colwise().norm().maxCoeff() +
                         design.base_joints.colwise().norm().maxCoeff();
    Caps c;
    for (int k : coords) {
        const double cap = k < 3 ? reach : (k == 4 ? std::numbers::pi / 2 : std::numbers::pi);
        c.lo.push_back(-cap);
        c.hi.push_back(cap);
    }
    return c;
}

bool reachableAt(const Design& design, const Pose& pose, CellScratch& scratch) {
    return reachableByLimits(evaluateReachability(design, pose, scratch));
}

//! Is any sample of face (k, side) of `box` reachable? Samples: a grid of res^(D−1) cell centres for D ≤ 3,
//! res² Halton points for higher D.
bool faceHasReachable(const Design& design, const std::vector<int>& coords, const Pose& pose,
                      const CoordinateBox& box, size_t k, bool upper, int res, std::int64_t& evaluations,
                      WorkerPool& pool, std::vector<CellScratch>& scratches) {
    const size_t D = coords.size();
    const int others = static_cast<int>(D) - 1;
    std::int64_t points = 1;
    const bool grid = others <= 2;
    if (grid)
        for (int i = 0; i < others; ++i)
            points *= res;
    else
        points = static_cast<std::int64_t>(res) * res;
    std::atomic<std::int64_t> next{0};
    std::atomic<bool> found{false};
    std::atomic<std::int64_t> count{0};
    pool.run([&](int worker) {
        CellScratch& scratch = scratches[static_cast<size_t>(worker)];
        std::int64_t local = 0;
        while (!found.load(std::memory_order_relaxed)) {
            const std::int64_t i = next.fetch_add(1, std::memory_order_relaxed);
            if (i >= points)
                break;
            Pose p = pose;
            p[coords[k]] = upper ? box.maximum[k] : box.minimum[k];
            std::int64_t rest = i;
            int o = 0;
            for (size_t j = 0; j < D; ++j) {
                if (j == k)
                    continue;
                double u;
                if (grid) {
                    u = (static_cast<double>(rest % res) + 0.5) / res;
                    rest /= res;
                } else {
                    u = haltonCoordinate(static_cast<std::uint64_t>(i + 1), o);
                }
                ++o;
                p[coords[j]] = box.minimum[j] + u * (box.maximum[j] - box.minimum[j]);
            }
            ++local;
            if (reachableAt(design, p, scratch))
                found.store(true, std::memory_order_relaxed);
        }
        count.fetch_add(local);
    });
    evaluations += count.load();
    return found.load();
}

} // namespace

CoordinateBox findWorkspaceBox(const Design& design, WorkspaceKind kind, const Pose& pose, int res,
                               std::int64_t& evaluations, WorkerPool& pool) {
    const std::vector<int> coords = workspaceCoordinates(kind);
    const size_t D = coords.size();
    std::vector<CellScratch> scratches(static_cast<size_t>(pool.size()));
    for (auto& scratch : scratches)
        prepareDesign(design, scratch);
    if (!reachableAt(design, pose, scratches[0]))
        throw StewartError("findWorkspaceBox: the pose is not reachable");
    ++evaluations;
    const Caps caps = coordinateCaps(design, coords);
    CoordinateBox box;
    for (size_t k = 0; k < D; ++k) {
        const double c = pose[coords[k]];
        const double delta = coords[k] < 3 ? 1e-3 * design.limits.leg_length_max : 1e-3;
        box.minimum.push_back(std::max(caps.lo[k], std::min(c, caps.hi[k]) - delta));
        box.maximum.push_back(std::min(caps.hi[k], std::max(c, caps.lo[k]) + delta));
    }
    // Grow: push out every face that still has a reachable sample, doubling its distance from the pose.
    for (int iteration = 0; iteration < 80; ++iteration) {
        bool grew = false;
        for (size_t k = 0; k < D; ++k)
            for (bool upper : {false, true}) {
                const double c = pose[coords[k]];
                double& face = upper ? box.maximum[k] : box.minimum[k];
                const double cap = upper ? caps.hi[k] : caps.lo[k];
                if (face == cap)
                    continue;
                if (!faceHasReachable(design, coords, pose, box, k, upper, res, evaluations, pool, scratches))
                    continue;
                face = c + 2.0 * (face - c);
                face = upper ? std::min(face, cap) : std::max(face, cap);
                grew = true;
            }
        if (!grew)
            break;
    }
    // Shrink to the reachable samples of a first sampling plus a margin of about two sample spacings.
    const std::int64_t n0 = 4096;
    std::vector<double> rlo(D, kInf), rhi(D, -kInf);
    for (size_t k = 0; k < D; ++k)
        rlo[k] = rhi[k] = pose[coords[k]];
    struct Bounds {
        std::vector<double> lo, hi;
        void add(const Bounds& o) {
            if (lo.empty()) {
                *this = o;
                return;
            }
            for (size_t k = 0; k < o.lo.size(); ++k)
                lo[k] = std::min(lo[k], o.lo[k]), hi[k] = std::max(hi[k], o.hi[k]);
        }
    };
    bool stopped = false;
    const std::vector<std::array<double, kMaxSamplingDimension>> no_shift(
        1, std::array<double, kMaxSamplingDimension>{});
    const auto bounds = detail::sampleReplicas<Bounds>(
        pool, static_cast<int>(D), no_shift, 1, n0, std::stop_token{}, stopped,
        [&](int worker, const double* u, Bounds& b) {
            Pose p = pose;
            for (size_t k = 0; k < D; ++k)
                p[coords[k]] = box.minimum[k] + u[k] * (box.maximum[k] - box.minimum[k]);
            if (!reachableAt(design, p, scratches[static_cast<size_t>(worker)]))
                return;
            if (b.lo.empty())
                b.lo.assign(D, kInf), b.hi.assign(D, -kInf);
            for (size_t k = 0; k < D; ++k)
                b.lo[k] = std::min(b.lo[k], p[coords[k]]), b.hi[k] = std::max(b.hi[k], p[coords[k]]);
        });
    evaluations += n0;
    if (!bounds.front().lo.empty())
        for (size_t k = 0; k < D; ++k)
            rlo[k] = std::min(rlo[k], bounds.front().lo[k]), rhi[k] = std::max(rhi[k], bounds.front().hi[k]);
    const double spacing = 1.0 / std::pow(static_cast<double>(n0), 1.0 / static_cast<double>(D));
    CoordinateBox tight = box;
    for (size_t k = 0; k < D; ++k) {
        const double margin = 2.0 * spacing * (box.maximum[k] - box.minimum[k]);
        tight.minimum[k] = std::max(box.minimum[k], rlo[k] - margin);
        tight.maximum[k] = std::min(box.maximum[k], rhi[k] + margin);
    }
    // A face of the shrunk box with a reachable sample moves back towards the grown box.
    for (int iteration = 0; iteration < 8; ++iteration) {
        bool moved = false;
        for (size_t k = 0; k < D; ++k)
            for (bool upper : {false, true}) {
                double& face = upper ? tight.maximum[k] : tight.minimum[k];
                const double outer = upper ? box.maximum[k] : box.minimum[k];
                if (face == outer)
                    continue;
                if (!faceHasReachable(design, coords, pose, tight, k, upper, res, evaluations, pool,
                                      scratches))
                    continue;
                face = iteration < 4 ? 0.5 * (face + outer) : outer;
                moved = true;
            }
        if (!moved)
            break;
    }
    return tight;
}

Result<WorkspaceVolume> reachableWorkspace(const Design& design, const WorkspaceOptions& options,
                                           std::stop_token stop, WorkerPool* pool) {
    Result<WorkspaceVolume> r;
    r.problems = detail::samplingProblems(design, options.pose, options.tolerance, options.replicas,
                                          options.min_samples, options.max_samples, options.threads);
    auto problem = [&](const std::string& path, const std::string& message) {
        r.problems.push_back(Problem{"", path, message});
    };
    if (auto p = countProblem("face_resolution", options.face_resolution, 2, kMaxFaceResolution))
        r.problems.push_back(*p);
    if (auto p = detail::coordinateToleranceProblem("extent_tolerance", options.extent_tolerance))
        r.problems.push_back(*p);
    if (!r.problems.empty())
        return r;
    detail::Workers workers(design, pool, options.threads);
    pool = workers.pool;
    std::vector<CellScratch>& scratches = workers.scratches;
    const ReasonMask at_pose = evaluateReachability(design, options.pose, scratches[0]);
    if (!reachableByLimits(at_pose)) {
        problem("pose", "not reachable (" + std::string(reasonName(primaryReason(at_pose))) +
                            "): the workspace is grown from a reachable pose");
        return r;
    }

    WorkspaceVolume v;
    v.kind = options.kind;
    v.pose = options.pose;
    v.replicas = options.replicas;
    v.seed = options.seed;
    v.tolerance = options.tolerance;
    const std::vector<int> coords = workspaceCoordinates(options.kind);
    const size_t D = coords.size();
    v.sampling_box =
        findWorkspaceBox(design, options.kind, options.pose, options.face_resolution, v.evaluations, *pool);
    const CoordinateBox& box = v.sampling_box;
    const double box_volume = box.volume();

    struct Acc {
        std::int64_t n = 0, reachable = 0, singular = 0;
        std::array<double, 6> lo{kInf, kInf, kInf, kInf, kInf, kInf};
        std::array<double, 6> hi{-kInf, -kInf, -kInf, -kInf, -kInf, -kInf};
        std::array<Pose, 6> lo_pose{}, hi_pose{}; //!< the samples where lo and hi were found
        void add(const Acc& o) {
            n += o.n, reachable += o.reachable, singular += o.singular;
            for (size_t k = 0; k < 6; ++k) {
                if (o.lo[k] < lo[k])
                    lo[k] = o.lo[k], lo_pose[k] = o.lo_pose[k];
                if (o.hi[k] > hi[k])
                    hi[k] = o.hi[k], hi_pose[k] = o.hi_pose[k];
            }
        }
    };
    const auto shifts = replicaShifts(options.seed, options.replicas);
    std::vector<Acc> total(shifts.size());
    const std::int64_t R = options.replicas;
    std::int64_t per_replica = (options.min_samples + R - 1) / R;
    std::uint64_t first = 1;
    while (true) {
        bool stopped = false;
        const auto round = detail::sampleReplicas<Acc>(
            *pool, static_cast<int>(D), shifts, first, per_replica, stop, stopped,
            [&](int worker, const double* u, Acc& a) {
                Pose p = options.pose;
                for (size_t k = 0; k < D; ++k)
                    p[coords[k]] = box.minimum[k] + u[k] * (box.maximum[k] - box.minimum[k]);
                const ReasonMask m = evaluateReachability(design, p, scratches[static_cast<size_t>(worker)]);
                ++a.n;
                if (!reachableByLimits(m))
                    return;
                ++a.reachable;
                if (m & kSingular)
                    ++a.singular;
                for (size_t k = 0; k < D; ++k) {
                    if (p[coords[k]] < a.lo[k])
                        a.lo[k] = p[coords[k]], a.lo_pose[k] = p;
                    if (p[coords[k]] > a.hi[k])
                        a.hi[k] = p[coords[k]], a.hi_pose[k] = p;
                }
            });
        if (stopped) {
            v.cancelled = true;
            break;
        }
        for (size_t i = 0; i < total.size(); ++i)
            total[i].add(round[i]);
        first += static_cast<std::uint64_t>(per_replica);
        per_replica = static_cast<std::int64_t>(first - 1); // doubling

        std::vector<double> volumes;
        for (const Acc& a : total)
            volumes.push_back(box_volume * static_cast<double>(a.reachable) / static_cast<double>(a.n));
        const ReplicaEstimate e = replicaEstimate(volumes);
        v.volume = e.mean;
        v.volume_error = e.standard_error;
        v.converged = v.volume > 0.0 && v.volume_error <= options.tolerance * v.volume;
        const std::int64_t samples = static_cast<std::int64_t>(first - 1) * R;
        if (v.converged || 2 * samples > options.max_samples)
            break;
    }
    Acc all;
    for (const Acc& a : total)
        all.add(a);
    v.samples = all.n;
    v.reachable_samples = all.reachable;
    v.singular_samples = all.singular;
    v.evaluations += all.n;
    if (all.reachable > 0) {
        v.singular_fraction = static_cast<double>(all.singular) / static_cast<double>(all.reachable);
        std::vector<double> fractions;
        for (const Acc& a : total)
            if (a.reachable > 0)
                fractions.push_back(static_cast<double>(a.singular) / static_cast<double>(a.reachable));
        v.singular_fraction_error = replicaEstimate(fractions).standard_error;
    }
    for (size_t k = 0; k < D; ++k) {
        v.bounding_box.minimum.push_back(all.reachable > 0 ? all.lo[k] : options.pose[coords[k]]);
        v.bounding_box.maximum.push_back(all.reachable > 0 ? all.hi[k] : options.pose[coords[k]]);
    }
    // The extent: refined from the outermost samples (not when cancelled or nothing was reachable, where it
    // is the samples' box with tolerance 0 = not refined).
    v.extent = v.bounding_box;
    v.extent_tolerance = 0.0;
    if (all.reachable > 0 && !v.cancelled) {
        bool converged = true;
        for (size_t k = 0; k < D; ++k) {
            bool low = false, high = false;
            v.extent.minimum[k] = extremeCoordinate(design, coords, k, -1.0, all.lo_pose[k], box,
                                                    options.extent_tolerance, v.evaluations, low);
            v.extent.maximum[k] = extremeCoordinate(design, coords, k, +1.0, all.hi_pose[k], box,
                                                    options.extent_tolerance, v.evaluations, high);
            converged = converged && low && high;
        }
        v.extent_converged = converged;
        v.extent_tolerance = options.extent_tolerance;
    }
    r.value = v;
    return r;
}

} // namespace stewart::workspace
