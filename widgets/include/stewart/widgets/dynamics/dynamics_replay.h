#pragma once
//! The replay of a simulated run in the 3D view: Play/Pause, a slider over the samples, the sample's time
//! and the magnification (the motion of a precision platform is invisible at plate scale without it). It
//! never touches the document: it announces the pose to show (poseChanged) and when to show the document's
//! own pose again (ended).

#include "stewart/control/simulation.h"
#include "stewart/model/pose.h"

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QTimer;

namespace stewart::widgets {

class DynamicsReplay : public QWidget {
    Q_OBJECT
public:
    //! Wall time of a replay of the whole run [s].
    static constexpr double kReplaySeconds = 4.0;

    explicit DynamicsReplay(QWidget* parent = nullptr);

    [[nodiscard]] QPushButton* playButton() const { return m_play; }
    [[nodiscard]] QSlider* slider() const { return m_scrub; }
    [[nodiscard]] QDoubleSpinBox* magnificationBox() const { return m_magnification; }

    //! Replay `run` (nullptr or no samples: nothing to replay) from its start pose `start` [m, rad]; stops
    //! a running replay and suggests a magnification.
    void setRun(const control::SimulationResult* run, const Pose& start);
    //! The pose shown for sample `index`: start + magnification × (q − start) [m, rad]; `fallback` without
    //! a run.
    [[nodiscard]] Pose pose(int index, const Pose& fallback) const;
    //! The magnification that shows the run's largest excursion as 20 mm (or 10 deg) [unitless, ≥ 1].
    [[nodiscard]] double suggestedMagnification() const;

public slots:
    void togglePlay();
    void showSample(int index);
    void stop();

signals:
    void poseChanged(const stewart::Pose& pose);
    //! The sample on show is at run time `time` [s] (the plots' time cursor follows it).
    void timeShown(double time);
    void ended();

private:
    void advance();

    const control::SimulationResult* m_run = nullptr; //!< owned by the controller's last run
    Pose m_start;
    bool m_replaying = false;
    QPushButton* m_play = nullptr;
    QSlider* m_scrub = nullptr;
    QDoubleSpinBox* m_magnification = nullptr;
    QLabel* m_time = nullptr;
    QTimer* m_timer = nullptr;
};

} // namespace stewart::widgets
