#include "stewart/widgets/dynamics/dynamics_summary.h"

#include "stewart/widgets/dynamics/dynamics_reference_form.h"
#include "stewart/widgets/panels/format.h"

#include <QCoreApplication>
#include <QStringList>

#include <limits>

namespace stewart::widgets {

namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("stewart::widgets::DynamicsPanel", text);
}

QString verdict(bool pass) {
    return pass ? QStringLiteral("<b style='color:#1b7a2f'>PASS</b>")
                : QStringLiteral("<b style='color:#b3261e'>FAIL</b>");
}

const DisplayUnit kHertz{QStringLiteral("Hz"), 1.0, 1};
const DisplayUnit kNewtons{QStringLiteral("N"), 1.0, 2};

QString bandwidthLine(const DynamicsRun& r) {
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
        .arg(beyond ? tr("above %1").arg(formatQuantity(top, kHertz)) : formatQuantity(lowest, kHertz),
             toQString(kPoseCoordinates[static_cast<std::size_t>(lowestAxis)].name),
             formatQuantity(r.bandwidth_requirement, kHertz),
             verdict(r.response->meets_bandwidth_requirement));
}

QString stepLine(const control::SimulationSummary& m, UnitSystem system) {
    const DisplayUnit unit = dynamicsAxisUnit(m.axis, system);
    const DisplayUnit ms = dynamicsTimeUnit();
    QStringList step;
    if (m.rise_time)
        step << tr("rise time %1").arg(formatQuantity(*m.rise_time, ms));
    if (m.settling_time)
        step << tr("settling time (2 %) %1").arg(formatQuantity(*m.settling_time, ms));
    if (m.overshoot)
        step << tr("overshoot %1 %").arg(QString::number(100.0 * *m.overshoot, 'f', 1));
    if (m.steady_state_error)
        step << tr("steady-state error %1").arg(formatQuantity(*m.steady_state_error, unit));
    step << tr("RMS tracking error on %1: %2")
                .arg(toQString(kPoseCoordinates[static_cast<std::size_t>(m.axis)].name),
                     formatQuantity(m.rms_tracking_error[m.axis], unit));
    step << tr("peak stroke used %1").arg(formatQuantity(m.peak_stroke, dynamicsLengthUnit(system)));
    return step.join(QStringLiteral("; "));
}

void simulationLines(QStringList& lines, const control::SimulationResult& s, UnitSystem system) {
    const control::SimulationSummary& m = s.summary;
    const bool completed = s.status == control::SimulationStatus::Completed;
    lines << tr("Run: %1 at t = %2 (integration step %3 µs)%4")
                 .arg(toQString(enumName(s.status)), formatQuantity(s.stop_time, dynamicsTimeUnit()),
                      QString::number(s.integration_step * 1e6, 'g', 3),
                      s.message.empty() || completed
                          ? QString()
                          : QStringLiteral(": ") + toQString(s.message).toHtmlEscaped());
    lines << tr("Peak actuator force %1 of %2 (struts.force_max), %3 saturated samples: %4")
                 .arg(formatQuantity(m.peak_actuator_force, kNewtons), formatQuantity(m.force_max, kNewtons),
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
            lines << bandwidthLine(*run);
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
