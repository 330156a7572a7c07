#pragma once
//! The interactive 3D view: the scene in a VtkBridgeWidget (Qt6 QOpenGLWidget + VTK).

#include "scene_view.h"

namespace stewart::widgets {

class VtkBridgeWidget;

class InteractivePlatformView final : public ScenePlatformView {
    Q_OBJECT
public:
    explicit InteractivePlatformView(QWidget* parent);
    ~InteractivePlatformView() override;

    QImage renderImage() override;
    [[nodiscard]] RenderMode renderMode() const override { return RenderMode::Interactive; }

    //! The GL widget inside (tests: context count, event target).
    [[nodiscard]] VtkBridgeWidget* bridge() const { return bridge_; }

protected:
    void scheduleRender() override;
    [[nodiscard]] int renderHeight() const override;
    void syncRenderSize() override;

private:
    VtkBridgeWidget* bridge_ = nullptr;
};

} // namespace stewart::widgets
