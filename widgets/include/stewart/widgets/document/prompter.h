#pragma once
//! Every question the main window asks the user goes through a Prompter, so tests can answer without a modal
//! dialog: the application uses `DialogPrompter`, tests install their own.

#include <QDateTime>
#include <QString>
#include <QStringList>

#include <memory>

class QWidget;

namespace stewart::widgets {

class Prompter {
public:
    enum class SaveChoice { Save, Discard, Cancel };
    enum class RecoveryChoice {
        Recover, //!< open the recovered work (marked unsaved)
        Discard, //!< delete the recovery file
        Later,   //!< keep the recovery file and ask again at the next start
    };

    virtual ~Prompter() = default;
    //! Unsaved changes to `documentName` would be lost: save them, discard them, or cancel?
    virtual SaveChoice askToSaveChanges(QWidget* parent, const QString& documentName) = 0;
    //! Discard the changes and re-read the file?
    virtual bool confirmRevert(QWidget* parent, const QString& documentName) = 0;
    //! A design file to open, or empty to cancel. `folder` is where to start.
    virtual QString fileToOpen(QWidget* parent, const QString& folder) = 0;
    //! Where to save, or empty to cancel. `suggestion` is a path to start from.
    virtual QString fileToSave(QWidget* parent, const QString& suggestion) = 0;
    //! Work on `documentName` autosaved at `savedAt` was not saved before the program ended: recover it?
    //! `differences` says what differs from the file on disk (one line each).
    virtual RecoveryChoice askToRecover(QWidget* parent, const QString& documentName,
                                        const QDateTime& savedAt, const QStringList& differences) = 0;
    //! The open file `documentName` was changed on disk by another program: reload it (true; unsaved changes
    //! are lost, `modified` says whether there are any) or keep the version in the window (false)?
    virtual bool askToReloadChangedFile(QWidget* parent, const QString& documentName, bool modified) = 0;
    //! Tell the user that something failed: `summary` one sentence, `details` one problem per line.
    virtual void showProblems(QWidget* parent, const QString& summary, const QString& details) = 0;
    //! Where to write the design report (File > Export report): a path ending in .html or .pdf, or empty to
    //! cancel. `suggestion` is a path to start from. The default cancels (prompters of tests that do not
    //! export).
    virtual QString reportFileToSave(QWidget* parent, const QString& suggestion);
    //! Where to write an export (File > Export), or empty to cancel; `filter` as QFileDialog's. The default
    //! is the save dialog (askSaveFileName: a name without an extension gets the chosen filter's), which asks
    //! before replacing an existing file.
    virtual QString fileToExport(QWidget* parent, const QString& title, const QString& suggestion,
                                 const QString& filter);
};

//! The prompter of the application: message boxes and file dialogs.
std::unique_ptr<Prompter> makeDialogPrompter();

//! File dialog filter for design files.
QString designFileFilter();

} // namespace stewart::widgets
