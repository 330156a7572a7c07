#pragma once
//! The 3D view of plates and legs. `createPlatformView` picks how to show the VTK scene:
//!   - a GL-capable Qt platform with an X server: the interactive Qt6 OpenGL bridge widget;
//!   - Qt's `offscreen` platform (CI, --screenshot) with an X server: the same scene rendered off screen by VTK
//!     and shown as an image (mouse still rotates/zooms via the interactor);
//!   - no X server: a label saying that 3D is unavailable; everything else in the application works.
//! See docs/qt6-vtk.md.

#include "stewart/design.h"
#include "stewart/kinematics.h"

#include <QImage>
#include <array>
#include <QWidget>

namespace stewart::widgets {

enum class CameraPreset { Isometric, Top, Front, Side };

//! How the view shows 3D.
enum class RenderMode { Interactive, Offscreen, Unavailable };

class PlatformView : public QWidget {
    Q_OBJECT
public:
    using QWidget::QWidget;
    ~PlatformView() override = default;

    //! Show `design` at the pose whose legs are `legs`; `violated[i]` marks leg i+1 red. Cheap: call on every
    //! slider change (updates actor transforms, not the pipeline).
    virtual void showState(const Design& design, const LegState& legs, const std::array<bool, 6>& violated) = 0;
    virtual void setCameraPreset(CameraPreset preset) = 0;
    virtual void resetCamera() = 0;
    //! Render now and return the 3D image at the widget's size in device pixels (null image when unavailable).
    virtual QImage renderImage() = 0;
    [[nodiscard]] virtual RenderMode renderMode() const = 0;

signals:
    //! Emitted after each rendered frame.
    void frameRendered();
};

//! What this process can do: Interactive when the Qt platform supports OpenGL and an X display opens,
//! Offscreen when only the X display opens (e.g. QT_QPA_PLATFORM=offscreen under Xvfb), else Unavailable.
//! STEWART_RENDER_MODE=interactive|offscreen|unavailable overrides (for tests).
RenderMode detectRenderMode();

//! The view for `mode` (default: detectRenderMode()).
PlatformView* createPlatformView(QWidget* parent, RenderMode mode);
PlatformView* createPlatformView(QWidget* parent);

//! Call before QApplication exists: sets the default QSurfaceFormat VTK needs (OpenGL 3.2 core, no MSAA).
void prepareOpenGLDefaults();

} // namespace stewart::widgets
