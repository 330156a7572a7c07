// The real stewart-cli executable, once per command: the same exit status, stdout and stderr as the same
// arguments in process. Everything else about the commands is tested in process (test_cli, test_cli_maps,
// test_cli_commands); this suite proves that main() is runCli and that the executable is built and found.
#include "cli_runner.h"

#include <QDir>
#include <QTest>

using namespace stewart;
using stewart::testing::CliRun;
using stewart::testing::runCli;
using stewart::testing::runCliExecutable;
using stewart::testing::shippedDesign;

namespace {

//! One run per command, each quick and with output that depends neither on timing nor on the scheduling of
//! threads (with several, the reachable workspace's "evaluations" count varies from run to run).
QList<QStringList> runs() {
    const QString design = shippedDesign();
    return {
        {"analyze", design},
        {"size", design, "--json"},
        {"map", design, "--x", "x:-0.05:0.05:7", "--y", "y:-0.05:0.05:5", "--metric",
         "inverse_condition_number_2", "--json", "--threads", "1"},
        {"workspace", design, "--kind", "position", "--json", "--max-samples", "16384", "--threads", "1"},
        {"dexterity", design, "--region", "0.01,0.01,0.01,0.05,0.05,0.05", "--json", "--max-samples", "4096",
         "--threads", "1"},
        {"fk", design, "--lengths", "0.36216,0.36216,0.36216,0.36216,0.36216,0.36216", "--json"},
        {"simulate", design, "--reference", "step:z:1e-6:0.001", "--duration", "0.01", "--json"},
        {"modes", design, "--json"},
        {"response", design, "--points", "50", "--json"},
        {"tune", design, "--bandwidth", "10", "--json"},
        {"optimize", design, "--vary", "base_radius,base_half_angle", "--objective", "det_weighted_jacobian",
         "--budget", "0", "--evaluations", "300", "--json"},
        {"report", design, "--html", QDir::temp().filePath("test_cli_executable_report.html"), "--force",
         "--sections", "design,merit", "--threads", "1"},
        {"export", design, "--sheet", "base", "--svg", QDir::tempPath() + "/test_cli_executable_sheet.svg",
         "--force"},
        {"choose", design, "--kind", "materials", "--json"},
    };
}

} // namespace

class TestCliExecutable : public QObject {
    Q_OBJECT

private slots:
    void oneRunPerCommand() {
        QStringList listed, run;
        for (const auto& c : cli::allCommands())
            listed += QString::fromStdString(c.name);
        for (const auto& args : runs())
            run += args.front();
        QCOMPARE(run, listed); // in the table's order, each once
    }

    void executableMatchesInProcess_data() {
        QTest::addColumn<QStringList>("args");
        for (const auto& args : runs())
            QTest::newRow(qPrintable(args.front())) << args;
    }

    void executableMatchesInProcess() {
        QFETCH(QStringList, args);
        const CliRun executable = runCliExecutable(args);
        const CliRun in_process = runCli(args);
        QCOMPARE(executable.exit_code, 0);
        QCOMPARE(executable.exit_code, in_process.exit_code);
        QVERIFY(!executable.out.isEmpty());
        QCOMPARE(executable.out, in_process.out);
        QCOMPARE(executable.err, in_process.err);
    }
};

QTEST_GUILESS_MAIN(TestCliExecutable)
#include "test_cli_executable.moc"
