#include "offscreen_view.h"

#include "interactor_adapter.h"
#include "scene_interactor_style.h"
#include "x_display.h"

#include <QPainter>
#include <vtkCommand.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace stewart::widgets {

OffscreenPlatformView::OffscreenPlatformView(QWidget* parent) : ScenePlatformView(parent) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setAttribute(Qt::WA_OpaquePaintEvent);

    window_ = vtkSmartPointer<vtkRenderWindow>::New(); // vtkXOpenGLRenderWindow
    // The process's X connection (createPlatformView checked that it opens); else VTK opens its own.
    if (void* display = sharedXDisplay()) {
        window_->SetDisplayId(display);
    }
    window_->SetOffScreenRendering(1);
    window_->SetMultiSamples(0);
    window_->AddRenderer(scene().renderer());

    interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
    interactor_->SetRenderWindow(window_);
    interactor_->EnableRenderOff(); // renders happen in paintEvent / renderImage
    render_observer_ =
        interactor_->AddObserver(vtkCommand::RenderEvent, this, &OffscreenPlatformView::onInteractorRender);
    vtkNew<SceneInteractorStyle> style;
    style->SetScene(&scene());
    style->SetDefaultRenderer(scene().renderer());
    interactor_->SetInteractorStyle(style);
    syncSize();
    interactor_->Initialize();
    adapter_ = new InteractorAdapter(interactor_, this);
}

OffscreenPlatformView::~OffscreenPlatformView() {
    delete adapter_;
    interactor_->RemoveObserver(render_observer_);
    interactor_->SetRenderWindow(nullptr);
    window_->Finalize();
}

void OffscreenPlatformView::onInteractorRender(vtkObject*, unsigned long, void*) {
    scheduleRender();
}

void OffscreenPlatformView::scheduleRender() {
    render_pending_ = true;
    update();
}

int OffscreenPlatformView::renderHeight() const {
    return window_->GetSize()[1];
}

void OffscreenPlatformView::syncSize() {
    const double dpr = devicePixelRatioF();
    const QSize device = size() * dpr;
    const int w = std::max(1, device.width());
    const int h = std::max(1, device.height());
    if (w != window_->GetSize()[0] || h != window_->GetSize()[1]) {
        interactor_->UpdateSize(w, h); // also sizes the render window
        window_->SetSize(w, h);
        render_pending_ = true;
    }
    const int dpi = static_cast<int>(std::lround(72.0 * dpr));
    if (window_->GetDPI() != dpi) {
        window_->SetDPI(dpi);
        render_pending_ = true;
    }
}

void OffscreenPlatformView::resizeEvent(QResizeEvent* event) {
    ScenePlatformView::resizeEvent(event);
    syncSize();
}

void OffscreenPlatformView::renderNow() {
    syncSize();
    window_->Render();
    const int w = window_->GetSize()[0];
    const int h = window_->GetSize()[1];
    vtkNew<vtkUnsignedCharArray> pixels;
    // Back buffer (0): where the render of an off-screen window ends up.
    window_->GetPixelData(0, 0, w - 1, h - 1, 0, pixels);
    QImage image(w, h, QImage::Format_RGB32);
    const unsigned char* src = pixels->GetPointer(0);
    for (int y = 0; y < h; ++y) {
        // OpenGL rows go bottom-up.
        const unsigned char* row =
            src + static_cast<std::size_t>(h - 1 - y) * static_cast<std::size_t>(w) * 3;
        auto* out = reinterpret_cast<QRgb*>(image.scanLine(y));
        for (int x = 0; x < w; ++x) {
            out[x] = qRgb(row[3 * x], row[3 * x + 1], row[3 * x + 2]);
        }
    }
    image.setDevicePixelRatio(devicePixelRatioF());
    image_ = std::move(image);
    render_pending_ = false;
    emit frameRendered();
}

void OffscreenPlatformView::paintEvent(QPaintEvent*) {
    if (render_pending_ || image_.isNull()) {
        renderNow();
    }
    QPainter painter(this);
    painter.drawImage(rect(), image_);
}

QImage OffscreenPlatformView::renderImage() {
    renderNow();
    return image_;
}

} // namespace stewart::widgets
