#pragma once
//! The X display. Xlib lives in x_display.cpp alone: its macros (None, Bool, Status, KeyPress, ...) collide
//! with Qt and VTK names.

#include <string>

namespace stewart::widgets {

//! True when the display named by $DISPLAY opens (XOpenDisplay). Otherwise false, and `reason` says why,
//! e.g. `DISPLAY is not set` or `cannot open display ":7"`. A failed open is retried a few times within
//! 0.2 s: Xvfb refuses some connections that closely follow others.
bool canOpenXDisplay(std::string& reason);

//! One X connection to $DISPLAY for the whole process (an `X11 Display*`), opened on first use with the same
//! retries and never closed; null when it does not open. VTK's off-screen render windows use it instead of
//! opening their own: fewer connections, and none of VTK's aborts on a refused one.
void* sharedXDisplay();

//! GL_RENDERER of a throw-away GLX context on a 1 × 1 pbuffer of the shared connection, e.g. "llvmpipe (LLVM
//! 15.0.6, 256 bits)"; empty when the display has no usable GLX (never aborts: X errors are caught, and
//! neither VTK nor GLEW is touched, so an EGL context of Qt's later in the process is unaffected). The
//! previously current GLX context, if any, is made current again. GUI thread only (Xlib is not initialised
//! for threads).
std::string glxRendererName();

} // namespace stewart::widgets
