//! The simulated run, the linear closed loop and the tuning aid (stewart/control): static sag = K⁻¹ weight,
//! integral action, linear vs nonlinear at small amplitude, digital → analog, saturation and anti-windup,
//! the tuned bandwidth, and the refusals (reference outside the workspace, unstable gains, bad CSV).

#include "stewart/control/closed_loop.h"
#include "stewart/control/request_limits.h"
#include "stewart/control/response.h"
#include "stewart/control/tuning.h"

#include <Eigen/LU>
#include <QtTest/QtTest>

#include <cmath>
#include <fstream>
#include <numbers>

using namespace stewart;
using namespace stewart::control;

namespace {

Reference stepOn(const Design& d, int axis, double amplitude, double at = 0.0) {
    Reference r;
    r.kind = ReferenceKind::Step;
    r.start = d.homePose();
    r.axis = axis;
    r.amplitude = amplitude;
    r.step_time = at;
    return r;
}

SimulationResult run(const Design& d, const Reference& r, double duration, double output_rate = 10000) {
    SimulationOptions o;
    o.duration = duration;
    o.output_rate = output_rate;
    auto result = simulate(d, r, o);
    if (!result.ok())
        qFatal("simulate refused: %s", result.problems.front().message.c_str());
    return *result.value;
}

//! Amplitude of y(t) = a sin ωt + b cos ωt + c fitted over samples after t0.
double fittedAmplitude(const SimulationResult& r, int axis, double f, double offset, double t0) {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (const auto& s : r.samples) {
        if (s.time < t0)
            continue;
        const double w = 2 * std::numbers::pi * f * s.time;
        const Eigen::Vector3d phi(std::sin(w), std::cos(w), 1.0);
        A += phi * phi.transpose();
        rhs += phi * (s.pose[axis] - offset);
    }
    const Eigen::Vector3d c = A.inverse() * rhs;
    return std::hypot(c[0], c[1]);
}

} // namespace

class TestDynamicsControl : public QObject {
    Q_OBJECT

private slots:
    void staticSagIsTheStiffnessInverseTimesTheWeight();
    void integralActionRemovesTheSteadyStateError();
    void aResponseStillRisingIsNotSettled();
    void nonlinearSineMatchesTheLinearResponse();
    void digitalControlConvergesToAnalog();
    void saturationHoldsTheForcesAndTheIntegratorDoesNotWindUp();
    void tunedGainsGiveTheClaimedBandwidth();
    void referenceOutsideTheWorkspaceIsRefused();
    void unstableGainsAreRefused();
    void closedLoopAnalysisOfAStableLoop();
    void closedLoopAnalysisRefusesAnUnstableLoop();
    void closedLoopAnalysisWithoutController();
    void malformedCsvNamesTheLine();
    void cancelStopsTheRun();
    void requestLimitsAreNamed();
};

void TestDynamicsControl::staticSagIsTheStiffnessInverseTimesTheWeight() {
    // Passive struts (no control) from home under gravity, heavily damped: the body settles at δ = −K⁻¹ G.
    Design d = tabletopDesign();
    d.control.kind = ControllerKind::None;
    d.struts.damping = 2e4;
    const SimulationResult r = run(d, stepOn(d, 2, 0.0), 0.1);
    QCOMPARE(r.status, SimulationStatus::Completed);
    Design unloaded = d;
    unloaded.environment.gravity.setZero(); // no preload at home: K = Jᵀ k J
    const dynamics::LinearModel m = dynamics::linearise(unloaded, d.homePose());
    dynamics::EquationOfMotion eom;
    dynamics::evaluateEquationOfMotion(d, dynamics::BodyPose::fromPose(d.homePose()), Vector6::Zero(), eom);
    const Vector6 expected = -m.stiffness_matrix.inverse() * eom.gravity;
    const Pose end = r.samples.back().pose;
    const Vector6 sag = end.vector() - d.homePose().vector();
    qInfo("sag z %.6g µm, K⁻¹ weight %.6g µm", sag[2] * 1e6, expected[2] * 1e6);
    QVERIFY(expected[2] < -1e-7);
    QVERIFY(std::abs(sag[2] - expected[2]) <= 1e-3 * std::abs(expected[2]));
    QVERIFY((sag - expected).norm() <= 1e-3 * expected.norm());
}

void TestDynamicsControl::integralActionRemovesTheSteadyStateError() {
    // A 5 µm z step under gravity with the shipped controller: the steady state returns to the reference.
    const Design d = tabletopDesign();
    const SimulationResult r = run(d, stepOn(d, 2, 5e-6, 0.001), 0.3, 2000);
    QCOMPARE(r.status, SimulationStatus::Completed);
    QVERIFY(r.summary.steady_state_error.has_value());
    qInfo("steady-state error %.3g m, rise time %.4g s", *r.summary.steady_state_error,
          r.summary.rise_time.value_or(-1));
    QVERIFY(std::abs(*r.summary.steady_state_error) < 1e-3 * 5e-6);
    QVERIFY(r.summary.rise_time && *r.summary.rise_time > 0);
    // Without integral action the spring of the piezo keeps an error (kp alone, f = kp e: ℓ − ℓ0 = kp e/k).
    Design p = d;
    p.control.ki = 0;
    p.control.kp = 2.6e6 / 10; // a tenth of the strut stiffness: ~91 % of the step stays an error
    const SimulationResult q = run(p, stepOn(p, 2, 5e-6, 0.001), 0.05, 2000);
    QVERIFY(std::abs(*q.summary.steady_state_error) > 0.5 * 5e-6);
}

void TestDynamicsControl::aResponseStillRisingIsNotSettled() {
    // A 10 µm z step with the shipped controller rises in ~32 ms: stopped at 20 ms it is still rising, so it
    // has no steady state. The oracle is the samples themselves: over the last 10 % of the run the main axis
    // moves by more than 2 % of the step (or would at its rate there over the run's length). It says "not
    // settled", not an error of the rising response.
    const Design d = tabletopDesign();
    const double step = 10e-6;
    for (const double duration : {0.02, 0.3}) {
        const SimulationResult r = run(d, stepOn(d, 2, step), duration, 2000);
        QCOMPARE(r.status, SimulationStatus::Completed);
        const auto& samples = r.samples;
        const std::size_t tail = std::max<std::size_t>(1, samples.size() / 10);
        double moved = 0.0;
        for (std::size_t i = samples.size() - tail; i < samples.size(); ++i)
            moved = std::max(moved, std::abs(samples[i].pose.z - samples.back().pose.z));
        // At the tail's rate, over a run as long again.
        const double window = samples.back().time - samples[samples.size() - tail].time;
        const double drift = std::abs(samples.back().pose.z - samples[samples.size() - tail].pose.z) /
                             window * samples.back().time;
        const bool rising = moved > 0.02 * step || drift > 0.02 * step;
        qInfo("%.0f ms: the last 10 %% moves %.3g %% of the step, %.3g %% at its rate over the run",
              duration * 1e3, 100 * moved / step, 100 * drift / step);
        QCOMPARE(rising, duration < 0.1); // the two runs are the two cases
        QVERIFY(r.summary.settled.has_value());
        QCOMPARE(*r.summary.settled, !rising);
        QCOMPARE(r.summary.steady_state_error.has_value(), !rising);
        QCOMPARE(control::absentFigureText(r.summary, SimulationFigure::SteadyStateError),
                 std::string_view(rising ? "not settled" : ""));
        if (rising) {
            QVERIFY(!r.summary.settling_time);
            QCOMPARE(control::absentFigureText(r.summary, SimulationFigure::SettlingTime),
                     std::string_view("not settled"));
        } else {
            QVERIFY(r.summary.settling_time && *r.summary.settling_time > 0.0);
        }
    }
    // A sine has no step: no settled flag, and the faces print their n/a.
    Reference sine = stepOn(d, 2, 1e-7);
    sine.kind = ReferenceKind::Sine;
    sine.frequency = 50.0;
    const SimulationResult s = run(d, sine, 0.02, 2000);
    QVERIFY(!s.summary.settled);
    QVERIFY(control::absentFigureText(s.summary, SimulationFigure::SteadyStateError).empty());
}

void TestDynamicsControl::nonlinearSineMatchesTheLinearResponse() {
    // At 100 nm the nonlinear run follows the linearised closed loop: the fitted amplitude ratio on x and rz
    // matches |T_kk| at that frequency to 1 %.
    const Design d = tabletopDesign();
    const dynamics::LinearModel m = dynamics::linearise(d, d.homePose());
    for (int axis : {0, 5}) {
        const double f = 8.0, a = axis < 3 ? 1e-7 : 1e-6;
        Reference r;
        r.kind = ReferenceKind::Sine;
        r.start = d.homePose();
        r.axis = axis;
        r.amplitude = a;
        r.frequency = f;
        const SimulationResult s = run(d, r, 1.0, 2000);
        const double got = fittedAmplitude(s, axis, f, d.homePose()[axis], 0.5) / a;
        const double expected = std::abs(referenceResponse(d, m, f)(axis, axis));
        qInfo("axis %d: simulated %.5f, linear %.5f", axis, got, expected);
        QVERIFY(std::abs(got / expected - 1) < 0.01);
    }
}

void TestDynamicsControl::digitalControlConvergesToAnalog() {
    // The same PID digital at rising sample rates (no delay) approaches the analog run: the RMS difference of
    // the z step response falls with the rate.
    Design d = tabletopDesign();
    d.control.delay_samples = 0;
    d.control.sample_rate = 0;
    const Reference ref = stepOn(d, 2, 5e-6, 0.0);
    const SimulationResult analog = run(d, ref, 0.05, 1000);
    std::vector<double> differences;
    for (double rate : {2e3, 8e3, 32e3}) {
        d.control.sample_rate = rate;
        const SimulationResult digital = run(d, ref, 0.05, 1000);
        QCOMPARE(digital.samples.size(), analog.samples.size());
        double sq = 0;
        for (size_t k = 0; k < analog.samples.size(); ++k)
            sq += std::pow(digital.samples[k].pose.z - analog.samples[k].pose.z, 2);
        differences.push_back(std::sqrt(sq / static_cast<double>(analog.samples.size())));
        qInfo("%.0f Hz: RMS difference from analog %.4g m", rate, differences.back());
    }
    QVERIFY(differences[1] < 0.5 * differences[0]);
    QVERIFY(differences[2] < 0.5 * differences[1]);
    QVERIFY(differences[2] < 0.01 * 5e-6);
}

void TestDynamicsControl::saturationHoldsTheForcesAndTheIntegratorDoesNotWindUp() {
    // A 10 µm z step needs ~190 N per leg; with force_max 150 N it saturates for 0.1 s, then the reference
    // returns home. Every applied force stays within ±force_max, saturation is reported, and the clamped
    // integrator has not wound up: 0.1 s after the return the platform is back within 0.5 µm (a wound-up
    // integrator, ~1e9 N/(m·s) × 3 µm × 0.1 s ≈ 500 N beyond the limit, would hold it up for ~0.07 s more).
    Design d = tabletopDesign();
    d.environment.gravity.setZero();
    d.struts.force_max = 150.0;
    Reference r;
    r.kind = ReferenceKind::File;
    r.start = d.homePose();
    const Vector6 home = d.homePose().vector();
    Vector6 up = home;
    up[2] += 10e-6;
    r.times = {0.0, 0.1, 0.1001, 0.3};
    r.poses = {up, up, home, home};
    const SimulationResult s = run(d, r, 0.3, 2000);
    QCOMPARE(s.status, SimulationStatus::Completed);
    bool any = false;
    for (const auto& x : s.samples) {
        QVERIFY(x.actuator_forces.cwiseAbs().maxCoeff() <= d.struts.force_max * (1 + 1e-12));
        for (bool b : x.saturated)
            any = any || b;
    }
    QVERIFY(any);
    QVERIFY(s.summary.peak_actuator_force <= 150.0 + 1e-9);
    double at_02 = 0;
    for (const auto& x : s.samples)
        if (x.time <= 0.2)
            at_02 = x.pose.z - home[2];
    qInfo("0.1 s after the return: %.4g µm", at_02 * 1e6);
    QVERIFY(std::abs(at_02) < 0.5e-6);
}

void TestDynamicsControl::tunedGainsGiveTheClaimedBandwidth() {
    // At a bandwidth the design can reach, the tuned gains' linear bandwidth is at or above the target and
    // the simulation shows it: every axis's amplitude ratio at the target ≥ 1/√2, and the claim says so.
    const Design d = tabletopDesign();
    const auto t = tune(d, 10.0);
    QVERIFY(t.ok());
    for (const auto& b : t.value->linear_bandwidth)
        QVERIFY(b && *b >= 10.0 && *b <= 12.0);
    QVERIFY(t.value->simulation_meets_target);
    for (int k = 0; k < 6; ++k)
        QVERIFY(t.value->simulated_amplitude_ratio[k] >= 1 / std::sqrt(2.0));
    // At 500 Hz the shipped design cannot: the report must not claim it.
    const auto hard = tune(d, 500.0);
    QVERIFY(hard.ok());
    QVERIFY(!hard.value->simulation_meets_target);
    QVERIFY(hard.value->limited_by_damping);
}

void TestDynamicsControl::referenceOutsideTheWorkspaceIsRefused() {
    const Design d = tabletopDesign();
    Reference r = stepOn(d, 2, 0.2, 0.01); // 200 mm up: legs far beyond 0.4 m
    SimulationOptions o;
    o.duration = 0.02;
    const auto result = simulate(d, r, o);
    QVERIFY(!result.ok());
    const std::string m = result.problems.front().message;
    QVERIFY2(m.find("t = 0.01") != std::string::npos && m.find("leg_length_max") != std::string::npos,
             m.c_str());
}

void TestDynamicsControl::unstableGainsAreRefused() {
    Design d = tabletopDesign();
    d.control.ki = 1e12;
    SimulationOptions o;
    const auto result = simulate(d, stepOn(d, 2, 1e-6), o);
    QVERIFY(!result.ok());
    QCOMPARE(result.problems.front().path, std::string("control"));
    QVERIFY(result.problems.front().message.find("unstable") != std::string::npos);
    QVERIFY(result.problems.front().message.find("control.ki") != std::string::npos);
}

// The closed-loop analysis the report and the Dynamics dock share: for a stable loop, the poles and the
// response are those of closedLoopPoles and frequencyResponse called directly, over the default range.
void TestDynamicsControl::closedLoopAnalysisOfAStableLoop() {
    const Design d = tabletopDesign();
    const ClosedLoop loop = closedLoopAtHome(d, 50);
    QVERIFY2(loop.why.empty(), loop.why.c_str());
    QVERIFY(!loop.instability);
    QVERIFY(loop.model && loop.response);
    const dynamics::LinearModel model = dynamics::linearise(d, d.homePose());
    const std::vector<Pole> poles = closedLoopPoles(d, model);
    QCOMPARE(loop.poles.size(), poles.size());
    for (std::size_t i = 0; i < poles.size(); ++i) {
        QCOMPARE(loop.poles[i].frequency, poles[i].frequency);
        QVERIFY(loop.poles[i].damping_ratio > 0.0);
    }
    const FrequencyResponse direct = frequencyResponse(
        d, model, ResponseKind::Reference, kDefaultResponseRange.from, kDefaultResponseRange.to, 50);
    QCOMPARE(loop.response->frequency.size(), std::size_t{50});
    QCOMPARE(loop.response->frequency.front(), 1.0);
    QCOMPARE(loop.response->frequency.back(), 1e4);
    for (std::size_t i = 0; i < direct.frequency.size(); ++i)
        for (int k = 0; k < 6; ++k)
            QCOMPARE(loop.response->magnitude[i][k], direct.magnitude[i][k]);
    // At another pose, the model is linearised there.
    Pose off = d.homePose();
    off.x += 0.01;
    const ClosedLoop moved = closedLoopAt(d, off, 10, FrequencyRange{.from = 10.0, .to = 100.0});
    QVERIFY(moved.response);
    QCOMPARE(moved.response->frequency.front(), 10.0);
    QCOMPARE(moved.response->frequency.back(), 100.0);
    QVERIFY(moved.model->pose == off);
}

// The stability check must be able to fail: gains that put a pole in the right half-plane give poles (one
// with negative damping) but no response, and a reason naming the gains.
void TestDynamicsControl::closedLoopAnalysisRefusesAnUnstableLoop() {
    Design d = tabletopDesign();
    d.control.ki = 1e12;
    const ClosedLoop loop = closedLoopAtHome(d, 50);
    QVERIFY(loop.model);
    QVERIFY(!loop.response);
    QVERIFY(!loop.poles.empty());
    QVERIFY(std::any_of(loop.poles.begin(), loop.poles.end(),
                        [](const Pole& p) { return p.damping_ratio < 0.0; }));
    QVERIFY2(loop.why.find("unstable") != std::string::npos, loop.why.c_str());
    QVERIFY2(loop.why.find("control.ki") != std::string::npos, loop.why.c_str());
    QVERIFY(loop.instability.has_value());
    QCOMPARE(loop.instability->path, std::string("control"));
}

void TestDynamicsControl::closedLoopAnalysisWithoutController() {
    Design d = tabletopDesign();
    d.control.kind = ControllerKind::None;
    const ClosedLoop loop = closedLoopAtHome(d, 50);
    QVERIFY(loop.model);
    QVERIFY(loop.poles.empty() && !loop.response);
    QVERIFY2(loop.why.find("no controller") != std::string::npos, loop.why.c_str());
}

void TestDynamicsControl::malformedCsvNamesTheLine() {
    const QString path = QDir::temp().filePath("stewart_bad_reference.csv");
    {
        std::ofstream out(path.toStdString());
        out << "t,x,y,z,rx,ry,rz\n0,0,0,0.2598,0,0,0\n0.01,0,0,abc,0,0,0\n";
    }
    const auto r = parseReference("file:" + path.toStdString(), tabletopDesign().homePose(), 0.1);
    QVERIFY(!r.ok());
    QCOMPARE(r.problems.front().line, 3);
    QVERIFY(r.problems.front().message.find("abc") != std::string::npos);
    QFile::remove(path);
    QVERIFY(!parseReference("step:w:1e-6", Pose{}, 0.1).ok());
    QVERIFY(!parseReference("sine:x:1e-6", Pose{}, 0.1).ok());
    QVERIFY(!parseReference("ramp:x:1", Pose{}, 0.1).ok());
}

void TestDynamicsControl::cancelStopsTheRun() {
    const Design d = tabletopDesign();
    std::atomic<bool> stop{false};
    int calls = 0;
    SimulationOptions o;
    o.duration = 10.0;
    o.cancel = &stop;
    o.progress = [&](double fraction) {
        ++calls;
        if (fraction > 0.02)
            stop = true;
    };
    const auto r = simulate(d, stepOn(d, 2, 1e-6), o);
    QVERIFY(r.ok());
    QCOMPARE(r.value->status, SimulationStatus::Cancelled);
    QVERIFY(r.value->stop_time < 1.0);
    QVERIFY(calls >= 3);
}

void TestDynamicsControl::requestLimitsAreNamed() {
    // control/request_limits.h: inside every limit nothing is said; beyond one the problem names it.
    QVERIFY(!checkSimulationRequest(kMaxSimulationDuration, 1000.0));
    QVERIFY(!checkSimulationRequest(1.0, 1e4));
    auto p = checkSimulationRequest(std::nextafter(kMaxSimulationDuration, 1e9), 1000.0);
    QVERIFY(p && p->path == "duration" && p->message.find("100 s") != std::string::npos);
    p = checkSimulationRequest(1.0, 2e6);
    QVERIFY(p && p->path == "output_rate" && p->message.find("1000000 Hz") != std::string::npos);
    // 20 s at 10 kHz: 200001 samples, one beyond.
    p = checkSimulationRequest(20.0, 1e4);
    QVERIFY2(p && p->message.find("200001") != std::string::npos, p ? p->message.c_str() : "none");
    QVERIFY(!checkSimulationRequest(20.0 - 1e-4, 1e4));
    for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()})
        QVERIFY(checkSimulationRequest(bad, 1e4) && checkSimulationRequest(1.0, bad));
    // simulate() itself refuses, before anything runs.
    const Design d = tabletopDesign();
    SimulationOptions options;
    options.duration = 1000.0;
    const auto run = simulate(d, *parseReference("step:z:1e-6", d.homePose(), 1.0).value, options);
    QVERIFY(!run.ok() && run.problems.front().path == "duration");
    // Responses and tuning.
    QVERIFY(!checkResponseRequest(1.0, kMaxResponseFrequency, kMaxResponsePoints));
    QVERIFY(checkResponseRequest(1.0, 2 * kMaxResponseFrequency, 10)->path == "to");
    QVERIFY(checkResponseRequest(1.0, 10.0, kMaxResponsePoints + 1)->path == "points");
    QVERIFY(checkResponseRequest(10.0, 10.0, 10)->path == "to");
    QVERIFY(checkTuneRequest(0.1)->message.find("0.2 to 100000 Hz") != std::string::npos);
    QVERIFY(!checkTuneRequest(500.0));
    QVERIFY(!tune(d, 0.1).ok());
    // CSV: problems listed up to the limit, then counted; rows beyond the limit refused.
    std::string text = "0,0,0,0.26,0,0,0\n"; // a row first, so the next line is not taken for a header
    for (int i = 0; i < 100; ++i)
        text += "x\n";
    auto csv = parseReferenceCsv(text, "many.csv", d.homePose());
    QCOMPARE(csv.problems.size(), kMaxReferenceCsvProblems + 1);
    QVERIFY(csv.problems.back().message.find("and 80 more problems") != std::string::npos);
    const std::string long_line = "0," + std::string(100000, '1') + "x,0,0,0,0,0\n";
    csv = parseReferenceCsv(long_line, "long.csv", d.homePose());
    QVERIFY(!csv.ok() && csv.problems.front().message.size() < 300); // the line is quoted, cut short
    text.clear();
    for (std::size_t i = 0; i <= kMaxReferenceCsvRows; ++i)
        text += std::to_string(i) + ",0,0,0.26,0,0,0\n";
    csv = parseReferenceCsv(text, "rows.csv", d.homePose());
    QVERIFY(!csv.ok() && csv.problems.front().message.find("1000000 rows") != std::string::npos);
    QCOMPARE(csv.problems.front().line, static_cast<int>(kMaxReferenceCsvRows) + 1);
}

QTEST_APPLESS_MAIN(TestDynamicsControl)
#include "test_dynamics_control.moc"
