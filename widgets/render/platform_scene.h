#pragma once
//! The VTK scene of a Stewart platform: plates, joint circles, joints, legs (actuator body + rod), leg
//! numbers, base and platform frames and a ground grid with its scale. Qt-free; the views in this folder show
//! it.
//!
//! Everything is built once; `showState` only rewrites actor matrices and colours, so it is cheap enough for
//! every slider move. Plate radii and thicknesses come from the design (`plates`); other sizes (joint and leg
//! radii, axes, grid spacing) scale with the design's size `s = max(r_b, r_a)` (joint circle radii), so a 1
//! mm and a 10 m design look alike. World coordinates are the base frame B [m].

#include "stewart/kinematics/limits.h"
#include "stewart/model/design.h"
#include "stewart/widgets/render/workspace_display.h"
#include "stewart/workspace/boundary.h"

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>

class vtkRenderer;

namespace stewart::widgets {

//! Camera directions of the scene (mirrors CameraPreset of platform_view.h, kept Qt-free here).
enum class SceneView { Isometric, Top, Front, Side };

//! Colour of a leg standing at `stroke_fraction` of its stroke (0 = shortest, 1 = longest allowed):
//! the viridis colour map, clamped to [0, 1]. Never red, so red stays reserved for violated limits.
//! Components in [0, 1].
std::array<double, 3> strokeColour(double stroke_fraction);
//! Colour of a leg that violates a limit (red). Components in [0, 1].
std::array<double, 3> violationColour();

//! The grid spacing used for a design of size `size` [m]: 1, 2 or 5 × 10^k, about size / 3 [m].
double gridSpacing(double size);
//! `length` [m] in engineering units with the unit, e.g. "50 mm", "200 µm", "2 m".
std::string formatLength(double length);

class WorkspaceActors;

class PlatformScene {
public:
    PlatformScene();
    ~PlatformScene();
    PlatformScene(const PlatformScene&) = delete;
    PlatformScene& operator=(const PlatformScene&) = delete;

    //! The renderer holding every actor; add it to a render window.
    [[nodiscard]] vtkRenderer* renderer() const;

    //! Show `design` with its legs at `legs`; `violated[i]` draws leg i+1 red. When the design's geometry
    //! changed (joints, home height) the sizes are recomputed and the camera refitted (direction kept).
    void showState(const Design& design, const LegState& legs, const std::array<bool, 6>& violated);
    //! True once showState was called.
    [[nodiscard]] bool hasState() const;
    //! Where the top plate is drawn: the 4×4 transform of P in B (rotation, translation [m]) of the last
    //! showState (identity before). For tests (the replay moves the plate).
    [[nodiscard]] Eigen::Matrix4d platformTransform() const;

    //! Look from a preset direction, framed on the design at its home pose.
    void setView(SceneView view);
    [[nodiscard]] SceneView view() const;
    //! Back to the isometric view, framed on the design.
    void resetCamera();

    //! Where `point` (in B [m]) appears in the renderer's window: display pixels, origin bottom-left
    //! (VTK's convention), x right, y up. Empty when the point is behind the camera or the window has no
    //! size.
    [[nodiscard]] std::optional<Eigen::Vector2d> worldToDisplay(const Eigen::Vector3d& point) const;

    //! Show the constant-orientation workspace `grid` (positions of P's origin in B) as `display`; a null
    //! grid or Hidden removes it. Independent of showState: the caller recomputes the grid when the design
    //! or the orientation changes.
    void showWorkspace(std::shared_ptr<const workspace::WorkspaceGrid> grid, WorkspaceDisplay display);
    //! The workspace's actors (for tests: the surface and the cloud on show).
    [[nodiscard]] WorkspaceActors& workspaceActors();

    //! Actuator body length used for the current design [m] (a fixed fraction of the mean home leg length).
    [[nodiscard]] double bodyLength() const;
    //! Actuator body radius [m]: half of limits.leg_diameter when that is set (> 0), else 0.03 s.
    [[nodiscard]] double bodyRadius() const;
    //! The design size s = max(r_b, r_a) used for scaling [m].
    [[nodiscard]] double size() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace stewart::widgets
