#pragma once
//! Computes the constant-orientation workspace the 3D view draws (stewart/workspace/boundary.h) off the GUI
//! thread, for the document's design at its current orientation.
//!
//! The grid depends on the design and on the orientation (rx, ry, rz) only: moving the platform does not
//! recompute it. It is grown from the current position, or from the home position at the current
//! orientation when the current pose is not reachable. Requests while a computation runs are coalesced by
//! the JobRunner (job_runner.h, WhenSuperseded::Finish): the running one finishes and is shown, then the
//! newest request starts, so the surface follows a slider drag a computation behind and never freezes the
//! interface. Nothing is computed while the display is Hidden.

#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/jobs/job_runner.h"
#include "stewart/widgets/render/workspace_display.h"
#include "stewart/workspace/boundary.h"

#include <QObject>
#include <QString>

#include <memory>

namespace stewart::widgets {

class DisplayUnits;

class WorkspaceShapeController : public QObject {
    Q_OBJECT
public:
    //! `document` must outlive this.
    //! The workspace of `document`; the summary is in `units` (null: engineering units) and follows them.
    explicit WorkspaceShapeController(DesignDocument* document, const DisplayUnits* units = nullptr,
                                      QObject* parent = nullptr);
    //! Stops the running computation and waits for it.
    ~WorkspaceShapeController() override;
    WorkspaceShapeController(const WorkspaceShapeController&) = delete;
    WorkspaceShapeController& operator=(const WorkspaceShapeController&) = delete;

    [[nodiscard]] WorkspaceDisplay display() const { return m_display; }
    //! Grid nodes along the longest edge of the workspace box (4 .. workspace::kMaxGridResolution).
    [[nodiscard]] int resolution() const { return m_resolution; }
    //! The latest grid computed; null before the first one or when the latest request had problems. It is
    //! kept while the display is Hidden, so showing it again needs no computation when nothing changed.
    [[nodiscard]] std::shared_ptr<const workspace::WorkspaceGrid> grid() const { return m_grid; }
    //! Why the latest request made no grid (an unreachable orientation, ...); empty otherwise.
    [[nodiscard]] const Problems& problems() const { return m_problems; }
    //! A computation runs or waits for the running one.
    [[nodiscard]] bool isRunning() const { return m_runner.isBusy(); }
    //! Computations finished so far (for tests: a pure position change starts none).
    [[nodiscard]] int computations() const { return m_computations; }
    //! One line for the status bar: what is shown ("Workspace at rx 0.00 deg, ry 0.00 deg, rz 0.00 deg: 9434
    //! reachable nodes, ≈ 421 cm³ (grid 48 × 48 × 39, spacing 3.55 mm)"), "Workspace: computing…", or why
    //! there is none ("Workspace not drawn: pose: …"). Empty when Hidden.
    [[nodiscard]] QString summary() const;

public slots:
    void setDisplay(stewart::widgets::WorkspaceDisplay display);
    void setResolution(int resolution);

signals:
    //! grid() or display() changed: show grid() as display().
    void shapeChanged();
    //! summary() changed.
    void summaryChanged();

private:
    void documentChanged(bool design_changed);
    void request();
    void finished(JobOutcome<Result<workspace::WorkspaceGrid>> outcome);

    DesignDocument* m_document;
    const DisplayUnits* m_units;
    WorkspaceDisplay m_display = WorkspaceDisplay::Hidden;
    int m_resolution = 48;
    std::shared_ptr<const workspace::WorkspaceGrid> m_grid;
    Problems m_problems;
    bool m_stale = true; // the grid on show is not that of the current design and orientation
    int m_computations = 0;
    Pose m_orientation{};               // of the latest request (rx, ry, rz)
    JobId m_latest = 0;                 // the runner's id of the latest request
    std::unique_ptr<WorkerPool> m_pool; // used by the jobs only
    JobRunner m_runner;                 // last: its jobs use m_pool; destroyed (stopped, joined) first
};

} // namespace stewart::widgets
