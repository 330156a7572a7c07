#pragma once
//! The simulated run: the nonlinear equation of motion (stewart/dynamics) under the leg controller
//! (control/pid.h), following a reference (control/reference.h). docs/dynamics.md gives the model.
//!
//! State: t, the orientation as a unit quaternion (no Euler-angle singularity), the twist v = [ṫ; ω], the
//! actual actuator forces (first-order lag when struts.actuator_bandwidth is set) and, for analog control,
//! the integrators and derivative filters. Integrated by Boost.Odeint's classical Runge–Kutta 4 with a fixed
//! step that divides the control period and resolves the fastest time constant of the linearised loop
//! (|λ| h ≤ 1; analog: the largest such step dividing 100 µs); the step never depends on the output rate.
//! Output samples are taken at control samples (analog: at integration steps), the first at or after each
//! output time.
//!
//! A GUI runs it on a worker thread: `progress` is called about 100 times, `cancel` polled at every control
//! sample; the results are plain data.

#include "stewart/control/reference.h"
#include "stewart/support/enum_names.h"
#include "stewart/support/units.h"

#include <atomic>
#include <cstdint>
#include <functional>

namespace stewart::control {

struct SimulationOptions {
    double duration = 0.05;                    //!< simulated time [s]
    double output_rate = 10000;                //!< output samples per second [Hz]
    std::uint64_t seed = 1;                    //!< sensor noise seed (same seed, same run)
    std::function<void(double)> progress;      //!< fraction done 0..1, ~100 calls; may be empty
    const std::atomic<bool>* cancel = nullptr; //!< set to stop the run (status Cancelled); may be null
};

enum class SimulationStatus { Completed, Diverged, LeftWorkspace, Cancelled };
inline constexpr EnumName<SimulationStatus> kSimulationStatusNames[]{
    {SimulationStatus::Completed, "completed"},
    {SimulationStatus::Diverged, "diverged"},
    {SimulationStatus::LeftWorkspace, "left_workspace"},
    {SimulationStatus::Cancelled, "cancelled"}};
constexpr std::span<const EnumName<SimulationStatus>> enumNames(SimulationStatus) {
    return kSimulationStatusNames;
}

struct SimulationSample {
    double time = 0;                             //!< [s]
    Pose pose;                                   //!< q [m, rad]
    Pose pose_reference;                         //!< q_ref [m, rad]
    Vector6 twist = Vector6::Zero();             //!< v [m/s; rad/s]
    Vector6 leg_lengths = Vector6::Zero();       //!< ℓ [m]
    Vector6 leg_length_errors = Vector6::Zero(); //!< ℓ_ref − ℓ (true lengths) [m]
    Vector6 actuator_forces = Vector6::Zero();   //!< f, as applied to the struts [N]
    std::array<bool, 6> saturated{};             //!< the command of leg i was clipped at ±force_max
};

//! The figures of a run, on the reference's main axis where a figure needs one axis. A figure that does not
//! exist (a rise time without a step, a settling time never reached) is nullopt.
struct SimulationSummary {
    int axis = 2;                    //!< the reference's main axis, 0..5 (x y z rx ry rz)
    std::optional<double> rise_time; //!< step: 10 % to 90 % of the step [s]
    //! step: over the last 10 % of the run (the samples the steady-state error averages) the main axis stays
    //! within 2 % of the step of its final value, and at the rate it moves there it would stay within that
    //! band over a run as long again; nullopt without a step. When false the run ended still rising or
    //! ringing: there is no settling time or steady-state error, and the faces say "not settled"
    //! (absentFigureText).
    std::optional<bool> settled;
    //! step, settled: from the step until it stays within 2 % of the step [s]; nullopt also when it
    //! settled farther from it
    std::optional<double> settling_time;
    std::optional<double> overshoot; //!< step: (peak − step)/step [unitless]
    //! step, settled: step − mean over the last 10 % of the run [m or rad]
    std::optional<double> steady_state_error;
    Vector6 rms_tracking_error = Vector6::Zero(); //!< RMS of q − q_ref per axis [m, rad]
    double rms_leg_length_error = 0;              //!< RMS over legs and samples of ℓ_ref − ℓ [m]
    double peak_actuator_force = 0;               //!< max |f| [N]
    double force_max = 0;                         //!< struts.force_max [N]
    int saturated_samples = 0;                    //!< output samples with a clipped leg
    double peak_stroke = 0;                       //!< max |ℓ − ℓ0| [m]
};

//! The figures of a SimulationSummary as people read them, in display order.
enum class SimulationFigure {
    RiseTime,
    SettlingTime,
    Overshoot,
    SteadyStateError,
    RmsTrackingError,
    RmsLegLengthError,
    PeakActuatorForce,
    ForceMax,
    PeakStroke,
};
inline constexpr EnumName<SimulationFigure> kSimulationFigureNames[]{
    {SimulationFigure::RiseTime, "rise_time"},
    {SimulationFigure::SettlingTime, "settling_time"},
    {SimulationFigure::Overshoot, "overshoot"},
    {SimulationFigure::SteadyStateError, "steady_state_error"},
    {SimulationFigure::RmsTrackingError, "rms_tracking_error"},
    {SimulationFigure::RmsLegLengthError, "rms_leg_length_error"},
    {SimulationFigure::PeakActuatorForce, "peak_actuator_force"},
    {SimulationFigure::ForceMax, "force_max"},
    {SimulationFigure::PeakStroke, "peak_stroke"},
};
constexpr std::span<const EnumName<SimulationFigure>> enumNames(SimulationFigure) {
    return kSimulationFigureNames;
}

//! What a simulation figure means, for every face (`stewart-cli simulate`, the report, the GUI's plots).
struct SimulationFigureSpec {
    SimulationFigure figure;
    std::string_view name;        //!< as kSimulationFigureNames (the `--json` key of the summary)
    std::string_view phrase;      //!< lower case, for a summary line: "rise time (10-90 %)"
    Dimension dimension;          //!< of its SI value; for a per-axis figure, of the x y z axes
    bool per_axis;                //!< its dimension follows the axis: axisDimension(dimension, axis)
    std::string_view description; //!< how it is computed
    Sense sense;                  //!< which way is better
};

//! Every simulation figure, one row each in SimulationFigure order (core/src/control/simulation.cpp).
extern const std::array<SimulationFigureSpec, std::size(kSimulationFigureNames)> kSimulationFigures;
//! The row of `figure`.
const SimulationFigureSpec& simulationFigureSpec(SimulationFigure figure);
//! The dimension of a per-axis figure on `axis` (0..5, x y z rx ry rz): `linear` for x y z, its angular
//! counterpart (Length: Angle, SmallLength: SmallAngle) for rx ry rz.
Dimension axisDimension(Dimension linear, int axis);
//! The dimension of `figure` on pose axis `axis` (0..5; ignored unless the figure is per axis).
Dimension figureDimension(SimulationFigure figure, int axis = 0);
//! What every face prints instead of `figure` when `summary` has no value for it: "not settled" for the
//! settling time and the steady-state error of a step the run did not settle on (summary.settled false),
//! "not within 2 %" for the settling time of a run that settled farther from the step, "not reached" for
//! the rise time of a step that never reached 90 %; empty otherwise (the face's "n/a": no step, or a figure
//! that always has a value).
std::string_view absentFigureText(const SimulationSummary& summary, SimulationFigure figure);

struct SimulationResult {
    SimulationStatus status = SimulationStatus::Completed;
    std::string message;         //!< for people; for Diverged/LeftWorkspace: time and quantity
    double stop_time = 0;        //!< the last simulated time [s]
    double integration_step = 0; //!< the Runge–Kutta step used [s]
    std::vector<SimulationSample> samples;
    SimulationSummary summary;
};

//! Simulate `design` following `reference` from rest at reference.start. Problems (before any step): invalid
//! options, a reference leaving the workspace (naming the time and the limit), a linearised closed loop that
//! is unstable (naming the gains).
Result<SimulationResult> simulate(const Design& design, const Reference& reference,
                                  const SimulationOptions& options);

} // namespace stewart::control
