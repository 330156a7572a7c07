// The background-job runner (stewart/widgets/jobs/job_runner.h) under Qt's offscreen platform: the job runs
// off the GUI thread and its progress and outcome arrive on it, progress in order and before the outcome;
// cancel() stops the running job and drops the waiting request; ten quick requests run the first and the
// newest only (the running job told it is superseded, and stopped under WhenSuperseded::Stop); an exception
// becomes problems; destroying the runner while a job runs stops and waits for it and delivers nothing more.
// Jobs that must run "for a while" wait at a Gate the test opens: no test sleeps.

#include "stewart/widgets/jobs/job_runner.h"

#include <QCoreApplication>
#include <QSignalSpy>
#include <QThread>
#include <QtTest>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <stop_token>
#include <thread>
#include <vector>

using namespace stewart;
using namespace stewart::widgets;

namespace {

constexpr int kWait = 20000; // [ms]: a busy 2-core machine

//! Where jobs wait until the test opens it or their stop token is set.
class Gate {
public:
    //! Arrive and wait; true when opened, false when stopped first.
    bool pass(const std::stop_token& stop) {
        std::unique_lock lock(m_mutex);
        ++m_arrived;
        m_changed.notify_all();
        m_changed.wait(lock, stop, [this] { return m_open; });
        return m_open;
    }
    void open() {
        {
            const std::lock_guard lock(m_mutex);
            m_open = true;
        }
        m_changed.notify_all();
    }
    //! Block (without running the event loop) until `n` jobs have arrived.
    void awaitArrivals(int n) {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return m_arrived >= n; });
    }
    int arrived() {
        const std::lock_guard lock(m_mutex);
        return m_arrived;
    }

private:
    std::mutex m_mutex;
    std::condition_variable_any m_changed;
    int m_arrived = 0;
    bool m_open = false;
};

} // namespace

class TestJobRunner : public QObject {
    Q_OBJECT

private slots:
    void deliversOnTheGuiThread() {
        JobRunner runner;
        QThread* gui = QThread::currentThread();
        std::atomic<bool> jobOnGui{true};
        int progressOffGui = 0;
        int reports = 0;
        std::optional<JobOutcome<int>> outcome;
        QSignalSpy finished(&runner, &JobRunner::finished);
        const JobId id = runner.start<int>(
            "test job",
            [&](JobControl<int>& job) {
                jobOnGui = QThread::currentThread() == gui;
                for (int k = 0; k < 3; ++k)
                    job.report(k);
                return 42;
            },
            [&](const int&) {
                ++reports;
                progressOffGui += QThread::currentThread() != gui ? 1 : 0;
            },
            [&](JobOutcome<int> o) {
                QCOMPARE(QThread::currentThread(), gui);
                outcome = std::move(o);
            });
        QCOMPARE(id, JobId{1});
        QVERIFY(runner.isRunning());
        QVERIFY(!outcome); // never delivered from inside start()
        QVERIFY(finished.wait(kWait));
        QCOMPARE(finished.first().at(0).value<JobId>(), id);
        QVERIFY(!jobOnGui.load());
        QCOMPARE(reports, 3);
        QCOMPARE(progressOffGui, 0);
        QVERIFY(outcome && outcome->ok());
        QCOMPARE(*outcome->value, 42);
        QCOMPARE(outcome->id, id);
        QVERIFY(!outcome->stopped);
        QVERIFY(outcome->problems.empty());
        QVERIFY(!runner.isBusy());
    }

    void progressArrivesInOrderBeforeTheOutcome() {
        JobRunner runner;
        constexpr int n = 2000;
        std::vector<int> seen;
        std::optional<size_t> seenAtOutcome;
        runner.start<int>(
            "count",
            [](JobControl<int>& job) {
                for (int k = 0; k < n; ++k)
                    job.report(k);
                return n;
            },
            [&](const int& k) { seen.push_back(k); }, [&](JobOutcome<int>) { seenAtOutcome = seen.size(); });
        QTRY_VERIFY_WITH_TIMEOUT(seenAtOutcome.has_value(), kWait);
        QCOMPARE(*seenAtOutcome, size_t{n});
        QCOMPARE(seen.size(), size_t{n});
        for (int k = 0; k < n; ++k)
            QCOMPARE(seen[static_cast<size_t>(k)], k);
    }

    void cancelStopsTheRunningJobAndDropsTheWaitingOne() {
        JobRunner runner;
        Gate gate;
        std::vector<JobOutcome<bool>> outcomes;
        std::atomic<int> runs{0};
        auto job = [&](JobControl<NoProgress>& control) {
            ++runs;
            return gate.pass(control.stopToken());
        };
        auto done = [&](JobOutcome<bool> o) { outcomes.push_back(std::move(o)); };
        QSignalSpy finished(&runner, &JobRunner::finished);
        QSignalSpy discarded(&runner, &JobRunner::discarded);
        const JobId first = runner.start("gated", job, done);
        const JobId second = runner.start("gated", job, done);
        QCOMPARE(runner.runningId(), first);
        QCOMPARE(runner.pendingId(), second);
        gate.awaitArrivals(1);
        runner.cancel();
        QVERIFY(!runner.hasPending());
        QVERIFY(finished.wait(kWait));
        QTRY_COMPARE_WITH_TIMEOUT(discarded.count(), 1, kWait);
        QCOMPARE(discarded.first().at(0).value<JobId>(), second);
        QCOMPARE(outcomes.size(), size_t{1});
        QCOMPARE(outcomes.front().id, first);
        QVERIFY(outcomes.front().stopped);
        QCOMPARE(*outcomes.front().value, false); // the gate was never opened: the stop token ended it
        QVERIFY(!runner.isBusy());
        QCOMPARE(runs.load(), 1);
        // The runner takes new jobs after a cancel.
        gate.open();
        runner.start("gated", job, done);
        QVERIFY(finished.wait(kWait));
        QCOMPARE(outcomes.size(), size_t{2});
        QVERIFY(!outcomes.back().stopped);
        QCOMPARE(*outcomes.back().value, true);
    }

    void quickRequestsRunTheFirstAndTheNewest_data() {
        QTest::addColumn<bool>("stopSuperseded");
        QTest::newRow("finish") << false;
        QTest::newRow("stop") << true;
    }

    void quickRequestsRunTheFirstAndTheNewest() {
        QFETCH(bool, stopSuperseded);
        JobRunner runner(stopSuperseded ? JobRunner::WhenSuperseded::Stop
                                        : JobRunner::WhenSuperseded::Finish);
        Gate gate;
        struct Ran {
            int request;
            bool superseded;
            bool stopped;
        };
        std::vector<Ran> ran; // on the GUI thread, from the outcomes
        struct Seen {
            bool opened;
            bool superseded;
        };
        auto job = [&](int request) {
            return [&gate, request](JobControl<NoProgress>& control) {
                if (request > 1)
                    return Seen{true, control.superseded()};
                const bool opened = gate.pass(control.stopToken());
                return Seen{opened, control.superseded()};
            };
        };
        QSignalSpy started(&runner, &JobRunner::started);
        QSignalSpy finished(&runner, &JobRunner::finished);
        QSignalSpy discarded(&runner, &JobRunner::discarded);
        std::vector<JobId> ids;
        for (int request = 1; request <= 10; ++request)
            ids.push_back(runner.start("request", job(request), [&ran, request](JobOutcome<Seen> o) {
                ran.push_back(Ran{request, o.value->superseded, o.stopped});
            }));
        QCOMPARE(started.count(), 1);
        QCOMPARE(runner.runningId(), ids.front());
        QCOMPARE(runner.pendingId(), ids.back());
        if (!stopSuperseded)
            gate.open(); // under Stop the newer requests have ended the first job already
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, kWait);
        QTRY_COMPARE_WITH_TIMEOUT(discarded.count(), 8, kWait);
        QVERIFY(!runner.isBusy());
        QCOMPARE(started.count(), 2);
        QCOMPARE(started.at(1).at(0).value<JobId>(), ids.back());
        for (int k = 0; k < 8; ++k)
            QCOMPARE(discarded.at(k).at(0).value<JobId>(), ids[static_cast<size_t>(k) + 1]);
        QCOMPARE(ran.size(), size_t{2});
        QCOMPARE(ran[0].request, 1);
        QVERIFY(ran[0].superseded); // the first job knew a newer request waited
        QCOMPARE(ran[0].stopped, stopSuperseded);
        QCOMPARE(ran[1].request, 10);
        QVERIFY(!ran[1].superseded);
        QVERIFY(!ran[1].stopped);
    }

    void exceptionsBecomeProblems() {
        JobRunner runner;
        std::vector<JobOutcome<int>> outcomes;
        auto done = [&](JobOutcome<int> o) { outcomes.push_back(std::move(o)); };
        runner.start(
            "test job", [](JobControl<NoProgress>&) -> int { throw std::runtime_error("no such map"); },
            done);
        QTRY_COMPARE_WITH_TIMEOUT(outcomes.size(), size_t{1}, kWait);
        QVERIFY(!outcomes[0].ok());
        QCOMPARE(outcomes[0].problems.size(), size_t{1});
        QCOMPARE(QString::fromStdString(outcomes[0].problems[0].path), QStringLiteral("test job"));
        QCOMPARE(QString::fromStdString(outcomes[0].problems[0].message),
                 QStringLiteral("not computed: no such map"));
        runner.start(
            "odd job", [](JobControl<NoProgress>&) -> int { throw 7; }, done);
        QTRY_COMPARE_WITH_TIMEOUT(outcomes.size(), size_t{2}, kWait);
        QVERIFY(!outcomes[1].ok());
        QVERIFY(QString::fromStdString(outcomes[1].problems[0].message).contains("not a std::exception"));
        // The worker survives both.
        runner.start(
            "test job", [](JobControl<NoProgress>&) { return 3; }, done);
        QTRY_COMPARE_WITH_TIMEOUT(outcomes.size(), size_t{3}, kWait);
        QCOMPARE(*outcomes[2].value, 3);
    }

    void destructionWhileRunningStopsWaitsAndDeliversNothing() {
        auto runner = std::make_unique<JobRunner>();
        Gate gate;
        std::atomic<bool> stoppedByDestruction{false};
        std::atomic<int> runs{0};
        int delivered = 0;
        auto job = [&](JobControl<int>& control) {
            ++runs;
            for (int k = 0; k < 100; ++k)
                control.report(k); // queued for the GUI thread, which is not running its event loop
            const bool opened = gate.pass(control.stopToken());
            stoppedByDestruction = !opened && control.stopRequested();
            return 0;
        };
        auto progress = [&](const int&) { ++delivered; };
        auto done = [&](JobOutcome<int>) { ++delivered; };
        runner->start<int>("gated", job, progress, done);
        runner->start<int>("waiting", job, progress, done);
        gate.awaitArrivals(1);
        runner.reset(); // returns once the job has returned
        QVERIFY(stoppedByDestruction.load());
        // What the job posted before it ended (100 reports, its outcome) is never delivered.
        QCoreApplication::sendPostedEvents();
        QCoreApplication::processEvents();
        QCOMPARE(delivered, 0);
        QCOMPARE(runs.load(), 1); // the waiting request never ran
        QCOMPARE(gate.arrived(), 1);
    }

    void destructionOfAnIdleOrUnusedRunner() {
        { JobRunner unused; }
        JobRunner runner;
        int outcomes = 0;
        runner.start(
            "quick", [](JobControl<NoProgress>&) { return 1; }, [&](JobOutcome<int>) { ++outcomes; });
        QTRY_COMPARE_WITH_TIMEOUT(outcomes, 1, kWait);
    }
};

QTEST_MAIN(TestJobRunner)
#include "test_job_runner.moc"
