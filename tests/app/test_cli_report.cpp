// stewart-cli report (docs/report.md): the shipped design's report as HTML and PDF, in process. The PDF's
// text through poppler's pdftotext holds every section with the core's numbers (the same as the HTML's), its
// figures are vector paths (pdftocairo -svg), neither file shows "nan" or "inf"; existing files are refused
// without --force and left as they were; a bad --sections is named. The PDF's layout, read back page by
// page: no page ends with a heading or a table's caption or header (they stay with what follows), the
// component table's columns do not run together, Table 1 has no cm.
#include "cli_runner.h"

#include "stewart/catalogue/catalogue.h"
#include "stewart/io/design_file.h"
#include "stewart/kinematics/jacobian.h"
#include "stewart/report/format.h"
#include "stewart/report/sections.h"

#include <QFile>
#include <QGuiApplication>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace stewart;
using stewart::testing::CliRun;
using stewart::testing::runCli;
using stewart::testing::shippedDesign;

namespace {

QString readText(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

//! `program args`, its stdout; empty when it is missing or fails.
QString runTool(const QString& program, const QStringList& args) {
    QProcess p;
    p.start(program, args);
    if (!p.waitForFinished(60000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
        return {};
    return QString::fromUtf8(p.readAllStandardOutput());
}

const QRegularExpression kNotANumber(QStringLiteral("\\b(nan|inf|infinity)\\b"),
                                     QRegularExpression::CaseInsensitiveOption);

QString homeDetText() {
    const auto file = readDesignFile(shippedDesign().toStdString());
    PoseEvaluation e;
    evaluatePose(file.value->design, file.value->design.homePose(), e, ConditionMetric::Both);
    return QString::fromStdString(report::formatNumber(std::abs(e.det_weighted_jacobian)));
}

} // namespace

class TestCliReport : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        QVERIFY2(!QStandardPaths::findExecutable("pdftotext").isEmpty(),
                 "pdftotext (poppler-utils, installer/bootstrap.sh) is needed");
    }

    void htmlAndPdf() {
        const QString html = dir_.filePath("report.html"), pdf = dir_.filePath("report.pdf");
        const CliRun r = runCli({"report", shippedDesign(), "--html", html, "--pdf", pdf, "--json"});
        QCOMPARE(r.exit_code, 0);
        QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
        QCOMPARE(QString::fromStdString(r.json()["files"][1].get<std::string>()), pdf);
        QCOMPARE(static_cast<int>(r.json()["sections"].size()),
                 static_cast<int>(report::reportSections().size()));

        const QString page = readText(html);
        QVERIFY(page.startsWith("<!DOCTYPE html>"));
        QVERIFY(!page.contains("http://") ||
                page.count("http://") == page.count("xmlns=\"http://www.w3.org/2000/svg\""));
        QVERIFY(!page.contains("src=\"http") && !page.contains("href="));
        QVERIFY(!kNotANumber.match(page).hasMatch());

        const QString text = runTool("pdftotext", {"-layout", pdf, "-"});
        QVERIFY(!text.isEmpty());
        QVERIFY2(!kNotANumber.match(text).hasMatch(), qPrintable(kNotANumber.match(text).captured()));
        for (const auto& section : report::reportSections())
            QVERIFY2(text.contains(QString::fromUtf8(section.title.data(),
                                                     static_cast<qsizetype>(section.title.size()))),
                     section.title.data());
        // The key numbers, as the core computes them, and the same in both formats.
        QVERIFY(text.contains(
            QRegularExpression("\\|det J'\\|\\s+" + QRegularExpression::escape(homeDetText()))));
        QVERIFY(page.contains("<td class=\"num\">" + homeDetText() + "</td>"));
        for (const QString& number :
             QStringList{"986.96 N", "1741.26 N", "824.357 µm", "362.16 mm", "1.47871", "6.33265"}) {
            QVERIFY2(text.contains(number), qPrintable(number));
            QVERIFY2(page.contains(number), qPrintable(number));
        }
        QVERIFY(text.contains("file")); // no ligatures: the text extracts as typed
        QVERIFY(text.contains("SHA-256"));
        for (int i = 1; i <= 6; ++i)
            QVERIFY(text.contains(QString("b%1").arg(i)) && text.contains(QString("a%1").arg(i)));

        // Vector figures: the PDF's pages as SVG hold paths (lines, cells, circles), not one raster image.
        const QString svg_path = dir_.filePath("page.svg");
        QProcess cairo;
        cairo.start("pdftocairo", {"-svg", pdf, svg_path});
        QVERIFY(cairo.waitForFinished(60000));
        const QString svg = readText(svg_path);
        QVERIFY2(svg.count("<path") > 2000, qPrintable(QString::number(svg.count("<path"))));
        QVERIFY(!svg.contains("<image"));
    }

    void pdfLayout() {
        const QString html = dir_.filePath("layout.html"), pdf = dir_.filePath("layout.pdf");
        const CliRun r = runCli({"report", shippedDesign(), "--html", html, "--pdf", pdf});
        QCOMPARE(r.exit_code, 0);
        // The headings (h2, h3) and table captions of the same report, from the HTML.
        const QString page = readText(html);
        QStringList headings;
        static const QRegularExpression kHeading(QStringLiteral("<(h2|h3|caption)>([^<]+)</\\1>"));
        for (auto it = kHeading.globalMatch(page); it.hasNext();) {
            QString h = it.next().captured(2).trimmed();
            h.replace("&amp;", "&").replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", "\"");
            headings << h;
        }
        QVERIFY2(headings.contains("Heat maps"), qPrintable(headings.join(" | ")));
        const int pages =
            runTool("pdfinfo", {pdf}).section("Pages:", 1).trimmed().section('\n', 0, 0).toInt();
        QVERIFY(pages > 3);
        for (int n = 1; n <= pages; ++n) {
            const QString text =
                runTool("pdftotext", {"-f", QString::number(n), "-l", QString::number(n), pdf, "-"});
            QStringList lines = text.split('\n', Qt::SkipEmptyParts);
            while (!lines.isEmpty() && lines.back().trimmed().remove(QChar(0x0c)).isEmpty())
                lines.removeLast();
            QVERIFY(!lines.isEmpty());
            const QString last = lines.back().trimmed();
            for (const QString& h : headings)
                QVERIFY2(!h.endsWith(last) || last.size() < 4,
                         qPrintable(QStringLiteral("page %1 ends with the heading \"%2\"").arg(n).arg(h)));
        }
        // The component table: a technology is never glued to the verdict of the next column.
        const QString text = runTool("pdftotext", {pdf, "-"});
        const auto cat = catalogue::loadCatalogues();
        QStringList technologies;
        for (const auto& e : cat.entries)
            technologies << QRegularExpression::escape(QString::fromStdString(e.technology));
        technologies.removeDuplicates();
        const QRegularExpression glued("(" + technologies.join('|') +
                                       ")(pass|possible|unknown|fail|not_applicable)");
        QVERIFY2(!glued.match(text).hasMatch(), qPrintable(glued.match(text).captured()));
        QVERIFY(text.contains("pneumatic"));
        // Table 1 in the report's units (mm), as every other section (volumes are the unit table's cm³).
        QVERIFY(!QRegularExpression("\\d cm(?![³\\w])").match(text).hasMatch());
        QVERIFY(text.contains("300 mm"));
    }

    void overwriteRefused() {
        const QString html = dir_.filePath("existing.html");
        {
            QFile f(html);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("keep me");
        }
        CliRun r = runCli({"report", shippedDesign(), "--html", html, "--sections", "design"});
        QCOMPARE(r.exit_code, 3);
        QVERIFY(r.err.contains("exists already; not overwritten (add --force)"));
        QCOMPARE(readText(html), QString("keep me"));
        r = runCli({"report", shippedDesign(), "--html", html, "--sections", "design", "--force"});
        QCOMPARE(r.exit_code, 0);
        QVERIFY(readText(html).contains("<section id=\"design\">"));
        QVERIFY(!readText(html).contains("<section id=\"merit\">"));
        // No temporary file of the atomic write is left beside it.
        QCOMPARE(QDir(dir_.path()).entryList({"existing.html*"}, QDir::Files).size(), 1);
    }

    void usageErrors() {
        CliRun r = runCli({"report", shippedDesign()});
        QCOMPARE(r.exit_code, 2);
        QVERIFY(r.err.contains("--html FILE or --pdf FILE is required"));
        r = runCli(
            {"report", shippedDesign(), "--html", dir_.filePath("x.html"), "--sections", "merit,colours"});
        QCOMPARE(r.exit_code, 3);
        QVERIFY(r.err.contains("unknown section 'colours'"));
        QVERIFY(!QFile::exists(dir_.filePath("x.html")));
    }
};

QTEST_MAIN(TestCliReport)
#include "test_cli_report.moc"
