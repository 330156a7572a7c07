#include "scene_interactor_style.h"

#include "platform_scene.h"

#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>

namespace stewart::widgets {

vtkStandardNewMacro(SceneInteractorStyle);

void SceneInteractorStyle::OnChar() {
    auto* interactor = this->Interactor;
    if (interactor == nullptr || scene_ == nullptr) {
        return;
    }
    const char key = interactor->GetKeyCode();
    if (key == 'r' || key == 'R') {
        scene_->resetCamera();
        interactor->Render();
    }
}

} // namespace stewart::widgets
