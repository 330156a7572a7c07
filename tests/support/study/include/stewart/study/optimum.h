#pragma once
//! Numerical optimisation of the symmetric geometry (NLopt).

#include "stewart/model/design.h"

namespace stewart::study {

//! Result of maximising |det J'| at the home pose over r_b and α_a + α_b, with r_a and z fixed.
struct DetOptimum {
    double base_radius = 0.0;           //!< r_b at the maximum [m]
    double half_angle_sum = 0.0;        //!< α_a + α_b at the maximum [rad]
    double det_weighted_jacobian = 0.0; //!< |det J'| there [unitless]
    int evaluations = 0;                //!< objective evaluations used
};

//! Maximise |det J'| of the symmetric platform over r_b ∈ (0, 10 r_a] and α_a + α_b ∈ (−π/3, π/3), computing
//! det J' numerically from the joints (not from the study's closed form). α_a is held at half the sum.
//! platform_radius r_a, height z, weighting_length w [m]; relative tolerance on the arguments [unitless].
DetOptimum maximiseDetWeightedJacobian(double platform_radius, double height, double weighting_length,
                                       double tolerance = 1e-12);

} // namespace stewart::study
