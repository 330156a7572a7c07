// Time per 3D frame of the platform view while a pose slider moves (not a test: it prints, it asserts
// nothing).
//
//   xvfb-run -a -s "-screen 0 1600x1000x24" env LIBGL_ALWAYS_SOFTWARE=1
//       build/render/tests/render/stewart-render-bench [--mode interactive|offscreen|offscreen-window]
//       [--frames N] [--size WxH]
//       [--save last-frame.png]   (one command line)
//
// Per frame: a new pose (a sweep of x, z and rz), inverse kinematics, showState (scene update), then
//   interactive: QWidget::repaint() of the QOpenGLWidget (VTK render + blit + Qt's composition and swap),
//   offscreen:   renderImage() (VTK render into its own window + read back into a QImage).
// Prints the median, 95th percentile and maximum [ms] of the scene update, of the VTK part (until the view's
// frameRendered signal) and of the whole frame.

#include "stewart/kinematics/limits.h"
#include "stewart/model/design.h"
#include "stewart/widgets/render/platform_view.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QVBoxLayout>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

using namespace stewart;
using namespace stewart::widgets;

namespace {

struct Stats {
    double median = 0.0;
    double p95 = 0.0;
    double max = 0.0;
};

Stats stats(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) {
        return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
    };
    return {at(0.5), at(0.95), v.back()};
}

} // namespace

int main(int argc, char** argv) {
    QString mode_name = "interactive";
    int frames = 300;
    QSize size(1280, 800);
    QString save;
    for (int i = 1; i < argc; ++i) {
        const QString a = QString::fromLocal8Bit(argv[i]);
        const QString next = i + 1 < argc ? QString::fromLocal8Bit(argv[i + 1]) : QString();
        if (a == "--mode") {
            mode_name = next;
            ++i;
        } else if (a == "--frames") {
            frames = next.toInt();
            ++i;
        } else if (a == "--save") {
            save = next;
            ++i;
        } else if (a == "--size") {
            const auto parts = next.split('x');
            size = QSize(parts.value(0).toInt(), parts.value(1).toInt());
            ++i;
        } else {
            std::fprintf(stderr,
                         "usage: %s [--mode interactive|offscreen|offscreen-window] [--frames N] [--size "
                         "WxH] [--save PNG]\n",
                         argv[0]);
            return 2;
        }
    }
    // offscreen-window: the off-screen view painted into a window of the xcb platform (what a desktop
    // without hardware OpenGL could use instead of the bridge); timed through repaint() like interactive.
    const bool in_window = mode_name != "offscreen";
    const RenderMode wanted = mode_name == "interactive" ? RenderMode::Interactive : RenderMode::Offscreen;
    if (!in_window) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    prepareOpenGLDefaults();
    QApplication app(argc, argv);

    QWidget window;
    auto* layout = new QVBoxLayout(&window);
    layout->setContentsMargins(0, 0, 0, 0);
    PlatformView* view = createPlatformView(&window, wanted);
    if (view->renderMode() != wanted) {
        std::fprintf(stderr, "cannot render %s here (%s)\n", qPrintable(mode_name),
                     qPrintable(detectRenderSupport().reason));
        return 1;
    }
    view->setFixedSize(size);
    layout->addWidget(view);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) {
        std::fprintf(stderr, "window not exposed\n");
        return 1;
    }

    const Design design = tabletopDesign();
    LegState legs;
    std::vector<Violation> violations;
    std::vector<double> update_ms;
    std::vector<double> render_ms;
    std::vector<double> frame_ms;
    QElapsedTimer timer;
    double rendered = 0.0;
    // End of the VTK part of the frame: render + blit (interactive) or render + read back (offscreen).
    QObject::connect(view, &PlatformView::frameRendered,
                     [&] { rendered = static_cast<double>(timer.nsecsElapsed()) * 1e-6; });
    const int warmup = 10;
    for (int k = 0; k < frames + warmup; ++k) {
        const double phase = 2.0 * M_PI * k / 120.0;
        const Pose pose{
            0.02 * std::sin(phase), 0.0, design.home_height + 0.015 * std::sin(2 * phase), 0.0, 0.0,
            0.1 * std::cos(phase)};
        timer.start();
        rendered = 0.0;
        inverseKinematics(design, pose, legs);
        violations.clear();
        collectViolations(design, legs, violations);
        std::array<bool, 6> violated{};
        for (const auto& v : violations) {
            violated[static_cast<std::size_t>(v.leg - 1)] = true;
        }
        view->showState(design, legs, violated);
        const double updated = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
        if (in_window) {
            view->repaint();
        } else {
            (void)view->renderImage();
        }
        const double total = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
        if (k >= warmup) {
            update_ms.push_back(updated);
            render_ms.push_back(rendered - updated);
            frame_ms.push_back(total);
        }
    }
    const QImage last = view->renderImage();
    if (!save.isEmpty()) {
        last.save(save);
    }
    const Stats u = stats(update_ms);
    const Stats r = stats(render_ms);
    const Stats f = stats(frame_ms);
    std::printf("mode %s, %dx%d device pixels, %d frames (after %d warm-up), platform %s\n",
                qPrintable(mode_name), last.width(), last.height(), frames, warmup,
                qPrintable(QGuiApplication::platformName()));
    std::printf("scene update (IK + showState): median %.3f ms, p95 %.3f ms, max %.3f ms\n", u.median, u.p95,
                u.max);
    std::printf("VTK render + %s: median %.2f ms, p95 %.2f ms, max %.2f ms\n",
                wanted == RenderMode::Interactive ? "blit     " : "read back", r.median, r.p95, r.max);
    std::printf(
        "whole frame:                   median %.2f ms, p95 %.2f ms, max %.2f ms (%.1f frames/s at median)\n",
        f.median, f.p95, f.max, 1000.0 / f.median);
    return 0;
}
