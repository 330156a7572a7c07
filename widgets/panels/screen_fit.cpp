#include "stewart/widgets/panels/screen_fit.h"

#include <QGuiApplication>
#include <QScreen>
#include <QWidget>

#include <algorithm>

namespace stewart::widgets {

namespace {

QRect availableGeometryOf(const QWidget* window) {
    const QScreen* screen = window->screen();
    if (screen == nullptr)
        screen = QGuiApplication::primaryScreen();
    return screen != nullptr ? screen->availableGeometry() : QRect();
}

} // namespace

QSize fittedSize(QSize preferred, const QRect& available, QSize frame, QSize minimum) {
    if (available.isEmpty())
        return preferred.expandedTo(minimum);
    return preferred.boundedTo(available.size() - frame).expandedTo(minimum);
}

QSize fitToScreen(QWidget* window, QSize preferred) {
    const QRect available = availableGeometryOf(window);
    // A shown window's frame is known; before that, a typical one is allowed for.
    const QSize frame =
        window->isVisible() ? window->frameGeometry().size() - window->size() : kFrameAllowance;
    const QSize size = fittedSize(preferred, available, frame, window->minimumSizeHint());
    window->resize(size);
    if (!window->isVisible() && window->parentWidget() == nullptr && !available.isEmpty()) {
        const QSize outer = size + frame;
        window->move(available.topLeft() + QPoint(std::max(0, (available.width() - outer.width()) / 2),
                                                  std::max(0, (available.height() - outer.height()) / 2)));
    }
    return size;
}

bool fitsScreen(const QWidget* window) {
    const QRect available = availableGeometryOf(window);
    return available.isEmpty() || available.contains(window->frameGeometry());
}

} // namespace stewart::widgets
