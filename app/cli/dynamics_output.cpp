#include "dynamics_output.h"

#include "command.h"
#include "output.h"

#include <algorithm>
#include <ostream>

namespace stewart::cli {

std::optional<dynamics::LinearModel> linearModelAt(const Invocation& in, const Pose& pose) {
    try {
        return dynamics::linearise(in.file.design, pose);
    } catch (const StewartError& e) {
        in.err << in.design_path << ": --pose: " << e.what() << "\n";
        return std::nullopt;
    }
}

namespace {

using control::SimulationFigure;

//! "rise time (10-90 %):  ": a figure's phrase and a colon, padded so the values line up.
std::string label(SimulationFigure figure) {
    std::string text(control::simulationFigureSpec(figure).phrase);
    text += ":";
    // The phrases are ASCII: their byte count is their width.
    text.resize(std::max<size_t>(text.size() + 1, 22), ' ');
    return text;
}

//! `value` of `figure` on pose axis `axis` (0..5) for people.
std::string figure(SimulationFigure figure, std::optional<double> value, UnitSystem units, int axis = 0) {
    return human(value, control::figureDimension(figure, axis), units);
}

} // namespace

void printSummary(std::ostream& out, const control::SimulationSummary& s, UnitSystem units) {
    const int k = s.axis;
    out << "axis:                 " << kPoseCoordinateNames[static_cast<size_t>(k)] << "\n";
    for (SimulationFigure f :
         {SimulationFigure::RiseTime, SimulationFigure::SettlingTime, SimulationFigure::Overshoot})
        out << label(f)
            << figure(f,
                      f == SimulationFigure::RiseTime       ? s.rise_time
                      : f == SimulationFigure::SettlingTime ? s.settling_time
                                                            : s.overshoot,
                      units)
            << "\n";
    out << label(SimulationFigure::SteadyStateError)
        << figure(SimulationFigure::SteadyStateError, s.steady_state_error, units, k) << "\n";
    out << label(SimulationFigure::RmsTrackingError);
    for (int a = 0; a < 6; ++a)
        out << kPoseCoordinateNames[static_cast<size_t>(a)] << " "
            << figure(SimulationFigure::RmsTrackingError, s.rms_tracking_error[a], units, a)
            << (a < 5 ? ", " : "\n");
    out << label(SimulationFigure::RmsLegLengthError)
        << figure(SimulationFigure::RmsLegLengthError, s.rms_leg_length_error, units) << "\n";
    out << label(SimulationFigure::PeakActuatorForce)
        << figure(SimulationFigure::PeakActuatorForce, s.peak_actuator_force, units) << " of "
        << figure(SimulationFigure::ForceMax, s.force_max, units)
        << (s.saturated_samples > 0 ? " (saturated in " + std::to_string(s.saturated_samples) + " samples)"
                                    : "")
        << "\n";
    out << label(SimulationFigure::PeakStroke) << figure(SimulationFigure::PeakStroke, s.peak_stroke, units)
        << "\n";
}

} // namespace stewart::cli
