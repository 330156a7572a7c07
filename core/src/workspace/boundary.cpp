#include "stewart/workspace/boundary.h"
#include "stewart/model/validation.h"

#include "sampler.h"
#include "stewart/kinematics/interference.h"
#include "stewart/support/limits.h"
#include "stewart/workspace/reachable.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

namespace stewart::workspace {

double WorkspaceGrid::nodeVolume() const {
    return static_cast<double>(reachable_nodes) * spacing * spacing * spacing;
}

Result<WorkspaceGrid> sampleWorkspaceGrid(const Design& design, const Pose& pose,
                                          const WorkspaceGridOptions& options, std::stop_token stop,
                                          WorkerPool* pool) {
    Result<WorkspaceGrid> r;
    r.problems = validate(design);
    if (!isFinite(pose))
        r.problems.push_back(Problem{"", "pose", "must be finite"});
    if (auto p = countProblem("resolution", options.resolution, 4, kMaxGridResolution))
        r.problems.push_back(*p);
    if (auto p = countProblem("face_resolution", options.face_resolution, 2, kMaxFaceResolution))
        r.problems.push_back(*p);
    if (auto p = countProblem("threads", options.threads, 0, kMaxWorkerThreads))
        r.problems.push_back(*p);
    if (!r.problems.empty())
        return r;
    detail::Workers workers(design, pool, options.threads);
    const ReasonMask at_pose = evaluateReachability(design, pose, workers.scratches[0]);
    if (!reachableByLimits(at_pose)) {
        r.problems.push_back(Problem{"", "pose",
                                     "not reachable (" + std::string(reasonName(primaryReason(at_pose))) +
                                         "): the workspace is grown from a reachable pose"});
        return r;
    }

    WorkspaceGrid g;
    g.pose = pose;
    const CoordinateBox box = findWorkspaceBox(design, WorkspaceKind::Position, pose, options.face_resolution,
                                               g.evaluations, *workers.pool);
    double longest = 0.0;
    for (int k = 0; k < 3; ++k)
        longest = std::max(longest, box.maximum[k] - box.minimum[k]);
    if (!(longest > 0.0) || !std::isfinite(longest)) {
        r.problems.push_back(Problem{"", "pose",
                                     "the workspace at this orientation has no extent (box edge " +
                                         formatValue(longest) + " m)"});
        return r;
    }
    // resolution nodes along the longest edge, one of them outside the box on either side.
    g.spacing = longest / (options.resolution - 3);
    for (int k = 0; k < 3; ++k) {
        const double extent = box.maximum[k] - box.minimum[k];
        const int inner = std::max(1, static_cast<int>(std::ceil(extent / g.spacing - 1e-9)));
        g.counts[static_cast<size_t>(k)] = inner + 3;
        const double centre = 0.5 * (box.minimum[k] + box.maximum[k]);
        g.origin[k] = centre - 0.5 * (inner + 2) * g.spacing;
    }
    const int nx = g.counts[0], ny = g.counts[1], nz = g.counts[2];
    g.margin.assign(static_cast<size_t>(nx) * static_cast<size_t>(ny) * static_cast<size_t>(nz), 0.0f);

    // One task per (j, k) row of nodes; per-worker LegState, no allocation per node.
    std::vector<LegState> legs(static_cast<size_t>(workers.pool->size()));
    std::vector<std::int64_t> reachable(legs.size(), 0);
    std::atomic<int> next{0};
    std::atomic<bool> stopped{false};
    const int rows = ny * nz;
    workers.pool->run([&](int worker) {
        LegState& state = legs[static_cast<size_t>(worker)];
        Pose p = pose;
        for (int row = next.fetch_add(1); row < rows; row = next.fetch_add(1)) {
            if (stop.stop_requested()) {
                stopped.store(true);
                return;
            }
            const int j = row % ny, k = row / ny;
            for (int i = 0; i < nx; ++i) {
                const Vector3 t = g.position(i, j, k);
                p.x = t.x(), p.y = t.y(), p.z = t.z();
                inverseKinematics(design, p, state);
                double m = limitMargin(design, state);
                if (!std::isfinite(m))
                    m = -1.0; // a degenerate leg (zero length): outside
                g.margin[g.index(i, j, k)] = static_cast<float>(m);
                reachable[static_cast<size_t>(worker)] += m >= 0.0;
            }
        }
    });
    g.evaluations += static_cast<std::int64_t>(g.margin.size());
    for (std::int64_t n : reachable)
        g.reachable_nodes += n;
    g.cancelled = stopped.load();
    r.value = std::move(g);
    return r;
}

} // namespace stewart::workspace
