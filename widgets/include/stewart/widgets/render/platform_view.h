#pragma once
//! The 3D view of plates and legs. `createPlatformView` picks how to show the VTK scene:
//!   - a GL-capable Qt platform with an X server and hardware OpenGL: the interactive Qt6 OpenGL bridge
//!     widget (with software OpenGL, llvmpipe, the off-screen view below, which is faster there);
//!   - Qt's `offscreen` platform (CI, --screenshot) with an X server: the same scene rendered off screen by
//!   VTK
//!     and shown as an image (mouse still rotates/zooms via the interactor);
//!   - no X server: a label saying that 3D is unavailable; everything else in the application works.
//! See docs/qt6-vtk.md and docs/rendering.md.
//!
//! The scene: base and top plates with their joint circles, joints as spheres, each leg as an actuator body
//! (from the base joint) and a rod (to the platform joint), coloured by the stroke it uses (viridis, 0 % dark
//! violet .. 100 % yellow) or red when it violates a limit, leg numbers 1..6 (the study's; column i of the
//! Joints matrices is leg i+1), the base and platform frames (x red, y green, z blue), a ground grid whose
//! spacing is printed in the lower left corner and a stroke colour bar in the lower right.
//! Mouse: left drag rotates, shift+left or middle drag pans, right drag or wheel zooms; key 'r' resets.

#include "stewart/kinematics/limits.h"
#include "stewart/model/design.h"
#include "stewart/widgets/render/workspace_display.h"
#include "stewart/workspace/boundary.h"

#include <QImage>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <array>
#include <memory>
#include <optional>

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
    virtual void showState(const Design& design, const LegState& legs,
                           const std::array<bool, 6>& violated) = 0;
    //! Show the constant-orientation workspace `grid` (WorkspaceShapeController computes it) as `display`;
    //! null or Hidden removes it. The unavailable view ignores it.
    virtual void showWorkspace(std::shared_ptr<const workspace::WorkspaceGrid> grid,
                               WorkspaceDisplay display) {
        (void)grid;
        (void)display;
    }
    //! Look from a preset direction (Top: down −z, y up; Front: along +y; Side: along −x), framed on the
    //! design.
    virtual void setCameraPreset(CameraPreset preset) = 0;
    //! Back to the framed isometric view (the same as key 'r').
    virtual void resetCamera() = 0;
    //! Render now and return the 3D image at the widget's size in device pixels (null image when
    //! unavailable). Format_RGB32. The interactive view must have been shown (its GL context exists only
    //! then).
    virtual QImage renderImage() = 0;
    [[nodiscard]] virtual RenderMode renderMode() const = 0;
    //! Why createPlatformView chose this mode (detectRenderSupport's reason, or the lowering of the mode
    //! asked for), e.g. "OpenGL is software-rendered (llvmpipe ...): the off-screen path is faster; ...".
    [[nodiscard]] const QString& renderReason() const { return m_renderReason; }
    void setRenderReason(const QString& reason) { m_renderReason = reason; }

    //! Where `point_in_base` (a point in the base frame B [m]) appears in renderImage(): pixel coordinates
    //! with the origin at the top-left corner, in device pixels. Empty when unavailable or behind the camera.
    [[nodiscard]] virtual std::optional<QPointF> projectToImage(const Vector3& point_in_base) const {
        (void)point_in_base;
        return std::nullopt;
    }

signals:
    //! Emitted after each rendered frame.
    void frameRendered();

private:
    QString m_renderReason;
};

//! What this process can do and why.
struct RenderSupport {
    RenderMode mode = RenderMode::Unavailable;
    //! Human-readable reason for the mode, e.g. "no X display (DISPLAY is not set)".
    QString reason;
};

//! What this process can do: Interactive when the Qt platform supports OpenGL in hardware and an X display
//! opens; Offscreen when only the X display opens (e.g. QT_QPA_PLATFORM=offscreen under Xvfb) or when OpenGL
//! is software-rendered (llvmpipe: there the off-screen view draws a frame about 4x faster than the OpenGL
//! widget, whose composition by Qt dominates); else Unavailable.
//! STEWART_RENDER_MODE=interactive|offscreen|unavailable overrides (for tests), but never into a mode that
//! would crash: without an X display the result is Unavailable, and on Qt's offscreen/minimal platforms
//! Interactive becomes Offscreen. Needs a QGuiApplication.
RenderMode detectRenderMode();
//! detectRenderMode() with its reason.
RenderSupport detectRenderSupport();
//! True for the GL_RENDERER strings of software rasterisers (llvmpipe, softpipe, swrast, SwiftShader).
bool isSoftwareRenderer(const QString& renderer);
//! "interactive", "offscreen" or "unavailable".
QString renderModeName(RenderMode mode);

//! The view for `mode` (default: detectRenderMode()). A mode this process cannot provide is lowered as in
//! detectRenderMode (so VTK never touches X without a display).
PlatformView* createPlatformView(QWidget* parent, RenderMode mode);
PlatformView* createPlatformView(QWidget* parent);

//! Call before QApplication exists: sets the default QSurfaceFormat VTK needs (OpenGL 3.2 core, double
//! buffer, RGBA8, depth 8, no stencil, no MSAA: VTK multisamples in its own framebuffer if asked).
void prepareOpenGLDefaults();

} // namespace stewart::widgets
