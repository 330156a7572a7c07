//! The DocumentFileController alone (no MainWindow): open, a bad file, save, revert, the recent list, the
//! file changed on disk, the title of the widget it keeps, all answered by a scripted prompter.

#include "stewart/test/gui_support.h"

#include "stewart/io/design_file.h"
#include "stewart/widgets/document/document_file_controller.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QWidget>
#include <QtTest>

using namespace stewart;
using namespace stewart::widgets;
using namespace stewart::widgets::testing;

class TestFileController : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(m_settings.isValid());
        useTemporarySettings(m_settings);
    }

    void init() {
        QSettings().clear();
        QVERIFY(m_dir.isValid());
        m_design = writeDesign(QStringLiteral("tabletop.stewart.json"), 0.30);
        m_document = new DesignDocument;
        m_window = new QWidget;
        m_files =
            new DocumentFileController(m_document, m_window, {.use_settings = true, .recovery_folder = {}});
        auto prompter = std::make_unique<ScriptedPrompter>();
        m_prompter = prompter.get();
        m_files->setPrompter(std::move(prompter));
    }

    void cleanup() {
        delete m_files;
        delete m_window;
        delete m_document;
    }

    void opensAGoodFile() {
        QSignalSpy status(m_files, &DocumentFileController::statusMessage);
        QVERIFY(m_files->openFile(m_design));
        QCOMPARE(m_document->filePath(), m_design);
        QCOMPARE(m_document->design().symmetric.base_radius, 0.30);
        QVERIFY(!m_document->isModified());
        QVERIFY(m_window->windowTitle().startsWith(QStringLiteral("tabletop.stewart.json[*]")));
        QCOMPARE(m_files->recentFiles(), QStringList{m_design});
        QVERIFY(!status.isEmpty());
        QVERIFY(status.last().at(0).toString().contains(m_design));
        QVERIFY(m_prompter->problems.isEmpty());
    }

    void aBadFileKeepsTheDocumentAndNamesTheFile() {
        QVERIFY(m_files->openFile(m_design));
        const QString bad = m_dir.filePath(QStringLiteral("broken.stewart.json"));
        QVERIFY(writeText(bad, "{ \"format\": \"stewart-designer/design\", \"version\": 1, \"geometry\": "));
        QVERIFY(!m_files->openFile(bad));
        QCOMPARE(m_document->filePath(), m_design); // unchanged
        QCOMPARE(m_document->design().symmetric.base_radius, 0.30);
        QCOMPARE(m_prompter->problems.size(), 1);
        QVERIFY2(m_prompter->problems.front().contains(bad), qPrintable(m_prompter->problems.front()));
        QVERIFY(!m_files->recentFiles().contains(bad));
    }

    void saveWritesAndRevertReads() {
        QVERIFY(m_files->openFile(m_design));
        QVERIFY(!m_document->setParameter(*findParameter("base_radius"), 0.31));
        QVERIFY(m_document->isModified());
        QVERIFY(m_window->isWindowModified());
        QVERIFY(m_files->save());
        QVERIFY(!m_document->isModified());
        const Result<DesignFile> onDisk = readDesignFile(QFile::encodeName(m_design).toStdString());
        QVERIFY(onDisk.ok());
        QCOMPARE(onDisk.value->design.symmetric.base_radius, 0.31);

        QVERIFY(!m_document->setParameter(*findParameter("base_radius"), 0.35));
        m_prompter->revert_answer = false; // asked, and refused: nothing changes
        m_files->revert();
        QCOMPARE(m_prompter->revert_questions, 1);
        QCOMPARE(m_document->design().symmetric.base_radius, 0.35);
        m_prompter->revert_answer = true;
        m_files->revert();
        QCOMPARE(m_document->design().symmetric.base_radius, 0.31);
        QVERIFY(!m_document->isModified());
    }

    void saveAsAsksWhereAndAnUnsavedNewAsksToSave() {
        QVERIFY(!m_document->setParameter(*findParameter("base_radius"), 0.33));
        m_prompter->save_answer = m_dir.filePath(QStringLiteral("new.stewart.json"));
        m_prompter->save_choice = Prompter::SaveChoice::Save; // New: save the changes first
        m_files->newDocument();
        QCOMPARE(m_prompter->save_questions, 1);
        QVERIFY(QFileInfo::exists(m_prompter->save_answer));
        QVERIFY(m_document->filePath().isEmpty()); // the blank design
        QCOMPARE(m_document->design().name, std::string("Untitled design"));
        QCOMPARE(m_files->recentFiles().front(), m_prompter->save_answer);

        QVERIFY(!m_document->setParameter(*findParameter("base_radius"), 0.34));
        m_prompter->save_choice = Prompter::SaveChoice::Cancel; // the open is called off
        QVERIFY(!m_files->openFile(m_design));
        QCOMPARE(m_document->design().symmetric.base_radius, 0.34);
    }

    void recentListIsMostRecentFirstAndLimited() {
        QStringList paths;
        for (int i = 0; i < DocumentFileController::kMaxRecentFiles + 2; ++i) {
            paths << writeDesign(QStringLiteral("d%1.stewart.json").arg(i), 0.30 + 0.001 * i);
            QVERIFY(m_files->openFile(paths.back()));
        }
        QVERIFY(m_files->openFile(paths[4])); // opened again: moves to the front, not twice in the list
        const QStringList recent = m_files->recentFiles();
        QCOMPARE(recent.size(), DocumentFileController::kMaxRecentFiles);
        QCOMPARE(recent.front(), paths[4]);
        QCOMPARE(recent.count(paths[4]), 1);
        QCOMPARE(recent[1], paths.back());
        QVERIFY(!recent.contains(paths[0])); // the oldest fell off
        // Remembered: a second controller reads the same list.
        DesignDocument other;
        DocumentFileController again(&other, nullptr, {.use_settings = true, .recovery_folder = {}});
        QCOMPARE(again.recentFiles(), recent);
        QSignalSpy changed(m_files, &DocumentFileController::recentFilesChanged);
        m_files->clearRecentFiles();
        QCOMPARE(changed.size(), 1);
        QVERIFY(m_files->recentFiles().isEmpty());
    }

    void aFileChangedOnDiskAsksThePrompter() {
        QVERIFY(m_files->openFile(m_design));
        m_files->checkFileOnDisk(); // the same bytes: nothing to ask
        QCOMPARE(m_prompter->reload_questions, 0);
        writeDesign(QStringLiteral("tabletop.stewart.json"), 0.27); // another program writes it
        m_prompter->reload_answer = false; // keep the window's version: it now differs from the file
        m_files->checkFileOnDisk();
        QCOMPARE(m_prompter->reload_questions, 1);
        QCOMPARE(m_document->design().symmetric.base_radius, 0.30);
        QVERIFY(m_document->isModified());
        writeDesign(QStringLiteral("tabletop.stewart.json"), 0.28);
        m_prompter->reload_answer = true;
        m_files->checkFileOnDisk();
        QCOMPARE(m_prompter->reload_questions, 2);
        QCOMPARE(m_document->design().symmetric.base_radius, 0.28); // the file's version
        QVERIFY(!m_document->isModified());                         // the window holds what the file holds
    }

    void aShippedExampleOpensAsATemplate() {
        QVERIFY(m_files->newFromTemplate(QStringLiteral("tabletop-sos.stewart.json")));
        QVERIFY(m_document->filePath().isEmpty()); // Save asks where
        QVERIFY(m_files->recentFiles().isEmpty());
        QVERIFY(!m_files->newFromTemplate(QStringLiteral("no-such-template.stewart.json")));
        QCOMPARE(m_prompter->problems.size(), 1);
        QVERIFY(m_prompter->problems.front().contains(QStringLiteral("no-such-template")));
    }

private:
    QString writeDesign(const QString& name, double baseRadius) {
        DesignFile file;
        file.design = tabletopDesign();
        file.design.symmetric.base_radius = baseRadius;
        file.design.updateJoints();
        const QString path = m_dir.filePath(name);
        [&] { QVERIFY(writeDesignFile(QFile::encodeName(path).toStdString(), file).empty()); }();
        return path;
    }

    QTemporaryDir m_settings;
    QTemporaryDir m_dir;
    DesignDocument* m_document = nullptr;
    QWidget* m_window = nullptr;
    DocumentFileController* m_files = nullptr;
    ScriptedPrompter* m_prompter = nullptr;
    QString m_design;
};

QTEST_MAIN(TestFileController)
#include "test_file_controller.moc"
