// The Qt6 OpenGL bridge (QOpenGLWidget + vtkGenericOpenGLRenderWindow) on the xcb platform under Xvfb:
// it renders what the off-screen path renders, keeps rendering after re-parenting into another window
// (a new GL context), clears alpha, and turns mouse drags into camera moves.

#include "interactive_view.h"
#include "render_test_support.h"
#include "stewart/test/gui_support.h"
#include "stewart/widgets/render/platform_view.h"
#include "vtk_bridge_widget.h"

#include <QVBoxLayout>
#include <QtTest>
#include <memory>

using namespace stewart;
using namespace stewart::widgets;
using namespace stewart::render_test;

namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 400;

// A top-level window holding `view` at a fixed size.
std::unique_ptr<QWidget> hostWindow(const QString& title) {
    auto window = std::make_unique<QWidget>();
    window->setWindowTitle(title);
    auto* layout = new QVBoxLayout(window.get());
    layout->setContentsMargins(0, 0, 0, 0);
    return window;
}

//! Put `view` into `window`, show it and wait until it is exposed.
bool place(PlatformView* view, QWidget* window) {
    view->setParent(window);
    view->setFixedSize(kWidth, kHeight);
    window->layout()->addWidget(view);
    return stewart::widgets::testing::showExposed(*window);
}

// The bridge's own framebuffer (alpha included), as Qt sees it.
QImage grab(PlatformView* view) {
    return static_cast<InteractivePlatformView*>(view)->bridge()->grabFramebuffer();
}

} // namespace

class TestBridgeWidget : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        QCOMPARE(QGuiApplication::platformName(), QStringLiteral("xcb"));
        // CTest sets LIBGL_ALWAYS_SOFTWARE=1: on a software rasteriser (llvmpipe, or softpipe on a Mesa
        // without LLVM) the automatic choice is the faster off-screen path, and asking for the OpenGL widget
        // still gets it. (The hardware branch cannot run here.)
        const RenderSupport automatic = detectRenderSupport();
        QCOMPARE(automatic.mode, RenderMode::Offscreen);
        QVERIFY2(automatic.reason.contains(QStringLiteral("software-rendered (")),
                 qPrintable(automatic.reason));
        std::unique_ptr<PlatformView> chosen(createPlatformView(nullptr));
        QCOMPARE(chosen->renderMode(), RenderMode::Offscreen);
        QCOMPARE(chosen->renderReason(), automatic.reason);
        qputenv("STEWART_RENDER_MODE", "interactive");
        QCOMPARE(detectRenderMode(), RenderMode::Interactive);
        qunsetenv("STEWART_RENDER_MODE");
        QVERIFY(isSoftwareRenderer(QStringLiteral("llvmpipe (LLVM 15.0.6, 256 bits)")));
        QVERIFY(!isSoftwareRenderer(QStringLiteral("NVIDIA GeForce RTX 3060/PCIe/SSE2")));
        QVERIFY(
            !isSoftwareRenderer(QStringLiteral("AMD Radeon RX 6600 (navy_flounder, LLVM 15.0.6, DRM 3.49)")));
    }

    void rendersLikeTheOffscreenPathAndSurvivesReparenting() {
        const Design d = tabletopDesign();
        Design limited = d;
        // 4 mm of stroke left above home; tilted about x, some legs go over it.
        limited.limits.leg_length_max = stateAt(d, d.homePose()).legs.lengths.maxCoeff() + 0.004;
        const State s = stateAt(limited, Pose{0.0, 0.0, d.home_height, 0.06, 0.0, 0.0});

        auto first = hostWindow("first");
        PlatformView* view = createPlatformView(nullptr, RenderMode::Interactive);
        QCOMPARE(view->renderMode(), RenderMode::Interactive);
        auto* bridge = static_cast<InteractivePlatformView*>(view)->bridge();
        QVERIFY(place(view, first.get()));
        view->setCameraPreset(CameraPreset::Top); // every leg's midpoint in sight
        view->showState(limited, s.legs, s.violated);
        QSignalSpy frames(view, &PlatformView::frameRendered);
        QTRY_VERIFY_WITH_TIMEOUT(frames.count() > 0, 30000); // showState alone leads to a frame on screen
        QCOMPARE(bridge->contextCount(), 1);

        const QImage raw = grab(view);
        QCOMPARE(raw.size(), QSize(kWidth, kHeight));
        int transparent = 0;
        for (int y = 0; y < raw.height(); ++y) {
            for (int x = 0; x < raw.width(); ++x) {
                transparent += qAlpha(raw.pixel(x, y)) != 255 ? 1 : 0;
            }
        }
        QCOMPARE(transparent, 0);

        const QImage on_screen = view->renderImage();
        on_screen.save(outputDirectory() + "/bridge_first.png");
        // A red (violated) and a coloured leg where the projection says they are: no flip, no channel swap.
        int checked_red = 0;
        for (int i = 0; i < kLegCount; ++i) {
            const QColor c = medianColour(on_screen, *view->projectToImage(legMidpoint(d, s.legs, i)));
            QVERIFY2(isRed(c) == s.violated[i],
                     qPrintable(QString("leg %1: %2").arg(i + 1).arg(describe(c))));
            checked_red += s.violated[i] ? 1 : 0;
        }
        QVERIFY(checked_red > 0);

        // The off-screen path renders the same scene to (nearly) the same pixels.
        std::unique_ptr<PlatformView> offscreen(createPlatformView(nullptr, RenderMode::Offscreen));
        offscreen->resize(kWidth, kHeight);
        offscreen->setCameraPreset(CameraPreset::Top);
        offscreen->showState(limited, s.legs, s.violated);
        const QImage reference = offscreen->renderImage();
        reference.save(outputDirectory() + "/bridge_offscreen_reference.png");
        const ImageDifference same = compareImages(on_screen, reference, 24);
        QVERIFY2(same.fraction_over < 0.005,
                 qPrintable(QString("%1 % differ").arg(100 * same.fraction_over)));

        // Into another top-level window: Qt destroys the GL context and makes a new one.
        auto second = hostWindow("second");
        QVERIFY(place(view, second.get()));
        first.reset();
        QTRY_COMPARE_WITH_TIMEOUT(bridge->contextCount(), 2, 30000);
        const QImage after = view->renderImage();
        after.save(outputDirectory() + "/bridge_reparented.png");
        QCOMPARE(after.size(), QSize(kWidth, kHeight));
        const ImageDifference kept = compareImages(on_screen, after, 3);
        QVERIFY2(kept.fraction_over < 0.001,
                 qPrintable(QString("%1 % differ").arg(100 * kept.fraction_over)));

        // And it still follows new states there.
        view->showState(limited, stateAt(limited, limited.homePose()).legs, {});
        QVERIFY(compareImages(after, view->renderImage(), 24).fraction_over > 0.01);
        delete view;
    }

    void mouseDragRotates() {
        const Design d = tabletopDesign();
        auto window = hostWindow("drag");
        PlatformView* view = createPlatformView(nullptr, RenderMode::Interactive);
        QVERIFY(place(view, window.get()));
        view->showState(d, stateAt(d, d.homePose()).legs, {});
        const QImage before = view->renderImage();

        QWidget* target = static_cast<InteractivePlatformView*>(view)->bridge();
        QSignalSpy frames(view, &PlatformView::frameRendered);
        const auto send = [&](QEvent::Type type, QPointF p, Qt::MouseButton button,
                              Qt::MouseButtons buttons) {
            QMouseEvent event(type, p, target->mapToGlobal(p), button, buttons, Qt::NoModifier);
            QCoreApplication::sendEvent(target, &event);
        };
        send(QEvent::MouseButtonPress, {320, 200}, Qt::LeftButton, Qt::LeftButton);
        for (int k = 1; k <= 10; ++k) {
            send(QEvent::MouseMove, {320.0 - 12 * k, 200.0 + 2 * k}, Qt::NoButton, Qt::LeftButton);
        }
        send(QEvent::MouseButtonRelease, {200, 220}, Qt::LeftButton, Qt::NoButton);
        QTRY_VERIFY_WITH_TIMEOUT(frames.count() > 0,
                                 30000); // interaction repaints without anyone calling renderImage
        const QImage rotated = view->renderImage();
        rotated.save(outputDirectory() + "/bridge_rotated.png");
        QVERIFY(compareImages(before, rotated, 24).fraction_over > 0.05);

        view->resetCamera();
        QVERIFY(compareImages(before, view->renderImage(), 3).fraction_over < 0.001);
        delete view;
    }
};

QTEST_MAIN(TestBridgeWidget)
#include "test_bridge_widget.moc"
