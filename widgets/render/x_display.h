#pragma once
//! Whether an X display opens. Xlib lives in x_display.cpp alone: its macros (None, Bool, Status, KeyPress,
//! ...) collide with Qt and VTK names.

#include <string>

namespace stewart::widgets {

//! True when XOpenDisplay(nullptr) succeeds (the connection is closed again). Otherwise false, and `reason`
//! says why, e.g. `DISPLAY is not set` or `cannot open display ":7"`.
bool canOpenXDisplay(std::string& reason);

} // namespace stewart::widgets
