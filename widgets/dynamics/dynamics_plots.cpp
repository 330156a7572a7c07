#include "stewart/widgets/dynamics/dynamics_plots.h"

#include "stewart/widgets/dynamics/dynamics_reference_form.h"
#include "stewart/widgets/dynamics/plot_decimation.h"
#include "stewart/widgets/panels/chart_ticks.h"
#include "stewart/widgets/panels/format.h"
#include "stewart/widgets/panels/png_export.h"

#include <QChart>
#include <QChartView>
#include <QCoreApplication>
#include <QFileInfo>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QHeaderView>
#include <QImage>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QPainter>
#include <QPen>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QTableWidget>
#include <QTextStream>
#include <QTimer>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace stewart::widgets {

namespace {

const QColor kLegColours[6] = {QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e), QColor(0x2c, 0xa0, 0x2c),
                               QColor(0xd6, 0x27, 0x28), QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b)};

QChartView* makeChartView(QWidget* parent, const QString& name) {
    auto* view = new QChartView(new QChart, parent);
    view->setObjectName(name);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumSize(240, 160);
    view->chart()->legend()->setAlignment(Qt::AlignRight);
    // The ticks follow the plot's size: the dock's, or an export's while it is drawn.
    QChart* chart = view->chart();
    keepNiceTicks(chart);
    return view;
}

//! Remove the chart's series and axes and give it `title`.
void resetChart(QChart* chart, const QString& title) {
    chart->removeAllSeries();
    for (QAbstractAxis* axis : chart->axes()) {
        chart->removeAxis(axis); // gives the axis back to us (LeakSanitizer: every run leaked its axes)
        delete axis;
    }
    chart->setTitle(title);
}

//! Two value axes on `chart` with titles.
std::pair<QValueAxis*, QValueAxis*> addValueAxes(QChart* chart, const QString& x, const QString& y) {
    auto* xAxis = new QValueAxis;
    xAxis->setTitleText(x);
    auto* yAxis = new QValueAxis;
    yAxis->setTitleText(y);
    chart->addAxis(xAxis, Qt::AlignBottom);
    chart->addAxis(yAxis, Qt::AlignLeft);
    return {xAxis, yAxis};
}

//! Draw `view`'s chart into `painter` laid out at `size` (also when the view was never shown), then give the
//! chart its on-screen size back.
void renderChart(QPainter& painter, QChartView* view, const QSizeF& size) {
    QChart* chart = view->chart();
    const QRectF before = chart->geometry();
    // Laid out twice: the ticks follow the new plot area, and their labels move it a little.
    const auto layOut = [chart](const QRectF& geometry) {
        chart->setGeometry(geometry);
        for (int pass = 0; pass < 2; ++pass) {
            if (QGraphicsLayout* layout = chart->layout())
                layout->activate();
            QCoreApplication::sendPostedEvents(chart);
            tickValueAxes(chart);
        }
    };
    layOut(QRectF(QPointF(0, 0), size));
    chart->scene()->render(&painter, QRectF(QPointF(0, 0), size), QRectF(QPointF(0, 0), size));
    layOut(before);
}

QString timeTitle() {
    return QCoreApplication::translate("stewart::widgets::DynamicsPlots", "t [%1]")
        .arg(dynamicsTimeUnit().symbol);
}

} // namespace

DynamicsPlots::DynamicsPlots(QWidget* parent) : QTabWidget(parent) {
    setObjectName(QStringLiteral("dynamicsPlots"));
    addTab(makeChartView(this, QStringLiteral("dynamicsPoseChart")), tr("Pose"));
    addTab(makeChartView(this, QStringLiteral("dynamicsErrorChart")), tr("Leg errors"));
    addTab(makeChartView(this, QStringLiteral("dynamicsForceChart")), tr("Forces"));
    addTab(makeChartView(this, QStringLiteral("dynamicsBodeChart")), tr("Bode"));
    m_modes = new QTableWidget(0, kModeShapeColumn + 6, this);
    m_modes->setObjectName(QStringLiteral("dynamicsModes"));
    QStringList headers{tr("Mode"), tr("Frequency [Hz]"), tr("Damping ratio")};
    for (int k = 0; k < 6; ++k)
        headers << QStringLiteral("%1 [%2]").arg(
            toQString(kPoseCoordinates[static_cast<std::size_t>(k)].name),
            k < 3 ? QStringLiteral("m") : QStringLiteral("rad"));
    m_modes->setHorizontalHeaderLabels(headers);
    for (int k = 0; k < 6; ++k)
        m_modes->horizontalHeaderItem(kModeShapeColumn + k)
            ->setToolTip(
                tr("Mode shape: the open-loop mode as a twist of the platform (x y z of P's origin in "
                   "m, rx ry rz in rad), scaled so that its largest component is 1; the shade is its "
                   "size, blue positive, orange negative. Closed-loop poles have no shape here."));
    m_modes->verticalHeader()->setVisible(false);
    m_modes->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_modes->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    for (int k = 0; k < 6; ++k) // the shape's six columns share the width left
        m_modes->horizontalHeader()->setSectionResizeMode(kModeShapeColumn + k, QHeaderView::Stretch);
    addTab(m_modes, tr("Modes"));
    m_plotTimer = new QTimer(this);
    m_plotTimer->setInterval(0);
    connect(m_plotTimer, &QTimer::timeout, this, &DynamicsPlots::addPendingSeries);
}

DynamicsPlots::~DynamicsPlots() {
    dropPendingSeries();
}

QChartView* DynamicsPlots::chartView(int index) const {
    return index >= 0 && index < kChartCount ? qobject_cast<QChartView*>(widget(index)) : nullptr;
}

void DynamicsPlots::attachPending(const PendingSeries& pending) {
    pending.chart->addSeries(pending.series);
    pending.series->attachAxis(pending.x);
    pending.series->attachAxis(pending.y);
    if (pending.series->name().isEmpty())
        for (QLegendMarker* marker : pending.chart->legend()->markers(pending.series))
            marker->setVisible(false); // one legend entry for both ±force_max lines
}

void DynamicsPlots::attachAll() const {
    for (const PendingSeries& pending : m_pendingSeries)
        attachPending(pending);
    m_pendingSeries.clear();
}

void DynamicsPlots::addPendingSeries() {
    if (!m_pendingSeries.isEmpty())
        attachPending(m_pendingSeries.takeFirst());
    if (!m_pendingSeries.isEmpty())
        return;
    m_plotTimer->stop();
    emit drawn();
}

void DynamicsPlots::dropPendingSeries() {
    for (const PendingSeries& pending : m_pendingSeries)
        delete pending.series;
    m_pendingSeries.clear();
}

void DynamicsPlots::plot(int index, QLineSeries* series, QList<QPointF> points) {
    // One replace, not an append per point: 10 001 samples would block the GUI thread for half a second.
    series->replace(decimateMinMax(points));
    m_plotData[static_cast<std::size_t>(index)].append(PlotData{series->name(), std::move(points)});
}

void DynamicsPlots::show(const DynamicsRun* run, bool stale, UnitSystem system) {
    const QString suffix = stale ? tr(" (stale)") : QString();
    m_cursors = {}; // deleted with their charts' series below
    dropPendingSeries();
    m_plotTimer->start(); // the series below, then `drawn`
    resetChart(chartView(PoseTab)->chart(), tr("Pose against reference") + suffix);
    resetChart(chartView(ErrorTab)->chart(), tr("Leg-length errors ℓ_ref − ℓ") + suffix);
    resetChart(chartView(ForceTab)->chart(), tr("Actuator forces") + suffix);
    resetChart(chartView(BodeTab)->chart(), tr("Reference → pose, magnitude") + suffix);
    for (QList<PlotData>& series : m_plotData)
        series.clear();
    showModes(run);
    if (run == nullptr)
        return;
    if (run->simulation && !run->simulation->samples.empty()) {
        const control::SimulationResult& s = *run->simulation;
        plotPose(*run, system);
        plotLegs(
            ErrorTab, s, tr("ℓ_ref − ℓ"), dynamicsLengthUnit(system),
            [](const control::SimulationSample& sample) { return sample.leg_length_errors; }, 0.0);
        plotLegs(
            ForceTab, s, tr("f"), DisplayUnit{QStringLiteral("N"), 1.0, 2},
            [](const control::SimulationSample& sample) { return sample.actuator_forces; },
            s.summary.force_max);
    }
    if (run->response && !run->response->frequency.empty())
        plotBode(*run);
}

void DynamicsPlots::showModes(const DynamicsRun* run) {
    m_modes->setRowCount(0);
    if (run == nullptr || !run->modes)
        return;
    const dynamics::Modes& modes = *run->modes;
    const int open = 6, closed = static_cast<int>(run->poles.size());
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
        for (int c = 0; c < 6; ++c)
            setShapeCell(k, c, modes.shapes(c, k));
    }
    for (int k = 0; k < closed; ++k) {
        const control::Pole& pole = run->poles[static_cast<std::size_t>(k)];
        set(open + k, 0, tr("closed loop %1").arg(k + 1));
        set(open + k, 1, QString::number(pole.frequency, 'f', 1));
        set(open + k, 2, formatNumber(pole.damping_ratio, 3));
        for (int c = 0; c < 6; ++c)
            set(open + k, kModeShapeColumn + c, QStringLiteral("—"));
    }
}

void DynamicsPlots::setShapeCell(int row, int component, double value) {
    // Two decimals of the component, a shade of its size: a mode reads as "z 1.00, rx −0.42" at a glance.
    const double v = std::isfinite(value) ? value : 0.0;
    const double shown = std::abs(v) < 0.005 ? 0.0 : v; // "0.00", not "−0.00"
    auto* item =
        new QTableWidgetItem(QString::number(shown, 'f', 2).replace(QLatin1Char('-'), QChar(0x2212)));
    item->setData(Qt::UserRole, v); // the number, for the CSV
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    QColor shade = v >= 0 ? kLegColours[0] : kLegColours[1];
    shade.setAlphaF(static_cast<float>(0.6 * std::min(1.0, std::abs(v))));
    item->setBackground(shade);
    m_modes->setItem(row, kModeShapeColumn + component, item);
}

void DynamicsPlots::plotPose(const DynamicsRun& run, UnitSystem system) {
    const control::SimulationResult& s = *run.simulation;
    const int axis = s.summary.axis;
    const DisplayUnit unit = dynamicsAxisUnit(axis, system);
    const double ms = dynamicsTimeUnit().scale;
    const double offset = run.reference.start[axis];
    QChart* chart = chartView(PoseTab)->chart();
    const auto [time, value] =
        addValueAxes(chart, timeTitle(),
                     tr("%1 − start [%2]")
                         .arg(toQString(kPoseCoordinates[static_cast<std::size_t>(axis)].name), unit.symbol));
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
        const double t = sample.time * ms;
        const double q = (sample.pose[axis] - offset) * unit.scale;
        const double qr = (sample.pose_reference[axis] - offset) * unit.scale;
        actualPoints.append(QPointF(t, q));
        wantedPoints.append(QPointF(t, qr));
        low = std::min({low, q, qr});
        high = std::max({high, q, qr});
    }
    // The CSV's columns in the chart's order: reference, then pose.
    plot(PoseTab, wanted, std::move(wantedPoints));
    plot(PoseTab, actual, std::move(actualPoints));
    // The ranges before the series: a range changed later would lay every attached series out again.
    time->setRange(0.0, s.samples.back().time * ms);
    const double margin = 0.05 * std::max(high - low, 1e-12);
    value->setRange(low - margin, high + margin);
    tickValueAxes(chart);
    m_pendingSeries << PendingSeries{chart, wanted, time, value} << PendingSeries{chart, actual, time, value};
    addTimeCursor(PoseTab, time, value);
}

template <class Field>
void DynamicsPlots::plotLegs(int index, const control::SimulationResult& s, const QString& title,
                             const DisplayUnit& unit, Field field, double limit) {
    QChart* chart = chartView(index)->chart();
    const double ms = dynamicsTimeUnit().scale;
    const auto [x, y] =
        addValueAxes(chart, timeTitle(), title + QStringLiteral(" [") + unit.symbol + QStringLiteral("]"));
    double lo = 0, hi = 0;
    QList<QLineSeries*> lines;
    for (int leg = 0; leg < kLegCount; ++leg) {
        auto* series = new QLineSeries;
        series->setName(tr("leg %1").arg(leg + 1));
        series->setPen(QPen(kLegColours[leg], 1.2));
        QList<QPointF> points;
        points.reserve(static_cast<qsizetype>(s.samples.size()));
        for (const control::SimulationSample& sample : s.samples) {
            const double v = field(sample)[leg] * unit.scale;
            points.append(QPointF(sample.time * ms, v));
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
            line->append(0.0, sign * limit * unit.scale);
            line->append(s.samples.back().time * ms, sign * limit * unit.scale);
            lines << line;
        }
        lo = std::min(lo, -limit * unit.scale);
        hi = std::max(hi, limit * unit.scale);
    }
    x->setRange(0.0, s.samples.back().time * ms);
    const double m = 0.05 * std::max(hi - lo, 1e-12);
    y->setRange(lo - m, hi + m);
    tickValueAxes(chart);
    for (QLineSeries* line : lines)
        m_pendingSeries << PendingSeries{chart, line, x, y};
    addTimeCursor(index, x, y);
}

void DynamicsPlots::plotBode(const DynamicsRun& run) {
    const control::FrequencyResponse& r = *run.response;
    QChart* chart = chartView(BodeTab)->chart();
    auto* f = new QLogValueAxis;
    f->setTitleText(tr("f [Hz]"));
    f->setBase(10.0);
    f->setLabelFormat(QStringLiteral("%g"));
    auto* db = new QValueAxis;
    db->setTitleText(tr("|T_kk| [dB]"));
    chart->addAxis(f, Qt::AlignBottom);
    chart->addAxis(db, Qt::AlignLeft);
    double lo = -3.0, hi = 3.0;
    // A frequency is drawn only where every axis has a positive finite magnitude, so the six series share
    // their frequencies (the CSV export writes them as rows).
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
            if (!drawn[i])
                continue;
            const double v = 20.0 * std::log10(r.magnitude[i][k]);
            points.append(QPointF(r.frequency[i], v));
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        plot(BodeTab, series, std::move(points));
        lines << series;
    }
    lo = std::max(lo, -80.0);
    auto* requirement = new QLineSeries;
    requirement->setName(tr("required bandwidth"));
    requirement->setPen(QPen(Qt::red, 1.0, Qt::DashLine));
    requirement->append(run.bandwidth_requirement, lo);
    requirement->append(run.bandwidth_requirement, hi);
    auto* minus3 = new QLineSeries;
    minus3->setName(tr("−3 dB"));
    minus3->setPen(QPen(Qt::gray, 1.0, Qt::DotLine));
    minus3->append(r.frequency.front(), -3.0);
    minus3->append(r.frequency.back(), -3.0);
    lines << requirement << minus3;
    f->setRange(r.frequency.front(), r.frequency.back());
    db->setRange(lo - 3.0, hi + 3.0);
    tickValueAxes(chart);
    for (QLineSeries* line : lines)
        m_pendingSeries << PendingSeries{chart, line, f, db};
}

void DynamicsPlots::addTimeCursor(int index, QValueAxis* time, QValueAxis* value) {
    auto* cursor = new QLineSeries;
    cursor->setObjectName(QStringLiteral("dynamicsTimeCursor"));
    cursor->setPen(QPen(QColor(0x30, 0x30, 0x30), 1.0));
    cursor->setVisible(false); // until the replay shows a sample; no name, so no legend entry
    m_cursors[static_cast<std::size_t>(index)] = Cursor{cursor, value};
    m_pendingSeries << PendingSeries{chartView(index)->chart(), cursor, time, value};
}

void DynamicsPlots::showTimeCursor(double time) {
    const double t = time * dynamicsTimeUnit().scale;
    for (const Cursor& c : m_cursors)
        if (c.line != nullptr) {
            c.line->replace(QList<QPointF>{{t, c.value->min()}, {t, c.value->max()}});
            c.line->setVisible(true);
            if (QChart* chart = c.line->chart()) // a shown series shows its legend marker again
                for (QLegendMarker* marker : chart->legend()->markers(c.line))
                    marker->setVisible(false);
        }
}

void DynamicsPlots::hideTimeCursor() {
    for (const Cursor& c : m_cursors)
        if (c.line != nullptr)
            c.line->setVisible(false);
}

void DynamicsPlots::writeCsv(int index, QIODevice& file) const {
    QTextStream out(&file);
    if (index == ModesTab) {
        // The table's columns; a shape component as its number (empty for a closed-loop pole).
        out << "mode,frequency [Hz],damping ratio";
        for (int c = kModeShapeColumn; c < m_modes->columnCount(); ++c)
            out << ",shape " << m_modes->horizontalHeaderItem(c)->text();
        out << '\n';
        out.setRealNumberPrecision(12);
        for (int r = 0; r < m_modes->rowCount(); ++r) {
            out << m_modes->item(r, 0)->text() << ',' << m_modes->item(r, 1)->text() << ','
                << m_modes->item(r, 2)->text();
            for (int c = kModeShapeColumn; c < m_modes->columnCount(); ++c) {
                out << ',';
                if (const QVariant v = m_modes->item(r, c)->data(Qt::UserRole); v.isValid())
                    out << v.toDouble();
            }
            out << '\n';
        }
        out.flush();
        return;
    }
    // The plotted data at full resolution (the chart draws it decimated): the x of the first series, then
    // every data series' y, in the plot's units.
    const QList<PlotData>& series = m_plotData[static_cast<std::size_t>(index)];
    QString xTitle, yTitle;
    for (QAbstractAxis* axis : chartView(index)->chart()->axes())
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
    out.flush();
}

QString DynamicsPlots::exportPlot(int index, const QString& path, bool overwrite, QSize size,
                                  double scale) const {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg") && suffix != QLatin1String("csv"))
        return tr("%1: the file name must end in .png, .svg or .csv").arg(path);
    if (index < 0 || index > ModesTab)
        return tr("no plot %1").arg(index);
    if (index == ModesTab && suffix != QLatin1String("csv"))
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
    attachAll(); // every series drawn before the chart is exported
    QChartView* view = chartView(index);
    const double draw = exportDrawScale(size);
    if (suffix == QLatin1String("csv")) {
        writeCsv(index, file);
    } else if (suffix == QLatin1String("png")) {
        // `size` logical pixels drawn at `scale` pixels each, 96 × scale dpi; a figure larger than the dock's
        // is laid out smaller and drawn larger (exportDrawScale), so its text grows with it.
        QImage image = pngExportImage(png, Qt::white);
        image.setDevicePixelRatio(scale * draw);
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        renderChart(painter, view, QSizeF(size) / draw);
        painter.end();
        image.setDevicePixelRatio(scale);
        if (!image.save(&file, "PNG"))
            return tr("%1: could not encode the PNG").arg(path);
    } else {
        // The PNG's layout as vectors: one SVG user unit per logical pixel at 96 dpi (800 × 500 is
        // 211.7 × 132.3 mm).
        QSvgGenerator svg;
        svg.setOutputDevice(&file);
        svg.setSize(size);
        svg.setViewBox(QRect(QPoint(0, 0), size));
        svg.setResolution(static_cast<int>(kLogicalDpi));
        svg.setTitle(view->chart()->title());
        QPainter painter(&svg);
        painter.scale(draw, draw);
        renderChart(painter, view, QSizeF(size) / draw);
        painter.end();
    }
    if (!file.commit())
        return tr("%1: %2").arg(path, file.errorString());
    return {};
}

} // namespace stewart::widgets
