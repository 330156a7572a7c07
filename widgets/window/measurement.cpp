#include "measurement.h"

#include "stewart/widgets/panels/design_panel.h"
#include "stewart/widgets/panels/pose_panel.h"
#include "stewart/widgets/window/main_window.h"
#include "stewart/widgets/workspace/shape_controller.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QFile>
#include <QGuiApplication>
#include <QSlider>
#include <QTextStream>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace stewart::widgets {

namespace {

struct Stats {
    double median_ms = 0.0;
    double p95_ms = 0.0;
    double max_ms = 0.0;
};

Stats stats(std::vector<double> samples_ms) {
    if (samples_ms.empty())
        return {};
    std::sort(samples_ms.begin(), samples_ms.end());
    auto at = [&](double q) {
        const auto i = static_cast<std::size_t>(q * static_cast<double>(samples_ms.size() - 1) + 0.5);
        return samples_ms[std::min(i, samples_ms.size() - 1)];
    };
    return {at(0.5), at(0.95), samples_ms.back()};
}

//! Milliseconds since the process started, from /proc (Linux), or -1.
double processAgeMs() {
    QFile stat(QStringLiteral("/proc/self/stat"));
    QFile uptime(QStringLiteral("/proc/uptime"));
    if (!stat.open(QIODevice::ReadOnly) || !uptime.open(QIODevice::ReadOnly))
        return -1.0;
    const QString line = QString::fromLatin1(stat.readAll());
    // Fields after the command name (which may hold spaces) start after the last ')'.
    const QStringList fields = line.mid(line.lastIndexOf(QLatin1Char(')')) + 2).split(QLatin1Char(' '));
    if (fields.size() < 20)
        return -1.0;
    const double start_ticks = fields[19].toDouble(); // field 22 of the file: starttime
    const double up_s = QString::fromLatin1(uptime.readAll()).split(QLatin1Char(' ')).value(0).toDouble();
    const double ticks_per_s = 100.0; // sysconf(_SC_CLK_TCK) on Linux
    return (up_s - start_ticks / ticks_per_s) * 1000.0;
}

//! A scripted drag over `slider`: press, `steps` value changes from one end towards the other, release.
void drag(MainWindow& window, QSlider* slider, int steps, const char* what) {
    PlatformView* view = window.platformView();
    const bool renders = view->renderMode() != RenderMode::Unavailable;
    int frames = 0;
    const auto connection = QObject::connect(view, &PlatformView::frameRendered, [&frames] { ++frames; });
    std::vector<double> readouts;
    std::vector<double> rendered;
    QElapsedTimer timer;
    const int from = slider->minimum() + (slider->maximum() - slider->minimum()) / 4;
    const int to = slider->maximum() - (slider->maximum() - slider->minimum()) / 4;
    slider->setSliderDown(true);
    for (int i = 0; i < steps; ++i) {
        const int position = from + (to - from) * i / std::max(1, steps - 1);
        const int before = frames;
        timer.start();
        slider->setValue(position); // document → core evaluation → readouts → 3D showState, synchronously
        readouts.push_back(static_cast<double>(timer.nsecsElapsed()) / 1e6);
        if (renders) {
            QElapsedTimer wait;
            wait.start();
            while (frames == before && wait.elapsed() < 2000)
                QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
            rendered.push_back(static_cast<double>(timer.nsecsElapsed()) / 1e6);
        } else {
            QCoreApplication::processEvents();
        }
    }
    slider->setSliderDown(false);
    QObject::disconnect(connection);
    const Stats r = stats(readouts);
    std::printf("drag %-16s %d steps: slider -> readouts  median %.3f ms  p95 %.3f ms  max %.3f ms\n", what,
                steps, r.median_ms, r.p95_ms, r.max_ms);
    if (renders) {
        const Stats f = stats(rendered);
        std::printf("drag %-16s %d steps: slider -> 3D frame  median %.3f ms  p95 %.3f ms  max %.3f ms\n",
                    what, steps, f.median_ms, f.p95_ms, f.max_ms);
    }
}

} // namespace

bool waitForWorkspace(MainWindow& window, int timeout_ms) {
    WorkspaceShapeController* shape = window.workspaceShape();
    QElapsedTimer timer;
    timer.start();
    while (shape->display() != WorkspaceDisplay::Hidden &&
           (shape->isRunning() || (!shape->grid() && shape->problems().empty()))) {
        if (timer.elapsed() > timeout_ms)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    return true;
}

bool waitForFrame(MainWindow& window, int timeout_ms) {
    PlatformView* view = window.platformView();
    if (view == nullptr || view->renderMode() == RenderMode::Unavailable)
        return false;
    QEventLoop loop;
    bool rendered = false;
    const auto c = QObject::connect(view, &PlatformView::frameRendered, &loop, [&] {
        rendered = true;
        loop.quit();
    });
    QTimer::singleShot(timeout_ms, &loop, &QEventLoop::quit);
    view->update();
    loop.exec();
    QObject::disconnect(c);
    return rendered;
}

int runMeasurements(MainWindow& window, const QElapsedTimer& since_start) {
    const bool framed = waitForFrame(window, 20000);
    const double main_ms = static_cast<double>(since_start.nsecsElapsed()) / 1e6;
    const double process_ms = processAgeMs();
    std::printf("platform: %s, 3D: %s\n", qPrintable(QGuiApplication::platformName()),
                window.platformView()->renderMode() == RenderMode::Interactive ? "interactive"
                : window.platformView()->renderMode() == RenderMode::Offscreen ? "offscreen"
                                                                               : "unavailable");
    std::printf("start-up to first 3D frame%s: %.1f ms since main(), %.1f ms since process start\n",
                framed ? "" : " (no frame rendered)", main_ms, process_ms);
    drag(window, window.posePanel()->slider(0), 200, "pose x");
    drag(window, window.posePanel()->slider(4), 200, "pose ry");
    drag(window, window.designPanel()->slider("platform_radius"), 200, "platform_radius");
    drag(window, window.designPanel()->slider("home_height"), 200, "home_height");
    std::fflush(stdout);
    return 0;
}

} // namespace stewart::widgets
