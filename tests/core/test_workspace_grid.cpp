//! The workspace grid (stewart/workspace/boundary.h) that the 3D view draws: the limit margin against its
//! closed form on the spherical-shell design at every node, its sign against the core's reachability test
//! (lengths, joint angles, interference) on the shipped design, the three-fold symmetry of the margin, a
//! grid that closes (every outer node outside), the node volume against the exact volume, problems and
//! cancellation, and agreement with the sampled volume of reachable.h on the shipped design.

#include "stewart/kinematics/interference.h"
#include "stewart/support/limits.h"
#include "stewart/test/workspace_designs.h"
#include "stewart/workspace/boundary.h"
#include "stewart/workspace/cell.h"
#include "stewart/workspace/reachable.h"

#include <QtTest/QtTest>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>

using namespace stewart;
using namespace stewart::workspace;
using namespace stewart::test;

namespace {

bool onOuterFace(const WorkspaceGrid& g, int i, int j, int k) {
    return i == 0 || j == 0 || k == 0 || i == g.counts[0] - 1 || j == g.counts[1] - 1 || k == g.counts[2] - 1;
}

//! The crossing design with limits that bound its workspace; at rz = 0.3 rad legs 1 and 2 pass 15 mm apart
//! at the home position, and the 10 mm leg diameter cuts into the workspace.
Design boundedCrossing() {
    Design d = crossingDesign();
    d.limits = Limits{0.1, 0.45, 1.2, 0.01};
    return d;
}

Pose turned(const Design& d, double rz) {
    Pose p = d.homePose();
    p.rz = rz;
    return p;
}

} // namespace

class TestWorkspaceGrid : public QObject {
    Q_OBJECT

private slots:
    void marginMatchesClosedFormOnShell() {
        const Design d = shellDesign();
        const auto r = sampleWorkspaceGrid(d, d.homePose());
        QVERIFY(r.ok());
        const WorkspaceGrid& g = *r.value;
        QVERIFY(!g.cancelled);
        // 48 nodes along the longest edge (x and y: 2 ℓmax sin θ = 0.339 m), the same spacing along z.
        QCOMPARE(std::max({g.counts[0], g.counts[1], g.counts[2]}), 48);
        QCOMPARE(g.margin.size(), size_t(g.counts[0]) * size_t(g.counts[1]) * size_t(g.counts[2]));
        double worst = 0.0;
        for (int k = 0; k < g.counts[2]; ++k)
            for (int j = 0; j < g.counts[1]; ++j)
                for (int i = 0; i < g.counts[0]; ++i) {
                    const double exact = shellMargin(g.position(i, j, k));
                    const double got = g.margin[g.index(i, j, k)];
                    // float storage: relative rounding 6e-8
                    worst = std::max(worst, std::abs(got - exact) / std::max(1.0, std::abs(exact)));
                }
        QVERIFY2(worst < 1e-6, qPrintable(QString::number(worst)));
    }

    void nodeVolumeApproachesExactVolume() {
        const Design d = shellDesign();
        const double exact = shellVolume();
        // Node counting errs by at most the volume of the band within half a cell diagonal of the boundary,
        // area · √3 h; in practice the errors on the two sides of the surface cancel to well under that.
        const double area = 2.0 * std::numbers::pi * (1.0 - std::cos(kShellCone)) *
                                (kShellLegMax * kShellLegMax + kShellLegMin * kShellLegMin) +
                            std::numbers::pi * std::sin(kShellCone) *
                                (kShellLegMax * kShellLegMax - kShellLegMin * kShellLegMin);
        for (int resolution : {24, 48, 96}) {
            WorkspaceGridOptions o;
            o.resolution = resolution;
            const WorkspaceGrid g = *sampleWorkspaceGrid(d, d.homePose(), o).value;
            const double error = std::abs(g.nodeVolume() - exact);
            QVERIFY2(error < area * std::sqrt(3.0) * g.spacing,
                     qPrintable(QString("%1: %2 vs %3").arg(resolution).arg(g.nodeVolume()).arg(exact)));
            if (resolution == 96)
                QVERIFY2(error < 0.01 * exact,
                         qPrintable(QString("%1 vs %2").arg(g.nodeVolume()).arg(exact)));
        }
    }

    void agreesWithTheSampledVolumeOnTheShippedDesign() {
        // Two independent estimates of the shipped design's constant-orientation workspace: the node count
        // of the grid and the randomised-QMC volume of reachable.h (423.5 ± 2.8 cm³ at 1 %).
        const Design d = tabletopDesign();
        WorkspaceOptions o;
        o.pose = d.homePose();
        o.tolerance = 0.005;
        const WorkspaceVolume v = *reachableWorkspace(d, o).value;
        WorkspaceGridOptions g;
        g.resolution = 96;
        const WorkspaceGrid grid = *sampleWorkspaceGrid(d, d.homePose(), g).value;
        QVERIFY2(std::abs(grid.nodeVolume() - v.volume) < 0.01 * v.volume + 3.0 * v.volume_error,
                 qPrintable(QString("grid %1 vs sampled %2 ± %3")
                                .arg(grid.nodeVolume())
                                .arg(v.volume)
                                .arg(v.volume_error)));
    }

    void gridCloses() {
        for (const auto& [d, pose] : {std::pair{shellDesign(), shellDesign().homePose()},
                                      std::pair{tabletopDesign(), tabletopDesign().homePose()},
                                      std::pair{boundedCrossing(), turned(boundedCrossing(), 0.3)}}) {
            const WorkspaceGrid g = *sampleWorkspaceGrid(d, pose).value;
            QVERIFY(g.reachable_nodes > 0);
            for (int k = 0; k < g.counts[2]; ++k)
                for (int j = 0; j < g.counts[1]; ++j)
                    for (int i = 0; i < g.counts[0]; ++i)
                        if (onOuterFace(g, i, j, k))
                            QVERIFY2(g.margin[g.index(i, j, k)] < 0.0f,
                                     qPrintable(QString("node %1 %2 %3").arg(i).arg(j).arg(k)));
        }
    }

    void signIsTheCoreReachability() {
        // At orientations away from home, with interference active: every node whose margin is clearly
        // non-zero is reachable exactly when the core's reachability test says so, and every kind of limit
        // is violated in part of the grids.
        ReasonMask seen = 0;
        for (const auto& [d, pose] :
             {std::pair{tabletopDesign(), Pose{0.0, 0.0, tabletopDesign().home_height, 0.02, 0.0, 0.05}},
              std::pair{boundedCrossing(), turned(boundedCrossing(), 0.3)}}) {
            const std::optional<ReasonMask> reasons = checkSigns(d, pose);
            QVERIFY(reasons); // the node that disagrees is printed
            seen |= *reasons;
        }
        QVERIFY(seen & kLegTooShort);
        QVERIFY(seen & kLegTooLong);
        QVERIFY(seen & kJointAngle);
        QVERIFY(seen & kLegInterference);
    }

    void interferenceMargin() {
        // Legs 1 and 2 of the crossing design meet at the home pose: clearance 0, margin (0 − D)/D = −1.
        const Design d = boundedCrossing();
        LegState legs;
        inverseKinematics(d, d.homePose(), legs);
        QVERIFY(std::abs(limitMargin(d, legs) + 1.0) < 1e-12);
        // Turned, the legs pass at c = legClearance; with a leg diameter D = 0.95 c the margin is
        // (c − D)/D = 1/0.95 − 1, smaller than every other margin there.
        inverseKinematics(d, turned(d, 0.3), legs);
        const double c = legClearance(d, legs).distance;
        QVERIFY(c > 0.011 && c < 0.02);
        Design unchecked = d;
        unchecked.limits.leg_diameter = 0.0;
        const double others = limitMargin(unchecked, legs);
        Design tight = d;
        tight.limits.leg_diameter = 0.95 * c;
        QVERIFY(1.0 / 0.95 - 1.0 < others);
        QVERIFY(std::abs(limitMargin(tight, legs) - (1.0 / 0.95 - 1.0)) < 1e-12);
        QVERIFY(std::abs(limitMargin(d, legs) - std::min(others, (c - 0.01) / 0.01)) < 1e-15);
    }

    void marginHasThreeFoldSymmetry() {
        // A turn of 120° about z maps the symmetric layout onto itself (legs renumbered), so the margin at
        // the home orientation is the same at t and Rz(120°) t.
        Design d = tabletopDesign();
        d.limits.leg_diameter = 0.008; // the clearance term takes part (10 mm at the home pose)
        const double c = std::cos(2.0 * std::numbers::pi / 3.0), s = std::sin(2.0 * std::numbers::pi / 3.0);
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-0.05, 0.05);
        LegState a, b;
        for (int n = 0; n < 200; ++n) {
            Pose p = d.homePose();
            p.x = u(rng), p.y = u(rng), p.z += u(rng);
            Pose q = p;
            q.x = c * p.x - s * p.y;
            q.y = s * p.x + c * p.y;
            inverseKinematics(d, p, a);
            inverseKinematics(d, q, b);
            QVERIFY(std::abs(limitMargin(d, a) - limitMargin(d, b)) < 1e-12);
        }
    }

    void problemsAndCancellation() {
        const Design d = tabletopDesign();
        Pose far = d.homePose();
        far.z += 0.5;
        const auto unreachable = sampleWorkspaceGrid(d, far);
        QVERIFY(!unreachable.ok());
        QCOMPARE(unreachable.problems.front().path, std::string("pose"));
        QVERIFY(unreachable.problems.front().message.find("leg_too_long") != std::string::npos);
        WorkspaceGridOptions o;
        o.resolution = 3;
        const auto coarse = sampleWorkspaceGrid(d, d.homePose(), o);
        QVERIFY(!coarse.ok());
        QCOMPARE(coarse.problems.front().path, std::string("resolution"));
        QVERIFY(coarse.problems.front().message.find("got 3") != std::string::npos);
        // Beyond the limits of support/limits.h: refused with the limit named.
        o = {};
        o.resolution = kMaxGridResolution + 1;
        QVERIFY(sampleWorkspaceGrid(d, d.homePose(), o)
                    .problems.front()
                    .message.find("256 (the documented limit), got 257") != std::string::npos);
        o = {};
        o.face_resolution = kMaxFaceResolution + 1;
        const auto faces = sampleWorkspaceGrid(d, d.homePose(), o);
        QCOMPARE(faces.problems.size(), size_t(1));
        QCOMPARE(faces.problems.front().path, std::string("face_resolution"));
        QVERIFY(faces.problems.front().message.find("64 (the documented limit), got 65") !=
                std::string::npos);
        o = {};
        o.threads = kMaxWorkerThreads + 1;
        const auto threads = sampleWorkspaceGrid(d, d.homePose(), o);
        QCOMPARE(threads.problems.size(), size_t(1));
        QCOMPARE(threads.problems.front().path, std::string("threads"));
        Pose nan = d.homePose();
        nan.ry = std::nan("");
        QVERIFY(!sampleWorkspaceGrid(d, nan).ok());
        std::stop_source stop;
        stop.request_stop();
        const auto cancelled = sampleWorkspaceGrid(d, d.homePose(), {}, stop.get_token());
        QVERIFY(cancelled.ok());
        QVERIFY(cancelled.value->cancelled);
    }

private:
    static std::optional<ReasonMask> checkSigns(const Design& d, const Pose& pose) {
        const WorkspaceGrid g = *sampleWorkspaceGrid(d, pose).value;
        CellScratch scratch;
        prepareDesign(d, scratch);
        ReasonMask seen = 0;
        std::int64_t reachable = 0, compared = 0, total = 0;
        for (int k = 0; k < g.counts[2]; ++k)
            for (int j = 0; j < g.counts[1]; ++j)
                for (int i = 0; i < g.counts[0]; ++i) {
                    Pose p = pose;
                    const Vector3 t = g.position(i, j, k);
                    p.x = t.x(), p.y = t.y(), p.z = t.z();
                    const ReasonMask mask = evaluateReachability(d, p, scratch);
                    const float m = g.margin[g.index(i, j, k)];
                    reachable += m >= 0.0f;
                    ++total;
                    seen |= mask;
                    if (std::abs(m) < 1e-6f)
                        continue; // on a limit: float rounding may take either side
                    ++compared;
                    if ((m > 0.0f) != reachableByLimits(mask)) {
                        qWarning("node %d %d %d: margin %g, reasons %d", i, j, k, double(m), int(mask));
                        return std::nullopt;
                    }
                }
        if (reachable != g.reachable_nodes || compared < total * 99 / 100) {
            qWarning("reachable %lld of %lld, compared %lld of %lld", (long long)reachable,
                     (long long)g.reachable_nodes, (long long)compared, (long long)total);
            return std::nullopt;
        }
        return seen;
    }
};

QTEST_APPLESS_MAIN(TestWorkspaceGrid)
#include "test_workspace_grid.moc"
