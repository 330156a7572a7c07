#pragma once
//! The Dynamics dock's computation and its state, without widgets (the split HeatmapController follows):
//! a Run (the simulated run, the open-loop modes and the closed loop at the start pose,
//! control/closed_loop.h) and a Tune (control/tuning.h) as jobs of one JobRunner off the GUI thread; the
//! last run's results; whether the design changed after them (stale). A unit switch is not a design change:
//! it neither touches the results nor marks them stale. Requests beyond the core's limits
//! (control/request_limits.h) are refused up front with a problem naming the limit.

#include "stewart/control/closed_loop.h"
#include "stewart/control/simulation.h"
#include "stewart/control/tuning.h"
#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/jobs/job_runner.h"

#include <QObject>
#include <QString>

#include <optional>

namespace stewart::widgets {

//! Everything one Run computes (plain data, made on the worker thread).
struct DynamicsRun {
    control::Reference reference;
    std::optional<control::SimulationResult> simulation; //!< empty when the run was refused
    Problems problems;                                   //!< why the run or the linear analysis was refused
    std::optional<dynamics::Modes> modes;                //!< open loop, at the start pose
    std::vector<control::Pole> poles;                    //!< closed loop
    std::optional<control::FrequencyResponse> response;  //!< reference → pose (a stable loop only)
    double bandwidth_requirement = 0.0;                  //!< requirements.bandwidth [Hz]
};

//! What one Run asks for.
struct DynamicsRequest {
    control::Reference reference;
    double duration = 0.0; //!< simulated time [s], ≤ control::kMaxSimulationDuration
};

class DynamicsController : public QObject {
    Q_OBJECT
public:
    //! Frequencies of the Bode plot, over control::kDefaultResponseRange.
    static constexpr int kResponsePoints = 300;

    explicit DynamicsController(DesignDocument* document, QObject* parent = nullptr);
    ~DynamicsController() override;

    //! The last finished run, or nullptr.
    [[nodiscard]] const DynamicsRun* lastRun() const { return m_last ? &*m_last : nullptr; }
    //! The design was edited after the last run.
    [[nodiscard]] bool isStale() const { return m_stale; }
    //! A run or a tuning is computing.
    [[nodiscard]] bool isBusy() const { return m_runner.isBusy(); }
    //! What the last tuning did (empty before one), a sentence for people.
    [[nodiscard]] const QString& tuneNote() const { return m_tuneNote; }

    //! The simulation options of `request`: its duration, an output rate within the core's sample limit.
    [[nodiscard]] static control::SimulationOptions simulationOptions(const DynamicsRequest& request);
    //! The core's limit `request` is beyond (control::checkSimulationRequest), else nullopt.
    [[nodiscard]] static std::optional<Problem> checkRequest(const DynamicsRequest& request);

    //! Start a run of the document's design. A request beyond the core's limits is refused: nothing starts,
    //! the refusal is the last run (its problems, runDelivered) and is returned.
    Problems run(const DynamicsRequest& request);
    //! Propose PID gains for requirements.bandwidth and apply them as one undo step (tuneFinished).
    void tune();
    void cancel();

signals:
    //! A job started or the last one finished; `what` names it ("Simulating", "Tuning").
    void busyChanged(bool busy, const QString& what);
    //! Progress of the running simulation, 0..1.
    void progressed(double fraction);
    //! lastRun() was replaced by a finished (completed, refused or stopped) run.
    void runDelivered();
    //! isStale() became true: the design changed after the last run.
    void becameStale();
    //! Another document was opened: the results are gone.
    void cleared();
    //! A tuning finished (tuneNote() says how); on success the gains are applied.
    void tuneFinished();

private:
    void deliverRun(JobOutcome<DynamicsRun> outcome, quint64 designGeneration, quint64 documentGeneration);
    void deliverTuning(JobOutcome<Result<control::TuningResult>> outcome, quint64 designGeneration,
                       quint64 documentGeneration);

    DesignDocument* m_document;
    std::optional<DynamicsRun> m_last;
    QString m_tuneNote;
    bool m_stale = false;
    quint64 m_designGeneration = 0;   //!< designChanged count: a run of an older design is stale
    quint64 m_documentGeneration = 0; //!< documentReplaced count: a run of another document is dropped
    JobRunner m_runner;               // last: destroyed (stopped, joined) first
};

//! The whole Run on the calling thread (the controller's job; tests and benchmarks may call it directly).
//! `options.cancel` and `options.progress` are passed to the simulation.
DynamicsRun computeDynamicsRun(const Design& design, const control::Reference& reference,
                               const control::SimulationOptions& options);

} // namespace stewart::widgets
