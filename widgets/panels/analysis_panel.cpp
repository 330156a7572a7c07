#include "stewart/widgets/panels/analysis_panel.h"

#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/format.h"

#include "stewart/support/worker_pool.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <numbers>

namespace stewart::widgets {

namespace {

//! The coarse first pass [relative standard error].
constexpr double kCoarseTolerance = 0.05;

using Figures = AnalysisPanel::Figures;

//! One pass: both volumes and DI/GCI to `tolerance`, stopping early when asked.
Figures computeFigures(const Design& design, const Pose& pose, const Vector6& half_ranges, double tolerance,
                       std::stop_token stop, WorkerPool* pool) {
    Figures f;
    f.tolerance = tolerance;
    for (const auto kind : {workspace::WorkspaceKind::Position, workspace::WorkspaceKind::Orientation}) {
        if (stop.stop_requested())
            return f;
        workspace::WorkspaceOptions options;
        options.kind = kind;
        options.pose = pose;
        options.tolerance = tolerance;
        auto r = workspace::reachableWorkspace(design, options, stop, pool);
        if (!r.ok()) {
            for (Problem p : r.problems) {
                p.path = std::string(workspace::workspaceKindName(kind)) + " workspace" +
                         (p.path.empty() ? "" : ": " + p.path);
                f.problems.push_back(p);
            }
            continue;
        }
        (kind == workspace::WorkspaceKind::Position ? f.position : f.orientation) = std::move(*r.value);
    }
    if (stop.stop_requested())
        return f;
    workspace::DexterityOptions options;
    options.pose = pose;
    options.half_ranges = half_ranges;
    options.tolerance = tolerance;
    auto d = workspace::dexterity(design, options, stop, pool);
    if (d.ok())
        f.dexterity = std::move(*d.value);
    else
        f.problems.insert(f.problems.end(), d.problems.begin(), d.problems.end());
    return f;
}

QString plusMinus(double value, double error, double scale, const QString& unit, int significant = 4) {
    return QStringLiteral("%1 ± %2 %3")
        .arg(formatNumber(value * scale, significant), formatNumber(error * scale, 2), unit);
}

} // namespace

namespace {

//! Show region box `k` (x y z, rx ry rz) in `system`, holding `si_value` [m or rad].
void setRegionUnit(QDoubleSpinBox* box, int k, UnitSystem system, double si_value) {
    const bool linear = k < 3;
    const DisplayUnit unit = linear ? millimetres(system, 2) : degrees(system, 2);
    box->setDecimals(unit.decimals);
    // Up to 0.5 m and 90 deg; steps of 1 mm and 0.5 deg, in the unit shown.
    box->setRange(0.0, linear ? 0.5 * unit.scale : 0.5 * std::numbers::pi * unit.scale);
    box->setSingleStep(linear ? 1e-3 * unit.scale : 0.5 / 180.0 * std::numbers::pi * unit.scale);
    box->setSuffix(QStringLiteral(" ") + unit.symbol);
    box->setValue(si_value * unit.scale);
    box->setProperty("siScale", unit.scale); // the unit shown
}

} // namespace

AnalysisPanel::AnalysisPanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent)
    : QWidget(parent), m_document(document), m_units(units), m_pool(std::make_unique<WorkerPool>()),
      m_runner(JobRunner::WhenSuperseded::Stop) {
    setObjectName(QStringLiteral("analysisPanel"));
    auto* layout = new QVBoxLayout(this);

    auto* regionBox = new QGroupBox(tr("Region V* for the dexterity index: current pose ±"), this);
    regionBox->setToolTip(
        tr("The dexterity index is 1 / mean κ_F over this box of poses around the current "
           "pose (Stoughton & Arai). The GCI is the mean of 1/κ_F over its reachable part."));
    auto* region = new QFormLayout(regionBox);
    // The CLI's example region: ±10 mm and ±50 mrad.
    const double defaults[6] = {0.01, 0.01, 0.01, 0.05, 0.05, 0.05};
    for (int k = 0; k < 6; ++k) {
        auto* box = new QDoubleSpinBox(regionBox);
        box->setObjectName(
            QStringLiteral("region_%1").arg(toQString(kPoseCoordinates[static_cast<size_t>(k)].name)));
        setRegionUnit(box, k, m_units.system(), defaults[k]);
        box->setToolTip(tr("Half-range of V* along %1 (0 keeps it at the current pose)")
                            .arg(toQString(kPoseCoordinates[static_cast<size_t>(k)].name)));
        region->addRow(toQString(kPoseCoordinates[static_cast<size_t>(k)].name), box);
        m_region[static_cast<size_t>(k)] = box;
        m_half[static_cast<size_t>(k)] = defaults[k];
        connect(box, &QDoubleSpinBox::valueChanged, this, [this, box, k](double shown) {
            m_half[static_cast<size_t>(k)] = shown / box->property("siScale").toDouble();
            markStale();
        });
    }
    layout->addWidget(regionBox);

    auto* controls = new QHBoxLayout;
    m_tolerance = new QComboBox(this);
    m_tolerance->setObjectName(QStringLiteral("analysisTolerance"));
    m_tolerance->addItem(tr("2 % error"), 0.02);
    m_tolerance->addItem(tr("1 % error"), 0.01);
    m_tolerance->addItem(tr("0.5 % error"), 0.005);
    m_tolerance->setCurrentIndex(1);
    m_tolerance->setToolTip(tr("Target relative standard error of every figure. A coarse pass (5 %) is "
                               "shown first."));
    m_compute = new QPushButton(tr("Compute"), this);
    m_compute->setObjectName(QStringLiteral("analysisCompute"));
    m_compute->setToolTip(tr("Compute the workspace volumes, the dexterity index and the GCI of the current "
                             "design at the current pose, in the background."));
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setObjectName(QStringLiteral("analysisCancel"));
    m_cancel->setToolTip(tr("Stop; the figures computed so far stay on show."));
    m_cancel->setEnabled(false);
    controls->addWidget(m_tolerance, 1);
    controls->addWidget(m_compute);
    controls->addWidget(m_cancel);
    layout->addLayout(controls);

    m_state = new QLabel(tr("Not computed yet: press Compute."), this);
    m_state->setObjectName(QStringLiteral("analysisState"));
    m_state->setWordWrap(true);
    layout->addWidget(m_state);
    m_result = new QLabel(this);
    m_result->setObjectName(QStringLiteral("analysisResult"));
    m_result->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    m_result->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_result->setWordWrap(true);
    m_result->setToolTip(
        tr("Volumes: box volume × reachable fraction of randomised quasi-Monte-Carlo "
           "samples, ± the standard error over 16 replicas. Extents: the box of the reachable "
           "samples (a lower bound of the workspace's extent, within about one sample "
           "spacing). DI and GCI use κ_F, the study's Frobenius condition number."));
    layout->addWidget(m_result);
    layout->addStretch(1);

    connect(m_compute, &QPushButton::clicked, this, &AnalysisPanel::compute);
    connect(m_cancel, &QPushButton::clicked, this, &AnalysisPanel::cancel);
    connect(m_document, &DesignDocument::evaluationChanged, this, &AnalysisPanel::markStale);
    connect(&m_units, &DisplayUnits::changed, this, &AnalysisPanel::applyUnits);
}

AnalysisPanel::~AnalysisPanel() = default;

Vector6 AnalysisPanel::halfRanges() const {
    Vector6 h;
    for (int k = 0; k < 6; ++k)
        h[k] = m_half[static_cast<size_t>(k)];
    return h;
}

void AnalysisPanel::applyUnits() {
    const Vector6 half = halfRanges(); // as set: shown rounded, never rounded by a switch
    for (int k = 0; k < 6; ++k) {
        QDoubleSpinBox* box = m_region[static_cast<size_t>(k)];
        const QSignalBlocker block(box); // the same region: the figures stay valid
        setRegionUnit(box, k, m_units.system(), half[k]);
    }
    if (m_figures) {
        const QString state = m_state->text();
        show(*m_figures, true);
        m_state->setText(state);
    }
}

bool AnalysisPanel::isRunning() const {
    return m_runner.isBusy();
}

void AnalysisPanel::compute() {
    const double tolerance = m_tolerance->currentData().toDouble();
    m_stale = false;
    m_cancel->setEnabled(true);
    m_state->setText(tr("Computing (coarse first)…"));
    m_runner.start<Figures>(
        "analysis",
        [design = m_document->design(), pose = m_document->pose(), half = halfRanges(), tolerance,
         pool = m_pool.get()](JobControl<Figures>& job) {
            job.report(computeFigures(design, pose, half, std::max(tolerance, kCoarseTolerance),
                                      job.stopToken(), pool));
            if (tolerance >= kCoarseTolerance || job.stopRequested())
                return Figures{};
            return computeFigures(design, pose, half, tolerance, job.stopToken(), pool);
        },
        [this](const Figures& coarse) { show(coarse, false); },
        [this](JobOutcome<Figures> outcome) {
            m_cancel->setEnabled(false);
            if (!outcome.ok()) {
                m_state->setText(tr("Failed: %1").arg(formatProblems(outcome.problems)));
            } else if (outcome.stopped) {
                m_state->setText(tr("Cancelled: the figures on show are the coarse ones (%1 % error).")
                                     .arg(kCoarseTolerance * 100));
            } else if (outcome.value->tolerance > 0) {
                show(*outcome.value, true);
            } else {
                m_state->setText(tr("Done."));
            }
            emit computed();
        });
}

void AnalysisPanel::cancel() {
    m_runner.cancel();
}

void AnalysisPanel::markStale() {
    if (!m_figures || m_stale)
        return;
    m_stale = true;
    m_state->setText(tr("The design, the pose or the region changed: the figures below are out of date. "
                        "Compute again."));
}

void AnalysisPanel::show(const Figures& f, bool final) {
    m_figures = f;
    QStringList lines;
    auto volume = [&](const char* title, const std::optional<workspace::WorkspaceVolume>& v, bool position) {
        if (!v) {
            lines << tr("%1: —").arg(tr(title));
            return;
        }
        const DisplayUnit cubic = displayUnit(Dimension::Volume, m_units.system(), 3);
        // The orientation workspace's volume is in rad³ in both systems (no engineering unit for it).
        lines << tr("%1: %2").arg(tr(title),
                                  position ? plusMinus(v->volume, v->volume_error, cubic.scale, cubic.symbol)
                                           : plusMinus(v->volume, v->volume_error, 1.0, tr("rad³")));
        const auto coords = workspace::workspaceCoordinates(v->kind);
        for (size_t k = 0; k < coords.size(); ++k) {
            const DisplayUnit unit =
                coords[k] < 3 ? millimetres(m_units.system(), 2) : degrees(m_units.system(), 2);
            lines << tr("  %1 from %2 to %3")
                         .arg(toQString(kPoseCoordinates[static_cast<size_t>(coords[k])].name),
                              formatQuantity(v->extent.minimum[k], unit),
                              formatQuantity(v->extent.maximum[k], unit));
        }
    };
    volume("Position workspace", f.position, true);
    volume("Orientation workspace", f.orientation, false);
    if (f.dexterity) {
        const auto& d = *f.dexterity;
        lines << tr("Dexterity index DI (κ_F): %1")
                     .arg(plusMinus(d.dexterity_index, d.dexterity_index_error, 1.0, QString()));
        lines << (d.global_conditioning_index
                      ? tr("GCI (mean 1/κ_F, reachable part of V*): %1")
                            .arg(plusMinus(*d.global_conditioning_index, d.global_conditioning_index_error,
                                           1.0, QString()))
                      : tr("GCI: — (no reachable sample in V*)"));
        lines << tr("  V* reachable: %1 %, %2 samples")
                     .arg(formatNumber(d.reachable_fraction * 100, 3))
                     .arg(d.samples);
    } else {
        lines << tr("Dexterity index DI: —");
    }
    for (const Problem& p : f.problems)
        lines << toQString(formatProblem(p));
    m_result->setText(lines.join(QLatin1Char('\n')));
    m_state->setText(final ? tr("Computed to %1 % relative error.").arg(f.tolerance * 100)
                           : tr("Coarse figures (%1 % error); refining…").arg(f.tolerance * 100));
}

QString AnalysisPanel::resultText() const {
    return m_result->text();
}

} // namespace stewart::widgets
