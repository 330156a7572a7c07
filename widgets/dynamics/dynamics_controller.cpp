#include "stewart/widgets/dynamics/dynamics_controller.h"

#include "stewart/control/request_limits.h"
#include "stewart/widgets/panels/format.h"

#include <algorithm>
#include <atomic>
#include <stop_token>

namespace stewart::widgets {

DynamicsRun computeDynamicsRun(const Design& design, const control::Reference& reference,
                               const control::SimulationOptions& options) {
    DynamicsRun out;
    out.reference = reference;
    out.bandwidth_requirement = design.requirements.bandwidth;
    const control::ClosedLoop loop =
        control::closedLoopAt(design, reference.start, DynamicsController::kResponsePoints);
    if (loop.model)
        out.modes = dynamics::naturalModes(*loop.model);
    out.poles = loop.poles;
    out.response = loop.response;
    if (loop.instability)
        out.problems.push_back(*loop.instability); // names the gains
    else if (!loop.why.empty())
        out.problems.push_back(Problem{"", "dynamics", loop.why});
    Result<control::SimulationResult> simulation = control::simulate(design, reference, options);
    if (simulation.ok())
        out.simulation = std::move(*simulation.value);
    else
        for (const Problem& p : simulation.problems) // the unstable loop refuses both: said once
            if (std::none_of(out.problems.begin(), out.problems.end(),
                             [&p](const Problem& q) { return q.path == p.path && q.message == p.message; }))
                out.problems.push_back(p);
    return out;
}

DynamicsController::DynamicsController(DesignDocument* document, QObject* parent)
    : QObject(parent), m_document(document), m_runner(JobRunner::WhenSuperseded::Stop) {
    connect(m_document, &DesignDocument::designChanged, this, [this] {
        ++m_designGeneration;
        if (m_last && !m_stale) {
            m_stale = true;
            emit becameStale();
        }
    });
    connect(m_document, &DesignDocument::documentReplaced, this, [this] {
        ++m_documentGeneration;
        m_runner.cancel();
        m_last.reset();
        m_stale = false;
        m_tuneNote.clear();
        emit cleared();
    });
}

DynamicsController::~DynamicsController() = default;

control::SimulationOptions DynamicsController::simulationOptions(const DynamicsRequest& request) {
    control::SimulationOptions options;
    options.duration = request.duration;
    // A long run is sampled less often, so it stays within the output-sample limit (request_limits.h).
    if (request.duration > 0.0)
        options.output_rate =
            std::min(options.output_rate, (control::kMaxOutputSamples - 1) / request.duration);
    return options;
}

std::optional<Problem> DynamicsController::checkRequest(const DynamicsRequest& request) {
    const control::SimulationOptions options = simulationOptions(request);
    return control::checkSimulationRequest(options.duration, options.output_rate);
}

Problems DynamicsController::run(const DynamicsRequest& request) {
    if (const auto refused = checkRequest(request)) {
        m_last = DynamicsRun{};
        m_last->reference = request.reference;
        m_last->problems = {*refused};
        m_last->bandwidth_requirement = m_document->design().requirements.bandwidth;
        m_stale = false;
        emit runDelivered();
        return {*refused};
    }
    const Design design = m_document->design();
    const control::Reference reference = request.reference;
    control::SimulationOptions options = simulationOptions(request);
    emit busyChanged(true, tr("Simulating"));
    const quint64 designGeneration = m_designGeneration, documentGeneration = m_documentGeneration;
    m_runner.start<double>(
        "dynamics",
        [design, reference, options](JobControl<double>& job) mutable {
            std::atomic<bool> stop{false};
            const std::stop_callback onStop(job.stopToken(), [&stop] { stop = true; });
            options.cancel = &stop;
            options.progress = [&job](double fraction) { job.report(fraction); };
            return computeDynamicsRun(design, reference, options);
        },
        [this](double fraction) { emit progressed(fraction); },
        [this, designGeneration, documentGeneration](JobOutcome<DynamicsRun> outcome) {
            deliverRun(std::move(outcome), designGeneration, documentGeneration);
        });
    return {};
}

void DynamicsController::deliverRun(JobOutcome<DynamicsRun> outcome, quint64 designGeneration,
                                    quint64 documentGeneration) {
    emit busyChanged(m_runner.hasPending(), tr("Simulating"));
    if (documentGeneration != m_documentGeneration)
        return; // of a document no longer open
    if (outcome.ok()) {
        m_last = std::move(*outcome.value);
    } else {
        m_last = DynamicsRun{};
        m_last->problems = outcome.problems;
    }
    // Edited while it ran: the results are of the design as it was.
    m_stale = designGeneration != m_designGeneration;
    emit runDelivered();
}

void DynamicsController::cancel() {
    m_runner.cancel();
}

void DynamicsController::tune() {
    const Design design = m_document->design();
    emit busyChanged(true, tr("Tuning"));
    const quint64 designGeneration = m_designGeneration, documentGeneration = m_documentGeneration;
    m_runner.start(
        "tuning",
        [design](JobControl<NoProgress>&) { return control::tune(design, design.requirements.bandwidth); },
        [this, designGeneration, documentGeneration](JobOutcome<Result<control::TuningResult>> outcome) {
            deliverTuning(std::move(outcome), designGeneration, documentGeneration);
        });
}

void DynamicsController::deliverTuning(JobOutcome<Result<control::TuningResult>> outcome,
                                       quint64 designGeneration, quint64 documentGeneration) {
    emit busyChanged(m_runner.hasPending(), tr("Tuning"));
    if (documentGeneration != m_documentGeneration)
        return;
    const Problems problems =
        !outcome.ok() ? outcome.problems : (outcome.value->ok() ? Problems{} : outcome.value->problems);
    const DisplayUnit hertz{QStringLiteral("Hz"), 1.0, 1};
    if (!problems.empty()) {
        m_tuneNote = tr("Tuning failed: %1").arg(toQString(formatProblem(problems.front())));
    } else if (outcome.stopped) {
        m_tuneNote = tr("Tuning cancelled; the gains are unchanged.");
    } else if (designGeneration != m_designGeneration) {
        m_tuneNote = tr("The design changed while tuning; the gains are unchanged. Tune again.");
    } else {
        const control::TuningResult& tuned = *outcome.value->value;
        Design after = m_document->design();
        after.control = tuned.controller;
        const Problems refused = m_document->setDesign(after, tr("Tune PID gains"));
        m_tuneNote =
            refused.empty()
                ? tr("Tuned for %1: kp %2 N/m, ki %3 N/(m·s), kd %4 N·s/m. The simulation %5 the "
                     "bandwidth%6.")
                      .arg(formatQuantity(tuned.target_bandwidth, hertz),
                           formatNumber(tuned.controller.kp, 4), formatNumber(tuned.controller.ki, 4),
                           formatNumber(tuned.controller.kd, 4),
                           tuned.simulation_meets_target ? tr("meets") : tr("does not meet"),
                           tuned.note.empty()
                               ? QString()
                               : QStringLiteral(" (") + toQString(tuned.note) + QStringLiteral(")"))
                : tr("The tuned gains were refused: %1").arg(formatProblems(refused));
    }
    emit tuneFinished();
}

} // namespace stewart::widgets
