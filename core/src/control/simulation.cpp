#include "stewart/control/simulation.h"
#include "stewart/control/pid.h"
#include "stewart/control/request_limits.h"
#include "stewart/control/response.h"
#include "stewart/kinematics/limits.h"

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <deque>
#include <numbers>
#include <random>
#include <sstream>

namespace stewart::control {

namespace {

// State layout: t (3), quaternion w x y z (4), v (6), actual actuator forces (6), analog integrators (6),
// analog derivative-filter states (6).
constexpr int kT = 0, kQ = 3, kV = 7, kF = 13, kZ = 19, kW = 25, kStateSize = 31;
using State = std::array<double, kStateSize>;

Vector3 vec3(const State& x, int at) {
    return {x[static_cast<size_t>(at)], x[static_cast<size_t>(at + 1)], x[static_cast<size_t>(at + 2)]};
}
Vector6 vec6(const State& x, int at) {
    Vector6 v;
    for (int k = 0; k < 6; ++k)
        v[k] = x[static_cast<size_t>(at + k)];
    return v;
}
template <class V> void put(State& x, int at, const V& v) {
    for (int k = 0; k < v.size(); ++k)
        x[static_cast<size_t>(at + k)] = v[k];
}

dynamics::BodyPose bodyPose(const State& x) {
    Eigen::Quaterniond q(x[kQ], x[kQ + 1], x[kQ + 2], x[kQ + 3]);
    return {q.normalized().toRotationMatrix(), vec3(x, kT)};
}

Vector6 clampForces(const Vector6& f, double fmax, Vector6& sign) {
    Vector6 out;
    for (int i = 0; i < 6; ++i) {
        out[i] = std::clamp(f[i], -fmax, fmax);
        sign[i] = f[i] > fmax ? 1.0 : f[i] < -fmax ? -1.0 : 0.0;
    }
    return out;
}

//! Everything the right-hand side needs, and the sensor.
struct Plant {
    const Design& design;
    Vector6 home;
    bool analog = false, control = true, lag = false;
    double wa = 0, wf = 0;
    Vector6 command = Vector6::Zero(); //!< digital: the held (delayed) actuator command [N]
    Vector6 feedforward = Vector6::Zero();
    Vector6 reference_lengths = Vector6::Zero();
    Vector6 measured_offset = Vector6::Zero(); //!< analog: noise and quantisation held over a step [m]
    dynamics::EquationOfMotion eom{};

    Vector6 analogCommand(const State& x, const Vector6& measured, Vector6& sign) const {
        const Controller& c = design.control;
        const Vector6 e = reference_lengths - measured;
        const Vector6 d = wf * (measured - vec6(x, kW));
        return clampForces(c.kp * e + c.ki * vec6(x, kZ) - c.kd * d + feedforward, design.struts.force_max,
                           sign);
    }

    void operator()(const State& x, State& dx, double /*t*/) {
        const dynamics::BodyPose p = bodyPose(x);
        const Vector6 v = vec6(x, kV);
        dynamics::evaluateEquationOfMotion(design, p, v, eom);
        Vector6 f_cmd = command, sign = Vector6::Zero();
        if (analog && control) {
            const Vector6 measured = eom.legs.lengths + measured_offset;
            f_cmd = analogCommand(x, measured, sign);
            const Vector6 e = reference_lengths - measured;
            for (int i = 0; i < 6; ++i) {
                dx[static_cast<size_t>(kZ + i)] = sign[i] * e[i] > 0 ? 0.0 : e[i];
                dx[static_cast<size_t>(kW + i)] = wf * (measured[i] - x[static_cast<size_t>(kW + i)]);
            }
        } else {
            for (int i = 0; i < 12; ++i)
                dx[static_cast<size_t>(kZ + i)] = 0.0;
        }
        const Vector6 f = lag ? vec6(x, kF) : f_cmd;
        for (int i = 0; i < 6; ++i)
            dx[static_cast<size_t>(kF + i)] = lag ? wa * (f_cmd[i] - f[i]) : 0.0;
        const Vector6 u = dynamics::legForces(design.struts, f, eom.legs.lengths, home, eom.leg_speeds);
        const Vector6 a = dynamics::acceleration(eom, u, Vector6::Zero());
        put(dx, kT, v.head<3>());
        // q̇ = ½ (0, ω) ⊗ q, ω in B.
        const Eigen::Quaterniond q(x[kQ], x[kQ + 1], x[kQ + 2], x[kQ + 3]);
        const Eigen::Quaterniond w(0, v[3], v[4], v[5]);
        const Eigen::Quaterniond qd = w * q;
        dx[kQ] = 0.5 * qd.w();
        dx[kQ + 1] = 0.5 * qd.x();
        dx[kQ + 2] = 0.5 * qd.y();
        dx[kQ + 3] = 0.5 * qd.z();
        put(dx, kV, a);
    }
};

double quantise(double value, const std::optional<double>& step) {
    return step ? *step * std::round(value / *step) : value;
}

void summarise(const Design& design, const Reference& ref, const Vector6& home, SimulationResult& r) {
    SimulationSummary& s = r.summary;
    s.axis = ref.mainAxis();
    s.force_max = design.struts.force_max;
    const auto& samples = r.samples;
    if (samples.empty())
        return;
    double legs_sq = 0;
    for (const SimulationSample& x : samples) {
        for (int k = 0; k < 6; ++k) {
            const double e = x.pose[k] - x.pose_reference[k];
            s.rms_tracking_error[k] += e * e;
        }
        legs_sq += x.leg_length_errors.squaredNorm();
        s.peak_actuator_force = std::max(s.peak_actuator_force, x.actuator_forces.cwiseAbs().maxCoeff());
        s.peak_stroke = std::max(s.peak_stroke, (x.leg_lengths - home).cwiseAbs().maxCoeff());
        bool any = false;
        for (bool b : x.saturated)
            any = any || b;
        s.saturated_samples += any ? 1 : 0;
    }
    const double n = static_cast<double>(samples.size());
    s.rms_tracking_error = (s.rms_tracking_error / n).cwiseSqrt();
    s.rms_leg_length_error = std::sqrt(legs_sq / (6 * n));
    if (ref.kind != ReferenceKind::Step || ref.amplitude == 0)
        return;
    const int k = s.axis;
    const double A = ref.amplitude, y0 = ref.start[k];
    std::optional<double> t10, t90;
    double peak = 0;
    for (const SimulationSample& x : samples) {
        if (x.time < ref.step_time)
            continue;
        const double y = (x.pose[k] - y0) / A;
        if (!t10 && y >= 0.1)
            t10 = x.time;
        if (!t90 && y >= 0.9)
            t90 = x.time;
        peak = std::max(peak, y);
    }
    if (t10 && t90)
        s.rise_time = *t90 - *t10;
    s.overshoot = std::max(0.0, peak - 1.0);
    // Settled: over the last 10 % of the run (the samples the error averages) the main axis stays within
    // 2 % of the step of where it ends, and at the rate it moves there it would stay within that band over a
    // run as long again. A response still rising (or creeping) or ringing there has no steady state, so
    // neither a settling time nor a steady-state error ("not settled"); one that settled away from the step
    // (a loop without integral action) has its error.
    const size_t tail = std::max<size_t>(1, samples.size() / 10);
    const SimulationSample& first = samples[samples.size() - tail];
    const SimulationSample& last = samples.back();
    const double band = 0.02 * std::abs(A);
    s.settled = true;
    for (size_t i = samples.size() - tail; i < samples.size(); ++i)
        s.settled = *s.settled && std::abs(samples[i].pose[k] - last.pose[k]) <= band;
    if (last.time > first.time) {
        const double rate = (last.pose[k] - first.pose[k]) / (last.time - first.time); // [m/s or rad/s]
        s.settled = *s.settled && std::abs(rate) * (last.time - samples.front().time) <= band;
    }
    if (!*s.settled)
        return;
    std::optional<double> last_out;
    for (const SimulationSample& x : samples)
        if (x.time >= ref.step_time && std::abs((x.pose[k] - y0) / A - 1.0) > 0.02)
            last_out = x.time;
    const double dt = samples.size() > 1 ? samples[1].time - samples[0].time : 0.0;
    if (!last_out)
        s.settling_time = 0.0;
    else if (*last_out < samples.back().time - 0.5 * dt)
        s.settling_time = *last_out + dt - ref.step_time;
    double mean = 0;
    for (size_t i = samples.size() - tail; i < samples.size(); ++i)
        mean += samples[i].pose[k] - y0;
    s.steady_state_error = A - mean / static_cast<double>(tail);
}

} // namespace

Result<SimulationResult> simulate(const Design& design, const Reference& reference,
                                  const SimulationOptions& options) {
    Result<SimulationResult> out;
    auto problem = [&](const std::string& path, const std::string& what) {
        out.problems.push_back({"", path, what});
    };
    if (auto p = checkSimulationRequest(options.duration, options.output_rate)) {
        out.problems.push_back(*p);
        return out;
    }
    const Controller& c = design.control;
    const bool control = c.kind == ControllerKind::Pid;
    const bool analog = c.sample_rate <= 0;
    const double T = analog ? 0.0 : 1.0 / c.sample_rate;
    if (auto p = checkReference(design, reference, options.duration,
                                std::min(analog ? 1e-4 : T, 1.0 / options.output_rate)))
        out.problems.push_back(*p);
    if (!out.problems.empty())
        return out;
    dynamics::LinearModel model;
    try {
        model = dynamics::linearise(design, reference.start);
    } catch (const StewartError& e) {
        problem("pose", e.what());
        return out;
    }
    if (auto p = checkClosedLoopStable(design, model)) {
        out.problems.push_back(*p);
        return out;
    }
    // The fastest physical time constant sets the Runge–Kutta step (|λ| h ≤ 1): the open-loop poles (struts,
    // actuator lag) and, for analog control, the closed-loop poles and the derivative filter. A digital
    // controller's own dynamics are not integrated (it updates at samples), so they do not count.
    Design passive = design;
    passive.control.kind = ControllerKind::None;
    double fastest = 0;
    for (const Pole& p : closedLoopPoles(passive, model)) // the struts and the actuator lag
        fastest = std::max(fastest, std::abs(p.value));
    if (analog && control) {
        for (const Pole& p : closedLoopPoles(design, model))
            fastest = std::max(fastest, std::abs(p.value));
        fastest = std::max(fastest, 2 * std::numbers::pi * c.derivative_filter);
    }
    const double h_max = fastest > 0 ? 1.0 / fastest : 1e-4;
    // Analog: the largest step ≤ h_max that divides 100 µs, so output samples at rates dividing 10 kHz fall
    // on steps (and runs at different rates share their sample times).
    const double interval = analog ? 1.0 / (1e4 * std::ceil(1e-4 / h_max)) : T;
    const int substeps = analog ? 1 : std::max(1, static_cast<int>(std::ceil(T / h_max)));
    const double h = interval / substeps;

    SimulationResult& r = out.value.emplace();
    r.integration_step = h;
    Plant plant{.design = design, .home = dynamics::homeLegLengths(design)};
    plant.analog = analog;
    plant.control = control;
    plant.lag = design.struts.actuator_bandwidth.has_value();
    plant.wa = plant.lag ? 2 * std::numbers::pi * *design.struts.actuator_bandwidth : 0.0;
    plant.wf = 2 * std::numbers::pi * c.derivative_filter;

    // Start at rest at the reference's start pose, held there: the actuators begin with the holding forces
    // (the integrators with them when there is no feedforward), so the run starts in equilibrium.
    const Vector6 hold0 = dynamics::holdingForces(design, dynamics::BodyPose::fromPose(reference.start));
    State x{};
    const dynamics::BodyPose p0 = dynamics::BodyPose::fromPose(reference.start);
    put(x, kT, p0.translation);
    const Eigen::Quaterniond q0(p0.rotation);
    x[kQ] = q0.w(), x[kQ + 1] = q0.x(), x[kQ + 2] = q0.y(), x[kQ + 3] = q0.z();
    LegState legs, reference_legs;
    auto referenceLengths = [&](double t) {
        inverseKinematics(design, reference.at(t), reference_legs);
        return Vector6(reference_legs.lengths);
    };
    auto feedforward = [&](double t) -> Vector6 {
        if (!control || !c.gravity_feedforward)
            return Vector6::Zero();
        return dynamics::holdingForces(design, dynamics::BodyPose::fromPose(reference.at(t)));
    };
    const Vector6 start_ff = feedforward(0);
    const Vector6 bias0 =
        control ? Vector6(hold0 - start_ff) : Vector6(Vector6::Zero()); // the integrator's start
    if (plant.lag)
        put(x, kF, control ? hold0 : Vector6::Zero());
    if (analog && control && c.ki > 0)
        put(x, kZ, bias0 / c.ki);
    if (analog) // the derivative filter at rest on the first measurement (no kick)
        put(x, kW, legLengths(design, reference.start));

    std::mt19937_64 rng(options.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    const auto& sensor = design.sensors.leg_length;
    auto measure = [&](const Vector6& lengths) {
        Vector6 y;
        for (int i = 0; i < 6; ++i) {
            const double noisy = lengths[i] + (sensor.noise_rms ? *sensor.noise_rms * normal(rng) : 0.0);
            y[i] = quantise(noisy, sensor.resolution);
        }
        return y;
    };
    auto measuredLengths = [&](const State& s) {
        inverseKinematics(design, bodyPose(s).pose(), legs);
        return Vector6(legs.lengths);
    };

    DigitalPid pid(c);
    std::deque<Vector6> queue;
    Vector6 sat_sign = Vector6::Zero();
    if (!analog) {
        pid.reset(measure(measuredLengths(x)));
        for (int k = 0; k < c.delay_samples; ++k)
            queue.push_back(control ? hold0 : Vector6::Zero());
        plant.command = control ? hold0 : Vector6::Zero();
    }
    boost::numeric::odeint::runge_kutta4<State> stepper;

    const double output_dt = 1.0 / options.output_rate;
    double next_output = 0.0;
    const long long steps = static_cast<long long>(std::ceil(options.duration / interval - 1e-9));
    long long progress_every = std::max<long long>(1, steps / 100);
    std::vector<Violation> violations;
    for (long long k = 0; k <= steps; ++k) {
        const double t = static_cast<double>(k) * interval;
        plant.reference_lengths = referenceLengths(t);
        plant.feedforward = feedforward(t);
        // One inverse kinematics of the state per sample: the sensor's truth and the limit check.
        const Pose pose_now = bodyPose(x).pose();
        inverseKinematics(design, pose_now, legs);
        const Vector6 true_lengths = legs.lengths;
        Vector6 applied = plant.lag ? vec6(x, kF) : plant.command;
        std::array<bool, 6> saturated{};
        if (control) {
            if (analog) {
                plant.measured_offset = measure(true_lengths) - true_lengths;
                Vector6 sign;
                const Vector6 cmd = plant.analogCommand(x, true_lengths + plant.measured_offset, sign);
                if (!plant.lag)
                    applied = cmd;
                for (int i = 0; i < 6; ++i)
                    saturated[static_cast<size_t>(i)] = sign[i] != 0;
            } else {
                Vector6 raw = pid.update(plant.reference_lengths, measure(true_lengths), sat_sign) + bias0 +
                              plant.feedforward;
                Vector6 sign;
                const Vector6 cmd = clampForces(raw, design.struts.force_max, sign);
                sat_sign = sign;
                for (int i = 0; i < 6; ++i)
                    saturated[static_cast<size_t>(i)] = sign[i] != 0;
                queue.push_back(cmd);
                plant.command = queue.front();
                queue.pop_front();
                if (!plant.lag)
                    applied = plant.command;
            }
        }
        // Stop on divergence or on leaving the workspace.
        const Vector6 v = vec6(x, kV);
        bool finite = v.allFinite() && true_lengths.allFinite();
        for (double s : x)
            finite = finite && std::isfinite(s);
        if (!finite || v.head<3>().norm() > 1e3 || v.tail<3>().norm() > 1e4) {
            r.status = SimulationStatus::Diverged;
            std::ostringstream msg;
            msg << "diverged at t = " << t << " s: the "
                << (finite ? "twist grew beyond 1000 m/s or 10000 rad/s" : "state is no longer finite");
            r.message = msg.str();
            r.stop_time = t;
            break;
        }
        violations.clear();
        collectViolations(design, legs, violations);
        if (!violations.empty()) {
            const Violation& w = violations.front();
            r.status = SimulationStatus::LeftWorkspace;
            std::ostringstream msg;
            msg << "diverged at t = " << t << " s: leg " << w.leg << " " << limitName(w.kind) << " violated ("
                << w.value << " vs " << w.bound << ")";
            r.message = msg.str();
            r.stop_time = t;
            break;
        }
        if (t + 1e-12 >= next_output) {
            SimulationSample s;
            s.time = t;
            s.pose = pose_now;
            s.pose_reference = reference.at(t);
            s.twist = v;
            s.leg_lengths = true_lengths;
            s.leg_length_errors = plant.reference_lengths - true_lengths;
            s.actuator_forces = applied;
            s.saturated = saturated;
            r.samples.push_back(s);
            while (next_output <= t + 1e-12)
                next_output += output_dt;
        }
        r.stop_time = t;
        if (k == steps)
            break;
        if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
            r.status = SimulationStatus::Cancelled;
            r.message = "cancelled at t = " + formatValue(t) + " s";
            break;
        }
        if (options.progress && k % progress_every == 0)
            options.progress(static_cast<double>(k) / static_cast<double>(steps));
        for (int sub = 0; sub < substeps; ++sub)
            stepper.do_step(std::ref(plant), x, t + sub * h, h);
        // Keep the quaternion a unit quaternion.
        const double norm =
            std::sqrt(x[kQ] * x[kQ] + x[kQ + 1] * x[kQ + 1] + x[kQ + 2] * x[kQ + 2] + x[kQ + 3] * x[kQ + 3]);
        for (int i = 0; i < 4; ++i)
            x[static_cast<size_t>(kQ + i)] /= norm;
    }
    if (r.status == SimulationStatus::Completed)
        r.message = "completed " + formatValue(options.duration) + " s";
    if (options.progress)
        options.progress(1.0);
    summarise(design, reference, plant.home, r);
    return out;
}

const std::array<SimulationFigureSpec, std::size(kSimulationFigureNames)> kSimulationFigures{{
    {.figure = SimulationFigure::RiseTime,
     .name = "rise_time",
     .phrase = "rise time (10-90 %)",
     .dimension = Dimension::Duration,
     .per_axis = false,
     .description = "Step: the time from 10 % to 90 % of the step on the reference's main axis.",
     .sense = Sense::LowerIsBetter},
    {.figure = SimulationFigure::SettlingTime,
     .name = "settling_time",
     .phrase = "settling time (2 %)",
     .dimension = Dimension::Duration,
     .per_axis = false,
     .description =
         "Step: the time from the step until the main axis stays within 2 % of it; \"not settled\" "
         "when the run ends before a steady state (see steady_state_error), \"not within 2 %\" "
         "when it settles farther from the step.",
     .sense = Sense::LowerIsBetter},
    {.figure = SimulationFigure::Overshoot,
     .name = "overshoot",
     .phrase = "overshoot",
     .dimension = Dimension::Fraction,
     .per_axis = false,
     .description = "Step: (peak − step) / step on the main axis.",
     .sense = Sense::LowerIsBetter},
    {.figure = SimulationFigure::SteadyStateError,
     .name = "steady_state_error",
     .phrase = "steady-state error",
     .dimension = Dimension::SmallLength,
     .per_axis = true,
     .description = "Step: the step minus the mean of the main axis over the last 10 % of the run; \"not "
                    "settled\" when the main axis moves by more than 2 % of the step in that window, or "
                    "would at its rate "
                    "there over a run as long again.",
     .sense = Sense::LowerIsBetter},
    {.figure = SimulationFigure::RmsTrackingError,
     .name = "rms_tracking_error",
     .phrase = "RMS tracking error",
     .dimension = Dimension::SmallLength,
     .per_axis = true,
     .description = "RMS of q − q_ref over the run, per axis.",
     .sense = Sense::LowerIsBetter},
    {.figure = SimulationFigure::RmsLegLengthError,
     .name = "rms_leg_length_error",
     .phrase = "RMS leg-length error",
     .dimension = Dimension::SmallLength,
     .per_axis = false,
     .description = "RMS of ℓ_ref − ℓ over the six legs and every sample.",
     .sense = Sense::LowerIsBetter},
    {.figure = SimulationFigure::PeakActuatorForce,
     .name = "peak_actuator_force",
     .phrase = "peak actuator force",
     .dimension = Dimension::Force,
     .per_axis = false,
     .description = "The largest |f| of any actuator over the run.",
     .sense = Sense::LowerIsBetter},
    {.figure = SimulationFigure::ForceMax,
     .name = "force_max",
     .phrase = "actuator force limit",
     .dimension = Dimension::Force,
     .per_axis = false,
     .description = "struts.force_max, where the actuator force saturates.",
     .sense = Sense::HigherIsBetter},
    {.figure = SimulationFigure::PeakStroke,
     .name = "peak_stroke",
     .phrase = "peak stroke used",
     .dimension = Dimension::SmallLength,
     .per_axis = false,
     .description = "The largest |ℓ − ℓ0| of any leg over the run.",
     .sense = Sense::LowerIsBetter},
}};

const SimulationFigureSpec& simulationFigureSpec(SimulationFigure figure) {
    return kSimulationFigures[static_cast<size_t>(figure)];
}

std::string_view absentFigureText(const SimulationSummary& summary, SimulationFigure figure) {
    if (!summary.settled)
        return {}; // no step: the step figures do not apply
    switch (figure) {
    case SimulationFigure::SettlingTime:
        return !*summary.settled       ? "not settled"
               : summary.settling_time ? std::string_view{}
                                       : "not within 2 %";
    case SimulationFigure::SteadyStateError:
        return *summary.settled ? std::string_view{} : "not settled";
    case SimulationFigure::RiseTime:
        return summary.rise_time ? std::string_view{} : "not reached";
    default:
        return {};
    }
}

Dimension figureDimension(SimulationFigure figure, int axis) {
    const SimulationFigureSpec& spec = simulationFigureSpec(figure);
    return spec.per_axis ? axisDimension(spec.dimension, axis) : spec.dimension;
}

Dimension axisDimension(Dimension linear, int axis) {
    if (axis < 3)
        return linear;
    switch (linear) {
    case Dimension::Length:
        return Dimension::Angle;
    case Dimension::SmallLength:
        return Dimension::SmallAngle;
    default:
        return linear;
    }
}

} // namespace stewart::control
