#pragma once
//! Plate checks of a material (docs/catalogue.md "Plates"): the first bending frequency of a thin, uniform,
//! isotropic circular plate and the leg-length error of a temperature change.
//!
//! Bending, after Harris, *Shock and Vibration Handbook*, as tabulated by Engineers Edge ("Thin Flat Plates
//! of Uniform Thickness Natural Frequency Equations"):
//!     ω_1 = B √( E t² / (ρ a⁴ (1 − ν²)) ),  f_1 = ω_1 / 2π,  a = 2R the plate's diameter,
//! B = 6.09 (free edge), 5.90 (simply supported edge), 11.84 (clamped edge), 4.35 (clamped at the centre);
//! ±3 % figures (the free and simply supported B depend on ν). The same law as Irvine's
//! f = λ²/(2π R²) √(D/(ρ t)), D = E t³/(12 (1 − ν²)), with λ² = B √12 / 4.
//!
//! Thermal expansion: a plate whose temperature changes by ΔT scales its joint positions by (1 + α ΔT), so to
//! first order the legs change by δℓ_i = n_i · (α_p ΔT R a_i − α_b ΔT b_i) (leg vector L_i = R a_i + t −
//! b_i).
//!
//! Its pose error: the legs are held at the lengths ℓ_i their sensors read. If the legs (struts and sensors)
//! expand too, with α_ℓ, the same reading is a joint-to-joint length ℓ_i (1 + α_ℓ ΔT). The expanded design
//! needs ℓ_i + δℓ_i at the pose, so to first order the platform moves by
//!     δx = [δt; δφ] = J⁻¹ (α_ℓ ΔT ℓ − δℓ)
//! with J of docs/conventions.md (ℓ̇ = J [ṫ; ω]): δt [m] in B, δφ [rad] a small rotation vector in B. With one
//! α for the plates and the legs the whole platform scales about B's origin: δt = α ΔT t, δφ = 0.
#include "stewart/model/design.h"
#include "stewart/support/enum_names.h"

#include <optional>

namespace stewart::catalogue {

//! How the plate's edge is held (the table's mode-1 coefficients B).
enum class PlateEdge { Free, SimplySupported, Clamped, ClampedAtCentre };
inline constexpr EnumName<PlateEdge> kPlateEdgeNames[]{{PlateEdge::Free, "free"},
                                                       {PlateEdge::SimplySupported, "simply_supported"},
                                                       {PlateEdge::Clamped, "clamped"},
                                                       {PlateEdge::ClampedAtCentre, "clamped_at_centre"}};
constexpr std::span<const EnumName<PlateEdge>> enumNames(PlateEdge) {
    return kPlateEdgeNames;
}

//! B of the first mode for `edge` [unitless].
double bendingCoefficient(PlateEdge edge);

//! f_1 of a circular plate of radius R [m] and thickness t [m], Young's modulus E [Pa], density ρ [kg/m³] and
//! Poisson's ratio ν [unitless] (the formula above) [Hz].
double plateBendingFrequency(double radius, double thickness, double youngs_modulus, double density,
                             double poissons_ratio, PlateEdge edge);

//! δℓ_i for expansion coefficients α_p (platform) and α_b (base) [1/K] and a temperature change ΔT [K] at
//! `pose` [m].
Vector6 thermalLegLengthErrors(const Design& design, const Pose& pose, double platform_cte, double base_cte,
                               double temperature_change);

//! max_i |δℓ_i| (thermalLegLengthErrors) [m].
double thermalLegLengthError(const Design& design, const Pose& pose, double platform_cte, double base_cte,
                             double temperature_change);

//! The platform's pose error of a uniform temperature change (the header comment).
struct ThermalPoseError {
    Vector6 leg_errors = Vector6::Zero(); //!< δℓ_i, the plates' part [m]
    Vector6 delta = Vector6::Zero();      //!< δx = [δt; δφ] [m, rad], in B
    double translation = 0.0;             //!< |δt| [m]
    double rotation = 0.0;                //!< |δφ| [rad]
};

//! δx for α_p, α_b, α_ℓ (legs) [1/K] and ΔT [K] at `pose`; nullopt where J is singular.
std::optional<ThermalPoseError> thermalPoseError(const Design& design, const Pose& pose, double platform_cte,
                                                 double base_cte, double leg_cte, double temperature_change);

} // namespace stewart::catalogue
