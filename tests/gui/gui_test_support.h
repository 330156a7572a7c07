#pragma once
// Helpers shared by the GUI tests: a prompter that answers from a script (no modal dialog ever blocks), and
// settings kept in a temporary folder.

#include "stewart/widgets/prompter.h"

#include <QCoreApplication>
#include <QFile>
#include <QSettings>
#include <QStringList>
#include <QTemporaryDir>

namespace stewart::widgets::testing {

struct ScriptedPrompter : Prompter {
    SaveChoice save_choice = SaveChoice::Cancel;
    bool revert_answer = true;
    QString open_answer;
    QString save_answer;
    int save_questions = 0;
    int revert_questions = 0;
    QStringList problems; //!< summary + "\n" + details of every report

    SaveChoice askToSaveChanges(QWidget*, const QString&) override {
        ++save_questions;
        return save_choice;
    }
    bool confirmRevert(QWidget*, const QString&) override {
        ++revert_questions;
        return revert_answer;
    }
    QString fileToOpen(QWidget*, const QString&) override { return open_answer; }
    QString fileToSave(QWidget*, const QString&) override { return save_answer; }
    void showProblems(QWidget*, const QString& summary, const QString& details) override {
        problems << summary + QLatin1Char('\n') + details;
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

} // namespace stewart::widgets::testing
