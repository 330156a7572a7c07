// The GUI thread's event-loop latency while the Dynamics dock runs a simulation on its JobRunner:
// a 1 ms PreciseTimer on the GUI thread, its lateness (interval between timeouts − 1 ms) recorded during an
// idle second and during a 1 s run of the default design (10 kHz digital PID, 20 kHz RK4 step) and 300 ms
// after it. Offscreen Qt, no X server. Prints the count, median, 99th percentile and maximum [ms]. A
// measurement, not a test:
//   build/release/tests/benchmarks/stewart-gui-latency-dynamics
#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/dynamics/dynamics_panel.h"
#include "stewart/widgets/panels/display_units.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace stewart::widgets;

namespace {

struct Latency {
    std::vector<double> late_ms;
    double wall_s = 0;
};

//! Timer lateness on the GUI thread while `begin` has started something that calls `quit` when done.
template <class Begin> Latency measure(QApplication& app, Begin begin) {
    Latency out;
    QElapsedTimer clock;
    QTimer timer;
    timer.setTimerType(Qt::PreciseTimer);
    timer.setInterval(1);
    qint64 last = 0;
    QObject::connect(&timer, &QTimer::timeout, [&] {
        const qint64 now = clock.nsecsElapsed();
        out.late_ms.push_back(std::max(0.0, static_cast<double>(now - last) * 1e-6 - 1.0));
        last = now;
    });
    clock.start();
    timer.start();
    begin();
    app.exec();
    timer.stop();
    out.wall_s = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
    return out;
}

void report(const char* what, Latency l) {
    std::sort(l.late_ms.begin(), l.late_ms.end());
    const auto at = [&](double q) {
        return l.late_ms.empty()
                   ? 0.0
                   : l.late_ms[static_cast<std::size_t>(q * static_cast<double>(l.late_ms.size() - 1))];
    };
    std::printf("%-34s %6zu ticks in %.2f s: lateness median %.3f ms, p99 %.3f ms, max %.3f ms\n", what,
                l.late_ms.size(), l.wall_s, at(0.5), at(0.99), l.late_ms.empty() ? 0.0 : l.late_ms.back());
}

} // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    DesignDocument document;
    DisplayUnits units;
    DynamicsPanel panel(&document, units);
    panel.durationBox()->setValue(1000.0); // [ms]: 1 s
    // Measured until 300 ms after the run finished, so the GUI thread's handling of the results (the plots of
    // 10 001 samples) counts too.
    QObject::connect(&panel, &DynamicsPanel::runFinished, &app,
                     [&app] { QTimer::singleShot(300, &app, &QCoreApplication::quit); });

    report("idle, 1 s", measure(app, [&] { QTimer::singleShot(1000, &app, &QCoreApplication::quit); }));
    report("during a 1 s / 10 kHz simulation", measure(app, [&] { panel.run(); }));
    return 0;
}
