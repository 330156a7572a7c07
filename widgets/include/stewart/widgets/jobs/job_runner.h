#pragma once
//! The one way the GUI runs long computations: a JobRunner runs one job at a time on its own worker thread
//! and hands everything the job produces back to the GUI thread.
//!
//! - **start** a job: a callable run on the worker, given a JobControl (its stop token, whether a newer
//!   request waits, a progress reporter). What it returns, or the exception it throws turned into
//!   `Problems`, reaches the `on_finished` handler as a JobOutcome; its progress reports reach `on_progress`
//!   in the order they were made, before the outcome. Handlers run on the runner's thread (the GUI thread),
//!   from its event loop, never inside start() or cancel().
//! - **coalescing**: while a job runs, a newer request waits; a still newer one replaces it (the replaced
//!   request never runs, discarded() says so). When the running job has delivered its outcome, the newest
//!   waiting request starts. The running job learns of the newer request through `superseded()`; under
//!   WhenSuperseded::Stop its stop token is set too.
//! - **cancel** sets the running job's stop token and drops the waiting request. The running job still
//!   delivers what it has (JobOutcome::stopped tells it was asked to stop).
//! - **destruction** sets the running job's stop token, waits for the job to return, and delivers nothing
//!   more: no handler runs once the destructor has begun. A job may therefore use what outlives the runner
//!   (declare the runner after what its jobs use), and handlers may use the runner's owner.
//!
//! ```cpp
//! m_runner.start<Pass>("heat map",
//!     [spec](JobControl<Pass>& job) { ...; job.report(Pass{...}); ...; return map; },  // worker thread
//!     [this](const Pass& pass) { show(pass); },                                        // GUI thread
//!     [this](JobOutcome<Map> outcome) { finish(std::move(outcome)); });                // GUI thread
//! ```

#include "stewart/support/problems.h"

#include <QObject>
#include <QtGlobal>

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>

namespace stewart::widgets {

//! Number of a request to a JobRunner: 1, 2, ... in the order of start().
using JobId = quint64;

//! The progress type of a job that reports none.
struct NoProgress {};

//! What a running job sees of its runner (on the worker thread).
template <class Progress> class JobControl {
public:
    using ReportFunction = std::function<void(Progress)>;
    JobControl(JobId id, std::stop_token stop, std::stop_token superseded, ReportFunction report)
        : m_id(id), m_stop(std::move(stop)), m_superseded(std::move(superseded)),
          m_report(std::move(report)) {}

    [[nodiscard]] JobId id() const { return m_id; }
    //! Set by cancel(), by the runner's destruction and, under WhenSuperseded::Stop, by a newer request.
    [[nodiscard]] const std::stop_token& stopToken() const { return m_stop; }
    [[nodiscard]] bool stopRequested() const { return m_stop.stop_requested(); }
    //! Set as soon as a newer request waits: a job that can stop at a good point (after its first result
    //! is on show, say) watches this one.
    [[nodiscard]] const std::stop_token& supersededToken() const { return m_superseded; }
    [[nodiscard]] bool superseded() const { return m_superseded.stop_requested(); }
    //! Hand `progress` to the GUI thread (on_progress), after every report made before it.
    void report(Progress progress) const { m_report(std::move(progress)); }

private:
    JobId m_id;
    std::stop_token m_stop;
    std::stop_token m_superseded;
    ReportFunction m_report;
};

//! How a job ended, delivered on the GUI thread.
template <class Value> struct JobOutcome {
    JobId id = 0;
    //! What the job returned; empty when it threw.
    std::optional<Value> value;
    //! What the job threw, as one problem (path: the job's name); empty when it returned.
    Problems problems;
    //! Its stop token had been set when it ended (cancel(), destruction, a newer request under Stop).
    bool stopped = false;
    [[nodiscard]] bool ok() const { return value.has_value(); }
};

class JobRunner : public QObject {
    Q_OBJECT
public:
    //! What a newer request does to the running job.
    enum class WhenSuperseded {
        Finish, //!< nothing but superseded(): the job runs to its end, its outcome is delivered
        Stop,   //!< also sets its stop token
    };

    explicit JobRunner(WhenSuperseded policy = WhenSuperseded::Finish, QObject* parent = nullptr);
    //! Stops the running job, waits for it, drops the waiting request; nothing is delivered afterwards.
    ~JobRunner() override;
    JobRunner(const JobRunner&) = delete;
    JobRunner& operator=(const JobRunner&) = delete;

    //! Run `job(JobControl<Progress>&)` on the worker thread now, or after the running job (replacing the
    //! request waiting, if any). `on_progress(const Progress&)` and `on_finished(JobOutcome<Value>)` run on
    //! the GUI thread. `name` names the job in the problem made of an exception ("heat map: not computed:
    //! ..."). Returns the request's id.
    template <class Progress, class Job, class OnProgress, class OnFinished>
    JobId start(std::string name, Job job, OnProgress on_progress, OnFinished on_finished);
    //! The same for a job that reports no progress (it is given a JobControl<NoProgress>).
    template <class Job, class OnFinished> JobId start(std::string name, Job job, OnFinished on_finished) {
        return start<NoProgress>(
            std::move(name), std::move(job), [](const NoProgress&) {}, std::move(on_finished));
    }

    //! Set the running job's stop token and drop the waiting request.
    void cancel();

    [[nodiscard]] WhenSuperseded policy() const { return m_policy; }
    //! A job was started and its outcome is not delivered yet.
    [[nodiscard]] bool isRunning() const { return m_running != nullptr; }
    //! A request waits for the running job.
    [[nodiscard]] bool hasPending() const { return m_pending != nullptr; }
    //! Running or waiting.
    [[nodiscard]] bool isBusy() const { return isRunning() || hasPending(); }
    //! Id of the running job, 0 when none.
    [[nodiscard]] JobId runningId() const;
    //! Id of the waiting request, 0 when none.
    [[nodiscard]] JobId pendingId() const;

signals:
    //! The request `id` started running (emitted inside start(), or once the job before it has finished).
    void started(stewart::widgets::JobId id);
    //! The job `id` has ended and its on_finished handler has run.
    void finished(stewart::widgets::JobId id);
    //! The request `id` will never run: a newer one replaced it, or cancel() dropped it (queued).
    void discarded(stewart::widgets::JobId id);

private slots:
    //! On the GUI thread: run the deliveries queued so far, in order.
    void deliverQueued();

private:
    //! Runs the job on the worker and returns the delivery of its outcome (run on the GUI thread).
    using TaskFunction =
        std::function<std::function<void()>(JobId, const std::stop_source&, const std::stop_source&)>;
    struct Task {
        JobId id = 0;
        std::stop_source stop;
        std::stop_source superseded;
        TaskFunction run;
    };

    //! The problem that stands for the exception `error` thrown by the job `name`.
    static Problem failure(const std::string& name, std::exception_ptr error);

    JobId submit(TaskFunction run);
    void launch(std::shared_ptr<Task> task);
    void discard(const std::shared_ptr<Task>& task);
    //! From any thread: queue `delivery` for the GUI thread (dropped if this is destroyed first).
    void post(std::function<void()> delivery);
    void taskEnded(JobId id, const std::function<void()>& delivery);
    void workerLoop(const std::stop_token& quit);

    const WhenSuperseded m_policy;
    JobId m_lastId = 0;
    // GUI thread only.
    std::shared_ptr<Task> m_running;
    std::shared_ptr<Task> m_pending;
    // Shared with the worker (m_mutex). Everything a job hands to the GUI thread passes through
    // m_deliveries under the mutex; the queued call that wakes the GUI thread carries no data.
    std::mutex m_mutex;
    std::condition_variable_any m_wake;
    std::shared_ptr<Task> m_next;
    std::deque<std::function<void()>> m_deliveries;
    bool m_wakePosted = false;
    std::jthread m_worker; // started by the first job; joined by the destructor
};

template <class Progress, class Job, class OnProgress, class OnFinished>
JobId JobRunner::start(std::string name, Job job, OnProgress on_progress, OnFinished on_finished) {
    using Value = std::decay_t<std::invoke_result_t<Job&, JobControl<Progress>&>>;
    static_assert(!std::is_void_v<Value>, "a job returns its result (a bool, a struct, ...)");
    struct Handlers {
        OnProgress progress;
        OnFinished finished;
    };
    // Shared by the deliveries; whichever runs last (or is dropped last) releases them.
    auto handlers = std::make_shared<Handlers>(Handlers{std::move(on_progress), std::move(on_finished)});
    return submit([this, name = std::move(name), job = std::move(job),
                   handlers](JobId id, const std::stop_source& stop,
                             const std::stop_source& superseded) mutable -> std::function<void()> {
        JobControl<Progress> control(id, stop.get_token(), superseded.get_token(),
                                     [this, handlers](Progress p) {
                                         post([handlers, p = std::make_shared<const Progress>(std::move(p))] {
                                             handlers->progress(*p);
                                         });
                                     });
        auto outcome = std::make_shared<JobOutcome<Value>>();
        outcome->id = id;
        try {
            outcome->value.emplace(job(control));
        } catch (...) { // crossing threads: every exception becomes a problem
            outcome->problems.push_back(failure(name, std::current_exception()));
        }
        outcome->stopped = stop.stop_requested();
        return [handlers, outcome] { handlers->finished(std::move(*outcome)); };
    });
}

} // namespace stewart::widgets
