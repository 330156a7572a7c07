#pragma once
//! The design: the immutable model every algorithm reads (the study's section 1 and Table 1).
//!
//! Joint positions: b_i in the base frame B, a_i in the platform frame P [m], i = 1..6 (column i-1).
//! A design is made either from the study's symmetric parameters (r_a, r_b, α_a, α_b and the home height)
//! through its γ formulas, or from six arbitrary base and platform joints (non-planar allowed).

#include "stewart/model/pose.h"
#include "stewart/support/enum_names.h"
#include "stewart/support/problems.h"
#include "stewart/support/types.h"

#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string>

namespace stewart {

//! Joint half-angles of the shipped tabletop design [rad]: the smallest that put neighbouring joint centres
//! 10 mm apart on both plates (2 r sin α = 10 mm, so α_a = asin(1/30), α_b = asin(1/60)). The study's optimum
//! at h = √3 r_a needs α_a + α_b = 0, i.e. coincident joints or (one angle negative) intersecting legs; these
//! cost 0.51 % of |det J'| and keep Table 1's 0.88 kN peak actuator force (docs/design-study-notes.md).
inline const double kTabletopPlatformHalfAngle = std::asin(1.0 / 30.0);
inline const double kTabletopBaseHalfAngle = std::asin(1.0 / 60.0);

//! The study's symmetric joint layout (section 1.1, Figure 1).
//!   a_i = r_a [cos γ_i^a, sin γ_i^a, 0],  γ_i^a = ⌊i/2⌋ 2π/3 − (−1)^i α_a
//!   b_i = r_b [cos γ_i^b, sin γ_i^b, 0],  γ_i^b = ⌈i/2⌉ 2π/3 + (−1)^i α_b − π/3
struct SymmetricGeometry {
    double base_radius = 0.30;     //!< r_b, radius of the base joint circle [m]
    double platform_radius = 0.15; //!< r_a, radius of the platform joint circle [m]
    double base_half_angle =
        kTabletopBaseHalfAngle; //!< α_b, half-angle between the two joints of a base pair [rad]
    double platform_half_angle =
        kTabletopPlatformHalfAngle; //!< α_a, half-angle between the two joints of a platform pair [rad]
};

//! Which way the joints were given (`geometry.kind` in the design file).
enum class GeometryKind { Symmetric, General };
inline constexpr EnumName<GeometryKind> kGeometryKindNames[]{{GeometryKind::Symmetric, "symmetric"},
                                                             {GeometryKind::General, "general"}};
constexpr std::span<const EnumName<GeometryKind>> enumNames(GeometryKind) {
    return kGeometryKindNames;
}

//! Limits of the mechanism; a pose that violates one is not reachable.
struct Limits {
    double leg_length_min = 0.32; //!< shortest allowed leg length [m]
    double leg_length_max = 0.40; //!< longest allowed leg length [m]
    double joint_angle_max = 0.9; //!< largest angle between a leg and a plate's normal at its joint [rad]
    //! Diameter of a leg [m]: two legs interfere when their segments (joint centre to joint centre) come
    //! closer than this. 0 = not checked. Checked by collectViolations and the workspace module
    //! (stewart/kinematics/interference.h).
    double leg_diameter = 0.0;
};

//! The payload carried by the top plate: everything fixed to P moves as one rigid body.
struct Payload {
    double mass = 5.0; //!< m [kg]
    //! Inertia matrix I_c about the centre of mass, along P's axes [kg m²]: symmetric, positive definite,
    //! its principal moments obeying the triangle inequality (validate). Diagonal: [Ixx, Iyy, Izz].
    Matrix3 inertia = Matrix3::Identity() * 0.01;
    Vector3 center_of_mass = Vector3::Zero(); //!< centre of mass c_P in P [m]
};

//! The world the platform moves in.
struct Environment {
    Vector3 gravity{0.0, 0.0, -9.81}; //!< gravitational acceleration g in B [m/s²]
};

//! One rigid body of a strut (Tsai 1999 ch. 8): mass 0 = not modelled. It is aligned with the leg and does
//! not spin about it (a universal joint at the base), so only its inertia perpendicular to the leg counts.
struct StrutBody {
    double mass = 0.0;           //!< [kg]
    double center_of_mass = 0.0; //!< distance of its centre of mass from its own joint, along the leg [m]
    double inertia = 0.0;        //!< about its centre of mass, perpendicular to the leg [kg m²]
};

//! The six identical struts: u_i = f_i − k (ℓ_i − ℓ0_i) − c ℓ̇_i on the platform (docs/dynamics.md).
//! Defaults: the shipped study design's piezo stacks (docs/dynamics.md gives the sources).
struct Struts {
    double stiffness = 2.6e7;  //!< k, axial stiffness [N/m]
    double damping = 200.0;    //!< c, axial damping [N s/m]
    double force_max = 1000.0; //!< saturation |f_i| ≤ force_max of the actuator force [N]
    //! Corner of the first-order lag from commanded to actual actuator force [Hz]; absent = ideal (no lag).
    std::optional<double> actuator_bandwidth;
    StrutBody
        lower; //!< attached at the base joint b_i; centre of mass measured from b_i towards the platform
    //! Moves with the platform joint (slides along the leg); centre of mass measured from the platform joint
    //! towards the base.
    StrutBody upper;
};

//! The leg-length sensor of each strut; an absent value is ideal.
struct LegLengthSensor {
    std::optional<double> resolution; //!< quantisation step of the measured length [m]
    std::optional<double> noise_rms;  //!< white measurement noise, standard deviation [m]
};

struct Sensors {
    LegLengthSensor leg_length;
};

//! Which controller drives the actuators. The enum's values are the table indices (a Choice parameter).
enum class ControllerKind {
    Pid = 0,  //!< one PID per leg on the leg-length error
    None = 1, //!< no control: every actuator force stays 0 (passive struts)
};
inline constexpr EnumName<ControllerKind> kControllerKindNames[]{{ControllerKind::Pid, "pid"},
                                                                 {ControllerKind::None, "none"}};
constexpr std::span<const EnumName<ControllerKind>> enumNames(ControllerKind) {
    return kControllerKindNames;
}
//! The names of kControllerKindNames in index order, for the parameter table's choices.
inline constexpr std::array<std::string_view, 2> kControllerKindChoices{kControllerKindNames[0].name,
                                                                        kControllerKindNames[1].name};

//! The leg controller: f_i = kp e_i + ki ∫e_i − kd·(filtered dℓ_measured,i/dt), e_i = ℓ_ref,i − ℓ_measured,i.
struct Controller {
    ControllerKind kind = ControllerKind::Pid;
    double kp = 0.0;                   //!< proportional gain [N/m]
    double ki = 1.8e9;                 //!< integral gain [N/(m s)]
    double kd = 145.0;                 //!< derivative gain, on the measurement [N s/m]
    double derivative_filter = 3000.0; //!< corner of the first-order filter on the derivative [Hz]
    double sample_rate = 10000.0;      //!< digital control rate [Hz]; 0 = analog
    int delay_samples = 1;             //!< digital: the output computed at sample k is applied at k + delay
    bool gravity_feedforward = false;  //!< add the leg forces that hold the body still at the reference pose
};

//! One plate of the mechanism: a disc whose outline is the circle through its outermost joint centre plus a
//! rim. The joints lie on its inner face (the base plate's top face, the top plate's bottom face).
struct Plate {
    double thickness = 0.015; //!< t, plate thickness [m]
    double rim = 0.02;        //!< radial distance from the outermost joint centre to the plate's edge [m]
    //! ρ, density of the plate's material [kg/m³] (written by choosing a material, docs/catalogue.md); absent
    //! = the plate's mass is not modelled. Only the platform plate's is used (it joins the moving body).
    std::optional<double> density;
};

//! The two plates: their size sets the drawing, the exported solids, the manufacturing sheets and (with a
//! material) the plate's mass in the dynamics.
struct Plates {
    Plate base{0.015, 0.02, std::nullopt};     //!< the fixed plate B
    Plate platform{0.012, 0.02, std::nullopt}; //!< the moving plate P
};

//! A catalogue entry chosen for the design (docs/catalogue.md): its `id` and which catalogue it came from
//! (`shipped`, `user` or the folder given with `--catalogue`).
struct ComponentChoice {
    std::string id;
    std::string catalogue;
};

//! The entries chosen, by catalogue kind (`actuators`, `sensors`, `joints`, `materials`); the design file's
//! `components` object. A record only: the chosen figures are in the design's rows (struts, limits, sensors,
//! plates).
using Components = std::map<std::string, ComponentChoice, std::less<>>;

//! The study's Table 1 requirements.
struct Requirements {
    double linear_travel_pp = 40e-6; //!< Δx_pp, peak-to-peak linear travel on each axis [m]
    double angular_travel_pp = 3e-3; //!< Δφ_pp, peak-to-peak angular travel about each axis [rad]
    double bandwidth = 500.0;        //!< f, bandwidth at which the travel must be reached [Hz]
};

//! A complete design; the defaults are the study's tabletop design. Plain data: construct it with
//! `makeSymmetricDesign` / `makeGeneralDesign` (model/validation.h) or set the fields and call
//! `updateJoints` (symmetric) and `validate`.
struct Design {
    std::string name = "Untitled design";
    GeometryKind kind = GeometryKind::Symmetric;
    SymmetricGeometry symmetric;         //!< used when kind == Symmetric
    Joints base_joints = Joints::Zero(); //!< b_i in B [m]; derived from `symmetric` when kind == Symmetric
    Joints platform_joints =
        Joints::Zero(); //!< a_i in P [m]; derived from `symmetric` when kind == Symmetric
    double home_height = 0.25980762113533157; //!< h, height of P's origin above B's at the home pose [m]
    double weighting_length = 0.15;           //!< w, length relating torque to force in J' [m]
    Limits limits;
    Payload payload;
    Requirements requirements;
    Environment environment;
    Struts struts;
    Sensors sensors;
    Controller control;
    Plates plates;
    Components components; //!< the catalogue entries chosen (a record; design file `components`)

    //! The home pose (0, 0, h, 0, 0, 0).
    [[nodiscard]] Pose homePose() const { return Pose{0, 0, home_height, 0, 0, 0}; }
    //! Recompute base_joints and platform_joints from `symmetric` (no-op for a general design).
    void updateJoints();
};

//! Outline radius of a plate whose joints are the columns of `joints` [m]: the largest distance of a joint
//! from the plate's z axis plus `plate.rim`.
double plateRadius(const Plate& plate, const Joints& joints);

//! The study's γ_i^a for i = 1..6 [rad].
double platformJointAngle(int i, double platform_half_angle);
//! The study's γ_i^b for i = 1..6 [rad].
double baseJointAngle(int i, double base_half_angle);
//! The symmetric joints for `geometry`: first = base joints b_i in B, second = platform joints a_i in P [m].
std::pair<Joints, Joints> symmetricJoints(const SymmetricGeometry& geometry);

//! Smallest distance between two joints on one plate below which they count as coincident [m].
inline constexpr double kCoincidentJointDistance = 1e-9;

//! The study's tabletop platform for a small optic suspension (resources/designs/tabletop-sos.stewart.json):
//! r_a = 0.15 m, r_b = 0.30 m, h = √3 r_a, w = 0.15 m, Table 1 payload and requirements; joint half-angles
//! as chosen in docs/design-study-notes.md.
Design tabletopDesign();

} // namespace stewart
