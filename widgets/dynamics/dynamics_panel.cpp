#include "stewart/widgets/dynamics_panel.h"

#include "stewart/control/request_limits.h"
#include "stewart/control/trajectory_csv.h"
#include "stewart/io/design_file.h"
#include "stewart/widgets/design_panel.h"
#include "stewart/widgets/format.h"
#include "stewart/widgets/plot_decimation.h"
#include "stewart/widgets/png_export.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QMessageBox>
#include <QPainter>
#include <QPen>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QSignalBlocker>
#include <QSlider>
#include <QSvgGenerator>
#include <QTabWidget>
#include <QTableWidget>
#include <QTextStream>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <filesystem>
#include <numbers>
#include <stop_token>

namespace stewart::widgets {

namespace {

//! Display units of this panel: amplitudes and errors in µm / µrad, times in ms, forces in N.
const DisplayUnit kMicrometres{QStringLiteral("µm"), 1e6, 3};
const DisplayUnit kMicroradians{QStringLiteral("µrad"), 1e6, 3};
const DisplayUnit kMilliseconds{QStringLiteral("ms"), 1e3, 3};
const DisplayUnit kHertz{QStringLiteral("Hz"), 1.0, 1};
const DisplayUnit kNewtons{QStringLiteral("N"), 1.0, 2};

const DisplayUnit& axisUnit(int axis) {
    return kPoseCoordinates[static_cast<std::size_t>(axis)].angular ? kMicroradians : kMicrometres;
}

QString verdict(bool pass) {
    return pass ? QStringLiteral("<b style='color:#1b7a2f'>PASS</b>")
                : QStringLiteral("<b style='color:#b3261e'>FAIL</b>");
}

QChartView* makeChartView(QWidget* parent, const QString& name) {
    auto* view = new QChartView(new QChart, parent);
    view->setObjectName(name);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumSize(240, 160);
    view->chart()->legend()->setAlignment(Qt::AlignRight);
    return view;
}

//! Replace the chart's series and axes: x linear or logarithmic, titles with units.
void resetChart(QChart* chart, const QString& title) {
    chart->removeAllSeries();
    for (QAbstractAxis* axis : chart->axes()) {
        chart->removeAxis(axis); // gives the axis back to us (LeakSanitizer: every run leaked its axes)
        delete axis;
    }
    chart->setTitle(title);
}

void attach(QChart* chart, QAbstractSeries* series, QAbstractAxis* x, QAbstractAxis* y) {
    chart->addSeries(series);
    series->attachAxis(x);
    series->attachAxis(y);
}

//! Draw `view`'s chart into `painter` laid out at `size` (also when the view was never shown), then give the
//! chart its on-screen size back.
void renderChart(QPainter& painter, QChartView* view, const QSizeF& size) {
    QChart* chart = view->chart();
    const QRectF before = chart->geometry();
    chart->setGeometry(QRectF(QPointF(0, 0), size));
    if (QGraphicsLayout* layout = chart->layout())
        layout->activate();
    QCoreApplication::sendPostedEvents(chart);
    chart->scene()->render(&painter, QRectF(QPointF(0, 0), size), QRectF(QPointF(0, 0), size));
    chart->setGeometry(before);
    if (QGraphicsLayout* layout = chart->layout())
        layout->activate();
}

const QColor kLegColours[6] = {QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e), QColor(0x2c, 0xa0, 0x2c),
                               QColor(0xd6, 0x27, 0x28), QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b)};

} // namespace

DynamicsPanel::DynamicsPanel(DesignDocument* document, QWidget* parent)
    : QWidget(parent), m_document(document), m_runner(JobRunner::WhenSuperseded::Stop) {
    auto* layout = new QVBoxLayout(this);

    // The strut, sensor, controller and environment rows of the parameter table (undoable, saved in the
    // design file), like every other value.
    m_parameters = new DesignPanel(
        document, DesignPanel::Options{.groups = &DesignPanel::isDynamicsGroup, .show_name = false}, this);
    m_parameters->setObjectName(QStringLiteral("dynamicsParameters"));
    layout->addWidget(m_parameters);

    auto* form = new QFormLayout;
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
    m_axis->setCurrentIndex(2);
    auto* referenceRow = new QHBoxLayout;
    referenceRow->addWidget(m_kind);
    referenceRow->addWidget(new QLabel(tr("axis"), this));
    referenceRow->addWidget(m_axis);
    form->addRow(tr("Reference"), referenceRow);

    m_amplitude = new QDoubleSpinBox(this);
    m_amplitude->setObjectName(QStringLiteral("dynamicsAmplitude"));
    m_amplitude->setDecimals(3);
    m_amplitude->setRange(-1e5, 1e5);
    m_amplitude->setKeyboardTracking(false);
    m_amplitude->setToolTip(tr("Step size or sine amplitude, from the current pose."));
    form->addRow(tr("Amplitude"), m_amplitude);

    m_frequency = new QDoubleSpinBox(this);
    m_frequency->setObjectName(QStringLiteral("dynamicsFrequency"));
    m_frequency->setRange(0.01, 1e5);
    m_frequency->setDecimals(1);
    m_frequency->setSuffix(QStringLiteral(" Hz"));
    m_frequency->setValue(document->design().requirements.bandwidth);
    m_frequency->setToolTip(tr("Sine frequency, or the start f0 of the sweep."));
    m_frequencyEnd = new QDoubleSpinBox(this);
    m_frequencyEnd->setObjectName(QStringLiteral("dynamicsFrequencyEnd"));
    m_frequencyEnd->setRange(0.01, 1e5);
    m_frequencyEnd->setDecimals(1);
    m_frequencyEnd->setSuffix(QStringLiteral(" Hz"));
    m_frequencyEnd->setValue(2.0 * document->design().requirements.bandwidth);
    m_frequencyEnd->setToolTip(tr("End f1 of the sweep, reached at the end of the run."));
    auto* frequencyRow = new QHBoxLayout;
    frequencyRow->addWidget(m_frequency);
    frequencyRow->addWidget(new QLabel(tr("to"), this));
    frequencyRow->addWidget(m_frequencyEnd);
    form->addRow(tr("Frequency"), frequencyRow);

    m_duration = new QDoubleSpinBox(this);
    m_duration->setObjectName(QStringLiteral("dynamicsDuration"));
    m_duration->setRange(0.1, 60000.0);
    m_duration->setDecimals(1);
    m_duration->setSuffix(QStringLiteral(" ms"));
    m_duration->setValue(20.0);
    m_duration->setToolTip(tr("Simulated time."));
    form->addRow(tr("Duration"), m_duration);
    layout->addLayout(form);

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
    layout->addLayout(buttons);

    m_summary = new QLabel(tr("Run a simulation to see whether the design meets its requirements."), this);
    m_summary->setObjectName(QStringLiteral("dynamicsSummary"));
    m_summary->setWordWrap(true);
    m_summary->setTextFormat(Qt::RichText);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_summary);

    m_tabs = new QTabWidget(this);
    m_tabs->setObjectName(QStringLiteral("dynamicsPlots"));
    m_tabs->addTab(makeChartView(m_tabs, QStringLiteral("dynamicsPoseChart")), tr("Pose"));
    m_tabs->addTab(makeChartView(m_tabs, QStringLiteral("dynamicsErrorChart")), tr("Leg errors"));
    m_tabs->addTab(makeChartView(m_tabs, QStringLiteral("dynamicsForceChart")), tr("Forces"));
    m_tabs->addTab(makeChartView(m_tabs, QStringLiteral("dynamicsBodeChart")), tr("Bode"));
    m_modes = new QTableWidget(0, 3, m_tabs);
    m_modes->setObjectName(QStringLiteral("dynamicsModes"));
    m_modes->setHorizontalHeaderLabels({tr("Mode"), tr("Frequency [Hz]"), tr("Damping ratio")});
    m_modes->verticalHeader()->setVisible(false);
    m_modes->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_modes->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_tabs->addTab(m_modes, tr("Modes"));
    layout->addWidget(m_tabs, 1);

    // Replay of the simulated motion in the 3D view, magnified.
    auto* replay = new QHBoxLayout;
    m_export = new QPushButton(tr("Export…"), this);
    m_export->setObjectName(QStringLiteral("dynamicsExport"));
    m_export->setToolTip(tr("Export the plot or table shown as PNG, SVG or CSV, or the simulated run's "
                            "trajectory (time, pose, leg lengths) as CSV."));
    connect(m_export, &QPushButton::clicked, this, [this] {
        const int index = m_tabs->currentIndex();
        const QString trajectory = tr("Trajectory of the run: time, poses, leg lengths (*.csv)");
        const QString filters =
            (index == 4 ? tr("CSV (*.csv)") : tr("PNG image (*.png);;SVG (*.svg);;CSV (*.csv)")) +
            QStringLiteral(";;") + trajectory;
        QString chosenFilter;
        const QString path = QFileDialog::getSaveFileName(this, tr("Export %1").arg(m_tabs->tabText(index)),
                                                          QString(), filters, &chosenFilter);
        if (path.isEmpty())
            return;
        if (chosenFilter == trajectory) {
            const QString failure = exportTrajectory(path, true);
            if (!failure.isEmpty())
                QMessageBox::warning(this, tr("Export failed"), failure);
            return;
        }
        // A PNG's layout size and resolution, asked as the heat map asks them.
        PngExportChoice png{.size = kPlotExportSize, .scale = 2.0};
        if (QFileInfo(path).suffix().compare(QLatin1String("png"), Qt::CaseInsensitive) == 0) {
            const auto chosen = askPngExport(this, tr("Export %1 as PNG").arg(m_tabs->tabText(index)), png);
            if (!chosen)
                return;
            png = *chosen;
        }
        // The dialog has asked before replacing a file.
        const QString failure = exportPlot(index, path, true, png.size, png.scale);
        if (!failure.isEmpty())
            QMessageBox::warning(this, tr("Export failed"), failure);
    });
    replay->addWidget(m_export);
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
    m_magnification->setValue(1000.0);
    m_magnification->setToolTip(
        tr("The replay shows the motion from the start pose multiplied by this factor: 40 µm are invisible "
           "at plate scale."));
    m_replayTime = new QLabel(this);
    m_replayTime->setObjectName(QStringLiteral("dynamicsReplayTime"));
    replay->addWidget(m_play);
    replay->addWidget(m_scrub, 1);
    replay->addWidget(m_replayTime);
    replay->addWidget(new QLabel(tr("motion"), this));
    replay->addWidget(m_magnification);
    layout->addLayout(replay);
    m_replayTimer = new QTimer(this);
    m_replayTimer->setInterval(40);
    connect(m_play, &QPushButton::clicked, this, &DynamicsPanel::togglePlay);
    connect(m_scrub, &QSlider::valueChanged, this, &DynamicsPanel::showSample);
    connect(m_magnification, &QDoubleSpinBox::valueChanged, this, [this] {
        if (m_replaying)
            showSample(m_scrub->value());
    });
    connect(m_replayTimer, &QTimer::timeout, this, [this] {
        const int count = m_scrub->maximum() + 1;
        const int step = std::max(
            1, static_cast<int>(std::lround(count * m_replayTimer->interval() / (1000.0 * kReplaySeconds))));
        if (m_scrub->value() >= m_scrub->maximum()) {
            m_replayTimer->stop();
            m_play->setText(tr("Play"));
            return;
        }
        m_scrub->setValue(std::min(m_scrub->maximum(), m_scrub->value() + step));
    });

    m_plotTimer = new QTimer(this);
    m_plotTimer->setInterval(0);
    connect(m_plotTimer, &QTimer::timeout, this, &DynamicsPanel::addPendingSeries);

    connect(m_run, &QPushButton::clicked, this, &DynamicsPanel::run);
    connect(m_cancel, &QPushButton::clicked, this, &DynamicsPanel::cancel);
    connect(m_tune, &QPushButton::clicked, this, &DynamicsPanel::tune);
    connect(m_axis, &QComboBox::currentIndexChanged, this, &DynamicsPanel::updateUnits);
    connect(m_kind, &QComboBox::currentIndexChanged, this, &DynamicsPanel::updateUnits);
    connect(m_document, &DesignDocument::designChanged, this, [this] {
        ++m_designGeneration;
        if (m_last && !m_stale) {
            m_stale = true;
            showSummary();
            showPlots(); // titles say "(stale)"
        }
    });
    connect(m_document, &DesignDocument::documentReplaced, this, [this] {
        ++m_documentGeneration;
        stopReplay();
        m_runner.cancel();
        m_last.reset();
        m_stale = false;
        m_summary->setText(tr("Run a simulation to see whether the design meets its requirements."));
        showPlots();
        showModes();
    });
    connect(m_document, &DesignDocument::poseChanged, this, &DynamicsPanel::stopReplay);
    updateUnits();
    updateReplayControls();
    // A travel-sized default step: a tenth of the required peak-to-peak travel.
    m_amplitude->setValue(0.1 * document->design().requirements.linear_travel_pp * kMicrometres.scale);
}

DynamicsPanel::~DynamicsPanel() {
    dropPendingSeries();
}

void DynamicsPanel::attachPending(const PendingSeries& pending) {
    attach(pending.chart, pending.series, pending.x, pending.y);
    if (pending.series->name().isEmpty())
        for (QLegendMarker* marker : pending.chart->legend()->markers(pending.series))
            marker->setVisible(false); // one legend entry for both ±force_max lines
}

void DynamicsPanel::addPendingSeries() {
    if (!m_pendingSeries.isEmpty())
        attachPending(m_pendingSeries.takeFirst());
    if (!m_pendingSeries.isEmpty())
        return;
    m_plotTimer->stop();
    for (; m_runsToAnnounce > 0; --m_runsToAnnounce)
        emit runFinished();
}

void DynamicsPanel::dropPendingSeries() {
    for (const PendingSeries& pending : m_pendingSeries)
        delete pending.series;
    m_pendingSeries.clear();
}

QChartView* DynamicsPanel::chartView(int index) const {
    return index >= 0 && index < 4 ? qobject_cast<QChartView*>(m_tabs->widget(index)) : nullptr;
}

QString DynamicsPanel::exportPlot(int index, const QString& path, bool overwrite, QSize size,
                                  double scale) const {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg") && suffix != QLatin1String("csv"))
        return tr("%1: the file name must end in .png, .svg or .csv").arg(path);
    if (index < 0 || index > 4)
        return tr("no plot %1").arg(index);
    if (index == 4 && suffix != QLatin1String("csv"))
        return tr("the modes table exports as CSV only");
    if (!overwrite && QFileInfo::exists(path))
        return tr("%1 exists; not overwritten").arg(path);
    if (size.width() < 16 || size.height() < 16 || size.width() > 16384 || size.height() > 16384)
        return tr("image size %1×%2 px is outside 16..16384").arg(size.width()).arg(size.height());
    const PngExportChoice png{.size = size, .scale = scale};
    if (!(scale >= 0.25 && scale <= 8.0) || png.pixelSize().width() > 16384 ||
        png.pixelSize().height() > 16384)
        return tr("scale %1 is outside 0.25..8 or makes the image larger than 16384 px a side").arg(scale);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return tr("%1: %2").arg(path, file.errorString());
    // Every series drawn before the chart is exported.
    for (const PendingSeries& pending : m_pendingSeries)
        attachPending(pending);
    m_pendingSeries.clear();
    QChartView* view = chartView(index);
    if (suffix == QLatin1String("csv")) {
        QTextStream out(&file);
        if (index == 4) {
            out << "mode,frequency [Hz],damping ratio\n";
            for (int r = 0; r < m_modes->rowCount(); ++r)
                out << m_modes->item(r, 0)->text() << ',' << m_modes->item(r, 1)->text() << ','
                    << m_modes->item(r, 2)->text() << '\n';
        } else {
            // The plotted data at full resolution (the chart draws it decimated): the x of the first
            // series, then every data series' y, in the plot's units.
            const QList<PlotData>& series = m_plotData[static_cast<std::size_t>(index)];
            const auto axes = view->chart()->axes();
            QString xTitle, yTitle;
            for (QAbstractAxis* axis : axes)
                (axis->alignment() == Qt::AlignBottom ? xTitle : yTitle) = axis->titleText();
            out << xTitle;
            for (const PlotData& line : series)
                out << ',' << line.name << " (" << yTitle << ')';
            out << '\n';
            const qsizetype rows = series.isEmpty() ? 0 : series.front().points.size();
            out.setRealNumberPrecision(12);
            for (qsizetype r = 0; r < rows; ++r) {
                out << series.front().points[r].x();
                for (const PlotData& line : series)
                    out << ',' << (r < line.points.size() ? line.points[r].y() : 0.0);
                out << '\n';
            }
        }
        out.flush();
    } else if (suffix == QLatin1String("png")) {
        // Laid out at `size` logical pixels, drawn at `scale` pixels each; 96 × scale dpi.
        QImage image = pngExportImage(png, Qt::white);
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        renderChart(painter, view, QSizeF(size));
        painter.end();
        if (!image.save(&file, "PNG"))
            return tr("%1: could not encode the PNG").arg(path);
    } else {
        QSvgGenerator svg;
        svg.setOutputDevice(&file);
        // Vector paths at 96 dpi: `size` / 2 points, e.g. 800 × 500 for the default 1600 × 1000.
        const QSize points = size / 2;
        svg.setSize(points);
        svg.setViewBox(QRect(QPoint(0, 0), points));
        svg.setTitle(view->chart()->title());
        QPainter painter(&svg);
        renderChart(painter, view, QSizeF(points));
        painter.end();
    }
    if (!file.commit())
        return tr("%1: %2").arg(path, file.errorString());
    return {};
}

void DynamicsPanel::updateUnits() {
    m_amplitude->setSuffix(QStringLiteral(" ") + axisUnit(m_axis->currentIndex()).symbol);
    const auto kind = static_cast<control::ReferenceKind>(m_kind->currentData().toInt());
    m_frequency->setEnabled(kind != control::ReferenceKind::Step);
    m_frequencyEnd->setEnabled(kind == control::ReferenceKind::Chirp);
}

QString DynamicsPanel::exportTrajectory(const QString& path, bool overwrite) const {
    if (!m_last || !m_last->simulation)
        return tr("no simulated run to export: press Run first");
    const Problems problems =
        writeFileAtomically(std::filesystem::path(QFile::encodeName(path).toStdString()),
                            control::simulationCsv(*m_last->simulation), overwrite);
    return problems.empty() ? QString() : QString::fromStdString(formatProblem(problems.front()));
}

control::Reference DynamicsPanel::reference() const {
    control::Reference r;
    r.kind = static_cast<control::ReferenceKind>(m_kind->currentData().toInt());
    r.start = m_document->pose();
    r.axis = m_axis->currentIndex();
    r.amplitude = m_amplitude->value() / axisUnit(r.axis).scale;
    r.step_time = 0.0;
    r.frequency = m_frequency->value();
    r.chirp_start = m_frequency->value();
    r.chirp_end = m_frequencyEnd->value();
    r.chirp_duration = m_duration->value() / kMilliseconds.scale;
    return r;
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
    const Design design = m_document->design();
    const control::Reference ref = reference();
    control::SimulationOptions options;
    options.duration = m_duration->value() / kMilliseconds.scale;
    // A long run is sampled less often, so it stays within the output-sample limit (request_limits.h).
    options.output_rate = std::min(options.output_rate, (control::kMaxOutputSamples - 1) / options.duration);
    setBusy(true, tr("Simulating"));
    const quint64 designGeneration = m_designGeneration, documentGeneration = m_documentGeneration;
    m_runner.start<double>(
        "dynamics",
        [design, ref, options](JobControl<double>& job) mutable {
            DynamicsRun out;
            out.reference = ref;
            out.bandwidth_requirement = design.requirements.bandwidth;
            try {
                const dynamics::LinearModel model = dynamics::linearise(design, ref.start);
                out.modes = dynamics::naturalModes(model);
                out.poles = control::closedLoopPoles(design, model);
                out.response = control::frequencyResponse(design, model, control::ResponseKind::Reference,
                                                          kResponseFrom, kResponseTo, kResponsePoints);
            } catch (const std::exception& error) {
                out.problems.push_back(Problem{"", "dynamics", error.what()});
            }
            std::atomic<bool> stop{false};
            const std::stop_callback onStop(job.stopToken(), [&stop] { stop = true; });
            options.cancel = &stop;
            options.progress = [&job](double fraction) { job.report(fraction); };
            Result<control::SimulationResult> simulation = control::simulate(design, ref, options);
            if (simulation.ok())
                out.simulation = std::move(*simulation.value);
            else
                out.problems.insert(out.problems.end(), simulation.problems.begin(),
                                    simulation.problems.end());
            return out;
        },
        [this](double fraction) { m_progress->setValue(static_cast<int>(std::lround(100.0 * fraction))); },
        [this, designGeneration, documentGeneration](JobOutcome<DynamicsRun> outcome) {
            setBusy(m_runner.hasPending(), tr("Simulating"));
            if (documentGeneration != m_documentGeneration)
                return; // of a document no longer open
            if (outcome.ok()) {
                m_last = std::move(*outcome.value);
            } else {
                m_last = DynamicsRun{};
                m_last->problems = outcome.problems;
            }
            // Edited while it ran: the results are of the design as it was.
            m_stale = designGeneration != m_designGeneration;
            showRun();
            ++m_runsToAnnounce; // once its series are drawn
            m_plotTimer->start();
        });
}

void DynamicsPanel::cancel() {
    m_runner.cancel();
}

void DynamicsPanel::tune() {
    const Design design = m_document->design();
    setBusy(true, tr("Tuning"));
    const quint64 designGeneration = m_designGeneration, documentGeneration = m_documentGeneration;
    m_runner.start(
        "tuning",
        [design](JobControl<NoProgress>&) { return control::tune(design, design.requirements.bandwidth); },
        [this, designGeneration, documentGeneration](JobOutcome<Result<control::TuningResult>> outcome) {
            setBusy(m_runner.hasPending(), tr("Tuning"));
            if (documentGeneration != m_documentGeneration)
                return;
            const Problems problems = !outcome.ok()
                                          ? outcome.problems
                                          : (outcome.value->ok() ? Problems{} : outcome.value->problems);
            if (!problems.empty()) {
                m_tuneNote = tr("Tuning failed: %1").arg(toQString(formatProblem(problems.front())));
            } else if (outcome.stopped) {
                m_tuneNote = tr("Tuning cancelled; the gains are unchanged.");
            } else if (designGeneration != m_designGeneration) {
                m_tuneNote = tr("The design changed while tuning; the gains are unchanged. Tune again.");
            } else {
                const control::TuningResult& tuned = *outcome.value->value;
                Design after = m_document->design();
                after.control = tuned.controller;
                const Problems refused = m_document->setDesign(after, tr("Tune PID gains"));
                m_tuneNote =
                    refused.empty()
                        ? tr("Tuned for %1: kp %2 N/m, ki %3 N/(m·s), kd %4 N·s/m. The simulation %5 the "
                             "bandwidth%6.")
                              .arg(formatQuantity(tuned.target_bandwidth, kHertz),
                                   formatNumber(tuned.controller.kp, 4), formatNumber(tuned.controller.ki, 4),
                                   formatNumber(tuned.controller.kd, 4),
                                   tuned.simulation_meets_target ? tr("meets") : tr("does not meet"),
                                   tuned.note.empty()
                                       ? QString()
                                       : QStringLiteral(" (") + toQString(tuned.note) + QStringLiteral(")"))
                        : tr("The tuned gains were refused: %1").arg(formatProblems(refused));
            }
            showSummary();
            emit tuneFinished();
        });
}

void DynamicsPanel::showRun() {
    stopReplay();
    showSummary();
    showModes();
    showPlots();
    updateReplayControls();
    m_magnification->setValue(suggestedMagnification());
}

void DynamicsPanel::updateReplayControls() {
    const bool have = m_last && m_last->simulation && !m_last->simulation->samples.empty();
    const QSignalBlocker block(m_scrub);
    m_scrub->setRange(0, have ? static_cast<int>(m_last->simulation->samples.size()) - 1 : 0);
    m_scrub->setValue(0);
    m_play->setEnabled(have);
    m_scrub->setEnabled(have);
    m_replayTime->setText(have ? formatQuantity(0.0, kMilliseconds) : QString());
}

Pose DynamicsPanel::replayPose(int index) const {
    if (!m_last || !m_last->simulation || m_last->simulation->samples.empty())
        return m_document->pose();
    const auto& samples = m_last->simulation->samples;
    const std::size_t i =
        static_cast<std::size_t>(std::clamp(index, 0, static_cast<int>(samples.size()) - 1));
    const Pose& start = m_last->reference.start;
    Pose shown = start;
    for (int k = 0; k < 6; ++k)
        shown[k] = start[k] + m_magnification->value() * (samples[i].pose[k] - start[k]);
    return shown;
}

double DynamicsPanel::suggestedMagnification() const {
    if (!m_last || !m_last->simulation)
        return 1.0;
    double linear = 0.0, angular = 0.0;
    const Pose& start = m_last->reference.start;
    for (const control::SimulationSample& sample : m_last->simulation->samples)
        for (int k = 0; k < 6; ++k) {
            const double d = std::abs(sample.pose[k] - start[k]);
            (k < 3 ? linear : angular) = std::max(k < 3 ? linear : angular, d);
        }
    double factor = 1e7;
    if (linear > 0.0)
        factor = std::min(factor, 20e-3 / linear);
    if (angular > 0.0)
        factor = std::min(factor, (10.0 * std::numbers::pi / 180.0) / angular);
    return std::clamp(std::round(factor), 1.0, 1e7);
}

void DynamicsPanel::togglePlay() {
    if (m_replayTimer->isActive()) {
        m_replayTimer->stop();
        m_play->setText(tr("Play"));
        return;
    }
    if (m_scrub->value() >= m_scrub->maximum())
        m_scrub->setValue(0);
    showSample(m_scrub->value());
    m_replayTimer->start();
    m_play->setText(tr("Pause"));
}

void DynamicsPanel::showSample(int index) {
    if (!m_last || !m_last->simulation || m_last->simulation->samples.empty())
        return;
    m_replaying = true;
    const auto& samples = m_last->simulation->samples;
    const int i = std::clamp(index, 0, static_cast<int>(samples.size()) - 1);
    m_replayTime->setText(formatQuantity(samples[static_cast<std::size_t>(i)].time, kMilliseconds));
    emit replayPoseChanged(replayPose(i));
}

void DynamicsPanel::stopReplay() {
    m_replayTimer->stop();
    m_play->setText(tr("Play"));
    if (m_replaying) {
        m_replaying = false;
        emit replayEnded();
    }
}

void DynamicsPanel::showSummary() {
    QStringList lines;
    if (m_stale)
        lines << tr("<b>Stale:</b> the design changed after this run. Run again to update the results.");
    if (m_last) {
        const DynamicsRun& r = *m_last;
        for (const Problem& problem : r.problems)
            lines << tr("Not computed: %1").arg(toQString(formatProblem(problem)).toHtmlEscaped());
        if (r.response) {
            double lowest = std::numeric_limits<double>::infinity();
            int lowestAxis = -1;
            for (int k = 0; k < 6; ++k) {
                const double b = r.response->bandwidth[static_cast<std::size_t>(k)].value_or(kResponseTo);
                if (b < lowest) {
                    lowest = b;
                    lowestAxis = k;
                }
            }
            const bool beyond = !r.response->bandwidth[static_cast<std::size_t>(lowestAxis)].has_value();
            lines << tr("Bandwidth (−3 dB, linear model): lowest %1 on %2, required %3: %4")
                         .arg(beyond ? tr("above %1").arg(formatQuantity(kResponseTo, kHertz))
                                     : formatQuantity(lowest, kHertz),
                              toQString(kPoseCoordinates[static_cast<std::size_t>(lowestAxis)].name),
                              formatQuantity(r.bandwidth_requirement, kHertz),
                              verdict(r.response->meets_bandwidth_requirement));
        }
        if (r.simulation) {
            const control::SimulationResult& s = *r.simulation;
            const control::SimulationSummary& m = s.summary;
            const DisplayUnit& unit = axisUnit(m.axis);
            lines << tr("Run: %1 at t = %2 (integration step %3 µs)%4")
                         .arg(toQString(enumName(s.status)), formatQuantity(s.stop_time, kMilliseconds),
                              QString::number(s.integration_step * 1e6, 'g', 3),
                              s.message.empty() || s.status == control::SimulationStatus::Completed
                                  ? QString()
                                  : QStringLiteral(": ") + toQString(s.message).toHtmlEscaped());
            lines << tr("Peak actuator force %1 of %2 (struts.force_max), %3 saturated samples: %4")
                         .arg(formatQuantity(m.peak_actuator_force, kNewtons),
                              formatQuantity(m.force_max, kNewtons), QString::number(m.saturated_samples),
                              verdict(m.peak_actuator_force <= m.force_max &&
                                      s.status == control::SimulationStatus::Completed));
            QStringList step;
            if (m.rise_time)
                step << tr("rise time %1").arg(formatQuantity(*m.rise_time, kMilliseconds));
            if (m.settling_time)
                step << tr("settling time (2 %) %1").arg(formatQuantity(*m.settling_time, kMilliseconds));
            if (m.overshoot)
                step << tr("overshoot %1 %").arg(QString::number(100.0 * *m.overshoot, 'f', 1));
            if (m.steady_state_error)
                step << tr("steady-state error %1").arg(formatQuantity(*m.steady_state_error, unit));
            step << tr("RMS tracking error on %1: %2")
                        .arg(toQString(kPoseCoordinates[static_cast<std::size_t>(m.axis)].name),
                             formatQuantity(m.rms_tracking_error[m.axis], unit));
            step << tr("peak stroke used %1").arg(formatQuantity(m.peak_stroke, kMicrometres));
            lines << step.join(QStringLiteral("; "));
        }
    }
    if (!m_tuneNote.isEmpty())
        lines << m_tuneNote.toHtmlEscaped();
    if (lines.isEmpty())
        lines << tr("Run a simulation to see whether the design meets its requirements.");
    m_summary->setText(lines.join(QStringLiteral("<br>")));
}

void DynamicsPanel::showModes() {
    m_modes->setRowCount(0);
    if (!m_last || !m_last->modes)
        return;
    const dynamics::Modes& modes = *m_last->modes;
    const int open = 6, closed = static_cast<int>(m_last->poles.size());
    m_modes->setRowCount(open + closed);
    auto set = [this](int row, int column, const QString& text) {
        auto* item = new QTableWidgetItem(text);
        item->setTextAlignment(column == 0 ? Qt::AlignLeft | Qt::AlignVCenter
                                           : Qt::AlignRight | Qt::AlignVCenter);
        m_modes->setItem(row, column, item);
    };
    for (int k = 0; k < open; ++k) {
        set(k, 0, tr("open loop %1").arg(k + 1));
        set(k, 1, QString::number(modes.frequencies[k], 'f', 1));
        set(k, 2, formatNumber(modes.damping_ratios[k], 3));
    }
    for (int k = 0; k < closed; ++k) {
        const control::Pole& pole = m_last->poles[static_cast<std::size_t>(k)];
        set(open + k, 0, tr("closed loop %1").arg(k + 1));
        set(open + k, 1, QString::number(pole.frequency, 'f', 1));
        set(open + k, 2, formatNumber(pole.damping_ratio, 3));
    }
}

void DynamicsPanel::showPlots() {
    const QString stale = m_stale ? tr(" (stale)") : QString();
    QChart* pose = chartView(0)->chart();
    QChart* errors = chartView(1)->chart();
    QChart* forces = chartView(2)->chart();
    QChart* bode = chartView(3)->chart();
    dropPendingSeries();
    m_plotTimer->start(); // the series below, then the finished runs are announced
    resetChart(pose, tr("Pose against reference") + stale);
    resetChart(errors, tr("Leg-length errors ℓ_ref − ℓ") + stale);
    resetChart(forces, tr("Actuator forces") + stale);
    resetChart(bode, tr("Reference → pose, magnitude") + stale);
    for (QList<PlotData>& series : m_plotData)
        series.clear();
    if (!m_last)
        return;
    // A data series of chart `index`: kept at full resolution for the CSV export, drawn decimated (one
    // replace, not an append per point: 10 001 samples would block the GUI thread for half a second) and
    // attached one series per event-loop turn (m_pendingSeries).
    const auto plot = [this](int index, QLineSeries* series, QList<QPointF> points) {
        series->replace(decimateMinMax(points));
        m_plotData[static_cast<std::size_t>(index)].append(PlotData{series->name(), std::move(points)});
    };

    if (m_last->simulation && !m_last->simulation->samples.empty()) {
        const control::SimulationResult& s = *m_last->simulation;
        const int axis = s.summary.axis;
        const DisplayUnit& unit = axisUnit(axis);
        const double offset = m_last->reference.start[axis];
        auto* time = new QValueAxis;
        time->setTitleText(tr("t [ms]"));
        auto* value = new QValueAxis;
        value->setTitleText(
            tr("%1 − start [%2]")
                .arg(toQString(kPoseCoordinates[static_cast<std::size_t>(axis)].name), unit.symbol));
        pose->addAxis(time, Qt::AlignBottom);
        pose->addAxis(value, Qt::AlignLeft);
        auto* actual = new QLineSeries;
        actual->setName(tr("pose"));
        auto* wanted = new QLineSeries;
        wanted->setName(tr("reference"));
        wanted->setPen(QPen(Qt::gray, 1.5, Qt::DashLine));
        double low = 0, high = 0;
        QList<QPointF> actualPoints, wantedPoints;
        actualPoints.reserve(static_cast<qsizetype>(s.samples.size()));
        wantedPoints.reserve(static_cast<qsizetype>(s.samples.size()));
        for (const control::SimulationSample& sample : s.samples) {
            const double t = sample.time * kMilliseconds.scale;
            const double q = (sample.pose[axis] - offset) * unit.scale;
            const double qr = (sample.pose_reference[axis] - offset) * unit.scale;
            actualPoints.append(QPointF(t, q));
            wantedPoints.append(QPointF(t, qr));
            low = std::min({low, q, qr});
            high = std::max({high, q, qr});
        }
        // The CSV's columns in the chart's order: reference, then pose.
        plot(0, wanted, std::move(wantedPoints));
        plot(0, actual, std::move(actualPoints));
        // The ranges before the series: a range changed later would lay every attached series out again.
        time->setRange(0.0, s.samples.back().time * kMilliseconds.scale);
        const double margin = 0.05 * std::max(high - low, 1e-12);
        value->setRange(low - margin, high + margin);
        m_pendingSeries << PendingSeries{pose, wanted, time, value}
                        << PendingSeries{pose, actual, time, value};

        auto legChart = [&](int index, QChart* chart, const QString& title, const DisplayUnit& u, auto field,
                            double limit) {
            auto* x = new QValueAxis;
            x->setTitleText(tr("t [ms]"));
            auto* y = new QValueAxis;
            y->setTitleText(title + QStringLiteral(" [") + u.symbol + QStringLiteral("]"));
            chart->addAxis(x, Qt::AlignBottom);
            chart->addAxis(y, Qt::AlignLeft);
            double lo = 0, hi = 0;
            QList<QLineSeries*> lines;
            for (int leg = 0; leg < kLegCount; ++leg) {
                auto* series = new QLineSeries;
                series->setName(tr("leg %1").arg(leg + 1));
                series->setPen(QPen(kLegColours[leg], 1.2));
                QList<QPointF> points;
                points.reserve(static_cast<qsizetype>(s.samples.size()));
                for (const control::SimulationSample& sample : s.samples) {
                    const double v = field(sample)[leg] * u.scale;
                    points.append(QPointF(sample.time * kMilliseconds.scale, v));
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
                plot(index, series, std::move(points));
                lines << series;
            }
            if (limit > 0.0) {
                for (double sign : {-1.0, 1.0}) {
                    auto* line = new QLineSeries;
                    line->setName(sign > 0 ? tr("±force_max") : QString());
                    line->setPen(QPen(Qt::red, 1.0, Qt::DashLine));
                    line->append(0.0, sign * limit * u.scale);
                    line->append(s.samples.back().time * kMilliseconds.scale, sign * limit * u.scale);
                    lines << line;
                }
                lo = std::min(lo, -limit * u.scale);
                hi = std::max(hi, limit * u.scale);
            }
            x->setRange(0.0, s.samples.back().time * kMilliseconds.scale);
            const double m = 0.05 * std::max(hi - lo, 1e-12);
            y->setRange(lo - m, hi + m);
            for (QLineSeries* line : lines)
                m_pendingSeries << PendingSeries{chart, line, x, y};
        };
        legChart(
            1, errors, tr("ℓ_ref − ℓ"), kMicrometres,
            [](const control::SimulationSample& sample) { return sample.leg_length_errors; }, 0.0);
        legChart(
            2, forces, tr("f"), kNewtons,
            [](const control::SimulationSample& sample) { return sample.actuator_forces; },
            s.summary.force_max);
    }

    if (m_last->response && !m_last->response->frequency.empty()) {
        const control::FrequencyResponse& r = *m_last->response;
        auto* f = new QLogValueAxis;
        f->setTitleText(tr("f [Hz]"));
        f->setBase(10.0);
        f->setLabelFormat(QStringLiteral("%g"));
        auto* db = new QValueAxis;
        db->setTitleText(tr("|T_kk| [dB]"));
        bode->addAxis(f, Qt::AlignBottom);
        bode->addAxis(db, Qt::AlignLeft);
        double lo = -3.0, hi = 3.0;
        // A frequency is drawn only where every axis has a positive finite magnitude, so the six series
        // share their frequencies (the CSV export writes them as rows).
        std::vector<bool> drawn(r.frequency.size(), true);
        for (std::size_t i = 0; i < r.frequency.size(); ++i)
            for (int k = 0; k < 6; ++k)
                drawn[i] = drawn[i] && r.magnitude[i][k] > 0.0 && std::isfinite(r.magnitude[i][k]);
        QList<QLineSeries*> lines;
        for (int k = 0; k < 6; ++k) {
            auto* series = new QLineSeries;
            series->setName(toQString(kPoseCoordinates[static_cast<std::size_t>(k)].name));
            series->setPen(QPen(kLegColours[k], 1.2));
            QList<QPointF> points;
            for (std::size_t i = 0; i < r.frequency.size(); ++i) {
                const double magnitude = r.magnitude[i][k];
                if (!drawn[i])
                    continue;
                const double v = 20.0 * std::log10(magnitude);
                points.append(QPointF(r.frequency[i], v));
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
            plot(3, series, std::move(points));
            lines << series;
        }
        lo = std::max(lo, -80.0);
        auto* requirement = new QLineSeries;
        requirement->setName(tr("required bandwidth"));
        requirement->setPen(QPen(Qt::red, 1.0, Qt::DashLine));
        requirement->append(m_last->bandwidth_requirement, lo);
        requirement->append(m_last->bandwidth_requirement, hi);
        auto* minus3 = new QLineSeries;
        minus3->setName(tr("−3 dB"));
        minus3->setPen(QPen(Qt::gray, 1.0, Qt::DotLine));
        minus3->append(r.frequency.front(), -3.0);
        minus3->append(r.frequency.back(), -3.0);
        lines << requirement << minus3;
        f->setRange(r.frequency.front(), r.frequency.back());
        db->setRange(lo - 3.0, hi + 3.0);
        for (QLineSeries* line : lines)
            m_pendingSeries << PendingSeries{bode, line, f, db};
    }
}

} // namespace stewart::widgets
