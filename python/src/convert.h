#pragma once
//! What every binding of the Python module shares: the core's JSON results as Python objects, the core's
//! problems as `stewart_designer.DesignError`, and running a long computation with the GIL released while
//! the calling thread watches for Ctrl-C and reports progress.

#include "stewart/support/enum_names.h"
#include "stewart/support/problems.h"

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>

namespace stewart::python {

namespace py = pybind11;

//! A JSON value as Python: objects → dict (key order kept), arrays → list, numbers → int or float, null →
//! None. The caller holds the GIL.
py::object toPython(const nlohmann::ordered_json& value);

//! Thrown by the bindings for input the core refused; translated to stewart_designer.DesignError whose
//! `problems` are the core's (path, message, file, line, column), in the core's order.
struct ProblemsError {
    Problems problems;
};

//! Throw ProblemsError with one problem.
[[noreturn]] void refuse(std::string path, std::string message);

//! An enum from its snake_case name, or a refusal naming `option` and the names it accepts.
template <class E> E choiceArgument(const std::string& option, const std::string& name) {
    if (const auto value = enumFromName<E>(name))
        return *value;
    std::string expected;
    for (const auto& row : enumTable<E>())
        expected += (expected.empty() ? "" : ", ") + std::string(row.name);
    refuse(option, "unknown value \"" + name + "\"; expected one of " + expected);
}

//! Register the translation of ProblemsError (done once, at import).
void registerProblemsError();

//! How often the waiting thread looks at signals and reports progress [s]: a KeyboardInterrupt stops a
//! computation within this plus the core's own reaction time (a map row, a workspace round's batch).
inline constexpr std::chrono::milliseconds kPollInterval{20};

//! Run `work(stop)` on a worker thread while the calling thread, holding the GIL only between waits, checks
//! for signals (Ctrl-C) every kPollInterval and calls `progress(fraction())` when `progress` is not None. A
//! signal or an exception from `progress` asks `work` to stop (its stop token), waits for it and is raised;
//! otherwise returns what `work` returned (or rethrows its exception). Called with the GIL held.
template <class T>
T runInterruptible(const std::function<T(std::stop_token)>& work, const std::function<double()>& fraction,
                   const py::object& progress) {
    std::stop_source stop;
    std::optional<T> result;
    std::exception_ptr error;
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
    std::thread worker([&] {
        try {
            result.emplace(work(stop.get_token()));
        } catch (...) {
            error = std::current_exception();
        }
        const std::lock_guard lock(mutex);
        done = true;
        finished.notify_all();
    });
    std::optional<py::error_already_set> interrupted;
    for (;;) {
        bool now_done = false;
        {
            const py::gil_scoped_release release;
            std::unique_lock lock(mutex);
            finished.wait_for(lock, kPollInterval, [&] { return done; });
            now_done = done;
        }
        if (now_done)
            break;
        if (interrupted)
            continue;
        if (PyErr_CheckSignals() != 0) {
            interrupted.emplace();
            stop.request_stop();
            continue;
        }
        if (!progress.is_none()) {
            try {
                progress(fraction());
            } catch (py::error_already_set& e) {
                interrupted.emplace(std::move(e));
                stop.request_stop();
            }
        }
    }
    worker.join();
    if (interrupted)
        throw *interrupted;
    if (error)
        std::rethrow_exception(error);
    if (!progress.is_none())
        progress(1.0);
    return std::move(*result);
}

} // namespace stewart::python
