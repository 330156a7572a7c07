//! stewart-cli export: files refused when they exist (exit 3, file unchanged) and replaced with --force, the
//! bytes those of the core's writers, usage errors named, and no temporary left beside the file.

#include "cli_runner.h"

#include "stewart/io/design_file.h"
#include "stewart/io/plate_sheet.h"
#include "stewart/io/platform_mesh.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace stewart;
using namespace stewart::testing;

namespace {
QByteArray read(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
} // namespace

class TestCliExport : public QObject {
    Q_OBJECT

private slots:
    void writesRefusesAndForces() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString stl = dir.filePath("p.stl");
        const QString dxf = dir.filePath("b.dxf");
        const CliRun first = runCli({"export", shippedDesign(), "--stl", stl, "--sheet", "platform", "--dxf",
                                     dxf, "--length-unit", "m"});
        QCOMPARE(first.exit_code, 0);
        const auto file = readDesignFile(shippedDesign().toStdString());
        QVERIFY(file.ok());
        const Design& d = file.value->design;
        const auto mesh = platformMesh(d, d.homePose());
        QCOMPARE(read(stl), QByteArray::fromStdString(meshToStl(*mesh.value, LengthUnit::Metre, d.name)));
        QCOMPARE(read(dxf), QByteArray::fromStdString(plateSheetDxf(plateSheet(d, PlateSide::Platform))));

        QVERIFY(QFile::remove(dxf));
        const QByteArray before = read(stl);
        const CliRun again = runCli({"export", shippedDesign(), "--stl", stl, "--sheet", "platform", "--dxf",
                                     dxf, "--pose", "0.01,0,0.26,0,0,0"});
        QCOMPARE(again.exit_code, 3);
        QVERIFY2(again.err.contains("exists already; not overwritten (add --force)"), qPrintable(again.err));
        QCOMPARE(read(stl), before);
        QVERIFY(!QFile::exists(dxf)); // nothing written when one file is refused
        const CliRun forced =
            runCli({"export", shippedDesign(), "--stl", stl, "--pose", "0.01,0,0.26,0,0,0", "--force"});
        QCOMPARE(forced.exit_code, 0);
        QVERIFY(read(stl) != before);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"p.stl"}); // no temporaries
    }

    void usageErrors() {
        QTemporaryDir dir;
        const CliRun none = runCli({"export", shippedDesign()});
        QCOMPARE(none.exit_code, 2);
        const CliRun no_sheet = runCli({"export", shippedDesign(), "--svg", dir.filePath("x.svg")});
        QCOMPARE(no_sheet.exit_code, 2);
        QVERIFY(no_sheet.err.contains("--sheet"));
        const CliRun bad =
            runCli({"export", shippedDesign(), "--sheet", "top", "--svg", dir.filePath("x.svg")});
        QCOMPARE(bad.exit_code, 3);
        QVERIFY(bad.err.contains("--sheet: 'top': expected base or platform"));
        const CliRun units =
            runCli({"export", shippedDesign(), "--stl", dir.filePath("x.stl"), "--length-unit", "in"});
        QCOMPARE(units.exit_code, 3);
        QVERIFY(units.err.contains("--length-unit"));
        QVERIFY(QDir(dir.path()).entryList(QDir::Files).isEmpty());
    }
};

QTEST_APPLESS_MAIN(TestCliExport)
#include "test_cli_export.moc"
