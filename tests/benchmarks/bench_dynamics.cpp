// Benchmarks of the dynamics: simulation, modes, closed-loop poles, a reference response. Not run by ctest:
//   build/release/tests/benchmarks/stewart-benchmarks --benchmark_filter=Dynamics
// - 1 s of the study's design with its piezo struts and 10 kHz digital PID (a 10 µm z step, sensor noise and
//   quantisation on): simulate() against a straightforward implementation in the same run — dynamic Eigen
//   matrices and Boost.Odeint's adaptive Dormand–Prince between control samples (same model, same PID).
//   Counter sim_per_wall = simulated seconds per wall second (target ≥ 20).
// - modes (linearise + naturalModes; target ≤ 100 µs), closed-loop poles, a 500-point reference response
//   (target ≤ 20 ms).
#include "stewart/control/pid.h"
#include "stewart/control/response.h"
#include "stewart/control/simulation.h"
#include "stewart/kinematics/inverse.h"

#include <benchmark/benchmark.h>

#include <boost/numeric/odeint.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace {

using namespace stewart;

Design studyDesign() {
    Design d = tabletopDesign();
    d.sensors.leg_length.resolution = 1e-9;
    d.sensors.leg_length.noise_rms = 1e-9;
    return d;
}

control::Reference step(const Design& d) {
    control::Reference r;
    r.kind = control::ReferenceKind::Step;
    r.start = d.homePose();
    r.axis = 2;
    r.amplitude = 10e-6;
    r.step_time = 1e-3;
    return r;
}

void Dynamics_Simulate1s(benchmark::State& state) {
    const Design d = studyDesign();
    const control::Reference r = step(d);
    control::SimulationOptions o;
    o.duration = 1.0;
    o.output_rate = 1000;
    for (auto _ : state) {
        auto result = control::simulate(d, r, o);
        benchmark::DoNotOptimize(result);
    }
    state.counters["sim_per_wall"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(Dynamics_Simulate1s)->Unit(benchmark::kMillisecond);

//! The straightforward version: dynamic-size Eigen everywhere, the platform's M, C v and G written out
//! again, and an adaptive Dormand–Prince stepper (rel/abs tolerance 1e-10) between control samples.
struct Straightforward {
    Design d;
    Eigen::VectorXd home;
    Eigen::VectorXd command = Eigen::VectorXd::Zero(6);
    using State = std::vector<double>;

    Eigen::MatrixXd rotation(const State& x) const {
        Eigen::Quaterniond q(x[3], x[4], x[5], x[6]);
        return q.normalized().toRotationMatrix();
    }
    void lengths(const State& x, Eigen::MatrixXd& L, Eigen::VectorXd& l) const {
        const Eigen::MatrixXd R = rotation(x);
        const Eigen::VectorXd t = Eigen::Map<const Eigen::VectorXd>(x.data(), 3);
        L.resize(3, 6);
        l.resize(6);
        for (int i = 0; i < 6; ++i) {
            L.col(i) =
                R * Eigen::VectorXd(d.platform_joints.col(i)) + t - Eigen::VectorXd(d.base_joints.col(i));
            l[i] = L.col(i).norm();
        }
    }
    void operator()(const State& x, State& dx, double) const {
        const Eigen::MatrixXd R = rotation(x);
        Eigen::MatrixXd L;
        Eigen::VectorXd l;
        lengths(x, L, l);
        Eigen::MatrixXd J(6, 6);
        for (int i = 0; i < 6; ++i) {
            const Eigen::Vector3d n = L.col(i) / l[i];
            const Eigen::Vector3d r = R * Eigen::VectorXd(d.platform_joints.col(i));
            J.block(i, 0, 1, 3) = n.transpose();
            J.block(i, 3, 1, 3) = r.cross(n).transpose();
        }
        const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(x.data() + 7, 6);
        const Eigen::VectorXd u = command - d.struts.stiffness * (l - home) - d.struts.damping * (J * v);
        const double m = d.payload.mass;
        const Eigen::Vector3d c = R * Eigen::VectorXd(d.payload.center_of_mass);
        const Eigen::MatrixXd Ic = R * Eigen::MatrixXd(d.payload.inertia) * R.transpose();
        Eigen::MatrixXd M = Eigen::MatrixXd::Zero(6, 6);
        Eigen::Matrix3d C;
        C << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
        M.block(0, 0, 3, 3) = m * Eigen::MatrixXd::Identity(3, 3);
        M.block(0, 3, 3, 3) = -m * C;
        M.block(3, 0, 3, 3) = m * C;
        const Eigen::MatrixXd IO =
            Ic + m * (c.squaredNorm() * Eigen::MatrixXd::Identity(3, 3) - c * c.transpose());
        M.block(3, 3, 3, 3) = IO;
        const Eigen::Vector3d w = v.tail(3);
        Eigen::VectorXd rhs = J.transpose() * u;
        const Eigen::Vector3d g = d.environment.gravity;
        rhs.head(3) += m * g - m * w.cross(w.cross(c));
        rhs.tail(3) += m * c.cross(g) - w.cross(Eigen::Vector3d(IO * w));
        const Eigen::VectorXd a = M.ldlt().solve(rhs);
        for (int k = 0; k < 3; ++k)
            dx[static_cast<size_t>(k)] = v[k];
        const Eigen::Quaterniond q(x[3], x[4], x[5], x[6]);
        const Eigen::Quaterniond qd = Eigen::Quaterniond(0, w.x(), w.y(), w.z()) * q;
        dx[3] = 0.5 * qd.w(), dx[4] = 0.5 * qd.x(), dx[5] = 0.5 * qd.y(), dx[6] = 0.5 * qd.z();
        for (int k = 0; k < 6; ++k)
            dx[static_cast<size_t>(7 + k)] = a[k];
    }
};

void Dynamics_Simulate1sStraightforward(benchmark::State& state) {
    const Design d = studyDesign();
    const control::Reference r = step(d);
    for (auto _ : state) {
        Straightforward sys{d, Eigen::VectorXd(dynamics::homeLegLengths(d))};
        std::vector<double> x(13, 0.0);
        const Pose home = d.homePose();
        x[2] = home.z;
        x[3] = 1.0;
        const Vector6 hold = dynamics::holdingForces(d, dynamics::BodyPose::fromPose(home));
        sys.command = hold;
        control::DigitalPid pid(d.control);
        Eigen::MatrixXd L;
        Eigen::VectorXd l;
        sys.lengths(x, L, l);
        pid.reset(Vector6(l));
        Eigen::VectorXd queued = hold;
        const double T = 1.0 / d.control.sample_rate;
        auto stepper = boost::numeric::odeint::make_controlled(
            1e-10, 1e-10, boost::numeric::odeint::runge_kutta_dopri5<std::vector<double>>());
        LegState legs;
        for (int k = 0; k < 10000; ++k) {
            const double t = k * T;
            inverseKinematics(d, r.at(t), legs);
            sys.lengths(x, L, l);
            const Vector6 f = (pid.update(legs.lengths, Vector6(l), Vector6::Zero()) + hold)
                                  .cwiseMax(-d.struts.force_max)
                                  .cwiseMin(d.struts.force_max);
            sys.command = queued;
            queued = f;
            boost::numeric::odeint::integrate_adaptive(stepper, std::cref(sys), x, t, t + T, T / 4);
        }
        benchmark::DoNotOptimize(x);
    }
    state.counters["sim_per_wall"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(Dynamics_Simulate1sStraightforward)->Unit(benchmark::kMillisecond);

void Dynamics_Modes(benchmark::State& state) {
    const Design d = studyDesign();
    for (auto _ : state) {
        const auto model = dynamics::linearise(d, d.homePose());
        auto modes = dynamics::naturalModes(model);
        benchmark::DoNotOptimize(modes);
    }
}
BENCHMARK(Dynamics_Modes)->Unit(benchmark::kMicrosecond);

void Dynamics_ClosedLoopPoles(benchmark::State& state) {
    const Design d = studyDesign();
    const auto model = dynamics::linearise(d, d.homePose());
    for (auto _ : state) {
        auto poles = control::closedLoopPoles(d, model);
        benchmark::DoNotOptimize(poles);
    }
}
BENCHMARK(Dynamics_ClosedLoopPoles)->Unit(benchmark::kMicrosecond);

void Dynamics_Response500(benchmark::State& state) {
    const Design d = studyDesign();
    for (auto _ : state) {
        const auto model = dynamics::linearise(d, d.homePose());
        auto r = control::frequencyResponse(d, model, control::ResponseKind::Reference, 1, 10000, 500);
        benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(Dynamics_Response500)->Unit(benchmark::kMillisecond);

} // namespace
