#pragma once
//! The parts of the Qt bridge that need OpenGL symbols. They live in vtk_gl_interop.cpp, which includes VTK's
//! vtk_glew.h and no Qt OpenGL header: including vtk_glew.h after Qt's GL headers is a hard error
//! ("gl.h included before glew.h"). This header includes neither.

class vtkGenericOpenGLRenderWindow;

namespace stewart::widgets::gl {

//! A new vtkGenericOpenGLRenderWindow (reference owned by the caller: wrap it with vtkSmartPointer::Take)
//! that also accepts an EGL context: there GLEW's glewInit returns GLEW_ERROR_NO_GLX_DISPLAY after it loaded
//! every core entry point, and VTK 9.1 would log that error on every frame. Any other GLEW error is still
//! reported.
vtkGenericOpenGLRenderWindow* newBridgeRenderWindow();

//! After Qt made a new context current: forget VTK's cached GL state (Qt changed it behind VTK's back) and
//! set the depth function VTK expects (GL_LEQUAL; Qt leaves GL_LESS).
void adoptContextState(vtkGenericOpenGLRenderWindow* window);

//! Blit VTK's display framebuffer into `framebuffer` (the QOpenGLWidget's, `width` × `height` device pixels)
//! with the scissor test off, then set alpha to 1 there so that compositors and Mesa do not blend the view
//! with what lies behind it. Leaves `framebuffer` bound for drawing.
void blitToFramebuffer(vtkGenericOpenGLRenderWindow* window, unsigned int framebuffer, int width, int height);

} // namespace stewart::widgets::gl
