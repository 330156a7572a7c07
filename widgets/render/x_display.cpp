#include "x_display.h"

#include <X11/Xlib.h>

#include <cstdlib>

namespace stewart::widgets {

bool canOpenXDisplay(std::string& reason) {
    const char* name = std::getenv("DISPLAY");
    if (name == nullptr || *name == '\0') {
        reason = "DISPLAY is not set";
        return false;
    }
    Display* display = XOpenDisplay(nullptr);
    if (display == nullptr) {
        reason = "cannot open display \"";
        reason.append(name);
        reason.push_back('"');
        return false;
    }
    XCloseDisplay(display);
    return true;
}

} // namespace stewart::widgets
