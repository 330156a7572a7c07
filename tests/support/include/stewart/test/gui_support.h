#pragma once
//! Helpers shared by the GUI and render tests (library stewart_gui_test_support): a prompter that answers
//! from a script (no modal dialog ever blocks), settings kept in a temporary folder, showing a widget and
//! waiting until it is exposed, and the one named idle period for tests that prove nothing happens.

#include "stewart/widgets/document/prompter.h"

#include <QCoreApplication>
#include <QFile>
#include <QSettings>
#include <QSize>
#include <QStringList>
#include <QTemporaryDir>
#include <QWidget>

namespace stewart::widgets::testing {

struct ScriptedPrompter : Prompter {
    SaveChoice save_choice = SaveChoice::Cancel;
    bool revert_answer = true;
    QString open_answer;
    QString save_answer;
    int save_questions = 0;
    int revert_questions = 0;
    QStringList problems; //!< summary + "\n" + details of every report
    RecoveryChoice recovery_choice = RecoveryChoice::Later;
    bool reload_answer = false;
    QStringList recovery_questions; //!< name + "\n" + time + "\n" + differences, one entry per question
    int reload_questions = 0;

    SaveChoice askToSaveChanges(QWidget*, const QString&) override {
        ++save_questions;
        return save_choice;
    }
    bool confirmRevert(QWidget*, const QString&) override {
        ++revert_questions;
        return revert_answer;
    }
    QString asked_folder; //!< the folder or suggestion of the last file question
    int save_as_questions = 0;
    QString fileToOpen(QWidget*, const QString& folder) override {
        asked_folder = folder;
        return open_answer;
    }
    QString fileToSave(QWidget*, const QString& suggestion) override {
        asked_folder = suggestion;
        ++save_as_questions;
        return save_answer;
    }
    QString report_answer; //!< File > Export report's path (empty: cancel)
    QString reportFileToSave(QWidget*, const QString& suggestion) override {
        asked_folder = suggestion;
        return report_answer;
    }
    RecoveryChoice askToRecover(QWidget*, const QString& name, const QDateTime& savedAt,
                                const QStringList& differences) override {
        recovery_questions << name + QLatin1Char('\n') + savedAt.toString(Qt::ISODateWithMs) +
                                  QLatin1Char('\n') + differences.join(QLatin1Char('\n'));
        return recovery_choice;
    }
    bool askToReloadChangedFile(QWidget*, const QString&, bool) override {
        ++reload_questions;
        return reload_answer;
    }
    void showProblems(QWidget*, const QString& summary, const QString& details) override {
        problems << summary + QLatin1Char('\n') + details;
    }
    QString export_answer; //!< File > Export's answer (empty = cancel); never a dialog
    QString export_suggestion;
    QString fileToExport(QWidget*, const QString&, const QString& suggestion, const QString&) override {
        export_suggestion = suggestion;
        return export_answer;
    }
};

//! Keep QSettings of this test process in `dir`.
inline void useTemporarySettings(const QTemporaryDir& dir) {
    QCoreApplication::setOrganizationName(QStringLiteral("StewartDesignerTests"));
    QCoreApplication::setApplicationName(QStringLiteral("gui-tests"));
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.path());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir.path());
    QSettings().clear();
}

inline bool writeText(const QString& path, const QByteArray& text) {
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return false;
    return file.write(text) == text.size();
}

inline QByteArray readText(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

//! Resize `widget` to `size` (unless empty), show it and wait until its window is exposed (false if not).
bool showExposed(QWidget& widget, QSize size = {});

//! How long a test lets the event loop run to show that something does *not* happen (no computation
//! while hidden, no recomputation for a change the result does not depend on) [ms]. There is no condition
//! to wait for there; every other wait in the tests waits for its condition.
inline constexpr int kIdlePeriodMs = 50;

//! How long a test waits for the event it expects before calling it a hang [ms]. Long, because the sanitizer
//! builds run ten to twenty times slower than the release build; a wait returns as soon as its condition
//! holds, so this never slows a passing test.
inline constexpr int kHangDeadlineMs = 600000;

//! Run the event loop for kIdlePeriodMs: the idle period of a test that proves nothing happens.
void runIdlePeriod();

} // namespace stewart::widgets::testing
