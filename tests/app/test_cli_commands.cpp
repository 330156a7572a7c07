// stewart-cli as a whole, in process: the command table, every command's --help, --version, and the exact
// texts of the shared option handling (enum, integer and number options, required options, usage errors),
// which come from app/cli/options.cpp and command.cpp and the core's name tables.
#include "cli_runner.h"

#include "stewart/support/version.h"

#include <QDir>
#include <QRegularExpression>
#include <QTest>

using namespace stewart;
using stewart::testing::CliRun;
using stewart::testing::runCli;
using stewart::testing::shippedDesign;

class TestCliCommands : public QObject {
    Q_OBJECT

private slots:
    void everyCommandIsInTheTable() {
        QStringList names;
        for (const auto& c : cli::allCommands()) {
            names += QString::fromStdString(c.name);
            QVERIFY2(c.run, c.name.c_str());
            QVERIFY2(!c.synopsis.empty() && !c.summary.empty() && !c.details.empty(), c.name.c_str());
            QCOMPARE(cli::findCommand(c.name), &c);
        }
        QCOMPARE(names, (QStringList{"analyze", "size", "map", "workspace", "dexterity", "fk", "simulate",
                                     "modes", "response", "tune", "optimize", "report", "export", "choose"}));
        // (the --help order)
        QCOMPARE(cli::findCommand("frobnicate"), nullptr);
        // Each cmd_NAME.cpp of app/cli is the command NAME of the table: none is forgotten there.
        const QStringList files =
            QDir(STEWART_SOURCE_DIR "/app/cli").entryList({"cmd_*.cpp"}, QDir::Files, QDir::Name);
        QCOMPARE(files.size(), names.size());
        for (const QString& file : files) {
            const QString name = file.mid(4, file.size() - 8);
            QVERIFY2(names.contains(name), qPrintable(file + " is not in the table of app/cli/commands.cpp"));
        }
    }

    void everyCommandHasHelp() {
        const CliRun top = runCli({"--help"});
        QCOMPARE(top.exit_code, 0);
        QVERIFY(top.err.isEmpty());
        for (const auto& c : cli::allCommands()) {
            const QString name = QString::fromStdString(c.name);
            QVERIFY2(top.out.contains("\n  " + name + " "), qPrintable(name));
            for (const char* help : {"--help", "-h"}) {
                const CliRun r = runCli({name, help});
                QCOMPARE(r.exit_code, 0);
                QVERIFY(r.err.isEmpty());
                QCOMPARE(r.out, QString::fromStdString(cli::commandHelp(c)));
                QVERIFY(r.out.startsWith("usage: stewart-cli " + name + " DESIGN"));
                QVERIFY2(r.out.contains("exit status"), qPrintable(name));
                QVERIFY2(r.out.contains("  --json "), qPrintable(name));
                for (const auto& o : c.options)
                    QVERIFY2(r.out.contains(QString::fromStdString("  --" + o.name)), qPrintable(name));
            }
            // --help wins over everything else, wherever it is.
            QCOMPARE(runCli({name, "--bogus", "--help"}).out, QString::fromStdString(cli::commandHelp(c)));
        }
    }

    void version() {
        const CliRun r = runCli({"--version"});
        QCOMPARE(r.exit_code, 0);
        QCOMPARE(r.out, QString("stewart-cli %1\n").arg(kVersion));
        QVERIFY(r.err.isEmpty());
        QVERIFY(QRegularExpression("^\\d+\\.\\d+\\.\\d+$").match(kVersion).hasMatch());
    }

    // The exact stderr and exit status of bad input ("{design}" stands for the shipped design's path): the
    // texts of the shared option reader and runCli, byte for byte.
    void errorTexts_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("status");
        QTest::addColumn<QString>("err");
        QTest::newRow("unknown option")
            << QStringList{"analyze", "{design}", "--colour"} << 2
            << QString("stewart-cli analyze: unknown option '--colour'\n"
                       "usage: stewart-cli analyze DESIGN [--pose x,y,z,rx,ry,rz] [--json]\n");
        QTest::newRow("flag with a value")
            << QStringList{"analyze", "{design}", "--json=1"} << 2
            << QString("stewart-cli analyze: option '--json' takes no value\n"
                       "usage: stewart-cli analyze DESIGN [--pose x,y,z,rx,ry,rz] [--json]\n");
        QTest::newRow("option twice")
            << QStringList{"size", "{design}", "--pose", "0,0,0.25,0,0,0", "--pose=0,0,0.25,0,0,0"} << 2
            << QString("stewart-cli size: option '--pose' given twice\n"
                       "usage: stewart-cli size DESIGN [--pose x,y,z,rx,ry,rz] [--json]\n");
        QTest::newRow("two designs") << QStringList{"analyze", "{design}", "{design}"} << 2
                                     << QString(
                                            "stewart-cli analyze: one DESIGN expected, got 2 arguments\n");
        QTest::newRow("no design") << QStringList{"size"} << 3
                                   << QString("stewart-cli: missing DESIGN (a *.stewart.json file)\n");
        QTest::newRow("pose count")
            << QStringList{"size", "{design}", "--pose", "1,2"} << 3
            << QString("--pose: expected six numbers x,y,z,rx,ry,rz [m, m, m, rad, rad, rad], got 2\n");
        QTest::newRow("pose number") << QStringList{"analyze", "{design}", "--pose", "0,0,x,0,0,0"} << 3
                                     << QString("--pose: 'x' is not a finite number; expected six numbers "
                                                "x,y,z,rx,ry,rz [m, m, m, rad, rad, rad]\n");
        QTest::newRow("map required") << QStringList{"map", "{design}", "--y", "y:0:1:3"} << 2
                                      << QString("stewart-cli map: --x, --y and --metric are required\n");
        QTest::newRow("workspace required")
            << QStringList{"workspace", "{design}"} << 2
            << QString("stewart-cli workspace: --kind position|orientation is required\n");
        QTest::newRow("dexterity required")
            << QStringList{"dexterity", "{design}", "--kappa", "3"} << 2
            << QString("stewart-cli dexterity: --region dx,dy,dz,drx,dry,drz is required\n");
        QTest::newRow("kind") << QStringList{"workspace", "{design}", "--kind", "nope"} << 3
                              << QString("--kind: 'nope': expected position, orientation or full\n");
        QTest::newRow("kappa") << QStringList{"dexterity", "{design}",
                                              "--region",  "0.01,0.01,0.01,0.05,0.05,0.05",
                                              "--kappa",   "3"}
                               << 3 << QString("--kappa: '3': expected frobenius or 2\n");
        QTest::newRow("gci-over") << QStringList{"dexterity",  "{design}",
                                                 "--region",   "0.01,0.01,0.01,0.05,0.05,0.05",
                                                 "--gci-over", "nowhere"}
                                  << 3 << QString("--gci-over: 'nowhere': expected region or workspace\n");
        QTest::newRow("metric")
            << QStringList{"map", "{design}", "--x", "x:0:0.01:3", "--y", "y:0:0.01:3", "--metric", "nope"}
            << 3
            << QString("--metric: 'nope': unknown metric; expected one of inverse_condition_number_2 "
                       "inverse_condition_number_frobenius det_weighted_jacobian actuator_force_box "
                       "actuator_force_ball stroke_used leg_clearance\n");
        QTest::newRow("map threads zero")
            << QStringList{"map",        "{design}", "--x",         "x:0:0.01:3", "--y",
                           "y:0:0.01:3", "--metric", "stroke_used", "--threads",  "0"}
            << 3 << QString("--threads: '0': expected an integer 1 .. 256 (the documented limit)\n");
        QTest::newRow("map threads past int")
            << QStringList{"map",        "{design}", "--x",         "x:0:0.01:3", "--y",
                           "y:0:0.01:3", "--metric", "stroke_used", "--threads",  "3000000000"}
            << 3 << QString("--threads: '3000000000': expected an integer 1 .. 256 (the documented limit)\n");
        QTest::newRow("map bad pose first")
            << QStringList{"map",      "{design}", "--x",    "x:0:0.01:3", "--y",       "y:0:0.01:3",
                           "--metric", "nope",     "--pose", "1",          "--threads", "0"}
            << 3
            << QString("--metric: 'nope': unknown metric; expected one of inverse_condition_number_2 "
                       "inverse_condition_number_frobenius det_weighted_jacobian actuator_force_box "
                       "actuator_force_ball stroke_used leg_clearance\n"
                       "--pose: expected six numbers x,y,z,rx,ry,rz [m, m, m, rad, rad, rad], got 1\n");
        QTest::newRow("map all at once")
            << QStringList{"map",       "{design}", "--x",  "q:0:1:3",   "--y",
                           "y:0:one:3", "--metric", "nope", "--threads", "x"}
            << 3
            << QString("--x: 'q:0:1:3': q: unknown axis: expected a pose coordinate (x y z rx ry rz) or a "
                       "design parameter name\n"
                       "--y: 'y:0:one:3': MAX 'one' is not a finite number\n"
                       "--metric: 'nope': unknown metric; expected one of inverse_condition_number_2 "
                       "inverse_condition_number_frobenius det_weighted_jacobian actuator_force_box "
                       "actuator_force_ball stroke_used leg_clearance\n"
                       "--threads: 'x': expected an integer 1 .. 256 (the documented limit)\n");
        QTest::newRow("map empty axis name")
            << QStringList{"map", "{design}", "--x", ":0:1:3", "--y", "y:0:1:3", "--metric", "stroke_used"}
            << 3
            << QString("--x: ':0:1:3': : unknown axis: expected a pose coordinate (x y z rx ry rz) or a "
                       "design parameter name\n");
        QTest::newRow("map same axes")
            << QStringList{"map", "{design}", "--x", "x:0:1:3", "--y", "x:0:1:3", "--metric", "stroke_used"}
            << 3 << QString("--y: x: the two axes must differ, both are x\n");
        QTest::newRow("workspace threads")
            << QStringList{"workspace", "{design}", "--kind", "position", "--threads", "0"} << 3
            << QString("--threads: '0': expected an integer 1 .. 256 (the documented limit)\n");
        QTest::newRow("workspace sampling")
            << QStringList{"workspace", "{design}", "--kind",        "full", "--tolerance", "-1",
                           "--seed",    "-1",       "--max-samples", "100",  "--threads",   "two"}
            << 3
            << QString("--tolerance: '-1': expected one number >= 0\n"
                       "--seed: '-1': expected an integer >= 0\n"
                       "--max-samples: '100': expected an integer >= 16384\n"
                       "--threads: 'two': expected an integer 1 .. 256 (the documented limit)\n");
        QTest::newRow("workspace threads past the limit")
            << QStringList{"workspace", "{design}", "--kind", "position", "--threads", "257"} << 3
            << QString("--threads: '257': expected an integer 1 .. 256 (the documented limit)\n");
        QTest::newRow("workspace samples past the limit")
            << QStringList{"workspace", "{design}", "--kind", "position", "--max-samples", "268435457"} << 3
            << QString(
                   "{design}: --max-samples: must be 1 .. 268435456 (the documented limit), got 268435457\n");
        QTest::newRow("dexterity samples past the limit")
            << QStringList{"dexterity",     "{design}",     "--region", "0.01,0.01,0.01,0,0,0",
                           "--max-samples", "1000000000000"}
            << 3
            << QString("{design}: --max-samples: must be 1 .. 268435456 (the documented limit), got "
                       "1000000000000\n");
        QTest::newRow("workspace far pose")
            << QStringList{"workspace", "{design}", "--kind", "position", "--pose", "0,0,0.9,0,0,0"} << 3
            << QString("{design}: --pose: not reachable (leg_too_long): the workspace is grown from a "
                       "reachable pose\n");
        QTest::newRow("dexterity region count")
            << QStringList{"dexterity", "{design}", "--region", "1,2"} << 3
            << QString("--region: '1,2': expected six half-ranges dx,dy,dz,drx,dry,drz [m, m, m, rad, rad, "
                       "rad]\n");
        QTest::newRow("dexterity everything")
            << QStringList{"dexterity",     "{design}", "--region",   "0.01,-0.01,0,0,0,-1",
                           "--kappa",       "3",        "--gci-over", "all",
                           "--max-samples", "10",       "--pose",     "0,0"}
            << 3
            << QString("--region: '0.01,-0.01,0,0,0,-1': half-range y must be >= 0\n"
                       "--region: '0.01,-0.01,0,0,0,-1': half-range rz must be >= 0\n"
                       "--kappa: '3': expected frobenius or 2\n"
                       "--gci-over: 'all': expected region or workspace\n"
                       "--pose: expected six numbers x,y,z,rx,ry,rz [m, m, m, rad, rad, rad], got 2\n"
                       "--max-samples: '10': expected an integer >= 1024\n");
    }

    void errorTexts() {
        QFETCH(QStringList, args);
        QFETCH(int, status);
        QFETCH(QString, err);
        for (QString& a : args)
            a.replace("{design}", shippedDesign());
        const CliRun r = runCli(args);
        QCOMPARE(r.err, QString(err).replace("{design}", shippedDesign()));
        QCOMPARE(r.exit_code, status);
        QVERIFY(r.out.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestCliCommands)
#include "test_cli_commands.moc"
