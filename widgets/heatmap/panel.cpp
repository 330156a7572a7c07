#include "stewart/widgets/heatmap/panel.h"

#include "stewart/widgets/heatmap/labels.h"
#include "stewart/widgets/heatmap/view.h"
#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/png_export.h"
#include "stewart/widgets/panels/vertical_scroll_area.h"

#include <QAction>
#include <QBuffer>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSvgGenerator>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>
#include <filesystem>
#include <tuple>

namespace stewart::widgets {

using workspace::MapAxis;
using workspace::MapMetric;

namespace {

//! The spin boxes accept pose coordinates up to these [m, rad].
constexpr double kLinearLimit = 2.0;
constexpr double kAngularLimit = 3.141592653589793;

QString axisName(const MapAxis& axis) {
    return toQString(axis.name());
}

QString joinProblems(const Problems& problems) {
    QStringList lines;
    for (const Problem& p : problems)
        lines << toQString(p.path.empty() ? p.message : p.path + ": " + p.message);
    return lines.join(QStringLiteral("; "));
}

} // namespace

HeatmapPanel::HeatmapPanel(DesignDocument* document, const DisplayUnits& units, QWidget* parent)
    : QWidget(parent), m_document(document), m_units(&units),
      m_controller(new HeatmapController(document, this)) {
    setObjectName(QStringLiteral("heatmapPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->setSpacing(4);
    buildChoices();
    buildAxisRow(m_x, QStringLiteral("heatmapX"));
    buildAxisRow(m_y, QStringLiteral("heatmapY"));
    buildActions();
    buildExportMenu();
    layout->addLayout(layoutControls());
    m_view = new HeatmapView(m_controller, this);
    m_view->setUnitSystem(units.system());
    m_controller->setUnitSystem(units.system());
    layout->addWidget(m_view, 1);
    layout->addLayout(buildStatusRow());
    m_progressTimer = new QTimer(this);
    m_progressTimer->setInterval(100);

    fillAxisBoxes();
    syncControls();
    connectControls();
    connectController();
    connect(m_document, &DesignDocument::documentReplaced, this, [this] {
        fillAxisBoxes();
        syncControls();
    });
    // A unit switch relabels the ranges and the map; the map itself is not computed again.
    connect(m_units, &DisplayUnits::changed, this, [this](UnitSystem system) {
        syncControls();
        m_view->setUnitSystem(system);
        m_controller->setUnitSystem(system);
        updateMessage();
    });
    updateProgress();
}

void HeatmapPanel::buildChoices() {
    m_metric = new QComboBox(this);
    m_metric->setObjectName(QStringLiteral("heatmapMetric"));
    for (MapMetric metric : workspace::kMapMetrics) {
        m_metric->addItem(metricTitle(metric), static_cast<int>(metric));
        m_metric->setItemData(m_metric->count() - 1, metricDescription(metric), Qt::ToolTipRole);
    }
    m_metric->setToolTip(tr("The figure of merit shown in colour (the core's metric names are in each "
                            "item's tooltip)."));
    m_resolution = new QComboBox(this);
    m_resolution->setObjectName(QStringLiteral("heatmapResolution"));
    for (int n : kResolutions)
        m_resolution->addItem(QStringLiteral("%1 × %1").arg(n), n);
    m_resolution->setToolTip(
        tr("Cells of the map along each axis. The map is computed coarse to fine (every 8th cell "
           "first), so even a large map shows at once."));
    m_pose = new QComboBox(this);
    m_pose->setObjectName(QStringLiteral("heatmapPose"));
    m_pose->addItem(tr("each design's home pose"), true);
    m_pose->addItem(tr("the current pose"), false);
    m_pose->setToolTip(tr("For design-parameter axes: evaluate each cell's design at its own home pose, or "
                          "at the current absolute pose."));
}

void HeatmapPanel::buildActions() {
    m_centre = new QToolButton(this);
    m_centre->setText(tr("Centre"));
    m_centre->setObjectName(QStringLiteral("heatmapCentre"));
    m_centre->setToolTip(tr("Centre both ranges on the current pose or design, keeping their spans."));
    m_live = new QCheckBox(tr("Live"), this);
    m_live->setObjectName(QStringLiteral("heatmapLive"));
    m_live->setChecked(true);
    m_live->setToolTip(tr("Recompute the map on every change of the design or the pose."));
    m_compute = new QToolButton(this);
    m_compute->setText(tr("Compute"));
    m_compute->setObjectName(QStringLiteral("heatmapCompute"));
    m_compute->setToolTip(tr("Compute the map now (after Cancel, or with Live off)."));
}

void HeatmapPanel::buildExportMenu() {
    m_export = new QToolButton(this);
    m_export->setText(tr("Export"));
    m_export->setPopupMode(QToolButton::InstantPopup);
    m_export->setObjectName(QStringLiteral("heatmapExport"));
    auto* exportMenu = new QMenu(m_export);
    m_exportPng = exportMenu->addAction(tr("PNG image…"));
    m_exportPng->setObjectName(QStringLiteral("heatmapExportPng"));
    m_exportPng->setToolTip(tr("The map with its axes, colour bar and legend."));
    m_exportCsv = exportMenu->addAction(tr("CSV table…"));
    m_exportCsv->setObjectName(QStringLiteral("heatmapExportCsv"));
    m_exportCsv->setToolTip(tr("The complete map as `stewart-cli map --csv` writes it: x,y,metric,reason in "
                               "SI units."));
    m_exportSvg = exportMenu->addAction(tr("SVG drawing…"));
    m_exportSvg->setObjectName(QStringLiteral("heatmapExportSvg"));
    m_exportSvg->setToolTip(tr("The map as the PNG shows it, with axes, text and colour bar as vectors."));
    exportMenu->setToolTipsVisible(true);
    m_export->setMenu(exportMenu);
    m_export->setToolTip(tr("Export the map as a PNG image, a CSV table or an SVG drawing."));
    connect(m_exportPng, &QAction::triggered, this, &HeatmapPanel::exportPngInteractively);
    connect(m_exportCsv, &QAction::triggered, this, &HeatmapPanel::exportCsvInteractively);
    connect(m_exportSvg, &QAction::triggered, this, &HeatmapPanel::exportSvgInteractively);
}

QLayout* HeatmapPanel::layoutControls() {
    // Long item texts must not make the panel wide: it often sits in a narrow dock.
    // The metric is read whole (its row has the panel's width).
    for (QComboBox* box : {m_x.box, m_y.box, m_pose}) {
        box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        box->setMinimumContentsLength(6);
    }
    m_metric->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    auto* grid = new QGridLayout;
    grid->setHorizontalSpacing(6);
    grid->setVerticalSpacing(4);
    auto label = [this](const QString& text) { return new QLabel(text, this); };
    // Metric [metric ......................................]
    // X      [axis ..........] [minimum] – [maximum]
    // Y      [axis ..........] [minimum] – [maximum]
    // At     [pose ..........................]   (only for design-parameter axes)
    // [Centre] [x] Live [Compute] [128 × 128]      [Export]
    grid->addWidget(label(tr("Metric")), 0, 0);
    grid->addWidget(m_metric, 0, 1, 1, 4); // the resolution beside Compute, so the metric is read whole
    for (const auto& [row, r, name] : {std::tuple{&m_x, 1, tr("X")}, std::tuple{&m_y, 2, tr("Y")}}) {
        grid->addWidget(label(name), r, 0);
        grid->addWidget(row->box, r, 1);
        grid->addWidget(row->minimum, r, 2);
        grid->addWidget(label(QStringLiteral("–")), r, 3);
        grid->addWidget(row->maximum, r, 4);
    }
    // "At" gets a row of its own (shown for design-parameter axes only), so the buttons never widen the
    // panel beyond a narrow dock.
    m_poseLabel = label(tr("At"));
    grid->addWidget(m_poseLabel, 3, 0);
    grid->addWidget(m_pose, 3, 1, 1, 4);
    auto* actions = new QHBoxLayout;
    actions->setSpacing(6);
    actions->addWidget(m_centre);
    actions->addWidget(m_live);
    actions->addWidget(m_compute);
    actions->addWidget(m_resolution);
    actions->addStretch(1);
    actions->addWidget(m_export);
    grid->addLayout(actions, 4, 0, 1, 5);
    grid->setColumnStretch(1, 1);
    return grid;
}

QLayout* HeatmapPanel::buildStatusRow() {
    auto* bottom = new QHBoxLayout;
    m_message = new QLabel(this);
    m_message->setObjectName(QStringLiteral("heatmapMessage"));
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_message->setMinimumWidth(40);
    m_message->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("heatmapProgress"));
    m_progress->setRange(0, 1000);
    m_progress->setMaximumWidth(220);
    m_progress->setMinimumWidth(60);
    m_progress->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    m_progress->setTextVisible(true);
    m_progress->setVisible(false);
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setObjectName(QStringLiteral("heatmapCancel"));
    m_cancel->setToolTip(tr("Stop computing; the cells computed so far stay on show."));
    m_cancel->setEnabled(false);
    bottom->addWidget(m_message, 1);
    bottom->addWidget(m_progress);
    bottom->addWidget(m_cancel);
    return bottom;
}

void HeatmapPanel::connectControls() {
    connect(m_metric, &QComboBox::currentIndexChanged, this,
            [this] { m_controller->setMetric(static_cast<MapMetric>(m_metric->currentData().toInt())); });
    connect(m_resolution, &QComboBox::currentIndexChanged, this, [this] {
        const int n = m_resolution->currentData().toInt();
        m_controller->setResolution(n, n);
    });
    connect(m_pose, &QComboBox::currentIndexChanged, this,
            [this] { m_controller->setAtHomePose(m_pose->currentData().toBool()); });
    connect(m_x.box, &QComboBox::currentIndexChanged, this, [this] { axisChosen(Qt::Horizontal); });
    connect(m_y.box, &QComboBox::currentIndexChanged, this, [this] { axisChosen(Qt::Vertical); });
    for (QDoubleSpinBox* box : {m_x.minimum, m_x.maximum})
        connect(box, &QDoubleSpinBox::valueChanged, this, [this] { rangeEdited(Qt::Horizontal); });
    for (QDoubleSpinBox* box : {m_y.minimum, m_y.maximum})
        connect(box, &QDoubleSpinBox::valueChanged, this, [this] { rangeEdited(Qt::Vertical); });
    connect(m_centre, &QToolButton::clicked, this, &HeatmapPanel::centreOnCurrent);
    connect(m_live, &QCheckBox::toggled, this,
            [this](bool live) { m_controller->setLive(live && isVisible()); });
    connect(m_compute, &QToolButton::clicked, m_controller, &HeatmapController::recompute);
    connect(m_cancel, &QPushButton::clicked, m_controller, &HeatmapController::cancel);
    connect(m_view, &HeatmapView::cellClicked, this, [this](int c, int r) {
        const Problems problems = m_controller->moveToCell(c, r);
        if (!problems.empty())
            report(problems, tr("Cannot move there"));
    });
    connect(m_view, &HeatmapView::cellHovered, this, [this](int c, int r) {
        m_hoverText = c < 0 ? QString() : m_view->cellText(c, r, false);
        updateMessage();
    });
}

void HeatmapPanel::connectController() {
    connect(m_controller, &HeatmapController::settingsChanged, this, &HeatmapPanel::syncControls);
    connect(m_controller, &HeatmapController::started, this, [this] {
        m_cancel->setEnabled(true);
        m_progressTimer->start();
        updateProgress();
    });
    connect(m_controller, &HeatmapController::mapUpdated, this, &HeatmapPanel::updateProgress);
    connect(m_controller, &HeatmapController::finished, this, [this] {
        m_progressTimer->stop();
        updateProgress();
    });
    connect(m_controller, &HeatmapController::problemsChanged, this, [this] {
        m_problemText = joinProblems(m_controller->problems());
        updateProgress();
    });
    connect(m_progressTimer, &QTimer::timeout, this, &HeatmapPanel::updateProgress);
}

void HeatmapPanel::buildAxisRow(AxisRow& row, const QString& objectPrefix) {
    row.box = new QComboBox(this);
    row.box->setObjectName(objectPrefix + QStringLiteral("Axis"));
    row.box->setToolTip(tr("A pose coordinate (the other four stay at the current pose) or a design "
                           "parameter from the parameter table."));
    row.minimum = new QDoubleSpinBox(this);
    row.minimum->setObjectName(objectPrefix + QStringLiteral("Minimum"));
    row.minimum->setToolTip(tr("First value of the axis (the centre of the first cells)."));
    row.maximum = new QDoubleSpinBox(this);
    row.maximum->setObjectName(objectPrefix + QStringLiteral("Maximum"));
    row.maximum->setToolTip(tr("Last value of the axis (the centre of the last cells)."));
    for (QDoubleSpinBox* box : {row.minimum, row.maximum}) {
        box->setKeyboardTracking(false);
        box->setAccelerated(true);
        box->setAlignment(Qt::AlignRight);
        box->setMaximumWidth(170);
        // The width of a typical value, not of the range's extremes ("−2000.000 mm" would widen the panel).
        box->setMinimumWidth(box->fontMetrics().horizontalAdvance(QStringLiteral("-00.00 mm")) + 24);
        box->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed); // may shrink to its minimum
    }
}

void HeatmapPanel::fillAxisBoxes() {
    for (QComboBox* box : {m_x.box, m_y.box}) {
        const QSignalBlocker block(box);
        box->clear();
        bool separated = false;
        for (const MapAxis& axis : heatmapAxisChoices(m_document->design())) {
            if (axis.kind == MapAxis::Kind::DesignParameter && !separated) {
                box->insertSeparator(box->count());
                separated = true;
            }
            QString text = heatmapAxisLabel(axis);
            if (axis.kind == MapAxis::Kind::PoseCoordinate)
                text = axis.pose_index == 2 ? tr("z (absolute height)") : text;
            box->addItem(text, axisName(axis));
            if (axis.kind == MapAxis::Kind::DesignParameter)
                box->setItemData(box->count() - 1, toQString(axis.parameter->tooltip), Qt::ToolTipRole);
        }
    }
}

void HeatmapPanel::syncControls() {
    const HeatmapSettings& s = m_controller->settings();
    {
        const QSignalBlocker block(m_metric);
        m_metric->setCurrentIndex(m_metric->findData(static_cast<int>(s.metric)));
    }
    {
        const QSignalBlocker block(m_resolution);
        const int index = m_resolution->findData(s.x.count);
        if (index >= 0 && s.x.count == s.y.count) {
            m_resolution->setCurrentIndex(index);
        } else {
            const QString text = QStringLiteral("%1 × %2").arg(s.x.count).arg(s.y.count);
            if (m_resolution->findText(text) < 0)
                m_resolution->addItem(text, s.x.count);
            m_resolution->setCurrentIndex(m_resolution->findText(text));
        }
    }
    const bool designAxis =
        s.x.kind == MapAxis::Kind::DesignParameter || s.y.kind == MapAxis::Kind::DesignParameter;
    {
        const QSignalBlocker block(m_pose);
        m_pose->setCurrentIndex(s.at_home_pose ? 0 : 1);
        m_pose->setVisible(designAxis);
        m_poseLabel->setVisible(designAxis);
    }
    for (const auto& [row, axis] : {std::pair{&m_x, &s.x}, std::pair{&m_y, &s.y}}) {
        const QSignalBlocker blockBox(row->box);
        const QSignalBlocker blockMin(row->minimum);
        const QSignalBlocker blockMax(row->maximum);
        row->box->setCurrentIndex(row->box->findData(axisName(*axis)));
        const DisplayUnit unit = heatmapAxisUnit(*axis, m_units->system());
        double lo = 0;
        double hi = 0;
        if (axis->kind == MapAxis::Kind::DesignParameter && axis->parameter != nullptr) {
            // Up to ten times the slider range: wide enough for any useful map, and a spin box whose
            // range text (its size hint) does not widen the panel beyond its dock.
            lo = axis->parameter->minimum;
            hi = std::min(axis->parameter->maximum, 10.0 * axis->parameter->slider_maximum);
        } else {
            const double limit = axis->pose_index < 3 ? kLinearLimit : kAngularLimit;
            lo = -limit;
            hi = limit + (axis->pose_index == 2 ? limit : 0.0);
        }
        const int decimals = axis->kind == MapAxis::Kind::PoseCoordinate ? 2 : std::max(unit.decimals, 2);
        for (QDoubleSpinBox* box : {row->minimum, row->maximum}) {
            box->setDecimals(decimals);
            box->setRange(lo * unit.scale, hi * unit.scale);
            box->setSuffix(unit.symbol.isEmpty() ? QString() : QStringLiteral(" ") + unit.symbol);
            box->setSingleStep(
                std::max(std::pow(10.0, -decimals), (axis->maximum - axis->minimum) * unit.scale / 20.0));
        }
        row->minimum->setValue(axis->minimum * unit.scale);
        row->maximum->setValue(axis->maximum * unit.scale);
    }
}

void HeatmapPanel::axisChosen(Qt::Orientation which) {
    AxisRow& row = which == Qt::Horizontal ? m_x : m_y;
    const HeatmapSettings& s = m_controller->settings();
    const MapAxis& current = which == Qt::Horizontal ? s.x : s.y;
    const MapAxis& other = which == Qt::Horizontal ? s.y : s.x;
    const QString name = row.box->currentData().toString();
    if (name.isEmpty())
        return;
    auto axis = defaultHeatmapAxis(name.toStdString(), *m_document, current.count);
    if (!axis)
        return;
    HeatmapSettings next = s;
    MapAxis& mine = which == Qt::Horizontal ? next.x : next.y;
    MapAxis& theirs = which == Qt::Horizontal ? next.y : next.x;
    mine = *axis;
    // Choosing the other axis's coordinate swaps the two.
    if (axisName(other) == name)
        theirs = current;
    m_controller->setSettings(next);
}

void HeatmapPanel::rangeEdited(Qt::Orientation which) {
    AxisRow& row = which == Qt::Horizontal ? m_x : m_y;
    HeatmapSettings next = m_controller->settings();
    MapAxis& axis = which == Qt::Horizontal ? next.x : next.y;
    const DisplayUnit unit = heatmapAxisUnit(axis, m_units->system());
    axis.minimum = row.minimum->value() / unit.scale;
    axis.maximum = row.maximum->value() / unit.scale;
    m_controller->setSettings(next);
}

void HeatmapPanel::centreOnCurrent() {
    HeatmapSettings next = m_controller->settings();
    for (MapAxis* axis : {&next.x, &next.y}) {
        const double half = 0.5 * (axis->maximum - axis->minimum);
        double centre = currentAxisValue(*axis, *m_document);
        if (axis->kind == MapAxis::Kind::DesignParameter && axis->parameter != nullptr) {
            // Keep the range valid for the parameter.
            const ParameterSpec& p = *axis->parameter;
            const double lo =
                p.minimum + (p.minimum_exclusive ? 1e-9 * std::max(1.0, std::abs(p.minimum)) : 0.0);
            centre = std::clamp(centre, lo + half, std::max(lo + half, p.maximum - half));
        }
        axis->minimum = centre - half;
        axis->maximum = centre + half;
    }
    m_controller->setSettings(next);
}

void HeatmapPanel::updateProgress() {
    const bool running = m_controller->isRunning();
    m_cancel->setEnabled(running);
    const auto result = m_controller->result();
    m_exportCsv->setEnabled(result && result->complete());
    const bool show = running && m_controller->elapsedSeconds() * 1e3 >= kProgressDelayMs;
    if (show) {
        const double fraction = m_controller->progress();
        if (fraction <= 0.0) {
            m_progress->setRange(0, 0); // busy until the first pass
        } else {
            m_progress->setRange(0, 1000);
            m_progress->setValue(static_cast<int>(std::lround(fraction * 1000)));
        }
        m_progress->setFormat(tr("%1 % · %2 s")
                                  .arg(QString::number(fraction * 100.0, 'f', fraction < 0.1 ? 1 : 0))
                                  .arg(QString::number(m_controller->elapsedSeconds(), 'f', 1)));
    }
    m_progress->setVisible(show);
    updateMessage();
}

void HeatmapPanel::updateMessage() {
    QString text;
    if (!m_problemText.isEmpty())
        text = m_problemText;
    else if (!m_hoverText.isEmpty())
        text = m_hoverText;
    else if (m_controller->isRunning() && m_progress->isVisible())
        text = tr("Computing %1 × %2 cells…")
                   .arg(m_controller->settings().x.count)
                   .arg(m_controller->settings().y.count);
    else if (m_controller->wasCancelled())
        text = tr("Cancelled: the cells computed so far are shown. Compute to finish the map.");
    else
        text = tr("Hover over a cell for its values; click it to move the platform there.");
    m_messageText = text;
    m_message->setToolTip(text);
    m_message->setText(
        m_message->fontMetrics().elidedText(text, Qt::ElideRight, std::max(40, m_message->width())));
}

void HeatmapPanel::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    updateMessage();
}

void HeatmapPanel::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    m_controller->setLive(m_live->isChecked());
}

void HeatmapPanel::hideEvent(QHideEvent* event) {
    QWidget::hideEvent(event);
    m_controller->setLive(false);
}

QString HeatmapPanel::messageText() const {
    return m_messageText;
}

void HeatmapPanel::report(const Problems& problems, const QString& what) {
    m_problemText = QStringLiteral("%1: %2").arg(what, joinProblems(problems));
    updateMessage();
    emit problemReported(m_problemText);
    // The next change of the map replaces the message.
    QTimer::singleShot(8000, this, [this, text = m_problemText] {
        if (m_problemText == text) {
            m_problemText = joinProblems(m_controller->problems());
            updateMessage();
        }
    });
}

void HeatmapPanel::saveSettings(QSettings& settings) const {
    const HeatmapSettings& s = m_controller->settings();
    settings.beginGroup(QStringLiteral("heatmap"));
    settings.setValue(QStringLiteral("metric"), toQString(workspace::metricName(s.metric)));
    for (const auto& [key, axis] :
         {std::pair{QStringLiteral("x"), &s.x}, std::pair{QStringLiteral("y"), &s.y}}) {
        settings.setValue(key + QStringLiteral("/name"), axisName(*axis));
        settings.setValue(key + QStringLiteral("/minimum"), axis->minimum);
        settings.setValue(key + QStringLiteral("/maximum"), axis->maximum);
        settings.setValue(key + QStringLiteral("/count"), axis->count);
    }
    settings.setValue(QStringLiteral("atHomePose"), s.at_home_pose);
    settings.setValue(QStringLiteral("live"), m_live->isChecked());
    settings.endGroup();
}

void HeatmapPanel::restoreSettings(const QSettings& settings) {
    const QString group = QStringLiteral("heatmap/");
    if (!settings.contains(group + QStringLiteral("metric")))
        return;
    HeatmapSettings s = m_controller->settings();
    if (auto metric = enumFromName<MapMetric>(
            settings.value(group + QStringLiteral("metric")).toString().toStdString()))
        s.metric = *metric;
    for (const auto& [key, axis] :
         {std::pair{QStringLiteral("x/"), &s.x}, std::pair{QStringLiteral("y/"), &s.y}}) {
        bool okMin = false;
        bool okMax = false;
        bool okCount = false;
        const double minimum = settings.value(group + key + QStringLiteral("minimum")).toDouble(&okMin);
        const double maximum = settings.value(group + key + QStringLiteral("maximum")).toDouble(&okMax);
        const int count = settings.value(group + key + QStringLiteral("count")).toInt(&okCount);
        if (!okMin || !okMax || !okCount)
            continue;
        auto restored = workspace::makeMapAxis(
            settings.value(group + key + QStringLiteral("name")).toString().toStdString(), minimum, maximum,
            count);
        if (restored.ok())
            *axis = *restored.value;
    }
    if (axisName(s.x) == axisName(s.y))
        s.y = *defaultHeatmapAxis(s.x.name() == "y" ? "x" : "y", *m_document, s.y.count);
    s.at_home_pose = settings.value(group + QStringLiteral("atHomePose"), s.at_home_pose).toBool();
    m_live->setChecked(settings.value(group + QStringLiteral("live"), m_live->isChecked()).toBool());
    m_controller->setSettings(s);
}

QDockWidget* addHeatmapDock(QMainWindow* window, DesignDocument* document, const DisplayUnits& units,
                            QMenu* viewMenu, Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(QMainWindow::tr("Workspace map"), window);
    dock->setObjectName(QStringLiteral("heatmapDock"));
    // In a scroll area: a dock lower than the panel scrolls; as wide as its controls where the window allows.
    auto* scroll = new VerticalScrollArea(new HeatmapPanel(document, units), dock,
                                          VerticalScrollArea::Width::PrefersContent);
    scroll->setObjectName(QStringLiteral("heatmapScrollArea"));
    dock->setWidget(scroll);
    window->addDockWidget(area, dock);
    if (viewMenu != nullptr) {
        QAction* toggle = dock->toggleViewAction();
        toggle->setObjectName(QStringLiteral("actionShowHeatmap"));
        toggle->setStatusTip(QMainWindow::tr("Show or hide the workspace heat map"));
        viewMenu->addAction(toggle);
    }
    return dock;
}

} // namespace stewart::widgets
