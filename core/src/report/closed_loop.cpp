#include "stewart/report/closed_loop.h"

#include <algorithm>

namespace stewart::report {

ClosedLoopAtHome closedLoopAtHome(const Design& design, int points) {
    ClosedLoopAtHome out;
    try {
        out.model = dynamics::linearise(design, design.homePose());
    } catch (const StewartError& e) {
        out.why = std::string("the home pose cannot be linearised: ") + e.what();
        return out;
    }
    if (design.control.kind == ControllerKind::None) {
        out.why =
            "no controller (control.kind = none): the actuator forces stay 0, so there is no closed loop";
        return out;
    }
    out.poles = control::closedLoopPoles(design, *out.model);
    if (const auto p = control::checkClosedLoopStable(design, *out.model)) {
        out.why = "the closed loop is unstable: " + p->message;
        return out;
    }
    out.response = control::frequencyResponse(design, *out.model, control::ResponseKind::Reference,
                                              kResponseFrom, kResponseTo, points);
    return out;
}

std::optional<double> smallestBandwidth(const control::FrequencyResponse& response) {
    std::optional<double> smallest;
    for (const auto& b : response.bandwidth) {
        if (!b)
            return std::nullopt;
        smallest = smallest ? std::min(*smallest, *b) : *b;
    }
    return smallest;
}

} // namespace stewart::report
