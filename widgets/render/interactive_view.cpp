#include "interactive_view.h"

#include "scene_interactor_style.h"
#include "vtk_bridge_widget.h"

#include <QVBoxLayout>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

namespace stewart::widgets {

InteractivePlatformView::InteractivePlatformView(QWidget* parent) : ScenePlatformView(parent) {
    bridge_ = new VtkBridgeWidget(this);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(bridge_);
    setFocusProxy(bridge_);

    bridge_->renderWindow()->AddRenderer(scene().renderer());
    vtkNew<SceneInteractorStyle> style;
    style->SetScene(&scene());
    style->SetDefaultRenderer(scene().renderer());
    bridge_->interactor()->SetInteractorStyle(style);
    connect(bridge_, &VtkBridgeWidget::frameRendered, this, &PlatformView::frameRendered);
}

InteractivePlatformView::~InteractivePlatformView() {
    // The bridge (a child) goes first, with the GL context in which the renderer's resources live.
    delete bridge_;
    bridge_ = nullptr;
}

void InteractivePlatformView::scheduleRender() {
    bridge_->scheduleRender();
}

int InteractivePlatformView::renderHeight() const {
    return bridge_->renderSize().height();
}

void InteractivePlatformView::syncRenderSize() {
    bridge_->syncSize();
}

QImage InteractivePlatformView::renderImage() {
    bridge_->scheduleRender();
    // grabFramebuffer runs paintGL (render + blit) and reads the widget's framebuffer back.
    const QImage image = bridge_->grabFramebuffer();
    return image.isNull() ? image : image.convertToFormat(QImage::Format_RGB32);
}

} // namespace stewart::widgets
