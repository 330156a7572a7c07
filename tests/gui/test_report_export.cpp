// File > Export report (widgets/actions/report_export.cpp): the window's design written as HTML and as PDF
// off the GUI thread, with the design file's SHA-256 (against Qt's) and, the 3D view being unavailable here
// (STEWART_RENDER_MODE=unavailable), the sentence saying why there is no 3D image (under Xvfb without it,
// the image); a cancelled dialog writes nothing.
#include "stewart/test/gui_support.h"

#include "stewart/io/design_file.h"
#include "stewart/widgets/actions/export_reactions.h"
#include "stewart/widgets/document/document_file_controller.h"
#include "stewart/widgets/window/main_window.h"

#include <QAction>
#include <QCryptographicHash>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace stewart;
using namespace stewart::widgets;
using namespace stewart::widgets::testing;

class TestReportExport : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(m_settings.isValid());
        QVERIFY(m_files.isValid());
        useTemporarySettings(m_settings);
        m_design = m_files.filePath(QStringLiteral("tabletop.stewart.json"));
        DesignFile file;
        file.design = tabletopDesign();
        QVERIFY(writeDesignFile(QFile::encodeName(m_design).toStdString(), file).empty());
    }

    void exportsHtmlAndPdf() {
        MainWindow window;
        auto prompter = std::make_unique<ScriptedPrompter>();
        ScriptedPrompter* answers = prompter.get();
        window.setPrompter(std::move(prompter));
        QVERIFY(showExposed(window));
        QVERIFY(window.files()->openFile(m_design));
        auto* action = window.findChild<QAction*>(QStringLiteral("actionExportReport"));
        QVERIFY(action != nullptr);
        QSignalSpy exported(window.reportReaction(), &ExportReportReaction::reportExported);

        answers->report_answer.clear(); // cancelled
        action->trigger();
        QVERIFY(answers->asked_folder.endsWith(QStringLiteral("tabletop.report.html")));
        QCOMPARE(QDir(m_files.path()).entryList({"*.html", "*.pdf"}).size(), 0);

        QFile design(m_design);
        QVERIFY(design.open(QIODevice::ReadOnly));
        const QString hash = QString::fromLatin1(
            QCryptographicHash::hash(design.readAll(), QCryptographicHash::Sha256).toHex());

        const QString html = m_files.filePath(QStringLiteral("report.html"));
        answers->report_answer = html;
        action->trigger();
        QTRY_COMPARE_WITH_TIMEOUT(exported.size(), 1, 60000);
        QCOMPARE(exported.front().front().toString(), html);
        QFile page(html);
        QVERIFY(page.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(page.readAll());
        QVERIFY(text.contains(hash));
        QVERIFY(text.contains(QStringLiteral("<section id=\"requirements\">")));
        // The 3D view: its image where VTK renders (under Xvfb without STEWART_RENDER_MODE), else why not.
        if (window.platformView()->renderMode() == RenderMode::Unavailable)
            QVERIFY(text.contains(QStringLiteral("3D view not included: the 3D view cannot render here")));
        else
            QVERIFY(text.contains(QStringLiteral("<img alt=\"The 3D view")) &&
                    text.contains(QStringLiteral("src=\"data:image/png;base64,")));

        const QString pdf = m_files.filePath(QStringLiteral("report.pdf"));
        answers->report_answer = pdf;
        action->trigger();
        QTRY_COMPARE_WITH_TIMEOUT(exported.size(), 2, 60000);
        QFile file(pdf);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(file.read(5) == "%PDF-");
        QProcess pdftotext;
        pdftotext.start(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")});
        QVERIFY(pdftotext.waitForFinished(60000));
        const QString pdf_text = QString::fromUtf8(pdftotext.readAllStandardOutput());
        QVERIFY(pdf_text.contains(hash));
        QVERIFY(pdf_text.contains(QStringLiteral("Requirements: pass/fail")));
        QVERIFY(answers->problems.isEmpty());
    }

private:
    QTemporaryDir m_settings;
    QTemporaryDir m_files;
    QString m_design;
};

QTEST_MAIN(TestReportExport)
#include "test_report_export.moc"
