#pragma once
//! Never lose work: the open document's unsaved state is copied to a recovery file in the user's state
//! directory a few seconds after each change, and the next start offers what a crash or a kill left behind.
//!
//! - **When**: `delayMs()` (3 s) after the last change while the document is modified; postponed while a
//!   mouse button is down (a slider drag in progress), so a drag costs one write at its end.
//! - **What**: the design file as Save would write it, the pose offset, the document's path and name and the
//!   time, in one JSON file (`"format": "stewart-designer/recovery"`). The GUI thread only takes a snapshot
//!   (the Design copied, the file's kept document shared: DesignDocument::keptDocument); the text is made
//!   and written on a JobRunner worker, through the core's atomic writeFileAtomically (temporary file,
//!   fsync, rename), so a crash mid-write leaves the previous recovery file whole and the interface waits
//!   neither on the serialisation (~0.3 s for a file near the 4 MiB limit) nor on the disk
//!   (tests/benchmarks/bench_autosave.cpp).
//! - **Whose**: each running instance has its own file, `<instance>.recovery.json`, and holds
//!   `<instance>.lock` (QLockFile) while it runs, so two instances never write each other's files and a start
//!   offers only files whose owner is gone (a stale lock: the process died).
//! - **Until**: the file is removed when the document is saved, discarded (replaced by New, Open, Revert)
//!   or becomes unmodified (undo back to the saved state), and when the window closes normally.

#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/jobs/job_runner.h"

#include <QDateTime>
#include <QLockFile>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <memory>
#include <optional>
#include <vector>

namespace stewart::widgets {

//! What a recovery file holds.
struct Recovery {
    QString recovery_path; //!< the recovery file itself
    QString source_path;   //!< the document's file, or empty for a document never saved
    QString display_name;  //!< "design.stewart.json" or "Untitled"
    QDateTime saved_at;    //!< when the autosave was made (local time)
    DesignFile file;       //!< the design as it was
    Pose pose_offset{};    //!< the pose offset as it was [m, rad]
};

//! The folder of recovery files: $XDG_STATE_HOME/stewart-designer/recovery (~/.local/state/...), or the
//! application's local data folder + /recovery where there is no XDG state directory.
QString defaultRecoveryFolder();

//! Read one recovery file; nullopt (and `problems`) when it is not a readable recovery file.
std::optional<Recovery> readRecovery(const QString& path, Problems& problems);

//! The recovery files in `folder` left by instances that are no longer running, oldest first. Files that
//! cannot be read are skipped and named in `problems`.
std::vector<Recovery> orphanedRecoveries(const QString& folder, Problems& problems);

//! Remove a recovery file another instance left (and its stale lock).
void removeRecovery(const QString& recoveryPath);

//! What differs between `recovered` and `onDisk`, one line per difference in the design file's terms
//! ("geometry.base_radius: 200 mm on disk, 250 mm recovered"), the name and the joints of a general design
//! included; empty when they are the same design.
QStringList describeDifferences(const Design& recovered, const Design& onDisk);

//! One document's autosave: its recovery file, timer and writer.
class Autosave : public QObject {
    Q_OBJECT
public:
    //! Autosave `document` into `folder` (created when missing). The instance's lock is taken at once.
    Autosave(DesignDocument* document, const QString& folder, QObject* parent = nullptr);
    //! Waits for a write in progress and removes this instance's recovery file and lock.
    ~Autosave() override;

    //! Delay after the last change before a write [ms]; default kDefaultDelayMs.
    static constexpr int kDefaultDelayMs = 3000;
    [[nodiscard]] int delayMs() const { return m_timer.interval(); }
    void setDelayMs(int ms) { m_timer.setInterval(ms); }

    //! This instance's recovery file (it exists only while there is unsaved work).
    [[nodiscard]] QString recoveryPath() const { return m_recoveryPath; }
    [[nodiscard]] QString folder() const { return m_folder; }
    //! False when the folder or the lock could not be made (the reason is in lastProblem()); nothing is
    //! written then.
    [[nodiscard]] bool isActive() const { return m_lock != nullptr; }
    //! Why the last write failed, or empty.
    [[nodiscard]] QString lastProblem() const { return m_lastProblem; }
    //! When the last write finished (invalid before the first).
    [[nodiscard]] QDateTime lastWrite() const { return m_lastWrite; }
    //! A write is scheduled (the timer runs) or in progress.
    [[nodiscard]] bool isPending() const { return m_timer.isActive() || m_writing; }

    //! Write now (the snapshot taken here, the text made and written on the worker), unless the document is
    //! unmodified.
    void saveNow();
    //! Remove this instance's recovery file (and stop a scheduled write).
    void discard();

signals:
    //! A write finished: `ok` false when it failed (lastProblem()).
    void written(bool ok);

private:
    void documentChanged();
    void timerFired();

    DesignDocument* m_document;
    QString m_folder;
    QString m_recoveryPath;
    std::unique_ptr<QLockFile> m_lock;
    QTimer m_timer;
    bool m_writing = false;
    QString m_lastProblem;
    QDateTime m_lastWrite;
    quint64 m_generation = 0; //!< bumped by discard(): a write that finishes after it is removed again
    std::unique_ptr<JobRunner> m_writer; //!< reset first by the destructor, waiting for a write in progress
};

} // namespace stewart::widgets
