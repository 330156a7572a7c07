#include "vtk_gl_interop.h"

// vtk_glew.h must come before any other OpenGL header (see the header).
#include <vtk_glew.h>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>

namespace stewart::widgets::gl {

namespace {

class BridgeRenderWindow : public vtkGenericOpenGLRenderWindow {
public:
    static BridgeRenderWindow* New();
    vtkTypeMacro(BridgeRenderWindow, vtkGenericOpenGLRenderWindow)

        void OpenGLInitContext() override {
        if (!this->Initialized) {
            // GLEW 2.2 (a GLX build) first loads the core GL entry points, then looks up GLX extensions and
            // fails with GLEW_ERROR_NO_GLX_DISPLAY when the current context is EGL. VTK needs only the
            // former.
            const GLenum result = glewInit();
            if (result == GLEW_ERROR_NO_GLX_DISPLAY && (GLEW_VERSION_3_2 || GLEW_VERSION_3_1)) {
                this->GlewInitValid = true;
                this->Initialized = true;
                this->MaximumHardwareLineWidth = 1.0f;
            }
        }
        this->Superclass::OpenGLInitContext();
    }

protected:
    BridgeRenderWindow() = default;
    ~BridgeRenderWindow() override = default;
};

vtkStandardNewMacro(BridgeRenderWindow);

} // namespace

vtkGenericOpenGLRenderWindow* newBridgeRenderWindow() {
    return BridgeRenderWindow::New();
}

void adoptContextState(vtkGenericOpenGLRenderWindow* window) {
    auto* state = window->GetState();
    state->Reset();
    state->vtkglDepthFunc(GL_LEQUAL);
}

void blitToFramebuffer(vtkGenericOpenGLRenderWindow* window, unsigned int framebuffer, int width,
                       int height) {
    auto* display = window->GetDisplayFramebuffer();
    if (display == nullptr) {
        return;
    }
    auto* state = window->GetState();
    state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    state->vtkglDrawBuffer(GL_COLOR_ATTACHMENT0);

    const bool scissor = state->GetEnumState(GL_SCISSOR_TEST);
    state->vtkglDisable(GL_SCISSOR_TEST);

    int source[2] = {0, 0};
    display->GetLastSize(source);
    window->BlitDisplayFramebuffer(0, 0, 0, source[0], source[1], 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                                   GL_NEAREST);

    GLboolean mask[4];
    GLfloat clear[4];
    GLint viewport[4];
    state->vtkglGetBooleanv(GL_COLOR_WRITEMASK, mask);
    state->vtkglGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    state->vtkglGetIntegerv(GL_VIEWPORT, viewport);
    state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    state->vtkglClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    state->vtkglViewport(0, 0, width, height);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
    state->vtkglColorMask(mask[0], mask[1], mask[2], mask[3]);
    state->vtkglClearColor(clear[0], clear[1], clear[2], clear[3]);
    state->vtkglViewport(viewport[0], viewport[1], viewport[2], viewport[3]);

    if (scissor) {
        state->vtkglEnable(GL_SCISSOR_TEST);
    }
}

} // namespace stewart::widgets::gl
