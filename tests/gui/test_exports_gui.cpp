//! File > Export (widgets/actions/export_files.cpp): the menu's actions write through the prompter's path,
//! the PDF sheet is one page of the SVG's size (1:1), an existing file is replaced only when asked, and a
//! wrong suffix is a message, not a file. Every save dialog (document/save_file_name.h) completes a name
//! typed without an extension with the chosen filter's, Save as and Export report as before.

#include "stewart/io/design_file.h"
#include "stewart/io/plate_sheet.h"
#include "stewart/pdf/svg_pdf.h"
#include "stewart/test/file_dialog.h"
#include "stewart/test/gui_support.h"
#include "stewart/widgets/actions/export_files.h"
#include "stewart/widgets/document/save_file_name.h"
#include "stewart/widgets/window/main_window.h"

#include <QAction>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest/QtTest>

using namespace stewart;
using namespace stewart::widgets;
using namespace stewart::widgets::testing;

class TestExportsGui : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QTemporaryDir m_settings;

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid() && m_settings.isValid());
        useTemporarySettings(m_settings);
        useQtDialogs();
    }

    void aNameWithoutExtensionTakesTheChosenFilters() {
        const QString dynamics = QStringLiteral("PNG image (*.png);;SVG (*.svg);;CSV (*.csv);;"
                                                "Trajectory of the run: time, poses, leg lengths (*.csv)");
        QCOMPARE(withFilterExtension(QStringLiteral("/d/pose"), dynamics, QStringLiteral("SVG (*.svg)")),
                 QStringLiteral("/d/pose.svg"));
        QCOMPARE(
            withFilterExtension(QStringLiteral("/d/run"), dynamics,
                                QStringLiteral("Trajectory of the run: time, poses, leg lengths (*.csv)")),
            QStringLiteral("/d/run.csv"));
        // A name that matches one of the filters keeps it, whichever is chosen; case does not matter.
        QCOMPARE(withFilterExtension(QStringLiteral("/d/pose.PNG"), dynamics, QStringLiteral("SVG (*.svg)")),
                 QStringLiteral("/d/pose.PNG"));
        // A dot is not an extension: "run.2" gets one.
        QCOMPARE(
            withFilterExtension(QStringLiteral("/d/run.2"), dynamics, QStringLiteral("PNG image (*.png)")),
            QStringLiteral("/d/run.2.png"));
        // Save as: the design filters ("All files (*)" chosen: the first filter's), as Save always did.
        const QString designs = designFileFilter();
        QCOMPARE(withFilterExtension(QStringLiteral("/d/design"), designs, QStringLiteral("All files (*)")),
                 QStringLiteral("/d/design.stewart.json"));
        QCOMPARE(withFilterExtension(QStringLiteral("/d/design.json"), designs, QString()),
                 QStringLiteral("/d/design.json"));
        QCOMPARE(withFilterExtension(QStringLiteral("/d/design.txt"), designs, QString()),
                 QStringLiteral("/d/design.txt.stewart.json"));
        QCOMPARE(withFilterExtension(QString(), designs, QString()), QString());
    }

    void theDialogsCompleteTheName() {
        // The application's prompter, its dialogs answered as a user would.
        const auto prompter = makeDialogPrompter();
        const auto save =
            answerNextFileDialog(m_dir.filePath(QStringLiteral("design")), QStringLiteral("Stewart"));
        QCOMPARE(prompter->fileToSave(nullptr, m_dir.filePath(QStringLiteral("x.stewart.json"))),
                 m_dir.filePath(QStringLiteral("design.stewart.json")));
        QVERIFY(save->answered);
        const auto report =
            answerNextFileDialog(m_dir.filePath(QStringLiteral("report")), QStringLiteral("PDF"));
        QCOMPARE(prompter->reportFileToSave(nullptr, m_dir.filePath(QStringLiteral("r.html"))),
                 m_dir.filePath(QStringLiteral("report.pdf")));
        QVERIFY(report->answered);
        // File > Export's default (a sheet as DXF).
        const auto sheet =
            answerNextFileDialog(m_dir.filePath(QStringLiteral("sheet")), QStringLiteral("DXF"));
        QCOMPARE(prompter->fileToExport(nullptr, QStringLiteral("Base plate sheet"),
                                        m_dir.filePath(QStringLiteral("base-plate.pdf")),
                                        QStringLiteral("PDF (*.pdf);;SVG (*.svg);;DXF R12 (*.dxf)")),
                 m_dir.filePath(QStringLiteral("sheet.dxf")));
        QVERIFY(sheet->answered);
        // A completed name that exists is not replaced without a question (answered No here).
        QVERIFY(writeText(m_dir.filePath(QStringLiteral("kept.csv")), "keep"));
        const auto kept = answerNextFileDialog(m_dir.filePath(QStringLiteral("kept")), QStringLiteral("CSV"));
        QCOMPARE(askSaveFileName(nullptr, QStringLiteral("Export"), QString(), QStringLiteral("CSV (*.csv)")),
                 QString());
        QCOMPARE(kept->messages.size(), 1);
        QVERIFY(kept->messages.front().contains(QStringLiteral("kept.csv")));
    }

    void pdfSheetIsOnePageAtOneToOne() {
        const PlateSheet sheet = plateSheet(tabletopDesign(), PlateSide::Base);
        const QByteArray svg = QByteArray::fromStdString(plateSheetSvg(sheet));
        const auto written = report::plateSheetPdf(sheet);
        QVERIFY(written.ok());
        const QByteArray pdf = QByteArray::fromStdString(*written.value);
        QVERIFY(pdf.startsWith("%PDF-"));
        const auto size = QRegularExpression(R"(width="([0-9.]+)mm" height="([0-9.]+)mm")").match(svg);
        QVERIFY(size.hasMatch());
        const auto box = QRegularExpression(R"(/MediaBox \[0 0 ([0-9.]+) ([0-9.]+)\])").match(pdf);
        QVERIFY2(box.hasMatch(), pdf.left(2000).constData());
        // The page in points (1/72 in) is the SVG's size in mm: the sheet prints at 1:1.
        QVERIFY(std::abs(box.captured(1).toDouble() - size.captured(1).toDouble() * 72.0 / 25.4) < 1.0);
        QVERIFY(std::abs(box.captured(2).toDouble() - size.captured(2).toDouble() * 72.0 / 25.4) < 1.0);
        QCOMPARE(pdf.count("/Type /Page\n") + pdf.count("/Type /Page "), 1);
    }

    void existingFileReplacedOnlyWhenAsked() {
        const Design d = tabletopDesign();
        const QString path = m_dir.filePath(QStringLiteral("sheet.dxf"));
        QVERIFY(writeText(path, "keep"));
        QVERIFY(!writeExport(ExportWhat::BaseSheet, d, d.homePose(), path, false).isEmpty());
        QCOMPARE(readText(path), QByteArray("keep"));
        QVERIFY(writeExport(ExportWhat::BaseSheet, d, d.homePose(), path, true).isEmpty());
        QVERIFY(readText(path).contains("AC1009"));
        const QString wrong = m_dir.filePath(QStringLiteral("model.dxf"));
        QVERIFY(writeExport(ExportWhat::Model, d, d.homePose(), wrong, true).contains(QLatin1String(".stl")));
        QVERIFY(!QFile::exists(wrong));
    }

    void menuActionsWriteThroughThePrompter() {
        MainWindow window;
        auto prompter = std::make_unique<ScriptedPrompter>();
        ScriptedPrompter* p = prompter.get();
        window.setPrompter(std::move(prompter));
        const struct {
            const char* action;
            const char* file;
            QByteArray starts;
        } cases[] = {{"actionExportStl", "platform.stl", "stewart-designer STL; units: mm"},
                     {"actionExportObj", "platform.obj", "# stewart-designer OBJ"},
                     {"actionExportBaseSheet", "base.svg", "<?xml"},
                     {"actionExportPlatformSheet", "top.pdf", "%PDF-"}};
        for (const auto& c : cases) {
            auto* action = window.findChild<QAction*>(QLatin1String(c.action));
            QVERIFY2(action, c.action);
            p->export_answer = m_dir.filePath(QLatin1String(c.file));
            action->trigger();
            QVERIFY2(readText(p->export_answer).startsWith(c.starts), c.action);
        }
        QVERIFY(p->problems.isEmpty());
        p->export_answer.clear(); // cancelled: nothing written, nothing reported
        window.findChild<QAction*>(QStringLiteral("actionExportStl"))->trigger();
        QVERIFY(p->problems.isEmpty());
    }
};

QTEST_MAIN(TestExportsGui)
#include "test_exports_gui.moc"
