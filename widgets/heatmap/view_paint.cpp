// The heat-map view's painting: the cells, the axes with their ticks and titles, the colour bar, the legend
// of unreachable reasons and the crosshair at the current pose.
#include "stewart/widgets/heatmap/view.h"

#include "stewart/widgets/heatmap/colormap.h"
#include "stewart/widgets/heatmap/labels.h"
#include "view_support.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace stewart::widgets {

using namespace heatmap_view_detail;
using workspace::MapMetric;
using workspace::MapResult;
using workspace::ReasonMask;

void HeatmapView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), palette().window());
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setRenderHint(QPainter::TextAntialiasing, true);
    const Layout layout = computeLayout();

    QFont titleFont = font();
    titleFont.setBold(true);
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.1);
    painter.setPen(palette().color(QPalette::WindowText));
    // Status on the right of the title line; the title gives way when both do not fit.
    const QString status = statusText();
    const QFontMetricsF fm(font());
    const double right = std::min(layout.figureRight, width() - kGap);
    const double statusWidth = status.isEmpty() ? 0.0 : fm.horizontalAdvance(status);
    painter.setFont(titleFont);
    painter.drawText(QPointF(layout.figureLeft, layout.titleBaseline),
                     QFontMetricsF(titleFont).elidedText(titleText(), Qt::ElideRight,
                                                         right - layout.figureLeft - statusWidth - 12));
    painter.setFont(font());
    if (!status.isEmpty()) {
        painter.setPen(palette().color(QPalette::PlaceholderText));
        painter.drawText(QPointF(right - statusWidth, layout.titleBaseline), status);
    }
    painter.setPen(palette().color(QPalette::PlaceholderText));
    painter.drawText(QPointF(layout.figureLeft, layout.subtitleBaseline),
                     fm.elidedText(subtitleText(), Qt::ElideRight, width() - layout.figureLeft - kGap));

    if (!m_result) {
        painter.setPen(palette().color(QPalette::WindowText));
        QString text = m_controller->isRunning() ? tr("Computing the map…") : tr("No map");
        if (!m_controller->problems().empty()) {
            QStringList lines;
            for (const Problem& p : m_controller->problems())
                lines << toQString(p.path.empty() ? p.message : p.path + ": " + p.message);
            text = tr("No map: %1").arg(lines.join(QStringLiteral("\n")));
        }
        painter.drawText(rect().adjusted(20, 20, -20, -20), Qt::AlignCenter | Qt::TextWordWrap, text);
        return;
    }

    if (m_image.isNull() || m_imageRect != layout.plot)
        rebuildImage();
    painter.drawImage(layout.plot.topLeft(), m_image);

    if (m_hover) {
        const double cw = layout.plot.width() / m_result->columns();
        const double ch = layout.plot.height() / m_result->rows();
        if (cw >= 3 && ch >= 3) {
            const QPointF c = cellCentre(m_hover->x(), m_hover->y());
            painter.setPen(QPen(Qt::white, 1.5));
            painter.setBrush(Qt::NoBrush);
            painter.drawRect(QRectF(c.x() - cw / 2, c.y() - ch / 2, cw, ch));
        }
    }
    drawCrosshair(painter, layout.plot);
    drawAxes(painter, layout);
    drawColourBar(painter, layout);
    drawLegend(painter, layout);
}

void HeatmapView::drawAxes(QPainter& painter, const Layout& layout) const {
    const QRectF& plot = layout.plot;
    const QColor text = palette().color(QPalette::WindowText);
    const QFontMetricsF fm(font());
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(text, 1.0));
    painter.drawRect(plot);

    const MapAxis& ax = m_result->spec().x;
    const MapAxis& ay = m_result->spec().y;
    {
        const DisplayUnit unit = heatmapAxisUnit(ax, m_system);
        const auto [lo, hi] = axisEdges(ax);
        for (const Tick& t : axisTicks(ax, plot.width())) {
            const double f = (t.value / unit.scale - lo) / (hi - lo);
            const double x = plot.left() + f * plot.width();
            painter.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + kTickLength));
            const double w = fm.horizontalAdvance(t.label);
            painter.drawText(QPointF(x - w / 2, plot.bottom() + kTickLength + 2 + fm.ascent()), t.label);
        }
        const QString title = heatmapAxisTitle(ax, m_system);
        painter.drawText(QPointF(plot.center().x() - fm.horizontalAdvance(title) / 2,
                                 plot.bottom() + kTickLength + 2 + fm.height() + 4 + fm.ascent()),
                         title);
    }
    {
        const DisplayUnit unit = heatmapAxisUnit(ay, m_system);
        const auto [lo, hi] = axisEdges(ay);
        for (const Tick& t : axisTicks(ay, plot.height())) {
            const double f = (t.value / unit.scale - lo) / (hi - lo);
            const double y = plot.bottom() - f * plot.height();
            painter.drawLine(QPointF(plot.left() - kTickLength, y), QPointF(plot.left(), y));
            const double w = fm.horizontalAdvance(t.label);
            painter.drawText(QPointF(plot.left() - kTickLength - 3 - w, y + fm.ascent() / 2 - 1), t.label);
        }
        const QString title = heatmapAxisTitle(ay, m_system);
        painter.save();
        painter.translate(layout.figureLeft + fm.ascent(),
                          plot.center().y() + fm.horizontalAdvance(title) / 2);
        painter.rotate(-90);
        painter.drawText(QPointF(0, 0), title);
        painter.restore();
    }
}

void HeatmapView::drawColourBar(QPainter& painter, const Layout& layout) const {
    const QRectF& bar = layout.bar;
    const QColor text = palette().color(QPalette::WindowText);
    const QFontMetricsF fm(font());
    painter.setRenderHint(QPainter::Antialiasing, false);
    const int h = static_cast<int>(bar.height());
    if (m_range && m_range->second > m_range->first) {
        for (int k = 0; k < h; ++k)
            painter.fillRect(QRectF(bar.left(), bar.bottom() - k - 1, bar.width(), 1.0),
                             QColor(viridisRgb((k + 0.5) / h)));
    } else if (m_range) {
        painter.fillRect(bar, QColor(viridisRgb(0.5)));
    } else {
        painter.fillRect(bar, QColor(reasonPixel(workspace::kInvalidDesign, 0, 1)));
    }
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setPen(QPen(text, 1.0));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(bar);

    const DisplayUnit unit = shownMetricUnit();
    const std::vector<Tick> ticks = colourTicks(bar.height());
    double labelRight = bar.right() + kTickLength + 3;
    for (const Tick& t : ticks) {
        double f = 0.5;
        if (m_range && m_range->second > m_range->first)
            f = (t.value / unit.scale - m_range->first) / (m_range->second - m_range->first);
        const double y = bar.bottom() - f * bar.height();
        painter.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + kTickLength, y));
        painter.drawText(QPointF(bar.right() + kTickLength + 3, y + fm.ascent() / 2 - 1), t.label);
        labelRight = std::max(labelRight, bar.right() + kTickLength + 3 + fm.horizontalAdvance(t.label));
    }
    if (!m_range)
        painter.drawText(QPointF(bar.right() + kTickLength + 3, bar.center().y() + fm.ascent() / 2),
                         QStringLiteral("—"));
    const QString title = colourBarTitle();
    painter.save();
    painter.translate(labelRight + kGap + fm.ascent(), bar.center().y() + fm.horizontalAdvance(title) / 2);
    painter.rotate(-90);
    painter.drawText(QPointF(0, 0), title);
    painter.restore();
}

void HeatmapView::drawLegend(QPainter& painter, const Layout& layout) const {
    const QFontMetricsF fm(font());
    const QColor text = palette().color(QPalette::WindowText);
    const double line = fm.height() + 4;
    auto entryWidth = [&](const LegendEntry& e) { return kSwatch + 5 + fm.horizontalAdvance(e.text) + 16; };
    // Rows as computeLayout counted them, each centred under the plot.
    std::vector<std::vector<const LegendEntry*>> rows(1);
    double x = 0;
    for (const LegendEntry& e : m_legend) {
        const double w = entryWidth(e);
        if (x > 0 && x + w > layout.legend.width()) {
            rows.emplace_back();
            x = 0;
        }
        rows.back().push_back(&e);
        x += w;
    }
    double y = layout.legend.top();
    for (const auto& row : rows) {
        double total = -16;
        for (const LegendEntry* e : row)
            total += entryWidth(*e);
        x = std::clamp(layout.plot.center().x() - total / 2, kGap, std::max(kGap, width() - kGap - total));
        for (const LegendEntry* e : row) {
            const QRectF swatch(x, y + (fm.height() - kSwatch) / 2, kSwatch, kSwatch);
            if (e->reason == -1) {
                painter.fillRect(swatch, QColor(viridisRgb(0.35)));
                painter.save();
                painter.setClipRect(swatch);
                const QPointF c = swatch.center();
                for (const QPen& pen : {QPen(QColor(0, 0, 0, 110), 3), QPen(Qt::white, 1.3)}) {
                    painter.setPen(pen);
                    painter.drawEllipse(c, 4, 4);
                    painter.drawLine(QPointF(swatch.left(), c.y()), QPointF(c.x() - 4, c.y()));
                    painter.drawLine(QPointF(c.x() + 4, c.y()), QPointF(swatch.right(), c.y()));
                }
                painter.restore();
            } else {
                QImage image(static_cast<int>(kSwatch), static_cast<int>(kSwatch), QImage::Format_RGB32);
                for (int py = 0; py < image.height(); ++py)
                    for (int px = 0; px < image.width(); ++px)
                        image.setPixel(px, py,
                                       e->reason == 0
                                           ? viridisRgb(static_cast<double>(px) / (image.width() - 1))
                                           : reasonPixel(static_cast<Reason>(e->reason), px, py));
                painter.drawImage(swatch.topLeft(), image);
            }
            painter.setPen(QPen(text.lighter(150), 0.8));
            painter.setBrush(Qt::NoBrush);
            painter.drawRect(swatch);
            painter.setPen(text);
            painter.drawText(QPointF(x + kSwatch + 5, y + fm.ascent()), e->text);
            x += entryWidth(*e);
        }
        y += line;
    }
}

void HeatmapView::drawCrosshair(QPainter& painter, const QRectF& plot) const {
    const auto at = currentPointPosition(plot);
    if (!at) {
        const QFontMetricsF fm(font());
        const QString text = tr("current point outside the map");
        const QRectF box(plot.left() + 6, plot.top() + 6, fm.horizontalAdvance(text) + 10, fm.height() + 4);
        painter.fillRect(box, QColor(255, 255, 255, 200));
        painter.setPen(Qt::black);
        painter.drawText(box, Qt::AlignCenter, text);
        return;
    }
    painter.save();
    painter.setClipRect(plot);
    const QPointF c = *at;
    constexpr double r = 7.0;
    QPen halo(QColor(0, 0, 0, 100), 2.6);
    QPen line(QColor(255, 255, 255, 235), 1.1);
    for (const QPen& pen : {halo, line}) {
        painter.setPen(pen);
        painter.drawLine(QPointF(plot.left(), c.y()), QPointF(c.x() - r, c.y()));
        painter.drawLine(QPointF(c.x() + r, c.y()), QPointF(plot.right(), c.y()));
        painter.drawLine(QPointF(c.x(), plot.top()), QPointF(c.x(), c.y() - r));
        painter.drawLine(QPointF(c.x(), c.y() + r), QPointF(c.x(), plot.bottom()));
        painter.setBrush(Qt::NoBrush);
        painter.drawEllipse(c, r, r);
    }
    painter.setPen(Qt::NoPen);
    painter.setBrush(Qt::white);
    painter.drawEllipse(c, 1.6, 1.6);
    painter.restore();
}

} // namespace stewart::widgets
