#include "stewart/widgets/panels/chart_ticks.h"

#include "stewart/support/ticks.h"

#include <QChart>
#include <QValueAxis>

#include <algorithm>

namespace stewart::widgets {

namespace {

//! Logical pixels per tick along a horizontal and a vertical axis: room for a label and a gap.
constexpr double kTickSpacingX = 80.0, kTickSpacingY = 45.0;

} // namespace

void setNiceTicks(QValueAxis* axis, double pixels, double spacing) {
    int count = std::clamp(static_cast<int>(pixels / spacing), 3, 10);
    NiceTicks ticks = niceTicks(axis->min(), axis->max(), count);
    while (ticks.values.size() < 2 && count < 10)
        ticks = niceTicks(axis->min(), axis->max(), ++count);
    if (ticks.values.empty())
        return;
    // Set only what changed: the chart lays itself out again on every change, and calls back here when
    // that moves its plot area. The interval before the tick type: dynamic ticks at a stale interval over a
    // new range would make the chart lay out thousands of ticks.
    if (axis->tickAnchor() != ticks.values.front())
        axis->setTickAnchor(ticks.values.front());
    if (axis->tickInterval() != ticks.step)
        axis->setTickInterval(ticks.step);
    if (axis->tickType() != QValueAxis::TicksDynamic)
        axis->setTickType(QValueAxis::TicksDynamic);
    const QString format = QStringLiteral("%.%1f").arg(ticks.decimals());
    if (axis->labelFormat() != format)
        axis->setLabelFormat(format);
    if (axis->minorTickCount() != 0)
        axis->setMinorTickCount(0);
}

void tickValueAxes(QChart* chart) {
    const QRectF area = chart->plotArea();
    for (QAbstractAxis* axis : chart->axes())
        if (auto* value = qobject_cast<QValueAxis*>(axis)) {
            const bool horizontal = axis->orientation() == Qt::Horizontal;
            setNiceTicks(value, horizontal ? area.width() : area.height(),
                         horizontal ? kTickSpacingX : kTickSpacingY);
        }
}

void setRangeWithNiceTicks(QChart* chart, QValueAxis* axis, double lo, double hi) {
    // Fixed ticks while the range moves (a handful, whatever the range), then nice ones for the new range.
    if (axis->tickType() == QValueAxis::TicksDynamic)
        axis->setTickType(QValueAxis::TicksFixed);
    axis->setRange(lo, hi);
    tickValueAxes(chart);
}

void keepNiceTicks(QChart* chart) {
    QObject::connect(chart, &QChart::plotAreaChanged, chart, [chart] { tickValueAxes(chart); });
    tickValueAxes(chart);
}

} // namespace stewart::widgets
