#include "platform_scene.h"

#include "workspace_actors.h"

#include "stewart/io/platform_mesh.h"

#include <Eigen/Dense>
#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkCylinderSource.h>
#include <vtkLightKit.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace stewart::widgets {

namespace {

using RowMatrix4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;

constexpr std::array<double, 3> kBasePlateColour{0.36, 0.40, 0.47};
constexpr std::array<double, 3> kTopPlateColour{0.64, 0.69, 0.76};
constexpr std::array<double, 3> kJointColour{0.22, 0.22, 0.25};
constexpr std::array<double, 3> kCircleColour{0.95, 0.95, 0.97};
constexpr std::array<double, 3> kRodColour{0.82, 0.84, 0.87};
constexpr std::array<double, 3> kGridColour{0.52, 0.56, 0.62};
constexpr std::array<double, 3> kTextColour{0.08, 0.09, 0.12};

// Fractions of the design size s (see the header); the parts' sizes are the core's partSizes (the exports').
constexpr double kLabelOffset = 0.09;
constexpr double kGridHalfExtent = 3.0;
constexpr double kViewAngle = 30.0; // [deg]
// Opacity of the top plate while the workspace is shown.
constexpr double kSeeThroughOpacity = 0.3;

// A matrix mapping the unit cylinder of vtkCylinderSource (axis y, height 1, radius 1, centred at the origin)
// onto the segment from `a` to `b` with radius `r`.
RowMatrix4 segmentMatrix(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
    Eigen::Vector3d axis = b - a;
    const double length = axis.norm();
    const Eigen::Vector3d n = length > 0.0 ? Eigen::Vector3d(axis / length) : Eigen::Vector3d::UnitZ();
    Eigen::Vector3d u = n.cross(Eigen::Vector3d::UnitZ());
    if (u.norm() < 1e-9) {
        u = n.cross(Eigen::Vector3d::UnitX());
    }
    u.normalize();
    const Eigen::Vector3d w = u.cross(n);
    RowMatrix4 m = RowMatrix4::Identity();
    m.block<3, 1>(0, 0) = u * r;
    m.block<3, 1>(0, 1) = n * length;
    m.block<3, 1>(0, 2) = w * r;
    m.block<3, 1>(0, 3) = 0.5 * (a + b);
    return m;
}

// The unit cylinder turned to stand on z, scaled to a plate of `radius` and `thickness`, centred at z =
// `centre_z`.
RowMatrix4 plateMatrix(double radius, double thickness, double centre_z) {
    RowMatrix4 m = RowMatrix4::Zero();
    m(0, 0) = radius;    // x -> x
    m(2, 1) = thickness; // y (cylinder axis) -> z
    m(1, 2) = -radius;   // z -> -y (right-handed)
    m(2, 3) = centre_z;
    m(3, 3) = 1.0;
    return m;
}

RowMatrix4 circleMatrix(double radius, double z) {
    RowMatrix4 m = RowMatrix4::Identity();
    m(0, 0) = radius;
    m(1, 1) = radius;
    m(2, 3) = z;
    return m;
}

void assign(vtkMatrix4x4* target, const RowMatrix4& m) {
    target->DeepCopy(m.data());
}

void setColour(vtkActor* actor, const std::array<double, 3>& c) {
    double current[3];
    actor->GetProperty()->GetColor(current);
    if (current[0] != c[0] || current[1] != c[1] || current[2] != c[2]) {
        actor->GetProperty()->SetColor(c[0], c[1], c[2]);
    }
}

vtkSmartPointer<vtkActor> makeActor(vtkPolyDataMapper* mapper, const std::array<double, 3>& colour,
                                    double specular) {
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    actor->GetProperty()->SetSpecular(specular);
    actor->GetProperty()->SetSpecularPower(30.0);
    return actor;
}

// The rotation R with R a_i = (R a_i) for the design's platform joints (Kabsch): LegState carries R a_i but
// not R itself. Exact for any three non-collinear joints.
Eigen::Matrix3d platformRotation(const Joints& a, const Joints& rotated) {
    const Eigen::Matrix3d h = a * rotated.transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    if (!(svd.singularValues()(1) > 1e-12 * std::max(1.0, svd.singularValues()(0)))) {
        return Eigen::Matrix3d::Identity();
    }
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
    return svd.matrixV() * d * svd.matrixU().transpose();
}

struct ViewDirection {
    Eigen::Vector3d from_focal; // unit vector from the focal point towards the camera
    Eigen::Vector3d up;
};

ViewDirection viewDirection(SceneView view) {
    switch (view) {
    case SceneView::Top:
        return {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()};
    case SceneView::Front:
        return {-Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
    case SceneView::Side:
        return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()};
    case SceneView::Isometric:
        break;
    }
    // 20° above the base plane, from azimuth −60° (front right): low enough to see the legs behind the top
    // plate, high enough to see both plates' faces.
    const double elevation = 20.0 * std::numbers::pi / 180.0;
    const double azimuth = -60.0 * std::numbers::pi / 180.0;
    return {Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                            std::sin(elevation)),
            Eigen::Vector3d::UnitZ()};
}

} // namespace

struct PlatformScene::Impl {
    vtkNew<vtkRenderer> renderer;

    vtkNew<vtkCylinderSource> leg_cylinder;
    vtkNew<vtkPolyDataMapper> leg_mapper;
    vtkNew<vtkCylinderSource> plate_cylinder;
    vtkNew<vtkPolyDataMapper> plate_mapper;
    vtkNew<vtkSphereSource> sphere;
    vtkNew<vtkPolyDataMapper> sphere_mapper;
    vtkNew<vtkRegularPolygonSource> circle;
    vtkNew<vtkPolyDataMapper> circle_mapper;
    vtkNew<vtkPolyData> grid;
    vtkNew<vtkPolyDataMapper> grid_mapper;

    vtkSmartPointer<vtkActor> base_plate, top_plate, base_circle, top_circle, grid_actor;
    std::array<vtkSmartPointer<vtkActor>, 6> base_joint, top_joint, body, rod;
    std::array<vtkSmartPointer<vtkTextActor>, 6> label;
    std::array<vtkSmartPointer<vtkTextActor>, 3> base_axis_label;
    vtkNew<vtkAxesActor> base_axes;
    vtkNew<vtkAxesActor> top_axes;
    vtkNew<vtkTextActor> grid_label;
    vtkNew<vtkScalarBarActor> stroke_bar;
    vtkNew<vtkLookupTable> stroke_table;

    vtkNew<vtkMatrix4x4> top_plate_matrix, top_circle_matrix, top_axes_matrix, base_plate_matrix,
        base_circle_matrix;
    std::array<vtkNew<vtkMatrix4x4>, 6> body_matrix, rod_matrix;

    // Geometry the sizes were computed for.
    bool has_state = false;
    Joints base_joints = Joints::Constant(std::nan(""));
    Joints platform_joints = Joints::Constant(std::nan(""));
    double home_height = std::nan("");
    double leg_diameter = std::nan("");

    double s = 1.0;            // design size [m]
    double base_plate_r = 1.0; // [m]
    double top_plate_r = 1.0;  // [m]
    double top_plate_t = 0.01; // thickness of the top plate [m]
    double body_length = 0.5;  // [m]
    double body_radius = 0.01; // [m]
    double rod_radius = 0.005; // [m]
    double frame_radius = 1.0; // radius of the sphere the camera frames [m]
    Eigen::Vector3d frame_centre = Eigen::Vector3d::Zero();

    SceneView view = SceneView::Isometric;

    std::unique_ptr<WorkspaceActors> workspace; // after the mechanism's actors: translucent, drawn last

    Impl();
    void addPlatesAndGrid();
    void addLegs();
    void addAxes();
    void addOverlays();
    void rebuildGeometry(const Design& design);
    void updatePose(const LegState& legs, const Vector6& stroke, const std::array<bool, 6>& violated);
    void frame(const ViewDirection& direction);
};

PlatformScene::Impl::Impl() {
    renderer->SetBackground(0.78, 0.81, 0.86);
    renderer->SetBackground2(0.97, 0.98, 0.99);
    renderer->GradientBackgroundOn();
    renderer->AutomaticLightCreationOff();
    vtkNew<vtkLightKit> lights;
    lights->AddLightsToRenderer(renderer);

    leg_cylinder->SetResolution(32);
    leg_cylinder->SetRadius(1.0);
    leg_cylinder->SetHeight(1.0);
    leg_cylinder->CappingOn();
    leg_mapper->SetInputConnection(leg_cylinder->GetOutputPort());
    plate_cylinder->SetResolution(120);
    plate_cylinder->SetRadius(1.0);
    plate_cylinder->SetHeight(1.0);
    plate_mapper->SetInputConnection(plate_cylinder->GetOutputPort());
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(16);
    sphere_mapper->SetInputConnection(sphere->GetOutputPort());
    circle->SetNumberOfSides(120);
    circle->SetRadius(1.0);
    circle->GeneratePolygonOff();
    circle->GeneratePolylineOn();
    circle_mapper->SetInputConnection(circle->GetOutputPort());
    grid_mapper->SetInputData(grid);

    addPlatesAndGrid();
    addLegs();
    addAxes();
    addOverlays();
    workspace = std::make_unique<WorkspaceActors>(renderer);

    auto* camera = renderer->GetActiveCamera();
    camera->SetViewAngle(kViewAngle);
}

void PlatformScene::Impl::addPlatesAndGrid() {
    base_plate = makeActor(plate_mapper, kBasePlateColour, 0.1);
    base_plate->SetUserMatrix(base_plate_matrix);
    top_plate = makeActor(plate_mapper, kTopPlateColour, 0.2);
    top_plate->SetUserMatrix(top_plate_matrix);
    for (auto* circle_actor : {&base_circle, &top_circle}) {
        *circle_actor = makeActor(circle_mapper, kCircleColour, 0.0);
        (*circle_actor)->GetProperty()->SetLineWidth(2.0f);
        (*circle_actor)->GetProperty()->LightingOff();
    }
    base_circle->SetUserMatrix(base_circle_matrix);
    top_circle->SetUserMatrix(top_circle_matrix);
    grid_actor = makeActor(grid_mapper, kGridColour, 0.0);
    grid_actor->GetProperty()->LightingOff();

    for (auto* actor :
         {base_plate.Get(), top_plate.Get(), base_circle.Get(), top_circle.Get(), grid_actor.Get()}) {
        renderer->AddActor(actor);
    }
}

void PlatformScene::Impl::addLegs() {
    for (int i = 0; i < kLegCount; ++i) {
        base_joint[i] = makeActor(sphere_mapper, kJointColour, 0.3);
        top_joint[i] = makeActor(sphere_mapper, kJointColour, 0.3);
        body[i] = makeActor(leg_mapper, strokeColour(0.5), 0.25);
        body[i]->SetUserMatrix(body_matrix[i]);
        rod[i] = makeActor(leg_mapper, kRodColour, 0.6);
        rod[i]->SetUserMatrix(rod_matrix[i]);
        for (auto* actor : {base_joint[i].Get(), top_joint[i].Get(), body[i].Get(), rod[i].Get()}) {
            renderer->AddActor(actor);
        }

        label[i] = vtkSmartPointer<vtkTextActor>::New();
        label[i]->SetInput(std::to_string(i + 1).c_str());
        label[i]->GetPositionCoordinate()->SetCoordinateSystemToWorld();
        auto* text = label[i]->GetTextProperty();
        text->SetFontSize(16);
        text->BoldOn();
        text->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
        text->SetJustificationToCentered();
        text->SetVerticalJustificationToCentered();
        text->SetBackgroundColor(1.0, 1.0, 1.0);
        text->SetBackgroundOpacity(0.75);
        text->ShadowOff();
        renderer->AddActor2D(label[i]);
    }
}

void PlatformScene::Impl::addAxes() {
    for (auto* axes : {base_axes.Get(), top_axes.Get()}) {
        axes->AxisLabelsOff();
        axes->SetShaftTypeToCylinder();
        axes->SetCylinderRadius(0.02);
        axes->SetConeRadius(0.3);
        axes->SetNormalizedTipLength(0.22, 0.22, 0.22);
        axes->SetNormalizedShaftLength(0.78, 0.78, 0.78);
        renderer->AddActor(axes);
    }
    top_axes->SetUserMatrix(top_axes_matrix);
    const char* axis_names[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        base_axis_label[k] = vtkSmartPointer<vtkTextActor>::New();
        base_axis_label[k]->SetInput(axis_names[k]);
        base_axis_label[k]->GetPositionCoordinate()->SetCoordinateSystemToWorld();
        auto* text = base_axis_label[k]->GetTextProperty();
        text->SetFontSize(13);
        text->ItalicOn();
        text->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
        text->SetJustificationToCentered();
        text->SetVerticalJustificationToCentered();
        text->ShadowOff();
        renderer->AddActor2D(base_axis_label[k]);
    }
}

void PlatformScene::Impl::addOverlays() {
    grid_label->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    grid_label->SetPosition(0.015, 0.02);
    grid_label->GetTextProperty()->SetFontSize(13);
    grid_label->GetTextProperty()->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
    grid_label->GetTextProperty()->ShadowOff();
    renderer->AddActor2D(grid_label);

    stroke_table->SetNumberOfTableValues(64);
    stroke_table->SetRange(0.0, 100.0);
    for (int k = 0; k < 64; ++k) {
        const auto c = strokeColour(k / 63.0);
        stroke_table->SetTableValue(k, c[0], c[1], c[2], 1.0);
    }
    stroke_bar->SetLookupTable(stroke_table);
    stroke_bar->SetTitle("stroke [%]");
    stroke_bar->SetOrientationToHorizontal();
    stroke_bar->SetNumberOfLabels(3);
    stroke_bar->SetLabelFormat("%.0f");
    stroke_bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    stroke_bar->SetPosition(0.70, 0.015);
    stroke_bar->SetWidth(0.28);
    stroke_bar->SetHeight(0.11);
    stroke_bar->UnconstrainedFontSizeOn();
    for (auto* text : {stroke_bar->GetTitleTextProperty(), stroke_bar->GetLabelTextProperty()}) {
        text->SetFontSize(12);
        text->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
        text->ShadowOff();
        text->BoldOff();
        text->ItalicOff();
    }
    renderer->AddActor2D(stroke_bar);
}

void PlatformScene::Impl::rebuildGeometry(const Design& design) {
    base_joints = design.base_joints;
    platform_joints = design.platform_joints;
    home_height = design.home_height;
    leg_diameter = design.limits.leg_diameter;

    const double rb = jointCircleRadius(base_joints);
    const double ra = jointCircleRadius(platform_joints);
    s = std::max({rb, ra, 1e-9});
    base_plate_r = plateRadius(design.plates.base, base_joints);
    top_plate_r = plateRadius(design.plates.platform, platform_joints);
    // (the same as partSizes' base_plate_radius and platform_plate_radius)
    const double base_t = design.plates.base.thickness;
    top_plate_t = design.plates.platform.thickness;
    const double top_t = top_plate_t;
    const double lift = 0.002 * s; // keeps circles and grid off the faces they lie on

    // The joints lie on the base plate's top face and on the top plate's bottom face.
    assign(base_plate_matrix, plateMatrix(base_plate_r, base_t, -0.5 * base_t));
    assign(base_circle_matrix, circleMatrix(rb, lift));
    const PartSizes sizes = partSizes(design);
    const double joint_r = sizes.joint_radius;
    for (int i = 0; i < kLegCount; ++i) {
        base_joint[i]->SetScale(joint_r);
        top_joint[i]->SetScale(joint_r);
        base_joint[i]->SetPosition(base_joints(0, i), base_joints(1, i), base_joints(2, i));
    }

    // A leg diameter given for the interference check is drawn as the body's: what touches on screen touches.
    body_length = sizes.body_length;
    body_radius = sizes.body_radius;
    rod_radius = sizes.rod_radius;

    // Base axes lie on the base plate; the platform's reach past its plate's rim so that they show.
    const double axes_length = 0.5 * rb;
    base_axes->SetTotalLength(axes_length, axes_length, axes_length);
    const double top_axes_length = 1.2 * top_plate_r;
    top_axes->SetTotalLength(top_axes_length, top_axes_length, 0.6 * top_axes_length);
    const double label_at = axes_length * 1.12;
    base_axis_label[0]->GetPositionCoordinate()->SetValue(label_at, 0.0, 0.0);
    base_axis_label[1]->GetPositionCoordinate()->SetValue(0.0, label_at, 0.0);
    base_axis_label[2]->GetPositionCoordinate()->SetValue(0.0, 0.0, label_at);

    // Ground grid below the base plate, with its spacing printed.
    const double spacing = gridSpacing(s);
    const int n = std::max(2, static_cast<int>(std::ceil(kGridHalfExtent * s / spacing)));
    const double half = n * spacing;
    const double z = -base_t - lift;
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    for (int k = -n; k <= n; ++k) {
        const double c = k * spacing;
        const vtkIdType p0 = points->InsertNextPoint(c, -half, z);
        const vtkIdType p1 = points->InsertNextPoint(c, half, z);
        const vtkIdType q0 = points->InsertNextPoint(-half, c, z);
        const vtkIdType q1 = points->InsertNextPoint(half, c, z);
        const vtkIdType a[2] = {p0, p1};
        const vtkIdType b[2] = {q0, q1};
        lines->InsertNextCell(2, a);
        lines->InsertNextCell(2, b);
    }
    grid->SetPoints(points);
    grid->SetLines(lines);
    grid->Modified();
    grid_label->SetInput(("grid " + formatLength(spacing)).c_str());

    // The camera frames a sphere around the mechanism at its home pose.
    const double top_z = design.home_height + top_t;
    frame_centre = Eigen::Vector3d(0.0, 0.0, 0.5 * (top_z - base_t));
    const double half_height = 0.5 * (top_z + base_t);
    frame_radius =
        1.08 * std::sqrt(std::pow(std::max(base_plate_r, top_plate_r), 2) + half_height * half_height);
}

void PlatformScene::Impl::updatePose(const LegState& legs, const Vector6& stroke,
                                     const std::array<bool, 6>& violated) {
    const Eigen::Matrix3d r = platformRotation(platform_joints, legs.rotated_platform_joints);
    const Eigen::Vector3d t = (legs.platform_joints_in_base - legs.rotated_platform_joints).rowwise().mean();
    RowMatrix4 pose = RowMatrix4::Identity();
    pose.block<3, 3>(0, 0) = r;
    pose.block<3, 1>(0, 3) = t;

    const double top_t = top_plate_t;
    const double lift = 0.002 * s;
    assign(top_plate_matrix, pose * plateMatrix(top_plate_r, top_t, 0.5 * top_t));
    assign(top_circle_matrix, pose * circleMatrix(jointCircleRadius(platform_joints), top_t + lift));
    assign(top_axes_matrix, pose);

    const double body_r = body_radius;
    const double rod_r = rod_radius;
    for (int i = 0; i < kLegCount; ++i) {
        const Eigen::Vector3d b = base_joints.col(i);
        const Eigen::Vector3d p = legs.platform_joints_in_base.col(i);
        top_joint[i]->SetPosition(p.x(), p.y(), p.z());

        const Eigen::Vector3d l = p - b;
        const double length = l.norm();
        const Eigen::Vector3d n = length > 0.0 ? Eigen::Vector3d(l / length) : Eigen::Vector3d::UnitZ();
        // The body is fixed to the base joint; the rod slides out of it to the platform joint, so the split
        // between them moves along the leg as its length changes.
        PartSizes sizes;
        sizes.body_length = body_length;
        const LegSegments segments = legSegments(sizes, b, p);
        assign(body_matrix[i], segmentMatrix(segments.body_start, segments.body_end, body_r));
        assign(rod_matrix[i], segmentMatrix(segments.rod_start, segments.rod_end, rod_r));

        if (violated[i]) {
            setColour(body[i], violationColour());
            setColour(rod[i], violationColour());
        } else {
            setColour(body[i], strokeColour(stroke[i]));
            setColour(rod[i], kRodColour);
        }

        // Leg number beside the rod, pushed away from the platform's axis so that it does not sit on the leg.
        const Eigen::Vector3d at = b + 0.68 * l;
        Eigen::Vector3d out(at.x() - t.x(), at.y() - t.y(), 0.0);
        if (out.norm() < 1e-9 * s) {
            out = Eigen::Vector3d(n.x(), n.y(), 0.0);
        }
        if (out.norm() > 0.0) {
            out.normalize();
        }
        const Eigen::Vector3d where = at + kLabelOffset * s * out;
        label[i]->GetPositionCoordinate()->SetValue(where.x(), where.y(), where.z());
    }
}

void PlatformScene::Impl::frame(const ViewDirection& direction) {
    auto* camera = renderer->GetActiveCamera();
    double distance = frame_radius / std::sin(0.5 * kViewAngle * std::numbers::pi / 180.0);
    if (auto* window = renderer->GetRenderWindow()) {
        const int* size = window->GetSize();
        if (size[0] > 0 && size[1] > 0 && size[0] < size[1]) {
            distance *= static_cast<double>(size[1]) / size[0]; // narrow window: fit the width
        }
    }
    const Eigen::Vector3d position = frame_centre + distance * direction.from_focal.normalized();
    camera->SetFocalPoint(frame_centre.x(), frame_centre.y(), frame_centre.z());
    camera->SetPosition(position.x(), position.y(), position.z());
    camera->SetViewUp(direction.up.x(), direction.up.y(), direction.up.z());
    camera->OrthogonalizeViewUp();
    renderer->ResetCameraClippingRange();
}

PlatformScene::PlatformScene() : impl_(std::make_unique<Impl>()) {}
PlatformScene::~PlatformScene() = default;

vtkRenderer* PlatformScene::renderer() const {
    return impl_->renderer;
}

void PlatformScene::showState(const Design& design, const LegState& legs,
                              const std::array<bool, 6>& violated) {
    if (!design.base_joints.allFinite() || !design.platform_joints.allFinite() ||
        !legs.platform_joints_in_base.allFinite() || !legs.rotated_platform_joints.allFinite()) {
        return; // keep the last valid picture rather than draw NaNs
    }
    const bool geometry_changed = !impl_->has_state || design.base_joints != impl_->base_joints ||
                                  design.platform_joints != impl_->platform_joints ||
                                  design.home_height != impl_->home_height ||
                                  design.limits.leg_diameter != impl_->leg_diameter;
    if (geometry_changed) {
        impl_->rebuildGeometry(design);
    }
    impl_->updatePose(legs, strokeFraction(design, legs), violated);
    if (geometry_changed) {
        if (!impl_->has_state) {
            impl_->frame(viewDirection(impl_->view));
        } else {
            // Keep the user's direction, refit the distance to the new size.
            auto* camera = impl_->renderer->GetActiveCamera();
            double p[3];
            double f[3];
            double up[3];
            camera->GetPosition(p);
            camera->GetFocalPoint(f);
            camera->GetViewUp(up);
            impl_->frame({Eigen::Vector3d(p[0] - f[0], p[1] - f[1], p[2] - f[2]),
                          Eigen::Vector3d(up[0], up[1], up[2])});
        }
    }
    impl_->has_state = true;
    impl_->renderer->ResetCameraClippingRange();
}

bool PlatformScene::hasState() const {
    return impl_->has_state;
}

Eigen::Matrix4d PlatformScene::platformTransform() const {
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            m(r, c) = impl_->top_axes_matrix->GetElement(r, c);
    return m;
}

void PlatformScene::setView(SceneView view) {
    impl_->view = view;
    impl_->frame(viewDirection(view));
}

SceneView PlatformScene::view() const {
    return impl_->view;
}

void PlatformScene::resetCamera() {
    setView(SceneView::Isometric);
}

std::optional<Eigen::Vector2d> PlatformScene::worldToDisplay(const Eigen::Vector3d& point) const {
    auto* renderer = impl_->renderer.Get();
    auto* window = renderer->GetRenderWindow();
    if (window == nullptr || window->GetSize()[0] <= 0 || window->GetSize()[1] <= 0) {
        return std::nullopt;
    }
    auto* camera = renderer->GetActiveCamera();
    double p[3];
    double d[3];
    camera->GetPosition(p);
    camera->GetDirectionOfProjection(d);
    if ((point.x() - p[0]) * d[0] + (point.y() - p[1]) * d[1] + (point.z() - p[2]) * d[2] <= 0.0) {
        return std::nullopt;
    }
    renderer->SetWorldPoint(point.x(), point.y(), point.z(), 1.0);
    renderer->WorldToDisplay();
    const double* display = renderer->GetDisplayPoint();
    return Eigen::Vector2d(display[0], display[1]);
}

void PlatformScene::showWorkspace(std::shared_ptr<const workspace::WorkspaceGrid> grid,
                                  WorkspaceDisplay display) {
    impl_->workspace->show(std::move(grid), display);
    // The workspace of P's origin lies mostly inside and above the top plate: see it through the plate.
    const double opacity = impl_->workspace->display() == WorkspaceDisplay::Hidden ? 1.0 : kSeeThroughOpacity;
    impl_->top_plate->GetProperty()->SetOpacity(opacity);
}

WorkspaceActors& PlatformScene::workspaceActors() {
    return *impl_->workspace;
}

double PlatformScene::bodyLength() const {
    return impl_->body_length;
}
double PlatformScene::bodyRadius() const {
    return impl_->body_radius;
}
double PlatformScene::size() const {
    return impl_->s;
}

} // namespace stewart::widgets
