// Dynamics: the open-loop modes, the closed-loop poles, the step response and the Bode plots, and the
// bandwidth against requirements.bandwidth (dynamics/modes.h, control/).
#include "stewart/control/closed_loop.h"
#include "stewart/control/simulation.h"
#include "stewart/model/pose.h"
#include "stewart/report/format.h"
#include "stewart/report/plot.h"
#include "stewart/report/sections.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace stewart::report {
namespace {

constexpr Colour kAxisColours[6]{{31, 119, 180}, {255, 127, 14},  {44, 160, 44},
                                 {214, 39, 40},  {148, 103, 189}, {140, 86, 75}};

//! The step's duration [s]: as asked, or six time constants 1/(2π f) of the slowest closed-loop pole.
double stepDuration(const ReportOptions& o, const std::vector<control::Pole>& poles) {
    if (o.step_duration > 0)
        return o.step_duration;
    double slowest = std::numeric_limits<double>::infinity();
    for (const auto& p : poles)
        if (p.frequency > 0)
            slowest = std::min(slowest, p.frequency);
    return std::isfinite(slowest) ? std::clamp(6.0 / (2 * std::numbers::pi * slowest), 5e-3, 0.5) : 0.05;
}

Block stepBlock(const Design& design, const ReportOptions& o, double duration) {
    control::Reference reference;
    reference.start = design.homePose();
    reference.axis = 2;
    reference.amplitude = o.step_amplitude;
    control::SimulationOptions simulation;
    simulation.duration = duration;
    simulation.output_rate = 1000 / duration; // 1000 points
    const auto run = control::simulate(design, reference, simulation);
    if (!run.ok())
        return Paragraph{"The step response cannot be simulated: " + run.problems.front().message};
    const auto& r = *run.value;
    PlotSeries z{.label = "z − h", .colour = kAxisColours[2]};
    PlotSeries ref{.label = "reference", .colour = {120, 120, 120}};
    // The plot in the engineering units of the unit table, as every figure of the report.
    const UnitSpec& time = unitSpec(Dimension::Duration);
    const UnitSpec& step = unitSpec(Dimension::SmallLength);
    for (const auto& s : r.samples) {
        z.x.push_back(s.time * time.scale);
        z.y.push_back((s.pose.z - design.home_height) * step.scale);
        ref.x.push_back(s.time * time.scale);
        ref.y.push_back((s.pose_reference.z - design.home_height) * step.scale);
    }
    LinePlot plot{.x_label = "time [" + std::string(time.engineering_unit) + "]",
                  .y_label = "z − h [" + std::string(step.engineering_unit) + "]",
                  .series = {ref, z}};
    using control::SimulationFigure;
    const auto figure = [&r](SimulationFigure f, std::optional<double> value, int digits) {
        const control::SimulationFigureSpec& spec = control::simulationFigureSpec(f);
        const std::string_view absent = control::absentFigureText(r.summary, f); // "not settled"
        return std::string(spec.phrase) + " " +
               (!value && !absent.empty()
                    ? std::string(absent)
                    : quantity(value, control::figureDimension(f, r.summary.axis), digits));
    };
    std::string caption = "Step of " + quantity(o.step_amplitude, Dimension::SmallLength) +
                          " on z from home, simulated for " + quantity(duration, Dimension::Duration, 3) +
                          " (" + std::string(enumName(r.status)) +
                          "): " + figure(SimulationFigure::RiseTime, r.summary.rise_time, 6) + ", " +
                          figure(SimulationFigure::Overshoot, r.summary.overshoot, 3) + ", " +
                          figure(SimulationFigure::SettlingTime, r.summary.settling_time, 4) + ", " +
                          figure(SimulationFigure::SteadyStateError, r.summary.steady_state_error, 3) + ", " +
                          figure(SimulationFigure::PeakActuatorForce, r.summary.peak_actuator_force, 4) + ".";
    return linePlotFigure(plot, 440, 260, caption);
}

} // namespace

Section dynamicsSection(const ReportInput& input) {
    const Design& design = input.design;
    Section section;
    const control::ClosedLoop loop = control::closedLoopAtHome(design, input.options.response_points);
    if (!loop.model) {
        section.blocks.push_back(Paragraph{"The dynamics cannot be computed: " + loop.why + "."});
        return section;
    }
    const dynamics::Modes modes = dynamics::naturalModes(*loop.model);
    Table m{.header = {"mode", "frequency", "damping ratio", "largest component"},
            .caption = "Open-loop modes at home (the struts' springs and dampers, no control)"};
    for (int k = 0; k < 6; ++k) {
        int largest = 0;
        modes.shapes.col(k).cwiseAbs().maxCoeff(&largest);
        m.rows.push_back({textCell(std::to_string(k + 1)),
                          numberCell(modes.frequencies[k], Dimension::Frequency),
                          numberCell(modes.damping_ratios[k], Dimension::Dimensionless, 4),
                          textCell(std::string(kPoseCoordinates[static_cast<size_t>(largest)].name))});
    }
    section.blocks.push_back(std::move(m));
    if (!loop.response) {
        section.blocks.push_back(Paragraph{"No closed-loop response: " + loop.why + "."});
        return section;
    }
    Table poles{.header = {"pole", "frequency", "damping ratio"},
                .caption = "Closed-loop poles (one per complex pair), lowest 8 by frequency"};
    for (size_t k = 0; k < std::min<size_t>(8, loop.poles.size()); ++k)
        poles.rows.push_back({textCell(std::to_string(k + 1)),
                              numberCell(loop.poles[k].frequency, Dimension::Frequency),
                              numberCell(loop.poles[k].damping_ratio, Dimension::Dimensionless, 4)});
    section.blocks.push_back(std::move(poles));
    section.blocks.push_back(stepBlock(design, input.options, stepDuration(input.options, loop.poles)));

    const auto& r = *loop.response;
    LinePlot magnitude{.x_label = "frequency [Hz]",
                       .y_label = "|T_kk| [dB]",
                       .log_x = true,
                       .y_markers = {-3.0},
                       .x_markers = {design.requirements.bandwidth}};
    const UnitSpec& angle = unitSpec(Dimension::Angle);
    LinePlot phase{.x_label = "frequency [Hz]",
                   .y_label = "arg T_kk [" + std::string(angle.engineering_unit) + "]",
                   .log_x = true};
    for (int a = 0; a < 6; ++a) {
        PlotSeries mag{.label = std::string(kPoseCoordinates[static_cast<size_t>(a)].name),
                       .colour = kAxisColours[a]};
        PlotSeries ph = mag;
        for (size_t i = 0; i < r.frequency.size(); ++i) {
            mag.x.push_back(r.frequency[i]);
            mag.y.push_back(20 * std::log10(r.magnitude[i][a]));
            ph.x.push_back(r.frequency[i]);
            ph.y.push_back(r.phase[i][a] * angle.scale);
        }
        magnitude.series.push_back(std::move(mag));
        phase.series.push_back(std::move(ph));
    }
    const std::string points = std::to_string(r.frequency.size()) + " frequencies from " +
                               formatNumber(control::kDefaultResponseRange.from) + " Hz to " +
                               formatNumber(control::kDefaultResponseRange.to) + " Hz";
    section.blocks.push_back(linePlotFigure(magnitude, 440, 260,
                                            "Bode magnitude of reference → pose, each axis (" + points +
                                                "); dashed: −3 dB and the required bandwidth."));
    section.blocks.push_back(linePlotFigure(phase, 440, 220, "Bode phase of reference → pose, each axis."));
    Table bw{.header = {"axis", "−3 dB bandwidth", "required", "verdict"},
             .caption = "Bandwidth of the linearised closed loop against requirements.bandwidth"};
    for (int a = 0; a < 6; ++a) {
        const auto& b = r.bandwidth[static_cast<size_t>(a)];
        const bool pass =
            !b || *b >= design.requirements.bandwidth; // none in range: above kDefaultResponseRange.to
        bw.rows.push_back({textCell(std::string(kPoseCoordinates[static_cast<size_t>(a)].name)),
                           b ? numberCell(*b, Dimension::Frequency, 5)
                             : textCell("> " + formatNumber(control::kDefaultResponseRange.to) + " Hz"),
                           numberCell(design.requirements.bandwidth, Dimension::Frequency),
                           verdictCell(pass)});
    }
    section.blocks.push_back(std::move(bw));
    return section;
}

} // namespace stewart::report
