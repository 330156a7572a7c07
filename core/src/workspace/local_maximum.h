#pragma once
// Private to the workspace module: the local constrained maximisation over the reachable set that refines a
// sampled maximum (the workspace's extent in reachable.cpp, the largest joint angle in joint_angle.cpp).

#include "stewart/model/design.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace stewart::workspace::detail {

//! A function of the pose to maximise [any unit]; it should be smooth near the maximum.
using PoseObjective = std::function<double(const Pose&)>;

struct LocalMaximum {
    Pose pose;              //!< reachable (limitMargin ≥ 0), never worse than the start [m, rad]
    double value = 0.0;     //!< objective(pose)
    bool converged = false; //!< COBYLA stopped on its tolerance (not on the evaluation cap or round-off)
};

//! The largest `objective` over the reachable set of `design` near `start` (a reachable pose): NLopt COBYLA
//! on the coordinates `coords` (the others stay at `start`'s) within `lower` .. `upper` (one entry per
//! coordinate of `coords`) [m, rad], with every limit margin of
//! limitMargins ≥ 0 as its own constraint, to `tolerance` in the coordinates [m or rad]. COBYLA's answer
//! may lie just outside a limit: it is bisected back towards `start` until reachable, and `start` is
//! returned when that is no better. `evaluations` counts the pose evaluations.
LocalMaximum maximiseOnReachable(const Design& design, const std::vector<int>& coords,
                                 const PoseObjective& objective, const Pose& start,
                                 const std::vector<double>& lower, const std::vector<double>& upper,
                                 double tolerance, std::int64_t& evaluations);

} // namespace stewart::workspace::detail
