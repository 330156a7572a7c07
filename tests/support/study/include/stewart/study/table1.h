#pragma once
//! The study's Table 1 platform (section 1.1): r_a, r_b, height and peak actuator force derived from the
//! payload and the requirements alone, at the study's optimum z = √3 where α_a + α_b = 0.

#include "stewart/model/design.h"

namespace stewart::study {

//! The study's Table 1 platform derived from the requirements alone.
struct StudyPlatform {
    double platform_radius =
        0.0;                  //!< r_a that meets the torque requirement with the force-sized actuators [m]
    double base_radius = 0.0; //!< r_b = r_a √(1 + z²) at z = √3 [m]
    double home_height = 0.0; //!< z r_a with z = √3, where the optimum has α_a + α_b = 0 [m]
    double actuator_force_peak = 0.0; //!< (2 + √3)/(3√2) times the net force peak [N]
};
//! Table 1's r_a, r_b, height and peak actuator force from the payload and requirements (box model).
StudyPlatform studyPlatform(const Payload& payload, const Requirements& requirements);

} // namespace stewart::study
