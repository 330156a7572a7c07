// stewart-cli simulate, modes, response and tune, in process: the keys of their JSON output, agreement with
// the core, readable tables with units, and bad input (exit status 3, a message naming the field or line,
// never NaN).
#include "cli_runner.h"

#include "stewart/control/response.h"
#include "stewart/io/design_file.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <fstream>

using namespace stewart;
using stewart::testing::runCli;
using stewart::testing::shippedDesign;

namespace {

Design shipped() {
    return readDesignFile(shippedDesign().toStdString()).value->design;
}

//! A copy of the shipped design with `edit` applied to its JSON, in `dir`.
QString editedDesign(const QTemporaryDir& dir, const std::function<void(nlohmann::ordered_json&)>& edit) {
    std::ifstream in(shippedDesign().toStdString());
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(in);
    edit(j);
    const QString path = dir.filePath("edited.stewart.json");
    std::ofstream(path.toStdString()) << j.dump(2);
    return path;
}

} // namespace

class TestCliDynamics : public QObject {
    Q_OBJECT

private slots:
    void simulateJsonHasTheIssuesKeys() {
        const auto r = runCli({"simulate", shippedDesign(), "--reference", "step:z:2e-6:0.001", "--duration",
                               "0.02", "--output-rate", "1000", "--json"});
        QCOMPARE(r.exit_code, 0);
        const auto j = r.json();
        for (const char* key : {"time", "pose", "pose_reference", "leg_lengths", "leg_length_errors",
                                "actuator_forces", "saturated", "summary", "status"})
            QVERIFY2(j.contains(key), key);
        QCOMPARE(j["time"].size(), size_t(21));
        QCOMPARE(j["pose"][0].size(), size_t(6));
        QCOMPARE(j["status"].get<std::string>(), std::string("completed"));
        for (const char* key : {"rise_time", "settling_time", "overshoot", "steady_state_error",
                                "rms_tracking_error", "peak_actuator_force", "force_max", "peak_stroke"})
            QVERIFY2(j["summary"].contains(key), key);
        // The reference steps at 1 ms: 2 µm on z from home.
        QCOMPARE(j["pose_reference"][0][2].get<double>(), shipped().home_height);
        QVERIFY(std::abs(j["pose_reference"][5][2].get<double>() - shipped().home_height - 2e-6) < 1e-15);
        QVERIFY(!r.out.contains("nan") && !r.out.contains("inf"));
    }

    void simulateWritesCsvAndRefusesToOverwrite() {
        QTemporaryDir dir;
        const QString csv = dir.filePath("run.csv");
        auto r = runCli({"simulate", shippedDesign(), "--reference", "sine:rx:1e-5:200", "--duration", "0.01",
                         "--csv", csv});
        QCOMPARE(r.exit_code, 0);
        QVERIFY(r.out.contains("µm") && r.out.contains("ms") && r.out.contains("N"));
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY(f.readLine().startsWith("time,x,y,z,rx,ry,rz,ref_x"));
        r = runCli({"simulate", shippedDesign(), "--reference", "sine:rx:1e-5:200", "--duration", "0.01",
                    "--csv", csv});
        QCOMPARE(r.exit_code, 3);
        QVERIFY(r.err.contains("not overwritten"));
    }

    void modesJsonMatchesTheCore() {
        const auto r = runCli({"modes", shippedDesign(), "--json"});
        QCOMPARE(r.exit_code, 0);
        const auto j = r.json();
        for (const char* key : {"frequencies", "damping_ratios", "mode_shapes", "mass_matrix",
                                "stiffness_matrix", "closed_loop_poles"})
            QVERIFY2(j.contains(key), key);
        const Design d = shipped();
        const auto modes = dynamics::naturalModes(dynamics::linearise(d, d.homePose()));
        for (int k = 0; k < 6; ++k)
            QCOMPARE(j["frequencies"][k].get<double>(), modes.frequencies[k]);
        for (int k = 1; k < 6; ++k)
            QVERIFY(j["frequencies"][k].get<double>() >= j["frequencies"][k - 1].get<double>());
        QVERIFY(j["closed_loop_poles"][0].contains("frequency") &&
                j["closed_loop_poles"][0].contains("damping_ratio"));
        const auto table = runCli({"modes", shippedDesign()});
        QVERIFY(table.out.contains("Hz"));
    }

    void responseReportsBandwidthAndRequirement() {
        const auto r =
            runCli({"response", shippedDesign(), "--from", "1", "--to", "2000", "--points", "300", "--json"});
        QCOMPARE(r.exit_code, 0);
        const auto j = r.json();
        QCOMPARE(j["frequency"].size(), size_t(300));
        QCOMPARE(j["magnitude"][0].size(), size_t(6));
        QCOMPARE(j["phase"].size(), size_t(300));
        QCOMPARE(j["bandwidth"].size(), size_t(6));
        // The shipped design's tuned loop reaches ~11 Hz, not the required 500 Hz: the report says so.
        QCOMPARE(j["meets_bandwidth_requirement"].get<bool>(), false);
        for (const auto& b : j["bandwidth"])
            QVERIFY(b.get<double>() > 5 && b.get<double>() < 50);
        for (const char* kind : {"transmissibility", "compliance"}) {
            const auto k = runCli({"response", shippedDesign(), "--kind", kind, "--points", "20", "--json"});
            QCOMPARE(k.exit_code, 0);
            QCOMPARE(k.json()["kind"].get<std::string>(), std::string(kind));
        }
        const auto bad = runCli({"response", shippedDesign(), "--kind", "bode"});
        QCOMPARE(bad.exit_code, 3);
        QVERIFY(bad.err.contains("--kind"));
    }

    void tuneWritesANewDesign() {
        QTemporaryDir dir;
        const QString out = dir.filePath("tuned.stewart.json");
        const auto r = runCli({"tune", shippedDesign(), "--bandwidth", "10", "--json", "--write", out});
        QCOMPARE(r.exit_code, 0);
        const auto j = r.json();
        QVERIFY(j["simulation_meets_target"].get<bool>());
        const auto back = readDesignFile(out.toStdString());
        QVERIFY(back.ok());
        QCOMPARE(back.value->design.control.ki, j["ki"].get<double>());
    }

    void badInputIsExitStatusThreeNamingTheField() {
        QTemporaryDir dir;
        // Negative stiffness, zero mass: the design file's problems name the keys.
        auto r = runCli({"modes", editedDesign(dir, [](auto& j) { j["struts"]["stiffness"] = -1.0; })});
        QCOMPARE(r.exit_code, 3);
        QVERIFY2(r.err.contains("struts.stiffness: must be > 0"), qPrintable(r.err));
        r = runCli({"modes", editedDesign(dir, [](auto& j) { j["payload"]["mass"] = 0.0; })});
        QCOMPARE(r.exit_code, 3);
        QVERIFY(r.err.contains("payload.mass"));
        // Unstable gains.
        r = runCli({"simulate", editedDesign(dir, [](auto& j) { j["control"]["ki"] = 1e12; }), "--reference",
                    "step:z:1e-6"});
        QCOMPARE(r.exit_code, 3);
        QVERIFY2(r.err.contains("unstable") && r.err.contains("control.ki"), qPrintable(r.err));
        // A reference outside the workspace, with its time and limit.
        r = runCli({"simulate", shippedDesign(), "--reference", "step:z:0.1:0.002", "--duration", "0.01"});
        QCOMPARE(r.exit_code, 3);
        QVERIFY2(r.err.contains("t = 0.002") && r.err.contains("leg_length_max"), qPrintable(r.err));
        // A malformed CSV reference names its line.
        const QString csv = dir.filePath("ref.csv");
        std::ofstream(csv.toStdString()) << "0,0,0,0.26,0,0,0\n0.01,0,0,0.26,0,0\n";
        r = runCli({"simulate", shippedDesign(), "--reference", "file:" + csv});
        QCOMPARE(r.exit_code, 3);
        QVERIFY2(r.err.contains("ref.csv:line 2") && r.err.contains("7 comma-separated"), qPrintable(r.err));
        // A malformed SPEC.
        r = runCli({"simulate", shippedDesign(), "--reference", "sine:q:1e-6:100"});
        QCOMPARE(r.exit_code, 3);
        QVERIFY(r.err.contains("axis 'q'"));
        for (const QString& e : {r.err})
            QVERIFY(!e.contains("nan"));
    }

    void requestsBeyondTheLimitsAreRefused() {
        // docs/dynamics.md "Limits": refused up front (exit status 3), the message naming the limit.
        struct Case {
            QStringList args;
            const char* option;
            const char* limit;
        };
        const QString d = shippedDesign();
        for (const Case& c : {
                 Case{{"simulate", d, "--reference", "step:z:1e-6", "--duration", "1000"},
                      "--duration",
                      "100 s"},
                 Case{{"simulate", d, "--reference", "step:z:1e-6", "--output-rate", "2e6"},
                      "--output-rate",
                      "1000000 Hz"},
                 Case{{"simulate", d, "--reference", "step:z:1e-6", "--duration", "50"},
                      "--output-rate",
                      "limit of 200000"},
                 Case{{"response", d, "--to", "1e8"}, "--to", "10000000 Hz"},
                 Case{{"response", d, "--points", "100001"}, "--points", "100000"},
                 Case{{"tune", d, "--bandwidth", "0.01"}, "--bandwidth", "0.2 to 100000 Hz"},
                 Case{{"tune", d, "--bandwidth", "1e6"}, "--bandwidth", "0.2 to 100000 Hz"},
             }) {
            const auto r = runCli(c.args);
            QCOMPARE(r.exit_code, 3);
            QVERIFY2(r.err.contains(c.option) && r.err.contains(c.limit),
                     qPrintable(c.args.join(' ') + ": " + r.err));
            QVERIFY(r.out.isEmpty() || !r.out.contains("nan"));
        }
        // A reference CSV beyond its size limit is refused unread (a sparse file: nothing is written).
        QTemporaryDir dir;
        const QString big = dir.filePath("big.csv");
        {
            QFile f(big);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QVERIFY(f.resize(static_cast<qint64>(64) * 1024 * 1024 + 1));
        }
        const auto r = runCli({"simulate", d, "--reference", "file:" + big});
        QCOMPARE(r.exit_code, 3);
        QVERIFY2(r.err.contains("big.csv") && r.err.contains("limit of 67108864 bytes"), qPrintable(r.err));
    }
};

QTEST_APPLESS_MAIN(TestCliDynamics)
#include "test_cli_dynamics.moc"
