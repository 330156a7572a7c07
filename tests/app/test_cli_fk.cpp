// stewart-cli fk, in process: the pose of leg lengths made by the inverse kinematics comes back (tracking and
// --all), every --all solution has the input lengths, the readable form, and bad or impossible lengths.
#include "cli_runner.h"

#include "stewart/io/design_file.h"
#include "stewart/kinematics/inverse.h"

#include <QRegularExpression>
#include <QTest>

#include <cmath>

using namespace stewart;
using stewart::testing::runCli;
using stewart::testing::shippedDesign;

namespace {

Design shipped() {
    return readDesignFile(shippedDesign().toStdString()).value->design;
}

QString lengthsText(const Vector6& l) {
    QStringList parts;
    for (int i = 0; i < 6; ++i)
        parts << QString::number(l[i], 'g', 17);
    return parts.join(',');
}

Pose poseOf(const nlohmann::json& j) {
    return Pose{j[0].get<double>(), j[1].get<double>(), j[2].get<double>(),
                j[3].get<double>(), j[4].get<double>(), j[5].get<double>()};
}

double distance(const Pose& a, const Pose& b) {
    return (a.vector() - b.vector()).cwiseAbs().maxCoeff();
}

} // namespace

class TestCliFk : public QObject {
    Q_OBJECT

private slots:
    void trackingFindsThePoseTheLengthsCameFrom() {
        const Design d = shipped();
        const Pose truth{0.004, -0.003, d.home_height + 0.002, 0.01, -0.02, 0.015};
        const auto r =
            runCli({"fk", shippedDesign(), "--lengths", lengthsText(legLengths(d, truth)), "--json"});
        QCOMPARE(r.exit_code, 0);
        const auto j = r.json();
        QCOMPARE(QString::fromStdString(j["status"]), QString("converged"));
        QCOMPARE(QString::fromStdString(j["method"]), QString("tracking_newton"));
        QVERIFY(j["complex_count"].is_null());
        QCOMPARE(j["solutions"].size(), size_t(1));
        const auto& s = j["solutions"][0];
        QVERIFY(distance(poseOf(s["pose"]), truth) < 1e-9);
        QVERIFY(s["residual"].get<double>() <= 1e-12);
        QVERIFY(s["reachable"].get<bool>());
        QVERIFY(s["condition_number_2"].get<double>() >= 1.0);
        QCOMPARE(std::abs(s["det_jacobian_sign"].get<int>()), 1);
    }

    void allModesContainTheTruthAndOnlyPosesWithTheLengths() {
        const Design d = shipped();
        const Pose truth{0.001, 0.002, d.home_height - 0.001, -0.01, 0.005, 0.02};
        const Vector6 lengths = legLengths(d, truth);
        const auto r = runCli({"fk", shippedDesign(), "--lengths", lengthsText(lengths), "--all", "--json"});
        QCOMPARE(r.exit_code, 0);
        const auto j = r.json();
        QCOMPARE(QString::fromStdString(j["method"]), QString("study_parameter_homotopy"));
        const auto& solutions = j["solutions"];
        QVERIFY(!solutions.empty() && solutions.size() <= 40);
        double closest = 1e9;
        for (const auto& s : solutions) {
            const Pose p = poseOf(s["pose"]);
            closest = std::min(closest, distance(p, truth));
            // Every reported pose has the input lengths (checked by the IK, not by the solver's residual).
            QVERIFY((legLengths(d, p) - lengths).cwiseAbs().maxCoeff() < 1e-9);
        }
        QVERIFY2(closest < 1e-9, qPrintable(QString::number(closest)));
        // The shipped design is planar: every pose has its mirror in the base plane (z -> -z).
        int below = 0;
        for (const auto& s : solutions)
            below += poseOf(s["pose"]).z < 0 ? 1 : 0;
        QCOMPARE(2 * below, static_cast<int>(solutions.size()));
        QCOMPARE(j["solutions"].size() + j["complex_count"].get<size_t>() +
                         j["at_infinity_count"].get<size_t>() + j["failed_path_count"].get<size_t>() <=
                     j["path_count"].get<size_t>(),
                 true);
    }

    void readableFormNamesTheModes() {
        const Design d = shipped();
        const auto r =
            runCli({"fk", shippedDesign(), "--lengths", lengthsText(legLengths(d, d.homePose())), "--all"});
        QCOMPARE(r.exit_code, 0);
        QVERIFY(r.out.contains("assembly modes: "));
        QVERIFY(r.out.contains("reachable"));
        // Engineering units, one per dimension (every angle in deg, none in mrad).
        QVERIFY(r.out.contains(" mm") && r.out.contains(" deg") && !r.out.contains(" mrad"));
        QVERIFY(!r.out.contains(QRegularExpression("\\b(nan|inf)\\b")));
    }

    void badLengths_data() {
        QTest::addColumn<QString>("lengths");
        QTest::addColumn<QString>("expected");
        QTest::newRow("five")
            << "0.36,0.36,0.36,0.36,0.36"
            << "--lengths: '0.36,0.36,0.36,0.36,0.36': expected six leg lengths L1,...,L6 [m], got 5";
        QTest::newRow("nan") << "0.36,nan,0.36,0.36,0.36,0.36"
                             << "is not a finite number";
        QTest::newRow("negative") << "0.36,-0.36,0.36,0.36,0.36,0.36"
                                  << "non_positive_length";
        // Legs 1 and 2 share no joint but their joints are 10 mm apart on both plates: lengths 0.3 m apart
        // break the triangle inequality through the plates.
        QTest::newRow("impossible") << "0.36,0.66,0.36,0.36,0.36,0.36"
                                    << "impossible_lengths";
    }

    void badLengths() {
        QFETCH(QString, lengths);
        QFETCH(QString, expected);
        for (const QStringList& extra : {QStringList{}, QStringList{"--all"}}) {
            const auto r = runCli(QStringList{"fk", shippedDesign(), "--lengths", lengths} + extra);
            QCOMPARE(r.exit_code, 3);
            QVERIFY2(r.err.contains(expected), qPrintable(r.err));
            QVERIFY(!r.out.contains("nan"));
        }
    }

    void lengthsAreRequired() {
        const auto r = runCli({"fk", shippedDesign()});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains("--lengths"));
    }
};

QTEST_APPLESS_MAIN(TestCliFk)
#include "test_cli_fk.moc"
