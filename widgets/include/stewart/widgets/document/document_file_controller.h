#pragma once
//! The design document's life as a file: new (blank or from a shipped template), open, save, save as,
//! revert, the recent-files list, the file watched on disk (reload or keep), the recovery offer at start
//! (over Autosave) and the "save the changes?" question before any of them discards work. It also keeps the
//! window title ("name[*] — design name — Stewart Designer") of the window it is given.
//!
//! It asks every question through its Prompter (tests install one that answers without a modal dialog) and
//! says what happened through `statusMessage`, so it is tested without a MainWindow.

#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/document/prompter.h"

#include <QByteArray>
#include <QObject>
#include <QStringList>

#include <memory>

class QFileSystemWatcher;
class QWidget;

namespace stewart::widgets {

class Autosave;

class DocumentFileController : public QObject {
    Q_OBJECT
public:
    struct Options {
        //! Remember the recent files and the last folder in QSettings (and read them at construction).
        bool use_settings = true;
        //! Autosave unsaved work into this folder and offer what is left there (offerRecovery); empty: none.
        QString recovery_folder;
    };
    //! Most recent files remembered.
    static constexpr int kMaxRecentFiles = 8;

    //! Files of `document`; `window` is the parent of every question and the widget whose title is kept.
    DocumentFileController(DesignDocument* document, QWidget* window, Options options,
                           QObject* parent = nullptr);
    ~DocumentFileController() override;

    [[nodiscard]] DesignDocument* document() const { return m_document; }
    //! The parent of every question (the main window).
    [[nodiscard]] QWidget* window() const { return m_window; }
    //! Replace how questions are asked (null is ignored).
    void setPrompter(std::unique_ptr<Prompter> prompter);
    [[nodiscard]] Prompter* prompter() const { return m_prompter.get(); }
    //! The autosave of the document, or nullptr when Options::recovery_folder is empty.
    [[nodiscard]] Autosave* autosave() const { return m_autosave; }
    //! The files opened or saved, most recent first (at most kMaxRecentFiles).
    [[nodiscard]] QStringList recentFiles() const { return m_recentFiles; }
    //! The unknown-key warnings of the last file opened, one per line ("payload.mas: unknown key, ..."), or
    //! empty.
    [[nodiscard]] QString lastWarnings() const { return m_lastWarnings; }
    //! The folder a file dialog starts in: the last one opened or saved, then the document's, then home.
    [[nodiscard]] QString startFolder() const;
    //! The window title for the document as it is now ("[*]" where the modified mark goes).
    [[nodiscard]] QString title() const;
    //! Show `summary` in the status bar and `problems` (one per line) through the prompter.
    void reportProblems(const QString& summary, const Problems& problems);

public slots:
    //! A blank symmetric design (every parameter at the table's default), after asking about changes.
    void newDocument();
    //! A new, unsaved document from the shipped example `fileName`. True when it was opened.
    bool newFromTemplate(const QString& fileName);
    //! Ask for a file and open it.
    void open();
    //! Open `path` (after asking about unsaved changes when `ask`); on problems the current document is left
    //! as it was and the problems are shown, naming the file. A shipped example opens as a template (no
    //! path: Save asks where). True when the file was opened.
    bool openFile(const QString& path, bool ask = true);
    bool save();
    bool saveAs();
    //! Discard the changes (after confirming) and read the file again.
    void revert();
    void clearRecentFiles();
    //! Unsaved changes: ask whether to save them. True when it is fine to go on.
    bool maybeSave();
    //! Offer the work other instances left unsaved in the recovery folder (a crash, a kill), one question
    //! each with its name, time and differences from the file on disk; stops at the first one recovered
    //! (the window holds one document: the others are offered at the next start). Recovered work replaces
    //! the document (after asking about its unsaved changes, if it has any). True when one was.
    bool offerRecovery();
    //! The start of an interactive session: `file` (empty: none) opened first, without a question (the
    //! document is the unmodified start-up one), then offerRecovery. Work recovered then replaces the
    //! file's unmodified document, so no "save the changes?" question comes between them, the window's
    //! title names the document that is open at every question, and the user is left with what was
    //! recovered. A file that cannot be opened is reported and the recovery is still offered. True when
    //! work was recovered.
    bool openAtStart(const QString& file);
    //! The open file changed on disk (the watcher calls this): when its bytes differ from what was last
    //! read or written, ask to reload it or keep the window's version (then marked modified).
    void checkFileOnDisk();

signals:
    //! A sentence for the status bar, shown for `timeoutMs` (0: until replaced).
    void statusMessage(const QString& text, int timeoutMs);
    void recentFilesChanged(const QStringList& files);

private:
    void addRecentFile(const QString& path);
    //! Watch the document's file and remember its bytes as they are now.
    void watchFile();
    void updateTitle();
    //! After a successful open of `path`: the unknown-key warnings, template handling, the recent list.
    void afterOpen(const QString& path);
    void reloadChangedFile();

    DesignDocument* m_document;
    QWidget* m_window;
    Options m_options;
    std::unique_ptr<Prompter> m_prompter;
    Autosave* m_autosave = nullptr;
    QFileSystemWatcher* m_watcher = nullptr;
    QByteArray m_diskBytes; //!< the file's bytes as last read, written or seen
    bool m_askingAboutDisk = false;
    QStringList m_recentFiles;
    QString m_lastWarnings;
};

//! A blank symmetric design: every parameter at the parameter table's default (File > New).
DesignFile blankDesignFile();

} // namespace stewart::widgets
