#pragma once
//! The "Dynamics" dock: will this design, with its struts, sensors and controller, follow the required
//! motion at the required bandwidth? (The model is docs/dynamics.md.)
//!
//! - The reference: kind (step, sine, chirp), axis, amplitude [µm or µrad], frequency or sweep [Hz],
//!   duration [ms]. The strut, sensor and controller values are rows of the parameter table, edited in the
//!   design panel like every other value (undoable, saved in the design file).
//! - Run computes, off the GUI thread with progress (the GUI's JobRunner; Cancel stops it): the nonlinear
//!   simulated run (control/simulation.h), the open-loop modes and closed-loop poles at the start pose, and
//!   the reference → pose frequency response with its −3 dB bandwidth per axis.
//! - Results: the summary with pass/fail against the requirements (bandwidth on every axis; peak actuator
//!   force within struts.force_max; the run completed), plots of pose against reference, leg-length errors,
//!   actuator forces with the ±force_max lines, a Bode plot with the required bandwidth marked, and the
//!   modes table. An edit of the design after a run marks the results stale (they are kept, and say so).
//! - Tune proposes PID gains for the required bandwidth (control/tuning.h) and applies them as one undo
//!   step; the note says what the nonlinear simulation then achieves.
//! Every number comes from the core; this widget only arranges and draws them.

#include "stewart/control/response.h"
#include "stewart/control/simulation.h"
#include "stewart/control/tuning.h"
#include "stewart/widgets/design_document.h"
#include "stewart/widgets/job_runner.h"

#include <QList>
#include <QPointF>
#include <QSize>
#include <QString>
#include <QWidget>

#include <array>
#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QTimer;
class QTabWidget;
class QTableWidget;

class QAbstractAxis;
class QChart;
class QChartView;
class QLineSeries;

namespace stewart::widgets {

class DesignPanel;

//! Everything one Run computes (plain data, made on the worker thread).
struct DynamicsRun {
    control::Reference reference;
    std::optional<control::SimulationResult> simulation; //!< empty when the run was refused
    Problems problems;                                   //!< why the run or the linear analysis was refused
    std::optional<dynamics::Modes> modes;                //!< open loop, at the start pose
    std::vector<control::Pole> poles;                    //!< closed loop
    std::optional<control::FrequencyResponse> response;  //!< reference → pose
    double bandwidth_requirement = 0.0;                  //!< requirements.bandwidth [Hz]
};

class DynamicsPanel : public QWidget {
    Q_OBJECT
public:
    //! Frequency range of the Bode plot [Hz] and its number of points.
    static constexpr double kResponseFrom = 1.0;
    static constexpr double kResponseTo = 20000.0;
    static constexpr int kResponsePoints = 300;
    //! Wall time of a replay of the whole run [s].
    static constexpr double kReplaySeconds = 4.0;

    explicit DynamicsPanel(DesignDocument* document, QWidget* parent = nullptr);
    ~DynamicsPanel() override;

    // --- for tests and the main window -------------------------------------------------------------
    //! The strut, sensor, controller and environment values (a DesignPanel of those groups).
    [[nodiscard]] DesignPanel* parameters() const { return m_parameters; }
    [[nodiscard]] QComboBox* kindBox() const { return m_kind; }
    [[nodiscard]] QComboBox* axisBox() const { return m_axis; }
    [[nodiscard]] QDoubleSpinBox* amplitudeBox() const { return m_amplitude; }
    [[nodiscard]] QDoubleSpinBox* frequencyBox() const { return m_frequency; }
    [[nodiscard]] QDoubleSpinBox* durationBox() const { return m_duration; }
    [[nodiscard]] QPushButton* runButton() const { return m_run; }
    [[nodiscard]] QPushButton* cancelButton() const { return m_cancel; }
    [[nodiscard]] QPushButton* tuneButton() const { return m_tune; }
    [[nodiscard]] QLabel* summaryLabel() const { return m_summary; }
    [[nodiscard]] QTableWidget* modesTable() const { return m_modes; }
    [[nodiscard]] QTabWidget* plots() const { return m_tabs; }
    //! The chart of tab `index` (0 pose, 1 leg-length errors, 2 actuator forces, 3 Bode), or nullptr.
    [[nodiscard]] QChartView* chartView(int index) const;
    //! The last finished run, or nullptr.
    [[nodiscard]] const DynamicsRun* lastRun() const { return m_last ? &*m_last : nullptr; }
    //! The design was edited after the last run.
    [[nodiscard]] bool isStale() const { return m_stale; }
    //! A run or a tuning is computing.
    [[nodiscard]] bool isBusy() const { return m_runner.isBusy(); }
    //! The reference the controls describe, from the document's current pose.
    [[nodiscard]] control::Reference reference() const;

    //! Write plot `index` (0 pose, 1 leg-length errors, 2 actuator forces, 3 Bode, 4 the modes table) to
    //! `path`, by its suffix: `.png` (laid out at `size` logical pixels, default 1600×1000, drawn at `scale`
    //! pixels per logical pixel: size × scale pixels, 96 × scale dpi; the Export button asks both, as the
    //! heat map does, png_export.h), `.svg` (vector) or `.csv` (the plotted data, every sample, not only the
    //! points drawn, one column per series, units in the header). Atomic (QSaveFile); an existing file is
    //! replaced only when `overwrite`. Returns an empty string or the reason it failed.
    QString exportPlot(int index, const QString& path, bool overwrite = false, QSize size = QSize(1600, 1000),
                       double scale = 1.0) const;
    //! Write the last run's trajectory to `path` as CSV (control::simulationCsv: time, pose, reference, leg
    //! lengths, errors, forces; the bytes `stewart-cli simulate --csv` writes for the same run). Atomic; an
    //! existing file is replaced only when `overwrite`. Empty, or the reason it failed (no run yet).
    QString exportTrajectory(const QString& path, bool overwrite = false) const;
    //! The layout size the Export button offers for a PNG [logical px] (at 2×: 1600×1000 px).
    static constexpr QSize kPlotExportSize{800, 500};

    // --- replay of the simulated motion in the 3D view ----------------------------------------------
    [[nodiscard]] QPushButton* playButton() const { return m_play; }
    [[nodiscard]] QSlider* replaySlider() const { return m_scrub; }
    [[nodiscard]] QDoubleSpinBox* magnificationBox() const { return m_magnification; }
    //! The pose shown for sample `index` of the last run: start + magnification × (q − start) [m, rad]
    //! (the motion of a precision platform is invisible at plate scale without it).
    [[nodiscard]] Pose replayPose(int index) const;
    //! The magnification that shows the run's largest excursion as 20 mm (or 10 deg) [unitless, ≥ 1].
    [[nodiscard]] double suggestedMagnification() const;

public slots:
    //! Play or pause the replay (the whole run lasts about kReplaySeconds).
    void togglePlay();
    //! Show sample `index` of the last run in the 3D view (replayPoseChanged).
    void showSample(int index);
    //! Stop the replay; the 3D view shows the document's pose again (replayEnded).
    void stopReplay();
    void run();
    void cancel();
    void tune();

signals:
    //! A run finished (completed, refused, stopped) and its results are on show, every plotted series drawn.
    void runFinished();
    //! A tuning finished; on success the gains are applied.
    void tuneFinished();
    //! The replay shows `pose` [m, rad] (magnified); the main window draws it in the 3D view.
    void replayPoseChanged(const stewart::Pose& pose);
    //! The replay stopped: show the document's own pose again.
    void replayEnded();

private:
    void updateUnits();
    void showRun();
    void showSummary();
    void showModes();
    void showPlots();
    void updateReplayControls();
    void setBusy(bool busy, const QString& what);

    //! Qt Charts lays a series of 2000 points out in ~10 ms: a run's series are added to their charts one per
    //! event-loop turn (m_plotTimer), so the GUI thread never blocks for all of them at once.
    struct PendingSeries {
        QChart* chart;
        QLineSeries* series; //!< owned here until attached
        QAbstractAxis* x;
        QAbstractAxis* y;
    };
    static void attachPending(const PendingSeries& pending);
    //! Attach the next pending series; after the last, announce the finished runs (runFinished).
    void addPendingSeries();
    void dropPendingSeries();

    //! A plotted data series at full resolution, in the plot's units (the chart draws it decimated).
    struct PlotData {
        QString name;
        QList<QPointF> points;
    };

    DesignDocument* m_document;
    DesignPanel* m_parameters = nullptr;
    QComboBox* m_kind = nullptr;
    QComboBox* m_axis = nullptr;
    QDoubleSpinBox* m_amplitude = nullptr;
    QDoubleSpinBox* m_frequency = nullptr;
    QDoubleSpinBox* m_frequencyEnd = nullptr;
    QDoubleSpinBox* m_duration = nullptr;
    QPushButton* m_run = nullptr;
    QPushButton* m_cancel = nullptr;
    QPushButton* m_tune = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_summary = nullptr;
    QTabWidget* m_tabs = nullptr;
    QTableWidget* m_modes = nullptr;
    QPushButton* m_export = nullptr;
    QPushButton* m_play = nullptr;
    QSlider* m_scrub = nullptr;
    QDoubleSpinBox* m_magnification = nullptr;
    QLabel* m_replayTime = nullptr;
    QTimer* m_replayTimer = nullptr;
    bool m_replaying = false;
    std::optional<DynamicsRun> m_last;
    //! Series not yet attached to their chart (exportPlot attaches them all first, hence mutable).
    mutable QList<PendingSeries> m_pendingSeries;
    QTimer* m_plotTimer = nullptr;
    int m_runsToAnnounce = 0;                  //!< runFinished to emit once the pending series are drawn
    std::array<QList<PlotData>, 4> m_plotData; //!< per chart: its data series, every sample (the CSV export)
    QString m_tuneNote;
    bool m_stale = false;
    quint64 m_designGeneration = 0;   //!< designChanged count: a run of an older design is stale
    quint64 m_documentGeneration = 0; //!< documentReplaced count: a run of another document is dropped
    JobRunner m_runner;               // last: destroyed (stopped, joined) first
};

} // namespace stewart::widgets
