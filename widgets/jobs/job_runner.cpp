#include "stewart/widgets/jobs/job_runner.h"

#include <QMetaObject>
#include <QPointer>

namespace stewart::widgets {

JobRunner::JobRunner(WhenSuperseded policy, QObject* parent) : QObject(parent), m_policy(policy) {}

JobRunner::~JobRunner() {
    if (m_running)
        m_running->stop.request_stop();
    m_pending.reset(); // never started: nothing to wait for, nothing delivered
    if (m_worker.joinable()) {
        m_worker.request_stop();
        m_wake.notify_all();
        m_worker.join();
    }
    // What the worker queued before it ended is dropped with m_deliveries; ~QObject removes the queued call.
}

JobId JobRunner::runningId() const {
    return m_running ? m_running->id : 0;
}

JobId JobRunner::pendingId() const {
    return m_pending ? m_pending->id : 0;
}

Problem JobRunner::failure(const std::string& name, std::exception_ptr error) {
    std::string what;
    try {
        std::rethrow_exception(std::move(error));
    } catch (const std::exception& e) {
        what = e.what();
    } catch (...) {
        what = "an exception that is not a std::exception";
    }
    return Problem{"", name, "not computed: " + what};
}

JobId JobRunner::submit(TaskFunction run) {
    auto task = std::make_shared<Task>();
    task->id = ++m_lastId;
    task->run = std::move(run);
    if (m_pending)
        discard(std::exchange(m_pending, nullptr));
    if (!m_running) {
        launch(task);
    } else {
        m_pending = task;
        m_running->superseded.request_stop();
        if (m_policy == WhenSuperseded::Stop)
            m_running->stop.request_stop();
    }
    return task->id;
}

void JobRunner::cancel() {
    if (m_pending)
        discard(std::exchange(m_pending, nullptr));
    if (m_running)
        m_running->stop.request_stop();
}

void JobRunner::launch(std::shared_ptr<Task> task) {
    m_running = task;
    if (!m_worker.joinable())
        m_worker = std::jthread([this](const std::stop_token& quit) { workerLoop(quit); });
    {
        const std::lock_guard lock(m_mutex);
        m_next = std::move(task);
    }
    m_wake.notify_one();
    emit started(m_running->id);
}

void JobRunner::discard(const std::shared_ptr<Task>& task) {
    // Queued like every other delivery: nothing reaches the caller from inside start() or cancel().
    post([this, id = task->id] { emit discarded(id); });
}

void JobRunner::post(std::function<void()> delivery) {
    bool wake = false;
    {
        const std::lock_guard lock(m_mutex);
        m_deliveries.push_back(std::move(delivery));
        wake = !std::exchange(m_wakePosted, true);
    }
    // By name, without arguments: the queued call holds nothing a job made (that is all in m_deliveries,
    // handed over under m_mutex), so it is safe to drop when this is destroyed first.
    if (wake)
        QMetaObject::invokeMethod(this, "deliverQueued", Qt::QueuedConnection);
}

void JobRunner::deliverQueued() {
    // One at a time from the shared queue: a handler that runs the event loop (a nested call) does not
    // overtake the deliveries before it.
    const QPointer<JobRunner> alive(this);
    while (alive) {
        std::function<void()> delivery;
        {
            const std::lock_guard lock(m_mutex);
            if (m_deliveries.empty()) {
                m_wakePosted = false;
                return;
            }
            delivery = std::move(m_deliveries.front());
            m_deliveries.pop_front();
        }
        delivery(); // may destroy the runner: then the rest is not delivered
    }
}

void JobRunner::taskEnded(JobId id, const std::function<void()>& delivery) {
    if (!m_running || m_running->id != id)
        return; // cannot happen: one job at a time, each ends once
    m_running.reset();
    const QPointer<JobRunner> alive(this);
    delivery();
    if (!alive)
        return; // a handler destroyed the runner
    emit finished(id);
    if (alive && !m_running && m_pending)
        launch(std::exchange(m_pending, nullptr));
}

void JobRunner::workerLoop(const std::stop_token& quit) {
    while (true) {
        std::shared_ptr<Task> task;
        {
            std::unique_lock lock(m_mutex);
            if (!m_wake.wait(lock, quit, [this] { return m_next != nullptr; }) || quit.stop_requested())
                return;
            task = std::move(m_next);
        }
        std::function<void()> delivery = task->run(task->id, task->stop, task->superseded);
        task->run = nullptr; // the job's captures end here, on the worker
        post([this, id = task->id, delivery = std::move(delivery)] { taskEnded(id, delivery); });
    }
}

} // namespace stewart::widgets
