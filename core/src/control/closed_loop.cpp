#include "stewart/control/closed_loop.h"

#include <algorithm>

namespace stewart::control {

ClosedLoop closedLoopAt(const Design& design, const Pose& pose, int points, FrequencyRange range) {
    ClosedLoop out;
    try {
        out.model = dynamics::linearise(design, pose);
    } catch (const StewartError& e) {
        const char* which = pose == design.homePose() ? "the home pose" : "the pose";
        out.why = std::string(which) + " cannot be linearised: " + e.what();
        return out;
    }
    if (design.control.kind == ControllerKind::None) {
        out.why =
            "no controller (control.kind = none): the actuator forces stay 0, so there is no closed loop";
        return out;
    }
    out.poles = closedLoopPoles(design, *out.model);
    if (const auto p = checkClosedLoopStable(design, *out.model)) {
        out.why = "the closed loop is unstable: " + p->message;
        out.instability = p;
        return out;
    }
    out.response =
        frequencyResponse(design, *out.model, ResponseKind::Reference, range.from, range.to, points);
    return out;
}

ClosedLoop closedLoopAtHome(const Design& design, int points, FrequencyRange range) {
    return closedLoopAt(design, design.homePose(), points, range);
}

std::optional<double> smallestBandwidth(const FrequencyResponse& response) {
    std::optional<double> smallest;
    for (const auto& b : response.bandwidth) {
        if (!b)
            return std::nullopt;
        smallest = smallest ? std::min(*smallest, *b) : *b;
    }
    return smallest;
}

} // namespace stewart::control
