#include "stewart/widgets/dynamics/dynamics_panel.h"

#include "stewart/control/trajectory_csv.h"
#include "stewart/io/design_file.h"
#include "stewart/widgets/document/save_file_name.h"
#include "stewart/widgets/dynamics/dynamics_plots.h"
#include "stewart/widgets/dynamics/dynamics_reference_form.h"
#include "stewart/widgets/dynamics/dynamics_replay.h"
#include "stewart/widgets/dynamics/dynamics_summary.h"
#include "stewart/widgets/panels/design_panel.h"
#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/format.h"
#include "stewart/widgets/panels/png_export.h"
#include "stewart/widgets/panels/vertical_scroll_area.h"

#include <QFile>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QTabWidget>
#include <QVBoxLayout>

#include <cmath>
#include <filesystem>

namespace stewart::widgets {

namespace {

DesignPanel* makeParameters(DesignDocument* document, const DisplayUnits& units, QWidget* parent) {
    // The strut, sensor, controller and environment rows of the parameter table (undoable, saved in the
    // design file), like every other value; they relabel themselves when the units change.
    auto* panel = new DesignPanel(
        document,
        DesignPanel::Options{.groups = &DesignPanel::isDynamicsGroup, .show_name = false, .units = &units},
        parent);
    panel->setObjectName(QStringLiteral("dynamicsParameters"));
    return panel;
}

} // namespace

DynamicsPanel::DynamicsPanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent)
    : QWidget(parent), m_document(document), m_units(&units),
      m_controller(new DynamicsController(document, this)) {
    // What to run and Run itself stay in view; below them the results (the plots take the height) and the
    // parameter rows share the space as two tabs, so at 1280 × 720 neither is squeezed.
    auto* layout = new QVBoxLayout(this);
    m_form = new DynamicsReferenceForm(document->design(), units.system(), this);
    layout->addWidget(m_form);
    layout->addLayout(buildButtons());
    m_sections = new QTabWidget(this);
    m_sections->setObjectName(QStringLiteral("dynamicsSections"));
    m_sections->setDocumentMode(true);
    m_sections->addTab(buildResults(), tr("Results"));
    m_parameters = makeParameters(document, units, nullptr);
    auto* parameters = new VerticalScrollArea(m_parameters, m_sections);
    parameters->setObjectName(QStringLiteral("dynamicsParametersScroll"));
    m_sections->addTab(parameters, tr("Struts, sensors, control"));
    m_sections->setTabToolTip(1, tr("The strut, sensor, controller and environment values of the design "
                                    "(undoable, saved in the design file)."));
    layout->addWidget(m_sections, 1);

    connectController();
    connect(m_plots, &DynamicsPlots::drawn, this, [this] {
        for (; m_runsToAnnounce > 0; --m_runsToAnnounce)
            emit runFinished();
    });
    connect(m_document, &DesignDocument::poseChanged, this, &DynamicsPanel::stopReplay);
    connect(m_units, &DisplayUnits::changed, this, &DynamicsPanel::unitsChanged);
    showResults();
}

QWidget* DynamicsPanel::buildResults() {
    auto* page = new QWidget(this);
    auto* layout = new QVBoxLayout(page);
    layout->setContentsMargins(0, 0, 0, 0);
    m_summary = new QLabel(page);
    m_summary->setObjectName(QStringLiteral("dynamicsSummary"));
    m_summary->setWordWrap(true);
    m_summary->setTextFormat(Qt::RichText);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_summary->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    // The summary above the plots, each scrolling or shrinking as the user moves the handle between them.
    auto* split = new QSplitter(Qt::Vertical, page);
    split->setObjectName(QStringLiteral("dynamicsResultsSplitter"));
    split->setChildrenCollapsible(false);
    split->addWidget(new VerticalScrollArea(m_summary, split));
    m_plots = new DynamicsPlots(split);
    split->addWidget(m_plots);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 3);
    layout->addWidget(split, 1);
    layout->addLayout(buildExportAndReplay());
    return page;
}

DynamicsPanel::~DynamicsPanel() = default;

QLayout* DynamicsPanel::buildButtons() {
    auto* buttons = new QHBoxLayout;
    m_run = new QPushButton(tr("Run"), this);
    m_run->setObjectName(QStringLiteral("dynamicsRun"));
    m_run->setToolTip(tr("Simulate the run and compute the modes and the frequency response."));
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setObjectName(QStringLiteral("dynamicsCancel"));
    m_cancel->setEnabled(false);
    m_tune = new QPushButton(tr("Tune"), this);
    m_tune->setObjectName(QStringLiteral("dynamicsTune"));
    m_tune->setToolTip(tr("Propose PID gains for the required bandwidth on the linear model, check them by "
                          "simulation, and apply them (one undo step)."));
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 100);
    m_progress->setVisible(false);
    buttons->addWidget(m_run);
    buttons->addWidget(m_cancel);
    buttons->addWidget(m_tune);
    buttons->addWidget(m_progress, 1);
    connect(m_run, &QPushButton::clicked, this, &DynamicsPanel::run);
    connect(m_cancel, &QPushButton::clicked, this, &DynamicsPanel::cancel);
    connect(m_tune, &QPushButton::clicked, this, &DynamicsPanel::tune);
    return buttons;
}

QLayout* DynamicsPanel::buildExportAndReplay() {
    auto* row = new QHBoxLayout;
    m_export = new QPushButton(tr("Export…"), this);
    m_export->setObjectName(QStringLiteral("dynamicsExport"));
    m_export->setToolTip(tr("Export the plot or table shown as PNG, SVG or CSV, or the simulated run's "
                            "trajectory (time, pose, leg lengths) as CSV."));
    connect(m_export, &QPushButton::clicked, this, &DynamicsPanel::exportInteractively);
    row->addWidget(m_export);
    // Replay of the simulated motion in the 3D view, magnified.
    m_replay = new DynamicsReplay(this);
    row->addWidget(m_replay, 1);
    connect(m_replay, &DynamicsReplay::poseChanged, this, &DynamicsPanel::replayPoseChanged);
    connect(m_replay, &DynamicsReplay::ended, this, &DynamicsPanel::replayEnded);
    connect(m_replay, &DynamicsReplay::timeShown, m_plots, &DynamicsPlots::showTimeCursor);
    connect(m_replay, &DynamicsReplay::ended, m_plots, &DynamicsPlots::hideTimeCursor);
    return row;
}

void DynamicsPanel::connectController() {
    connect(m_controller, &DynamicsController::busyChanged, this, &DynamicsPanel::setBusy);
    connect(m_controller, &DynamicsController::progressed, this, [this](double fraction) {
        m_progress->setValue(static_cast<int>(std::lround(100.0 * fraction)));
    });
    connect(m_controller, &DynamicsController::runDelivered, this, [this] {
        showRun();
        ++m_runsToAnnounce; // once its series are drawn
    });
    connect(m_controller, &DynamicsController::becameStale, this, &DynamicsPanel::showResults);
    connect(m_controller, &DynamicsController::cleared, this, &DynamicsPanel::showRun);
    connect(m_controller, &DynamicsController::tuneFinished, this, [this] {
        m_summary->setText(
            dynamicsSummaryHtml(lastRun(), isStale(), m_controller->tuneNote(), m_units->system()));
        emit tuneFinished();
    });
}

void DynamicsPanel::exportInteractively() {
    const int index = m_plots->currentIndex();
    const QString tab = m_plots->tabText(index);
    const QString trajectory = tr("Trajectory of the run: time, poses, leg lengths (*.csv)");
    const QString filters =
        (index == DynamicsPlots::ModesTab ? tr("CSV (*.csv)")
                                          : tr("PNG image (*.png);;SVG (*.svg);;CSV (*.csv)")) +
        QStringLiteral(";;") + trajectory;
    QString chosenFilter;
    const QString path = askSaveFileName(this, tr("Export %1").arg(tab), QString(), filters, &chosenFilter);
    if (path.isEmpty())
        return;
    QString failure;
    if (chosenFilter == trajectory) {
        failure = exportTrajectory(path, true);
    } else {
        // A PNG's layout size and resolution, asked as the heat map asks them.
        PngExportChoice png{.size = kPlotExportSize, .scale = 2.0};
        if (QFileInfo(path).suffix().compare(QLatin1String("png"), Qt::CaseInsensitive) == 0) {
            const auto chosen = askPngExport(this, tr("Export %1 as PNG").arg(tab), png);
            if (!chosen)
                return;
            png = *chosen;
        }
        failure = exportPlot(index, path, true, png.size, png.scale); // the dialog asked before replacing
    }
    if (!failure.isEmpty())
        QMessageBox::warning(this, tr("Export failed"), failure);
}

QComboBox* DynamicsPanel::kindBox() const {
    return m_form->kindBox();
}
QComboBox* DynamicsPanel::axisBox() const {
    return m_form->axisBox();
}
QDoubleSpinBox* DynamicsPanel::amplitudeBox() const {
    return m_form->amplitudeBox();
}
QDoubleSpinBox* DynamicsPanel::frequencyBox() const {
    return m_form->frequencyBox();
}
QDoubleSpinBox* DynamicsPanel::durationBox() const {
    return m_form->durationBox();
}
QTableWidget* DynamicsPanel::modesTable() const {
    return m_plots->modesTable();
}
QTabWidget* DynamicsPanel::plots() const {
    return m_plots;
}
QChartView* DynamicsPanel::chartView(int index) const {
    return m_plots->chartView(index);
}
QPushButton* DynamicsPanel::playButton() const {
    return m_replay->playButton();
}
QSlider* DynamicsPanel::replaySlider() const {
    return m_replay->slider();
}
QDoubleSpinBox* DynamicsPanel::magnificationBox() const {
    return m_replay->magnificationBox();
}

QString DynamicsPanel::exportPlot(int index, const QString& path, bool overwrite, QSize size,
                                  double scale) const {
    return m_plots->exportPlot(index, path, overwrite, size, scale);
}

QString DynamicsPanel::exportTrajectory(const QString& path, bool overwrite) const {
    const DynamicsRun* last = lastRun();
    if (last == nullptr || !last->simulation)
        return tr("no simulated run to export: press Run first");
    const Problems problems =
        writeFileAtomically(std::filesystem::path(QFile::encodeName(path).toStdString()),
                            control::simulationCsv(*last->simulation), overwrite);
    return problems.empty() ? QString() : QString::fromStdString(formatProblem(problems.front()));
}

control::Reference DynamicsPanel::reference() const {
    return m_form->reference(m_document->pose());
}

void DynamicsPanel::setBusy(bool busy, const QString& what) {
    m_run->setEnabled(!busy);
    m_tune->setEnabled(!busy);
    m_cancel->setEnabled(busy);
    m_progress->setVisible(busy);
    m_progress->setValue(0);
    if (busy)
        m_progress->setFormat(what + QStringLiteral(" %p %"));
}

void DynamicsPanel::run() {
    m_sections->setCurrentIndex(0); // the results of what was asked
    m_controller->run(DynamicsRequest{.reference = reference(), .duration = m_form->duration()});
}

void DynamicsPanel::cancel() {
    m_controller->cancel();
}

void DynamicsPanel::tune() {
    m_sections->setCurrentIndex(0);
    m_controller->tune();
}

void DynamicsPanel::showRun() {
    const DynamicsRun* last = lastRun();
    m_replay->setRun(last != nullptr && last->simulation ? &*last->simulation : nullptr,
                     last != nullptr ? last->reference.start : m_document->pose());
    showResults();
}

void DynamicsPanel::showResults() {
    m_summary->setText(
        dynamicsSummaryHtml(lastRun(), isStale(), m_controller->tuneNote(), m_units->system()));
    m_plots->show(lastRun(), isStale(), m_units->system());
}

void DynamicsPanel::unitsChanged() {
    // The parameter rows follow the DisplayUnits themselves (the document is untouched).
    m_form->setUnitSystem(m_units->system());
    showResults(); // the same run, relabelled: not re-run, not stale
}

Pose DynamicsPanel::replayPose(int index) const {
    return m_replay->pose(index, m_document->pose());
}

double DynamicsPanel::suggestedMagnification() const {
    return m_replay->suggestedMagnification();
}

void DynamicsPanel::togglePlay() {
    m_replay->togglePlay();
}

void DynamicsPanel::showSample(int index) {
    m_replay->showSample(index);
}

void DynamicsPanel::stopReplay() {
    m_replay->stop();
}

} // namespace stewart::widgets
