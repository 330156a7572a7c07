// stewart-cli analyze and size in process (runCli), run as a user would: parsed output, exit statuses.
#include "cli_runner.h"

#include "stewart/io/design_file.h"
#include "stewart/kinematics/jacobian.h"
#include "stewart/statics/sizing.h"

#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <fstream>
#include <numbers>

using namespace stewart;
using stewart::testing::runCli;
using stewart::testing::shippedDesign;

namespace {

//! Rounds to `digits` significant digits (how Table 1 states its numbers).
double significant(double v, int digits) {
    const double scale = std::pow(10.0, digits - 1 - std::floor(std::log10(std::abs(v))));
    return std::round(v * scale) / scale;
}

Design shipped() {
    return readDesignFile(shippedDesign().toStdString()).value->design;
}

void expectNoNonFinite(const QString& text) {
    static const QRegularExpression nonFinite("\\b(nan|inf|infinity)\\b",
                                              QRegularExpression::CaseInsensitiveOption);
    QVERIFY2(!nonFinite.match(text).hasMatch(), qPrintable(text.left(400)));
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    QString writeFile(const QString& name, const std::string& text) {
        const QString path = dir_.filePath(name);
        std::ofstream(path.toStdString(), std::ios::binary) << text;
        return path;
    }

    std::string shippedText() {
        std::ifstream in(shippedDesign().toStdString());
        return {std::istreambuf_iterator<char>(in), {}};
    }

private slots:
    void analyzeHomeJsonMatchesCore() {
        const auto r = runCli({"analyze", shippedDesign(), "--json"});
        QCOMPARE(r.exit_code, 0);
        const auto j = r.json();
        const Design d = shipped();
        PoseEvaluation e;
        evaluatePose(d, d.homePose(), e);
        QCOMPARE(j["leg_lengths"].size(), size_t(6));
        for (int i = 0; i < 6; ++i) {
            // Six equal leg lengths at the home pose of the symmetric design.
            QVERIFY(std::abs(j["leg_lengths"][i].get<double>() - j["leg_lengths"][0].get<double>()) < 1e-15);
            QCOMPARE(j["leg_lengths"][i].get<double>(), e.legs.lengths[i]);
            for (int c = 0; c < 6; ++c) {
                QCOMPARE(j["jacobian"][i][c].get<double>(), e.jacobian(i, c));
                QCOMPARE(j["weighted_jacobian"][i][c].get<double>(), e.weighted_jacobian(i, c));
            }
        }
        QCOMPARE(j["det_weighted_jacobian"].get<double>(), std::abs(e.det_weighted_jacobian));
        QCOMPARE(j["condition_number_2"].get<double>(), *e.conditionNumber2());
        QCOMPARE(j["condition_number_frobenius"].get<double>(), *e.conditionNumberFrobenius());
        QVERIFY(j["condition_number_2"].get<double>() >= 1.0);
        QVERIFY(j["condition_number_frobenius"].get<double>() >= 6.0);
        QCOMPARE(j["reachable"].get<bool>(), true);
        QCOMPARE(j["singular"].get<bool>(), false);
        QVERIFY(j["violations"].empty());
        QVERIFY(r.err.isEmpty());
    }

    void analyzePoseBothSpellings() {
        const QString pose = "-0.01,0.002,0.25,0.003,-0.002,0.02";
        const auto a = runCli({"analyze", shippedDesign(), "--pose", pose, "--json"});
        const auto b = runCli({"analyze", shippedDesign(), "--pose=" + pose, "--json"});
        const auto c = runCli({"analyze", "--json", "--pose", pose, shippedDesign()});
        QCOMPARE(a.exit_code, 0);
        QCOMPARE(a.out, b.out);
        QCOMPARE(a.out, c.out);
        const Design d = shipped();
        const Vector6 expected = legLengths(d, Pose{-0.01, 0.002, 0.25, 0.003, -0.002, 0.02});
        const auto j = a.json();
        for (int i = 0; i < 6; ++i)
            QCOMPARE(j["leg_lengths"][i].get<double>(), expected[i]);
    }

    void analyzeReadableTableHasUnits() {
        const auto r = runCli({"analyze", shippedDesign()});
        QCOMPARE(r.exit_code, 0);
        QVERIFY(r.out.contains("mm"));
        QVERIFY(r.out.contains("condition number (2-norm)"));
        QVERIFY(r.out.contains("condition number (Frobenius)"));
        QVERIFY(r.out.contains("reachable:                    yes"));
        expectNoNonFinite(r.out);
    }

    void sizeReproducesTable1() {
        const auto r = runCli({"size", shippedDesign(), "--json"});
        QCOMPARE(r.exit_code, 0);
        const auto j = r.json();
        // Table 1: net force "1 kN" (1 significant digit of 986.96 N), net torque "150 N m" (2 digits of
        // 148.04 N m), ratio 0.15 m (exact: I Δφ / (m Δx) = 0.01 · 3e-3 / (5 · 40e-6)).
        QCOMPARE(significant(j["net_force_peak"].get<double>(), 1), 1000.0);
        QVERIFY(std::abs(j["net_force_peak"].get<double>() -
                         0.5 * 5 * 40e-6 * std::pow(2 * std::numbers::pi * 500, 2)) < 1e-9);
        QCOMPARE(significant(j["net_torque_peak"].get<double>(), 2), 150.0);
        QVERIFY(std::abs(j["torque_to_force_ratio"].get<double>() - 0.15) < 1e-15);
        // Peak actuator force 0.88 kN (2 digits; the study's box model) and r_a = 15 cm (2 digits).
        QCOMPARE(significant(j["actuator_force_peak"]["force_box"].get<double>(), 2), 880.0);
        QCOMPARE(significant(j["platform_radius_for_torque"].get<double>(), 2), 0.15);
        for (const char* key :
             {"force_box", "force_ball", "torque_box", "torque_ball", "combined_box", "combined_ball"})
            QVERIFY2(j["actuator_force_peak"][key].is_number(), key);
        // The same numbers as the core.
        const SizingReport s = sizeActuators(shipped(), shipped().homePose());
        QCOMPARE(j["actuator_force_peak"]["combined_ball"].get<double>(),
                 s.actuator_force_peak->combined_ball);
        QCOMPARE(j["leg_stroke"].get<double>(), s.leg_stroke);
        QCOMPARE(j["leg_speed_peak"].get<double>(), s.leg_speed_peak);
        QVERIFY(s.leg_stroke > 0.0 && s.leg_speed_peak > 0.0);
        // Ball ≤ box for each requirement: a ball of radius F fits inside the box of half-width F.
        QVERIFY(j["actuator_force_peak"]["force_ball"].get<double>() <=
                j["actuator_force_peak"]["force_box"].get<double>());
    }

    void sizeReadableTable() {
        const auto r = runCli({"size", shippedDesign()});
        QCOMPARE(r.exit_code, 0);
        QVERIFY(r.out.contains("986.96 N"));
        QVERIFY(r.out.contains("148.044 N m"));
        QVERIFY(r.out.contains("box model"));
        expectNoNonFinite(r.out);
    }

    void badDesignFiles_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected"); // a fragment every error report must contain
        const std::string good = shippedText();
        std::string truncated = good.substr(0, good.size() / 2);
        QTest::newRow("truncated") << QString::fromStdString(truncated) << "line ";
        std::string wrong_type = good;
        wrong_type.replace(wrong_type.find("\"base_radius\": 0.3"), 18, "\"base_radius\": \"0.3\"");
        QTest::newRow("wrong type") << QString::fromStdString(wrong_type)
                                    << "geometry.base_radius: expected a number";
        std::string negative = good;
        negative.replace(negative.find("\"base_radius\": 0.3"), 18, "\"base_radius\": -0.3");
        QTest::newRow("negative radius")
            << QString::fromStdString(negative) << "geometry.base_radius: must be > 0";
        std::string nan = good;
        nan.replace(nan.find("\"base_radius\": 0.3"), 18, "\"base_radius\": NaN");
        QTest::newRow("NaN") << QString::fromStdString(nan) << "line 7, column";
        std::string overflow = good;
        overflow.replace(overflow.find("\"base_radius\": 0.3"), 18, "\"base_radius\": 1e999");
        QTest::newRow("1e999") << QString::fromStdString(overflow) << "line 7";
        const std::string general =
            R"({"format": "stewart-designer/design", "version": 1, "geometry": {"kind": "general", "home_height": 0.3,
             "base_joints": [[0.3,0,0],[0,0.3,0],[-0.3,0,0],[0,-0.3,0],[0.2,0.2,0]],
             "platform_joints": [[0.1,0,0],[0,0.1,0],[-0.1,0,0],[0,-0.1,0],[0.07,0.07,0],[-0.07,-0.07,0]]}})";
        QTest::newRow("missing joint")
            << QString::fromStdString(general) << "geometry.base_joints: expected an array of 6 joints";
        QTest::newRow("not json") << "hello"
                                  << "line 1, column 1";
        QTest::newRow("wrong format") << R"({"format": "x", "version": 1})"
                                      << "format: expected \"stewart-designer/design\"";
    }

    void badDesignFiles() {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        const QString path = writeFile("bad.stewart.json", text.toStdString());
        for (const char* command : {"analyze", "size"}) {
            const auto r = runCli({command, path, "--json"});
            QCOMPARE(r.exit_code, 3);
            QVERIFY2(r.err.contains(expected), qPrintable(r.err));
            QVERIFY2(r.err.startsWith(path), qPrintable(r.err)); // names the file
            QVERIFY(r.out.isEmpty());
        }
    }

    void everyProblemIsListed() {
        std::string text = shippedText();
        text.replace(text.find("\"base_radius\": 0.3"), 18, "\"base_radius\": -0.3");
        text.replace(text.find("\"mass\": 5.0"), 11, "\"mass\": \"heavy\"");
        text.replace(text.find("\"bandwidth\": 500.0"), 18, "\"bandwidth\": 0");
        const auto r = runCli({"analyze", writeFile("many.stewart.json", text)});
        QCOMPARE(r.exit_code, 3);
        QCOMPARE(r.err.count('\n'), 3);
        QVERIFY(r.err.contains("geometry.base_radius"));
        QVERIFY(r.err.contains("payload.mass"));
        QVERIFY(r.err.contains("requirements.bandwidth"));
    }

    // An unknown key is kept, and every command warns on stderr naming it and the
    // nearest known key; stdout (JSON, SI) and the exit status are unchanged.
    void unknownKeyIsWarnedAbout() {
        std::string text = shippedText();
        text.replace(text.find("\"mass\": 5.0"), 11, "\"mass\": 5.0, \"mas\": 6.0, \"x_note\": 1");
        const QString path = writeFile("typo.stewart.json", text);
        const auto r = runCli({"analyze", path, "--json"});
        QCOMPARE(r.exit_code, 0);
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY2(r.err.startsWith(QStringLiteral("warning: ") + path), qPrintable(r.err));
        QVERIFY2(r.err.contains("payload.mas: unknown key"), qPrintable(r.err));
        QVERIFY2(r.err.contains("did you mean \"payload.mass\""), qPrintable(r.err));
        QVERIFY(!r.err.contains("x_note")); // x_ keys are extensions
        QCOMPARE(r.out, runCli({"analyze", shippedDesign(), "--json"}).out);
        QVERIFY(runCli({"analyze", shippedDesign()}).err.isEmpty());
    }

    // One unit choice for every readable figure (--units, engineering by default, on
    // every command), problems included; --json stays SI.
    void unitsOption() {
        const auto engineering = runCli({"analyze", shippedDesign(), "--pose", "0.01,0,0.26,0.02,0,0"});
        QCOMPARE(engineering.exit_code, 0);
        QVERIFY2(engineering.out.contains("rx 1.14592 deg"), qPrintable(engineering.out)); // 0.02 rad
        QVERIFY(!engineering.out.contains("mrad"));
        QVERIFY(engineering.out.contains("x 10 mm"));
        const auto si =
            runCli({"analyze", shippedDesign(), "--units", "si", "--pose", "0.01,0,0.26,0.02,0,0"});
        QCOMPARE(si.exit_code, 0);
        QVERIFY2(si.out.contains("x 0.01 m,") && si.out.contains("rx 0.02 rad"), qPrintable(si.out));
        QVERIFY(!si.out.contains(" mm") && !si.out.contains(" deg"));
        QCOMPARE(runCli({"analyze", shippedDesign(), "--units=si", "--json"}).out,
                 runCli({"analyze", shippedDesign(), "--json"}).out);
        // The size table: leg stroke 824.357 µm = 0.000824357 m.
        QVERIFY(runCli({"size", shippedDesign()}).out.contains("824.357 µm"));
        QVERIFY(runCli({"size", shippedDesign(), "--units", "si"}).out.contains("0.000824357 m"));
        // Problems too: an unreachable pose names the leg length in the chosen unit.
        const auto far = runCli({"analyze", shippedDesign(), "--pose", "0,0,0.5,0,0,0"});
        QCOMPARE(far.exit_code, 3);
        QVERIFY2(far.err.contains(" mm beyond the bound 400 mm"), qPrintable(far.err));
        const auto farSi = runCli({"analyze", shippedDesign(), "--units", "si", "--pose", "0,0,0.5,0,0,0"});
        QVERIFY2(farSi.err.contains(" m beyond the bound 0.4 m"), qPrintable(farSi.err));
        // A bad choice is bad usage, naming the choices; the help lists the option.
        const auto bad = runCli({"analyze", shippedDesign(), "--units", "imperial"});
        QCOMPARE(bad.exit_code, 2);
        QVERIFY2(bad.err.contains("--units: expected engineering or si, got 'imperial'"),
                 qPrintable(bad.err));
        QCOMPARE(runCli({"analyze", shippedDesign(), "--units"}).exit_code, 2);
        QVERIFY(runCli({"size", "--help"}).out.contains("--units si|engineering"));
        // The map summary's axis ranges follow the choice (they were bare metres).
        const auto map = runCli({"map", shippedDesign(), "--x", "x:-0.01:0.01:3", "--y", "y:-0.01:0.01:3",
                                 "--metric", "inverse_condition_number_2"});
        QVERIFY2(map.out.contains("x axis: x from -10 mm to 10 mm"), qPrintable(map.out));
    }

    void missingFile() {
        const auto r = runCli({"analyze", dir_.filePath("nope.stewart.json")});
        QCOMPARE(r.exit_code, 3);
        QVERIFY(r.err.contains("cannot open"));
    }

    void unreachablePose() {
        const auto r = runCli({"analyze", shippedDesign(), "--pose", "0,0,0.5,0,0,0", "--json"});
        QCOMPARE(r.exit_code, 3);
        const auto j = r.json(); // the analysis is still printed
        QCOMPARE(j["reachable"].get<bool>(), false);
        QCOMPARE(j["violations"].size(), size_t(6));
        for (int i = 0; i < 6; ++i) {
            QCOMPARE(j["violations"][i]["leg"].get<int>(), i + 1);
            QCOMPARE(j["violations"][i]["limit"].get<std::string>(), std::string("leg_length_max"));
            QCOMPARE(j["violations"][i]["bound"].get<double>(), 0.40);
        }
        QVERIFY(r.err.contains("leg 1 leg_length_max"));
        QCOMPARE(r.err.count('\n'), 6);
    }

    void interferingLegs() {
        // A 10.5 mm leg diameter on the shipped design: its legs come 10 mm close at their joints, six pairs.
        std::string text = shippedText();
        const auto at = text.find("\"joint_angle_max\": 0.9");
        QVERIFY(at != std::string::npos);
        text.insert(at, "\"leg_diameter\": 0.0105, ");
        const QString path = writeFile("interfering.stewart.json", text);
        const auto r = runCli({"analyze", path, "--json"});
        QCOMPARE(r.exit_code, 3);
        const auto j = r.json();
        QCOMPARE(j["reachable"].get<bool>(), false);
        QCOMPARE(j["violations"].size(), size_t(6));
        for (const auto& v : j["violations"]) {
            QCOMPARE(v["limit"].get<std::string>(), std::string("leg_diameter"));
            QVERIFY(v["other_leg"].get<int>() > v["leg"].get<int>());
            QVERIFY(std::abs(v["value"].get<double>() - 0.010) < 1e-9);
            QCOMPARE(v["bound"].get<double>(), 0.0105);
        }
        // Problems in the run's units: engineering by default, SI on request.
        QCOMPARE(r.err.count(QStringLiteral("closer than limits.leg_diameter 10.5 mm")), 6);
        const auto si = runCli({"analyze", path, "--json", "--units", "si"});
        QCOMPARE(si.err.count(QStringLiteral("closer than limits.leg_diameter 0.0105 m")), 6);
        QCOMPARE(si.out, r.out);
        const auto t = runCli({"analyze", path});
        QVERIFY2(t.out.contains(QStringLiteral("apart, closer than leg_diameter 10.5")), qPrintable(t.out));
    }

    void singularPose() {
        // Rotating the symmetric platform by 90° about z is a singularity of J (det J' = 0).
        const Design d = shipped();
        const QString pose =
            QString("0,0,%1,0,0,%2").arg(d.home_height, 0, 'g', 17).arg(std::numbers::pi / 2, 0, 'g', 17);
        const auto r = runCli({"analyze", shippedDesign(), "--pose", pose, "--json"});
        QCOMPARE(r.exit_code, 3);
        const auto j = r.json();
        QCOMPARE(j["singular"].get<bool>(), true);
        QVERIFY(j["condition_number_2"].is_null());
        QVERIFY(j["condition_number_frobenius"].is_null());
        QVERIFY(r.err.contains("singular pose"));
        expectNoNonFinite(r.out);
        const auto t = runCli({"analyze", shippedDesign(), "--pose", pose});
        QVERIFY(t.out.contains("none (singular pose)"));
        expectNoNonFinite(t.out);
        const auto s = runCli({"size", shippedDesign(), "--pose", pose, "--json"});
        QCOMPARE(s.exit_code, 3);
        QVERIFY(s.json()["actuator_force_peak"].is_null());
    }

    void usageErrors_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("status");
        QTest::addColumn<QString>("expected");
        QTest::newRow("no command") << QStringList{} << 2 << "usage";
        QTest::newRow("unknown command") << QStringList{"frobnicate"} << 2 << "unknown command";
        QTest::newRow("unknown option")
            << QStringList{"analyze", shippedDesign(), "--colour"} << 2 << "unknown option '--colour'";
        QTest::newRow("missing value")
            << QStringList{"analyze", shippedDesign(), "--pose"} << 2 << "needs a value";
        QTest::newRow("no design") << QStringList{"analyze"} << 3 << "missing DESIGN";
        QTest::newRow("five numbers") << QStringList{"analyze", shippedDesign(), "--pose", "0,0,0.25,0,0"}
                                      << 3 << "expected six numbers";
        QTest::newRow("not a number") << QStringList{"analyze", shippedDesign(), "--pose", "0,0,x,0,0,0"} << 3
                                      << "'x' is not a finite number";
        QTest::newRow("nan pose") << QStringList{"analyze", shippedDesign(), "--pose=nan,0,0.25,0,0,0"} << 3
                                  << "not a finite number";
    }

    void usageErrors() {
        QFETCH(QStringList, args);
        QFETCH(int, status);
        QFETCH(QString, expected);
        const auto r = runCli(args);
        QCOMPARE(r.exit_code, status);
        QVERIFY2(r.err.contains(expected), qPrintable(r.err));
    }

    void helpDocumentsUnits() {
        for (const char* command : {"analyze", "size"}) {
            const auto r = runCli({command, "--help"});
            QCOMPARE(r.exit_code, 0);
            QVERIFY(r.out.contains("--pose x,y,z,rx,ry,rz"));
            QVERIFY(r.out.contains("[m, m, m, rad, rad, rad]"));
            QVERIFY(r.out.contains("--json"));
            QVERIFY(r.out.contains("exit status"));
        }
        const auto top = runCli({"--help"});
        QCOMPARE(top.exit_code, 0);
        QVERIFY(top.out.contains("analyze") && top.out.contains("size"));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
