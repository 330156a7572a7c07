#include "stewart/widgets/dynamics/dynamics_summary.h"

#include "stewart/widgets/dynamics/dynamics_reference_form.h"
#include "stewart/widgets/panels/format.h"

#include "stewart/control/simulation.h"
#include "stewart/support/units.h"

#include <QCoreApplication>
#include <QStringList>

#include <limits>
#include <optional>

namespace stewart::widgets {

namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("stewart::widgets::DynamicsPanel", text);
}

QString verdict(bool pass) {
    return pass ? QStringLiteral("<b style='color:#1b7a2f'>PASS</b>")
                : QStringLiteral("<b style='color:#b3261e'>FAIL</b>");
}

using control::SimulationFigure;

//! A figure's phrase from the core's table ("rise time (10-90 %)").
QString phrase(SimulationFigure figure) {
    return toQString(control::simulationFigureSpec(figure).phrase);
}

//! A figure's SI value in its dimension's unit under `system` (on `axis` for a per-axis figure).
QString figureText(SimulationFigure figure, double si, UnitSystem system, int axis = 0) {
    const Dimension dimension = control::figureDimension(figure, axis);
    const DisplayUnit unit = displayUnit(dimension, system, unitSpec(dimension).decimals);
    return formatQuantity(si, unit);
}

QString bandwidthLine(const DynamicsRun& r, UnitSystem system) {
    const DisplayUnit hertz = displayUnit(Dimension::Frequency, system, 1);
    const double top = control::kDefaultResponseRange.to;
    double lowest = std::numeric_limits<double>::infinity();
    int lowestAxis = 0;
    for (int k = 0; k < 6; ++k) {
        const double b = r.response->bandwidth[static_cast<std::size_t>(k)].value_or(top);
        if (b < lowest) {
            lowest = b;
            lowestAxis = k;
        }
    }
    const bool beyond = !r.response->bandwidth[static_cast<std::size_t>(lowestAxis)].has_value();
    return tr("Bandwidth (−3 dB, linear model): lowest %1 on %2, required %3: %4")
        .arg(beyond ? tr("above %1").arg(formatQuantity(top, hertz)) : formatQuantity(lowest, hertz),
             toQString(kPoseCoordinates[static_cast<std::size_t>(lowestAxis)].name),
             formatQuantity(r.bandwidth_requirement, hertz),
             verdict(r.response->meets_bandwidth_requirement));
}

QString stepLine(const control::SimulationSummary& m, UnitSystem system) {
    QStringList step;
    const auto add = [&](SimulationFigure figure, const std::optional<double>& value) {
        if (value)
            step << QStringLiteral("%1 %2").arg(phrase(figure), figureText(figure, *value, system, m.axis));
        else if (const std::string_view absent = control::absentFigureText(m, figure); !absent.empty())
            step << QStringLiteral("%1 %2").arg(phrase(figure), toQString(absent)); // "not settled"
    };
    add(SimulationFigure::RiseTime, m.rise_time);
    add(SimulationFigure::SettlingTime, m.settling_time);
    add(SimulationFigure::Overshoot, m.overshoot);
    add(SimulationFigure::SteadyStateError, m.steady_state_error);
    step << tr("%1 on %2: %3")
                .arg(phrase(SimulationFigure::RmsTrackingError),
                     toQString(kPoseCoordinates[static_cast<std::size_t>(m.axis)].name),
                     figureText(SimulationFigure::RmsTrackingError, m.rms_tracking_error[m.axis], system,
                                m.axis));
    add(SimulationFigure::PeakStroke, m.peak_stroke);
    return step.join(QStringLiteral("; "));
}

void simulationLines(QStringList& lines, const control::SimulationResult& s, UnitSystem system) {
    const control::SimulationSummary& m = s.summary;
    const bool completed = s.status == control::SimulationStatus::Completed;
    const DisplayUnit step = displayUnit(Dimension::ShortDuration, system, 3);
    lines << tr("Run: %1 at t = %2 (integration step %3 %4)%5")
                 .arg(toQString(enumName(s.status)), formatQuantity(s.stop_time, dynamicsTimeUnit()),
                      QString::number(s.integration_step * step.scale, 'g', 3), step.symbol,
                      s.message.empty() || completed
                          ? QString()
                          : QStringLiteral(": ") + toQString(s.message).toHtmlEscaped());
    lines << tr("Peak actuator force %1 of %2 (struts.force_max), %3 saturated samples: %4")
                 .arg(figureText(SimulationFigure::PeakActuatorForce, m.peak_actuator_force, system),
                      figureText(SimulationFigure::ForceMax, m.force_max, system),
                      QString::number(m.saturated_samples),
                      verdict(m.peak_actuator_force <= m.force_max && completed));
    lines << stepLine(m, system);
}

} // namespace

QString dynamicsSummaryHtml(const DynamicsRun* run, bool stale, const QString& tuneNote, UnitSystem system) {
    QStringList lines;
    if (stale)
        lines << tr("<b>Stale:</b> the design changed after this run. Run again to update the results.");
    if (run != nullptr) {
        for (const Problem& problem : run->problems)
            lines << tr("Not computed: %1").arg(toQString(formatProblem(problem)).toHtmlEscaped());
        if (run->response)
            lines << bandwidthLine(*run, system);
        if (run->simulation)
            simulationLines(lines, *run->simulation, system);
    }
    if (!tuneNote.isEmpty())
        lines << tuneNote.toHtmlEscaped();
    if (lines.isEmpty())
        lines << tr("Run a simulation to see whether the design meets its requirements.");
    return lines.join(QStringLiteral("<br>"));
}

} // namespace stewart::widgets
