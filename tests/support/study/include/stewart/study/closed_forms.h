#pragma once
//! The design study's closed forms, kept as independent cross-checks of the numerical code
//! (docs/design-study-notes.md says where they hold and where the study is wrong).

#include "stewart/support/types.h"

#include <Eigen/Core>

namespace stewart::study {

//! The study's |det J'| of the symmetric platform at its home pose:
//!   27 r_a³ r_b³ z³ [3 cos(α_a+α_b+π/6) − sin 3(α_a+α_b)] / (2 w³ [r_a² + r_b² + z² − 2 r_a r_b
//!   sin(α_a+α_b+π/6)]³)
//! r_a, r_b, z, w [m]; half_angle_sum = α_a + α_b [rad]. Result [unitless].
double detWeightedJacobian(double platform_radius, double base_radius, double half_angle_sum, double height,
                           double weighting_length);

//! The study's optimum at r_a = 1 for a height z (in units of r_a).
struct Optimum {
    double base_radius = 0.0;    //!< r_b = √(1 + z²) [in units of r_a]
    double half_angle_sum = 0.0; //!< α_a + α_b [rad]
};

//! The study's statement: α_a + α_b = ±arccos[(1 + √3 z) / (2√(1 + z²))], + for z > √3, − for z < √3.
Optimum optimumAsStated(double height);
//! The optimum that holds (NLopt confirms it): α_a + α_b = π/3 − arctan z, r_b = √(1 + z²). Its magnitude
//! is the study's arccos, but the branch is the opposite: + for z < √3, − for z > √3
//! (docs/design-study-notes.md).
Optimum optimum(double height);

//! The study's pseudoinverse of the first three rows of Jᵀ at its optimum (6×3, unitless), as printed.
Eigen::Matrix<double, 6, 3> forcePseudoinverseAsPrinted();
//! The study's pseudoinverse of the last three rows of Jᵀ at its optimum (6×3) [1/m], as printed.
Eigen::Matrix<double, 6, 3> torquePseudoinverseAsPrinted(double platform_radius);

//! (2 + √3) / (3√2) ≈ 0.8797: the study's largest row sum of |entries| in both matrices [unitless].
double peakRowSum();

} // namespace stewart::study
