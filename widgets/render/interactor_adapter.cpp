#include "interactor_adapter.h"

#include <QCursor>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QTimer>
#include <QWheelEvent>
#include <QWidget>
#include <vtkCommand.h>
#include <vtkGenericRenderWindowInteractor.h>

#include <algorithm>
#include <cmath>

namespace stewart::widgets {

namespace {

// VTK (X11) keysym names for the non-printable keys VTK's styles may look at.
const char* keySym(int key) {
    switch (key) {
    case Qt::Key_Left:
        return "Left";
    case Qt::Key_Right:
        return "Right";
    case Qt::Key_Up:
        return "Up";
    case Qt::Key_Down:
        return "Down";
    case Qt::Key_Return:
    case Qt::Key_Enter:
        return "Return";
    case Qt::Key_Escape:
        return "Escape";
    case Qt::Key_Space:
        return "space";
    case Qt::Key_Tab:
        return "Tab";
    case Qt::Key_Backspace:
        return "BackSpace";
    case Qt::Key_Delete:
        return "Delete";
    case Qt::Key_Home:
        return "Home";
    case Qt::Key_End:
        return "End";
    case Qt::Key_PageUp:
        return "Prior";
    case Qt::Key_PageDown:
        return "Next";
    case Qt::Key_Shift:
        return "Shift_L";
    case Qt::Key_Control:
        return "Control_L";
    case Qt::Key_Alt:
        return "Alt_L";
    case Qt::Key_Plus:
        return "plus";
    case Qt::Key_Minus:
        return "minus";
    default:
        return nullptr;
    }
}

} // namespace

InteractorAdapter::InteractorAdapter(vtkGenericRenderWindowInteractor* interactor, QWidget* widget)
    : QObject(widget), interactor_(interactor), widget_(widget) {
    widget->installEventFilter(this);
    create_timer_observer_ =
        interactor_->AddObserver(vtkCommand::CreateTimerEvent, this, &InteractorAdapter::onCreateTimer);
    destroy_timer_observer_ =
        interactor_->AddObserver(vtkCommand::DestroyTimerEvent, this, &InteractorAdapter::onDestroyTimer);
}

InteractorAdapter::~InteractorAdapter() {
    interactor_->RemoveObserver(create_timer_observer_);
    interactor_->RemoveObserver(destroy_timer_observer_);
    qDeleteAll(timers_);
}

void InteractorAdapter::onCreateTimer(vtkObject*, unsigned long, void*) {
    const int id = next_timer_id_++;
    auto* timer = new QTimer;
    timer->setSingleShot(true); // TimerEventResetsTimer (the default) re-arms repeating timers
    timer->setTimerType(Qt::PreciseTimer);
    connect(timer, &QTimer::timeout, this, [this, id] {
        interactor_->SetTimerEventPlatformId(id);
        interactor_->TimerEvent();
    });
    timers_.insert(id, timer);
    interactor_->SetTimerEventPlatformId(id);
    timer->start(std::max(0, interactor_->GetTimerEventDuration()));
}

void InteractorAdapter::onDestroyTimer(vtkObject*, unsigned long, void*) {
    if (QTimer* timer = timers_.take(interactor_->GetTimerEventPlatformId())) {
        timer->stop();
        timer->deleteLater();
    }
}

// One switch that maps each Qt input event onto VTK's interactor, a few lines per event type; longer than 80
// lines on purpose: the whole translation table (positions in device pixels, y flipped) reads in one place.
bool InteractorAdapter::eventFilter(QObject* watched, QEvent* event) {
    if (watched != widget_ || !interactor_->GetEnabled()) {
        return QObject::eventFilter(watched, event);
    }
    const double dpr = widget_->devicePixelRatioF();
    const auto setPosition = [&](QPointF p, Qt::KeyboardModifiers modifiers, int repeat) {
        interactor_->SetAltKey(modifiers.testFlag(Qt::AltModifier) ? 1 : 0);
        interactor_->SetEventInformationFlipY(static_cast<int>(std::lround(p.x() * dpr)),
                                              static_cast<int>(std::lround(p.y() * dpr)),
                                              modifiers.testFlag(Qt::ControlModifier) ? 1 : 0,
                                              modifiers.testFlag(Qt::ShiftModifier) ? 1 : 0, 0, repeat);
    };

    switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseButtonRelease: {
        auto* mouse = static_cast<QMouseEvent*>(event);
        const bool press = event->type() != QEvent::MouseButtonRelease;
        setPosition(mouse->position(), mouse->modifiers(),
                    event->type() == QEvent::MouseButtonDblClick ? 1 : 0);
        switch (mouse->button()) {
        case Qt::LeftButton:
            press ? interactor_->LeftButtonPressEvent() : interactor_->LeftButtonReleaseEvent();
            break;
        case Qt::MiddleButton:
            press ? interactor_->MiddleButtonPressEvent() : interactor_->MiddleButtonReleaseEvent();
            break;
        case Qt::RightButton:
            press ? interactor_->RightButtonPressEvent() : interactor_->RightButtonReleaseEvent();
            break;
        default:
            return false;
        }
        return true;
    }
    case QEvent::MouseMove: {
        auto* mouse = static_cast<QMouseEvent*>(event);
        setPosition(mouse->position(), mouse->modifiers(), 0);
        interactor_->MouseMoveEvent();
        return true;
    }
    case QEvent::Enter:
        interactor_->EnterEvent();
        return false;
    case QEvent::Leave:
        interactor_->LeaveEvent();
        return false;
    case QEvent::Wheel: {
        auto* wheel = static_cast<QWheelEvent*>(event);
        setPosition(wheel->position(), wheel->modifiers(), 0);
        // One VTK wheel step per 120 units (one notch) of accumulated angle, so touchpads do not zoom wildly.
        const QPoint delta = wheel->angleDelta();
        wheel_accumulator_ += delta.y() != 0 ? delta.y() : delta.x();
        while (wheel_accumulator_ >= 120) {
            interactor_->MouseWheelForwardEvent();
            wheel_accumulator_ -= 120;
        }
        while (wheel_accumulator_ <= -120) {
            interactor_->MouseWheelBackwardEvent();
            wheel_accumulator_ += 120;
        }
        return true;
    }
    case QEvent::KeyPress:
    case QEvent::KeyRelease: {
        auto* key = static_cast<QKeyEvent*>(event);
        const QString text = key->text();
        const char ascii =
            text.size() == 1 && text.at(0).unicode() < 128 ? static_cast<char>(text.at(0).unicode()) : 0;
        const QByteArray printable = text.toLatin1();
        const char* sym = keySym(key->key());
        if (sym == nullptr) {
            sym = ascii != 0 ? printable.constData() : "";
        }
        const QPointF where = widget_->mapFromGlobal(QCursor::pos());
        interactor_->SetAltKey(key->modifiers().testFlag(Qt::AltModifier) ? 1 : 0);
        interactor_->SetKeyEventInformation(key->modifiers().testFlag(Qt::ControlModifier) ? 1 : 0,
                                            key->modifiers().testFlag(Qt::ShiftModifier) ? 1 : 0, ascii,
                                            key->isAutoRepeat() ? 1 : 0, sym);
        interactor_->SetEventPositionFlipY(static_cast<int>(std::lround(where.x() * dpr)),
                                           static_cast<int>(std::lround(where.y() * dpr)));
        if (event->type() == QEvent::KeyPress) {
            interactor_->KeyPressEvent();
            if (ascii != 0) {
                interactor_->CharEvent();
            }
        } else {
            interactor_->KeyReleaseEvent();
        }
        return false; // let Qt's shortcuts see the key too
    }
    default:
        return QObject::eventFilter(watched, event);
    }
}

} // namespace stewart::widgets
