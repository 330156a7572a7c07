#pragma once
//! The 3D view for Qt platforms without OpenGL widgets (`offscreen`, `minimal`), and the faster one where
//! OpenGL is software-rendered (llvmpipe; see render_mode.cpp and docs/rendering.md): VTK renders the scene
//! into an off-screen render window of its own (GLX, so an X server is still needed: Debian's VTK has neither
//! EGL nor OSMesa), the image is read back and painted as a QImage. Mouse and wheel events still reach VTK's
//! interactor, so rotating and zooming work.

#include "scene_view.h"

#include <vtkSmartPointer.h>

class vtkGenericRenderWindowInteractor;
class vtkObject;
class vtkRenderWindow;

namespace stewart::widgets {

class InteractorAdapter;

class OffscreenPlatformView final : public ScenePlatformView {
    Q_OBJECT
public:
    explicit OffscreenPlatformView(QWidget* parent);
    ~OffscreenPlatformView() override;

    QImage renderImage() override;
    [[nodiscard]] RenderMode renderMode() const override { return RenderMode::Offscreen; }

protected:
    void scheduleRender() override;
    [[nodiscard]] int renderHeight() const override;
    void syncRenderSize() override { syncSize(); }
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void syncSize();
    void renderNow();
    void onInteractorRender(vtkObject*, unsigned long, void*);

    vtkSmartPointer<vtkRenderWindow> window_;
    vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
    InteractorAdapter* adapter_ = nullptr;
    unsigned long render_observer_ = 0;
    QImage image_;
    bool render_pending_ = true;
};

} // namespace stewart::widgets
