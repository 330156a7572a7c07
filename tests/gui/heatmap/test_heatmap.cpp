// The workspace heat map over a DesignDocument: the map is the core's (cells compared with evaluatePose), it
// recomputes when the metric, the axes or the document change, a click moves the pose or the design there
// (one undo step), Cancel stops a 2048 × 2048 map early, a burst of changes never blocks the event loop and
// ends with the map of the final design, the CSV export reads back to the same numbers, no text says
// "nan"/"inf", and the colour map is viridis. Writes a picture of the panel to the build folder
// (heatmap-panel.png). Nothing here is timed: the latency while dragging, the time a cancel takes and the
// GUI thread's longest stall are measured by tests/benchmarks/bench_heatmap.cpp (docs/heatmap.md).

#include "stewart/io/workspace_json.h"
#include "stewart/test/file_dialog.h"
#include "stewart/test/gui_support.h"
#include "stewart/test/map_oracle.h"
#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/heatmap/colormap.h"
#include "stewart/widgets/heatmap/controller.h"
#include "stewart/widgets/heatmap/labels.h"
#include "stewart/widgets/heatmap/panel.h"
#include "stewart/widgets/heatmap/view.h"
#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/window/main_window.h"

#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QImage>
#include <QMenu>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QXmlStreamReader>
#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace stewart;
using namespace stewart::widgets;
using stewart::test::coreMetric;
using stewart::widgets::testing::runIdlePeriod;
using stewart::widgets::testing::showExposed;
using workspace::MapAxis;
using workspace::MapMetric;

namespace {

constexpr int kWait = 120000; // [ms]: a busy 2-core machine

void loadTabletop(DesignDocument& doc) {
    const QString path = findShippedDesign(QStringLiteral("tabletop-sos.stewart.json"));
    QVERIFY2(!path.isEmpty(), "resources/designs/tabletop-sos.stewart.json not found");
    const Problems problems = doc.open(path);
    QVERIFY2(problems.empty(), qPrintable(formatProblems(problems)));
}

MapAxis axis(std::string_view name, double minimum, double maximum, int count) {
    auto a = workspace::makeMapAxis(name, minimum, maximum, count);
    if (!a.ok())
        qFatal("bad axis %s", std::string(name).c_str());
    return *a.value;
}

//! Change the settings and wait until the map of the new settings is complete.
bool applyAndWait(HeatmapController& c, const HeatmapSettings& s) {
    QSignalSpy finished(&c, &HeatmapController::finished);
    c.setSettings(s);
    if (!finished.wait(kWait))
        return false;
    return finished.last().at(0).toBool() && c.result() && c.result()->complete();
}

//! Wait until the latest request has ended (a document change starts one on the next event-loop turn).
bool waitIdle(HeatmapController& c) {
    return QTest::qWaitFor([&] { return !c.isRunning() && c.lastTiming().request != 0; }, kWait);
}

//! A few cells of the map on show against evaluatePose at the cell's pose (pose axes only).
void verifyCellsMatchCore(const HeatmapController& c) {
    const auto result = c.result();
    QVERIFY(result && result->complete());
    const workspace::MapSpec& spec = result->spec();
    QVERIFY(spec.pose.has_value());
    const int columns = result->columns();
    const int rows = result->rows();
    const std::pair<int, int> cells[] = {{0, 0},           {columns - 1, rows - 1}, {columns / 2, rows / 2},
                                         {columns / 3, 1}, {1, rows / 4},           {columns - 2, rows / 3}};
    for (const auto& [col, row] : cells) {
        Pose pose = *spec.pose;
        pose[spec.x.pose_index] = spec.x.value(col);
        pose[spec.y.pose_index] = spec.y.value(row);
        const double expected = coreMetric(spec.design, pose, spec.metric);
        const double got = result->value(col, row);
        QVERIFY2(
            std::abs(got - expected) <= 1e-9 + 1e-7 * std::abs(expected),
            qPrintable(
                QStringLiteral("cell (%1, %2): map %3, core %4").arg(col).arg(row).arg(got).arg(expected)));
        PoseEvaluation e;
        evaluatePose(spec.design, pose, e, ConditionMetric::Both);
        const bool reachable = result->reasons(col, row) == workspace::kReachable;
        QCOMPARE(reachable, e.violation_count == 0 && !e.singular);
    }
}

bool hasNanText(const QString& text) {
    static const QRegularExpression re(QStringLiteral("(?<![A-Za-z])(nan|inf|infinity)(?![A-Za-z])"),
                                       QRegularExpression::CaseInsensitiveOption);
    return re.match(text).hasMatch();
}

QString outputPath(const QString& name) {
    return QStringLiteral(STEWART_BINARY_DIR "/") + name;
}

} // namespace

class TestHeatmap : public QObject {
    Q_OBJECT
private slots:
    void colourMapIsViridis();
    void defaultsAndAxisChoices();
    void metricAndAxesChangeRecomputes();
    void documentChangeRecomputesAndMovesMarker();
    void clickMovesPose();
    void clickSetsDesignParametersInOneUndoStep();
    void cancelStopsLargeMap();
    void burstOfChangesNeverBlocks();
    void csvExportRoundTrips();
    void csvExportRefusals();
    void pngExportWritesTheView();
    void noNanText();
    void screenshot();
    void dockInAMainWindow();
    void panelFitsItsDockWithEveryAxisKind();
    void designAxisDefaultsAreCentred();
    void pngExportAtAChosenSize();
    void svgExportIsTheMapAsVectorsAndOneImage();
    void exportTypedWithoutAnExtensionTakesTheFilters();
    void ticksAreNiceValues();
};

void TestHeatmap::colourMapIsViridis() {
    // The published end points and middle: #440154, #21918c, #fde725 (within rounding).
    auto near = [](QColor c, int r, int g, int b) {
        return std::abs(c.red() - r) <= 1 && std::abs(c.green() - g) <= 1 && std::abs(c.blue() - b) <= 1;
    };
    QVERIFY(near(viridisColour(0.0), 0x44, 0x01, 0x54));
    QVERIFY(near(viridisColour(128.0 / 255.0), 0x21, 0x91, 0x8c));
    QVERIFY(near(viridisColour(1.0), 0xfd, 0xe7, 0x25));
    QCOMPARE(viridisColour(std::nan("")), viridisColour(0.0));
    // Perceptually ordered: CIE L* rises monotonically from dark to light, in nearly equal steps.
    auto lightness = [](QColor c) {
        auto lin = [](double u) { return u <= 0.04045 ? u / 12.92 : std::pow((u + 0.055) / 1.055, 2.4); };
        const double y = 0.2126 * lin(c.redF()) + 0.7152 * lin(c.greenF()) + 0.0722 * lin(c.blueF());
        return y > 216.0 / 24389.0 ? 116.0 * std::cbrt(y) - 16.0 : y * 24389.0 / 27.0;
    };
    double previous = lightness(viridisColour(0.0));
    const double total = lightness(viridisColour(1.0)) - previous;
    QVERIFY(total > 60.0);
    constexpr int steps = 64;
    for (int k = 1; k <= steps; ++k) {
        const double l = lightness(viridisColour(static_cast<double>(k) / steps));
        QVERIFY2(l > previous, qPrintable(QStringLiteral("L* not increasing at step %1").arg(k)));
        const double step = l - previous;
        QVERIFY2(step > 0.5 * total / steps && step < 1.6 * total / steps,
                 qPrintable(QStringLiteral("uneven L* step %1 at %2").arg(step).arg(k)));
        previous = l;
    }
    QCOMPARE(viridisRgb(0.5), viridisColour(512.0 / 1023.0).rgb());
}

void TestHeatmap::defaultsAndAxisChoices() {
    DesignDocument doc;
    loadTabletop(doc);
    const HeatmapSettings s = defaultHeatmapSettings(doc);
    QCOMPARE(toQString(s.x.name()), QStringLiteral("x"));
    QCOMPARE(toQString(s.y.name()), QStringLiteral("y"));
    QCOMPARE(s.x.minimum, -0.1);
    QCOMPARE(s.x.maximum, 0.1);
    QCOMPARE(s.x.count, 128);
    QCOMPARE(s.metric, MapMetric::InverseConditionNumber2);
    const auto choices = heatmapAxisChoices(doc.design());
    QCOMPARE(static_cast<size_t>(choices.size()), 6 + designParameters().size());
    const auto z = defaultHeatmapAxis("z", doc, 16);
    QVERIFY(z);
    QCOMPARE(0.5 * (z->minimum + z->maximum), doc.design().home_height);
    QCOMPARE(heatmapAxisTitle(*defaultHeatmapAxis("rx", doc, 8), UnitSystem::Engineering),
             QStringLiteral("rx [deg]"));
    QCOMPARE(heatmapAxisTitle(*defaultHeatmapAxis("base_radius", doc, 8), UnitSystem::Engineering),
             QStringLiteral("Base radius r_b [mm]"));
    QVERIFY(!defaultHeatmapAxis("no_such_axis", doc, 8));
}

void TestHeatmap::metricAndAxesChangeRecomputes() {
    DesignDocument doc;
    loadTabletop(doc);
    HeatmapController c(&doc);
    HeatmapSettings s = defaultHeatmapSettings(doc);
    s.x = axis("x", -0.1, 0.1, 33);
    s.y = axis("y", -0.1, 0.1, 29);
    QVERIFY(applyAndWait(c, s));
    verifyCellsMatchCore(c);
    QCOMPARE(c.result()->spec().metric, MapMetric::InverseConditionNumber2);

    // The metric.
    QSignalSpy updated(&c, &HeatmapController::mapUpdated);
    s.metric = MapMetric::InverseConditionNumberFrobenius;
    QVERIFY(applyAndWait(c, s));
    QVERIFY(updated.count() >= 1);
    QCOMPARE(updated.last().at(0).toInt(), 1);
    QCOMPARE(c.result()->spec().metric, MapMetric::InverseConditionNumberFrobenius);
    verifyCellsMatchCore(c);

    // The axes: x against rz.
    s.y = axis("rz", -0.3, 0.3, 21);
    s.metric = MapMetric::DetWeightedJacobian;
    QVERIFY(applyAndWait(c, s));
    QCOMPARE(toQString(c.result()->spec().y.name()), QStringLiteral("rz"));
    QCOMPARE(c.result()->rows(), 21);
    verifyCellsMatchCore(c);

    // Passes arrive coarse to fine.
    QSignalSpy passes(&c, &HeatmapController::mapUpdated);
    s.x.count = 64;
    s.y.count = 64;
    QVERIFY(applyAndWait(c, s));
    QVERIFY(!passes.isEmpty());
    for (int k = 1; k < passes.count(); ++k)
        QVERIFY(passes.at(k).at(0).toInt() < passes.at(k - 1).at(0).toInt());
    QCOMPARE(passes.last().at(0).toInt(), 1);

    // Settings the core refuses: no map, and the problem is said.
    QSignalSpy problems(&c, &HeatmapController::problemsChanged);
    s.y = s.x; // the same axis twice
    c.setSettings(s);
    QVERIFY(!c.problems().empty());
    QVERIFY(!c.result());
    QVERIFY(!problems.isEmpty());
}

void TestHeatmap::documentChangeRecomputesAndMovesMarker() {
    DesignDocument doc;
    loadTabletop(doc);
    HeatmapController c(&doc);
    HeatmapSettings s = defaultHeatmapSettings(doc);
    s.x = axis("x", -0.05, 0.05, 24);
    s.y = axis("y", -0.05, 0.05, 24);
    QVERIFY(applyAndWait(c, s));
    const quint64 request = c.lastTiming().request;

    // Moving along a mapped axis only moves the marker.
    QSignalSpy moved(&c, &HeatmapController::currentPointChanged);
    QSignalSpy started(&c, &HeatmapController::started);
    doc.setPoseCoordinate(0, 0.01);
    runIdlePeriod(); // nothing to wait for: this proves that no computation starts
    QVERIFY(!moved.isEmpty());
    QCOMPARE(started.count(), 0);
    QCOMPARE(c.lastTiming().request, request);
    QCOMPARE(c.currentPoint().first, 0.01);

    // Moving along another coordinate changes the map.
    doc.setPoseCoordinate(2, 0.004);
    QVERIFY(waitIdle(c));
    QCOMPARE(started.count(), 1);
    QCOMPARE(c.result()->spec().pose->z, doc.pose().z);
    verifyCellsMatchCore(c);

    // So does the design.
    doc.setParameter(*findParameter("weighting_length"), 0.12);
    QVERIFY(waitIdle(c));
    QCOMPARE(started.count(), 2);
    QCOMPARE(c.result()->spec().design.weighting_length, 0.12);
    verifyCellsMatchCore(c);
}

void TestHeatmap::clickMovesPose() {
    DesignDocument doc;
    loadTabletop(doc);
    DisplayUnits units;
    HeatmapPanel panel(&doc, units);
    QVERIFY(showExposed(panel, QSize(900, 720)));
    HeatmapController& c = *panel.controller();
    HeatmapSettings s = c.settings();
    s.x = axis("x", -0.04, 0.04, 64);
    s.y = axis("y", -0.03, 0.03, 48);
    QVERIFY(applyAndWait(c, s));
    HeatmapView* view = panel.view();
    const int undoBefore = doc.undoStack()->count();
    for (const auto& [col, row] : {std::pair{40, 9}, std::pair{3, 44}}) {
        const QPoint at = view->cellCentre(col, row).toPoint();
        QCOMPARE(view->cellAt(at), std::optional<QPoint>(QPoint(col, row)));
        QVERIFY(!view->toolTipAt(at).isEmpty());
        QTest::mouseClick(view, Qt::LeftButton, {}, at);
        QCOMPARE(doc.pose().x, c.result()->spec().x.value(col));
        QCOMPARE(doc.pose().y, c.result()->spec().y.value(row));
        QCOMPARE(doc.pose().z, doc.design().home_height);
        QCOMPARE(c.currentPoint(), std::pair(doc.pose().x, doc.pose().y));
    }
    QCOMPARE(doc.undoStack()->count(), undoBefore + 2);
    doc.undoStack()->undo();
    QCOMPARE(doc.pose().x, c.result()->spec().x.value(40));
    // Clicking does not recompute a map of the clicked axes.
    QCOMPARE(c.isRunning(), false);
}

void TestHeatmap::clickSetsDesignParametersInOneUndoStep() {
    DesignDocument doc;
    loadTabletop(doc);
    DisplayUnits units;
    HeatmapPanel panel(&doc, units);
    QVERIFY(showExposed(panel, QSize(900, 720)));
    HeatmapController& c = *panel.controller();
    HeatmapSettings s = c.settings();
    s.x = axis("base_radius", 0.25, 0.35, 21);
    s.y = axis("platform_radius", 0.12, 0.18, 13);
    s.metric = MapMetric::InverseConditionNumberFrobenius;
    QVERIFY(applyAndWait(c, s));
    QVERIFY(!c.result()->spec().pose); // each design at its home pose
    QVERIFY(panel.poseBox()->isVisible());

    const Design before = doc.design();
    const int undoBefore = doc.undoStack()->count();
    const quint64 request = c.lastTiming().request;
    const QPoint at = panel.view()->cellCentre(15, 2).toPoint();
    QTest::mouseClick(panel.view(), Qt::LeftButton, {}, at);
    QCOMPARE(doc.design().symmetric.base_radius, s.x.value(15));
    QCOMPARE(doc.design().symmetric.platform_radius, s.y.value(2));
    QCOMPARE(doc.undoStack()->count(), undoBefore + 1);
    runIdlePeriod();                           // nothing to wait for: this proves that no computation starts
    QCOMPARE(c.lastTiming().request, request); // the map does not depend on the mapped parameters
    QCOMPARE(c.currentPoint(), std::pair(s.x.value(15), s.y.value(2)));

    // The map's cell is the core's evaluation of that design at its home pose.
    PoseEvaluation e;
    evaluatePose(doc.design(), doc.design().homePose(), e, ConditionMetric::Both);
    QVERIFY(std::abs(c.result()->value(15, 2) - e.inverse_condition_number_frobenius) < 1e-12);

    doc.undoStack()->undo();
    QCOMPARE(doc.design().symmetric.base_radius, before.symmetric.base_radius);
    QCOMPARE(doc.design().symmetric.platform_radius, before.symmetric.platform_radius);
}

void TestHeatmap::cancelStopsLargeMap() {
    DesignDocument doc;
    loadTabletop(doc);
    HeatmapController c(&doc);
    HeatmapSettings s = defaultHeatmapSettings(doc);
    QVERIFY(applyAndWait(c, s));

    s.x.count = workspace::kMaxMapAxisCount;
    s.y.count = workspace::kMaxMapAxisCount;
    // Cancelled at once, and once its first pass is on show.
    for (const bool afterFirstPass : {false, true}) {
        QSignalSpy finished(&c, &HeatmapController::finished);
        c.setSettings(s);
        QVERIFY(c.isRunning());
        if (afterFirstPass)
            QVERIFY(QTest::qWaitFor([&] { return c.result() && c.result()->columns() == 2048; }, kWait));
        c.cancel();
        QVERIFY(finished.wait(kWait));
        QCOMPARE(finished.count(), 1);
        QCOMPARE(finished.first().at(0).toBool(), false);
        QVERIFY(!c.isRunning());
        QVERIFY(c.wasCancelled());
        QVERIFY(!c.latestResult() || !c.latestResult()->complete());
        if (c.latestResult()) {
            QCOMPARE(c.latestResult()->columns(), 2048);
        }
    }
    // After a cancel, a change of the document starts again.
    doc.setPoseCoordinate(2, 0.001);
    QTRY_VERIFY_WITH_TIMEOUT(c.isRunning(), kWait);
    c.cancel();
    QVERIFY(waitIdle(c));
}

void TestHeatmap::burstOfChangesNeverBlocks() {
    DesignDocument doc;
    loadTabletop(doc);
    DisplayUnits units;
    HeatmapPanel panel(&doc, units);
    QVERIFY(showExposed(panel, QSize(900, 720)));
    HeatmapController& c = *panel.controller();
    QVERIFY(waitIdle(c));

    const ParameterSpec& radius = *findParameter("base_radius");
    const quint64 gesture = doc.newGesture();
    QSignalSpy passes(&c, &HeatmapController::mapUpdated);
    double last = 0;
    for (int k = 1; k <= 60; ++k) {
        last = 0.30 + 0.0005 * k;
        QVERIFY(!doc.setParameter(radius, last, gesture));
        QCoreApplication::processEvents();
        if (k % 4 == 0) // every fourth change, the view follows: a pass reaches the screen
            QVERIFY(passes.wait(kWait));
    }
    QCOMPARE(doc.undoStack()->count(), 1); // one gesture

    QVERIFY(waitIdle(c));
    QVERIFY(c.result() && c.result()->complete());
    QCOMPARE(c.result()->spec().design.symmetric.base_radius, last);
    verifyCellsMatchCore(c);
}

void TestHeatmap::csvExportRoundTrips() {
    DesignDocument doc;
    loadTabletop(doc);
    HeatmapController c(&doc);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());

    struct Case {
        const char* x;
        double x0, x1;
        const char* y;
        double y0, y1;
        MapMetric metric;
    };
    const Case cases[] = {
        {"x", -0.1, 0.1, "y", -0.1, 0.1, MapMetric::InverseConditionNumber2},
        // Overlapping limits: where leg_length_min > leg_length_max the design is invalid (empty metric).
        {"leg_length_min", 0.30, 0.42, "leg_length_max", 0.33, 0.45, MapMetric::ActuatorForceBox},
    };
    for (const Case& k : cases) {
        HeatmapSettings s = c.settings();
        s.x = axis(k.x, k.x0, k.x1, 24);
        s.y = axis(k.y, k.y0, k.y1, 20);
        s.metric = k.metric;
        QVERIFY(applyAndWait(c, s));
        const QString path = dir.filePath(QStringLiteral("map-%1.csv").arg(QLatin1String(k.x)));
        const Problems problems = c.exportCsv(path);
        QVERIFY2(problems.empty(), qPrintable(formatProblems(problems)));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QStringList lines =
            QString::fromUtf8(file.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        const auto& result = *c.result();
        QCOMPARE(lines.first(), QStringLiteral("%1,%2,%3,reason")
                                    .arg(QLatin1String(k.x), QLatin1String(k.y),
                                         toQString(workspace::metricName(k.metric))));
        QCOMPARE(lines.size(), 1 + 24 * 20);
        // Exactly the core's writer.
        QCOMPARE(QString::fromUtf8(QByteArray::fromStdString(mapToCsv(result))),
                 lines.join(QLatin1Char('\n')) + QLatin1Char('\n'));
        int empty = 0;
        for (int row = 0; row < 20; ++row)
            for (int col = 0; col < 24; ++col) {
                const QStringList f = lines.at(1 + row * 24 + col).split(QLatin1Char(','));
                QCOMPARE(f.size(), 4);
                QCOMPARE(f[0].toDouble(), result.spec().x.value(col));
                QCOMPARE(f[1].toDouble(), result.spec().y.value(row));
                const double v = result.value(col, row);
                if (std::isnan(v)) {
                    QVERIFY(f[2].isEmpty());
                    ++empty;
                } else {
                    QCOMPARE(f[2].toDouble(), v);
                }
                QCOMPARE(f[3], toQString(workspace::reasonName(
                                   workspace::primaryReason(result.reasons(col, row)))));
            }
        if (k.metric == MapMetric::ActuatorForceBox)
            QVERIFY(empty > 0);
    }
}

void TestHeatmap::csvExportRefusals() {
    DesignDocument doc;
    loadTabletop(doc);
    HeatmapController c(&doc);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("map.csv"));
    QVERIFY(!c.exportCsv(path).empty()); // no map yet
    QVERIFY(applyAndWait(c, c.settings()));
    QVERIFY(c.exportCsv(path).empty());
    QVERIFY(!c.exportCsv(path, false).empty()); // exists
    // An incomplete map is not exported.
    HeatmapSettings s = c.settings();
    s.x.count = s.y.count = 2048;
    QSignalSpy finished(&c, &HeatmapController::finished);
    c.setSettings(s);
    QTRY_VERIFY_WITH_TIMEOUT(c.result() && c.result()->columns() == 2048, kWait);
    c.cancel();
    QVERIFY(finished.wait(kWait));
    QVERIFY(!c.result()->complete());
    const Problems p = c.exportCsv(path);
    QVERIFY(!p.empty());
    QVERIFY(toQString(p.front().message).contains(QStringLiteral("not complete")));
}

void TestHeatmap::pngExportWritesTheView() {
    DesignDocument doc;
    loadTabletop(doc);
    DisplayUnits units;
    HeatmapPanel panel(&doc, units);
    QVERIFY(showExposed(panel, QSize(800, 640)));
    QVERIFY(waitIdle(*panel.controller()));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("map.png"));
    const Problems problems = panel.exportPng(path);
    QVERIFY2(problems.empty(), qPrintable(formatProblems(problems)));
    const QImage image(path);
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), panel.view()->size() * panel.view()->devicePixelRatio());
    QVERIFY(!panel.exportPng(path, false).empty());
    // The colours of the plot are viridis: the pixel at a reachable cell is the colour-map colour.
    const QRectF plot = panel.view()->plotRect();
    QVERIFY(plot.width() > 100 && plot.height() > 100);
    const auto range = panel.view()->colourRange();
    QVERIFY(range);
    const auto& r = *panel.controller()->result();
    const int col = r.columns() / 2;
    const int row = r.rows() / 2;
    QCOMPARE(r.reasons(col, row), workspace::ReasonMask{workspace::kReachable});
    const QPoint at = panel.view()->cellCentre(col, row).toPoint();
    const QColor pixel = image.pixelColor(at);
    // The crosshair is at the centre: look one cell aside.
    Q_UNUSED(pixel);
    const QPoint aside = panel.view()->cellCentre(col + 6, row + 6).toPoint();
    const double t = (r.value(col + 6, row + 6) - range->first) / (range->second - range->first);
    const QColor expected(viridisRgb(t));
    const QColor got = image.pixelColor(aside);
    QVERIFY2(std::abs(got.red() - expected.red()) <= 2 && std::abs(got.green() - expected.green()) <= 2 &&
                 std::abs(got.blue() - expected.blue()) <= 2,
             qPrintable(QStringLiteral("pixel %1, expected %2").arg(got.name(), expected.name())));
}

void TestHeatmap::noNanText() {
    DesignDocument doc;
    loadTabletop(doc);
    DisplayUnits units;
    HeatmapPanel panel(&doc, units);
    QVERIFY(showExposed(panel, QSize(820, 660)));
    HeatmapController& c = *panel.controller();
    HeatmapView* view = panel.view();

    auto verifyTexts = [&](const QString& what) {
        QStringList texts = view->colourBarLabels() + view->legendLabels();
        texts << view->statusText() << view->titleText() << view->subtitleText() << panel.messageText();
        const QRectF plot = view->plotRect();
        for (double y = plot.top() + 1; y < plot.bottom(); y += plot.height() / 23.0)
            for (double x = plot.left() + 1; x < plot.right(); x += plot.width() / 23.0)
                texts << view->toolTipAt(QPointF(x, y));
        for (const QString& t : texts)
            QVERIFY2(!hasNanText(t), qPrintable(what + QStringLiteral(": ") + t));
    };

    HeatmapSettings s = c.settings();
    s.x = axis("x", -0.12, 0.12, 40);
    s.y = axis("rz", -1.2, 1.2, 40);
    for (MapMetric metric : workspace::kMapMetrics) {
        s.metric = metric;
        QVERIFY(applyAndWait(c, s));
        verifyTexts(toQString(workspace::metricName(metric)));
    }
    // Design axes with invalid designs (no value at all in a corner).
    s.x = axis("leg_length_min", 0.30, 0.42, 30);
    s.y = axis("leg_length_max", 0.33, 0.45, 30);
    s.metric = MapMetric::ActuatorForceBall;
    QVERIFY(applyAndWait(c, s));
    verifyTexts(QStringLiteral("overlapping limits"));
    QVERIFY(view->legendLabels().join(QLatin1Char(' ')).contains(QStringLiteral("invalid design")));
    // No value anywhere: the colour bar says so without a number.
    s.x = axis("leg_length_min", 0.40, 0.44, 12);
    s.y = axis("leg_length_max", 0.33, 0.36, 12);
    QVERIFY(applyAndWait(c, s));
    QVERIFY(!view->colourRange());
    QVERIFY(view->colourBarLabels().contains(QStringLiteral("—")));
    verifyTexts(QStringLiteral("all invalid"));
    const QString tip = view->toolTipAt(view->cellCentre(3, 3));
    QVERIFY(tip.contains(QStringLiteral("does not exist")));
    QVERIFY(tip.contains(QStringLiteral("invalid design")));
}

void TestHeatmap::screenshot() {
    DesignDocument doc;
    loadTabletop(doc);
    DisplayUnits units;
    HeatmapPanel panel(&doc, units);
    QVERIFY(showExposed(panel, QSize(940, 760)));
    HeatmapController& c = *panel.controller();
    HeatmapSettings s = c.settings();
    s.x = axis("x", -0.1, 0.1, 128);
    s.y = axis("y", -0.1, 0.1, 128);
    s.metric = MapMetric::InverseConditionNumber2;
    QVERIFY(applyAndWait(c, s)); // the view draws the map on show: grab() paints it now
    const QString path = outputPath(QStringLiteral("heatmap-panel.png"));
    QVERIFY(panel.grab().save(path));
    qInfo("panel picture: %s", qPrintable(path));
    QVERIFY(panel.exportPng(outputPath(QStringLiteral("heatmap-export.png"))).empty());
    QVERIFY(panel.exportSvg(outputPath(QStringLiteral("heatmap-export.svg"))).empty());
    for (const auto& [col, row] : {std::pair{64, 64}, std::pair{100, 64}, std::pair{5, 5}})
        qInfo("tooltip at cell (%d, %d):\n%s", col, row,
              qPrintable(panel.view()->toolTipAt(panel.view()->cellCentre(col, row))));

    // A large map on its way: the preview, the progress bar and Cancel.
    c.setResolution(2048, 2048);
    QTRY_VERIFY_WITH_TIMEOUT(panel.progressBar()->isVisible() && c.result() &&
                                 c.result()->columns() == 2048 && c.shownStride() < 8,
                             kWait);
    QVERIFY(panel.cancelButton()->isEnabled());
    QVERIFY(panel.grab().save(outputPath(QStringLiteral("heatmap-panel-progress.png"))));
    QSignalSpy finished(&c, &HeatmapController::finished);
    QTest::mouseClick(panel.cancelButton(), Qt::LeftButton);
    QVERIFY(finished.wait(kWait));
    QVERIFY(!panel.progressBar()->isVisible());
    QVERIFY2(panel.view()->statusText().contains(QStringLiteral("cancelled")),
             qPrintable(panel.view()->statusText()));
    c.setResolution(128, 128);
    QVERIFY(waitIdle(c));

    // Narrower, as in a dock; and a map of two design parameters with the pose away from home.
    qInfo("panel minimum size %d x %d", panel.minimumSizeHint().width(), panel.minimumSizeHint().height());
    QVERIFY(panel.minimumSizeHint().width() <= 400); // fits a side dock
    panel.resize(440, 600);
    QTRY_COMPARE_WITH_TIMEOUT(panel.size(), QSize(440, 600), kWait);
    QVERIFY(panel.grab().save(outputPath(QStringLiteral("heatmap-panel-small.png"))));
    panel.resize(940, 760);
    doc.setPoseCoordinate(3, 0.05);
    s.x = axis("platform_radius", 0.08, 0.22, 96);
    s.y = axis("home_height", 0.18, 0.34, 96);
    s.metric = MapMetric::InverseConditionNumberFrobenius;
    s.at_home_pose = false;
    QVERIFY(applyAndWait(c, s));
    QVERIFY(panel.grab().save(outputPath(QStringLiteral("heatmap-panel-design.png"))));
}

void TestHeatmap::dockInAMainWindow() {
    // addHeatmapDock on a bare window: the dock, its panel and the View-menu toggle.
    {
        QMainWindow window;
        DesignDocument doc;
        QMenu menu;
        DisplayUnits units;
        QDockWidget* dock = addHeatmapDock(&window, &doc, units, &menu);
        QCOMPARE(dock->objectName(), QStringLiteral("heatmapDock"));
        QCOMPARE(dock->windowTitle(), QStringLiteral("Workspace map"));
        QVERIFY(dock->findChild<HeatmapPanel*>() != nullptr);
        QVERIFY(menu.actions().contains(dock->toggleViewAction()));
    }
    // The application's main window has it, beside the readouts; shown, it maps the window's document.
    MainWindow::Options options;
    options.use_settings = false;
    options.render_mode = RenderMode::Unavailable;
    MainWindow window(options);
    auto* dock = window.findChild<QDockWidget*>(QStringLiteral("heatmapDock"));
    QVERIFY(dock != nullptr);
    auto* panel = dock->findChild<HeatmapPanel*>();
    QVERIFY(panel != nullptr);
    QCOMPARE(panel->controller()->document(), window.document());
    QVERIFY(showExposed(window));
    dock->raise();
    QVERIFY(waitIdle(*panel->controller()));
    QTRY_VERIFY_WITH_TIMEOUT(panel->isVisible(), kWait);
    window.document()->setPoseCoordinate(2, 0.003);
    QVERIFY(waitIdle(*panel->controller()));
    QCOMPARE(panel->controller()->result()->spec().pose->z, window.document()->pose().z);
    QVERIFY(window.grabWindowImage().save(outputPath(QStringLiteral("heatmap-main-window.png"))));
}

// At the default size and at 1280 × 720, whichever axis kinds are chosen ("At" row
// shown) and after Cancel, the panel fits its dock: no horizontal scroll bar, nothing cut off.
void TestHeatmap::panelFitsItsDockWithEveryAxisKind() {
    for (const QSize size : {QSize(1500, 950), QSize(1280, 720)}) {
        MainWindow::Options options;
        options.use_settings = false;
        options.render_mode = RenderMode::Unavailable;
        MainWindow window(options);
        window.resize(size);
        QVERIFY(showExposed(window));
        auto* dock = window.findChild<QDockWidget*>(QStringLiteral("heatmapDock"));
        dock->raise();
        auto* panel = dock->findChild<HeatmapPanel*>();
        auto* scroll = dock->findChild<QScrollArea*>(QStringLiteral("heatmapScrollArea"));
        QTRY_VERIFY_WITH_TIMEOUT(panel->isVisible(), 5000);
        auto fits = [&](const char* what) {
            QCoreApplication::processEvents();
            const QString why = QStringLiteral("%1 × %2, %3: panel needs %4 px, dock gives %5 px")
                                    .arg(size.width())
                                    .arg(size.height())
                                    .arg(QLatin1String(what))
                                    .arg(panel->minimumSizeHint().width())
                                    .arg(scroll->viewport()->width());
            QVERIFY2(panel->minimumSizeHint().width() <= scroll->viewport()->width(), qPrintable(why));
            QVERIFY2(!scroll->horizontalScrollBar()->isVisible(), qPrintable(why));
        };
        fits("pose axes");
        for (const char* name : {"base_radius", "weighting_length"}) {
            panel->axisBox(Qt::Horizontal)
                ->setCurrentIndex(panel->axisBox(Qt::Horizontal)->findData(QLatin1String(name)));
            QVERIFY(panel->poseBox()->isVisible());
            fits(name);
        }
        panel->axisBox(Qt::Vertical)
            ->setCurrentIndex(panel->axisBox(Qt::Vertical)->findData(QStringLiteral("rz")));
        fits("design parameter and angle");
        panel->controller()->setResolution(2048, 2048);
        QTRY_VERIFY_WITH_TIMEOUT(panel->controller()->isRunning(), kWait);
        panel->cancelButton()->click();
        QVERIFY(waitIdle(*panel->controller()));
        fits("after Cancel");
    }
}

// A design-parameter axis starts centred on the current value with a useful span.
void TestHeatmap::designAxisDefaultsAreCentred() {
    DesignDocument doc;
    loadTabletop(doc);
    for (const ParameterSpec& spec : designParameters()) {
        const auto a = defaultHeatmapAxis(spec.name, doc, 16);
        QVERIFY(a);
        const double value = spec.get(doc.design());
        QVERIFY2(a->minimum <= value && value <= a->maximum, spec.name.data());
        QVERIFY(a->minimum >= spec.slider_minimum && a->maximum <= spec.slider_maximum);
        const double range = spec.slider_maximum - spec.slider_minimum;
        QVERIFY2(a->maximum - a->minimum <= std::max(std::abs(value), 0.1 * range) + 1e-12, spec.name.data());
        QVERIFY(a->maximum > a->minimum);
        const bool atAnEnd = a->minimum <= spec.slider_minimum + 1e-9 * range ||
                             a->maximum >= spec.slider_maximum - 1e-9 * range;
        if (!atAnEnd)
            QVERIFY2(std::abs(0.5 * (a->minimum + a->maximum) - value) <= 1e-12 * std::max(1.0, value),
                     spec.name.data());
    }
    const auto r = defaultHeatmapAxis("base_radius", doc, 16);
    QCOMPARE(r->minimum, 0.15); // r_b = 300 mm: 150 .. 450 mm, not 20 .. 2000 mm
    QCOMPARE(r->maximum, 0.45);
}

// An exported PNG has the chosen size and resolution, whatever the dock's width, and its
// title is the full title (not elided as in a narrow dock).
void TestHeatmap::pngExportAtAChosenSize() {
    DesignDocument doc;
    loadTabletop(doc);
    DisplayUnits units;
    HeatmapPanel panel(&doc, units);
    QVERIFY(showExposed(panel, QSize(420, 640)));
    QVERIFY(waitIdle(*panel.controller()));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("big.png"));
    const Problems problems = panel.exportPng(path, true, HeatmapPanel::kExportSize, 2.0);
    QVERIFY2(problems.empty(), qPrintable(formatProblems(problems)));
    const QImage image(path);
    QCOMPARE(image.size(), HeatmapPanel::kExportSize * 2);
    // The full title fits the export's width (the narrow view must elide it).
    QFont title = panel.view()->font();
    title.setBold(true);
    title.setPointSizeF(title.pointSizeF() * 1.1);
    const double titleWidth = QFontMetricsF(title).horizontalAdvance(panel.view()->titleText());
    QVERIFY(titleWidth < HeatmapPanel::kExportSize.width() - 200);
    // The plot shows the map: viridis pixels in the middle of the image, as on screen.
    const QColor middle = image.pixelColor(image.width() / 2, image.height() / 2);
    QVERIFY(middle != panel.view()->palette().window().color());
    QVERIFY(!panel.exportPng(path, true, QSize(100000, 10)).empty()); // refused, named
    QVERIFY(!panel.exportPng(path, true, {}, 0.0).empty());
}

// Every map exports as SVG too. The SVG drawn back (QSvgRenderer) is the PNG export of the same
// size: the same colours across the whole figure, the cells as one embedded image, the titles and colour-bar
// labels as text, none of it smaller than 1/60 of the height.
void TestHeatmap::svgExportIsTheMapAsVectorsAndOneImage() {
    DesignDocument doc;
    loadTabletop(doc);
    DisplayUnits units;
    HeatmapPanel panel(&doc, units);
    QVERIFY(showExposed(panel, QSize(420, 640)));
    QVERIFY(waitIdle(*panel.controller()));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("map.svg"));
    const QSize size = HeatmapPanel::kExportSize;
    const Problems problems = panel.exportSvg(path, true, size);
    QVERIFY2(problems.empty(), qPrintable(formatProblems(problems)));
    QVERIFY(!panel.exportSvg(path, false).empty()); // not over an existing file unless asked
    QVERIFY(!panel.exportSvg(path, true, QSize(100000, 10)).empty());

    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&file);
    QStringList texts;
    int images = 0;
    double widestImage = 0.0, smallestText = 1e9;
    QString smallestLabel;
    QString width, viewBox;
    // The scale of each open group's transform (QSvgGenerator writes "matrix(a,b,c,d,dx,dy)" on groups: |(a,
    // b)| for a scaled rotation).
    QList<double> scales{1.0};
    while (!xml.atEnd()) {
        const QXmlStreamReader::TokenType token = xml.readNext();
        if (token == QXmlStreamReader::EndElement && xml.name() == QLatin1String("g"))
            scales.removeLast();
        if (token != QXmlStreamReader::StartElement)
            continue;
        if (xml.name() == QLatin1String("g")) {
            const QString transform = xml.attributes().value(QLatin1String("transform")).toString();
            const auto m =
                QRegularExpression(QStringLiteral("matrix\\(([-0-9.e]+),([-0-9.e]+),")).match(transform);
            scales.append(
                scales.last() *
                (m.hasMatch() ? std::hypot(m.captured(1).toDouble(), m.captured(2).toDouble()) : 1.0));
        } else if (xml.name() == QLatin1String("svg")) {
            width = xml.attributes().value(QLatin1String("width")).toString();
            viewBox = xml.attributes().value(QLatin1String("viewBox")).toString();
        } else if (xml.name() == QLatin1String("image")) {
            ++images;
            widestImage = std::max(widestImage,
                                   scales.last() * xml.attributes().value(QLatin1String("width")).toDouble());
            QVERIFY(xml.attributes()
                        .value(QLatin1String("xlink:href"))
                        .startsWith(QLatin1String("data:image/png")));
        } else if (xml.name() == QLatin1String("text")) {
            const double textSize =
                scales.last() * xml.attributes().value(QLatin1String("font-size")).toDouble();
            texts << xml.readElementText(QXmlStreamReader::IncludeChildElements).simplified();
            if (textSize < smallestText) {
                smallestText = textSize;
                smallestLabel = texts.last();
            }
        }
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    // The cells are one image as large as the plot; the legend's patterned swatches are small images.
    QVERIFY(images >= 1);
    QVERIFY2(widestImage > 0.5 * size.width(), qPrintable(QString::number(widestImage)));
    // Text grows with the export: at 1600 × 1200 no text is smaller than 1/60 of the height (20 px; the
    // dock's 12 px text drawn at 1:1 was hard to read).
    QVERIFY2(smallestText >= size.height() / 60.0,
             qPrintable(QStringLiteral("%1 px: %2").arg(smallestText).arg(smallestLabel)));
    // One logical pixel per user unit, at 96 dpi: 1600 px wide is 423.33 mm.
    QCOMPARE(viewBox.simplified(), QStringLiteral("0 0 %1 %2").arg(size.width()).arg(size.height()));
    QVERIFY2(width.endsWith(QLatin1String("mm")) &&
                 std::abs(width.chopped(2).toDouble() - size.width() * 25.4 / 96) < 0.01,
             qPrintable(width));
    // Compared without white space: the painter may cut a line of text into pieces where the font changes.
    const auto bare = [](QString t) { return t.remove(QRegularExpression(QStringLiteral("\\s"))); };
    const QString joined = bare(texts.join(QString()));
    QVERIFY2(joined.contains(bare(panel.view()->titleText())), qPrintable(joined));
    for (const QString& label : panel.view()->colourBarLabels())
        QVERIFY2(joined.contains(bare(label)), qPrintable(label));
    QVERIFY(!joined.contains(QLatin1String("nan"), Qt::CaseInsensitive));

    // Drawn back, it is the PNG of the same layout.
    QSvgRenderer renderer(path);
    QVERIFY(renderer.isValid());
    QCOMPARE(renderer.viewBox(), QRect(QPoint(0, 0), size));
    QImage drawn(size, QImage::Format_ARGB32_Premultiplied);
    drawn.fill(Qt::transparent);
    QPainter painter(&drawn);
    renderer.render(&painter);
    painter.end();
    const QImage png = panel.renderImage(size, 1.0).convertToFormat(QImage::Format_ARGB32_Premultiplied);
    QCOMPARE(png.size(), size);
    int agree = 0, points = 0, coloured = 0;
    for (int i = 1; i < 40; ++i)
        for (int j = 1; j < 40; ++j) {
            const QPoint at(size.width() * i / 40, size.height() * j / 40);
            const QColor a = drawn.pixelColor(at), b = png.pixelColor(at);
            ++points;
            agree += std::abs(a.red() - b.red()) <= 6 && std::abs(a.green() - b.green()) <= 6 &&
                     std::abs(a.blue() - b.blue()) <= 6 && std::abs(a.alpha() - b.alpha()) <= 6;
            coloured += b != panel.view()->palette().window().color();
        }
    QVERIFY2(agree >= points * 97 / 100, qPrintable(QStringLiteral("%1 of %2 agree").arg(agree).arg(points)));
    QVERIFY(coloured > points / 4); // the map covers a good part of the figure
    // The PNG says its resolution: 96 dpi at 1×, 192 dpi at 2×.
    QCOMPARE(png.dotsPerMeterX(), 3780);
    QCOMPARE(panel.renderImage(size, 2.0).dotsPerMeterX(), 7559);
}

// The export menu's dialogs answered as a user would: "map" typed writes map.svg and map.csv (it wrote a file
// named "map" without an extension).
void TestHeatmap::exportTypedWithoutAnExtensionTakesTheFilters() {
    testing::useQtDialogs();
    DesignDocument doc;
    loadTabletop(doc);
    DisplayUnits units;
    HeatmapPanel panel(&doc, units);
    QVERIFY(showExposed(panel, QSize(420, 640)));
    QVERIFY(waitIdle(*panel.controller()));
    QTemporaryDir dir;
    const QString typed = dir.filePath(QStringLiteral("map"));
    const auto svg = testing::answerNextFileDialog(typed, QStringLiteral("SVG"));
    panel.exportSvgInteractively();
    QVERIFY(svg->answered);
    QVERIFY(QFile::exists(typed + QStringLiteral(".svg")));
    const auto csv = testing::answerNextFileDialog(typed, QStringLiteral("CSV"));
    panel.exportCsvInteractively();
    QVERIFY(csv->answered);
    QVERIFY(QFile::exists(typed + QStringLiteral(".csv")));
    QVERIFY(!QFile::exists(typed));
    QVERIFY2(svg->messages.isEmpty() && csv->messages.isEmpty(), qPrintable(svg->messages.join('\n')));
}

// The axes' and the colour bar's ticks are 1-2-5 values (support/ticks.h), labelled with the step's
// decimals: the labels read back to multiples of one step m·10^e, m ∈ {1, 2, 5}.
void TestHeatmap::ticksAreNiceValues() {
    for (const auto& [lo, hi] :
         {std::pair{-100.0, 100.0}, std::pair{0.6213, 0.6778}, std::pair{150.0, 450.0}}) {
        const auto ticks = HeatmapView::labelledTicks(lo, hi, 8);
        QVERIFY(ticks.size() >= 3 && ticks.size() <= 8);
        const double step = ticks[1].value - ticks[0].value;
        const double e = std::floor(std::log10(step) + 1e-9);
        const double m = step / std::pow(10.0, e);
        QVERIFY2(std::abs(m - 1) < 1e-6 || std::abs(m - 2) < 1e-6 || std::abs(m - 5) < 1e-6,
                 qPrintable(QString::number(step)));
        for (const auto& t : ticks) {
            QVERIFY(t.value >= lo && t.value <= hi);
            QString label = t.label;
            QCOMPARE(label.replace(QChar(0x2212), QLatin1Char('-')).toDouble(), t.value);
            QCOMPARE(label.section(QLatin1Char('.'), 1).size(), std::max(0, static_cast<int>(-e)));
        }
    }
    QCOMPARE(HeatmapView::labelledTicks(-100.0, 100.0, 5).front().label, QStringLiteral("−100"));
}

QTEST_MAIN(TestHeatmap)
#include "test_heatmap.moc"
