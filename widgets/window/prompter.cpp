#include "stewart/widgets/prompter.h"

#include <QFileDialog>
#include <QMessageBox>
#include <QObject>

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

    QString fileToSave(QWidget* parent, const QString& suggestion) override {
        QString path = QFileDialog::getSaveFileName(parent, QObject::tr("Save design as"), suggestion,
                                                    designFileFilter());
        if (!path.isEmpty() && !path.endsWith(QStringLiteral(".json")))
            path += QStringLiteral(".stewart.json");
        return path;
    }

    void showProblems(QWidget* parent, const QString& summary, const QString& details) override {
        QMessageBox box(QMessageBox::Warning, QObject::tr("Stewart Designer"), summary, QMessageBox::Ok,
                        parent);
        box.setInformativeText(details);
        box.exec();
    }
};

} // namespace

std::unique_ptr<Prompter> makeDialogPrompter() {
    return std::make_unique<DialogPrompter>();
}

QString designFileFilter() {
    return QObject::tr("Stewart designs (*.stewart.json);;JSON files (*.json);;All files (*)");
}

} // namespace stewart::widgets
