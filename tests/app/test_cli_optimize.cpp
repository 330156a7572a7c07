// stewart-cli optimize, in process: the study's optimum from the command line, the realistic problem's result
// written and read back meeting its constraints, the JSON keys, bad --vary names and bounds refused naming
// the value, an infeasible problem naming its constraint, and the overwrite refusal of --write.
#include "cli_runner.h"

#include "stewart/io/design_file.h"
#include "stewart/optimisation/criteria.h"
#include "stewart/study/closed_forms.h"

#include <QTemporaryDir>
#include <QTest>

#include <fstream>
#include <functional>

using namespace stewart;
using stewart::testing::runCli;
using stewart::testing::shippedDesign;

namespace {

QString editedDesign(const QTemporaryDir& dir, const std::function<void(nlohmann::ordered_json&)>& edit) {
    std::ifstream in(shippedDesign().toStdString());
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(in);
    edit(j);
    const QString path = dir.filePath("edited.stewart.json");
    std::ofstream(path.toStdString()) << j.dump(2);
    return path;
}

const QString kRealisticVary = "base_radius:0.15:0.45,platform_radius:0.08:0.25,base_half_angle:0.0087:0.52,"
                               "platform_half_angle:0.0087:0.52,home_height:0.15:0.4";
const QString kRealisticConstraints = "travel:0.05,actuator_force,lowest_mode:0.8,joint_spacing:0.01";

} // namespace

class TestCliOptimize : public QObject {
    Q_OBJECT

private slots:
    void studyOptimumFromTheCommandLine() {
        // h = r_a = 0.15 m: r_b = √2 r_a, α_a + α_b = π/3 − π/4 (study/closed_forms.h).
        QTemporaryDir dir;
        const QString design = editedDesign(dir, [](auto& j) { j["geometry"]["home_height"] = 0.15; });
        const auto r = runCli({"optimize", design, "--vary", "base_radius:0.02:2,base_half_angle:-0.9:0.9",
                               "--objective", "det_weighted_jacobian", "--budget", "0", "--json"});
        QCOMPARE(r.exit_code, 0);
        const auto j = r.json();
        const study::Optimum o = study::optimum(1.0);
        QCOMPARE(j["variables"][0]["name"].get<std::string>(), std::string("base_radius"));
        QVERIFY(std::abs(j["variables"][0]["final"].get<double>() / 0.15 - o.base_radius) < 1e-6);
        const double sum = j["variables"][1]["final"].get<double>() + std::asin(1.0 / 30.0);
        QVERIFY(std::abs(sum - o.half_angle_sum) < 1e-6);
        QVERIFY(j["feasible"].get<bool>());
        QCOMPARE(j["local_algorithm"].get<std::string>(), std::string("LN_BOBYQA"));
        for (const char* key : {"variables", "objectives", "initial_score", "score", "constraints",
                                "feasible", "global_algorithm", "seed", "evaluations", "global_evaluations",
                                "refused_evaluations", "written"})
            QVERIFY2(j.contains(key), key);
    }

    void realisticProblemWritesAFeasibleDesign() {
        QTemporaryDir dir;
        const QString design = editedDesign(dir, [](auto& j) { j["struts"]["force_max"] = 2000.0; });
        const QString out = dir.filePath("optimised.stewart.json");
        const auto r =
            runCli({"optimize", design, "--vary", kRealisticVary, "--objective",
                    "lowest_natural_frequency,global_conditioning_index", "--constraint",
                    kRealisticConstraints, "--budget", "0", "--evaluations", "3000", "--write", out});
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("feasible"));
        QVERIFY(r.out.contains("travel.joint_angle"));
        QVERIFY(r.out.contains("wrote " + out));
        const auto back = readDesignFile(out.toStdString());
        QVERIFY(back.ok());
        // The design read back meets the constraints by the core's own evaluation.
        const auto e = optimisation::evaluateCandidate(
            back.value->design, {{optimisation::ObjectiveKind::LowestNaturalFrequency, 1.0}},
            {{optimisation::ConstraintKind::Travel, 0.05},
             {optimisation::ConstraintKind::ActuatorForce, 0.0},
             {optimisation::ConstraintKind::LowestMode, 0.8}});
        QVERIFY(e.valid);
        for (const auto& row : e.rows)
            QVERIFY2(row.margin >= -1e-5, row.name.c_str());
        const auto shipped = readDesignFile(design.toStdString());
        QVERIFY(shipped.ok());
        const auto start = optimisation::evaluateCandidate(
            shipped.value->design, {{optimisation::ObjectiveKind::LowestNaturalFrequency, 1.0}}, {});
        QVERIFY(start.valid);
        QVERIFY(e.objectives[0] > start.objectives[0]); // above the shipped design's lowest mode
        // Never over an existing file.
        const auto again = runCli({"optimize", design, "--vary", "base_radius", "--objective",
                                   "det_weighted_jacobian", "--write", out});
        QCOMPARE(again.exit_code, 3);
        QVERIFY(again.err.contains("exists already"));
    }

    void badVaryIsRefusedNamingTheValue() {
        auto r = runCli({"optimize", shippedDesign(), "--vary", "base_radus", "--objective", "leg_stroke"});
        QCOMPARE(r.exit_code, 3);
        QVERIFY2(r.err.contains("base_radus") && r.err.contains("base_radus is not a real design parameter"),
                 qPrintable(r.err));
        r = runCli({"optimize", shippedDesign(), "--vary", "base_radius:-1:1", "--objective", "leg_stroke"});
        QCOMPARE(r.exit_code, 3);
        QVERIFY2(r.err.contains("minimum -1 m is outside the valid range"), qPrintable(r.err));
        r = runCli(
            {"optimize", shippedDesign(), "--vary", "base_radius:0.5:0.2", "--objective", "leg_stroke"});
        QCOMPARE(r.exit_code, 3);
        QVERIFY2(r.err.contains("minimum 0.5 must be < maximum 0.2"), qPrintable(r.err));
        r = runCli({"optimize", shippedDesign(), "--vary", "base_radius:0.1:x", "--objective", "leg_stroke"});
        QCOMPARE(r.exit_code, 3);
        QVERIFY2(r.err.contains("'x' is not a finite number"), qPrintable(r.err));
        r = runCli({"optimize", shippedDesign(), "--vary", "base_radius", "--objective", "speed"});
        QCOMPARE(r.exit_code, 3);
        QVERIFY2(r.err.contains("--objective") && r.err.contains("det_weighted_jacobian"), qPrintable(r.err));
        r = runCli({"optimize", shippedDesign(), "--vary", "base_radius", "--objective", "leg_stroke",
                    "--constraint", "lowest_mode:-2"});
        QCOMPARE(r.exit_code, 3);
        QVERIFY2(r.err.contains("--constraint: lowest_mode: ") && r.err.contains("-2"), qPrintable(r.err));
        r = runCli({"optimize", shippedDesign(), "--objective", "leg_stroke"});
        QCOMPARE(r.exit_code, 2); // --vary is required
    }

    void infeasibleProblemNamesItsConstraint() {
        // The shipped 1 kN rating is below what any geometry in these bounds needs (1.39 kN at best).
        const auto r = runCli({"optimize", shippedDesign(), "--vary", kRealisticVary, "--objective",
                               "lowest_natural_frequency", "--constraint", "actuator_force", "--budget", "0",
                               "--evaluations", "1500", "--json"});
        QCOMPARE(r.exit_code, 3);
        const auto j = r.json();
        QVERIFY(!j["feasible"].get<bool>());
        QCOMPARE(j["infeasible_constraint"].get<std::string>(), std::string("actuator_force"));
        QVERIFY2(r.err.contains("actuator_force cannot be met"), qPrintable(r.err));
        QVERIFY(j["written"].is_null());
    }
};

QTEST_GUILESS_MAIN(TestCliOptimize)
#include "test_cli_optimize.moc"
