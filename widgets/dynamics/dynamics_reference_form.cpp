#include "stewart/widgets/dynamics/dynamics_reference_form.h"

#include "stewart/control/request_limits.h"
#include "stewart/control/simulation.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>

#include <cmath>

namespace stewart::widgets {

namespace {

//! The largest reference amplitude the box accepts [m or rad].
constexpr double kMaxAmplitude = 0.1;
//! The lowest reference frequency the boxes accept [Hz].
constexpr double kMinFrequency = 0.01;
//! The shortest run the box accepts [s].
constexpr double kMinDuration = 1e-4;
//! The run the box proposes [s].
constexpr double kDefaultDuration = 0.02;

QDoubleSpinBox* makeFrequencyBox(QWidget* parent, const QString& name, double value, const QString& tooltip) {
    auto* box = new QDoubleSpinBox(parent);
    box->setObjectName(name);
    box->setRange(kMinFrequency, control::kMaxResponseFrequency);
    box->setDecimals(1);
    box->setSuffix(QStringLiteral(" Hz"));
    box->setValue(value);
    box->setToolTip(tooltip);
    return box;
}

} // namespace

DisplayUnit dynamicsAxisUnit(int axis, UnitSystem system) {
    return displayUnit(control::axisDimension(Dimension::SmallLength, axis), system, 3);
}

DisplayUnit dynamicsLengthUnit(UnitSystem system) {
    return displayUnit(Dimension::SmallLength, system, 3);
}

DisplayUnit dynamicsTimeUnit() {
    return dynamicsTimeUnit(UnitSystem::Engineering);
}

DisplayUnit dynamicsTimeUnit(UnitSystem system) {
    return displayUnit(Dimension::Duration, system, 3);
}

DynamicsReferenceForm::DynamicsReferenceForm(const Design& design, UnitSystem system, QWidget* parent)
    : QWidget(parent), m_system(system) {
    auto* form = new QFormLayout(this);
    form->setContentsMargins(0, 0, 0, 0);
    buildReferenceRow(form);

    m_amplitude = new QDoubleSpinBox(this);
    m_amplitude->setObjectName(QStringLiteral("dynamicsAmplitude"));
    m_amplitude->setKeyboardTracking(false);
    m_amplitude->setToolTip(tr("Step size or sine amplitude, from the current pose."));
    form->addRow(tr("Amplitude"), m_amplitude);

    buildFrequencyRows(form, design);

    m_duration = new QDoubleSpinBox(this);
    m_duration->setObjectName(QStringLiteral("dynamicsDuration"));
    m_duration->setKeyboardTracking(false);
    m_duration->setToolTip(
        tr("Simulated time (at most %1 s, the core's limit).").arg(control::kMaxSimulationDuration));
    updateDurationUnit(kDefaultDuration);
    form->addRow(tr("Duration"), m_duration);

    connect(m_axis, &QComboBox::currentIndexChanged, this, [this] { updateAmplitudeUnit(amplitudeSI()); });
    connect(m_kind, &QComboBox::currentIndexChanged, this, [this] { updateAmplitudeUnit(amplitudeSI()); });
    // A travel-sized default step: a tenth of the required peak-to-peak travel.
    updateAmplitudeUnit(0.1 * design.requirements.linear_travel_pp);
}

void DynamicsReferenceForm::buildReferenceRow(QFormLayout* form) {
    m_kind = new QComboBox(this);
    m_kind->setObjectName(QStringLiteral("dynamicsReference"));
    m_kind->addItem(tr("Step"), static_cast<int>(control::ReferenceKind::Step));
    m_kind->addItem(tr("Sine"), static_cast<int>(control::ReferenceKind::Sine));
    m_kind->addItem(tr("Chirp (sine sweep)"), static_cast<int>(control::ReferenceKind::Chirp));
    m_kind->setToolTip(tr("The reference motion, an offset from the current pose on one axis."));
    m_axis = new QComboBox(this);
    m_axis->setObjectName(QStringLiteral("dynamicsAxis"));
    for (const PoseCoordinateSpec& coordinate : kPoseCoordinates)
        m_axis->addItem(toQString(coordinate.name));
    m_axis->setCurrentIndex(m_shownAxis);
    auto* row = new QHBoxLayout;
    row->addWidget(m_kind);
    row->addWidget(new QLabel(tr("axis"), this));
    row->addWidget(m_axis);
    form->addRow(tr("Reference"), row);
}

void DynamicsReferenceForm::buildFrequencyRows(QFormLayout* form, const Design& design) {
    m_frequency = makeFrequencyBox(this, QStringLiteral("dynamicsFrequency"), design.requirements.bandwidth,
                                   tr("Sine frequency, or the start f0 of the sweep."));
    m_frequencyEnd =
        makeFrequencyBox(this, QStringLiteral("dynamicsFrequencyEnd"), 2.0 * design.requirements.bandwidth,
                         tr("End f1 of the sweep, reached at the end of the run."));
    auto* row = new QHBoxLayout;
    row->addWidget(m_frequency);
    row->addWidget(new QLabel(tr("to"), this));
    row->addWidget(m_frequencyEnd);
    form->addRow(tr("Frequency"), row);
}

double DynamicsReferenceForm::amplitudeSI() const {
    return m_amplitude->value() / dynamicsAxisUnit(m_shownAxis, m_system).scale;
}

void DynamicsReferenceForm::updateAmplitudeUnit(double si_amplitude) {
    // The box shows the value in the chosen axis's unit; a change of axis keeps the number shown (a step
    // of 4 µm on z becomes one of 4 µrad on rx), a change of unit system keeps the SI value.
    const int axis = m_axis->currentIndex();
    const DisplayUnit unit = dynamicsAxisUnit(axis, m_system);
    const double shown = axis == m_shownAxis ? si_amplitude * unit.scale : m_amplitude->value();
    m_shownAxis = axis;
    const QSignalBlocker block(m_amplitude);
    m_amplitude->setDecimals(unit.decimals);
    m_amplitude->setRange(-kMaxAmplitude * unit.scale, kMaxAmplitude * unit.scale);
    m_amplitude->setSuffix(QStringLiteral(" ") + unit.symbol);
    m_amplitude->setValue(shown);
    const auto kind = static_cast<control::ReferenceKind>(m_kind->currentData().toInt());
    m_frequency->setEnabled(kind != control::ReferenceKind::Step);
    m_frequencyEnd->setEnabled(kind == control::ReferenceKind::Chirp);
}

void DynamicsReferenceForm::updateDurationUnit(double si_duration) {
    // ms in engineering units, s under SI; the SI value is kept.
    const DisplayUnit unit = dynamicsTimeUnit(m_system);
    const QSignalBlocker block(m_duration);
    m_duration->setDecimals(unit.scale >= 1e3 ? 1 : 4);
    m_duration->setRange(kMinDuration * unit.scale, control::kMaxSimulationDuration * unit.scale);
    m_duration->setSuffix(QStringLiteral(" ") + unit.symbol);
    m_duration->setValue(si_duration * unit.scale);
}

void DynamicsReferenceForm::setUnitSystem(UnitSystem system) {
    const double si = amplitudeSI();
    const double duration_si = duration();
    m_system = system;
    updateAmplitudeUnit(si);
    updateDurationUnit(duration_si);
}

control::Reference DynamicsReferenceForm::reference(const Pose& start) const {
    control::Reference r;
    r.kind = static_cast<control::ReferenceKind>(m_kind->currentData().toInt());
    r.start = start;
    r.axis = m_axis->currentIndex();
    r.amplitude = amplitudeSI();
    r.step_time = 0.0;
    r.frequency = m_frequency->value();
    r.chirp_start = m_frequency->value();
    r.chirp_end = m_frequencyEnd->value();
    r.chirp_duration = duration();
    return r;
}

double DynamicsReferenceForm::duration() const {
    return m_duration->value() / dynamicsTimeUnit(m_system).scale;
}

} // namespace stewart::widgets
