#pragma once
//! Feeds a QWidget's mouse, wheel and key events to a vtkGenericRenderWindowInteractor and backs the
//! interactor's timers with QTimers. Positions are scaled to device pixels and y is flipped (VTK's origin is
//! bottom-left). Qt owns the event loop: the interactor's Start() is never called.

#include <QHash>
#include <QObject>

class QTimer;
class QWidget;
class vtkGenericRenderWindowInteractor;
class vtkObject;

namespace stewart::widgets {

class InteractorAdapter : public QObject {
    Q_OBJECT
public:
    //! Filters `widget`'s events (the adapter is a child of the widget).
    InteractorAdapter(vtkGenericRenderWindowInteractor* interactor, QWidget* widget);
    ~InteractorAdapter() override;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void onCreateTimer(vtkObject*, unsigned long, void*);
    void onDestroyTimer(vtkObject*, unsigned long, void*);

    vtkGenericRenderWindowInteractor* interactor_;
    QWidget* widget_;
    unsigned long create_timer_observer_ = 0;
    unsigned long destroy_timer_observer_ = 0;
    QHash<int, QTimer*> timers_;
    int next_timer_id_ = 1;
    int wheel_accumulator_ = 0;
};

} // namespace stewart::widgets
