// Never lose work (autosave.h): the recovery file follows unsaved changes and goes with them, a later start
// offers what a dead instance left (name, time, differences from the disk) and recovered work is unsaved, two
// live instances keep to their own files, a file changed on disk is noticed, and a save that cannot be made
// (a folder that cannot be written, a full disk, a vanished folder) says so and keeps the document modified
// and the old file intact. Offscreen; answers from a scripted prompter; every wait waits for its event.

#include "stewart/test/gui_support.h"

#include "stewart/io/design_file.h"
#include "stewart/model/parameters.h"
#include "stewart/widgets/document/autosave.h"
#include "stewart/widgets/document/document_file_controller.h"
#include "stewart/widgets/window/main_window.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QLockFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <csignal>
#include <sys/resource.h>

using namespace stewart;
using namespace stewart::widgets;
using namespace stewart::widgets::testing;

namespace {

//! The scripted answers, with the title of the window each question was asked over.
struct TitleRecordingPrompter : ScriptedPrompter {
    explicit TitleRecordingPrompter(const QWidget* shown) : window(shown) {}
    const QWidget* window; //!< the widget whose title is recorded
    QStringList titles;    //!< the window's title at each question, in order
    SaveChoice askToSaveChanges(QWidget* parent, const QString& name) override {
        titles << window->windowTitle();
        return ScriptedPrompter::askToSaveChanges(parent, name);
    }
    RecoveryChoice askToRecover(QWidget* parent, const QString& name, const QDateTime& savedAt,
                                const QStringList& differences) override {
        titles << window->windowTitle();
        return ScriptedPrompter::askToRecover(parent, name, savedAt, differences);
    }
};

const ParameterSpec& baseRadius() {
    return *findParameter("base_radius");
}

std::filesystem::path fsPath(const QString& path) {
    return std::filesystem::path(path.toStdU16String());
}

} // namespace

class TestAutosave : public QObject {
    Q_OBJECT
private slots:
    void init() {
        m_dir = std::make_unique<QTemporaryDir>();
        QVERIFY(m_dir->isValid());
        m_recovery = m_dir->filePath(QStringLiteral("recovery"));
        m_design = m_dir->filePath(QStringLiteral("design.stewart.json"));
        DesignFile file;
        file.design = tabletopDesign();
        QVERIFY(writeDesignFile(fsPath(m_design), file).empty());
    }

    void changesAreWrittenAndGoWhenSaved() {
        DesignDocument document;
        QVERIFY(document.open(m_design).empty());
        Autosave autosave(&document, m_recovery);
        autosave.setDelayMs(0);
        QVERIFY(autosave.isActive());
        QCOMPARE(autosave.delayMs(), 0);
        QSignalSpy written(&autosave, &Autosave::written);

        // A pose change alone is not unsaved work (the file holds no pose): nothing is scheduled.
        document.setPoseCoordinate(0, 0.01);
        QVERIFY(!autosave.isPending());

        const double radius = baseRadius().get(document.design()) * 1.1;
        QVERIFY(!document.setParameter(baseRadius(), radius));
        QVERIFY(autosave.isPending());
        QVERIFY(written.wait());
        QCOMPARE(written.last().at(0).toBool(), true);
        QVERIFY(autosave.lastWrite().isValid());

        Problems problems;
        const auto r = readRecovery(autosave.recoveryPath(), problems);
        QVERIFY2(r.has_value(), qPrintable(formatProblems(problems)));
        QCOMPARE(baseRadius().get(r->file.design), radius);
        QCOMPARE(r->pose_offset, document.poseOffset());
        QCOMPARE(r->source_path, document.filePath());
        QCOMPARE(r->display_name, QStringLiteral("design.stewart.json"));
        QCOMPARE(r->saved_at, autosave.lastWrite());
        // The live instance's file is not an orphan.
        QVERIFY(orphanedRecoveries(m_recovery, problems).empty());

        QVERIFY(document.save().empty());
        QVERIFY(!QFile::exists(autosave.recoveryPath()));
    }

    void undoBackToTheFileRemovesTheRecoveryFile() {
        DesignDocument document;
        QVERIFY(document.open(m_design).empty());
        Autosave autosave(&document, m_recovery);
        autosave.setDelayMs(0);
        QSignalSpy written(&autosave, &Autosave::written);
        QVERIFY(!document.setParameter(baseRadius(), 0.2));
        QVERIFY(written.wait());
        QVERIFY(QFile::exists(autosave.recoveryPath()));
        document.undoStack()->undo();
        QVERIFY(!document.isModified());
        QVERIFY(!QFile::exists(autosave.recoveryPath()));
    }

    void aDeadInstancesWorkIsOfferedAndRecoveredUnsaved() {
        // A "crashed" instance: its recovery file is left and its lock is gone (QLockFile removes a stale
        // lock of a dead process the same way).
        const QString orphan = leaveOrphan(0.2);

        MainWindow::Options options;
        options.use_settings = false;
        options.recovery_folder = m_recovery;
        MainWindow window(options);
        auto prompter = std::make_unique<ScriptedPrompter>();
        ScriptedPrompter* answers = prompter.get();
        window.setPrompter(std::move(prompter));
        QVERIFY(window.autosave() != nullptr);

        answers->recovery_choice = Prompter::RecoveryChoice::Later;
        QVERIFY(!window.files()->offerRecovery());
        QCOMPARE(answers->recovery_questions.size(), 1);
        QVERIFY(QFile::exists(orphan));
        const QString question = answers->recovery_questions.front();
        QVERIFY2(question.startsWith(QStringLiteral("design.stewart.json\n")), qPrintable(question));
        QVERIFY2(question.contains(QStringLiteral("geometry.base_radius: ")) &&
                     question.contains(QStringLiteral("on disk, 200 mm recovered")),
                 qPrintable(question));

        answers->recovery_choice = Prompter::RecoveryChoice::Recover;
        QSignalSpy written(window.autosave(), &Autosave::written);
        QVERIFY(window.files()->offerRecovery());
        QCOMPARE(baseRadius().get(window.document()->design()), 0.2);
        QCOMPARE(window.document()->filePath(), QFileInfo(m_design).absoluteFilePath());
        QVERIFY(window.document()->isModified());
        QVERIFY(window.isWindowModified());
        QCOMPARE(window.document()->poseOffset().x, 0.005);
        // This instance's own copy is written, then the dead instance's file goes.
        QVERIFY(written.wait());
        QTRY_VERIFY(!QFile::exists(orphan));
        QVERIFY(QFile::exists(window.autosave()->recoveryPath()));
    }

    // The start with FILE on the command line and work left by a crash (application.cpp: openAtStart):
    // recovered work is what the user is left with, no "save the changes?" question comes between the
    // recovery and FILE, and the window's title names the open document at every question.
    void recoveryAtStartAsksNothingMoreAndKeepsTheTitle() {
        const ParameterSpec& mass = *findParameter("payload_mass");
        const QString other = m_dir->filePath(QStringLiteral("other.stewart.json"));
        QVERIFY(QFile::copy(m_design, other));
        // FILE is the recovered document's own file (a restart with the same file), then another one.
        for (const QString& file : {m_design, other}) {
            const QString orphan = leaveOrphanOf(m_design, mass, 7.5);
            QVERIFY(QFile::exists(orphan));
            DesignDocument document;
            document.reset(tabletopDesignFile()); // the start-up document, as the application makes it
            QWidget window;
            DocumentFileController files(&document, &window,
                                         {.use_settings = false, .recovery_folder = m_recovery});
            auto prompter = std::make_unique<TitleRecordingPrompter>(&window);
            TitleRecordingPrompter* answers = prompter.get();
            answers->recovery_choice = Prompter::RecoveryChoice::Recover;
            answers->save_choice = Prompter::SaveChoice::Discard;
            files.setPrompter(std::move(prompter));

            QVERIFY(files.openAtStart(file));
            QCOMPARE(answers->recovery_questions.size(), 1);
            QVERIFY2(answers->recovery_questions.front().contains(
                         QStringLiteral("payload.mass: 5 kg on disk, 7.5 kg recovered")),
                     qPrintable(answers->recovery_questions.front()));
            QCOMPARE(answers->save_questions, 0);
            QVERIFY2(answers->problems.isEmpty(), qPrintable(answers->problems.join(QLatin1Char('\n'))));
            // The recovered document is the one open: its mass, its file, unsaved.
            QCOMPARE(document.design().payload.mass, 7.5);
            QCOMPARE(document.filePath(), QFileInfo(m_design).absoluteFilePath());
            QVERIFY(document.isModified());
            QVERIFY(window.isWindowModified());
            QCOMPARE(window.windowTitle(), files.title());
            QVERIFY2(window.windowTitle().startsWith(QStringLiteral("design.stewart.json[*] — ")),
                     qPrintable(window.windowTitle()));
            // While the recovery question was up the title named the file opened from the command line.
            QCOMPARE(answers->titles.size(), 1);
            QVERIFY2(
                answers->titles.front().startsWith(QFileInfo(file).fileName() + QStringLiteral("[*] — ")),
                qPrintable(answers->titles.front()));
            QTRY_VERIFY(!QFile::exists(orphan)); // this instance's own copy replaced it
        }
    }

    void discardedRecoveryIsRemoved() {
        const QString orphan = leaveOrphan(0.21);
        MainWindow::Options options;
        options.use_settings = false;
        options.recovery_folder = m_recovery;
        MainWindow window(options);
        auto prompter = std::make_unique<ScriptedPrompter>();
        prompter->recovery_choice = Prompter::RecoveryChoice::Discard;
        window.setPrompter(std::move(prompter));
        QVERIFY(!window.files()->offerRecovery());
        QVERIFY(!QFile::exists(orphan));
        QVERIFY(!window.document()->isModified());
    }

    void twoLiveInstancesKeepToTheirOwnFiles() {
        DesignDocument first, second;
        QVERIFY(first.open(m_design).empty());
        QVERIFY(second.open(m_design).empty());
        Autosave a(&first, m_recovery), b(&second, m_recovery);
        a.setDelayMs(0);
        b.setDelayMs(0);
        QVERIFY(a.recoveryPath() != b.recoveryPath());
        QSignalSpy wa(&a, &Autosave::written), wb(&b, &Autosave::written);
        QVERIFY(!first.setParameter(baseRadius(), 0.2));
        QVERIFY(!second.setParameter(baseRadius(), 0.22));
        QVERIFY(wa.count() == 1 || wa.wait());
        QVERIFY(wb.count() == 1 || wb.wait());
        Problems problems;
        QCOMPARE(baseRadius().get(readRecovery(a.recoveryPath(), problems)->file.design), 0.2);
        QCOMPARE(baseRadius().get(readRecovery(b.recoveryPath(), problems)->file.design), 0.22);
        // Neither is offered while both run: their locks are held.
        QVERIFY(orphanedRecoveries(m_recovery, problems).empty());
    }

    void aFileChangedOnDiskIsNoticed() {
        MainWindow::Options options;
        options.use_settings = false;
        MainWindow window(options);
        auto prompter = std::make_unique<ScriptedPrompter>();
        ScriptedPrompter* answers = prompter.get();
        window.setPrompter(std::move(prompter));
        QVERIFY(window.files()->openFile(m_design, false));

        // Our own save is not a change by another program.
        QVERIFY(!window.document()->setParameter(baseRadius(), 0.19));
        QVERIFY(window.files()->save());
        window.files()->checkFileOnDisk();
        QCOMPARE(answers->reload_questions, 0);

        // Another program writes the file: keep ours — nothing reloaded, the window's version now unsaved.
        DesignFile other;
        other.design = tabletopDesign();
        other.design.name = "changed elsewhere";
        QVERIFY(writeDesignFile(fsPath(m_design), other).empty());
        QTRY_COMPARE(answers->reload_questions, 1);
        QCOMPARE(baseRadius().get(window.document()->design()), 0.19);
        QVERIFY(window.document()->isModified());

        // Again, and reload this time: the file's design, unmodified.
        answers->reload_answer = true;
        other.design.name = "changed again";
        QVERIFY(writeDesignFile(fsPath(m_design), other).empty());
        QTRY_COMPARE(answers->reload_questions, 2);
        QCOMPARE(window.document()->design().name, std::string("changed again"));
        QVERIFY(!window.document()->isModified());
    }

    void aSaveThatCannotBeMadeKeepsEverything() {
        MainWindow::Options options;
        options.use_settings = false;
        MainWindow window(options);
        auto prompter = std::make_unique<ScriptedPrompter>();
        ScriptedPrompter* answers = prompter.get();
        window.setPrompter(std::move(prompter));
        QVERIFY(window.files()->openFile(m_design, false));
        const QByteArray before = readText(m_design);
        QVERIFY(!window.document()->setParameter(baseRadius(), 0.18));

        // A full disk: RLIMIT_FSIZE caps every file this process writes (root too); SIGXFSZ ignored.
        struct rlimit saved {};
        QVERIFY(getrlimit(RLIMIT_FSIZE, &saved) == 0);
        auto* previous = std::signal(SIGXFSZ, SIG_IGN);
        struct rlimit small = saved;
        small.rlim_cur = 64;
        QVERIFY(setrlimit(RLIMIT_FSIZE, &small) == 0);
        const bool saved_full = window.files()->save();
        setrlimit(RLIMIT_FSIZE, &saved);
        std::signal(SIGXFSZ, previous);
        QVERIFY(!saved_full);
        QCOMPARE(readText(m_design), before);
        QVERIFY(window.document()->isModified());
        QCOMPARE(answers->problems.size(), 1);
        QVERIFY2(answers->problems.last().contains(QStringLiteral("still unsaved")),
                 qPrintable(answers->problems.last()));

        // A folder no one can write, not even root (/proc), through Save As.
        answers->save_answer = QStringLiteral("/proc/stewart-no-such/design.stewart.json");
        QVERIFY(!window.files()->saveAs());
        QCOMPARE(answers->problems.size(), 2);
        QVERIFY2(answers->problems.last().contains(answers->save_answer),
                 qPrintable(answers->problems.last()));
        QCOMPARE(window.document()->filePath(), QFileInfo(m_design).absoluteFilePath());
        QVERIFY(window.document()->isModified());

        // The file's folder vanished.
        QDir sub(m_dir->filePath(QStringLiteral("sub")));
        QVERIFY(QDir().mkpath(sub.path()));
        const QString inSub = sub.filePath(QStringLiteral("moved.stewart.json"));
        QVERIFY(QFile::copy(m_design, inSub));
        QVERIFY(window.files()->openFile(inSub, false));
        QVERIFY(!window.document()->setParameter(baseRadius(), 0.17));
        QVERIFY(sub.removeRecursively());
        QVERIFY(!window.files()->save());
        QVERIFY(window.document()->isModified());
        QVERIFY2(answers->problems.last().contains(inSub), qPrintable(answers->problems.last()));
    }

    void theRecoveryHoldsWhatSaveWrites() {
        // The recovery file's "design" is the design file as Save writes it — the file's unknown keys kept in
        // their places, the edits applied, a general design's joints — the same bytes once printed the way
        // Save prints, and read back (readRecovery) it writes those bytes again.
        const QString extras = m_dir->filePath(QStringLiteral("extras.stewart.json"));
        QVERIFY(QFile::copy(
            QStringLiteral(STEWART_SOURCE_DIR "/tests/data/designs/symmetric-extras.stewart.json"), extras));
        DesignDocument document;
        QVERIFY(document.open(extras).empty());
        Autosave autosave(&document, m_recovery);
        autosave.setDelayMs(60 * 60 * 1000); // only saveNow writes
        QSignalSpy written(&autosave, &Autosave::written);
        QVERIFY(!document.setParameter(baseRadius(), 0.29));
        document.setName(QStringLiteral("Überarbeitet — 2 µm"));
        document.setGeometryKind(GeometryKind::General);
        const Problems moved = document.setJointCoordinate(JointSide::Base, 2, 2, 0.004);
        QVERIFY2(moved.empty(), qPrintable(formatProblems(moved)));
        autosave.saveNow();
        QVERIFY(written.wait());
        QCOMPARE(written.last().at(0).toBool(), true);
        const QByteArray recovery = readText(autosave.recoveryPath());
        Problems problems;
        const auto r = readRecovery(autosave.recoveryPath(), problems);
        QVERIFY2(r.has_value(), qPrintable(formatProblems(problems)));

        QVERIFY(document.save().empty());
        const QByteArray saved = readText(extras);
        QVERIFY(saved.contains("\"x_vendor_limit\"") &&
                saved.contains("\"base_joints\"")); // not two empty texts
        const auto root = nlohmann::ordered_json::parse(recovery.begin(), recovery.end());
        QCOMPARE(QByteArray::fromStdString(root["design"].dump(2) + "\n"), saved);
        QCOMPARE(QByteArray::fromStdString(serializeDesign(r->file)), saved);
    }

    void theRecoveryIsTheDocumentWhenTheAutosaveWasTaken() {
        // The text is made on the worker from a snapshot taken by saveNow: edits made after it (the design,
        // its name, the pose) are not in that write, however the two threads interleave.
        DesignDocument document;
        QVERIFY(document.open(m_design).empty());
        Autosave autosave(&document, m_recovery);
        autosave.setDelayMs(60 * 60 * 1000);
        QSignalSpy written(&autosave, &Autosave::written);
        QVERIFY(!document.setParameter(baseRadius(), 0.2));
        document.setPoseCoordinate(1, 0.003);
        const std::string expected = serializeDesign(document.designFile());
        const Pose expectedPose = document.poseOffset();
        autosave.saveNow();
        QVERIFY(!document.setParameter(baseRadius(), 0.23));
        document.setName(QStringLiteral("changed after the autosave"));
        document.setPoseCoordinate(1, -0.004);
        QVERIFY(written.wait());
        QCOMPARE(written.count(), 1);
        Problems problems;
        const auto r = readRecovery(autosave.recoveryPath(), problems);
        QVERIFY2(r.has_value(), qPrintable(formatProblems(problems)));
        QCOMPARE(serializeDesign(r->file), expected);
        QCOMPARE(r->pose_offset, expectedPose);
    }

    void recoveryTextCostOnTheGuiThread() {
        // What the GUI thread pays per autosave: taking the snapshot (the text is made and written on the
        // worker). Reported, not asserted (speed belongs to the benchmarks).
        DesignDocument document;
        QVERIFY(document.open(m_design).empty());
        Autosave autosave(&document, m_recovery);
        autosave.setDelayMs(60 * 60 * 1000);
        QVERIFY(!document.setParameter(baseRadius(), 0.2));
        QSignalSpy written(&autosave, &Autosave::written);
        constexpr int kWrites = 200;
        QElapsedTimer clock;
        clock.start();
        for (int i = 0; i < kWrites; ++i)
            autosave.saveNow();
        const double us = static_cast<double>(clock.nsecsElapsed()) / 1e3 / kWrites;
        QVERIFY(written.wait());
        qInfo("autosave: %.1f us on the GUI thread per write (snapshot taken; text made and written on the "
              "worker)",
              us);
    }

private:
    //! A recovery file as a dead instance leaves it: `radius` [m] and a pose offset x = 5 mm on m_design.
    QString leaveOrphan(double radius) { return leaveOrphanOf(m_design, baseRadius(), radius); }

    //! A dead instance's recovery file of `design` with `spec` set to `value`.
    QString leaveOrphanOf(const QString& design, const ParameterSpec& spec, double value) {
        DesignDocument document;
        if (!document.open(design).empty())
            return {};
        QString kept;
        {
            Autosave autosave(&document, m_recovery);
            autosave.setDelayMs(0);
            QSignalSpy written(&autosave, &Autosave::written);
            document.setPoseCoordinate(0, 0.005);
            document.setParameter(spec, value);
            if (!written.wait())
                return {};
            kept = QDir(m_recovery).filePath(QStringLiteral("dead-instance.recovery.json"));
            QFile::copy(autosave.recoveryPath(), kept);
        } // a normal end removes its own file and lock; the copy stays, its owner gone
        return kept;
    }

    std::unique_ptr<QTemporaryDir> m_dir;
    QString m_recovery;
    QString m_design;
};

QTEST_MAIN(TestAutosave)
#include "test_autosave.moc"
