#include "stewart/widgets/platform_view.h"

#include "unavailable_view.h"

#include <QSurfaceFormat>

namespace stewart::widgets {

RenderMode detectRenderMode() { return RenderMode::Unavailable; }

PlatformView* createPlatformView(QWidget* parent, RenderMode) {
    return new UnavailableView(QStringLiteral("not implemented yet"), parent);
}

PlatformView* createPlatformView(QWidget* parent) { return createPlatformView(parent, detectRenderMode()); }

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
