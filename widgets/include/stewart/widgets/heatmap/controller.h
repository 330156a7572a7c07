#pragma once
//! The computation state of the workspace heat map: what to map (HeatmapSettings), the map on show, and the
//! JobRunner (job_runner.h) that runs the core's computeMap off the GUI thread.
//!
//! Every change of the document (design, pose, a new file) or of the settings asks for a new map. Requests
//! are coalesced by the runner: while a computation runs, the newest request waits and replaces any older
//! one still waiting. The running computation stops as soon as a newer request waits — unless it has not
//! delivered its first pass yet; then it stops right after that pass. The passes of the core's progressive
//! computation (every 8th, 4th, 2nd cell, then all) reach the GUI thread as the job's progress, so a coarse
//! map shows within milliseconds while the user drags a slider and the interface never waits. The map on
//! show stays until a newer computation has finished its first pass, so the view never goes blank.
//!
//! A change the map does not depend on (moving the pose along a mapped pose axis, setting a mapped
//! parameter) only moves the current-point marker (currentPointChanged), without recomputing.

#include "stewart/support/units.h"
#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/jobs/job_runner.h"
#include "stewart/workspace/map.h"

#include <QObject>
#include <QString>

#include <chrono>
#include <limits>
#include <memory>
#include <optional>
#include <utility>

namespace stewart::widgets {

//! What the heat map shows. Ranges are SI (m, rad, the parameter's unit); a pose axis's z is absolute.
struct HeatmapSettings {
    workspace::MapAxis x; //!< columns (count = resolution along x)
    workspace::MapAxis y; //!< rows
    workspace::MapMetric metric = workspace::MapMetric::InverseConditionNumber2;
    //! For a map with a design-parameter axis: true = each cell at its design's home pose (with the pose
    //! axis, if any, set); false = at the document's current absolute pose. A map of two pose axes always
    //! holds the other four coordinates at the current pose.
    bool at_home_pose = true;
};

//! The defaults: an x–y map over ±100 mm around the current pose, 128 × 128, inverse_condition_number_2.
HeatmapSettings defaultHeatmapSettings(const DesignDocument& document);

//! Wall-clock latency of one request, measured on the GUI thread [ms]; NaN until it happened.
struct HeatmapTiming {
    quint64 request = 0;                                             //!< number of the request (1, 2, ...)
    double first_pass_ms = std::numeric_limits<double>::quiet_NaN(); //!< change → first pass on show
    double complete_ms = std::numeric_limits<double>::quiet_NaN();   //!< change → every cell on show
    int columns = 0;
    int rows = 0;
};

class HeatmapController : public QObject {
    Q_OBJECT
public:
    //! Asks for the default map of `document` (which must outlive this).
    explicit HeatmapController(DesignDocument* document, QObject* parent = nullptr);
    //! Stops the running computation and waits for it (the runner's destructor).
    ~HeatmapController() override;
    HeatmapController(const HeatmapController&) = delete;

    //! The unit system of the texts the controller writes (the undo step of a move to a cell); the panel
    //! keeps it in step with its DisplayUnits.
    void setUnitSystem(UnitSystem system) { m_system = system; }
    HeatmapController& operator=(const HeatmapController&) = delete;

    [[nodiscard]] DesignDocument* document() const { return m_document; }
    [[nodiscard]] const HeatmapSettings& settings() const { return m_settings; }
    //! Recompute on every document change (default); off: only on recompute() and setting changes.
    [[nodiscard]] bool isLive() const { return m_live; }

    //! The spec the document and the settings make now, or the problems why there is none (an axis used
    //! twice, a symmetric-only parameter of a general design, ...).
    [[nodiscard]] Result<workspace::MapSpec> currentSpec() const;
    //! The map on show: the newest computation with a finished pass; null before the first one. Cells of its
    //! finished lattice may be read at any time (previewValue / previewReasons).
    [[nodiscard]] std::shared_ptr<const workspace::MapResult> result() const { return m_shown; }
    //! The map of the latest request once it ended (complete or stopped), null while it runs or when it was
    //! stopped before it started.
    [[nodiscard]] std::shared_ptr<const workspace::MapResult> latestResult() const { return m_latest; }
    //! The latest request is being computed.
    [[nodiscard]] bool isRunning() const { return m_running; }
    //! The latest request was stopped (cancel()) before every cell was computed.
    [[nodiscard]] bool wasCancelled() const { return m_cancelled; }
    //! Why the latest request made no map (settings that the core refuses, a failed computation); empty
    //! otherwise.
    [[nodiscard]] const Problems& problems() const { return m_problems; }
    //! Fraction of the cells of the latest request that are final, from the finished passes [0, 1].
    [[nodiscard]] double progress() const { return m_progress; }
    //! Stride of the finest pass of the latest request on show (8, 4, 2, 1), 0 before its first.
    [[nodiscard]] int shownStride() const { return m_shownStride; }
    //! Latency of the latest request that reached the screen.
    [[nodiscard]] const HeatmapTiming& lastTiming() const { return m_timing; }
    //! Seconds since the latest request started, for "computing for 2.1 s".
    [[nodiscard]] double elapsedSeconds() const;

    //! Where the document is on the map's axes now [SI]: the pose coordinates or parameter values.
    [[nodiscard]] std::pair<double, double> currentPoint() const;

    //! Put the document at cell (column, row) of the map on show, as one undo step: the pose offset for
    //! pose axes, the parameters for design-parameter axes (and the pose the cell was computed at). Returns
    //! the problems when there is no map, the cell is outside it, or its design is invalid.
    Problems moveToCell(int column, int row);

    //! The complete map on show as CSV (the core's mapToCsv: header `X,Y,METRIC,reason`, SI values, empty
    //! metric where it does not exist, empty reason where reachable), written atomically (the core's
    //! writeFileAtomically). Refused while the map is incomplete or when `path` exists and !overwrite.
    Problems exportCsv(const QString& path, bool overwrite = true) const;

public slots:
    void setSettings(const HeatmapSettings& settings);
    void setMetric(workspace::MapMetric metric);
    //! Both counts (1..kMaxMapAxisCount).
    void setResolution(int columns, int rows);
    void setAtHomePose(bool at_home_pose);
    void setLive(bool live);
    //! Ask for the map of the current document and settings, even if it is the one on show.
    void recompute();
    //! Stop the running computation; the map on show keeps its finished passes. finished(false) follows.
    void cancel();

signals:
    //! A computation was started for the latest request.
    void started();
    //! result() changed or has a finer pass (`stride`: 8, 4, 2, 1).
    void mapUpdated(int stride);
    //! The latest request ended: every cell computed, or stopped early (cancel) with complete == false.
    void finished(bool complete);
    //! problems() changed.
    void problemsChanged();
    //! The document moved along the map's axes (the marker moves; the map stays).
    void currentPointChanged();
    //! settings() changed.
    void settingsChanged();

private:
    using Clock = std::chrono::steady_clock;
    UnitSystem m_system = UnitSystem::Engineering;
    struct Pass;
    struct Computed;

    void documentChanged();
    void startRequest(bool force);
    void onPass(quint64 generation, const std::shared_ptr<const workspace::MapResult>& result, int stride);
    void onFinished(quint64 generation, const std::shared_ptr<const workspace::MapResult>& result,
                    bool complete, const Problems& problems);
    void onDiscarded(JobId job);
    void setProblems(Problems problems);

    DesignDocument* m_document;
    HeatmapSettings m_settings;
    bool m_live = true;

    Clock::time_point m_startTime{};                   // of the latest request
    quint64 m_generation = 0;                          // latest request
    JobId m_job = 0;                                   // the runner's id of the latest request
    std::optional<workspace::MapSpec> m_requestedSpec; // what the latest request computes
    bool m_running = false;
    bool m_cancelled = false;
    double m_progress = 0.0;
    Problems m_problems;
    std::shared_ptr<const workspace::MapResult> m_shown;
    std::shared_ptr<const workspace::MapResult> m_latest;
    quint64 m_shownGeneration = 0;
    int m_shownStride = 0;
    HeatmapTiming m_timing;

    std::unique_ptr<WorkerPool> m_pool; // used by the jobs only
    JobRunner m_runner;                 // last: its jobs use m_pool; destroyed (stopped, joined) first
};

} // namespace stewart::widgets
