#pragma once
//! The largest joint angle over the reachable workspace: max over the reachable poses of every base and
//! platform joint angle (the angle between the leg n_i and the plate's normal, kinematics/inverse.h).
//!
//! "Reachable" here is the reachable workspace of reachable.h with the joint-angle limit lifted (the
//! design's limits.joint_angle_max set to π, so that every joint-angle margin is ≥ 0): the leg-length limits
//! and, when limits.leg_diameter > 0, leg–leg interference. The joint angle is what is being measured, so
//! it cannot also bound the set; singular poses are included, as in reachable.h.
//!
//! Method: a maximum over samples underestimates (on the study's design 16 384 Halton samples of the full
//! workspace give 1.213 rad, 200 000 random ones 1.310 rad). So: the box of findWorkspaceBox (grown from
//! `pose`), randomised-Halton samples in it, and from the `starts` best reachable samples of every one of
//! the 12 joints a local constrained maximisation of that joint's angle (NLopt COBYLA with every
//! leg-length and clearance margin ≥ 0 as a constraint, the machinery of the workspace's extent), then one
//! restart of COBYLA from the best answer. The result is a local maximum from the best starts: a farther
//! part of the workspace with a larger angle and no good sample can be missed.

#include "stewart/support/problems.h"
#include "stewart/support/worker_pool.h"
#include "stewart/workspace/reachable.h"

#include <cstdint>
#include <stop_token>

namespace stewart::workspace {

struct JointAngleOptions {
    WorkspaceKind kind = WorkspaceKind::Full; //!< the coordinates that vary (reachable.h)
    Pose pose; //!< the fixed coordinates, and where the box grows from; must be reachable [m, rad]
    std::int64_t samples = 16384; //!< randomised-Halton samples in the box
    std::uint64_t seed = 1;       //!< seed of the Halton shift
    int starts = 3;               //!< local maximisations per joint, from its best samples (≥ 1)
    int face_resolution = 24;     //!< of findWorkspaceBox
    //! Convergence of the maximising pose in each coordinate [m or rad] (COBYLA's xtol_abs).
    double coordinate_tolerance = 1e-9;
    int threads = 0; //!< workers when no pool is given (0 = all cores)
};

struct JointAngleMaximum {
    WorkspaceKind kind = WorkspaceKind::Full;
    double angle = 0.0; //!< the largest joint angle found [rad]
    //! Its convergence: what the final restart of COBYLA still gained, or the spread of the local searches
    //! that ended within 1e-6 rad of `angle` when larger [rad].
    double tolerance = 0.0;
    double sample_maximum = 0.0; //!< the largest angle of the samples alone (≤ angle) [rad]
    Pose pose;                   //!< where `angle` is reached (reachable) [m, rad]
    int leg = 0;                 //!< the leg of that joint, 1 .. 6
    bool platform = false;       //!< the platform joint (else the base joint)
    bool converged = false;      //!< the search that found `angle` and its restart ended on their tolerance
    int starts = 0;              //!< local maximisations run
    int starts_agreeing = 0;     //!< those that ended within 1e-6 rad of `angle`
    CoordinateBox sampling_box;  //!< the box sampled [m, rad]
    std::int64_t samples = 0;
    std::int64_t reachable_samples = 0;
    std::int64_t evaluations = 0; //!< pose evaluations including the box search
    bool cancelled = false;       //!< stopped by the stop token (the samples' maximum only)
};

//! The largest joint angle of `design` over its reachable workspace of `options.kind` (above). Problems:
//! an invalid design, an unreachable or non-finite pose, bad options.
Result<JointAngleMaximum> largestJointAngle(const Design& design, const JointAngleOptions& options,
                                            std::stop_token stop = {}, WorkerPool* pool = nullptr);

} // namespace stewart::workspace
