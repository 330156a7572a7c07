#include "stewart/workspace/joint_angle.h"

#include "local_maximum.h"
#include "sampler.h"
#include "stewart/kinematics/inverse.h"
#include "stewart/model/validation.h"
#include "stewart/support/limits.h"
#include "stewart/workspace/margin.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

namespace stewart::workspace {

namespace {

constexpr int kJointCount = 2 * kLegCount; //!< joints 0..5 at the base, 6..11 at the platform
constexpr int kMaxStarts = 16;
constexpr double kAgreement = 1e-6; //!< starts within this of the best agree [rad]
constexpr std::int64_t kSamplesPerRound = 1 << 16;

//! Joint `j`'s angle in `legs` [rad].
double jointAngle(const LegState& legs, int j) {
    return j < kLegCount ? legs.base_joint_angles[j] : legs.platform_joint_angles[j - kLegCount];
}

struct Candidate {
    double angle = -1.0;
    Pose pose;
};

//! The kMaxStarts best reachable samples of every joint, and the counts.
struct Best {
    std::int64_t n = 0, reachable = 0;
    std::array<std::array<Candidate, kMaxStarts>, kJointCount> joints{};
    void offer(int j, double angle, const Pose& p) {
        auto& list = joints[static_cast<std::size_t>(j)];
        if (!(angle > list.back().angle))
            return;
        std::size_t i = list.size() - 1;
        for (; i > 0 && list[i - 1].angle < angle; --i)
            list[i] = list[i - 1];
        list[i] = Candidate{angle, p};
    }
    void add(const Best& o) {
        n += o.n, reachable += o.reachable;
        for (int j = 0; j < kJointCount; ++j)
            for (const Candidate& c : o.joints[static_cast<std::size_t>(j)])
                if (c.angle >= 0.0)
                    offer(j, c.angle, c.pose);
    }
};

} // namespace

Result<JointAngleMaximum> largestJointAngle(const Design& design, const JointAngleOptions& options,
                                            std::stop_token stop, WorkerPool* pool) {
    Result<JointAngleMaximum> r;
    r.problems = validate(design);
    auto problem = [&](const std::string& path, const std::string& message) {
        r.problems.push_back(Problem{"", path, message});
    };
    if (!isFinite(options.pose))
        problem("pose", "must be finite");
    for (auto p : {countProblem("samples", options.samples, 1, kMaxSamples),
                   countProblem("starts", options.starts, 1, kMaxStarts),
                   countProblem("face_resolution", options.face_resolution, 2, kMaxFaceResolution),
                   countProblem("threads", options.threads, 0, kMaxWorkerThreads)})
        if (p)
            r.problems.push_back(*p);
    if (auto p = detail::coordinateToleranceProblem("coordinate_tolerance", options.coordinate_tolerance))
        r.problems.push_back(*p);
    if (!r.problems.empty())
        return r;
    // The set: the design's limits without the joint-angle limit (every angle is ≤ π).
    Design lifted = design;
    lifted.limits.joint_angle_max = std::numbers::pi;
    {
        LegState legs;
        inverseKinematics(lifted, options.pose, legs);
        if (!(limitMargin(lifted, legs) >= 0.0)) {
            problem("pose", "not reachable under the leg-length and interference limits: the workspace is "
                            "grown from a reachable pose");
            return r;
        }
    }
    detail::Workers workers(lifted, pool, options.threads);
    pool = workers.pool;

    JointAngleMaximum m;
    m.kind = options.kind;
    const std::vector<int> coords = workspaceCoordinates(options.kind);
    const std::size_t D = coords.size();
    m.sampling_box =
        findWorkspaceBox(lifted, options.kind, options.pose, options.face_resolution, m.evaluations, *pool);
    const CoordinateBox& box = m.sampling_box;

    std::vector<LegState> legs(static_cast<std::size_t>(pool->size()));
    bool stopped = false;
    const auto shifts = replicaShifts(options.seed, 1);
    // In rounds, so that the per-chunk candidate lists stay a few MB whatever the sample count.
    Best all;
    for (std::int64_t done = 0; done < options.samples && !stopped;) {
        const std::int64_t count = std::min(kSamplesPerRound, options.samples - done);
        const auto round = detail::sampleReplicas<Best>(
            *pool, static_cast<int>(D), shifts, static_cast<std::uint64_t>(done) + 1, count, stop, stopped,
            [&](int worker, const double* u, Best& b) {
                Pose p = options.pose;
                for (std::size_t k = 0; k < D; ++k)
                    p[coords[k]] = box.minimum[k] + u[k] * (box.maximum[k] - box.minimum[k]);
                LegState& l = legs[static_cast<std::size_t>(worker)];
                inverseKinematics(lifted, p, l);
                ++b.n;
                if (!(limitMargin(lifted, l) >= 0.0))
                    return;
                ++b.reachable;
                for (int j = 0; j < kJointCount; ++j)
                    b.offer(j, jointAngle(l, j), p);
            });
        all.add(round.front());
        done += count;
    }
    m.samples = all.n;
    m.reachable_samples = all.reachable;
    m.evaluations += all.n;
    // The start pose is reachable: it is a candidate too.
    LegState at_pose;
    inverseKinematics(lifted, options.pose, at_pose);
    m.pose = options.pose;
    for (int j = 0; j < kJointCount; ++j) {
        const Candidate& c = all.joints[static_cast<std::size_t>(j)][0];
        const double here = jointAngle(at_pose, j);
        if (here > m.angle)
            m.angle = here, m.pose = options.pose, m.leg = j % kLegCount + 1, m.platform = j >= kLegCount;
        if (c.angle > m.angle)
            m.angle = c.angle, m.pose = c.pose, m.leg = j % kLegCount + 1, m.platform = j >= kLegCount;
    }
    m.sample_maximum = m.angle;
    if (stopped) {
        m.cancelled = true;
        r.value = m;
        return r;
    }

    // A local maximisation of each joint's angle from its best samples; the best answer is kept.
    bool found = false, found_converged = false;
    std::vector<double> values;
    for (int j = 0; j < kJointCount && !m.cancelled; ++j) {
        LegState l;
        const detail::PoseObjective angle = [&](const Pose& p) {
            inverseKinematics(lifted, p, l);
            return jointAngle(l, j);
        };
        for (int s = 0; s < options.starts; ++s) {
            const Candidate& c = all.joints[static_cast<std::size_t>(j)][static_cast<std::size_t>(s)];
            if (c.angle < 0.0)
                break;
            if (stop.stop_requested()) {
                m.cancelled = true;
                break;
            }
            const detail::LocalMaximum local =
                detail::maximiseOnReachable(lifted, coords, angle, c.pose, box.minimum, box.maximum,
                                            options.coordinate_tolerance, m.evaluations);
            ++m.starts;
            values.push_back(local.value);
            if (local.value >= m.angle) {
                m.angle = local.value, m.pose = local.pose;
                m.leg = j % kLegCount + 1, m.platform = j >= kLegCount;
                found = true;
                found_converged = local.converged;
            }
        }
    }
    if (found && !m.cancelled) {
        // One restart from the answer (a fresh trust region): what it still gains is the tolerance.
        const int j = (m.platform ? kLegCount : 0) + m.leg - 1;
        LegState l;
        const detail::PoseObjective angle = [&](const Pose& p) {
            inverseKinematics(lifted, p, l);
            return jointAngle(l, j);
        };
        const detail::LocalMaximum again =
            detail::maximiseOnReachable(lifted, coords, angle, m.pose, box.minimum, box.maximum,
                                        options.coordinate_tolerance, m.evaluations);
        m.tolerance = again.value - m.angle;
        m.angle = again.value;
        m.pose = again.pose;
        m.converged = found_converged && again.converged;
    }
    // The tolerance: what the restart gained, or the spread of the searches that agree, if larger.
    for (double v : values)
        if (v >= m.angle - kAgreement) {
            ++m.starts_agreeing;
            m.tolerance = std::max(m.tolerance, m.angle - v);
        }
    r.value = m;
    return r;
}

} // namespace stewart::workspace
