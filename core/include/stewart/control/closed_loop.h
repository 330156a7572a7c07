#pragma once
//! The closed loop as the dynamics and requirements views need it (the report's sections, the GUI's Dynamics
//! dock): the linear model at a pose (dynamics/modes.h), the closed-loop poles, the reference → pose
//! frequency response with its −3 dB bandwidths (control/response.h), or a sentence saying why they cannot be
//! computed. The response is computed only for a stable loop: the frequency response of an unstable loop
//! describes no steady state, so `checkClosedLoopStable` is applied before it, and a failing check leaves
//! `response` empty with the check's problem in `why`.
#include "stewart/control/response.h"

#include <optional>
#include <string>
#include <vector>

namespace stewart::control {

struct ClosedLoop {
    std::optional<dynamics::LinearModel> model{}; //!< nullopt: J singular at the pose
    std::vector<Pole> poles{};                    //!< closed-loop poles (empty without a controller)
    std::optional<FrequencyResponse> response{};  //!< reference → pose, when the loop is stable
    std::optional<Problem> instability{};         //!< the stability check's problem (path `control`)
    std::string why{};                            //!< why `response` (or `model`) is absent; else empty
};

//! The closed loop of `design` linearised at `pose` [m, rad], the response at `points` log-spaced frequencies
//! over `range` [Hz]. Refusals (singular pose, no controller, unstable loop) are in `why`, never thrown.
ClosedLoop closedLoopAt(const Design& design, const Pose& pose, int points,
                        FrequencyRange range = kDefaultResponseRange);

//! The same at the design's home pose.
ClosedLoop closedLoopAtHome(const Design& design, int points, FrequencyRange range = kDefaultResponseRange);

//! The smallest −3 dB bandwidth over the six axes [Hz]; nullopt when an axis has none in the range.
std::optional<double> smallestBandwidth(const FrequencyResponse& response);

} // namespace stewart::control
