#include "stewart/study/table1.h"

#include "stewart/statics/sizing.h"
#include "stewart/study/closed_forms.h"

#include <cmath>

namespace stewart::study {

StudyPlatform studyPlatform(const Payload& payload, const Requirements& requirements) {
    const WrenchRequirement w = wrenchRequirement(payload, requirements);
    StudyPlatform s;
    const double row_sum = study::peakRowSum();
    s.actuator_force_peak = row_sum * w.net_force_peak;
    // Torque: F = row_sum N / r_a must not exceed the force-sized actuator: r_a = N / F_net.
    s.platform_radius = w.torque_to_force_ratio;
    const double z = std::sqrt(3.0);
    s.base_radius = s.platform_radius * std::sqrt(1.0 + z * z);
    s.home_height = s.platform_radius * z;
    return s;
}

} // namespace stewart::study
