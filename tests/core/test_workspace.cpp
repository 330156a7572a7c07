//! The reachable workspace: the volume of a case with an exact answer (a spherical sector shell) within its
//! reported error, the error estimate calibrated over seeds and shrinking as samples grow, singular poses
//! counted and not cut out, the shipped design (reproducible, independent of the number of threads),
//! problems and cancellation.

#include "stewart/support/limits.h"
#include "stewart/test/workspace_designs.h"
#include "stewart/workspace/reachable.h"

#include <QtTest/QtTest>

#include <cmath>
#include <numbers>

using namespace stewart;
using namespace stewart::workspace;
using namespace stewart::test;

namespace {

WorkspaceOptions shellOptions(std::uint64_t seed, std::int64_t samples) {
    WorkspaceOptions o;
    o.kind = WorkspaceKind::Position;
    o.pose = shellDesign().homePose();
    o.seed = seed;
    o.tolerance = 0.0; // exactly `samples`
    o.min_samples = samples;
    o.max_samples = samples;
    return o;
}

} // namespace

class TestWorkspace : public QObject {
    Q_OBJECT

private slots:
    void analyticVolumeWithinReportedError() {
        const Design d = shellDesign();
        WorkspaceOptions o;
        o.pose = d.homePose();
        o.tolerance = 0.002;
        const auto r = reachableWorkspace(d, o);
        QVERIFY(r.ok());
        const WorkspaceVolume& v = *r.value;
        const double exact = shellVolume();
        QVERIFY(v.converged);
        QVERIFY(v.volume_error <= 0.002 * v.volume);
        QVERIFY2(std::abs(v.volume - exact) <= 3.0 * v.volume_error,
                 qPrintable(QString("%1 vs %2 ± %3").arg(v.volume).arg(exact).arg(v.volume_error)));
        // Singular poses are counted, not cut out: here every reachable pose is singular.
        QCOMPARE(v.singular_fraction, 1.0);
        QCOMPARE(v.singular_samples, v.reachable_samples);
        // The bounding box of the sector: |x|, |y| ≤ ℓmax sin θ, ℓmin cos θ ≤ z ≤ ℓmax.
        const double r_xy = kShellLegMax * std::sin(kShellCone);
        for (int k = 0; k < 2; ++k) {
            QVERIFY(std::abs(v.bounding_box.minimum[k] + r_xy) < 0.03 * r_xy);
            QVERIFY(std::abs(v.bounding_box.maximum[k] - r_xy) < 0.03 * r_xy);
            QVERIFY(v.sampling_box.minimum[k] <= -r_xy && v.sampling_box.maximum[k] >= r_xy);
        }
        QVERIFY(std::abs(v.bounding_box.minimum[2] - kShellLegMin * std::cos(kShellCone)) < 0.002);
        QVERIFY(std::abs(v.bounding_box.maximum[2] - kShellLegMax) < 0.002);
        QVERIFY(v.sampling_box.minimum[2] <= kShellLegMin * std::cos(kShellCone) &&
                v.sampling_box.maximum[2] >= kShellLegMax);
        // The extent is the closed form to the stated tolerance, and contains the
        // samples' box.
        QVERIFY(v.extent_converged);
        QCOMPARE(v.extent_tolerance, WorkspaceOptions{}.extent_tolerance);
        const double tol = 10.0 * v.extent_tolerance;
        for (int k = 0; k < 2; ++k) {
            QVERIFY2(std::abs(v.extent.minimum[k] + r_xy) < tol,
                     qPrintable(QString("%1 vs %2").arg(v.extent.minimum[k]).arg(-r_xy)));
            QVERIFY2(std::abs(v.extent.maximum[k] - r_xy) < tol,
                     qPrintable(QString("%1 vs %2").arg(v.extent.maximum[k]).arg(r_xy)));
        }
        QVERIFY2(std::abs(v.extent.minimum[2] - kShellLegMin * std::cos(kShellCone)) < tol,
                 qPrintable(QString::number(v.extent.minimum[2] - kShellLegMin * std::cos(kShellCone))));
        QVERIFY(std::abs(v.extent.maximum[2] - kShellLegMax) < tol);
        for (int k = 0; k < 3; ++k) {
            QVERIFY(v.extent.minimum[k] <= v.bounding_box.minimum[k]);
            QVERIFY(v.extent.maximum[k] >= v.bounding_box.maximum[k]);
        }
    }

    void errorEstimateIsCalibrated() {
        // Over 24 seeds the standard error covers the exact volume about 68 % of the time, never 4 times
        // over.
        const Design d = shellDesign();
        const double exact = shellVolume();
        int within = 0;
        for (std::uint64_t seed = 1; seed <= 24; ++seed) {
            const WorkspaceVolume v = *reachableWorkspace(d, shellOptions(seed, 8192)).value;
            const double z = std::abs(v.volume - exact) / v.volume_error;
            within += z <= 1.0;
            QVERIFY2(z < 4.0, qPrintable(QString("seed %1: %2 sigma").arg(seed).arg(z)));
        }
        QVERIFY2(within >= 10 && within <= 23, qPrintable(QString::number(within)));
    }

    void errorShrinksAsSamplesGrow() {
        const Design d = shellDesign();
        double previous = INFINITY;
        for (std::int64_t n : {2048, 16384, 131072}) {
            const WorkspaceVolume v = *reachableWorkspace(d, shellOptions(3, n)).value;
            QCOMPARE(v.samples, n);
            QVERIFY2(v.volume_error < 0.6 * previous,
                     qPrintable(QString("%1: %2").arg(n).arg(v.volume_error)));
            previous = v.volume_error;
        }
    }

    void shippedDesign() {
        const Design d = tabletopDesign();
        for (WorkspaceKind kind : {WorkspaceKind::Position, WorkspaceKind::Orientation}) {
            WorkspaceOptions o;
            o.kind = kind;
            o.pose = d.homePose();
            o.threads = 1;
            const WorkspaceVolume one = *reachableWorkspace(d, o).value;
            o.threads = 2;
            const WorkspaceVolume two = *reachableWorkspace(d, o).value;
            QVERIFY(one.converged);
            QVERIFY(one.volume > 0.0);
            QCOMPARE(one.volume, two.volume); // bitwise: fixed chunks, reduced in order
            QCOMPARE(one.volume_error, two.volume_error);
            QCOMPARE(one.singular_fraction, 0.0);
            const auto coords = workspaceCoordinates(kind);
            for (size_t k = 0; k < coords.size(); ++k) {
                QVERIFY(one.bounding_box.minimum[k] < d.homePose()[coords[k]]);
                QVERIFY(one.bounding_box.maximum[k] > d.homePose()[coords[k]]);
                QVERIFY(one.sampling_box.minimum[k] <= one.bounding_box.minimum[k]);
                QVERIFY(one.sampling_box.maximum[k] >= one.bounding_box.maximum[k]);
            }
            // The volume is at most the box's and the reachable fraction times it.
            QVERIFY(one.volume <= one.sampling_box.volume());
        }
    }

    void problemsAndCancellation() {
        const Design d = tabletopDesign();
        WorkspaceOptions o;
        o.pose = d.homePose();
        o.pose.z += 0.5; // legs far too long
        const auto unreachable = reachableWorkspace(d, o);
        QVERIFY(!unreachable.ok());
        QCOMPARE(unreachable.problems.front().path, std::string("pose"));
        o.pose = d.homePose();
        o.replicas = 1;
        QVERIFY(!reachableWorkspace(d, o).ok());
        o.replicas = 16;
        std::stop_source stop;
        stop.request_stop();
        const auto cancelled = reachableWorkspace(d, o, stop.get_token());
        QVERIFY(cancelled.ok());
        QVERIFY(cancelled.value->cancelled);
        QVERIFY(!cancelled.value->converged);
    }

    void requestsBeyondTheLimitsAreRefused() {
        // Each limit of support/limits.h: one past it is refused before any sampling, the problem naming the
        // field, the limit and the value; at the limit countProblem accepts.
        const Design d = tabletopDesign();
        auto refused = [&](WorkspaceOptions o, const std::string& path, long long limit, long long value) {
            o.pose = d.homePose();
            const auto r = reachableWorkspace(d, o);
            QVERIFY(!r.ok());
            QCOMPARE(r.problems.size(), size_t(1));
            QCOMPARE(r.problems.front().path, path);
            const std::string expected =
                " .. " + std::to_string(limit) + " (the documented limit), got " + std::to_string(value);
            QVERIFY2(r.problems.front().message.find(expected) != std::string::npos,
                     r.problems.front().message.c_str());
        };
        WorkspaceOptions o;
        o.max_samples = kMaxSamples + 1;
        refused(o, "max_samples", kMaxSamples, kMaxSamples + 1);
        o = {};
        o.replicas = kMaxReplicas + 1;
        o.min_samples = o.max_samples = 1 << 20;
        refused(o, "replicas", kMaxReplicas, kMaxReplicas + 1);
        o = {};
        o.face_resolution = kMaxFaceResolution + 1;
        refused(o, "face_resolution", kMaxFaceResolution, kMaxFaceResolution + 1);
        o = {};
        o.threads = kMaxWorkerThreads + 1;
        refused(o, "threads", kMaxWorkerThreads, kMaxWorkerThreads + 1);

        QVERIFY(!countProblem("n", kMaxReplicas, 2, kMaxReplicas));
        QVERIFY(!countProblem("n", 2, 2, kMaxReplicas));
        QVERIFY(countProblem("n", 1, 2, kMaxReplicas));
        QCOMPARE(countProblem("n", 1, 2, kMaxReplicas)->message, std::string("must be 2 .. 1024, got 1"));
    }
};

QTEST_APPLESS_MAIN(TestWorkspace)
#include "test_workspace.moc"
