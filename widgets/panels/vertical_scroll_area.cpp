#include "stewart/widgets/panels/vertical_scroll_area.h"

#include <QEvent>
#include <QScrollBar>

#include <algorithm>

namespace stewart::widgets {

VerticalScrollArea::VerticalScrollArea(QWidget* content, QWidget* parent, Width width)
    : QScrollArea(parent), m_width(width) {
    setWidget(content);
    setWidgetResizable(true);
    setFrameShape(QFrame::NoFrame);
    // Never needed at the minimum width; shown rather than cutting anything off should a parent force less.
    setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    content->installEventFilter(this); // its layout's new minimum is this area's
}

int VerticalScrollArea::contentWidth() const {
    if (widget() == nullptr)
        return 0;
    return widget()->minimumSizeHint().width() + verticalScrollBar()->sizeHint().width() + 2 * frameWidth();
}

QSize VerticalScrollArea::minimumSizeHint() const {
    const QSize own = QScrollArea::minimumSizeHint();
    if (m_width == Width::PrefersContent)
        return own;
    return {std::max(own.width(), contentWidth()), own.height()};
}

QSize VerticalScrollArea::sizeHint() const {
    const QSize own = QScrollArea::sizeHint();
    return {std::max(own.width(), contentWidth()), own.height()};
}

bool VerticalScrollArea::eventFilter(QObject* watched, QEvent* event) {
    if (watched == widget() && event->type() == QEvent::LayoutRequest)
        updateGeometry();
    return QScrollArea::eventFilter(watched, event);
}

} // namespace stewart::widgets
