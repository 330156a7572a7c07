#include "stewart/widgets/heatmap/view.h"

#include "stewart/widgets/heatmap/colormap.h"
#include "stewart/widgets/heatmap/labels.h"
#include "view_support.h"

#include "stewart/support/ticks.h"

#include <QEvent>
#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>

#include <algorithm>
#include <cmath>

namespace stewart::widgets {

using workspace::MapAxis;
using workspace::MapMetric;
using workspace::MapResult;
using workspace::Reason;
using workspace::ReasonMask;

using namespace heatmap_view_detail;

namespace {

QString percent(long part, long whole) {
    if (whole <= 0)
        return QStringLiteral("—");
    const double p = 100.0 * static_cast<double>(part) / static_cast<double>(whole);
    if (part > 0 && p < 0.1)
        return QStringLiteral("< 0.1 %");
    return QStringLiteral("%1 %").arg(QString::number(p, 'f', 1));
}

QString minusSign(QString text) {
    return text.replace(QLatin1Char('-'), QChar(0x2212));
}

} // namespace

HeatmapView::HeatmapView(HeatmapController* controller, QWidget* parent)
    : QWidget(parent), m_controller(controller) {
    setObjectName(QStringLiteral("heatmapView"));
    setMouseTracking(true);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    connect(m_controller, &HeatmapController::mapUpdated, this, &HeatmapView::refreshMap);
    connect(m_controller, &HeatmapController::finished, this, [this] { update(); });
    connect(m_controller, &HeatmapController::problemsChanged, this, [this] { update(); });
    connect(m_controller, &HeatmapController::currentPointChanged, this, [this] { update(); });
    connect(m_controller, &HeatmapController::settingsChanged, this, [this] {
        updateLegend();
        update();
    });
    refreshMap();
}

// --- geometry -------------------------------------------------------------------------------------------

HeatmapView::Layout HeatmapView::computeLayout() const {
    Layout l;
    const QFontMetricsF fm(font());
    QFont titleFont = font();
    titleFont.setBold(true);
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.1);
    const QFontMetricsF tfm(titleFont);
    const double line = fm.height();

    const double top = kGap + tfm.height() + line + kGap;
    l.titleBaseline = kGap + tfm.ascent();
    l.subtitleBaseline = kGap + tfm.height() + fm.ascent();

    double tickWidth = fm.horizontalAdvance(QStringLiteral("−0000.0"));
    double barTickWidth = fm.horizontalAdvance(QStringLiteral("0.0000"));
    if (m_result) {
        tickWidth = 0;
        for (const Tick& t : axisTicks(m_result->spec().y, height() - top - 4 * line))
            tickWidth = std::max(tickWidth, fm.horizontalAdvance(t.label));
        barTickWidth = 0;
        for (const Tick& t : colourTicks(height() - top - 4 * line))
            barTickWidth = std::max(barTickWidth, fm.horizontalAdvance(t.label));
        barTickWidth = std::max(barTickWidth, fm.horizontalAdvance(QStringLiteral("—")));
    }
    const double left = kGap + line + kGap + tickWidth + kTickLength + 2;
    const double right = kGap * 2 + kBarWidth + kTickLength + 3 + barTickWidth + kGap + line + kGap;

    // Legend: rows of entries under the x-axis title.
    const double legendWidth = std::max(100.0, width() - left - kGap);
    int rows = 1;
    double x = 0;
    for (const LegendEntry& e : m_legend) {
        const double w = kSwatch + 5 + fm.horizontalAdvance(e.text) + 16;
        if (x > 0 && x + w > legendWidth) {
            ++rows;
            x = 0;
        }
        x += w;
    }
    const double legendHeight = rows * (line + 4);
    const double bottom = kTickLength + 2 + line + 4 + line + kGap + legendHeight + kGap;

    QRectF plot(left, top, std::max(40.0, width() - left - right), std::max(40.0, height() - top - bottom));

    // Equal scales when both axes are lengths or both angles, so that the map is not distorted.
    if (m_result) {
        const MapAxis& ax = m_result->spec().x;
        const MapAxis& ay = m_result->spec().y;
        const bool pose =
            ax.kind == MapAxis::Kind::PoseCoordinate && ay.kind == MapAxis::Kind::PoseCoordinate;
        if (pose && (ax.pose_index < 3) == (ay.pose_index < 3) && ax.count > 1 && ay.count > 1) {
            const auto [x0, x1] = axisEdges(ax);
            const auto [y0, y1] = axisEdges(ay);
            const double aspect = (y1 - y0) / (x1 - x0); // height / width
            if (aspect > 0 && std::isfinite(aspect)) {
                if (plot.width() * aspect > plot.height()) {
                    const double w = plot.height() / aspect;
                    plot.setWidth(w);
                } else {
                    plot.setHeight(plot.width() * aspect);
                }
            }
        }
    }
    // Centre the figure (axes, plot, colour bar) when the plot keeps its aspect and leaves room.
    const double spare = width() - (left + plot.width() + right);
    if (spare > 1)
        plot.translate(spare / 2, 0);
    l.plot = plot;
    l.bar = QRectF(plot.right() + 2 * kGap, plot.top(), kBarWidth, plot.height());
    l.figureLeft = plot.left() - (left - kGap);
    l.figureRight = plot.right() + right - kGap;
    l.legend =
        QRectF(left, plot.bottom() + kTickLength + 2 + line + 4 + line + kGap, legendWidth, legendHeight);
    return l;
}

QRectF HeatmapView::plotRect() const {
    if (!m_result)
        return {};
    return computeLayout().plot;
}

QPointF HeatmapView::cellCentre(int column, int row) const {
    if (!m_result)
        return {};
    const QRectF plot = plotRect();
    const double fx = (column + 0.5) / m_result->columns();
    const double fy = (row + 0.5) / m_result->rows();
    return {plot.left() + fx * plot.width(), plot.bottom() - fy * plot.height()};
}

std::optional<QPoint> HeatmapView::cellAt(QPointF point) const {
    if (!m_result)
        return std::nullopt;
    const QRectF plot = plotRect();
    if (!plot.contains(point) || plot.width() <= 0 || plot.height() <= 0)
        return std::nullopt;
    const int column = std::clamp(
        static_cast<int>(std::floor((point.x() - plot.left()) / plot.width() * m_result->columns())), 0,
        m_result->columns() - 1);
    const int row = std::clamp(
        static_cast<int>(std::floor((plot.bottom() - point.y()) / plot.height() * m_result->rows())), 0,
        m_result->rows() - 1);
    return QPoint(column, row);
}

std::optional<QPointF> HeatmapView::currentPointPosition(const QRectF& plot) const {
    if (!m_result)
        return std::nullopt;
    const MapAxis& ax = m_result->spec().x;
    const MapAxis& ay = m_result->spec().y;
    const HeatmapSettings& s = m_controller->settings();
    // The marker belongs to the axes on show.
    if (s.x.name() != ax.name() || s.y.name() != ay.name())
        return std::nullopt;
    const auto [vx, vy] = m_controller->currentPoint();
    const auto [x0, x1] = axisEdges(ax);
    const auto [y0, y1] = axisEdges(ay);
    const double fx = (vx - x0) / (x1 - x0);
    const double fy = (vy - y0) / (y1 - y0);
    if (!(fx >= 0 && fx <= 1 && fy >= 0 && fy <= 1))
        return std::nullopt;
    return QPointF(plot.left() + fx * plot.width(), plot.bottom() - fy * plot.height());
}

// --- ticks and labels -----------------------------------------------------------------------------------

std::vector<HeatmapView::Tick> HeatmapView::labelledTicks(double lo, double hi, int count) {
    std::vector<HeatmapView::Tick> out;
    const NiceTicks ticks = niceTicks(lo, hi, count);
    for (double v : ticks.values)
        out.push_back({v, minusSign(QString::number(v, 'f', ticks.decimals()))});
    return out;
}

std::vector<HeatmapView::Tick> HeatmapView::axisTicks(const MapAxis& axis, double pixels) const {
    const DisplayUnit unit = heatmapAxisUnit(axis, m_system);
    const auto [lo, hi] = axisEdges(axis);
    const int count = std::clamp(static_cast<int>(pixels / 70.0), 2, 10) + 1;
    return labelledTicks(lo * unit.scale, hi * unit.scale, count);
}

DisplayUnit HeatmapView::shownMetricUnit() const {
    const MapMetric metric = m_result ? m_result->spec().metric : m_controller->settings().metric;
    const double largest =
        m_range ? std::max(std::abs(m_range->first), std::abs(m_range->second)) : std::nan("");
    return metricDisplayUnit(metric, largest, m_system);
}

std::vector<HeatmapView::Tick> HeatmapView::colourTicks(double pixels) const {
    std::vector<Tick> out;
    if (!m_range)
        return out;
    const DisplayUnit unit = shownMetricUnit();
    const double lo = m_range->first * unit.scale;
    const double hi = m_range->second * unit.scale;
    if (!(hi > lo)) {
        out.push_back({lo, minusSign(formatNumber(lo, 4))});
        return out;
    }
    return labelledTicks(lo, hi, std::clamp(static_cast<int>(pixels / 55.0), 2, 10) + 1);
}

QString HeatmapView::colourBarTitle() const {
    const MapMetric metric = m_result ? m_result->spec().metric : m_controller->settings().metric;
    const DisplayUnit unit = shownMetricUnit();
    const QString symbol = metricSymbol(metric);
    return unit.symbol.isEmpty() ? symbol : QStringLiteral("%1 [%2]").arg(symbol, unit.symbol);
}

QStringList HeatmapView::colourBarLabels() const {
    QStringList out;
    const Layout l = computeLayout();
    for (const Tick& t : colourTicks(l.bar.height()))
        out << t.label;
    if (!m_range)
        out << QStringLiteral("—");
    out << colourBarTitle();
    return out;
}

QStringList HeatmapView::legendLabels() const {
    QStringList out;
    for (const LegendEntry& e : m_legend)
        out << e.text;
    return out;
}

QString HeatmapView::titleText() const {
    const MapMetric metric = m_result ? m_result->spec().metric : m_controller->settings().metric;
    return metricTitle(metric);
}

void HeatmapView::setUnitSystem(UnitSystem system) {
    m_system = system;
    update();
}

QString HeatmapView::subtitleText() const {
    if (!m_result)
        return {};
    const workspace::MapSpec& spec = m_result->spec();
    QStringList parts;
    parts << toQString(spec.design.name);
    const bool poseX = spec.x.kind == MapAxis::Kind::PoseCoordinate;
    const bool poseY = spec.y.kind == MapAxis::Kind::PoseCoordinate;
    if (spec.pose) {
        QStringList fixed;
        for (int k = 0; k < 6; ++k) {
            if ((poseX && spec.x.pose_index == k) || (poseY && spec.y.pose_index == k))
                continue;
            const DisplayUnit unit = k < 3 ? millimetres(m_system, 1) : degrees(m_system, 2);
            fixed << QStringLiteral("%1 = %2").arg(toQString(kPoseCoordinateNames[static_cast<size_t>(k)]),
                                                   minusSign(formatQuantity((*spec.pose)[k], unit)));
        }
        parts << tr("at %1").arg(fixed.join(QStringLiteral(", ")));
    } else {
        parts << tr("each design at its home pose");
    }
    return parts.join(QStringLiteral("  ·  "));
}

QString HeatmapView::statusText() const {
    if (!m_result)
        return m_controller->isRunning() ? tr("computing…") : QString();
    const int stride = m_result->completedStride();
    const QString size = QStringLiteral("%1 × %2").arg(m_result->columns()).arg(m_result->rows());
    if (stride == 1)
        return tr("%1 · complete").arg(size);
    const QString preview = tr("%1 · preview 1:%2").arg(size).arg(stride);
    if (!m_controller->isRunning() && m_controller->wasCancelled())
        return tr("cancelled — %1").arg(preview);
    return preview;
}

QString HeatmapView::cellText(int column, int row, bool multiline) const {
    if (!m_result || column < 0 || row < 0 || column >= m_result->columns() || row >= m_result->rows())
        return {};
    const workspace::MapSpec& spec = m_result->spec();
    const auto cell = m_result->previewCell(column, row);
    const double value = m_result->previewValue(column, row);
    const ReasonMask mask = m_result->previewReasons(column, row);
    // The limits of this cell's design (a design-parameter axis may be one of them).
    Design cellDesign;
    Pose cellPose;
    workspace::cellDesignAndPose(spec, column, row, cellDesign, cellPose);
    const QString coordinates =
        QStringLiteral("%1 = %2,  %3 = %4")
            .arg(heatmapAxisLabel(spec.x),
                 minusSign(formatQuantity(spec.x.value(column), heatmapAxisUnit(spec.x, m_system))),
                 heatmapAxisLabel(spec.y),
                 minusSign(formatQuantity(spec.y.value(row), heatmapAxisUnit(spec.y, m_system))));
    const QString symbol = metricSymbol(spec.metric);
    const QString shown = formatMetricValue(value, shownMetricUnit(), QString());
    const QString metric = shown.isEmpty() ? tr("%1 does not exist here").arg(symbol)
                                           : QStringLiteral("%1 = %2").arg(symbol, minusSign(shown));
    QString state;
    if (mask == workspace::kReachable) {
        state = tr("reachable");
    } else if (mask == workspace::kSingular) {
        state = tr("singular: %1").arg(reasonDescription(workspace::kSingular, &cellDesign, m_system));
    } else {
        QStringList reasons;
        for (Reason r : workspace::kReasons)
            if ((mask & r) != 0)
                reasons << (multiline ? QStringLiteral("%1 (%2)").arg(
                                            reasonLabel(r), reasonDescription(r, &cellDesign, m_system))
                                      : reasonLabel(r));
        state = tr("not reachable: %1")
                    .arg(reasons.join(multiline ? QStringLiteral(";\n    ") : QStringLiteral(", ")));
    }
    QStringList lines{coordinates, metric, state};
    if (cell && (cell->first != column || cell->second != row))
        lines << tr("(preview: the nearest computed cell)");
    return lines.join(multiline ? QStringLiteral("\n") : QStringLiteral("  ·  "));
}

QString HeatmapView::toolTipAt(QPointF point) const {
    const auto cell = cellAt(point);
    if (!cell)
        return {};
    return cellText(cell->x(), cell->y(), true);
}

// --- the map on show -------------------------------------------------------------------------------------

void HeatmapView::refreshMap() {
    m_result = m_controller->result();
    m_range.reset();
    if (m_result) {
        const int s = std::max(1, m_result->completedStride());
        m_stride = s;
        double lo = INFINITY;
        double hi = -INFINITY;
        double anyLo = INFINITY;
        double anyHi = -INFINITY;
        for (int r = 0; r < m_result->rows(); r += s)
            for (int c = 0; c < m_result->columns(); c += s) {
                const double v = m_result->value(c, r);
                if (!std::isfinite(v))
                    continue;
                anyLo = std::min(anyLo, v);
                anyHi = std::max(anyHi, v);
                if (m_result->reasons(c, r) == workspace::kReachable) {
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
            }
        if (lo <= hi)
            m_range = std::pair{lo, hi};
        else if (anyLo <= anyHi)
            m_range = std::pair{anyLo, anyHi};
    }
    updateLegend();
    rebuildImage();
    update();
}

void HeatmapView::updateLegend() {
    m_legend.clear();
    if (!m_result)
        return;
    const int s = std::max(1, m_result->completedStride());
    std::array<long, workspace::kReasons.size()> counts{};
    long reachable = 0;
    long total = 0;
    for (int r = 0; r < m_result->rows(); r += s)
        for (int c = 0; c < m_result->columns(); c += s) {
            ++total;
            const Reason p = workspace::primaryReason(m_result->reasons(c, r));
            if (p == workspace::kReachable) {
                ++reachable;
                continue;
            }
            for (size_t k = 0; k < workspace::kReasons.size(); ++k)
                if (p == workspace::kReasons[k])
                    ++counts[k];
        }
    m_legend.push_back({0, tr("reachable %1").arg(percent(reachable, total))});
    for (size_t k = 0; k < workspace::kReasons.size(); ++k)
        if (counts[k] > 0)
            m_legend.push_back(
                {workspace::kReasons[k], QStringLiteral("%1 %2").arg(reasonLabel(workspace::kReasons[k]),
                                                                     percent(counts[k], total))});
    const bool design = m_result->spec().x.kind == MapAxis::Kind::DesignParameter ||
                        m_result->spec().y.kind == MapAxis::Kind::DesignParameter;
    m_legend.push_back({-1, design ? tr("current design") : tr("current pose")});
}

void HeatmapView::rebuildImage() {
    m_image = QImage();
    if (!m_result)
        return;
    const QRectF plot = computeLayout().plot;
    const double dpr = devicePixelRatioF();
    const int w = std::max(1, static_cast<int>(std::lround(plot.width() * dpr)));
    const int h = std::max(1, static_cast<int>(std::lround(plot.height() * dpr)));
    m_image = QImage(w, h, QImage::Format_RGB32);
    m_image.setDevicePixelRatio(dpr);
    m_imageRect = plot;
    const int s = std::max(1, m_result->completedStride());
    const int columns = m_result->columns();
    const int rows = m_result->rows();
    // Each pixel shows the finished-lattice cell standing for the cell under its centre.
    std::vector<int> cellColumn(static_cast<size_t>(w));
    for (int px = 0; px < w; ++px) {
        const int c = std::min(columns - 1, static_cast<int>((px + 0.5) / w * columns));
        cellColumn[static_cast<size_t>(px)] = c - c % s;
    }
    const bool haveRange = m_range.has_value();
    const double lo = haveRange ? m_range->first : 0.0;
    const double span = haveRange ? m_range->second - m_range->first : 0.0;
    for (int py = 0; py < h; ++py) {
        const int r0 = std::min(rows - 1, static_cast<int>((h - py - 0.5) / h * rows));
        const int r = r0 - r0 % s;
        auto* line = reinterpret_cast<QRgb*>(m_image.scanLine(py));
        for (int px = 0; px < w; ++px) {
            const int c = cellColumn[static_cast<size_t>(px)];
            const ReasonMask mask = m_result->reasons(c, r);
            if (mask != workspace::kReachable) {
                line[px] = reasonPixel(workspace::primaryReason(mask), px, py);
                continue;
            }
            const double v = m_result->value(c, r);
            if (!std::isfinite(v) || !haveRange) {
                line[px] = reasonPixel(workspace::kInvalidDesign, px, py);
                continue;
            }
            line[px] = viridisRgb(span > 0 ? (v - lo) / span : 0.5);
        }
    }
}

// --- painting --------------------------------------------------------------------------------------------

// --- interaction -----------------------------------------------------------------------------------------

void HeatmapView::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    rebuildImage();
}

void HeatmapView::changeEvent(QEvent* event) {
    QWidget::changeEvent(event);
    if (event->type() == QEvent::FontChange || event->type() == QEvent::PaletteChange)
        rebuildImage();
}

void HeatmapView::mouseMoveEvent(QMouseEvent* event) {
    const auto cell = cellAt(event->position());
    setCursor(cell ? Qt::CrossCursor : Qt::ArrowCursor);
    if (cell != m_hover) {
        m_hover = cell;
        emit cellHovered(cell ? cell->x() : -1, cell ? cell->y() : -1);
        update();
    }
    QWidget::mouseMoveEvent(event);
}

void HeatmapView::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton)
        m_pressed = cellAt(event->position());
    QWidget::mousePressEvent(event);
}

void HeatmapView::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        const auto cell = cellAt(event->position());
        if (cell && m_pressed == cell)
            emit cellClicked(cell->x(), cell->y());
        m_pressed.reset();
    }
    QWidget::mouseReleaseEvent(event);
}

void HeatmapView::leaveEvent(QEvent* event) {
    if (m_hover) {
        m_hover.reset();
        emit cellHovered(-1, -1);
        update();
    }
    QWidget::leaveEvent(event);
}

bool HeatmapView::event(QEvent* event) {
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        const QString text = toolTipAt(help->pos());
        if (text.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(help->globalPos(), text, this);
        return true;
    }
    return QWidget::event(event);
}

} // namespace stewart::widgets
