// Latency of the GUI's workspace heat map (docs/heatmap.md, "Tests and measurements"): from a document
// change to the pass drawn, while dragging, after a cancel, and the GUI thread's longest stall in a burst of
// design changes. Measured on the real HeatmapPanel under Qt's offscreen platform. Not run by ctest:
//   build/release/tests/benchmarks/stewart-gui-benchmarks
// Each benchmark's time is the figure in its name (manual time, ms); the counters hold the others (medians,
// maxima, how many requests reached the screen).

#include "stewart/test/gui_support.h"
#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/heatmap/controller.h"
#include "stewart/widgets/heatmap/panel.h"
#include "stewart/widgets/panels/display_units.h"

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

namespace {

using namespace stewart;
using namespace stewart::widgets;

constexpr int kWait = 120000; // [ms]

double median(std::vector<double> v) {
    if (v.empty())
        return std::nan("");
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

double maximum(const std::vector<double>& v) {
    return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end());
}

//! The study's tabletop design in a shown HeatmapPanel with the default map (x–y, ±100 mm, 128 × 128,
//! inverse_condition_number_2) complete.
struct Shown {
    DesignDocument doc;
    DisplayUnits units; // engineering units
    std::unique_ptr<HeatmapPanel> panel;
    HeatmapController* c = nullptr;

    explicit Shown(benchmark::State& state) {
        const Problems problems =
            doc.open(QStringLiteral(STEWART_SOURCE_DIR "/resources/designs/tabletop-sos.stewart.json"));
        if (!problems.empty())
            state.SkipWithError("resources/designs/tabletop-sos.stewart.json does not open");
        panel = std::make_unique<HeatmapPanel>(&doc, units);
        c = panel->controller();
        if (!testing::showExposed(*panel, QSize(900, 720)) || !waitIdle())
            state.SkipWithError("the panel did not show its first map");
    }
    //! Until the latest request has ended.
    bool waitIdle() {
        return QTest::qWaitFor([&] { return !c->isRunning() && c->lastTiming().request != 0; }, kWait);
    }
};

//! One change of z (0.5 mm), then the complete map: time = change → complete map on show.
void HeatmapSingleChange(benchmark::State& state) {
    Shown s(state);
    std::vector<double> first, complete;
    int k = 0;
    for (auto _ : state) {
        s.doc.setPoseCoordinate(2, 0.0005 * ++k);
        if (!s.waitIdle()) {
            state.SkipWithError("no map");
            break;
        }
        first.push_back(s.c->lastTiming().first_pass_ms);
        complete.push_back(s.c->lastTiming().complete_ms);
        state.SetIterationTime(complete.back() * 1e-3);
    }
    state.counters["first_pass_median_ms"] = median(first);
    state.counters["first_pass_max_ms"] = maximum(first);
    state.counters["complete_median_ms"] = median(complete);
    state.counters["complete_max_ms"] = maximum(complete);
}
BENCHMARK(HeatmapSingleChange)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(8);

//! A drag of z at 60 Hz (60 changes, one every 16 ms) over a map of range(0)² cells: time = end of the drag
//! → complete map; counters: change → first pass, requests that reached the screen, map updates shown.
void HeatmapDrag60Hz(benchmark::State& state) {
    Shown s(state);
    const int n = static_cast<int>(state.range(0));
    if (n != 128) {
        s.c->setResolution(n, n);
        if (!s.waitIdle())
            state.SkipWithError("no map");
        state.counters["map_first_pass_ms"] = s.c->lastTiming().first_pass_ms;
        state.counters["map_complete_ms"] = s.c->lastTiming().complete_ms;
    }
    std::vector<double> dragFirst;
    double requests = 0, updates = 0, dragMs = 0;
    double z = 0.005;
    for (auto _ : state) {
        QSignalSpy shown(s.c, &HeatmapController::mapUpdated);
        const quint64 before = s.c->lastTiming().request;
        const quint64 gesture = s.doc.newGesture();
        quint64 seen = 0;
        QElapsedTimer drag;
        drag.start();
        for (int k = 1; k <= 60; ++k) {
            s.doc.setPoseCoordinate(2, z += 0.0003, gesture);
            QTest::qWait(16); // the mouse: one event every 16 ms
            const HeatmapTiming& t = s.c->lastTiming();
            if (t.request != seen && std::isfinite(t.first_pass_ms)) {
                dragFirst.push_back(t.first_pass_ms);
                seen = t.request;
            }
        }
        dragMs = static_cast<double>(drag.elapsed());
        updates = static_cast<double>(shown.count());
        if (!s.waitIdle()) {
            state.SkipWithError("no map");
            break;
        }
        requests = static_cast<double>(s.c->lastTiming().request - before);
        state.SetIterationTime(s.c->lastTiming().complete_ms * 1e-3);
        z = 0.005;
    }
    state.counters["drag_ms"] = dragMs;
    state.counters["requests"] = requests;
    state.counters["requests_shown"] =
        static_cast<double>(dragFirst.size()) / static_cast<double>(state.iterations());
    state.counters["map_updates_shown"] = updates;
    state.counters["drag_first_pass_median_ms"] = median(dragFirst);
    state.counters["drag_first_pass_max_ms"] = maximum(dragFirst);
}
BENCHMARK(HeatmapDrag60Hz)
    ->Arg(128)
    ->Arg(1024)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

//! A 2048 × 2048 map cancelled once its first pass is on show: time = cancel() → finished(false).
void HeatmapCancelLargeMap(benchmark::State& state) {
    Shown s(state);
    int k = 0;
    for (auto _ : state) {
        s.c->setResolution(2048, 2048);
        if (!QTest::qWaitFor([&] { return s.c->result() && s.c->result()->columns() == 2048; }, kWait)) {
            state.SkipWithError("no first pass");
            break;
        }
        QSignalSpy finished(s.c, &HeatmapController::finished);
        QElapsedTimer t;
        t.start();
        s.c->cancel();
        if (!finished.wait(kWait) || finished.first().at(0).toBool()) {
            state.SkipWithError("not cancelled");
            break;
        }
        state.SetIterationTime(static_cast<double>(t.nsecsElapsed()) * 1e-9);
        s.c->setResolution(128 + 8 * (++k % 2), 128); // back to a small map before the next round
        s.waitIdle();
    }
}
BENCHMARK(HeatmapCancelLargeMap)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

//! 60 base_radius changes in one gesture, each with its event processing, every fourth followed by 8 ms of
//! event loop (a fast slider): time = the longest of them, the GUI thread's worst stall.
void HeatmapBurstStall(benchmark::State& state) {
    Shown s(state);
    const ParameterSpec& radius = *findParameter("base_radius");
    for (auto _ : state) {
        const quint64 gesture = s.doc.newGesture();
        double slowest = 0;
        for (int k = 1; k <= 60; ++k) {
            QElapsedTimer t;
            t.start();
            s.doc.setParameter(radius, 0.30 + 0.0005 * k, gesture);
            QCoreApplication::processEvents();
            slowest = std::max(slowest, static_cast<double>(t.nsecsElapsed()) * 1e-9);
            if (k % 4 == 0)
                QTest::qWait(8);
        }
        state.SetIterationTime(slowest);
        s.waitIdle();
        s.doc.setParameter(radius, 0.30, gesture);
        s.waitIdle();
    }
}
BENCHMARK(HeatmapBurstStall)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

} // namespace

int main(int argc, char** argv) {
    // The panel needs no screen and no 3D.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    qputenv("STEWART_RENDER_MODE", "unavailable");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    std::printf("heat map latency, %d worker threads\n", resolveThreadCount(0));
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
