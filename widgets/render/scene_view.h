#pragma once
//! What the interactive and the off-screen views share: the PlatformScene, the state and camera calls, and
//! projection into the rendered image. Subclasses own the render window and decide when to render.

#include "platform_scene.h"
#include "stewart/widgets/render/platform_view.h"

namespace stewart::widgets {

class ScenePlatformView : public PlatformView {
    Q_OBJECT
public:
    explicit ScenePlatformView(QWidget* parent);

    void showState(const Design& design, const LegState& legs, const std::array<bool, 6>& violated) override;
    void showWorkspace(std::shared_ptr<const workspace::WorkspaceGrid> grid,
                       WorkspaceDisplay display) override;
    void setCameraPreset(CameraPreset preset) override;
    void resetCamera() override;
    [[nodiscard]] std::optional<QPointF> projectToImage(const Vector3& point_in_base) const override;

    [[nodiscard]] PlatformScene& scene() { return scene_; }

protected:
    //! Ask for a render soon (coalesced; the next paint renders).
    virtual void scheduleRender() = 0;
    //! Height of the VTK render window in device pixels (for flipping y).
    [[nodiscard]] virtual int renderHeight() const = 0;
    //! Give the VTK render window the widget's size now (a hidden widget gets no resize events).
    virtual void syncRenderSize() = 0;

private:
    PlatformScene scene_;
};

} // namespace stewart::widgets
