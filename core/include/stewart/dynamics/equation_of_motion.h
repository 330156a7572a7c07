#pragma once
//! The equation of motion of the moving body (docs/conventions.md "Dynamics", docs/dynamics.md):
//!     M(q) v̇ + C(q, v) v + G(q) = Jᵀ u + w_ext,
//! Newton–Euler about P's origin, in B. v = [ṫ; ω]: velocity of P's origin and angular velocity, both in B,
//! as for J. u_i = f_i − k (ℓ_i − ℓ0_i) − c ℓ̇_i is the leg force (positive pushing the plates apart), f_i
//! the actuator force, ℓ0 the home leg lengths.
//!
//! Platform (everything fixed to P: the payload and, when its density is set, the top plate; moving_body.h):
//! mass m, inertia I_c about the centre of mass (P axes), c = R c_P:
//!     M_P = [[m I, −m[c]×], [m[c]×, I_O]],  I_O = R I_c Rᵀ + m(|c|² I − c cᵀ),
//!     (C v)_P = [m ω×(ω×c); ω × I_O ω],      G_P = −[m g; m c × g].
//! Strut i (Tsai 1999 ch. 8; optional): a lower body at b_i and an upper body sliding with the platform joint
//! p_i = t + R a_i, both aligned with n_i and not spinning about it. With ṗ⊥ = ṗ − (n·ṗ) n their kinetic
//! energy is exactly ½ ṗᵀ [m_u n nᵀ + μ(ℓ)(I − n nᵀ)] ṗ, μ(ℓ) = m_u (1 − c_u/ℓ)² + (m_l c_l² + I_l + I_u)/ℓ²,
//! so each strut is a configuration-dependent 3×3 mass at p_i. Lagrange's equations in p_i give its inertia
//! force M_i p̈_i + h_i with h_i = μ' ℓ̇ ṗ⊥ + ((m_u − μ)/ℓ − ½ μ') |ṗ⊥|² n, and p̈_i = [I, −[R a_i]×] v̇ +
//! ω×(ω×R a_i); its weight acts at p_i as m_u g + (m_l c_l − m_u c_u)/ℓ (I − n nᵀ) g. Mapping both to P's
//! origin through [I, −[R a_i]×]ᵀ adds them to M, C v and G. Checked by energy conservation and by
//! vᵀ C v = ½ vᵀ Ṁ v (tests/core/test_dynamics.cpp).

#include "stewart/kinematics/jacobian.h"

namespace stewart::dynamics {

//! Position and orientation of P in B (the simulation's state keeps R, not Euler angles).
struct BodyPose {
    Matrix3 rotation = Matrix3::Identity(); //!< R [unitless]
    Vector3 translation = Vector3::Zero();  //!< t, P's origin in B [m]
    [[nodiscard]] static BodyPose fromPose(const Pose& pose) { return {pose.rotation(), pose.translation()}; }
    //! (x, y, z, rx, ry, rz) with R = Rz Ry Rx (rx, rz in (−π, π], ry in [−π/2, π/2]) [m, rad].
    [[nodiscard]] Pose pose() const;
};

//! The terms of the equation of motion at one state, and the leg kinematics they came from. Also the scratch
//! memory of `evaluateEquationOfMotion`: reuse one per thread (no allocation).
struct EquationOfMotion {
    LegState legs;
    Matrix6 jacobian = Matrix6::Zero();    //!< J [m⁰ | m]
    Vector6 leg_speeds = Vector6::Zero();  //!< ℓ̇ = J v [m/s]
    Matrix6 mass_matrix = Matrix6::Zero(); //!< M(q) [kg | kg m | kg m²]
    Vector6 bias = Vector6::Zero();        //!< C(q, v) v [N; N m]
    Vector6 gravity = Vector6::Zero();     //!< G(q) [N; N m]
};

//! M, C v and G (and the legs, J, ℓ̇) at pose `x` with twist `v` [m/s; rad/s].
void evaluateEquationOfMotion(const Design& design, const BodyPose& x, const Vector6& v,
                              EquationOfMotion& out);

//! Home leg lengths ℓ0 [m].
Vector6 homeLegLengths(const Design& design);

//! u = f − k (ℓ − ℓ0) − c ℓ̇ [N] for actuator forces `f` [N], lengths ℓ [m] and speeds ℓ̇ [m/s].
Vector6 legForces(const Struts& struts, const Vector6& actuator_forces, const Vector6& lengths,
                  const Vector6& home_lengths, const Vector6& leg_speeds);

//! v̇ [m/s²; rad/s²] from M v̇ = Jᵀ u + w_ext − C v − G, with `eom` evaluated at the state.
Vector6 acceleration(const EquationOfMotion& eom, const Vector6& leg_forces, const Vector6& external_wrench);

//! Kinetic energy ½ vᵀ M v [J] (platform and strut bodies).
double kineticEnergy(const EquationOfMotion& eom, const Vector6& v);
//! Potential energy of the strut springs, Σ ½ k (ℓ − ℓ0)², and of gravity on every body [J] (zero of gravity
//! at B's origin), with `eom` evaluated at `x`.
double potentialEnergy(const Design& design, const BodyPose& x, const EquationOfMotion& eom,
                       const Vector6& home_lengths);

//! Pose after rotating by the small rotation vector δθ (in B) and translating by δt: R' = exp([δθ]×) R,
//! t' = t + δt, with δ = [δt; δθ] [m; rad] — the coordinates in which v is the time derivative.
BodyPose perturbed(const BodyPose& x, const Vector6& delta);

} // namespace stewart::dynamics
