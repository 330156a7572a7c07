#include "stewart/control/tuning.h"
#include "stewart/control/request_limits.h"
#include "stewart/control/response.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <limits>
#include <numbers>

namespace stewart::control {

namespace {

constexpr double kModalDamping = 0.5;
//! The linear bandwidth aimed at, over the target, so the simulation at the target clears −3 dB.
constexpr double kBandwidthMargin = 1.1;

double smallestBandwidth(const Design& d, const dynamics::LinearModel& m, double target) {
    const FrequencyResponse fr =
        frequencyResponse(d, m, ResponseKind::Reference, target * 1e-4, target * 20, 300);
    double lowest = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < 6; ++k) {
        // No crossing: below −3 dB from the start (a bandwidth under the range) or never (above it).
        const double none = fr.magnitude.front()[static_cast<Eigen::Index>(k)] < 0.5 ? 0.0 : target * 20;
        lowest = std::min(lowest, fr.bandwidth[k].value_or(none));
    }
    return lowest;
}

double smallestDamping(const Design& d, const dynamics::LinearModel& m) {
    double lowest = 1.0;
    for (const Pole& p : closedLoopPoles(d, m))
        lowest = std::min(lowest, p.damping_ratio);
    return lowest;
}

//! Amplitude ratio of the simulated motion on `axis` to the reference sine at `f`.
double simulatedRatio(const Design& d, int axis, double amplitude, double f, SimulationStatus& status) {
    Reference ref;
    ref.kind = ReferenceKind::Sine;
    ref.start = d.homePose();
    ref.axis = axis;
    ref.amplitude = amplitude;
    ref.frequency = f;
    SimulationOptions options;
    options.duration = 20 / f;
    options.output_rate = std::max(50 * f, d.control.sample_rate > 0 ? d.control.sample_rate : 50 * f);
    const auto run = simulate(d, ref, options);
    if (!run.ok()) {
        status = SimulationStatus::Diverged;
        return 0.0;
    }
    status = run.value->status;
    // Least squares of y = a sin + b cos + c over the last half.
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (const SimulationSample& s : run.value->samples) {
        if (s.time < options.duration / 2)
            continue;
        const double w = 2 * std::numbers::pi * f * s.time;
        const Eigen::Vector3d phi(std::sin(w), std::cos(w), 1.0);
        A += phi * phi.transpose();
        rhs += phi * (s.pose[axis] - ref.start[axis]);
    }
    const Eigen::Vector3d c = A.ldlt().solve(rhs);
    return std::hypot(c[0], c[1]) / amplitude;
}

} // namespace

Result<TuningResult> tune(const Design& design, double bandwidth) {
    Result<TuningResult> out;
    if (auto p = checkTuneRequest(bandwidth)) {
        out.problems.push_back(*p);
        return out;
    }
    Design d = design;
    d.control.kind = ControllerKind::Pid;
    const dynamics::LinearModel model = dynamics::linearise(d, d.homePose());
    const dynamics::Modes modes = dynamics::naturalModes(model);
    // kd: modal damping of the lowest mode.
    const Vector6 phi = modes.shapes.col(0);
    const double omega1 = 2 * std::numbers::pi * modes.frequencies[0];
    const double jj = (model.jacobian * phi).squaredNorm();
    // The damping margin: the smaller of 0.2 and half the least-damped open-loop mode's ratio.
    const double margin = std::min(kDampingRatioCap, 0.5 * modes.damping_ratios.minCoeff());
    d.control.kp = 0.0;
    d.control.ki = 0.0;
    const double kd_modal =
        std::max(0.0, 2 * kModalDamping * omega1 * phi.dot(model.mass_matrix * phi) / jj - d.struts.damping);
    // The largest kd up to kd_modal that keeps the margin (the delay turns derivative action on the high
    // modes into negative damping).
    double kd_lo = 0.0, kd_hi = kd_modal;
    d.control.kd = kd_hi;
    if (smallestDamping(d, model) < margin) {
        for (int it = 0; it < 30; ++it) {
            d.control.kd = 0.5 * (kd_lo + kd_hi);
            (smallestDamping(d, model) >= margin ? kd_lo : kd_hi) = d.control.kd;
        }
        d.control.kd = kd_lo;
    }
    // ki by bisection in log space.
    const double k = d.struts.stiffness;
    double lo = 1e-3 * k * 2 * std::numbers::pi * bandwidth, hi = 1e2 * k * 2 * std::numbers::pi * bandwidth;
    TuningResult t;
    t.target_bandwidth = bandwidth;
    auto acceptable = [&](double ki, bool& damping_limited) {
        d.control.ki = ki;
        if (smallestDamping(d, model) < margin) {
            damping_limited = true;
            return false;
        }
        damping_limited = false;
        return smallestBandwidth(d, model, bandwidth) <= kBandwidthMargin * bandwidth;
    };
    bool limited = false;
    if (!acceptable(lo, limited)) {
        out.problems.push_back({"", "bandwidth",
                                "no integral gain meets the damping margin " + formatValue(margin) + " at " +
                                    formatValue(bandwidth) + " Hz"});
        return out;
    }
    for (int it = 0; it < 40; ++it) {
        const double mid = std::sqrt(lo * hi);
        bool dl = false;
        if (acceptable(mid, dl))
            lo = mid;
        else {
            hi = mid;
            limited = dl;
        }
    }
    d.control.ki = lo;
    const FrequencyResponse fr =
        frequencyResponse(d, model, ResponseKind::Reference, bandwidth / 100, bandwidth * 20, 400);
    t.linear_bandwidth = fr.bandwidth;
    t.minimum_damping_ratio = smallestDamping(d, model);
    t.damping_margin = margin;
    double lowest = std::numeric_limits<double>::infinity();
    for (const auto& b : fr.bandwidth)
        lowest = std::min(lowest, b.value_or(0.0));
    t.limited_by_damping = limited && lowest < bandwidth;
    t.controller = d.control;
    bool all = true;
    for (int axis = 0; axis < 6; ++axis) {
        const double amplitude =
            0.1 * (axis < 3 ? d.requirements.linear_travel_pp : d.requirements.angular_travel_pp);
        SimulationStatus status = SimulationStatus::Completed;
        t.simulated_amplitude_ratio[axis] = simulatedRatio(d, axis, amplitude, bandwidth, status);
        all = all && status == SimulationStatus::Completed &&
              t.simulated_amplitude_ratio[axis] >= 1 / std::sqrt(2.0);
        if (status != SimulationStatus::Completed)
            t.note = "the simulation on axis " +
                     std::string(kPoseCoordinateNames[static_cast<size_t>(axis)]) +
                     " stopped: " + std::string(enumName(status));
    }
    t.simulation_meets_target = all;
    if (t.note.empty())
        t.note = t.limited_by_damping ? "the integral gain is limited by the closed-loop damping margin " +
                                            formatValue(margin) + " below the target"
                                      : "the integral gain reaches the target on the linear model";
    out.value = t;
    return out;
}

} // namespace stewart::control
