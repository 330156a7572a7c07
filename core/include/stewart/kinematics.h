#pragma once
//! Inverse kinematics: leg vectors, lengths, unit vectors, joint angles and limit checks.
//!
//! Leg i: L_i = R a_i + t − b_i [m], ℓ_i = |L_i| [m], n_i = L_i / ℓ_i (pointing from base to platform).

#include "stewart/design.h"

#include <array>
#include <string_view>
#include <vector>

namespace stewart {

//! Which limit a leg violates. Names (`limitName`) are those of the design file's `limits` keys.
//! LegInterference: two legs (segments from joint centre to joint centre) closer than limits.leg_diameter.
enum class LimitKind { LegLengthMin, LegLengthMax, BaseJointAngle, PlatformJointAngle, LegInterference };

//! `leg_length_min`, `leg_length_max`, `joint_angle_max` (base), `joint_angle_max` (platform) or
//! `leg_diameter`.
std::string_view limitName(LimitKind kind);
//! `base` / `platform` for joint angle limits, empty otherwise.
std::string_view limitSide(LimitKind kind);

//! One violated limit.
struct Violation {
    int leg = 0;      //!< leg number 1..6 (the study's numbering)
    LimitKind kind{}; //!< which limit
    double value =
        0.0; //!< the leg length [m], joint angle [rad] or, for interference, the legs' distance [m]
    double bound = 0.0; //!< the limit it crosses [m or rad]
    int other_leg = 0;  //!< LegInterference: the second leg (leg < other_leg); 0 otherwise
};

//! State of the six legs at one pose.
struct LegState {
    Joints platform_joints_in_base = Joints::Zero(); //!< R a_i + t: platform joints in B [m]
    Joints rotated_platform_joints =
        Joints::Zero();                   //!< R a_i: platform joints relative to P's origin, in B axes [m]
    Joints vectors = Joints::Zero();      //!< L_i [m]
    Vector6 lengths = Vector6::Zero();    //!< ℓ_i [m]
    Joints unit_vectors = Joints::Zero(); //!< n_i [unitless]
    Vector6 base_joint_angles = Vector6::Zero(); //!< angle between n_i and the base normal z_B [rad]
    Vector6 platform_joint_angles =
        Vector6::Zero(); //!< angle between n_i and the platform normal R z_P [rad]
};

//! Fill `legs` for `pose`. No allocation. A leg of zero length gets a zero unit vector.
void inverseKinematics(const Design& design, const Pose& pose, LegState& legs);

//! inverseKinematics for rotation R and translation t without the joint angles (base_joint_angles and
//! platform_joint_angles are left as they were): for callers that test the joint-angle limit through
//! cosines, such as the workspace maps, where an acos per joint is a tenth of a cell. No allocation.
void legVectors(const Design& design, const Matrix3& R, const Vector3& t, LegState& legs);

//! Leg lengths only [m].
Vector6 legLengths(const Design& design, const Pose& pose);

//! Append every limit `legs` violates to `out` (legs in order 1..6; per leg: min, max, base, platform),
//! then, when limits.leg_diameter > 0, every pair of legs closer than it (pairs in order (1,2), (1,3), ...).
void collectViolations(const Design& design, const LegState& legs, std::vector<Violation>& out);

//! Number of limits violated (no allocation); 0 means reachable.
int countViolations(const Design& design, const LegState& legs);

//! Fraction of the stroke (leg_length_max − leg_length_min) at which each leg stands: 0 at the shortest,
//! 1 at the longest allowed length; outside [0, 1] when violated [unitless].
Vector6 strokeFraction(const Design& design, const LegState& legs);

} // namespace stewart
