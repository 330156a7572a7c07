#include "workspace_actors.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace stewart::widgets {

namespace {
// A light blue apart from the legs' viridis colours and from red (violated limits).
constexpr double kWorkspaceColour[3] = {0.30, 0.62, 0.95};
constexpr double kSurfaceOpacity = 0.35;
constexpr double kPointSize = 3.0; // [px]
} // namespace

WorkspaceActors::WorkspaceActors(vtkRenderer* renderer) {
    margin_->SetName("limit_margin");
    contour_->SetInputData(image_);
    contour_->SetValue(0, 0.0);
    contour_->ComputeNormalsOn();
    contour_->ComputeScalarsOff();
    surfaceMapper_->SetInputConnection(contour_->GetOutputPort());
    surfaceMapper_->ScalarVisibilityOff();
    surfaceActor_->SetMapper(surfaceMapper_);
    vtkProperty* s = surfaceActor_->GetProperty();
    s->SetColor(kWorkspaceColour[0], kWorkspaceColour[1], kWorkspaceColour[2]);
    s->SetOpacity(kSurfaceOpacity);
    s->SetSpecular(0.2);
    s->BackfaceCullingOff();
    surfaceActor_->SetVisibility(false);
    surfaceActor_->PickableOff();

    cloudMapper_->SetInputData(cloud_);
    cloudMapper_->ScalarVisibilityOff();
    cloudActor_->SetMapper(cloudMapper_);
    vtkProperty* c = cloudActor_->GetProperty();
    c->SetColor(kWorkspaceColour[0], kWorkspaceColour[1], kWorkspaceColour[2]);
    c->SetPointSize(kPointSize);
    c->SetRepresentationToPoints();
    c->LightingOff();
    cloudActor_->SetVisibility(false);
    cloudActor_->PickableOff();

    renderer->AddActor(surfaceActor_);
    renderer->AddActor(cloudActor_);
}

WorkspaceActors::~WorkspaceActors() = default;

void WorkspaceActors::show(std::shared_ptr<const workspace::WorkspaceGrid> grid, WorkspaceDisplay display) {
    display_ = grid ? display : WorkspaceDisplay::Hidden;
    if (grid != grid_) {
        grid_ = std::move(grid);
        auto points = vtkSmartPointer<vtkPoints>::New();
        auto vertices = vtkSmartPointer<vtkCellArray>::New();
        if (grid_ && !grid_->margin.empty()) {
            const workspace::WorkspaceGrid& g = *grid_;
            image_->SetDimensions(g.counts[0], g.counts[1], g.counts[2]);
            image_->SetOrigin(g.origin.x(), g.origin.y(), g.origin.z());
            image_->SetSpacing(g.spacing, g.spacing, g.spacing);
            // VTK reads the margins in place (save = 1: never freed by VTK); grid_ keeps them alive.
            margin_->SetArray(const_cast<float*>(g.margin.data()), static_cast<vtkIdType>(g.margin.size()),
                              1);
            image_->GetPointData()->SetScalars(margin_);
            points->Allocate(g.reachable_nodes);
            for (int k = 0; k < g.counts[2]; ++k)
                for (int j = 0; j < g.counts[1]; ++j)
                    for (int i = 0; i < g.counts[0]; ++i)
                        if (g.margin[g.index(i, j, k)] >= 0.0f) {
                            const Vector3 p = g.position(i, j, k);
                            vertices->InsertNextCell(1);
                            vertices->InsertCellPoint(points->InsertNextPoint(p.x(), p.y(), p.z()));
                        }
        } else {
            // Eight nodes outside every limit: an empty surface (flying edges refuses a single node).
            image_->SetDimensions(2, 2, 2);
            auto empty = vtkSmartPointer<vtkFloatArray>::New();
            for (int n = 0; n < 8; ++n)
                empty->InsertNextValue(-1.0f);
            image_->GetPointData()->SetScalars(empty);
        }
        image_->Modified();
        cloud_->SetPoints(points);
        cloud_->SetVerts(vertices);
        cloud_->Modified();
    }
    surfaceActor_->SetVisibility(display_ == WorkspaceDisplay::Surface);
    cloudActor_->SetVisibility(display_ == WorkspaceDisplay::Points);
}

vtkPolyData* WorkspaceActors::surface() {
    contour_->Update();
    return contour_->GetOutput();
}

vtkIdType WorkspaceActors::cloudPoints() const {
    return cloud_->GetNumberOfPoints();
}

} // namespace stewart::widgets
