#include "stewart/widgets/panels/leg_length_panel.h"

#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/format.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace stewart::widgets {

namespace {

//! Spin boxes accept lengths up to this [m].
constexpr double kLengthLimit = 10.0;
//! A listed mode is the current pose when no coordinate differs by more than this [m, rad].
constexpr double kSamePoseTolerance = 1e-7;

//! Lengths closer than this are the same lengths [m] (a pose found by the forward kinematics has the
//! requested lengths to ~1e-12 m).
constexpr double kSameLengthTolerance = 1e-9;

bool sameLengths(const Vector6& a, const Vector6& b) {
    return (a - b).cwiseAbs().maxCoeff() <= kSameLengthTolerance;
}

bool samePose(const Pose& a, const Pose& b) {
    for (int k = 0; k < 6; ++k)
        if (!(std::abs(a[k] - b[k]) <= kSamePoseTolerance))
            return false;
    return true;
}

//! `value` with `decimals` decimals, never "-0.00".
QString fixed(double value, int decimals) {
    const double rounded = std::round(value * std::pow(10.0, decimals));
    return QString::number(rounded == 0.0 ? 0.0 : value, 'f', decimals);
}

enum Column { Mode, X, Y, Z, Rx, Ry, Rz, DetSign, Kappa, Reachable, ColumnCount };

} // namespace

LegLengthPanel::LegLengthPanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent)
    : QWidget(parent), m_document(document), m_units(units), m_runner(JobRunner::WhenSuperseded::Finish) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);

    auto* left = new QVBoxLayout;
    auto* grid = new QGridLayout;
    grid->setColumnStretch(1, 1);
    grid->setVerticalSpacing(2);
    for (int leg = 0; leg < kLegCount; ++leg) {
        Row& row = m_rows[static_cast<std::size_t>(leg)];
        const QString tip =
            tr("Length ℓ%1 of leg %1, joint centre to joint centre. Moving it drives the platform through "
               "the forward kinematics, keeping the current assembly mode.")
                .arg(leg + 1);
        row.label = new QLabel(tr("ℓ%1").arg(leg + 1), this);
        row.label->setToolTip(tip);
        row.slider = new QSlider(Qt::Horizontal, this);
        row.slider->setObjectName(QStringLiteral("legSlider_%1").arg(leg + 1));
        row.slider->setRange(-kHalfPositions, kHalfPositions);
        row.slider->setPageStep(kHalfPositions / 10);
        row.slider->setToolTip(tip);
        row.slider->setMinimumWidth(60);
        row.spin = new QDoubleSpinBox(this);
        row.spin->setObjectName(QStringLiteral("legSpin_%1").arg(leg + 1));
        row.spin->setKeyboardTracking(false);
        row.spin->setAccelerated(true);
        row.spin->setToolTip(tip);
        row.spin->setAlignment(Qt::AlignRight);
        grid->addWidget(row.label, leg, 0);
        grid->addWidget(row.slider, leg, 1);
        grid->addWidget(row.spin, leg, 2);

        Row* r = &row;
        connect(row.slider, &QSlider::sliderPressed, this,
                [this, r] { r->gesture = m_document->newGesture(); });
        connect(row.slider, &QSlider::sliderReleased, this, [this, r] {
            r->gesture = 0;
            refresh(); // the slider shows where the platform went (it may have stopped short)
        });
        connect(row.slider, &QSlider::valueChanged, this, [this, r, leg](int position) {
            drive(leg, sliderValue(leg, position), r->slider->isSliderDown() ? r->gesture : 0);
        });
        connect(row.spin, &QDoubleSpinBox::valueChanged, this,
                [this, leg](double shown) { drive(leg, shown / millimetres(m_units.system()).scale, 0); });
    }
    left->addLayout(grid);
    m_warning = new QLabel(this);
    m_warning->setObjectName(QStringLiteral("legDriveWarning"));
    m_warning->setWordWrap(true);
    m_warning->setTextInteractionFlags(Qt::TextSelectableByMouse);
    left->addWidget(m_warning);
    left->addStretch(1);
    layout->addLayout(left, 2);

    auto* right = new QVBoxLayout;
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("assemblyModesSummary"));
    m_summary->setWordWrap(true);
    m_summary->setToolTip(tr(
        "Every pose with these six leg lengths, found by a parameter homotopy (docs/forward-kinematics.md). "
        "Select a row to move the platform to that assembly mode."));
    right->addWidget(m_summary);
    right->addWidget(buildModesTable(), 1);
    layout->addLayout(right, 3);

    connectDocument();
    setRange(m_halfSpan, false);
    centreOnHome();
}

void LegLengthPanel::connectDocument() {
    connect(m_table, &QTableWidget::cellClicked, this, [this](int row, int) { selectMode(row); });
    connect(m_document, &DesignDocument::evaluationChanged, this, [this] {
        refresh();
        if (isVisible())
            refreshModes();
    });
    connect(m_document, &DesignDocument::documentReplaced, this, [this] {
        centreOnHome();
        m_lastDriveShown = false;
        showWarning(nullptr);
    });
    connect(m_document, &DesignDocument::designChanged, this, [this] {
        m_modesLengths = Vector6::Constant(-1.0); // the same lengths have other modes now
        m_table->setEnabled(false);
    });
    connect(&m_units, &DisplayUnits::changed, this, [this] {
        setRange(m_halfSpan, m_fine);
        setTableHeaders();
        showModes();
    });
}

QTableWidget* LegLengthPanel::buildModesTable() {
    m_table = new QTableWidget(0, ColumnCount, this);
    m_table->setObjectName(QStringLiteral("assemblyModesTable"));
    setTableHeaders();
    m_table->horizontalHeaderItem(DetSign)->setToolTip(
        tr("Sign of det J: which side of the singularity the mode lies on."));
    m_table->horizontalHeaderItem(Kappa)->setToolTip(tr("Condition number κ₂ of the weighted Jacobian J'."));
    m_table->verticalHeader()->setVisible(false);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
    m_table->setAlternatingRowColors(true);
    m_table->setMinimumHeight(90);
    return m_table;
}

void LegLengthPanel::setTableHeaders() {
    const QString mm = millimetres(m_units.system()).symbol;
    const QString deg = degrees(m_units.system()).symbol;
    m_table->setHorizontalHeaderLabels({tr("Mode"), tr("x [%1]").arg(mm), tr("y [%1]").arg(mm),
                                        tr("z [%1]").arg(mm), tr("rx [%1]").arg(deg), tr("ry [%1]").arg(deg),
                                        tr("rz [%1]").arg(deg), tr("det J"), tr("κ₂(J')"), tr("Reachable")});
}

void LegLengthPanel::setRange(double half_span, bool fine) {
    m_halfSpan = half_span;
    m_fine = fine;
    const DisplayUnit unit = millimetres(m_units.system(), fine ? 4 : 3);
    for (Row& row : m_rows) {
        const QSignalBlocker block(row.spin);
        row.spin->setDecimals(unit.decimals);
        row.spin->setSuffix(QStringLiteral(" ") + unit.symbol);
        row.spin->setRange(0.0, kLengthLimit * unit.scale);
        row.spin->setSingleStep(half_span * unit.scale / 100.0);
    }
    refresh();
}

double LegLengthPanel::sliderValue(int leg, int position) const {
    return m_rows[static_cast<std::size_t>(leg)].centre +
           m_halfSpan * static_cast<double>(position) / kHalfPositions;
}

void LegLengthPanel::centreRanges() {
    const Vector6& lengths = m_document->evaluation().legs.lengths;
    for (int leg = 0; leg < kLegCount; ++leg)
        m_rows[static_cast<std::size_t>(leg)].centre = lengths[leg];
    refresh();
}

void LegLengthPanel::centreOnHome() {
    const Vector6 home = legLengths(m_document->design(), m_document->design().homePose());
    for (int leg = 0; leg < kLegCount; ++leg)
        m_rows[static_cast<std::size_t>(leg)].centre = home[leg];
    refresh();
}

DesignDocument::LegDrive LegLengthPanel::driveTo(const Vector6& lengths, quint64 gesture) {
    const DesignDocument::LegDrive result = m_document->driveLegLengths(lengths, gesture);
    m_lastDrive = result;
    m_lastDriveShown = result.status != ContinuationStatus::Completed;
    showWarning(&result);
    return result;
}

void LegLengthPanel::drive(int leg, double length, quint64 gesture) {
    Vector6 lengths = m_document->evaluation().legs.lengths;
    lengths[leg] = length;
    driveTo(lengths, gesture);
    if (gesture == 0)
        refresh(); // a typed value the platform could not reach shows where it stopped
}

void LegLengthPanel::refresh() {
    const Vector6& lengths = m_document->evaluation().legs.lengths;
    const double scale = millimetres(m_units.system()).scale;
    for (int leg = 0; leg < kLegCount; ++leg) {
        Row& row = m_rows[static_cast<std::size_t>(leg)];
        const QSignalBlocker blockSlider(row.slider);
        const QSignalBlocker blockSpin(row.spin);
        if (!row.slider->isSliderDown()) {
            const double position = std::round((lengths[leg] - row.centre) / m_halfSpan * kHalfPositions);
            row.slider->setValue(
                static_cast<int>(std::clamp(position, -1.0 * kHalfPositions, 1.0 * kHalfPositions)));
        }
        row.spin->setValue(lengths[leg] * scale);
    }
    showWarning(m_lastDriveShown ? &m_lastDrive : nullptr);
    if (!m_modes.empty()) {
        const int current = currentModeRow();
        const QSignalBlocker block(m_table);
        if (current >= 0)
            m_table->selectRow(current);
        else
            m_table->clearSelection();
        for (int row = 0; row < m_table->rowCount(); ++row)
            if (QTableWidgetItem* item = m_table->item(row, Mode))
                item->setText(row == current ? tr("%1 (current)").arg(row + 1) : QString::number(row + 1));
    }
}

void LegLengthPanel::showWarning(const DesignDocument::LegDrive* drive) {
    QStringList lines;
    if (drive != nullptr) {
        const QString where = tr("%1 % of the way to the requested lengths")
                                  .arg(QString::number(100.0 * drive->reached, 'f', 1));
        const QString kappa = drive->inverse_condition_number_2 > 0.0
                                  ? formatNumber(1.0 / drive->inverse_condition_number_2, 3)
                                  : tr("∞");
        switch (drive->status) {
        case ContinuationStatus::Completed:
            break;
        case ContinuationStatus::ApproachedSingularity:
            lines << tr("Stopped before a singularity at %1: κ₂(J') = %2 exceeds the limit of %3. "
                        "Drive the legs another way or select another assembly mode.")
                         .arg(where, kappa, formatNumber(ContinuationOptions{}.condition_number_2_limit, 2));
            break;
        case ContinuationStatus::CrossedSingularity:
            lines << tr("Stopped at a singularity at %1: det J changes sign there, so the assembly mode "
                        "cannot be followed past it.")
                         .arg(where);
            break;
        case ContinuationStatus::LostMode:
            lines
                << tr("Stopped at %1: the assembly mode ceases to be real beyond it (no pose continues it).")
                       .arg(where);
            break;
        case ContinuationStatus::StartNotOnPath:
            lines << tr("Not moved: the current pose could not be solved again from its own leg lengths.");
            break;
        case ContinuationStatus::InvalidPath:
            lines << (drive->impossible
                          ? tr("Not moved: no pose has these leg lengths (two legs differ by more than "
                               "their joints' distances on both plates allow).")
                          : tr("Not moved: leg lengths must be finite and greater than 0 mm."));
            break;
        }
    }
    const std::optional<double> kappa = m_document->evaluation().conditionNumber2();
    if (!kappa)
        lines << tr("The current pose is singular.");
    else if (*kappa > kWarningCondition)
        lines << tr("Approaching a singularity: κ₂(J') = %1 here (warning from %2).")
                     .arg(formatNumber(*kappa, 3), formatNumber(kWarningCondition, 2));
    m_warning->setText(lines.join(QLatin1Char('\n')));
    m_warning->setVisible(!lines.isEmpty());
}

void LegLengthPanel::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    refreshModes();
}

void LegLengthPanel::refreshModes() {
    const Vector6 lengths = m_document->evaluation().legs.lengths;
    if (sameLengths(lengths, m_modesLengths))
        return;
    m_modesLengths = lengths;
    m_summary->setText(tr("Assembly modes: computing…"));
    m_table->setEnabled(false); // the rows are of other lengths until the new ones arrive
    m_runner.start(
        "assembly modes",
        [design = m_document->design(), lengths](JobControl<NoProgress>&) {
            return assemblyModes(design, lengths);
        },
        [this, lengths](JobOutcome<AssemblyModesResult> outcome) {
            if (m_runner.hasPending() || !sameLengths(lengths, m_modesLengths))
                return; // a newer request replaces it
            m_table->setEnabled(true);
            if (!outcome.ok()) {
                m_summary->setText(toQString(formatProblem(outcome.problems.front())));
                m_modes.clear();
                m_table->setRowCount(0);
            } else {
                m_result = std::move(*outcome.value);
                m_modes = m_result.solutions;
                showModes();
            }
            emit modesUpdated();
        });
}

void LegLengthPanel::showModes() {
    const QSignalBlocker block(m_table);
    m_table->setRowCount(static_cast<int>(m_modes.size()));
    const DisplayUnit mm = millimetres(m_units.system(), 2), deg = degrees(m_units.system(), 2);
    for (int row = 0; row < static_cast<int>(m_modes.size()); ++row) {
        const AssemblyMode& mode = m_modes[static_cast<std::size_t>(row)];
        auto set = [&](int column, const QString& text) {
            auto* item = new QTableWidgetItem(text);
            item->setTextAlignment(column == Mode ? Qt::AlignLeft | Qt::AlignVCenter
                                                  : Qt::AlignRight | Qt::AlignVCenter);
            if (!mode.reachable)
                item->setToolTip(
                    tr("Violates %n limit(s)", nullptr, static_cast<int>(mode.violations.size())));
            m_table->setItem(row, column, item);
        };
        set(Mode, QString::number(row + 1));
        set(X, fixed(mode.pose.x * mm.scale, mm.decimals));
        set(Y, fixed(mode.pose.y * mm.scale, mm.decimals));
        set(Z, fixed(mode.pose.z * mm.scale, mm.decimals));
        set(Rx, fixed(mode.pose.rx * deg.scale, deg.decimals));
        set(Ry, fixed(mode.pose.ry * deg.scale, deg.decimals));
        set(Rz, fixed(mode.pose.rz * deg.scale, deg.decimals));
        set(DetSign, mode.det_jacobian_sign > 0
                         ? QStringLiteral("+")
                         : (mode.det_jacobian_sign < 0 ? QStringLiteral("−") : QStringLiteral("0")));
        set(Kappa, formatOptional(mode.condition_number_2, tr("singular"), 4));
        set(Reachable, mode.reachable ? tr("yes") : tr("no"));
    }
    QString summary = tr("Assembly modes: %n real", nullptr, static_cast<int>(m_modes.size()));
    summary += tr(", %n complex", nullptr, m_result.complex_count);
    if (m_result.at_infinity_count > 0)
        summary += tr(", %n at infinity", nullptr, m_result.at_infinity_count);
    switch (m_result.status) {
    case AssemblyModesStatus::Complete:
        break;
    case AssemblyModesStatus::Incomplete:
        summary += tr(" — incomplete: %n path(s) failed, some modes may be missing", nullptr,
                      m_result.failed_path_count + m_result.duplicate_count);
        break;
    case AssemblyModesStatus::ArchitectureSingular:
        summary += tr(" — this design is architecture-singular: its poses form curves, not isolated modes");
        break;
    default:
        summary += tr(" — ") + toQString(enumName(m_result.status));
        break;
    }
    m_summary->setText(summary);
    refresh();
}

int LegLengthPanel::currentModeRow() const {
    if (!sameLengths(m_document->evaluation().legs.lengths, m_modesLengths))
        return -1;
    const Pose now = m_document->pose();
    for (int row = 0; row < static_cast<int>(m_modes.size()); ++row)
        if (samePose(m_modes[static_cast<std::size_t>(row)].pose, now))
            return row;
    return -1;
}

void LegLengthPanel::selectMode(int row) {
    // Only a table of the current lengths and design is selectable, and the current row is no move.
    if (row < 0 || row >= static_cast<int>(m_modes.size()) || m_runner.isBusy() ||
        !sameLengths(m_document->evaluation().legs.lengths, m_modesLengths) || row == currentModeRow())
        return;
    Pose offset = m_modes[static_cast<std::size_t>(row)].pose;
    offset.z -= m_document->design().home_height;
    m_lastDriveShown = false;
    m_document->setPoseOffset(offset, tr("Select assembly mode %1").arg(row + 1));
}

} // namespace stewart::widgets
