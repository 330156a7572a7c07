#pragma once
//! The moving body of the dynamics: the payload plus, when its material's density is set
//! (`plates.platform.density`), the top plate P (docs/catalogue.md "Plates", docs/dynamics.md).
//!
//! The plate is a uniform disc of radius R = plateRadius(plate, a_i) and thickness t whose bottom face holds
//! the platform joints (z = 0 in P), so its centre of mass is (0, 0, t/2) in P. By integration over the
//! cylinder, about its centre of mass with z along its axis:
//!     m = ρ π R² t,  I_zz = ½ m R²,  I_xx = I_yy = m (3R² + t²) / 12.
//! Two bodies combine as one rigid body: masses add, the centre of mass is the mass-weighted mean and each
//! inertia moves to it by the parallel-axis theorem, I + m (|d|² I − d dᵀ).
#include "stewart/model/design.h"

namespace stewart::dynamics {

//! A rigid body fixed to P.
struct RigidBody {
    double mass = 0.0;                        //!< m [kg]
    Vector3 center_of_mass = Vector3::Zero(); //!< c_P in P [m]
    Matrix3 inertia = Matrix3::Zero();        //!< about the centre of mass, along P's axes [kg m²]
};

//! A uniform disc of `radius` R [m], `thickness` t [m] and `density` ρ [kg/m³] with its bottom face at z = 0
//! in P and its axis along z_P (the closed form above).
RigidBody discBody(double radius, double thickness, double density);

//! `a` and `b` as one rigid body (the parallel-axis theorem above).
RigidBody combine(const RigidBody& a, const RigidBody& b);

//! The payload alone, as a RigidBody (its principal inertia on the diagonal).
RigidBody payloadBody(const Payload& payload);

//! The top plate P as a disc (plateRadius of the platform joints), or nullopt when its density is absent.
std::optional<RigidBody> platformPlateBody(const Design& design);

//! Everything that moves with P: the payload, and the top plate when its density is set. With no density it
//! is exactly payloadBody(design.payload), so the dynamics of a design without a plate material are
//! unchanged.
RigidBody movingBody(const Design& design);

} // namespace stewart::dynamics
