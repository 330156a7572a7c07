#include "stewart/widgets/document/prompter.h"

#include "stewart/widgets/document/save_file_name.h"

#include <QFileDialog>
#include <QLocale>
#include <QMessageBox>
#include <QObject>
#include <QPushButton>

namespace stewart::widgets {

namespace {

class DialogPrompter : public Prompter {
public:
    SaveChoice askToSaveChanges(QWidget* parent, const QString& documentName) override {
        QMessageBox box(QMessageBox::Warning, QObject::tr("Unsaved changes"),
                        QObject::tr("The design “%1” has changes that are not saved.").arg(documentName),
                        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, parent);
        box.setInformativeText(QObject::tr("Save them before going on?"));
        box.setDefaultButton(QMessageBox::Save);
        switch (box.exec()) {
        case QMessageBox::Save:
            return SaveChoice::Save;
        case QMessageBox::Discard:
            return SaveChoice::Discard;
        default:
            return SaveChoice::Cancel;
        }
    }

    bool confirmRevert(QWidget* parent, const QString& documentName) override {
        return QMessageBox::question(
                   parent, QObject::tr("Revert"),
                   QObject::tr("Discard every change to “%1” and read the file again?").arg(documentName),
                   QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel) == QMessageBox::Discard;
    }

    QString fileToOpen(QWidget* parent, const QString& folder) override {
        return QFileDialog::getOpenFileName(parent, QObject::tr("Open design"), folder, designFileFilter());
    }

    QString reportFileToSave(QWidget* parent, const QString& suggestion) override {
        return askSaveFileName(parent, QObject::tr("Export report"), suggestion,
                               QObject::tr("HTML report (*.html);;PDF report (*.pdf)"));
    }

    QString fileToSave(QWidget* parent, const QString& suggestion) override {
        return askSaveFileName(parent, QObject::tr("Save design as"), suggestion, designFileFilter());
    }

    RecoveryChoice askToRecover(QWidget* parent, const QString& documentName, const QDateTime& savedAt,
                                const QStringList& differences) override {
        QMessageBox box(QMessageBox::Warning, QObject::tr("Recover unsaved work"),
                        QObject::tr("“%1” has changes that were not saved when Stewart Designer last ended; "
                                    "they were autosaved at %2.")
                            .arg(documentName, QLocale().toString(savedAt, QLocale::LongFormat)),
                        QMessageBox::NoButton, parent);
        box.setInformativeText(
            QObject::tr("Recover them (they stay unsaved until you save), discard them, or "
                        "decide at the next start?"));
        box.setDetailedText(differences.isEmpty() ? QObject::tr("The design is the same as the file on disk.")
                                                  : QObject::tr("Differences from the file on disk:\n") +
                                                        differences.join('\n'));
        QPushButton* recover = box.addButton(QObject::tr("Recover"), QMessageBox::AcceptRole);
        QPushButton* discard = box.addButton(QObject::tr("Discard"), QMessageBox::DestructiveRole);
        box.addButton(QObject::tr("Later"), QMessageBox::RejectRole);
        box.setDefaultButton(recover);
        box.exec();
        if (box.clickedButton() == recover)
            return RecoveryChoice::Recover;
        if (box.clickedButton() == discard)
            return RecoveryChoice::Discard;
        return RecoveryChoice::Later;
    }

    bool askToReloadChangedFile(QWidget* parent, const QString& documentName, bool modified) override {
        QMessageBox box(QMessageBox::Warning, QObject::tr("File changed on disk"),
                        QObject::tr("“%1” was changed by another program.").arg(documentName),
                        QMessageBox::NoButton, parent);
        box.setInformativeText(modified ? QObject::tr("Reload it and lose your unsaved changes, or keep your "
                                                      "version (saving it will replace the file)?")
                                        : QObject::tr("Reload it, or keep the version shown (saving it will "
                                                      "replace the file)?"));
        QPushButton* reload = box.addButton(QObject::tr("Reload"), QMessageBox::DestructiveRole);
        QPushButton* keep = box.addButton(QObject::tr("Keep mine"), QMessageBox::RejectRole);
        box.setDefaultButton(keep);
        box.exec();
        return box.clickedButton() == reload;
    }

    void showProblems(QWidget* parent, const QString& summary, const QString& details) override {
        QMessageBox box(QMessageBox::Warning, QObject::tr("Stewart Designer"), summary, QMessageBox::Ok,
                        parent);
        box.setInformativeText(details);
        box.exec();
    }
};

} // namespace

QString Prompter::reportFileToSave(QWidget*, const QString&) {
    return {};
}

QString Prompter::fileToExport(QWidget* parent, const QString& title, const QString& suggestion,
                               const QString& filter) {
    return askSaveFileName(parent, title, suggestion, filter);
}

std::unique_ptr<Prompter> makeDialogPrompter() {
    return std::make_unique<DialogPrompter>();
}

QString designFileFilter() {
    return QObject::tr("Stewart designs (*.stewart.json);;JSON files (*.json);;All files (*)");
}

} // namespace stewart::widgets
