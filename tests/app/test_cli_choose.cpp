//! stewart-cli choose (cmd_choose.cpp): the JSON lists every shipped entry with its verdict and reasons,
//! --kind filters, --choose writes the entry into the design (and --write a file that reads back with the
//! choice recorded), bad options and a bad user catalogue are reported without stopping the rest; the ranking
//! (summary, advice, entries best first) is the core's, in the readable output and the JSON.

#include "cli_runner.h"

#include "stewart/catalogue/catalogue.h"
#include "stewart/io/design_file.h"

#include <QTemporaryDir>
#include <QtTest/QtTest>

#include <fstream>

using namespace stewart;
using namespace stewart::testing;

class TestCliChoose : public QObject {
    Q_OBJECT

private slots:
    void everyEntryWithReasons() {
        const CliRun r = runCli({"choose", shippedDesign(), "--json"});
        QCOMPARE(r.exit_code, 0);
        const auto j = r.json();
        catalogue::Catalogue shipped;
        catalogue::addCatalogueFolder(shipped, STEWART_SOURCE_DIR "/resources/catalogue", "shipped", true);
        QCOMPARE(j["entries"].size(), shipped.entries.size());
        for (const auto& e : j["entries"]) {
            QVERIFY(!e["reasons"].empty());
            const std::string verdict = e["verdict"];
            QVERIFY(verdict == "pass" || verdict == "possible" || verdict == "unknown" || verdict == "fail" ||
                    verdict == "not_applicable");
            for (const auto& reason : e["reasons"])
                QVERIFY(reason["text"].is_string() && !reason["unit"].is_null());
        }
        // The study's F_box (0.88 kN, Table 1) is the requirement of every force line.
        QVERIFY(std::abs(j["figures"]["force_box"].get<double>() - 880) < 10);
        QVERIFY(j["catalogue_errors"].empty());
    }

    void rankingAndSummary() {
        const CliRun r = runCli({"choose", shippedDesign(), "--kind", "actuators", "--json"});
        QCOMPARE(r.exit_code, 0);
        const auto j = r.json();
        QCOMPARE(j["rankings"].size(), size_t{1});
        const auto& k = j["rankings"][0];
        QCOMPARE(k["kind"].get<std::string>(), std::string("actuators"));
        QCOMPARE(k["passing"].get<int>(), 0);
        const std::string summary = k["summary"];
        QVERIFY2(summary.rfind("No actuator in the catalogue meets every requirement; closest: ", 0) == 0,
                 summary.c_str());
        QCOMPARE(k["candidates"].size(), j["entries"].size());
        // Failing candidates by growing shortfall; the stacks' binding check is the stroke.
        double last = 0;
        for (const auto& c : k["candidates"]) {
            if (c["verdict"] != "fail" || c["shortfall"].is_null())
                continue;
            QVERIFY(c["shortfall"].get<double>() >= last);
            last = c["shortfall"].get<double>();
            if (c["id"] == "piezodrive-sa070742")
                QCOMPARE(c["binding"].get<std::string>(), std::string("stroke"));
        }
        QVERIFY(!k["advice"].empty());
        QVERIFY2(k["advice"][0].get<std::string>().find("relax stroke") != std::string::npos,
                 k["advice"][0].get<std::string>().c_str());
        // The readable output: the summary line, the advice, then the entries in the ranked order.
        const CliRun text = runCli({"choose", shippedDesign(), "--kind", "actuators"});
        QCOMPARE(text.exit_code, 0);
        QVERIFY2(text.out.contains(QString::fromStdString("  summary: " + summary)), qPrintable(text.out));
        QVERIFY(text.out.contains("  advice: "));
        qsizetype at = 0;
        for (const auto& c : k["candidates"]) {
            const qsizetype next =
                text.out.indexOf(QString::fromStdString(" " + c["id"].get<std::string>() + " — "), at);
            QVERIFY2(next > at, c["id"].get<std::string>().c_str());
            at = next;
        }
    }

    void kindFilters() {
        const CliRun r = runCli({"choose", shippedDesign(), "--kind", "joints", "--json"});
        QCOMPARE(r.exit_code, 0);
        const auto j = r.json(); // kept: a loop over r.json()["entries"] would read a destroyed temporary
        for (const auto& e : j["entries"])
            QCOMPARE(e["kind"].get<std::string>(), std::string("joints"));
        const CliRun bad = runCli({"choose", shippedDesign(), "--kind", "wheels"});
        QCOMPARE(bad.exit_code, 3);
        QVERIFY2(bad.err.contains("actuators"), qPrintable(bad.err));
    }

    void jointAngleOverTheWorkspace() {
        const CliRun corners = runCli({"choose", shippedDesign(), "--kind", "joints", "--json"});
        const CliRun r = runCli(
            {"choose", shippedDesign(), "--kind", "joints", "--joint-angle-workspace", "position", "--json"});
        QCOMPARE(r.exit_code, 0);
        const auto a = corners.json();
        const auto b = r.json();
        QCOMPARE(a["figures"]["joint_angle_set"].get<std::string>(), std::string("travel_box"));
        QCOMPARE(b["figures"]["joint_angle_set"].get<std::string>(), std::string("position"));
        QVERIFY(b["figures"]["joint_angle"].get<double>() > a["figures"]["joint_angle"].get<double>());
        QVERIFY(b["figures"]["joint_angle_converged"].get<bool>());
        const std::string text = b["entries"][0]["reasons"][0]["text"].get<std::string>();
        QVERIFY2(text.find("over the reachable position workspace") != std::string::npos, text.c_str());
        const CliRun shown =
            runCli({"choose", shippedDesign(), "--kind", "joints", "--joint-angle-workspace", "full"});
        QCOMPARE(shown.exit_code, 0);
        QVERIFY2(shown.out.contains("θ_req over the reachable full workspace"), qPrintable(shown.out));
        const CliRun bad = runCli({"choose", shippedDesign(), "--joint-angle-workspace", "everywhere"});
        QCOMPARE(bad.exit_code, 3);
        QVERIFY2(bad.err.contains("--joint-angle-workspace") && bad.err.contains("orientation"),
                 qPrintable(bad.err));
    }

    void chooseWritesTheDesign() {
        QTemporaryDir dir;
        const QString out = dir.filePath("new.stewart.json");
        const CliRun r = runCli({"choose", shippedDesign(), "--choose", "piezodrive-sa050510", "--write", out,
                                 "--kind", "actuators", "--json"});
        QCOMPARE(r.exit_code, 0);
        QVERIFY(r.json()["changes"].size() >= 3);
        const auto read = readDesignFile(out.toStdString());
        QVERIFY(read.ok());
        QCOMPARE(read.value->design.struts.stiffness, 108e6);
        QCOMPARE(read.value->design.struts.force_max, 900.0);
        QCOMPARE(read.value->design.components.at("actuators").id, std::string("piezodrive-sa050510"));
        // Unknown id; --write without --choose.
        QCOMPARE(runCli({"choose", shippedDesign(), "--choose", "no-such"}).exit_code, 3);
        QCOMPARE(runCli({"choose", shippedDesign(), "--write", out}).exit_code, 2);
    }

    void badUserCatalogueIsReported() {
        QTemporaryDir dir;
        std::ofstream(dir.filePath("mine.json").toStdString())
            << R"({"format": "stewart-designer/catalogue", "version": 1, "kind": "joints",
                   "sources": {"s": {"document": "d", "publisher": "p", "url": "u"}},
                   "entries": [{"id": "mine", "name": "n", "technology": "flexure", "level": "example",
                                "source": {"ref": "s"}, "angle_max": {"value": 5}},
                               {"id": "ok", "name": "n", "technology": "flexure", "level": "example",
                                "source": {"ref": "s"}, "angle_max": {"value": 5, "unit": "deg"}}]})";
        const CliRun r =
            runCli({"choose", shippedDesign(), "--kind", "joints", "--catalogue", dir.path(), "--json"});
        QCOMPARE(r.exit_code, 0);
        QVERIFY2(r.err.contains("entry \"mine\": angle_max: unit: required"), qPrintable(r.err));
        bool found = false;
        const auto j = r.json();
        for (const auto& e : j["entries"])
            found = found || e["id"] == "ok";
        QVERIFY(found);
    }
};

QTEST_APPLESS_MAIN(TestCliChoose)
#include "test_cli_choose.moc"
