#include "stewart/control/trajectory_csv.h"

#include "stewart/model/pose.h"
#include "stewart/support/number_text.h"

namespace stewart::control {

std::string simulationCsv(const SimulationResult& run) {
    std::string out = "time";
    for (const char* group : {"", "ref_"})
        for (auto n : kPoseCoordinateNames)
            out.append(",").append(group).append(n);
    for (const char* group : {"leg_length_", "leg_length_error_", "actuator_force_", "saturated_"})
        for (int i = 1; i <= 6; ++i)
            out.append(",").append(group).append(std::to_string(i));
    out += '\n';
    // About 40 numbers of up to 24 characters a row.
    out.reserve(out.size() + run.samples.size() * 600);
    auto number = [&out](double value) {
        out += ',';
        appendNumber(out, value);
    };
    for (const SimulationSample& s : run.samples) {
        appendNumber(out, s.time);
        for (int k = 0; k < 6; ++k)
            number(s.pose[k]);
        for (int k = 0; k < 6; ++k)
            number(s.pose_reference[k]);
        for (const Vector6* v : {&s.leg_lengths, &s.leg_length_errors, &s.actuator_forces})
            for (int i = 0; i < 6; ++i)
                number((*v)[i]);
        for (bool b : s.saturated)
            out += b ? ",1" : ",0";
        out += '\n';
    }
    return out;
}

} // namespace stewart::control
