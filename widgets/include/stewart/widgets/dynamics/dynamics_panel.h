#pragma once
//! The "Dynamics" dock: will this design, with its struts, sensors and controller, follow the required
//! motion at the required bandwidth? (The model is docs/dynamics.md.)
//!
//! - The reference (DynamicsReferenceForm): kind (step, sine, chirp), axis, amplitude, frequency or sweep
//!   [Hz], duration [ms]. The strut, sensor and controller values are rows of the parameter table, edited in
//!   the design panel like every other value (undoable, saved in the design file).
//! - Run computes (DynamicsController, off the GUI thread with progress; Cancel stops it): the nonlinear
//!   simulated run (control/simulation.h), the open-loop modes and the closed loop at the start pose
//!   (control/closed_loop.h: poles, and for a stable loop the reference → pose frequency response with its
//!   −3 dB bandwidth per axis).
//! - Results: the summary with pass/fail against the requirements (dynamics_summary.h), the plots and the
//!   modes table (DynamicsPlots), the replay in the 3D view (DynamicsReplay). An edit of the design after a
//!   run marks the results stale (they are kept, and say so); a unit switch (DisplayUnits) relabels them.
//! - Tune proposes PID gains for the required bandwidth (control/tuning.h) and applies them as one undo
//!   step; the note says what the nonlinear simulation then achieves.
//! - Layout (fits 1280 × 720): the reference rows and Run / Cancel / Tune always in view at the top; below
//!   them two tabs, the results (the summary above the plots, a handle between them, then Export and the
//!   replay) and the parameter rows (scrolled vertically, never cut at the right). Run and Tune show the
//!   results tab.
//! This widget only assembles its parts; every number comes from the core.

#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/dynamics/dynamics_controller.h"
#include "stewart/widgets/dynamics/dynamics_replay.h"

#include <QSize>
#include <QString>
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QTabWidget;
class QTableWidget;
class QChartView;

namespace stewart::widgets {

class DesignPanel;
class DisplayUnits;
class DynamicsPlots;
class DynamicsReferenceForm;

class DynamicsPanel : public QWidget {
    Q_OBJECT
public:
    //! Frequencies of the Bode plot (over control::kDefaultResponseRange).
    static constexpr int kResponsePoints = DynamicsController::kResponsePoints;
    //! Wall time of a replay of the whole run [s].
    static constexpr double kReplaySeconds = DynamicsReplay::kReplaySeconds;

    //! `units` (which must outlive the panel) says the unit system; its `changed` relabels the panel.
    DynamicsPanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent = nullptr);
    ~DynamicsPanel() override;

    // --- for tests and the main window -------------------------------------------------------------
    [[nodiscard]] DynamicsController* controller() const { return m_controller; }
    //! The strut, sensor, controller and environment values (a DesignPanel of those groups).
    [[nodiscard]] DesignPanel* parameters() const { return m_parameters; }
    [[nodiscard]] QComboBox* kindBox() const;
    [[nodiscard]] QComboBox* axisBox() const;
    [[nodiscard]] QDoubleSpinBox* amplitudeBox() const;
    [[nodiscard]] QDoubleSpinBox* frequencyBox() const;
    [[nodiscard]] QDoubleSpinBox* durationBox() const;
    [[nodiscard]] QPushButton* runButton() const { return m_run; }
    [[nodiscard]] QPushButton* cancelButton() const { return m_cancel; }
    [[nodiscard]] QPushButton* tuneButton() const { return m_tune; }
    [[nodiscard]] QLabel* summaryLabel() const { return m_summary; }
    [[nodiscard]] QTableWidget* modesTable() const;
    [[nodiscard]] QTabWidget* plots() const;
    //! The two tabs below the run controls: 0 the results (summary, plots, replay), 1 the parameter rows.
    [[nodiscard]] QTabWidget* sections() const { return m_sections; }
    //! The chart of tab `index` (0 pose, 1 leg-length errors, 2 actuator forces, 3 Bode), or nullptr.
    [[nodiscard]] QChartView* chartView(int index) const;
    //! The last finished run, or nullptr.
    [[nodiscard]] const DynamicsRun* lastRun() const { return m_controller->lastRun(); }
    //! The design was edited after the last run.
    [[nodiscard]] bool isStale() const { return m_controller->isStale(); }
    //! A run or a tuning is computing.
    [[nodiscard]] bool isBusy() const { return m_controller->isBusy(); }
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
    [[nodiscard]] QPushButton* playButton() const;
    [[nodiscard]] QSlider* replaySlider() const;
    [[nodiscard]] QDoubleSpinBox* magnificationBox() const;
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
    QLayout* buildButtons();
    QWidget* buildResults();
    QLayout* buildExportAndReplay();
    void connectController();
    void exportInteractively();
    void showRun();
    void showResults();
    void setBusy(bool busy, const QString& what);
    void unitsChanged();

    DesignDocument* m_document;
    const DisplayUnits* m_units;
    DynamicsController* m_controller = nullptr;
    DesignPanel* m_parameters = nullptr;
    QTabWidget* m_sections = nullptr; //!< the results, the parameter rows
    DynamicsReferenceForm* m_form = nullptr;
    QPushButton* m_run = nullptr;
    QPushButton* m_cancel = nullptr;
    QPushButton* m_tune = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_summary = nullptr;
    DynamicsPlots* m_plots = nullptr;
    QPushButton* m_export = nullptr;
    DynamicsReplay* m_replay = nullptr;
    int m_runsToAnnounce = 0; //!< runFinished to emit once the plots have drawn every series
};

} // namespace stewart::widgets
