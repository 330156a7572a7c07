//! Dexterity index and global conditioning index: a point region equals 1/κ at the pose, agreement with an
//! independent plain Monte-Carlo estimate from evaluatePose, the error shrinking as samples grow,
//! convergence to a tolerance, κ_2 against κ_F, the workspace domain, reproducibility.

#include "stewart/kinematics/jacobian.h"
#include "stewart/support/limits.h"
#include "stewart/workspace/dexterity.h"

#include <QtTest/QtTest>

#include <cmath>
#include <random>

using namespace stewart;
using namespace stewart::workspace;

namespace {

DexterityOptions centralRegion(const Design& d) {
    DexterityOptions o;
    o.pose = d.homePose();
    o.half_ranges << 0.02, 0.02, 0.02, 0.1, 0.1, 0.1;
    return o;
}

} // namespace

class TestDexterity : public QObject {
    Q_OBJECT

private slots:
    void pointRegionIsTheCondition() {
        const Design d = tabletopDesign();
        DexterityOptions o;
        o.pose = Pose{0.01, 0.0, d.home_height, 0.0, 0.02, 0.0};
        PoseEvaluation e;
        evaluatePose(d, o.pose, e, ConditionMetric::Both);
        for (ConditionKind kind : {ConditionKind::Frobenius, ConditionKind::Two}) {
            o.kappa = kind;
            const DexterityResult r = *dexterity(d, o).value;
            const double expected = kind == ConditionKind::Frobenius ? e.inverse_condition_number_frobenius
                                                                     : e.inverse_condition_number_2;
            QVERIFY(std::abs(r.dexterity_index - expected) < 1e-12 * expected);
            QVERIFY(std::abs(*r.global_conditioning_index - expected) < 1e-12 * expected);
            QCOMPARE(r.dexterity_index_error, 0.0);
            QVERIFY(r.converged);
        }
    }

    void agreesWithPlainMonteCarlo() {
        const Design d = tabletopDesign();
        DexterityOptions o = centralRegion(d);
        o.tolerance = 1e-4;
        const DexterityResult r = *dexterity(d, o).value;
        QVERIFY(r.converged);
        // Independent: pseudo-random uniform samples, evaluatePose, the definitions written out.
        std::mt19937_64 rng(99);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        PoseEvaluation e;
        const int n = 200000;
        double sum = 0, sum2 = 0, inverse_sum = 0;
        double reachable = 0;
        for (int k = 0; k < n; ++k) {
            Pose p = o.pose;
            for (int c = 0; c < 6; ++c)
                p[c] += u(rng) * o.half_ranges[c];
            evaluatePose(d, p, e, ConditionMetric::Frobenius);
            const double kappa = *e.conditionNumberFrobenius();
            sum += kappa, sum2 += kappa * kappa;
            if (e.reachable())
                inverse_sum += 1.0 / kappa, ++reachable;
        }
        const double mean = sum / n;
        const double mean_error = std::sqrt((sum2 / n - mean * mean) / n);
        const double di = 1.0 / mean, di_error = mean_error / (mean * mean);
        const double combined = std::hypot(di_error, r.dexterity_index_error);
        QVERIFY2(std::abs(r.dexterity_index - di) < 4.0 * combined,
                 qPrintable(QString("%1 vs %2 (± %3)").arg(r.dexterity_index).arg(di).arg(combined)));
        QVERIFY(std::abs(r.reachable_fraction - reachable / n) < 0.01);
        QVERIFY(std::abs(*r.global_conditioning_index - inverse_sum / reachable) <
                1e-3 * inverse_sum / reachable);
    }

    void errorShrinksAsSamplesGrow() {
        const Design d = tabletopDesign();
        DexterityOptions o = centralRegion(d);
        o.half_ranges *= 3.0; // κ varies more
        o.tolerance = 0.0;
        double previous = INFINITY;
        for (std::int64_t n : {1024, 8192, 65536}) {
            o.min_samples = o.max_samples = n;
            const DexterityResult r = *dexterity(d, o).value;
            QCOMPARE(r.samples, n);
            QVERIFY2(r.dexterity_index_error < 0.6 * previous,
                     qPrintable(QString::number(r.dexterity_index_error)));
            previous = r.dexterity_index_error;
        }
    }

    void convergesToTolerance() {
        const Design d = tabletopDesign();
        DexterityOptions o = centralRegion(d);
        o.half_ranges *= 3.0;
        o.tolerance = 2e-4;
        const DexterityResult r = *dexterity(d, o).value;
        QVERIFY(r.converged);
        QVERIFY(r.dexterity_index_error <= 2e-4 * r.dexterity_index);
        QVERIFY(r.global_conditioning_index_error <= 2e-4 * *r.global_conditioning_index);
        QVERIFY(r.reachable_fraction > 0.0 && r.reachable_fraction < 1.0);
        // Reproducible from the seed; another seed agrees within the errors.
        const DexterityResult again = *dexterity(d, o).value;
        QCOMPARE(again.dexterity_index, r.dexterity_index);
        o.seed = 7;
        const DexterityResult other = *dexterity(d, o).value;
        QVERIFY(other.dexterity_index != r.dexterity_index);
        QVERIFY(std::abs(other.dexterity_index - r.dexterity_index) <
                5.0 * std::hypot(other.dexterity_index_error, r.dexterity_index_error));
    }

    void kappaTwoAndWorkspaceDomain() {
        const Design d = tabletopDesign();
        DexterityOptions o = centralRegion(d);
        const DexterityResult f = *dexterity(d, o).value;
        o.kappa = ConditionKind::Two;
        const DexterityResult two = *dexterity(d, o).value;
        // κ_2 ≤ κ_F ≤ 6 κ_2, so the indices order the same way.
        QVERIFY(two.dexterity_index > f.dexterity_index);
        QVERIFY(two.dexterity_index < 6.0 * f.dexterity_index);
        QVERIFY(*f.global_conditioning_index <= 1.0 / 6.0);
        o.kappa = ConditionKind::Frobenius;
        o.gci_domain = GciDomain::ReachableWorkspace;
        o.tolerance = 0.01;
        const DexterityResult w = *dexterity(d, o).value;
        QVERIFY(w.global_conditioning_index);
        QVERIFY(*w.global_conditioning_index > 0.0 && *w.global_conditioning_index <= 1.0 / 6.0);
        QVERIFY(w.gci_reachable_samples > 0);
        QVERIFY(w.global_conditioning_index_error <= 0.01 * *w.global_conditioning_index);
        QCOMPARE(w.gci_box.minimum.size(), size_t(6));
    }

    void problems() {
        const Design d = tabletopDesign();
        DexterityOptions o = centralRegion(d);
        o.half_ranges[2] = -0.01;
        QVERIFY(!dexterity(d, o).ok());
        o = centralRegion(d);
        o.pose.x = NAN;
        QVERIFY(!dexterity(d, o).ok());
        // Beyond the limits of support/limits.h: refused with the limit named.
        for (int k = 0; k < 4; ++k) {
            o = centralRegion(d);
            std::string path;
            if (k == 0)
                o.max_samples = kMaxSamples + 1, path = "max_samples";
            else if (k == 1)
                o.replicas = kMaxReplicas + 1, o.min_samples = o.max_samples = 1 << 20, path = "replicas";
            else if (k == 2)
                o.face_resolution = kMaxFaceResolution + 1, path = "face_resolution";
            else
                o.threads = kMaxWorkerThreads + 1, path = "threads";
            const auto r = dexterity(d, o);
            QVERIFY(!r.ok());
            QCOMPARE(r.problems.size(), size_t(1));
            QCOMPARE(r.problems.front().path, path);
            QVERIFY2(r.problems.front().message.find("(the documented limit)") != std::string::npos,
                     r.problems.front().message.c_str());
        }
    }
};

QTEST_APPLESS_MAIN(TestDexterity)
#include "test_dexterity.moc"
