//! stewart-cli export --sheet SIDE --pdf (docs/exports.md), the real executable with no X server (DISPLAY and
//! QT_QPA_PLATFORM unset: the CLI makes its own offscreen QGuiApplication). poppler's pdfinfo reads the page
//! size back, which must be the SVG sheet's size (1:1); pdftotext reads the coordinate table back, whose rows
//! must hold the design's joint positions; an existing file is refused without --force and left as it was.
#include "cli_runner.h"

#include "stewart/io/design_file.h"
#include "stewart/io/plate_sheet.h"

#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace stewart;
using stewart::testing::cliPath;
using stewart::testing::shippedDesign;

namespace {

QByteArray readBytes(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

struct Run {
    int exit_code = -1;
    QString out, err;
};

//! `program args` with no display and no Qt platform chosen; exit code -1 when it did not finish.
Run run(const QString& program, const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    p.setProcessEnvironment(env);
    p.start(program, args);
    Run r;
    if (!p.waitForFinished(120000) || p.exitStatus() != QProcess::NormalExit)
        return r;
    r.exit_code = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

Design shipped() {
    const auto file = readDesignFile(shippedDesign().toStdString());
    return file.value->design;
}

} // namespace

class TestCliExportPdf : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        for (const char* tool : {"pdfinfo", "pdftotext"})
            QVERIFY2(!QStandardPaths::findExecutable(tool).isEmpty(),
                     "poppler-utils (installer/bootstrap.sh) is needed");
    }

    void sheetPdfAtOneToOne_data() {
        QTest::addColumn<QString>("side");
        QTest::newRow("base") << "base";
        QTest::newRow("platform") << "platform";
    }

    void sheetPdfAtOneToOne() {
        QFETCH(QString, side);
        const QString pdf = dir_.filePath(side + ".pdf");
        const Run r = run(cliPath(), {"export", shippedDesign(), "--sheet", side, "--pdf", pdf});
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        QVERIFY2(r.err.isEmpty(), qPrintable(r.err)); // no Qt chatter on a command line
        QVERIFY(r.out.contains("wrote " + pdf));
        QVERIFY(readBytes(pdf).startsWith("%PDF-"));

        const Design design = shipped();
        const PlateSheet sheet =
            plateSheet(design, side == QLatin1String("base") ? PlateSide::Base : PlateSide::Platform);
        // The page is the SVG's size in mm, in points (1/72 in): the sheet prints at 1:1.
        const QString svg = QString::fromStdString(plateSheetSvg(sheet));
        const auto mm = QRegularExpression(R"(width="([0-9.]+)mm" height="([0-9.]+)mm")").match(svg);
        QVERIFY(mm.hasMatch());
        const Run info = run(QStringLiteral("pdfinfo"), {pdf});
        QCOMPARE(info.exit_code, 0);
        QVERIFY(QRegularExpression(R"(Pages:\s+1\n)").match(info.out).hasMatch());
        const auto size = QRegularExpression(R"(Page size:\s+([0-9.]+) x ([0-9.]+) pts)").match(info.out);
        QVERIFY2(size.hasMatch(), qPrintable(info.out));
        const double width_pt = mm.captured(1).toDouble() * 72.0 / 25.4;
        const double height_pt = mm.captured(2).toDouble() * 72.0 / 25.4;
        QVERIFY2(std::abs(size.captured(1).toDouble() - width_pt) < 0.5, qPrintable(size.captured(0)));
        QVERIFY2(std::abs(size.captured(2).toDouble() - height_pt) < 0.5, qPrintable(size.captured(0)));
        QVERIFY(QRegularExpression(R"(Title:\s+)" +
                                   QRegularExpression::escape(QString::fromStdString(plateSheetTitle(sheet))))
                    .match(info.out)
                    .hasMatch());

        // The coordinate table, as text: a row per hole with the design's joint x and y [mm].
        const Run text = run(QStringLiteral("pdftotext"), {"-layout", pdf, "-"});
        QCOMPARE(text.exit_code, 0);
        QVERIFY2(text.out.contains("x [mm]") && text.out.contains("y [mm]"), qPrintable(text.out));
        const char letter = side == QLatin1String("base") ? 'b' : 'a';
        for (int i = 0; i < 6; ++i) {
            const Vector3 joint = side == QLatin1String("base") ? Vector3(design.base_joints.col(i))
                                                                : Vector3(design.platform_joints.col(i));
            const QString row =
                QStringLiteral("%1%2\\s+%3\\s+%4\\s")
                    .arg(QChar(letter))
                    .arg(i + 1)
                    .arg(QRegularExpression::escape(QString::number(joint.x() * 1e3, 'f', 4)),
                         QRegularExpression::escape(QString::number(joint.y() * 1e3, 'f', 4)));
            QVERIFY2(QRegularExpression(row).match(text.out).hasMatch(), qPrintable(row + "\n" + text.out));
        }
        QVERIFY(text.out.contains("Assembly at home"));
    }

    void existingFileRefusedWithoutForce() {
        const QString pdf = dir_.filePath("existing.pdf");
        {
            QFile f(pdf);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("keep me");
        }
        const Run refused = run(cliPath(), {"export", shippedDesign(), "--sheet", "base", "--pdf", pdf});
        QCOMPARE(refused.exit_code, 3);
        QVERIFY2(refused.err.contains("--pdf: " + pdf + ": exists already; not overwritten (add --force)"),
                 qPrintable(refused.err));
        QCOMPARE(readBytes(pdf), QByteArray("keep me"));
        const Run forced =
            run(cliPath(), {"export", shippedDesign(), "--sheet", "base", "--pdf", pdf, "--force"});
        QCOMPARE(forced.exit_code, 0);
        QVERIFY(readBytes(pdf).startsWith("%PDF-"));
        QCOMPARE(QDir(dir_.path()).entryList({"existing*"}, QDir::Files), QStringList{"existing.pdf"});
    }

    void pdfNeedsASheet() {
        const Run r = run(cliPath(), {"export", shippedDesign(), "--pdf", dir_.filePath("none.pdf")});
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains("--pdf: which plate? add --sheet base or --sheet platform"),
                 qPrintable(r.err));
        QVERIFY(!QFile::exists(dir_.filePath("none.pdf")));
    }
};

QTEST_GUILESS_MAIN(TestCliExportPdf)
#include "test_cli_export_pdf.moc"
