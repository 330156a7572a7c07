#include "stroke_bar.h"

#include <QPainter>
#include <QPalette>

#include <algorithm>
#include <cmath>

namespace stewart::widgets {

StrokeBar::StrokeBar(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void StrokeBar::setFraction(double fraction) {
    if (fraction == m_fraction)
        return;
    m_fraction = fraction;
    const QString text = std::isfinite(fraction)
                             ? tr("%1 % of the stroke used").arg(fraction * 100.0, 0, 'f', 1)
                             : tr("stroke not defined");
    setToolTip(text);
    setAccessibleDescription(text);
    update();
}

QSize StrokeBar::sizeHint() const {
    return {120, fontMetrics().height() + 4};
}
QSize StrokeBar::minimumSizeHint() const {
    return {60, fontMetrics().height() + 4};
}

void StrokeBar::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    const QRectF frame = QRectF(rect()).adjusted(0.5, 0.5, -0.5, -0.5);
    painter.setPen(palette().color(QPalette::Mid));
    painter.setBrush(palette().color(QPalette::Base));
    painter.drawRect(frame);

    const bool finite = std::isfinite(m_fraction);
    const bool violated = finite && (m_fraction < 0.0 || m_fraction > 1.0);
    const QString text =
        finite ? QStringLiteral("%1 %").arg(m_fraction * 100.0, 0, 'f', 1) : QStringLiteral("—");
    QRectF fill = frame.adjusted(1, 1, -1, -1);
    if (finite)
        fill.setWidth(fill.width() * std::clamp(m_fraction, 0.0, 1.0));
    else
        fill.setWidth(0);
    // The text in the window's colour over the empty part, and in white over the filled part.
    painter.setPen(palette().color(QPalette::Text));
    painter.drawText(rect(), Qt::AlignCenter, text);
    if (fill.width() > 0) {
        painter.setPen(Qt::NoPen);
        painter.setBrush(violated ? QColor(0xc0, 0x28, 0x28) : QColor(0x2f, 0x6f, 0xc4));
        painter.drawRect(fill);
        painter.setClipRect(fill);
        painter.setPen(Qt::white);
        painter.drawText(rect(), Qt::AlignCenter, text);
    }
}

} // namespace stewart::widgets
