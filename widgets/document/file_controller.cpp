#include "stewart/widgets/document/document_file_controller.h"

#include "stewart/widgets/document/autosave.h"

#include "stewart/io/unknown_keys.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFileSystemWatcher>
#include <QLocale>
#include <QSettings>
#include <QWidget>

#include <filesystem>
#include <memory>

namespace stewart::widgets {

namespace {

//! True when `path` is one of the example designs shipped with the program (opened as templates: Save
//! never writes over them).
bool isShippedDesign(const QString& path) {
    const QFileInfo info(path);
    const QString shipped = findShippedDesign(info.fileName());
    return !shipped.isEmpty() && shipped == info.canonicalFilePath();
}

//! What recovery file `r` differs in from the file it was autosaved from (one line each).
QStringList recoveryDifferences(const Recovery& r) {
    if (r.source_path.isEmpty())
        return {DocumentFileController::tr("never saved to a file")};
    const Result<DesignFile> disk = readDesignFile(std::filesystem::path(r.source_path.toStdU16String()));
    if (!disk.ok())
        return {DocumentFileController::tr("the file %1 cannot be read now").arg(r.source_path)};
    return describeDifferences(r.file.design, disk.value->design);
}

} // namespace

DesignFile blankDesignFile() {
    DesignFile file;
    for (const ParameterSpec& spec : designParameters())
        spec.set(file.design, spec.default_value);
    file.design.kind = GeometryKind::Symmetric;
    file.design.name = "Untitled design";
    file.design.updateJoints();
    return file;
}

DocumentFileController::DocumentFileController(DesignDocument* document, QWidget* window, Options options,
                                               QObject* parent)
    : QObject(parent), m_document(document), m_window(window), m_options(std::move(options)),
      m_prompter(makeDialogPrompter()) {
    if (!m_options.recovery_folder.isEmpty())
        m_autosave = new Autosave(m_document, m_options.recovery_folder, this);
    m_watcher = new QFileSystemWatcher(this);
    connect(m_watcher, &QFileSystemWatcher::fileChanged, this, &DocumentFileController::checkFileOnDisk);
    connect(m_document, &DesignDocument::documentReplaced, this, &DocumentFileController::watchFile);
    connect(m_document, &DesignDocument::filePathChanged, this, &DocumentFileController::watchFile);
    // The design's name is part of the title.
    connect(m_document, &DesignDocument::designChanged, this, &DocumentFileController::updateTitle);
    connect(m_document, &DesignDocument::documentReplaced, this, &DocumentFileController::updateTitle);
    connect(m_document, &DesignDocument::filePathChanged, this, &DocumentFileController::updateTitle);
    connect(m_document, &DesignDocument::modifiedChanged, this, &DocumentFileController::updateTitle);
    if (m_options.use_settings)
        m_recentFiles = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    updateTitle();
}

DocumentFileController::~DocumentFileController() {
    // The document may outlive this object (it is the window's child): what it emits while it goes must not
    // reach these handlers.
    disconnect(m_document, nullptr, this, nullptr);
    disconnect(m_watcher, nullptr, this, nullptr);
}

void DocumentFileController::setPrompter(std::unique_ptr<Prompter> prompter) {
    if (prompter)
        m_prompter = std::move(prompter);
}

QString DocumentFileController::title() const {
    return tr("%1[*] — %2 — Stewart Designer")
        .arg(m_document->displayName(), QString::fromStdString(m_document->design().name));
}

void DocumentFileController::updateTitle() {
    if (m_window == nullptr)
        return;
    m_window->setWindowTitle(title());
    m_window->setWindowModified(m_document->isModified());
    m_window->setWindowFilePath(m_document->filePath());
}

void DocumentFileController::reportProblems(const QString& summary, const Problems& problems) {
    emit statusMessage(summary, 10000);
    m_prompter->showProblems(m_window, summary, formatProblems(problems));
}

bool DocumentFileController::maybeSave() {
    if (!m_document->isModified())
        return true;
    switch (m_prompter->askToSaveChanges(m_window, m_document->displayName())) {
    case Prompter::SaveChoice::Save:
        return save();
    case Prompter::SaveChoice::Discard:
        return true;
    case Prompter::SaveChoice::Cancel:
        return false;
    }
    return false;
}

void DocumentFileController::newDocument() {
    if (!maybeSave())
        return;
    m_document->reset(blankDesignFile());
    emit statusMessage(tr("New blank symmetric design"), 5000);
}

bool DocumentFileController::newFromTemplate(const QString& fileName) {
    if (!maybeSave())
        return false;
    const QString path = findShippedDesign(fileName);
    if (path.isEmpty()) {
        reportProblems(tr("The template %1 is not installed.").arg(fileName), {});
        return false;
    }
    return openFile(path, false);
}

void DocumentFileController::open() {
    if (!maybeSave())
        return;
    const QString path = m_prompter->fileToOpen(m_window, startFolder());
    if (!path.isEmpty())
        openFile(path, false);
}

bool DocumentFileController::openFile(const QString& path, bool ask) {
    if (ask && !maybeSave())
        return false;
    const Problems problems = m_document->open(path);
    if (!problems.empty()) {
        reportProblems(tr("“%1” could not be opened; the current design is unchanged.").arg(path), problems);
        return false;
    }
    afterOpen(path);
    return true;
}

void DocumentFileController::afterOpen(const QString& path) {
    // Unknown keys are kept, but a typo should not pass unnoticed.
    const Problems warnings = unknownKeyWarnings(m_document->designFile(), path.toStdString());
    QStringList lines;
    for (const Problem& w : warnings)
        lines << QString::fromStdString(w.path + ": " + w.message);
    m_lastWarnings = lines.join(QLatin1Char('\n'));
    if (!lines.isEmpty())
        emit statusMessage(tr("Opened %1 with %n unknown key(s): %2", nullptr, int(lines.size()))
                               .arg(QFileInfo(path).fileName(), lines.join(QStringLiteral("; "))),
                           30000);
    if (isShippedDesign(path)) {
        // An example is a template: the document forgets its path, so Save asks where to write.
        m_document->reset(m_document->designFile());
        emit statusMessage(tr("Opened the example %1 as a template: Save asks for a new file")
                               .arg(QFileInfo(path).fileName()),
                           8000);
        return;
    }
    addRecentFile(m_document->filePath());
    if (lines.isEmpty())
        emit statusMessage(tr("Opened %1").arg(m_document->filePath()), 5000);
}

bool DocumentFileController::save() {
    if (m_document->filePath().isEmpty())
        return saveAs();
    const Problems problems = m_document->save();
    if (!problems.empty()) {
        reportProblems(
            tr("The design could not be saved to “%1”; it is still unsaved and the file is as it was.")
                .arg(m_document->filePath()),
            problems);
        return false;
    }
    watchFile();
    addRecentFile(m_document->filePath());
    emit statusMessage(tr("Saved %1").arg(m_document->filePath()), 5000);
    return true;
}

bool DocumentFileController::saveAs() {
    QString suggestion = m_document->filePath();
    if (suggestion.isEmpty())
        suggestion = QDir(startFolder()).filePath(QStringLiteral("design.stewart.json"));
    const QString path = m_prompter->fileToSave(m_window, suggestion);
    if (path.isEmpty())
        return false;
    const Problems problems = m_document->saveAs(path);
    if (!problems.empty()) {
        reportProblems(tr("The design could not be saved to “%1”; it is still unsaved.").arg(path), problems);
        return false;
    }
    watchFile();
    addRecentFile(m_document->filePath());
    emit statusMessage(tr("Saved %1").arg(m_document->filePath()), 5000);
    return true;
}

void DocumentFileController::revert() {
    if (m_document->filePath().isEmpty())
        return;
    if (m_document->isModified() && !m_prompter->confirmRevert(m_window, m_document->displayName()))
        return;
    const Problems problems = m_document->revert();
    if (!problems.empty())
        reportProblems(tr("The file could not be read again; the current design is unchanged."), problems);
}

void DocumentFileController::watchFile() {
    if (!m_watcher->files().isEmpty())
        m_watcher->removePaths(m_watcher->files());
    const QString path = m_document->filePath();
    m_diskBytes.clear();
    if (path.isEmpty())
        return;
    QFile file(path);
    if (file.open(QIODevice::ReadOnly))
        m_diskBytes = file.readAll();
    m_watcher->addPath(path);
}

void DocumentFileController::checkFileOnDisk() {
    const QString path = m_document->filePath();
    if (path.isEmpty() || m_askingAboutDisk)
        return;
    // A save replaces the file by a rename, which ends the watch: watch the new file again.
    if (!m_watcher->files().contains(path) && QFileInfo::exists(path))
        m_watcher->addPath(path);
    QFile file(path);
    QByteArray bytes;
    const bool exists = file.open(QIODevice::ReadOnly);
    if (exists)
        bytes = file.readAll();
    if (exists && bytes == m_diskBytes)
        return; // our own save, or a touch that changed nothing
    m_diskBytes = bytes;
    if (!exists) {
        m_document->markModified();
        emit statusMessage(
            tr("“%1” was removed or renamed on disk; save to write it again.").arg(m_document->displayName()),
            10000);
        return;
    }
    reloadChangedFile();
}

void DocumentFileController::reloadChangedFile() {
    m_askingAboutDisk = true;
    const bool reload =
        m_prompter->askToReloadChangedFile(m_window, m_document->displayName(), m_document->isModified());
    m_askingAboutDisk = false;
    if (!reload) {
        m_document->markModified(); // it differs from the file now: saving it is the user's choice
        return;
    }
    const Problems problems = m_document->revert();
    if (!problems.empty()) {
        m_document->markModified();
        reportProblems(tr("The changed file could not be read; the design in the window is unchanged."),
                       problems);
    }
}

bool DocumentFileController::offerRecovery() {
    if (m_autosave == nullptr)
        return false;
    Problems problems;
    for (const Recovery& r : orphanedRecoveries(m_autosave->folder(), problems)) {
        if (r.recovery_path == m_autosave->recoveryPath())
            continue;
        const QString name = r.display_name.isEmpty() ? QFileInfo(r.source_path).fileName() : r.display_name;
        switch (m_prompter->askToRecover(m_window, name, r.saved_at, recoveryDifferences(r))) {
        case Prompter::RecoveryChoice::Recover: {
            if (!maybeSave())
                return false;
            m_document->restore(r.file, r.source_path, r.pose_offset);
            // The other instance's file goes once this instance's own copy is on disk.
            const QString old = r.recovery_path;
            auto connection = std::make_shared<QMetaObject::Connection>();
            *connection = connect(m_autosave, &Autosave::written, this, [old, connection](bool ok) {
                if (ok)
                    removeRecovery(old);
                QObject::disconnect(*connection);
            });
            m_autosave->saveNow();
            emit statusMessage(tr("Recovered unsaved work on %1 (autosaved %2); it is not saved yet.")
                                   .arg(name, QLocale().toString(r.saved_at, QLocale::ShortFormat)),
                               10000);
            return true;
        }
        case Prompter::RecoveryChoice::Discard:
            removeRecovery(r.recovery_path);
            break;
        case Prompter::RecoveryChoice::Later:
            break;
        }
    }
    if (!problems.empty())
        emit statusMessage(tr("Some recovery files could not be read: %1")
                               .arg(QString::fromStdString(problems.front().file)),
                           10000);
    return false;
}

bool DocumentFileController::openAtStart(const QString& file) {
    const bool opened = !file.isEmpty() && openFile(file, false);
    const QString openedPath = m_document->filePath();
    if (!offerRecovery())
        return false;
    if (opened && m_document->filePath() != openedPath)
        emit statusMessage(tr("Recovered unsaved work on %1; %2, opened first, is closed (File > Open "
                              "Recent opens it again).")
                               .arg(m_document->displayName(), QFileInfo(file).fileName()),
                           15000);
    return true;
}

void DocumentFileController::clearRecentFiles() {
    m_recentFiles.clear();
    if (m_options.use_settings)
        QSettings().setValue(QStringLiteral("recentFiles"), m_recentFiles);
    emit recentFilesChanged(m_recentFiles);
}

void DocumentFileController::addRecentFile(const QString& path) {
    if (path.isEmpty())
        return;
    m_recentFiles.removeAll(path);
    m_recentFiles.prepend(path);
    while (m_recentFiles.size() > kMaxRecentFiles)
        m_recentFiles.removeLast();
    if (m_options.use_settings) {
        QSettings settings;
        settings.setValue(QStringLiteral("recentFiles"), m_recentFiles);
        settings.setValue(QStringLiteral("files/lastFolder"), QFileInfo(path).absolutePath());
    }
    emit recentFilesChanged(m_recentFiles);
}

QString DocumentFileController::startFolder() const {
    if (m_options.use_settings) {
        const QString last = QSettings().value(QStringLiteral("files/lastFolder")).toString();
        if (!last.isEmpty() && QFileInfo(last).isDir())
            return last;
    }
    if (!m_document->filePath().isEmpty())
        return QFileInfo(m_document->filePath()).absolutePath();
    return QDir::homePath();
}

} // namespace stewart::widgets
