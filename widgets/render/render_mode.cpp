#include "stewart/widgets/render/platform_view.h"

#include "interactive_view.h"
#include "offscreen_view.h"
#include "unavailable_view.h"
#include "x_display.h"

#include <QGuiApplication>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QtGlobal>

namespace stewart::widgets {

bool isSoftwareRenderer(const QString& renderer) {
    for (const char* name :
         {"llvmpipe", "softpipe", "swrast", "Software Rasterizer", "SwiftShader", "Basic Render Driver"})
        if (renderer.contains(QLatin1String(name), Qt::CaseInsensitive))
            return true;
    return false;
}

namespace {

// Qt platforms that cannot host a QOpenGLWidget (Qt 6.4's offscreen crashes inside Qt, see docs/qt6-vtk.md).
bool platformLacksGLWidgets(const QString& platform) {
    return platform == QLatin1String("offscreen") || platform == QLatin1String("minimal") ||
           platform == QLatin1String("vnc") || platform == QLatin1String("linuxfb");
}

// The mode `requested` lowered to what this process can do.
RenderSupport support(std::optional<RenderMode> requested) {
    if (requested == RenderMode::Unavailable) {
        return {RenderMode::Unavailable, QStringLiteral("3D turned off (STEWART_RENDER_MODE=unavailable)")};
    }
    // Never let VTK touch X without a display: it aborts on a bad X connection.
    std::string why;
    if (!canOpenXDisplay(why)) {
        return {RenderMode::Unavailable,
                QStringLiteral("no X display (%1)").arg(QString::fromStdString(why))};
    }
    if (requested == RenderMode::Offscreen) {
        return {RenderMode::Offscreen, QStringLiteral("off-screen rendering requested")};
    }
    if (qGuiApp == nullptr) {
        return {RenderMode::Offscreen, QStringLiteral("no QGuiApplication")};
    }
    const QString platform = QGuiApplication::platformName();
    if (platformLacksGLWidgets(platform)) {
        return {RenderMode::Offscreen,
                QStringLiteral("Qt platform \"%1\" cannot show OpenGL widgets; rendering off screen")
                    .arg(platform)};
    }
    QOpenGLContext probe;
    if (!probe.create()) {
        return {RenderMode::Offscreen,
                QStringLiteral("Qt platform \"%1\" could not create an OpenGL context; rendering off screen")
                    .arg(platform)};
    }
    if (requested)
        return {RenderMode::Interactive,
                QStringLiteral("OpenGL widget requested on Qt platform \"%1\"").arg(platform)};
    // Asked through raw GLX (x_display.cpp): neither VTK nor GLEW is initialised by the probe, so an EGL
    // context of Qt's still works for the bridge afterwards. Asked once per process.
    static const QString renderer = QString::fromStdString(glxRendererName());
    if (isSoftwareRenderer(renderer)) {
        // Measured with stewart-render-bench (docs/rendering.md): on llvmpipe Qt's composition of a
        // QOpenGLWidget costs more than VTK's render; the off-screen view painted as an image is 4x faster.
        return {RenderMode::Offscreen,
                QStringLiteral("OpenGL is software-rendered (%1): the off-screen path is faster; "
                               "STEWART_RENDER_MODE=interactive uses the OpenGL widget")
                    .arg(renderer)};
    }
    return {RenderMode::Interactive, QStringLiteral("OpenGL (%1) on Qt platform \"%2\"")
                                         .arg(renderer.isEmpty() ? QStringLiteral("?") : renderer, platform)};
}

std::optional<RenderMode> requestedByEnvironment() {
    const QByteArray value = qgetenv("STEWART_RENDER_MODE").trimmed().toLower();
    if (value.isEmpty() || value == "auto") {
        return std::nullopt;
    }
    if (value == "interactive") {
        return RenderMode::Interactive;
    }
    if (value == "offscreen") {
        return RenderMode::Offscreen;
    }
    if (value == "unavailable") {
        return RenderMode::Unavailable;
    }
    qWarning("STEWART_RENDER_MODE=%s is not one of interactive, offscreen, unavailable, auto; ignored",
             value.constData());
    return std::nullopt;
}

} // namespace

QString renderModeName(RenderMode mode) {
    switch (mode) {
    case RenderMode::Interactive:
        return QStringLiteral("interactive");
    case RenderMode::Offscreen:
        return QStringLiteral("offscreen");
    case RenderMode::Unavailable:
        break;
    }
    return QStringLiteral("unavailable");
}

RenderSupport detectRenderSupport() {
    return support(requestedByEnvironment());
}

RenderMode detectRenderMode() {
    return detectRenderSupport().mode;
}

namespace {
PlatformView* viewFor(const RenderSupport& s, QWidget* parent) {
    PlatformView* view = nullptr;
    switch (s.mode) {
    case RenderMode::Interactive:
        view = new InteractivePlatformView(parent);
        break;
    case RenderMode::Offscreen:
        view = new OffscreenPlatformView(parent);
        break;
    case RenderMode::Unavailable:
        view = new UnavailableView(s.reason, parent);
        break;
    }
    view->setRenderReason(s.reason);
    return view;
}
} // namespace

PlatformView* createPlatformView(QWidget* parent, RenderMode mode) {
    return viewFor(support(mode), parent);
}

PlatformView* createPlatformView(QWidget* parent) {
    return viewFor(detectRenderSupport(), parent);
}

void prepareOpenGLDefaults() {
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 2);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
    format.setRedBufferSize(8);
    format.setGreenBufferSize(8);
    format.setBlueBufferSize(8);
    format.setAlphaBufferSize(8);
    format.setDepthBufferSize(8);
    format.setStencilBufferSize(0);
    format.setSamples(0);
    QSurfaceFormat::setDefaultFormat(format);
}

} // namespace stewart::widgets
