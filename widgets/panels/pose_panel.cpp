#include "stewart/widgets/panels/pose_panel.h"

#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/format.h"
#include "stewart/widgets/panels/leg_length_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QStackedWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stewart::widgets {

namespace {

bool isLinear(int coordinate) {
    return !kPoseCoordinates[static_cast<std::size_t>(coordinate)].angular;
}

//! Spin boxes accept any displacement up to these, whatever the slider range [m, rad].
constexpr double kLinearLimit = 2.0;
constexpr double kAngularLimit = std::numbers::pi;

} // namespace

const std::array<PosePanel::RangePreset, 5>& PosePanel::rangePresets() {
    static const std::array<RangePreset, 5> presets{{
        {QT_TRANSLATE_NOOP("PosePanel", "study travel"), 20e-6, true, 1.5e-3, true},
        {nullptr, 200e-6, true, 15e-3, true},
        {nullptr, 5e-3, false, std::numbers::pi / 180.0, false},
        {nullptr, 50e-3, false, 10.0 * std::numbers::pi / 180.0, false},
        {nullptr, 100e-3, false, 30.0 * std::numbers::pi / 180.0, false},
    }};
    return presets;
}

namespace {

//! The units the spin boxes show with `preset` under `system`: µm or mm, mrad or deg (m and rad under SI).
DisplayUnit linearUnit(const PosePanel::RangePreset& preset, UnitSystem system) {
    return preset.micrometres ? micrometres(system, 2) : millimetres(system, 3);
}
DisplayUnit angularUnit(const PosePanel::RangePreset& preset, UnitSystem system) {
    return preset.milliradians ? milliradians(system, 4) : degrees(system, 3);
}

//! "±20 µm": a range with the few digits it is defined with.
QString plusMinus(double si_value, const DisplayUnit& unit) {
    return QStringLiteral("±%1 %2").arg(QString::number(si_value * unit.scale, 'g', 6), unit.symbol);
}

} // namespace

QString PosePanel::presetLabel(const RangePreset& preset, UnitSystem system) {
    const QString ranges =
        QStringLiteral("%1, %2").arg(plusMinus(preset.linear_range, linearUnit(preset, system)),
                                     plusMinus(preset.angular_range, angularUnit(preset, system)));
    return preset.note != nullptr ? QStringLiteral("%1 (%2)").arg(ranges, tr(preset.note)) : ranges;
}

PosePanel::PosePanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent)
    : QWidget(parent), m_document(document), m_units(units) {
    auto* layout = new QVBoxLayout(this);

    layout->addLayout(buildTopBar());

    m_pages = new QStackedWidget(this);
    m_pages->addWidget(buildPosePage());
    m_legs = new LegLengthPanel(document, units, m_pages);
    m_pages->addWidget(m_legs);
    layout->addWidget(m_pages, 1);

    connect(m_drive, &QComboBox::currentIndexChanged, m_pages, &QStackedWidget::setCurrentIndex);

    connect(m_home, &QPushButton::clicked, this, &PosePanel::goHome);
    connect(m_centre, &QPushButton::clicked, this, &PosePanel::centreRanges);
    connect(m_range, &QComboBox::currentIndexChanged, this, [this](int index) {
        applyUnits();
        refresh();
        const RangePreset& preset = rangePresets()[static_cast<std::size_t>(std::max(0, index))];
        m_legs->setRange(preset.linear_range, preset.micrometres);
        showRangeTip();
        emit rangePresetChanged(index);
    });
    connect(m_document, &DesignDocument::poseChanged, this, &PosePanel::refresh);
    connect(&m_units, &DisplayUnits::changed, this, [this] {
        relabelPresets();
        applyUnits();
        refresh();
    });
    connect(m_document, &DesignDocument::documentReplaced, this, [this] {
        for (Row& row : m_rows)
            row.centre = 0.0;
        refresh();
    });
    applyUnits();
    refresh();
    const RangePreset& preset = rangePresets()[static_cast<std::size_t>(kDefaultRangePreset)];
    m_legs->setRange(preset.linear_range, preset.micrometres);
}

QHBoxLayout* PosePanel::buildTopBar() {
    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Drive"), this));
    m_drive = new QComboBox(this);
    m_drive->setObjectName(QStringLiteral("poseDrive"));
    m_drive->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_drive->setMinimumContentsLength(5);
    m_drive->addItem(tr("Pose"));
    m_drive->addItem(tr("Leg lengths"));
    m_drive->setToolTip(tr("Pose: move the platform by its six pose coordinates (inverse kinematics). "
                           "Leg lengths: set the six leg lengths and let the forward kinematics find the "
                           "pose, keeping the current assembly mode; all assembly modes are listed."));
    top->addWidget(m_drive);
    top->addSpacing(12);
    top->addWidget(new QLabel(tr("Range"), this));
    m_range = new QComboBox(this);
    m_range->setObjectName(QStringLiteral("poseRange"));
    // The preset names are long; let the combo shrink with the dock (the popup shows them in full).
    m_range->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_range->setMinimumContentsLength(17); // "±100 mm, ±30 deg" whole
    for (const RangePreset& preset : rangePresets())
        m_range->addItem(presetLabel(preset, m_units.system()));
    m_range->setCurrentIndex(kDefaultRangePreset);
    showRangeTip();
    top->addWidget(m_range);
    m_home = new QPushButton(tr("Home"), this);
    m_home->setObjectName(QStringLiteral("poseHome"));
    m_home->setToolTip(tr("Return to the home pose (0, 0, h, 0, 0, 0) and centre the sliders on it."));
    m_centre = new QPushButton(tr("Centre"), this);
    m_centre->setObjectName(QStringLiteral("poseCentre"));
    m_centre->setToolTip(
        tr("Centre the slider ranges on the current pose, to explore a small range around it."));
    top->addWidget(m_home);
    top->addWidget(m_centre);
    top->addStretch(1);
    return top;
}

QWidget* PosePanel::buildPosePage() {
    // Translations on the left, rotations on the right.
    auto* posePage = new QWidget(m_pages);
    auto* grid = new QGridLayout(posePage);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(5, 1);
    grid->setColumnMinimumWidth(3, 16);
    for (int k = 0; k < 6; ++k) {
        Row& row = m_rows[static_cast<std::size_t>(k)];
        const PoseCoordinateSpec& coordinate = kPoseCoordinates[static_cast<std::size_t>(k)];
        const QString tip = toQString(coordinate.tooltip);
        row.label = new QLabel(toQString(coordinate.offset_label), posePage);
        row.label->setToolTip(tip);
        row.slider = new QSlider(Qt::Horizontal, posePage);
        row.slider->setObjectName(QStringLiteral("poseSlider_%1")
                                      .arg(toQString(kPoseCoordinateNames[static_cast<std::size_t>(k)])));
        row.slider->setRange(-kHalfPositions, kHalfPositions);
        row.slider->setPageStep(kHalfPositions / 10);
        row.slider->setToolTip(tip);
        row.slider->setMinimumWidth(40); // the spin boxes keep their width (SI: "-2.00000000 m")
        row.spin = new QDoubleSpinBox(posePage);
        row.spin->setObjectName(
            QStringLiteral("poseSpin_%1").arg(toQString(kPoseCoordinateNames[static_cast<std::size_t>(k)])));
        row.spin->setKeyboardTracking(false);
        row.spin->setAccelerated(true);
        row.spin->setToolTip(tip);
        row.spin->setAlignment(Qt::AlignRight);
        const int column = isLinear(k) ? 0 : 4;
        grid->addWidget(row.label, k % 3, column);
        grid->addWidget(row.slider, k % 3, column + 1);
        grid->addWidget(row.spin, k % 3, column + 2);

        Row* r = &row;
        connect(row.slider, &QSlider::sliderPressed, this,
                [this, r] { r->gesture = m_document->newGesture(); });
        connect(row.slider, &QSlider::sliderReleased, this, [r] { r->gesture = 0; });
        connect(row.slider, &QSlider::valueChanged, this, [this, r, k](int position) {
            m_document->setPoseCoordinate(k, sliderValue(k, position),
                                          r->slider->isSliderDown() ? r->gesture : 0);
        });
        connect(row.spin, &QDoubleSpinBox::valueChanged, this,
                [this, k](double shown) { m_document->setPoseCoordinate(k, shown / scale(k)); });
    }
    return posePage;
}

PosePanel::Drive PosePanel::drive() const {
    return m_drive->currentIndex() == 1 ? Drive::LegLengths : Drive::Pose;
}

void PosePanel::setDrive(Drive drive) {
    m_drive->setCurrentIndex(drive == Drive::LegLengths ? 1 : 0);
}

int PosePanel::rangePreset() const {
    return m_range->currentIndex();
}

void PosePanel::setRangePreset(int index) {
    if (index >= 0 && index < m_range->count())
        m_range->setCurrentIndex(index);
}

double PosePanel::range(int coordinate) const {
    const RangePreset& preset = rangePresets()[static_cast<std::size_t>(std::max(0, rangePreset()))];
    return isLinear(coordinate) ? preset.linear_range : preset.angular_range;
}

double PosePanel::scale(int coordinate) const {
    const UnitSystem system = m_units.system();
    const RangePreset& preset = rangePresets()[static_cast<std::size_t>(std::max(0, rangePreset()))];
    return isLinear(coordinate) ? linearUnit(preset, system).scale : angularUnit(preset, system).scale;
}

void PosePanel::relabelPresets() {
    for (int k = 0; k < m_range->count(); ++k)
        m_range->setItemText(k, presetLabel(rangePresets()[static_cast<std::size_t>(k)], m_units.system()));
    showRangeTip();
}

void PosePanel::showRangeTip() {
    // The combo narrows with the dock and elides its text: the tip says the whole choice.
    m_range->setToolTip(tr("%1: what each slider spans around its centre. The spin boxes accept any value.")
                            .arg(m_range->currentText()));
}

double PosePanel::sliderValue(int coordinate, int position) const {
    return m_rows[static_cast<std::size_t>(coordinate)].centre +
           range(coordinate) * static_cast<double>(position) / kHalfPositions;
}

void PosePanel::applyUnits() {
    const UnitSystem system = m_units.system();
    const RangePreset& preset = rangePresets()[static_cast<std::size_t>(std::max(0, rangePreset()))];
    for (int k = 0; k < 6; ++k) {
        Row& row = m_rows[static_cast<std::size_t>(k)];
        const bool linear = isLinear(k);
        const DisplayUnit unit = linear ? linearUnit(preset, system) : angularUnit(preset, system);
        const double limit = (linear ? kLinearLimit : kAngularLimit) * unit.scale;
        const QSignalBlocker block(row.spin);
        row.spin->setDecimals(unit.decimals);
        row.spin->setRange(-limit, limit);
        row.spin->setSuffix(QStringLiteral(" ") + unit.symbol);
        row.spin->setSingleStep(range(k) * unit.scale / 100.0);
    }
}

void PosePanel::refresh() {
    const Pose& offset = m_document->poseOffset();
    for (int k = 0; k < 6; ++k) {
        Row& row = m_rows[static_cast<std::size_t>(k)];
        const double position = std::round((offset[k] - row.centre) / range(k) * kHalfPositions);
        const QSignalBlocker blockSlider(row.slider);
        const QSignalBlocker blockSpin(row.spin);
        // Keep the slider where the user holds it: the position maps to this very value.
        if (!row.slider->isSliderDown())
            row.slider->setValue(
                static_cast<int>(std::clamp(position, -1.0 * kHalfPositions, 1.0 * kHalfPositions)));
        row.spin->setValue(offset[k] * scale(k));
    }
}

void PosePanel::centreRanges() {
    const Pose& offset = m_document->poseOffset();
    for (int k = 0; k < 6; ++k)
        m_rows[static_cast<std::size_t>(k)].centre = offset[k];
    refresh();
    m_legs->centreRanges();
}

void PosePanel::goHome() {
    for (Row& row : m_rows)
        row.centre = 0.0;
    m_document->goHome();
    refresh();
    m_legs->centreOnHome();
}

} // namespace stewart::widgets
