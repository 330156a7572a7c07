#include "x_display.h"

#include <GL/glx.h>
#include <X11/Xlib.h>

#include <chrono>
#include <cstdlib>
#include <mutex>
#include <thread>

namespace stewart::widgets {

namespace {

// Measured under Xvfb: 8 % of 2000 back-to-back open/close pairs failed, none with 20 ms between them.
Display* openWithRetries() {
    for (int attempt = 0; attempt < 5; ++attempt) {
        if (attempt > 0) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20 * attempt));
        }
        if (Display* display = XOpenDisplay(nullptr)) {
            return display;
        }
    }
    return nullptr;
}

std::mutex& displayMutex() {
    static std::mutex mutex;
    return mutex;
}

struct Shared {
    std::string name;
    Display* display = nullptr;
};

Shared& shared() {
    static Shared s;
    return s;
}

} // namespace

bool canOpenXDisplay(std::string& reason) {
    const char* name = std::getenv("DISPLAY");
    if (name == nullptr || *name == '\0') {
        reason = "DISPLAY is not set";
        return false;
    }
    const std::lock_guard<std::mutex> lock(displayMutex());
    if (shared().display != nullptr && shared().name == name) {
        return true; // the shared connection to this display is open
    }
    if (Display* display = openWithRetries()) {
        XCloseDisplay(display);
        return true;
    }
    reason = "cannot open display \"";
    reason.append(name);
    reason.push_back('"');
    return false;
}

void* sharedXDisplay() {
    const char* name = std::getenv("DISPLAY");
    if (name == nullptr || *name == '\0') {
        return nullptr;
    }
    const std::lock_guard<std::mutex> lock(displayMutex());
    Shared& s = shared();
    if (s.display == nullptr) {
        s.display = openWithRetries();
        s.name = s.display != nullptr ? name : "";
    }
    return s.display;
}

namespace {
int ignoreXError(Display*, XErrorEvent*) {
    return 0;
}
} // namespace

std::string glxRendererName() {
    auto* display = static_cast<Display*>(sharedXDisplay());
    if (display == nullptr)
        return {};
    int error_base = 0;
    int event_base = 0;
    int major = 0;
    int minor = 0;
    if (!glXQueryExtension(display, &error_base, &event_base) || !glXQueryVersion(display, &major, &minor) ||
        (major == 1 && minor < 3))
        return {}; // pbuffers need GLX 1.3
    XSync(display, False);
    auto* previous_handler = XSetErrorHandler(ignoreXError);
    std::string name;
    const int config_attributes[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT, None};
    int count = 0;
    GLXFBConfig* configs = glXChooseFBConfig(display, DefaultScreen(display), config_attributes, &count);
    if (configs != nullptr && count > 0) {
        const int pbuffer_attributes[] = {GLX_PBUFFER_WIDTH, 1, GLX_PBUFFER_HEIGHT, 1, None};
        const GLXPbuffer pbuffer = glXCreatePbuffer(display, configs[0], pbuffer_attributes);
        GLXContext context = glXCreateNewContext(display, configs[0], GLX_RGBA_TYPE, nullptr, True);
        XSync(display, False);
        if (pbuffer != 0 && context != nullptr) {
            Display* previous_display = glXGetCurrentDisplay();
            GLXContext previous_context = glXGetCurrentContext();
            const GLXDrawable previous_draw = glXGetCurrentDrawable();
            const GLXDrawable previous_read = glXGetCurrentReadDrawable();
            if (glXMakeContextCurrent(display, pbuffer, pbuffer, context)) {
                if (const GLubyte* renderer = glGetString(GL_RENDERER))
                    name = reinterpret_cast<const char*>(renderer);
                glXMakeContextCurrent(display, None, None, nullptr);
            }
            if (previous_context != nullptr && previous_display != nullptr)
                glXMakeContextCurrent(previous_display, previous_draw, previous_read, previous_context);
        }
        if (context != nullptr)
            glXDestroyContext(display, context);
        if (pbuffer != 0)
            glXDestroyPbuffer(display, pbuffer);
        XFree(configs);
    }
    XSync(display, False);
    XSetErrorHandler(previous_handler);
    return name;
}

} // namespace stewart::widgets
