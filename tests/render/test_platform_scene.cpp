// The VTK scene through the off-screen view (QT_QPA_PLATFORM=offscreen under Xvfb): what is drawn where,
// baselines, colours, camera presets, scaling, mouse interaction, and the choice of render mode.

#include "platform_scene.h"
#include "render_test_support.h"
#include "stewart/test/gui_support.h"
#include "stewart/widgets/render/platform_view.h"

#include <Eigen/Geometry>
#include <QLabel>
#include <QPainter>
#include <QPolygonF>
#include <QtTest>
#include <memory>

using namespace stewart;
using namespace stewart::widgets;
using namespace stewart::render_test;

Q_DECLARE_METATYPE(stewart::Pose)

namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 400;

std::unique_ptr<PlatformView> makeOffscreenView() {
    std::unique_ptr<PlatformView> view(createPlatformView(nullptr, RenderMode::Offscreen));
    view->resize(kWidth, kHeight);
    return view;
}

Pose offset(const Design& d, double x, double y, double dz, double rx, double ry, double rz) {
    return Pose{x, y, d.home_height + dz, rx, ry, rz};
}

Design scaled(Design d, double k) {
    d.symmetric.base_radius *= k;
    d.symmetric.platform_radius *= k;
    d.home_height *= k;
    d.weighting_length *= k;
    d.limits.leg_length_min *= k;
    d.limits.leg_length_max *= k;
    d.limits.leg_diameter *= k;
    for (Plate* plate : {&d.plates.base, &d.plates.platform}) {
        plate->thickness *= k;
        plate->rim *= k;
    }
    d.updateJoints();
    return d;
}

// Convex hull (Andrew's monotone chain), counter-clockwise.
QPolygonF convexHull(std::vector<QPointF> points) {
    std::sort(points.begin(), points.end(),
              [](QPointF a, QPointF b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    const auto cross = [](QPointF o, QPointF a, QPointF b) {
        return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
    };
    std::vector<QPointF> hull(2 * points.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) {
            --k;
        }
        hull[k++] = points[i];
    }
    for (std::size_t i = points.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0) {
            --k;
        }
        hull[k++] = points[i - 1];
    }
    hull.resize(k > 0 ? k - 1 : 0);
    return QPolygonF(QList<QPointF>(hull.begin(), hull.end()));
}

// Pixels that may change between poses: every moving part (legs, platform joints, top plate, platform axes,
// leg numbers) of each pose, painted generously into a mask.
QImage movingMask(const PlatformView& view, const Design& d,
                  const std::vector<std::pair<Pose, LegState>>& states) {
    QImage mask(kWidth, kHeight, QImage::Format_Grayscale8);
    mask.fill(0);
    QPainter p(&mask);
    p.setRenderHint(QPainter::Antialiasing, false);
    const auto project = [&](const Vector3& x) {
        const auto q = view.projectToImage(x);
        return q ? *q : QPointF(-1e4, -1e4);
    };
    const double s = std::max(d.symmetric.base_radius, d.symmetric.platform_radius);
    for (const auto& [pose, legs] : states) {
        p.setPen(QPen(Qt::white, 30, Qt::SolidLine, Qt::RoundCap));
        for (int i = 0; i < kLegCount; ++i) {
            p.drawLine(project(d.base_joints.col(i)), project(legs.platform_joints_in_base.col(i)));
            p.setBrush(Qt::white);
            const Vector3 label = d.base_joints.col(i) + 0.68 * legs.vectors.col(i);
            p.drawEllipse(project(label), 45, 45);
        }
        // The top plate's silhouette (a convex cylinder): hull of both faces' rims.
        const Matrix3 r = pose.rotation();
        const Vector3 t = pose.translation();
        std::vector<QPointF> rim;
        for (int k = 0; k < 72; ++k) {
            const double a = 2.0 * M_PI * k / 72.0;
            for (const double z : {0.0, 0.06 * s}) {
                const Vector3 local(1.25 * d.symmetric.platform_radius * std::cos(a),
                                    1.25 * d.symmetric.platform_radius * std::sin(a), z);
                rim.push_back(project(r * local + t));
            }
        }
        p.setPen(QPen(Qt::white, 10));
        p.drawPolygon(convexHull(rim));
        // Platform axes (x, y, z): up to 1.3 plate radii long.
        p.setPen(QPen(Qt::white, 24, Qt::SolidLine, Qt::RoundCap));
        for (int k = 0; k < 3; ++k) {
            p.drawLine(project(t), project(t + r.col(k) * 1.4 * (d.symmetric.platform_radius + 0.1 * s)));
        }
    }
    return mask;
}

} // namespace

class TestPlatformScene : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        QCOMPARE(QGuiApplication::platformName(), QStringLiteral("offscreen"));
        // The suite runs under Xvfb: the off-screen VTK path is what this platform gets.
        QCOMPARE(detectRenderMode(), RenderMode::Offscreen);
    }

    void helpers() {
        // Viridis end points; nothing in the map is red.
        QCOMPARE(gridSpacing(0.30), 0.1);
        QCOMPARE(gridSpacing(0.30e-3), 0.1e-3);
        QCOMPARE(gridSpacing(2.0), 0.5);
        QCOMPARE(QString::fromStdString(formatLength(0.1)), QStringLiteral("100 mm"));
        QCOMPARE(QString::fromStdString(formatLength(2e-4)), QStringLiteral("200 \u00b5m"));
        QCOMPARE(QString::fromStdString(formatLength(100.0)), QStringLiteral("100 m"));
        const auto low = colour(strokeColour(0.0));
        const auto high = colour(strokeColour(1.0));
        QVERIFY(low.blue() > low.red() && low.green() < 20);
        QVERIFY(high.red() > 240 && high.green() > 220 && high.blue() < 50);
        for (int k = 0; k <= 100; ++k) {
            QVERIFY2(!isRed(colour(strokeColour(k / 100.0))), qPrintable(QString::number(k)));
        }
    }

    void renderModeOverrides() {
        qputenv("STEWART_RENDER_MODE", "unavailable");
        QCOMPARE(detectRenderMode(), RenderMode::Unavailable);
        std::unique_ptr<PlatformView> off(createPlatformView(nullptr));
        QCOMPARE(off->renderMode(), RenderMode::Unavailable);
        QVERIFY(off->renderImage().isNull());
        // Interactive cannot be had on the offscreen platform (Qt would crash): lowered, not obeyed.
        qputenv("STEWART_RENDER_MODE", "interactive");
        QCOMPARE(detectRenderMode(), RenderMode::Offscreen);
        std::unique_ptr<PlatformView> lowered(createPlatformView(nullptr, RenderMode::Interactive));
        QCOMPARE(lowered->renderMode(), RenderMode::Offscreen);
        qputenv("STEWART_RENDER_MODE", "sideways");
        QTest::ignoreMessage(QtWarningMsg, QRegularExpression("STEWART_RENDER_MODE=sideways.*ignored"));
        QCOMPARE(detectRenderMode(), RenderMode::Offscreen);
        qunsetenv("STEWART_RENDER_MODE");
    }

    void unavailableWithoutDisplay() {
        const QByteArray display = qgetenv("DISPLAY");
        qputenv("DISPLAY", ":9999");
        const RenderSupport none = detectRenderSupport();
        std::unique_ptr<PlatformView> view(createPlatformView(nullptr, RenderMode::Offscreen));
        qunsetenv("DISPLAY");
        const RenderSupport unset = detectRenderSupport();
        qputenv("DISPLAY", display);

        QCOMPARE(none.mode, RenderMode::Unavailable);
        QVERIFY2(none.reason.contains("no X display") && none.reason.contains(":9999"),
                 qPrintable(none.reason));
        QCOMPARE(unset.mode, RenderMode::Unavailable);
        QVERIFY2(unset.reason.contains("DISPLAY is not set"), qPrintable(unset.reason));
        // Asked for VTK without a display: a label, and VTK never touched X (else this process had aborted).
        QCOMPARE(view->renderMode(), RenderMode::Unavailable);
        QVERIFY(view->renderImage().isNull());
        const auto labels = view->findChildren<QLabel*>();
        QCOMPARE(labels.size(), 1);
        QVERIFY2(labels.front()->text().startsWith("3D view unavailable: no X display"),
                 qPrintable(labels.front()->text()));
    }

    void posesDifferWhereLegsMoved() {
        const Design d = tabletopDesign();
        auto view = makeOffscreenView();
        const Pose home = d.homePose();
        const Pose moved = offset(d, 0.05, 0.0, 0.03, 0.0, 0.0, 0.0);
        const State a = stateAt(d, home);
        const State b = stateAt(d, moved);

        view->showState(d, a.legs, {});
        const QImage image_a = view->renderImage();
        std::array<QPointF, 6> mid_a;
        for (int i = 0; i < kLegCount; ++i) {
            mid_a[i] = *view->projectToImage(legMidpoint(d, a.legs, i));
        }
        view->showState(d, b.legs, {});
        const QImage image_b = view->renderImage();
        QCOMPARE(image_a.size(), QSize(kWidth, kHeight));
        image_a.save(outputDirectory() + "/poses_a.png");
        image_b.save(outputDirectory() + "/poses_b.png");

        for (int i = 0; i < kLegCount; ++i) {
            const QPointF mid_b = *view->projectToImage(legMidpoint(d, b.legs, i));
            const double moved_px = std::hypot(mid_b.x() - mid_a[i].x(), mid_b.y() - mid_a[i].y());
            QVERIFY2(moved_px > 8.0, qPrintable(QString("leg %1 moved only %2 px").arg(i + 1).arg(moved_px)));
            // Where the leg was and where it is now, the picture changed.
            for (const QPointF at : {mid_a[i], mid_b}) {
                const QColor ca = medianColour(image_a, at);
                const QColor cb = medianColour(image_b, at);
                const int diff = pixelDifference(ca.rgb(), cb.rgb());
                QVERIFY2(diff > 25, qPrintable(QString("leg %1 at (%2, %3): %4 vs %5")
                                                   .arg(i + 1)
                                                   .arg(at.x())
                                                   .arg(at.y())
                                                   .arg(describe(ca), describe(cb))));
            }
        }

        // Everywhere nothing moved (base plate, base joints' surroundings, grid, labels of the grid and
        // colour bar) the two pictures are the same.
        const QImage mask = movingMask(*view, d, {{home, a.legs}, {moved, b.legs}});
        mask.save(outputDirectory() + "/poses_mask.png");
        long long outside = 0;
        long long changed = 0;
        for (int y = 0; y < kHeight; ++y) {
            for (int x = 0; x < kWidth; ++x) {
                if (qGray(mask.pixel(x, y)) != 0) {
                    continue;
                }
                ++outside;
                changed += pixelDifference(image_a.pixel(x, y), image_b.pixel(x, y)) > 3 ? 1 : 0;
            }
        }
        QVERIFY2(outside > kWidth * kHeight / 3, qPrintable(QString::number(outside)));
        QVERIFY2(changed <= outside / 1000,
                 qPrintable(QString("%1 of %2 static pixels changed").arg(changed).arg(outside)));
    }

    void baselineImages_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<Pose>("pose");
        QTest::addColumn<int>("preset");
        QTest::addColumn<double>("max_length");
        const Design d = tabletopDesign();
        QTest::newRow("home isometric")
            << "tabletop_home_isometric" << d.homePose() << static_cast<int>(CameraPreset::Isometric)
            << d.limits.leg_length_max;
        // Tilted with a tightened limit: some legs are over it (red), the others in the colour map.
        QTest::newRow("tilted isometric")
            << "tabletop_tilted_isometric" << offset(d, 0.02, -0.01, 0.01, 0.06, -0.04, 0.12)
            << static_cast<int>(CameraPreset::Isometric) << 0.375;
        QTest::newRow("tilted top") << "tabletop_tilted_top"
                                    << offset(d, 0.02, -0.01, 0.01, 0.06, -0.04, 0.12)
                                    << static_cast<int>(CameraPreset::Top) << 0.375;
    }

    void baselineImages() {
        QFETCH(QString, name);
        QFETCH(Pose, pose);
        QFETCH(int, preset);
        QFETCH(double, max_length);
        Design d = tabletopDesign();
        d.limits.leg_length_max = max_length;
        const State s = stateAt(d, pose);
        auto view = makeOffscreenView();
        view->setCameraPreset(static_cast<CameraPreset>(preset));
        view->showState(d, s.legs, s.violated);
        QString message;
        QVERIFY2(matchesBaseline(view->renderImage(), name, BaselineThreshold{}, message),
                 qPrintable(message));
    }

    void violatedLegIsDrawnRed() {
        Design d = tabletopDesign();
        const LegState home = stateAt(d, d.homePose()).legs;
        d.limits.leg_length_max = home.lengths.maxCoeff() + 0.004; // 4 mm of stroke left above home
        const State s = stateAt(d, offset(d, 0.0, 0.0, 0.0, 0.06, 0.0, 0.0));
        const int red_count = static_cast<int>(std::count(s.violated.begin(), s.violated.end(), true));
        QVERIFY2(red_count > 0 && red_count < 6, qPrintable(QString::number(red_count)));

        auto view = makeOffscreenView();
        // From the top every leg's midpoint is in sight (isometric views hide some behind other legs).
        view->setCameraPreset(CameraPreset::Top);
        view->showState(d, s.legs, s.violated);
        const QImage image = view->renderImage();
        image.save(outputDirectory() + "/violated.png");
        for (int i = 0; i < kLegCount; ++i) {
            const QPointF at = *view->projectToImage(legMidpoint(d, s.legs, i));
            const QColor c = medianColour(image, at);
            QVERIFY2(isRed(c) == s.violated[i],
                     qPrintable(QString("leg %1 (%2) at (%3, %4) is %5")
                                    .arg(i + 1)
                                    .arg(s.violated[i] ? "violated" : "within limits")
                                    .arg(at.x())
                                    .arg(at.y())
                                    .arg(describe(c))));
        }
        // The same legs, the limits obeyed: no red anywhere on them.
        view->showState(d, s.legs, {});
        const QImage fine = view->renderImage();
        for (int i = 0; i < kLegCount; ++i) {
            QVERIFY(!isRed(medianColour(fine, *view->projectToImage(legMidpoint(d, s.legs, i)))));
        }
    }

    void legDiameterIsDrawn() {
        // limits.leg_diameter (the interference check's) is the body's diameter on screen: 14 mm beside a
        // leg's axis is leg with a 40 mm leg and background with the default (0 = unset, 9 mm radius here).
        Design d = tabletopDesign();
        const State s = stateAt(d, d.homePose());
        const Vector3 mid = legMidpoint(d, s.legs, 0);
        const Vector3 n = s.legs.unit_vectors.col(0);
        const Vector3 side = n.cross(Vector3::UnitZ()).normalized();
        for (const double diameter : {0.0, 0.04}) {
            d.limits.leg_diameter = diameter;
            auto view = makeOffscreenView();
            view->setCameraPreset(CameraPreset::Top);
            view->showState(d, s.legs, {});
            const QImage image = view->renderImage();
            const QColor axis = medianColour(image, *view->projectToImage(mid), 1);
            const QColor beside = medianColour(image, *view->projectToImage(mid + 0.014 * side), 1);
            // The stroke colour at 53 % is teal: green well above red; the plates and grid are grey.
            const auto teal = [](const QColor& c) { return c.green() - c.red() > 40; };
            QVERIFY(teal(axis));
            QVERIFY2(teal(beside) == (diameter > 0),
                     qPrintable(QString("diameter %1: axis %2, 14 mm beside %3")
                                    .arg(diameter)
                                    .arg(describe(axis), describe(beside))));
        }
    }

    void cameraPresetsLookAlongTheirAxes() {
        const Design d = tabletopDesign();
        const State s = stateAt(d, d.homePose());
        auto view = makeOffscreenView();
        view->showState(d, s.legs, {});
        const auto at = [&](double x, double y, double z) { return *view->projectToImage(Vector3(x, y, z)); };
        const auto text = [](QPointF p) {
            return QString("(%1, %2)").arg(p.x(), 0, 'f', 1).arg(p.y(), 0, 'f', 1);
        };
        const double h = d.home_height;
        const double e = 0.1;
        // `along` projects onto `o`; `right` lies right of it and `up` above it in the image.
        const auto check = [&](const char* name, Vector3 o, Vector3 along, Vector3 right, Vector3 up) {
            const QPointF po = at(o.x(), o.y(), o.z());
            const QPointF pa = at(along.x(), along.y(), along.z());
            const QPointF pr = at(right.x(), right.y(), right.z());
            const QPointF pu = at(up.x(), up.y(), up.z());
            const QString where = QString("%1: o %2, along %3, right %4, up %5")
                                      .arg(name, text(po), text(pa), text(pr), text(pu));
            QVERIFY2(QLineF(po, pa).length() < 0.5, qPrintable(where));
            QVERIFY2(pr.x() > po.x() + 10 && std::abs(pr.y() - po.y()) < 0.5, qPrintable(where));
            QVERIFY2(pu.y() < po.y() - 10 && std::abs(pu.x() - po.x()) < 0.5, qPrintable(where));
        };
        view->setCameraPreset(CameraPreset::Top); // down −z: +x right, +y up in the image
        check("top", {0, 0, 0}, {0, 0, h}, {e, 0, 0}, {0, e, 0});
        view->setCameraPreset(CameraPreset::Front); // along +y: +x right, +z up
        check("front", {0, 0, h / 2}, {0, e, h / 2}, {e, 0, h / 2}, {0, 0, h / 2 + e});
        view->setCameraPreset(CameraPreset::Side); // along −x: +y right, +z up
        check("side", {0, 0, h / 2}, {e, 0, h / 2}, {0, e, h / 2}, {0, 0, h / 2 + e});

        for (const auto preset :
             {CameraPreset::Isometric, CameraPreset::Top, CameraPreset::Front, CameraPreset::Side}) {
            view->setCameraPreset(preset);
            // Framed: every joint is inside the picture, and the mechanism is not a speck.
            QRectF joints;
            for (int i = 0; i < kLegCount; ++i) {
                for (const Vector3& j :
                     {Vector3(d.base_joints.col(i)), Vector3(s.legs.platform_joints_in_base.col(i))}) {
                    const QPointF p = *view->projectToImage(j);
                    QVERIFY2(
                        QRectF(0, 0, kWidth, kHeight).contains(p),
                        qPrintable(
                            QString("preset %1: joint at %2").arg(static_cast<int>(preset)).arg(text(p))));
                    joints =
                        joints.isNull() ? QRectF(p, QSizeF(1, 1)) : joints.united(QRectF(p, QSizeF(1, 1)));
                }
            }
            QVERIFY2(std::max(joints.width(), joints.height()) > 0.5 * kHeight,
                     qPrintable(QString::number(std::max(joints.width(), joints.height()))));
        }
        view->resetCamera(); // isometric: z is not along the line of sight, x points right and towards us
        QVERIFY(QLineF(at(0, 0, 0), at(0, 0, h)).length() > 20);
        QVERIFY(at(e, 0, 0).x() > at(0, 0, 0).x() + 10);
    }

    void tinyAndHugeDesignsLookTheSame() {
        const Design d = tabletopDesign();
        const Pose pose = offset(d, 0.02, -0.01, 0.01, 0.06, -0.04, 0.12);
        auto view = makeOffscreenView();
        view->showState(d, stateAt(d, pose).legs, {});
        const QImage reference = view->renderImage();
        for (const double k : {1e-3, 1e3}) {
            const Design ds = scaled(d, k);
            Pose ps = pose;
            ps.x *= k;
            ps.y *= k;
            ps.z *= k;
            auto other = makeOffscreenView();
            other->showState(ds, stateAt(ds, ps).legs, {});
            const QImage image = other->renderImage();
            image.save(outputDirectory() + QString("/scaled_%1.png").arg(k));
            // Only the grid's printed spacing differs ("grid 100 mm" / "100 µm" / "100 m").
            const ImageDifference diff = compareImages(reference, image, 24);
            QVERIFY2(diff.fraction_over < 0.004,
                     qPrintable(QString("scale %1: %2 % differ").arg(k).arg(100 * diff.fraction_over)));
        }
    }

    void mouseDragRotatesAndResetRestores() {
        const Design d = tabletopDesign();
        auto view = makeOffscreenView();
        QVERIFY(stewart::widgets::testing::showExposed(*view));
        view->showState(d, stateAt(d, d.homePose()).legs, {});
        const QImage before = view->renderImage();
        const QPointF origin_before = *view->projectToImage(Vector3(0, 0, d.home_height));

        QSignalSpy frames(view.get(), &PlatformView::frameRendered);
        const auto send = [&](QEvent::Type type, QPointF p, Qt::MouseButton button,
                              Qt::MouseButtons buttons) {
            QMouseEvent event(type, p, view->mapToGlobal(p), button, buttons, Qt::NoModifier);
            QCoreApplication::sendEvent(view.get(), &event);
        };
        send(QEvent::MouseButtonPress, {320, 200}, Qt::LeftButton, Qt::LeftButton);
        for (int k = 1; k <= 10; ++k) {
            send(QEvent::MouseMove, {320.0 + 10 * k, 200.0 + 3 * k}, Qt::NoButton, Qt::LeftButton);
        }
        send(QEvent::MouseButtonRelease, {420, 230}, Qt::LeftButton, Qt::NoButton);
        QTRY_VERIFY_WITH_TIMEOUT(frames.count() > 0,
                                 30000); // the interactor's renders reach the widget as repaints
        const QImage rotated = view->renderImage();
        QVERIFY2(compareImages(before, rotated, 24).fraction_over > 0.05, "dragging did not rotate the view");
        QVERIFY(QLineF(origin_before, *view->projectToImage(Vector3(0, 0, d.home_height))).length() > 5);

        QWheelEvent wheel({320, 200}, view->mapToGlobal(QPointF(320, 200)), {}, {0, 120}, Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QCoreApplication::sendEvent(view.get(), &wheel);
        QVERIFY(compareImages(rotated, view->renderImage(), 24).fraction_over > 0.05);

        // 'r' (and resetCamera) go back to the framed isometric view.
        QTest::keyClick(view.get(), Qt::Key_R);
        const QImage reset = view->renderImage();
        QVERIFY2(compareImages(before, reset, 3).fraction_over < 0.001, "key 'r' did not reset the camera");
    }

private:
    static QColor colour(const std::array<double, 3>& c) {
        return QColor::fromRgbF(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
    }
};

QTEST_MAIN(TestPlatformScene)
#include "test_platform_scene.moc"
