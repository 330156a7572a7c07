//! The main window's reactions, each alone (no MainWindow): View > Units, File > Export, View > Workspace,
//! File > Open Recent, File > Revert's enabled state, Edit > Optimise geometry.

#include "stewart/test/gui_support.h"

#include "stewart/io/design_file.h"
#include "stewart/model/parameters.h"
#include "stewart/widgets/actions/export_reactions.h"
#include "stewart/widgets/actions/file_reactions.h"
#include "stewart/widgets/actions/view_reactions.h"
#include "stewart/widgets/document/document_file_controller.h"
#include "stewart/widgets/optimise/optimise_dialog.h"
#include "stewart/widgets/panels/display_units.h"

#include <QMenu>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QWidget>
#include <QtTest>

using namespace stewart;
using namespace stewart::widgets;
using namespace stewart::widgets::testing;

class TestReactions : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(m_settings.isValid());
        QVERIFY(m_dir.isValid());
        useTemporarySettings(m_settings);
        m_design = m_dir.filePath(QStringLiteral("tabletop.stewart.json"));
        DesignFile file;
        file.design = tabletopDesign();
        QVERIFY(writeDesignFile(QFile::encodeName(m_design).toStdString(), file).empty());
    }

    void init() {
        QSettings().clear();
        m_document = new DesignDocument;
        m_window = new QWidget;
        m_files =
            new DocumentFileController(m_document, m_window, {.use_settings = false, .recovery_folder = {}});
        auto prompter = std::make_unique<ScriptedPrompter>();
        m_prompter = prompter.get();
        m_files->setPrompter(std::move(prompter));
    }

    void cleanup() {
        delete m_window; // the reactions are its children
        delete m_files;
        delete m_document;
    }

    void unitsReactionOnlySetsTheUnitsAndRemembersThem() {
        DisplayUnits units;
        auto* reaction = new UnitsReaction(&units, true, m_window);
        QVERIFY(reaction->menu() != nullptr);
        QSignalSpy changed(&units, &DisplayUnits::changed);
        auto* si = m_window->findChild<QAction*>(QStringLiteral("actionUnits_si"));
        auto* engineering = m_window->findChild<QAction*>(QStringLiteral("actionUnits_engineering"));
        QVERIFY(si != nullptr && engineering != nullptr);
        QVERIFY(engineering->isChecked());
        si->trigger();
        QCOMPARE(units.system(), UnitSystem::SI);
        QCOMPARE(changed.size(), 1);
        QCOMPARE(UnitsReaction::savedSystem(), std::optional<UnitSystem>(UnitSystem::SI));
        si->trigger(); // the same choice: no change
        QCOMPARE(changed.size(), 1);
        units.setSystem(UnitSystem::Engineering); // set elsewhere: the menu follows
        QVERIFY(engineering->isChecked());
        QVERIFY(!m_document->isModified());
    }

    void exportFileReactionWritesWhereTheUserSays() {
        QVERIFY(m_files->openFile(m_design));
        const std::vector<ExportFileReaction*> exports = makeExportFileReactions(m_files, m_window);
        QCOMPARE(exports.size(), std::size_t(4));
        ExportFileReaction* stl = exports.front();
        QCOMPARE(stl->action()->objectName(), QStringLiteral("actionExportStl"));
        QVERIFY(!stl->trigger()); // cancelled
        QCOMPARE(m_prompter->export_suggestion, m_dir.filePath(QStringLiteral("platform.stl")));
        m_prompter->export_answer = m_dir.filePath(QStringLiteral("out.stl"));
        QSignalSpy status(stl, &ExportFileReaction::statusMessage);
        QVERIFY(stl->trigger());
        QVERIFY(readText(m_prompter->export_answer).size() > 84); // binary STL: 80-byte header, count, facets
        QCOMPARE(status.size(), 1);
        // A sheet in a format it cannot write: the problem is shown, nothing is written.
        m_prompter->export_answer = m_dir.filePath(QStringLiteral("sheet.txt"));
        QVERIFY(!exports[2]->trigger());
        QCOMPARE(m_prompter->problems.size(), 1);
        QVERIFY(!QFileInfo::exists(m_prompter->export_answer));
    }

    void workspaceReactionSetsTheShape() {
        WorkspaceShapeController shape(m_document);
        auto* reaction = new WorkspaceDisplayReaction(&shape, false, m_window);
        QCOMPARE(shape.display(), WorkspaceDisplay::Hidden);
        m_window->findChild<QAction*>(QStringLiteral("actionWorkspaceSurface"))->trigger();
        QCOMPARE(shape.display(), WorkspaceDisplay::Surface);
        m_window->findChild<QAction*>(QStringLiteral("actionWorkspaceFine"))->trigger();
        QCOMPARE(shape.resolution(), 96);
        delete reaction; // before the shape it acts on
    }

    void recentMenuListsTheControllersFiles() {
        QMenu menu;
        RecentFilesMenu recent(m_files, &menu);
        QCOMPARE(menu.actions().size(), 1); // "Clear list", disabled
        QVERIFY(!menu.actions().front()->isEnabled());
        QVERIFY(m_files->openFile(m_design));
        const QList<QAction*> entries = menu.actions();
        QCOMPARE(entries.size(), 3); // the file, a separator, Clear list
        QVERIFY(entries.front()->text().contains(QStringLiteral("tabletop.stewart.json")));
        QCOMPARE(entries.front()->toolTip(), m_design);
        QVERIFY(!m_document->setParameter(*findParameter("base_radius"), 0.31));
        m_prompter->save_choice = Prompter::SaveChoice::Discard;
        entries.front()->trigger(); // opens it again (after asking about the change)
        QCOMPARE(m_prompter->save_questions, 1);
        QCOMPARE(m_document->design().symmetric.base_radius, tabletopDesign().symmetric.base_radius);
        menu.findChild<QAction*>(QStringLiteral("actionClearRecent"))->trigger();
        QVERIFY(m_files->recentFiles().isEmpty());
        QCOMPARE(menu.actions().size(), 1);
    }

    void revertIsEnabledForAFileWithChanges() {
        auto* reactions = new FileReactions(m_files, m_window);
        QVERIFY(!reactions->revertAction->isEnabled());
        QVERIFY(m_files->openFile(m_design));
        QVERIFY(!reactions->revertAction->isEnabled());
        QVERIFY(!m_document->setParameter(*findParameter("base_radius"), 0.31));
        QVERIFY(reactions->revertAction->isEnabled());
        reactions->revertAction->trigger();
        QCOMPARE(m_prompter->revert_questions, 1);
        QVERIFY(!m_document->isModified());
        QVERIFY(!reactions->revertAction->isEnabled());
        QCOMPARE(reactions->templateActions.size(), std::size_t(3));
    }

    // Redo answers Ctrl+Y as well as the platform's key; both actions act on the document's stack.
    void undoRedoReactionsActOnTheStack() {
        auto* reaction = new UndoRedoReactions(m_document, m_window);
        QVERIFY(reaction->redo()->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_Y)));
        QVERIFY(reaction->redo()->shortcuts().contains(QKeySequence(QKeySequence::Redo)));
        QCOMPARE(reaction->undo()->shortcut(), QKeySequence(QKeySequence::Undo));
        const double radius = m_document->design().symmetric.base_radius;
        QVERIFY(!m_document->setParameter(*findParameter("base_radius"), radius + 0.01).has_value());
        QVERIFY(reaction->undo()->isEnabled());
        reaction->undo()->trigger();
        QCOMPARE(m_document->design().symmetric.base_radius, radius);
        QVERIFY(reaction->redo()->isEnabled());
        reaction->redo()->trigger();
        QCOMPARE(m_document->design().symmetric.base_radius, radius + 0.01);
    }

    void optimiseReactionShowsOneDialog() {
        auto* units = new DisplayUnits(UnitSystem::Engineering, m_window); // outlives the dialog's use
        auto* reaction = new OptimiseReaction(m_document, *units, m_window);
        reaction->trigger();
        reaction->action()->trigger();
        QCOMPARE(m_window->findChildren<OptimiseDialog*>().size(), 1);
        QVERIFY(m_window->findChild<OptimiseDialog*>()->isVisible());
    }

private:
    QTemporaryDir m_settings;
    QTemporaryDir m_dir;
    QString m_design;
    DesignDocument* m_document = nullptr;
    QWidget* m_window = nullptr;
    DocumentFileController* m_files = nullptr;
    ScriptedPrompter* m_prompter = nullptr;
};

QTEST_MAIN(TestReactions)
#include "test_reactions.moc"
