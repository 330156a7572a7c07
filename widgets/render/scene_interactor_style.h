#pragma once
//! Mouse and key handling of the 3D view: VTK's trackball camera (left drag rotates, middle or shift+left
//! pans, right drag or wheel zooms), with VTK's single-letter keys reduced to 'r' (reset the camera to the
//! framed isometric view). The others ('e'/'q' exit, '3' stereo, 'w' wireframe, 'p' pick, ...) make no sense
//! in an embedded view and are ignored.

#include <vtkInteractorStyleTrackballCamera.h>

namespace stewart::widgets {

class PlatformScene;

class SceneInteractorStyle : public vtkInteractorStyleTrackballCamera {
public:
    static SceneInteractorStyle* New();
    vtkTypeMacro(SceneInteractorStyle, vtkInteractorStyleTrackballCamera)

        //! The scene whose camera 'r' resets (not owned; may be null).
        void SetScene(PlatformScene* scene) {
        scene_ = scene;
    }

    void OnChar() override;

protected:
    SceneInteractorStyle() = default;
    ~SceneInteractorStyle() override = default;

private:
    PlatformScene* scene_ = nullptr;
};

} // namespace stewart::widgets
