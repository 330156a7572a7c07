#pragma once
//! The constant-orientation workspace in the 3D scene (stewart/workspace/boundary.h): the positions the
//! platform origin P can reach at the current orientation, in B [m], drawn either as a translucent surface
//! (the zero level set of the limit margin, by VTK's flying-edges contour with linear interpolation between
//! grid nodes) or as a point cloud of the reachable grid nodes. Qt-free; PlatformScene owns one.

#include "stewart/widgets/render/workspace_display.h"
#include "stewart/workspace/boundary.h"

#include <vtkNew.h>
#include <vtkType.h>

#include <memory>

class vtkActor;
class vtkFlyingEdges3D;
class vtkFloatArray;
class vtkImageData;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;

namespace stewart::widgets {

class WorkspaceActors {
public:
    //! Adds its (hidden) actors to `renderer`.
    explicit WorkspaceActors(vtkRenderer* renderer);
    ~WorkspaceActors();
    WorkspaceActors(const WorkspaceActors&) = delete;
    WorkspaceActors& operator=(const WorkspaceActors&) = delete;

    //! Show `grid` (kept alive here; the image shares its margins without copying) as `display`; a null
    //! grid or WorkspaceDisplay::Hidden hides both actors.
    void show(std::shared_ptr<const workspace::WorkspaceGrid> grid, WorkspaceDisplay display);
    [[nodiscard]] WorkspaceDisplay display() const { return display_; }
    [[nodiscard]] const std::shared_ptr<const workspace::WorkspaceGrid>& grid() const { return grid_; }

    //! The contour surface of the grid on show (triangles in B [m]; empty without a grid), updated now.
    [[nodiscard]] vtkPolyData* surface();
    //! Number of points of the cloud (the reachable nodes of the grid on show).
    [[nodiscard]] vtkIdType cloudPoints() const;

private:
    vtkNew<vtkImageData> image_;
    vtkNew<vtkFloatArray> margin_;
    vtkNew<vtkFlyingEdges3D> contour_;
    vtkNew<vtkPolyDataMapper> surfaceMapper_;
    vtkNew<vtkActor> surfaceActor_;
    vtkNew<vtkPolyData> cloud_;
    vtkNew<vtkPolyDataMapper> cloudMapper_;
    vtkNew<vtkActor> cloudActor_;
    std::shared_ptr<const workspace::WorkspaceGrid> grid_;
    WorkspaceDisplay display_ = WorkspaceDisplay::Hidden;
};

} // namespace stewart::widgets
