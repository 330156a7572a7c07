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

//! `value` of `figure` on pose axis `axis` (0..5) for people; what the core says when there is none ("not
//! settled").
std::string figure(const control::SimulationSummary& s, SimulationFigure figure, std::optional<double> value,
                   UnitSystem units, int axis = 0) {
    if (const std::string_view absent = control::absentFigureText(s, figure); !value && !absent.empty())
        return std::string(absent);
    return human(value, control::figureDimension(figure, axis), units);
}

} // namespace

void printSummary(std::ostream& out, const control::SimulationSummary& s, UnitSystem units) {
    const int k = s.axis;
    out << "axis:                 " << kPoseCoordinateNames[static_cast<size_t>(k)] << "\n";
    for (SimulationFigure f :
         {SimulationFigure::RiseTime, SimulationFigure::SettlingTime, SimulationFigure::Overshoot})
        out << label(f)
            << figure(s, f,
                      f == SimulationFigure::RiseTime       ? s.rise_time
                      : f == SimulationFigure::SettlingTime ? s.settling_time
                                                            : s.overshoot,
                      units)
            << "\n";
    out << label(SimulationFigure::SteadyStateError)
        << figure(s, SimulationFigure::SteadyStateError, s.steady_state_error, units, k) << "\n";
    out << label(SimulationFigure::RmsTrackingError);
    for (int a = 0; a < 6; ++a)
        out << kPoseCoordinateNames[static_cast<size_t>(a)] << " "
            << figure(s, SimulationFigure::RmsTrackingError, s.rms_tracking_error[a], units, a)
            << (a < 5 ? ", " : "\n");
    out << label(SimulationFigure::RmsLegLengthError)
        << figure(s, SimulationFigure::RmsLegLengthError, s.rms_leg_length_error, units) << "\n";
    out << label(SimulationFigure::PeakActuatorForce)
        << figure(s, SimulationFigure::PeakActuatorForce, s.peak_actuator_force, units) << " of "
        << figure(s, SimulationFigure::ForceMax, s.force_max, units)
        << (s.saturated_samples > 0 ? " (saturated in " + std::to_string(s.saturated_samples) + " samples)"
                                    : "")
        << "\n";
    out << label(SimulationFigure::PeakStroke)
        << figure(s, SimulationFigure::PeakStroke, s.peak_stroke, units) << "\n";
}

} // namespace stewart::cli
