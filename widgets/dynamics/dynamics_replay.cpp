#include "stewart/widgets/dynamics/dynamics_replay.h"

#include "stewart/widgets/dynamics/dynamics_reference_form.h"
#include "stewart/widgets/panels/format.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stewart::widgets {

DynamicsReplay::DynamicsReplay(QWidget* parent) : QWidget(parent) {
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    m_play = new QPushButton(tr("Play"), this);
    m_play->setObjectName(QStringLiteral("dynamicsPlay"));
    m_play->setToolTip(tr("Replay the simulated motion in the 3D view (magnified), or pause it."));
    m_scrub = new QSlider(Qt::Horizontal, this);
    m_scrub->setObjectName(QStringLiteral("dynamicsReplay"));
    m_scrub->setToolTip(tr("Scrub through the simulated run; the 3D view shows the pose at that time."));
    m_magnification = new QDoubleSpinBox(this);
    m_magnification->setObjectName(QStringLiteral("dynamicsMagnification"));
    m_magnification->setPrefix(QStringLiteral("× "));
    m_magnification->setRange(1.0, 1e7);
    m_magnification->setDecimals(0);
    m_magnification->setToolTip(
        tr("The replay shows the motion from the start pose multiplied by this factor: 40 µm are invisible "
           "at plate scale."));
    m_time = new QLabel(this);
    m_time->setObjectName(QStringLiteral("dynamicsReplayTime"));
    row->addWidget(m_play);
    row->addWidget(m_scrub, 1);
    row->addWidget(m_time);
    row->addWidget(new QLabel(tr("motion"), this));
    row->addWidget(m_magnification);
    m_timer = new QTimer(this);
    m_timer->setInterval(40);
    connect(m_play, &QPushButton::clicked, this, &DynamicsReplay::togglePlay);
    connect(m_scrub, &QSlider::valueChanged, this, &DynamicsReplay::showSample);
    connect(m_magnification, &QDoubleSpinBox::valueChanged, this, [this] {
        if (m_replaying)
            showSample(m_scrub->value());
    });
    connect(m_timer, &QTimer::timeout, this, &DynamicsReplay::advance);
    setRun(nullptr, Pose{});
    m_magnification->setValue(1000.0); // before the first run
}

void DynamicsReplay::advance() {
    const int count = m_scrub->maximum() + 1;
    const int step =
        std::max(1, static_cast<int>(std::lround(count * m_timer->interval() / (1000.0 * kReplaySeconds))));
    if (m_scrub->value() >= m_scrub->maximum()) {
        m_timer->stop();
        m_play->setText(tr("Play"));
        return;
    }
    m_scrub->setValue(std::min(m_scrub->maximum(), m_scrub->value() + step));
}

void DynamicsReplay::setRun(const control::SimulationResult* run, const Pose& start) {
    stop();
    m_run = run != nullptr && !run->samples.empty() ? run : nullptr;
    m_start = start;
    const bool have = m_run != nullptr;
    {
        const QSignalBlocker block(m_scrub);
        m_scrub->setRange(0, have ? static_cast<int>(m_run->samples.size()) - 1 : 0);
        m_scrub->setValue(0);
    }
    m_play->setEnabled(have);
    m_scrub->setEnabled(have);
    m_time->setText(have ? formatQuantity(0.0, dynamicsTimeUnit()) : QString());
    m_magnification->setValue(suggestedMagnification());
}

Pose DynamicsReplay::pose(int index, const Pose& fallback) const {
    if (m_run == nullptr)
        return fallback;
    const auto& samples = m_run->samples;
    const std::size_t i =
        static_cast<std::size_t>(std::clamp(index, 0, static_cast<int>(samples.size()) - 1));
    Pose shown = m_start;
    for (int k = 0; k < 6; ++k)
        shown[k] = m_start[k] + m_magnification->value() * (samples[i].pose[k] - m_start[k]);
    return shown;
}

double DynamicsReplay::suggestedMagnification() const {
    if (m_run == nullptr)
        return 1.0;
    double linear = 0.0, angular = 0.0;
    for (const control::SimulationSample& sample : m_run->samples)
        for (int k = 0; k < 6; ++k) {
            const double d = std::abs(sample.pose[k] - m_start[k]);
            (k < 3 ? linear : angular) = std::max(k < 3 ? linear : angular, d);
        }
    double factor = 1e7;
    if (linear > 0.0)
        factor = std::min(factor, 20e-3 / linear);
    if (angular > 0.0)
        factor = std::min(factor, (10.0 * std::numbers::pi / 180.0) / angular);
    return std::clamp(std::round(factor), 1.0, 1e7);
}

void DynamicsReplay::togglePlay() {
    if (m_timer->isActive()) {
        m_timer->stop();
        m_play->setText(tr("Play"));
        return;
    }
    if (m_scrub->value() >= m_scrub->maximum())
        m_scrub->setValue(0);
    showSample(m_scrub->value());
    m_timer->start();
    m_play->setText(tr("Pause"));
}

void DynamicsReplay::showSample(int index) {
    if (m_run == nullptr)
        return;
    m_replaying = true;
    const int i = std::clamp(index, 0, static_cast<int>(m_run->samples.size()) - 1);
    const double time = m_run->samples[static_cast<std::size_t>(i)].time;
    m_time->setText(formatQuantity(time, dynamicsTimeUnit()));
    emit timeShown(time);
    emit poseChanged(pose(i, m_start));
}

void DynamicsReplay::stop() {
    m_timer->stop();
    m_play->setText(tr("Play"));
    if (m_replaying) {
        m_replaying = false;
        emit ended();
    }
}

} // namespace stewart::widgets
