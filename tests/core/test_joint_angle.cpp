//! The largest joint angle over the reachable workspace (workspace/joint_angle.h): against a dense brute
//! force of the pure-translation workspace (a two-level grid over the sampled box), the shell design's
//! closed form (π: six parallel legs that may point straight down once the joint-angle limit is lifted), an
//! independent uniform random sample of the full 6D workspace that it must dominate, agreement over seeds,
//! and its problems.

#include "stewart/kinematics/inverse.h"
#include "stewart/test/random_designs.h"
#include "stewart/test/workspace_designs.h"
#include "stewart/workspace/joint_angle.h"
#include "stewart/workspace/margin.h"

#include <QtTest/QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

using namespace stewart;
using namespace stewart::workspace;
using namespace stewart::test;

namespace {

//! The design with its joint-angle limit lifted: the set the maximum is taken over.
Design lifted(Design d) {
    d.limits.joint_angle_max = std::numbers::pi;
    return d;
}

//! The largest joint angle at `pose` when it is reachable under `d`'s limits, else −1 [rad].
double reachableAngle(const Design& d, const Pose& pose, LegState& legs) {
    inverseKinematics(d, pose, legs);
    if (!(limitMargin(d, legs) >= 0.0))
        return -1.0;
    return std::max(legs.base_joint_angles.maxCoeff(), legs.platform_joint_angles.maxCoeff());
}

JointAngleMaximum search(const Design& d, WorkspaceKind kind, std::uint64_t seed) {
    JointAngleOptions o;
    o.kind = kind;
    o.pose = d.homePose();
    o.seed = seed;
    const auto r = largestJointAngle(d, o);
    if (!r.ok())
        qFatal("largestJointAngle: %s", formatProblem(r.problems.front()).c_str());
    return *r.value;
}

QString text(double x) {
    return QString::number(x, 'g', 12);
}

} // namespace

class TestJointAngle : public QObject {
    Q_OBJECT

private slots:
    void translationsAgainstBruteForce() {
        const Design d = lifted(tabletopDesign());
        const JointAngleMaximum m = search(tabletopDesign(), WorkspaceKind::Position, 1);
        QCOMPARE(m.kind, WorkspaceKind::Position);
        QVERIFY(m.converged);
        QVERIFY(m.tolerance >= 0.0 && m.tolerance < 1e-8);
        QVERIFY(m.angle >= m.sample_maximum);
        // The answer is a reachable pose, at the design's orientation, whose angle it is.
        LegState legs;
        QCOMPARE(reachableAngle(d, m.pose, legs), m.angle);
        for (int k = 3; k < 6; ++k)
            QCOMPARE(m.pose[k], d.homePose()[k]);
        // Brute force: a 81³ grid of the box, then a zooming grid about each of its 20 best points.
        const CoordinateBox& box = m.sampling_box;
        const int n = 81;
        std::vector<std::pair<double, Pose>> grid;
        double brute = -1.0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                for (int k = 0; k < n; ++k) {
                    Pose p = d.homePose();
                    const int ijk[3] = {i, j, k};
                    for (int c = 0; c < 3; ++c)
                        p[c] = box.minimum[c] + (box.maximum[c] - box.minimum[c]) * ijk[c] / (n - 1);
                    const double a = reachableAngle(d, p, legs);
                    if (a >= 0.0)
                        grid.emplace_back(a, p);
                }
        QVERIFY(grid.size() > 1000);
        std::partial_sort(grid.begin(), grid.begin() + 20, grid.end(),
                          [](const auto& x, const auto& y) { return x.first > y.first; });
        const double coarse = grid.front().first;
        // Zoom: about the best point so far, a 21³ grid of ±2 cells, the cell shrinking 5-fold each level.
        for (int g = 0; g < 20; ++g) {
            Pose centre = grid[static_cast<size_t>(g)].second;
            double best = grid[static_cast<size_t>(g)].first;
            double cell[3];
            for (int c = 0; c < 3; ++c)
                cell[c] = (box.maximum[c] - box.minimum[c]) / (n - 1);
            for (int level = 0; level < 9; ++level) {
                const Pose from = centre;
                for (int i = 0; i < 21; ++i)
                    for (int j = 0; j < 21; ++j)
                        for (int k = 0; k < 21; ++k) {
                            Pose p = from;
                            const int ijk[3] = {i, j, k};
                            for (int c = 0; c < 3; ++c)
                                p[c] += cell[c] * 0.2 * (ijk[c] - 10);
                            const double a = reachableAngle(d, p, legs);
                            if (a > best)
                                best = a, centre = p;
                        }
                for (double& c : cell)
                    c *= 0.2;
            }
            brute = std::max(brute, best);
        }
        qInfo("translations: maximiser %s rad (tolerance %g), samples %s, grid %s, refined grid %s",
              qPrintable(text(m.angle)), m.tolerance, qPrintable(text(m.sample_maximum)),
              qPrintable(text(coarse)), qPrintable(text(brute)));
        // Every grid point is a lower bound; the zoomed grid's last cell is 2.5e-3 m / 5⁹ ≈ 1.3e-9 m.
        QVERIFY2(m.angle >= brute - 1e-12, qPrintable(text(m.angle - brute)));
        QVERIFY2(m.angle - brute < 1e-8, qPrintable(text(m.angle - brute)));
        QVERIFY(m.angle > coarse);
        // Other seeds converge to the same value.
        for (std::uint64_t seed : {2u, 7u}) {
            const JointAngleMaximum other = search(tabletopDesign(), WorkspaceKind::Position, seed);
            QVERIFY2(std::abs(other.angle - m.angle) < 1e-9, qPrintable(text(other.angle - m.angle)));
        }
    }

    void shellDesignReachesStraightDown() {
        // Six parallel legs equal to t: with the joint-angle limit lifted every ℓmin ≤ |t| ≤ ℓmax is
        // reachable, so a leg may point straight down, θ = π (a cone tip: non-smooth, hence the looser test).
        const JointAngleMaximum m = search(shellDesign(), WorkspaceKind::Position, 1);
        qInfo("shell: %s rad, π − it = %g", qPrintable(text(m.angle)), std::numbers::pi - m.angle);
        QVERIFY(m.angle <= std::numbers::pi);
        QVERIFY2(std::numbers::pi - m.angle < 1e-4, qPrintable(text(std::numbers::pi - m.angle)));
        QVERIFY(m.pose[2] < 0.0);
    }

    void fullWorkspaceDominatesRandomSamples() {
        const Design d = lifted(tabletopDesign());
        const JointAngleMaximum m = search(tabletopDesign(), WorkspaceKind::Full, 1);
        QVERIFY(m.angle >= m.sample_maximum);
        LegState legs;
        QCOMPARE(reachableAngle(d, m.pose, legs), m.angle);
        // 200 000 independent uniform samples of the box: none is larger.
        std::mt19937_64 rng(20261215);
        const CoordinateBox& box = m.sampling_box;
        double sampled = -1.0;
        for (int s = 0; s < 200000; ++s) {
            Pose p = d.homePose();
            for (int c = 0; c < 6; ++c)
                p[c] = std::uniform_real_distribution<double>(box.minimum[c], box.maximum[c])(rng);
            sampled = std::max(sampled, reachableAngle(d, p, legs));
        }
        qInfo(
            "full: maximiser %s rad (tolerance %g, %d of %d starts agree, converged %d), Halton samples %s, "
            "200000 random samples %s",
            qPrintable(text(m.angle)), m.tolerance, m.starts_agreeing, m.starts, int(m.converged),
            qPrintable(text(m.sample_maximum)), qPrintable(text(sampled)));
        QVERIFY2(m.angle >= sampled, qPrintable(text(m.angle - sampled)));
        QVERIFY(m.angle >= 1.310); // at least the maximum over 200 000 random samples (1.310 rad)
        for (std::uint64_t seed : {2u, 7u}) {
            const JointAngleMaximum other = search(tabletopDesign(), WorkspaceKind::Full, seed);
            QVERIFY2(std::abs(other.angle - m.angle) < 1e-6, qPrintable(text(other.angle - m.angle)));
        }
    }

    void reproducibleWhateverTheThreads() {
        // 70 000 samples: two sampling rounds; the same answer, bit for bit, on one worker and on three (the
        // evaluation count may differ: the box search stops a face early when any worker finds a sample).
        const Design d = tabletopDesign();
        JointAngleOptions o;
        o.kind = WorkspaceKind::Orientation;
        o.pose = d.homePose();
        o.samples = 70000;
        o.threads = 1;
        const auto one = largestJointAngle(d, o);
        o.threads = 3;
        const auto three = largestJointAngle(d, o);
        QVERIFY(one.ok() && three.ok());
        QCOMPARE(one.value->samples, std::int64_t{70000});
        QCOMPARE(one.value->sample_maximum, three.value->sample_maximum);
        QCOMPARE(one.value->angle, three.value->angle);
    }

    void problems() {
        const Design d = tabletopDesign();
        JointAngleOptions o;
        o.pose = d.homePose();
        o.starts = 0;
        o.samples = 0;
        o.coordinate_tolerance = -1.0;
        auto r = largestJointAngle(d, o);
        QVERIFY(!r.ok());
        QStringList paths;
        for (const Problem& p : r.problems)
            paths << QString::fromStdString(p.path);
        QCOMPARE(paths, (QStringList{"samples", "starts", "coordinate_tolerance"}));
        o = {};
        o.pose = d.homePose();
        o.pose[2] = 1.0; // every leg far too long
        r = largestJointAngle(d, o);
        QVERIFY(!r.ok());
        QCOMPARE(r.problems.front().path, std::string("pose"));
        QVERIFY(r.problems.front().message.find("not reachable") != std::string::npos);
        // A pose beyond the joint-angle limit only is a start: that limit is lifted.
        o = {};
        o.kind = WorkspaceKind::Position;
        o.pose = d.homePose();
        Design tight = d;
        tight.limits.joint_angle_max = 0.01;
        r = largestJointAngle(tight, o);
        QVERIFY(r.ok());
        QCOMPARE(r.value->angle, search(d, WorkspaceKind::Position, 1).angle);
        // Cancelled before it starts: the samples' maximum only.
        std::stop_source stop;
        stop.request_stop();
        r = largestJointAngle(d, o, stop.get_token());
        QVERIFY(r.ok() && r.value->cancelled);
    }
};

QTEST_APPLESS_MAIN(TestJointAngle)
#include "test_joint_angle.moc"
