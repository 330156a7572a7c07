#include "scene_view.h"

namespace stewart::widgets {

ScenePlatformView::ScenePlatformView(QWidget* parent) : PlatformView(parent) {
    setMinimumSize(160, 120);
}

void ScenePlatformView::showState(const Design& design, const LegState& legs,
                                  const std::array<bool, 6>& violated) {
    syncRenderSize(); // the first state frames the camera for the window's aspect
    scene_.showState(design, legs, violated);
    scheduleRender();
}

void ScenePlatformView::showWorkspace(std::shared_ptr<const workspace::WorkspaceGrid> grid,
                                      WorkspaceDisplay display) {
    scene_.showWorkspace(std::move(grid), display);
    scheduleRender();
}

void ScenePlatformView::setCameraPreset(CameraPreset preset) {
    syncRenderSize();
    switch (preset) {
    case CameraPreset::Isometric:
        scene_.setView(SceneView::Isometric);
        break;
    case CameraPreset::Top:
        scene_.setView(SceneView::Top);
        break;
    case CameraPreset::Front:
        scene_.setView(SceneView::Front);
        break;
    case CameraPreset::Side:
        scene_.setView(SceneView::Side);
        break;
    }
    scheduleRender();
}

void ScenePlatformView::resetCamera() {
    syncRenderSize();
    scene_.resetCamera();
    scheduleRender();
}

std::optional<QPointF> ScenePlatformView::projectToImage(const Vector3& point_in_base) const {
    // Syncing the size changes no visible state: the projection must use the size the next image has.
    const_cast<ScenePlatformView*>(this)->syncRenderSize();
    const auto display = scene_.worldToDisplay(point_in_base);
    if (!display) {
        return std::nullopt;
    }
    return QPointF(display->x(), static_cast<double>(renderHeight()) - display->y());
}

} // namespace stewart::widgets
