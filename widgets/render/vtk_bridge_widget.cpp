#include "vtk_bridge_widget.h"

#include "interactor_adapter.h"
#include "vtk_gl_interop.h"

#include <QOpenGLContext>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>

#include <algorithm>
#include <cmath>

namespace stewart::widgets {

VtkBridgeWidget::VtkBridgeWidget(QWidget* parent) : QOpenGLWidget(parent) {
    setUpdateBehavior(QOpenGLWidget::NoPartialUpdate);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setAttribute(Qt::WA_OpaquePaintEvent);

    window_.TakeReference(gl::newBridgeRenderWindow());
    // No render until a context exists: without one VTK fails with "GLEW could not be initialized".
    window_->SetReadyForRendering(false);
    window_->SetFrameBlitModeToNoBlit();
    window_->SetMultiSamples(0);
    window_->SetForceMaximumHardwareLineWidth(1);

    interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
    interactor_->SetRenderWindow(window_);
    // The interactor's renders become update() (coalesced by Qt); the render happens in paintGL.
    interactor_->EnableRenderOff();
    render_observer_ =
        interactor_->AddObserver(vtkCommand::RenderEvent, this, &VtkBridgeWidget::onInteractorRender);
    interactor_->Initialize();
    adapter_ = new InteractorAdapter(interactor_, this);
}

VtkBridgeWidget::~VtkBridgeWidget() {
    if (context() != nullptr) {
        makeCurrent();
        cleanupGL();
        doneCurrent();
    }
    delete adapter_;
    interactor_->RemoveObserver(render_observer_);
    interactor_->SetRenderWindow(nullptr);
}

vtkGenericOpenGLRenderWindow* VtkBridgeWidget::renderWindow() const {
    return window_;
}
vtkGenericRenderWindowInteractor* VtkBridgeWidget::interactor() const {
    return interactor_;
}

void VtkBridgeWidget::scheduleRender() {
    render_pending_ = true;
    update();
}

QSize VtkBridgeWidget::renderSize() const {
    const int* size = window_->GetSize();
    return {size[0], size[1]};
}

void VtkBridgeWidget::onInteractorRender(vtkObject*, unsigned long, void*) {
    if (!in_paint_) {
        scheduleRender();
    }
}

void VtkBridgeWidget::onWindowEvent(vtkObject*, unsigned long event, void* call_data) {
    QOpenGLContext* ctx = context();
    switch (event) {
    case vtkCommand::WindowMakeCurrentEvent:
        // Not QOpenGLWidget::makeCurrent(): that rebinds Qt's framebuffer behind VTK's cached state.
        if (ctx != nullptr && ctx->surface() != nullptr) {
            ctx->makeCurrent(ctx->surface());
        }
        break;
    case vtkCommand::WindowIsCurrentEvent: {
        bool& current = *static_cast<bool*>(call_data);
        const QOpenGLContext* now = QOpenGLContext::currentContext();
        current = ctx != nullptr && now == ctx && now->surface() == ctx->surface();
        break;
    }
    case vtkCommand::WindowFrameEvent:
        if (!in_paint_) {
            // VTK rendered outside paintGL (someone called Render()): its frame is fresh, show it.
            render_pending_ = false;
            update();
        }
        break;
    default:
        break;
    }
}

void VtkBridgeWidget::initializeGL() {
    window_->SetReadyForRendering(true);
    gl::adoptContextState(window_);
    for (const auto event : {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent,
                             vtkCommand::WindowFrameEvent}) {
        window_observers_.push_back(window_->AddObserver(event, this, &VtkBridgeWidget::onWindowEvent));
    }
    window_->SetOwnContext(false);
    window_->OpenGLInitContext();
    ++context_count_;

    // A re-parented widget gets a new context; the old one announces its end here.
    context_connection_ = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this,
                                  &VtkBridgeWidget::cleanupGL, Qt::DirectConnection);
    dpr_ = 0.0;
    syncSize();
    render_pending_ = true;
}

void VtkBridgeWidget::cleanupGL() {
    disconnect(context_connection_);
    if (!window_->GetReadyForRendering() && window_observers_.empty()) {
        return;
    }
    // Finalize releases VTK's GL objects; it needs the dying context current (our observer makes it so).
    window_->Finalize();
    window_->SetReadyForRendering(false);
    for (const auto id : window_observers_) {
        window_->RemoveObserver(id);
    }
    window_observers_.clear();
}

void VtkBridgeWidget::syncSize() {
    const double dpr = devicePixelRatioF();
    const QSize device = size() * dpr;
    const int* current = window_->GetSize();
    if (device.width() != current[0] || device.height() != current[1]) {
        interactor_->UpdateSize(std::max(1, device.width()), std::max(1, device.height()));
        render_pending_ = true;
    }
    if (dpr != dpr_) {
        dpr_ = dpr;
        window_->SetDPI(static_cast<int>(std::lround(72.0 * dpr)));
        render_pending_ = true;
    }
}

void VtkBridgeWidget::resizeGL(int, int) {
    syncSize();
}

void VtkBridgeWidget::paintGL() {
    if (!window_->GetReadyForRendering()) {
        return;
    }
    syncSize();
    if (render_pending_) {
        in_paint_ = true;
        window_->Render();
        in_paint_ = false;
        render_pending_ = false;
    }
    const QSize device = size() * devicePixelRatioF();
    gl::blitToFramebuffer(window_, defaultFramebufferObject(), device.width(), device.height());
    emit frameRendered();
}

} // namespace stewart::widgets
