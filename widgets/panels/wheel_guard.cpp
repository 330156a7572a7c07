#include "stewart/widgets/panels/wheel_guard.h"

#include <QAbstractScrollArea>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QScrollBar>
#include <QWheelEvent>

namespace stewart::widgets {

namespace {

//! The value widget an event to `widget` is for: itself, or the spin box or combo box whose line edit it is.
QWidget* valueWidgetOf(QWidget* widget) {
    if (WheelGuard::isValueWidget(widget))
        return widget;
    QWidget* parent = widget->parentWidget();
    if (parent != nullptr && (qobject_cast<QAbstractSpinBox*>(parent) || qobject_cast<QComboBox*>(parent)))
        return parent;
    return nullptr;
}

//! The nearest scroll area around `widget` (within its window), or nullptr.
QAbstractScrollArea* scrollAreaAround(const QWidget* widget) {
    for (QWidget* w = widget->parentWidget(); w != nullptr && !w->isWindow(); w = w->parentWidget())
        if (auto* area = qobject_cast<QAbstractScrollArea*>(w))
            return area;
    return nullptr;
}

void holdBack(QWidget* widget) {
    if (widget->focusPolicy() == Qt::WheelFocus)
        widget->setFocusPolicy(Qt::StrongFocus);
}

} // namespace

WheelGuard::WheelGuard(QWidget* root) : QObject(root), m_root(root) {
    setObjectName(QStringLiteral("wheelGuard"));
    qApp->installEventFilter(this); // every widget, also those added later; removed when this is deleted
}

void WheelGuard::install(QWidget* root) {
    if (root->findChild<WheelGuard*>(QStringLiteral("wheelGuard"), Qt::FindDirectChildrenOnly) != nullptr)
        return;
    auto* guard = new WheelGuard(root);
    for (QWidget* w : root->findChildren<QWidget*>())
        if (isValueWidget(w) && guard->guards(w))
            holdBack(w);
}

bool WheelGuard::isValueWidget(const QWidget* widget) {
    if (qobject_cast<const QScrollBar*>(widget) != nullptr)
        return false;
    return qobject_cast<const QAbstractSlider*>(widget) != nullptr ||
           qobject_cast<const QAbstractSpinBox*>(widget) != nullptr ||
           qobject_cast<const QComboBox*>(widget) != nullptr;
}

bool WheelGuard::guards(const QWidget* widget) const {
    // QWidget::isAncestorOf stops at a window; a floating dock or a dialog is still the root's.
    for (const QWidget* w = widget; w != nullptr; w = w->parentWidget())
        if (w == m_root)
            return true;
    return false;
}

bool WheelGuard::eventFilter(QObject* watched, QEvent* event) {
    const QEvent::Type type = event->type();
    if ((type != QEvent::Wheel && type != QEvent::Polish) || !watched->isWidgetType())
        return false;
    QWidget* widget = valueWidgetOf(static_cast<QWidget*>(watched));
    if (widget == nullptr || !guards(widget))
        return false;
    if (type == QEvent::Polish) {
        holdBack(widget); // before its first wheel event, which would focus a Qt::WheelFocus widget
        return false;
    }
    QAbstractScrollArea* area = scrollAreaAround(widget);
    if (widget->hasFocus() || area == nullptr)
        return false;
    // Not focused, in a scrolled panel: the scroll area scrolls, the value stays.
    const auto* wheel = static_cast<QWheelEvent*>(event);
    QWidget* viewport = area->viewport();
    const QPointF position = viewport->mapFromGlobal(wheel->globalPosition());
    QWheelEvent forwarded(position, wheel->globalPosition(), wheel->pixelDelta(), wheel->angleDelta(),
                          wheel->buttons(), wheel->modifiers(), wheel->phase(), wheel->inverted(),
                          wheel->source());
    QCoreApplication::sendEvent(viewport, &forwarded);
    event->accept();
    return true;
}

} // namespace stewart::widgets
