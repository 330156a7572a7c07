// The Dynamics dock (widgets/dynamics): a run shows the core's own numbers (the same simulate / linearise /
// frequencyResponse called directly are the oracle), plots every sample (a long run's min/max per bucket,
// exports every sample), goes stale on an edit, can be cancelled, and Tune applies the core's tuned gains as
// one undo step. A PNG export has the chosen scale's pixel size and DPI (pHYs); the trajectory CSV is the
// byte-for-byte file of `stewart-cli simulate --csv` for the same run, its leg lengths those of its poses.

#include "stewart/control/closed_loop.h"
#include "stewart/control/request_limits.h"
#include "stewart/control/response.h"
#include "stewart/control/simulation.h"
#include "stewart/control/tuning.h"
#include "stewart/dynamics/modes.h"
#include "stewart/io/design_file.h"
#include "stewart/kinematics/inverse.h"
#include "stewart/model/parameters.h"
#include "stewart/test/file_dialog.h"
#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/dynamics/dynamics_panel.h"
#include "stewart/widgets/dynamics/dynamics_plots.h"
#include "stewart/widgets/dynamics/plot_decimation.h"
#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/format.h"
#include "stewart/widgets/panels/png_export.h"
#include "stewart/widgets/window/main_window.h"

#include "scene_view.h" // widgets/render: the scene behind the 3D view

#include <QAbstractAxis>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPointer>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSlider>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QXmlStreamReader>
#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace stewart;
using namespace stewart::widgets;

Q_DECLARE_METATYPE(stewart::Pose)

namespace {

//! Points of the first QLineSeries named `name` in `view`, or −1.
int pointsOf(QChartView* view, const QString& name) {
    for (QAbstractSeries* series : view->chart()->series())
        if (series->name() == name)
            if (auto* line = qobject_cast<QLineSeries*>(series))
                return static_cast<int>(line->count());
    return -1;
}

//! Points of the first QLineSeries named `name` in `view` (empty if none).
QList<QPointF> seriesPoints(QChartView* view, const QString& name) {
    for (QAbstractSeries* series : view->chart()->series())
        if (series->name() == name)
            if (auto* line = qobject_cast<QLineSeries*>(series))
                return line->points();
    return {};
}

//! The title of `view`'s axis at `alignment` (Qt::AlignBottom or Qt::AlignLeft), or empty.
QString axisTitle(QChartView* view, Qt::Alignment alignment) {
    for (QAbstractAxis* axis : view->chart()->axes())
        if (axis->alignment() == alignment)
            return axis->titleText();
    return {};
}

//! The time cursor of `view` (the series the replay moves), or nullptr.
QLineSeries* timeCursor(QChartView* view) {
    for (QAbstractSeries* series : view->chart()->series())
        if (series->objectName() == QLatin1String("dynamicsTimeCursor"))
            return qobject_cast<QLineSeries*>(series);
    return nullptr;
}

//! Why the ticks of `axis` are not 1-2-5 values of its range, or empty: a dynamic interval m·10^e (m ∈ {1, 2,
//! 5}), an anchor that is a multiple of it in the range's first interval, 2..10 ticks, labels with the
//! interval's decimals.
QString notNice(const QValueAxis* axis) {
    const QString name = axis->titleText() + QStringLiteral(": ");
    if (axis->tickType() != QValueAxis::TicksDynamic)
        return name + QStringLiteral("fixed ticks (%1 evenly spaced)").arg(axis->tickCount());
    const double step = axis->tickInterval();
    const double e = std::floor(std::log10(step) + 1e-9);
    const double m = step / std::pow(10.0, e);
    if (!(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9))
        return name + QStringLiteral("interval %1").arg(step);
    const double k = axis->tickAnchor() / step;
    if (std::abs(k - std::round(k)) > 1e-6 || axis->tickAnchor() < axis->min() - 1e-9 * step ||
        axis->tickAnchor() > axis->min() + step)
        return name + QStringLiteral("anchor %1 for interval %2 from %3")
                          .arg(axis->tickAnchor())
                          .arg(step)
                          .arg(axis->min());
    const double count = std::floor((axis->max() - axis->tickAnchor()) / step + 1e-9) + 1;
    if (count < 2 || count > 10)
        return name + QStringLiteral("%1 ticks").arg(count);
    if (axis->labelFormat() != QStringLiteral("%.%1f").arg(std::max(0, static_cast<int>(-e))))
        return name + QStringLiteral("label format %1 for interval %2").arg(axis->labelFormat()).arg(step);
    return {};
}

bool hasNonFiniteText(const QString& text) {
    static const QRegularExpression bad(QStringLiteral("\\b(nan|inf)\\b"),
                                        QRegularExpression::CaseInsensitiveOption);
    return bad.match(text).hasMatch();
}

} // namespace

class TestDynamicsPanel : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        testing::useQtDialogs(); // the export dialogs are answered as a user would
    }
    void init() {
        m_doc = new DesignDocument;
        m_units = new DisplayUnits;
        m_panel = new DynamicsPanel(m_doc, *m_units);
    }
    void cleanup() {
        delete m_panel;
        delete m_units;
        delete m_doc;
    }

    void runShowsTheCoresNumbers() {
        m_panel->durationBox()->setValue(10.0); // ms
        QSignalSpy finished(m_panel, &DynamicsPanel::runFinished);
        m_panel->runButton()->click();
        QVERIFY(m_panel->isBusy());
        QVERIFY(!m_panel->runButton()->isEnabled());
        QVERIFY(finished.wait(300000));
        const DynamicsRun* run = m_panel->lastRun();
        QVERIFY(run != nullptr);
        QVERIFY2(run->problems.empty(), run->problems.empty() ? "" : run->problems.front().message.c_str());
        QVERIFY(run->simulation.has_value());

        // The oracle: the core called directly with the same inputs.
        control::SimulationOptions options;
        options.duration = 10e-3;
        const Result<control::SimulationResult> direct =
            control::simulate(m_doc->design(), m_panel->reference(), options);
        QVERIFY(direct.ok());
        QCOMPARE(run->simulation->samples.size(), direct.value->samples.size());
        QCOMPARE(run->simulation->summary.peak_actuator_force, direct.value->summary.peak_actuator_force);
        QCOMPARE(run->simulation->samples.back().pose.z, direct.value->samples.back().pose.z);
        const dynamics::LinearModel model = dynamics::linearise(m_doc->design(), m_doc->pose());
        const dynamics::Modes modes = dynamics::naturalModes(model);
        QCOMPARE(run->modes->frequencies, modes.frequencies);

        // Every sample plotted; the Bode plot has every frequency with a finite magnitude.
        const int samples = static_cast<int>(direct.value->samples.size());
        QCOMPARE(pointsOf(m_panel->chartView(0), QStringLiteral("pose")), samples);
        QCOMPARE(pointsOf(m_panel->chartView(0), QStringLiteral("reference")), samples);
        QCOMPARE(pointsOf(m_panel->chartView(1), QStringLiteral("leg 1")), samples);
        QCOMPARE(pointsOf(m_panel->chartView(2), QStringLiteral("leg 6")), samples);
        QVERIFY(pointsOf(m_panel->chartView(3), QStringLiteral("z")) > DynamicsPanel::kResponsePoints / 2);
        // The modes table: six open-loop modes at the core's frequencies, then the closed-loop poles.
        QCOMPARE(m_panel->modesTable()->rowCount(), 6 + static_cast<int>(run->poles.size()));
        QCOMPARE(m_panel->modesTable()->item(0, 1)->text(), QString::number(modes.frequencies[0], 'f', 1));

        // The summary: pass/fail on the bandwidth and the force, the run's status, no NaN.
        const QString summary = m_panel->summaryLabel()->text();
        QVERIFY2(summary.contains(QStringLiteral("Bandwidth")), qPrintable(summary));
        QVERIFY(summary.contains(QStringLiteral("Peak actuator force")));
        QVERIFY(summary.contains(QStringLiteral("PASS")) || summary.contains(QStringLiteral("FAIL")));
        // A step: the figures the core found are shown, in the run's units.
        QVERIFY2(summary.contains(QStringLiteral("steady-state error")), qPrintable(summary));
        // A figure the core has not is said as the core says it ("not reached", "not settled"), never n/a.
        for (const auto figure :
             {control::SimulationFigure::RiseTime, control::SimulationFigure::SettlingTime,
              control::SimulationFigure::SteadyStateError}) {
            const std::string_view absent = control::absentFigureText(direct.value->summary, figure);
            if (!absent.empty())
                QVERIFY2(summary.contains(toQString(control::simulationFigureSpec(figure).phrase) +
                                          QLatin1Char(' ') + toQString(absent)),
                         qPrintable(summary));
        }
        QVERIFY(summary.contains(QStringLiteral("rise time"))); // a step: said, as a value or as absent
        QVERIFY(!hasNonFiniteText(summary));
        const bool meets = run->response->meets_bandwidth_requirement;
        QVERIFY(summary.contains(meets ? QStringLiteral("PASS</b>") : QStringLiteral("FAIL</b>")));
        QVERIFY(!m_panel->isStale());
        QVERIFY(m_panel->runButton()->isEnabled());
    }

    void anEditMakesTheResultsStale() {
        m_panel->durationBox()->setValue(2.0);
        QSignalSpy finished(m_panel, &DynamicsPanel::runFinished);
        m_panel->run();
        QVERIFY(finished.wait(300000));
        QVERIFY(!m_panel->isStale());
        // The axes a redraw replaces are deleted (QChart::removeAxis hands them back; a redraw leaked them).
        QList<QPointer<QAbstractAxis>> replaced;
        for (int c = 0; c < 4; ++c)
            for (QAbstractAxis* axis : m_panel->chartView(c)->chart()->axes())
                replaced << axis;
        QVERIFY(replaced.size() >= 8);
        const ParameterSpec* ki = findParameter("control.ki");
        QVERIFY(ki != nullptr);
        QVERIFY(!m_doc->setParameter(*ki, 0.5 * ki->get(m_doc->design())).has_value());
        QVERIFY(m_panel->isStale());
        QVERIFY(m_panel->summaryLabel()->text().contains(QStringLiteral("Stale")));
        QVERIFY(m_panel->chartView(0)->chart()->title().contains(QStringLiteral("stale")));
        QVERIFY(m_panel->lastRun() != nullptr); // kept, and said to be stale
        for (const QPointer<QAbstractAxis>& axis : replaced)
            QVERIFY2(axis.isNull(), "an axis the stale redraw replaced is still alive");
        m_panel->run();
        QVERIFY(finished.wait(300000));
        QVERIFY(!m_panel->isStale());
    }

    void cancelStopsALongRun() {
        m_panel->durationBox()->setValue(60000.0); // one simulated minute: far longer than the test
        QSignalSpy finished(m_panel, &DynamicsPanel::runFinished);
        m_panel->run();
        QVERIFY(m_panel->cancelButton()->isEnabled());
        m_panel->cancelButton()->click();
        QVERIFY(finished.wait(300000));
        const DynamicsRun* run = m_panel->lastRun();
        QVERIFY(run != nullptr && run->simulation.has_value());
        QCOMPARE(run->simulation->status, control::SimulationStatus::Cancelled);
        QVERIFY(run->simulation->stop_time < 60.0);
        QVERIFY(m_panel->summaryLabel()->text().contains(QStringLiteral("cancelled")));
        QVERIFY(!m_panel->isBusy());
    }

    void tuneAppliesTheCoresGainsAsOneStep() {
        const Design before = m_doc->design();
        QSignalSpy finished(m_panel, &DynamicsPanel::tuneFinished);
        m_panel->tuneButton()->click();
        QVERIFY(finished.wait(600000));
        const Result<control::TuningResult> direct = control::tune(before, before.requirements.bandwidth);
        QVERIFY(direct.ok());
        QCOMPARE(m_doc->design().control.ki, direct.value->controller.ki);
        QCOMPARE(m_doc->design().control.kd, direct.value->controller.kd);
        QCOMPARE(m_doc->design().control.kp, direct.value->controller.kp);
        QCOMPARE(m_doc->undoStack()->count(), 1);
        QVERIFY(m_panel->summaryLabel()->text().contains(QStringLiteral("Tuned for")));
        m_doc->undoStack()->undo();
        QCOMPARE(m_doc->design().control.ki, before.control.ki);
    }

    void replayShowsTheMagnifiedRun() {
        QVERIFY(runFor(5.0));
        const auto& samples = m_panel->lastRun()->simulation->samples;
        const Pose start = m_panel->lastRun()->reference.start;
        QCOMPARE(m_panel->replaySlider()->maximum(), static_cast<int>(samples.size()) - 1);
        QVERIFY(m_panel->playButton()->isEnabled());
        // The suggested magnification shows the largest excursion as 20 mm (a z step here).
        double peak = 0.0;
        for (const auto& sample : samples)
            for (int k = 0; k < 3; ++k)
                peak = std::max(peak, std::abs(sample.pose[k] - start[k]));
        QVERIFY(std::abs(m_panel->magnificationBox()->value() * peak - 20e-3) < 1e-3 * 20e-3 + peak);

        QSignalSpy shown(m_panel, &DynamicsPanel::replayPoseChanged);
        QSignalSpy ended(m_panel, &DynamicsPanel::replayEnded);
        const int index = static_cast<int>(samples.size()) / 2;
        m_panel->replaySlider()->setValue(index);
        QCOMPARE(shown.count(), 1);
        const Pose pose = shown.takeFirst().at(0).value<Pose>();
        const double factor = m_panel->magnificationBox()->value();
        for (int k = 0; k < 6; ++k)
            QCOMPARE(pose[k],
                     start[k] + factor * (samples[static_cast<std::size_t>(index)].pose[k] - start[k]));
        QCOMPARE(m_doc->pose(), start); // the document's pose is untouched
        // Play runs to the end on its timer; a pose change of the document stops the replay.
        m_panel->playButton()->click();
        QTRY_VERIFY_WITH_TIMEOUT(m_panel->replaySlider()->value() == m_panel->replaySlider()->maximum(),
                                 60000);
        QVERIFY(shown.count() > 1);
        m_doc->setPoseCoordinate(0, 1e-3);
        QCOMPARE(ended.count(), 1);
    }

    void replayMovesTheThreeDPlatform() {
        // In the main window, the replay draws the magnified pose in the 3D view: the scene's top plate is at
        // start + magnification × (q − start) of the sample on show, and back at the document's pose when the
        // replay ends. Needs the off-screen view, so an X server (ctest under xvfb-run).
        if (qEnvironmentVariableIsEmpty("DISPLAY"))
            QSKIP("no X server: the 3D view is the 'unavailable' label (run ctest under xvfb-run)");
        MainWindow::Options options;
        options.use_settings = false;
        options.render_mode = RenderMode::Offscreen;
        MainWindow window(options);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* view = dynamic_cast<ScenePlatformView*>(window.platformView());
        QVERIFY2(view != nullptr, "the 3D view is not a scene view");
        auto* panel = window.findChild<DynamicsPanel*>();
        QVERIFY(panel != nullptr);
        panel->durationBox()->setValue(2.0);
        QSignalSpy finished(panel, &DynamicsPanel::runFinished);
        panel->run();
        QVERIFY(finished.wait(300000));
        const auto& samples = panel->lastRun()->simulation->samples;
        const Pose start = panel->lastRun()->reference.start;
        // The scene's plate is where the pose puts it: P's origin at t, its axes R (pose conventions).
        auto expectPlateAt = [&](const Pose& pose, const char* what) {
            const Eigen::Matrix4d shown = view->scene().platformTransform();
            const double dt = (shown.block<3, 1>(0, 3) - pose.translation()).norm();
            const double dr = (shown.block<3, 3>(0, 0) - pose.rotation()).norm();
            QVERIFY2(dt < 1e-9 && dr < 1e-9,
                     qPrintable(QString("%1: plate %2 m / %3 from the pose").arg(what).arg(dt).arg(dr)));
        };
        expectPlateAt(window.document()->pose(), "before the replay");
        const double factor = panel->magnificationBox()->value();
        QVERIFY(factor > 1.0);
        double moved = 0.0;
        for (const int index : {static_cast<int>(samples.size()) / 4, static_cast<int>(samples.size()) - 1}) {
            panel->replaySlider()->setValue(index);
            Pose magnified = start;
            for (int k = 0; k < 6; ++k)
                magnified[k] =
                    start[k] + factor * (samples[static_cast<std::size_t>(index)].pose[k] - start[k]);
            expectPlateAt(magnified, "scrubbed");
            moved = std::max(
                moved, (view->scene().platformTransform().block<3, 1>(0, 3) - start.translation()).norm());
        }
        QVERIFY2(moved > 1e-3, qPrintable(QString("the plate moved only %1 m").arg(moved))); // visible
        // Play: every frame it draws is a replayed sample's magnified pose.
        panel->replaySlider()->setValue(0);
        int frames = 0;
        connect(panel, &DynamicsPanel::replayPoseChanged, this, [&](const Pose& pose) {
            ++frames;
            expectPlateAt(pose, "playing");
            QCOMPARE(pose, panel->replayPose(panel->replaySlider()->value()));
        });
        panel->playButton()->click();
        QTRY_VERIFY_WITH_TIMEOUT(panel->replaySlider()->value() == panel->replaySlider()->maximum(), 60000);
        QVERIFY(frames > 1);
        panel->stopReplay();
        expectPlateAt(window.document()->pose(), "after the replay");
    }

    void everyPlotExports() {
        QVERIFY(runFor(3.0));
        QTemporaryDir dir;
        const auto& samples = m_panel->lastRun()->simulation->samples;
        for (int index = 0; index < 4; ++index) {
            const QString base = dir.filePath(QStringLiteral("plot%1").arg(index));
            QCOMPARE(m_panel->exportPlot(index, base + QStringLiteral(".png"), false, QSize(800, 500)),
                     QString());
            const QImage image(base + QStringLiteral(".png"));
            QCOMPARE(image.size(), QSize(800, 500));
            QCOMPARE(m_panel->exportPlot(index, base + QStringLiteral(".svg")), QString());
            QFile svg(base + QStringLiteral(".svg"));
            QVERIFY(svg.open(QIODevice::ReadOnly));
            const QByteArray text = svg.readAll();
            QVERIFY(text.contains("<svg"));
            QVERIFY2(text.contains("<path") || text.contains("<polyline"), text.left(3000).constData());
            QCOMPARE(m_panel->exportPlot(index, base + QStringLiteral(".csv")), QString());
            QFile csv(base + QStringLiteral(".csv"));
            QVERIFY(csv.open(QIODevice::ReadOnly | QIODevice::Text));
            const QList<QByteArray> lines = csv.readAll().split('\n');
            const int rows = static_cast<int>(lines.size()) - 2; // header, final newline
            if (index < 3) {
                QCOMPARE(rows, static_cast<int>(samples.size()));
                // First data row: time in ms and, for the pose plot, the offset of the main axis in µm.
                const QList<QByteArray> first = lines[1].split(',');
                QVERIFY(std::abs(first[0].toDouble() - samples[0].time * 1e3) < 1e-9);
            } else {
                QCOMPARE(rows, DynamicsPanel::kResponsePoints);
            }
            QVERIFY(!lines[0].contains("nan") && !csv.fileName().isEmpty());
            // Never over an existing file unless asked.
            QVERIFY(!m_panel->exportPlot(index, base + QStringLiteral(".csv")).isEmpty());
        }
        QCOMPARE(m_panel->exportPlot(4, dir.filePath(QStringLiteral("modes.csv"))), QString());
        QVERIFY(!m_panel->exportPlot(4, dir.filePath(QStringLiteral("modes.png"))).isEmpty());
        QVERIFY(m_panel->exportPlot(0, dir.filePath(QStringLiteral("plot.txt")))
                    .contains(QStringLiteral(".png")));
    }

    void ticksAreNiceOnScreenAndInExports() {
        // Qt Charts' default ticks split the range in four (2.0, 2.55, 3.1, ...): every value axis carries
        // 1-2-5 ticks instead (support/ticks.h), on screen and in an export at another size.
        m_panel->resize(900, 700);
        m_panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_panel));
        QVERIFY(runFor(5.0));
        for (int index = 0; index < 4; ++index) {
            const auto axes = m_panel->chartView(index)->chart()->axes();
            int values = 0;
            for (QAbstractAxis* axis : axes)
                if (auto* value = qobject_cast<QValueAxis*>(axis)) {
                    ++values;
                    const QString why = notNice(value);
                    QVERIFY2(why.isEmpty(), qPrintable(why));
                }
            QCOMPARE(values,
                     index == DynamicsPlots::BodeTab ? 1 : 2); // the Bode frequency axis is logarithmic
        }
        // The time axis from 0 to 5 ms: ticks on whole milliseconds or halves, never 1.25 or 1.67.
        QValueAxis* time = nullptr;
        for (QAbstractAxis* axis : m_panel->chartView(0)->chart()->axes(Qt::Horizontal))
            time = qobject_cast<QValueAxis*>(axis);
        QVERIFY(time != nullptr);
        QCOMPARE(time->tickAnchor(), 0.0);
        QVERIFY(time->tickInterval() == 0.5 || time->tickInterval() == 1.0 || time->tickInterval() == 2.0);
        // An export lays the chart out at its own size and gives the ticks back after it.
        const double before = time->tickInterval();
        QTemporaryDir dir;
        QCOMPARE(m_panel->exportPlot(0, dir.filePath(QStringLiteral("wide.svg")), false, QSize(3000, 400)),
                 QString());
        QCOMPARE(time->tickInterval(), before);
        QVERIFY(notNice(time).isEmpty());
    }

    void playDrawsATimeCursor() {
        // The replay's sample is marked on the pose, leg-error and force plots by a vertical line at its time
        // spanning the plot, which follows Play and goes when the replay ends.
        QVERIFY(runFor(5.0));
        const auto& samples = m_panel->lastRun()->simulation->samples;
        for (int index = 0; index < 3; ++index) {
            QLineSeries* cursor = timeCursor(m_panel->chartView(index));
            QVERIFY2(cursor != nullptr, qPrintable(QString::number(index)));
            QVERIFY(!cursor->isVisible()); // no replay yet
        }
        QVERIFY(timeCursor(m_panel->chartView(DynamicsPlots::BodeTab)) == nullptr); // no time axis there
        const auto expectCursorAt = [&](int sample) {
            const double t = samples[static_cast<std::size_t>(sample)].time * 1e3; // ms
            for (int index = 0; index < 3; ++index) {
                QLineSeries* cursor = timeCursor(m_panel->chartView(index));
                QVERIFY(cursor->isVisible());
                const QList<QPointF> points = cursor->points();
                QCOMPARE(points.size(), 2);
                QCOMPARE(points[0].x(), t);
                QCOMPARE(points[1].x(), t);
                const auto* value =
                    qobject_cast<QValueAxis*>(m_panel->chartView(index)->chart()->axes(Qt::Vertical).front());
                QCOMPARE(points[0].y(), value->min());
                QCOMPARE(points[1].y(), value->max());
            }
        };
        const int middle = static_cast<int>(samples.size()) / 2;
        m_panel->replaySlider()->setValue(middle);
        expectCursorAt(middle);
        for (int index = 0; index < 3; ++index) { // not a legend entry
            QChart* chart = m_panel->chartView(index)->chart();
            for (QLegendMarker* marker : chart->legend()->markers(timeCursor(m_panel->chartView(index))))
                QVERIFY(!marker->isVisible());
        }
        int frames = 0;
        const auto frame = connect(m_panel, &DynamicsPanel::replayPoseChanged, this, [&] {
            ++frames;
            expectCursorAt(m_panel->replaySlider()->value());
        });
        m_panel->playButton()->click();
        QTRY_VERIFY_WITH_TIMEOUT(m_panel->replaySlider()->value() == m_panel->replaySlider()->maximum(),
                                 60000);
        QVERIFY(frames > 1);
        disconnect(frame);
        // A picture of the plots with the cursor at a third of the run, and of the modes table.
        m_panel->resize(900, 1100);
        m_panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_panel));
        m_panel->replaySlider()->setValue(static_cast<int>(samples.size()) / 3);
        QCoreApplication::processEvents();
        for (int index = 0; index < 3; ++index) { // the plot with its cursor, as exported at 800 × 500
            const QString picture =
                QDir::temp().filePath(QStringLiteral("stewart-dynamics-plot%1-replay.png").arg(index));
            QFile::remove(picture);
            QCOMPARE(m_panel->exportPlot(index, picture, true, QSize(800, 500)), QString());
            qInfo("plot picture: %s", qPrintable(picture));
        }
        m_panel->plots()->setCurrentIndex(DynamicsPlots::ModesTab);
        QCoreApplication::processEvents();
        const QString modes = QDir::temp().filePath(QStringLiteral("stewart-dynamics-modes.png"));
        QVERIFY(m_panel->plots()->grab().save(modes));
        qInfo("modes picture: %s", qPrintable(modes));
        m_panel->plots()->setCurrentIndex(0);
        m_panel->stopReplay();
        for (int index = 0; index < 3; ++index)
            QVERIFY(!timeCursor(m_panel->chartView(index))->isVisible());
        // The cursor is not data: the CSV of the pose plot has the reference and the pose only.
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("pose.csv"));
        QCOMPARE(m_panel->exportPlot(0, csv), QString());
        QFile file(csv);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readLine().count(','), 2);
    }

    void theModesTabShowsEachModesShape() {
        // Each open-loop mode's shape, as the core computes it at the run's start pose (the oracle: linearise
        // and naturalModes called here), one column per pose component with its unit, in the table and in
        // its CSV; the closed-loop poles have none.
        QVERIFY(runFor(3.0));
        const dynamics::Modes modes =
            dynamics::naturalModes(dynamics::linearise(m_doc->design(), m_panel->lastRun()->reference.start));
        QTableWidget* table = m_panel->modesTable();
        QCOMPARE(table->columnCount(), DynamicsPlots::kModeShapeColumn + 6);
        QCOMPARE(table->horizontalHeaderItem(DynamicsPlots::kModeShapeColumn)->text(),
                 QStringLiteral("x [m]"));
        QCOMPARE(table->horizontalHeaderItem(DynamicsPlots::kModeShapeColumn + 5)->text(),
                 QStringLiteral("rz [rad]"));
        for (int k = 0; k < 6; ++k) {
            double largest = 0.0;
            for (int c = 0; c < 6; ++c) {
                const QTableWidgetItem* item = table->item(k, DynamicsPlots::kModeShapeColumn + c);
                QVERIFY(item != nullptr);
                const double shown = item->data(Qt::UserRole).toDouble();
                QVERIFY2(std::abs(shown - modes.shapes(c, k)) < 1e-12,
                         qPrintable(QStringLiteral("mode %1 component %2: %3 against %4")
                                        .arg(k + 1)
                                        .arg(c)
                                        .arg(shown)
                                        .arg(modes.shapes(c, k))));
                QCOMPARE(item->text().replace(QChar(0x2212), QLatin1Char('-')).toDouble() + 0.0,
                         std::round(shown * 100) / 100 + 0.0);
                QVERIFY(item->text() != QStringLiteral("−0.00"));
                largest = std::max(largest, std::abs(shown));
            }
            QVERIFY(std::abs(largest - 1.0) < 1e-12);
        }
        for (int r = 6; r < table->rowCount(); ++r)
            QCOMPARE(table->item(r, DynamicsPlots::kModeShapeColumn)->text(), QStringLiteral("—"));
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("modes.csv"));
        QCOMPARE(m_panel->exportPlot(DynamicsPlots::ModesTab, csv), QString());
        QFile file(csv);
        QVERIFY(file.open(QIODevice::ReadOnly | QIODevice::Text));
        const QList<QByteArray> lines = file.readAll().split('\n');
        QCOMPARE(lines[0], QByteArray("mode,frequency [Hz],damping ratio,shape x [m],shape y [m],shape z [m],"
                                      "shape rx [rad],shape ry [rad],shape rz [rad]"));
        const QList<QByteArray> first = lines[1].split(',');
        QCOMPARE(first.size(), 9);
        for (int c = 0; c < 6; ++c)
            QVERIFY(std::abs(first[3 + c].toDouble() - modes.shapes(c, 0)) < 1e-11);
        QVERIFY(lines[7].endsWith(",,,,,,")); // a closed-loop pole: no shape
    }

    void svgIsLaidOutAtTheChosenSize() {
        // The SVG is the PNG's layout as vectors: one user unit per logical pixel at 96 dpi (800 × 500 was
        // written as a cramped 400 × 250); a larger one is drawn larger, its text with it.
        QVERIFY(runFor(3.0));
        QTemporaryDir dir;
        for (const QSize size : {QSize(800, 500), QSize(1600, 1000)}) {
            const QString path = dir.filePath(QStringLiteral("pose-%1.svg").arg(size.width()));
            QCOMPARE(m_panel->exportPlot(0, path, false, size), QString());
            QFile file(path);
            QVERIFY(file.open(QIODevice::ReadOnly));
            QXmlStreamReader xml(&file);
            QString width, viewBox;
            double scale = 0.0;
            while (!xml.atEnd())
                if (xml.readNext() == QXmlStreamReader::StartElement) {
                    if (xml.name() == QLatin1String("svg")) {
                        width = xml.attributes().value(QLatin1String("width")).toString();
                        viewBox = xml.attributes().value(QLatin1String("viewBox")).toString();
                    } else if (xml.name() == QLatin1String("g") && scale == 0.0) {
                        const auto m =
                            QRegularExpression(QStringLiteral("matrix\\(([-0-9.e]+),([-0-9.e]+),"))
                                .match(xml.attributes().value(QLatin1String("transform")).toString());
                        if (m.hasMatch())
                            scale = std::hypot(m.captured(1).toDouble(), m.captured(2).toDouble());
                    }
                }
            QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
            QCOMPARE(viewBox.simplified(), QStringLiteral("0 0 %1 %2").arg(size.width()).arg(size.height()));
            QVERIFY2(std::abs(width.chopped(2).toDouble() - size.width() * 25.4 / 96) < 0.01,
                     qPrintable(width));
            QVERIFY2(std::abs(scale - exportDrawScale(size)) < 1e-3, qPrintable(QString::number(scale)));
        }
        const QString picture = QDir::temp().filePath(QStringLiteral("stewart-dynamics-pose.svg"));
        QFile::remove(picture);
        QCOMPARE(m_panel->exportPlot(0, picture, false, DynamicsPanel::kPlotExportSize), QString());
        qInfo("SVG: %s", qPrintable(picture));
        QCOMPARE(exportDrawScale(QSize(800, 500)), 1.0);
        QVERIFY(std::abs(exportDrawScale(QSize(1600, 1000)) - 1000.0 / 600.0) < 1e-12);
    }

    void exportTypedWithoutAnExtensionTakesTheFilters() {
        // The Export button's dialog, answered as a user would: "pose" typed with SVG chosen writes pose.svg
        // (it was refused: "the file name must end in .png, .svg or .csv"), the trajectory filter pose.csv.
        QVERIFY(runFor(3.0));
        QTemporaryDir dir;
        auto* button = m_panel->findChild<QPushButton*>(QStringLiteral("dynamicsExport"));
        QVERIFY(button != nullptr);
        const auto svg =
            testing::answerNextFileDialog(dir.filePath(QStringLiteral("pose")), QStringLiteral("SVG"));
        button->click();
        QVERIFY(svg->answered);
        QTRY_VERIFY(QFile::exists(dir.filePath(QStringLiteral("pose.svg"))));
        QVERIFY2(svg->messages.isEmpty(), qPrintable(svg->messages.join('\n')));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("pose"))));
        const auto csv =
            testing::answerNextFileDialog(dir.filePath(QStringLiteral("run")), QStringLiteral("Trajectory"));
        button->click();
        QVERIFY(csv->answered);
        QTRY_VERIFY(QFile::exists(dir.filePath(QStringLiteral("run.csv"))));
        QVERIFY2(csv->messages.isEmpty(), qPrintable(csv->messages.join('\n')));
    }

    void decimationKeepsEveryBucketsExtremes() {
        // A known series: a slow sine with single-sample spikes up and down (a force crossing force_max for
        // one sample), 10 001 points as a 1 s run at 10 kHz gives.
        const qsizetype n = 10001;
        QList<QPointF> points;
        for (qsizetype i = 0; i < n; ++i) {
            double y = std::sin(2e-3 * static_cast<double>(i));
            if (i % 997 == 500)
                y += 5.0;
            if (i % 1231 == 7)
                y -= 7.0;
            points.append(QPointF(1e-1 * static_cast<double>(i), y));
        }
        const QList<QPointF> shown = decimateMinMax(points, 2000);
        QVERIFY(shown.size() <= 2000);
        QVERIFY(shown.size() > 1000);
        QCOMPARE(shown.front(), points.front());
        QCOMPARE(shown.back(), points.back());
        // A subsequence of the samples, in their order (x increasing).
        qsizetype at = 0;
        for (const QPointF& p : shown) {
            while (at < n && points[at] != p)
                ++at;
            QVERIFY2(at < n, "a decimated point is not a sample, or out of order");
            ++at;
        }
        // Every bucket's min and max (the buckets as the header defines them) are kept.
        const qsizetype buckets = (2000 - 2) / 2, interior = n - 2;
        for (qsizetype b = 0; b < buckets; ++b) {
            const qsizetype begin = 1 + b * interior / buckets, end = 1 + (b + 1) * interior / buckets;
            const auto [low, high] = std::minmax_element(points.begin() + begin, points.begin() + end,
                                                         [](QPointF a, QPointF c) { return a.y() < c.y(); });
            QVERIFY2(shown.contains(*low), qPrintable(QStringLiteral("bucket %1 min").arg(b)));
            QVERIFY2(shown.contains(*high), qPrintable(QStringLiteral("bucket %1 max").arg(b)));
        }
        // So every spike stays visible.
        for (qsizetype i = 0; i < n; ++i)
            if (i % 997 == 500 || i % 1231 == 7)
                QVERIFY2(shown.contains(points[i]), qPrintable(QStringLiteral("spike at %1").arg(i)));
        // A short series is drawn as it is.
        const QList<QPointF> few = points.mid(0, 2000);
        QCOMPARE(decimateMinMax(few, 2000), few);
    }

    void aLongRunIsDrawnDecimatedAndExportsEverySample() {
        QVERIFY(runFor(300.0)); // ms: 3001 samples at 10 kHz
        const auto& samples = m_panel->lastRun()->simulation->samples;
        QVERIFY(static_cast<qsizetype>(samples.size()) > kMaxPlotPoints);
        for (int leg = 0; leg < 6; ++leg) {
            const QList<QPointF> drawn =
                seriesPoints(m_panel->chartView(2), QStringLiteral("leg %1").arg(leg + 1));
            QVERIFY(!drawn.isEmpty() && drawn.size() <= kMaxPlotPoints);
            // The peak force of each leg is drawn (the ±force_max check the eye makes).
            double peak = 0.0, low = 0.0;
            for (const control::SimulationSample& sample : samples) {
                peak = std::max(peak, sample.actuator_forces[leg]);
                low = std::min(low, sample.actuator_forces[leg]);
            }
            double drawnPeak = 0.0, drawnLow = 0.0;
            for (const QPointF& p : drawn) {
                drawnPeak = std::max(drawnPeak, p.y());
                drawnLow = std::min(drawnLow, p.y());
            }
            QCOMPARE(drawnPeak, peak);
            QCOMPARE(drawnLow, low);
        }
        QVERIFY(pointsOf(m_panel->chartView(0), QStringLiteral("pose")) <= kMaxPlotPoints);

        // The CSV has every sample, each equal to the core's numbers (12 significant digits).
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("forces.csv"));
        QCOMPARE(m_panel->exportPlot(2, path), QString());
        QFile csv(path);
        QVERIFY(csv.open(QIODevice::ReadOnly | QIODevice::Text));
        const QList<QByteArray> lines = csv.readAll().split('\n');
        QCOMPARE(static_cast<qsizetype>(lines.size()) - 2, static_cast<qsizetype>(samples.size()));
        const auto near = [](double a, double b) {
            return std::abs(a - b) <= 1e-11 * std::max(1.0, std::abs(b));
        };
        for (std::size_t r = 0; r < samples.size(); ++r) {
            const QList<QByteArray> cells = lines[static_cast<qsizetype>(r) + 1].split(',');
            QCOMPARE(cells.size(), 7);
            QVERIFY2(near(cells[0].toDouble(), samples[r].time * 1e3),
                     lines[static_cast<qsizetype>(r) + 1].constData());
            for (int leg = 0; leg < 6; ++leg)
                QVERIFY2(near(cells[leg + 1].toDouble(), samples[r].actuator_forces[leg]),
                         lines[static_cast<qsizetype>(r) + 1].constData());
        }
        // The pose plot too: reference, then pose, every sample.
        const QString posePath = dir.filePath(QStringLiteral("pose.csv"));
        QCOMPARE(m_panel->exportPlot(0, posePath), QString());
        QFile poseCsv(posePath);
        QVERIFY(poseCsv.open(QIODevice::ReadOnly | QIODevice::Text));
        const QList<QByteArray> poseLines = poseCsv.readAll().split('\n');
        QCOMPARE(static_cast<qsizetype>(poseLines.size()) - 2, static_cast<qsizetype>(samples.size()));
        QVERIFY(poseLines[0].contains("reference") &&
                poseLines[0].indexOf("reference") < poseLines[0].indexOf("pose ("));
        const int axis = m_panel->lastRun()->simulation->summary.axis;
        const double start = m_panel->lastRun()->reference.start[axis];
        const QList<QByteArray> last = poseLines[static_cast<qsizetype>(samples.size())].split(',');
        QVERIFY(near(last[2].toDouble(), (samples.back().pose[axis] - start) * 1e6));
    }

    void refusedRunSaysWhy() {
        // A reference far outside the workspace is refused up front, naming the limit.
        m_panel->amplitudeBox()->setValue(1e5); // 100 mm up: the legs would need ~450 mm, beyond 400 mm
        QVERIFY(runFor(2.0));
        const DynamicsRun* run = m_panel->lastRun();
        QVERIFY(run != nullptr);
        QVERIFY(!run->simulation.has_value());
        QVERIFY(!run->problems.empty());
        const QString summary = m_panel->summaryLabel()->text();
        QVERIFY2(summary.contains(QStringLiteral("Not computed")), qPrintable(summary));
        QVERIFY(summary.contains(QStringLiteral("leg")));
        QVERIFY(!hasNonFiniteText(summary));
    }

    void pngExportHasTheChosenSizeAndResolution() {
        // The choice is the heat map's (png_export.h): 1×, 2× and 3× of the same layout.
        PngScaleBox box;
        QCOMPARE(box.count(), 3);
        QCOMPARE(box.itemData(1).toDouble(), 2.0);
        QVERIFY(box.itemText(1).contains(QStringLiteral("192 dpi")));
        box.setScale(3.0);
        QCOMPARE(box.scale(), 3.0);

        QVERIFY(runFor(3.0));
        QTemporaryDir dir;
        QRect drawnAtOne;
        for (const double scale : {1.0, 2.0, 3.0}) {
            const QString path = dir.filePath(QStringLiteral("pose-%1x.png").arg(scale));
            QCOMPARE(m_panel->exportPlot(0, path, false, QSize(640, 400), scale), QString());
            const QImage image(path);
            QCOMPARE(image.size(), QSize(640, 400) * scale);
            // The PNG's pHYs chunk, read from the bytes: pixels per metre in x and y, unit 1 (metre), for
            // 96 × scale dpi.
            QFile file(path);
            QVERIFY(file.open(QIODevice::ReadOnly));
            const QByteArray bytes = file.readAll();
            const qsizetype at = bytes.indexOf("pHYs");
            QVERIFY2(at > 0, "no pHYs chunk");
            auto be32 = [&bytes](qsizetype i) {
                return (quint32(quint8(bytes[i])) << 24) | (quint32(quint8(bytes[i + 1])) << 16) |
                       (quint32(quint8(bytes[i + 2])) << 8) | quint32(quint8(bytes[i + 3]));
            };
            const auto expected = static_cast<quint32>(std::lround(96.0 * scale / 0.0254));
            QCOMPARE(be32(at + 4), expected);
            QCOMPARE(be32(at + 8), expected);
            QCOMPARE(int(bytes[at + 12]), 1);
            QVERIFY(std::abs(image.dotsPerMeterX() * 0.0254 - 96.0 * scale) < 0.05);
            // The same layout, drawn with more pixels: the box around everything drawn (not white) is the
            // 1× image's box times the scale, and spans most of the image.
            QRect drawn;
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x)
                    if (qGray(image.pixel(x, y)) < 200)
                        drawn |= QRect(x, y, 1, 1);
            QVERIFY(drawn.width() > image.width() * 8 / 10 && drawn.height() > image.height() * 8 / 10);
            if (scale == 1.0)
                drawnAtOne = drawn;
            const double slack = 2.0 * scale;
            for (const auto& [got, one] :
                 {std::pair{drawn.left(), drawnAtOne.left()}, std::pair{drawn.top(), drawnAtOne.top()},
                  std::pair{drawn.right() + 1, drawnAtOne.right() + 1},
                  std::pair{drawn.bottom() + 1, drawnAtOne.bottom() + 1}})
                QVERIFY2(
                    std::abs(got - one * scale) <= slack,
                    qPrintable(QStringLiteral("%1 px at %2×, %3 px at 1×").arg(got).arg(scale).arg(one)));
        }
        QVERIFY(
            !m_panel->exportPlot(0, dir.filePath(QStringLiteral("big.png")), false, QSize(8000, 8000), 3.0)
                 .isEmpty());
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("big.png"))));
    }

    void trajectoryCsvIsTheCliFileAndTheLegLengthsAreThePoses() {
        const QString shipped =
            QStringLiteral(STEWART_SOURCE_DIR "/resources/designs/tabletop-sos.stewart.json");
        const auto file = readDesignFile(shipped.toStdString());
        QVERIFY(file.ok());
        m_doc->reset(*file.value);
        QTemporaryDir dir;
        QVERIFY(!m_panel->exportTrajectory(dir.filePath(QStringLiteral("none.csv"))).isEmpty()); // no run yet
        m_panel->kindBox()->setCurrentIndex(0);                                                  // step
        m_panel->axisBox()->setCurrentIndex(2);                                                  // z
        QVERIFY(runFor(8.0));                                                                    // ms
        QVERIFY(m_panel->lastRun() && m_panel->lastRun()->simulation);
        const QString gui = dir.filePath(QStringLiteral("gui.csv"));
        QCOMPARE(m_panel->exportTrajectory(gui), QString());
        QVERIFY(!m_panel->exportTrajectory(gui).isEmpty()); // never over an existing file unless asked
        QCOMPARE(m_panel->exportTrajectory(gui, true), QString());

        // The same run from the command line: the same reference, duration and start pose (home).
        const control::Reference ref = m_panel->reference();
        QCOMPARE(ref.kind, control::ReferenceKind::Step);
        QCOMPARE(ref.step_time, 0.0);
        const QString cli = dir.filePath(QStringLiteral("cli.csv"));
        QProcess process;
        process.start(QStringLiteral(STEWART_BINARY_DIR "/app/stewart-cli"),
                      {QStringLiteral("simulate"), shipped, QStringLiteral("--reference"),
                       QStringLiteral("step:z:%1:0").arg(ref.amplitude, 0, 'g', 17),
                       QStringLiteral("--duration"), QString::number(8.0 / 1e3, 'g', 17),
                       QStringLiteral("--csv"), cli});
        QVERIFY(process.waitForFinished(300000));
        QVERIFY2(process.exitCode() == 0, process.readAllStandardError().constData());
        QFile a(gui), b(cli);
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        const QByteArray text = a.readAll();
        QCOMPARE(text, b.readAll());

        // Every row: time, pose (6), reference (6), leg lengths (6), ...; the leg lengths are the inverse
        // kinematics of the row's pose.
        const QList<QByteArray> lines = text.split('\n');
        const QList<QByteArray> header = lines.front().split(',');
        QCOMPARE(header.mid(0, 7), (QList<QByteArray>{"time", "x", "y", "z", "rx", "ry", "rz"}));
        QCOMPARE(header[13], QByteArray("leg_length_1"));
        QCOMPARE(header[18], QByteArray("leg_length_6"));
        const auto& samples = m_panel->lastRun()->simulation->samples;
        QCOMPARE(lines.size() - 2, static_cast<qsizetype>(samples.size())); // header, final newline
        const Design& design = m_doc->design();
        double worst = 0.0;
        for (qsizetype r = 1; r + 1 < lines.size(); ++r) {
            const QList<QByteArray> cells = lines[r].split(',');
            QCOMPARE(cells.size(), 37); // time, pose, reference, lengths, errors, forces, saturated
            Pose pose;
            for (int k = 0; k < 6; ++k)
                pose[k] = cells[1 + k].toDouble();
            const Vector6 lengths = legLengths(design, pose);
            for (int i = 0; i < 6; ++i)
                worst = std::max(worst, std::abs(cells[13 + i].toDouble() - lengths[i]));
        }
        QVERIFY2(worst <= 1e-9, qPrintable(QString::number(worst)));
        QVERIFY(!text.contains("nan") && !text.contains("inf"));
    }

    // A unit switch relabels the plots, the amplitude and the summary in place: the same run (not computed
    // again, not stale), the same SI values, the document untouched.
    void aUnitSwitchRelabelsAndKeepsTheRunFresh() {
        m_panel->durationBox()->setValue(2.0);
        QSignalSpy finished(m_panel, &DynamicsPanel::runFinished);
        m_panel->run();
        QVERIFY(finished.wait(300000));
        const DynamicsRun* run = m_panel->lastRun();
        QVERIFY(run != nullptr && run->simulation.has_value());
        const double amplitude = m_panel->reference().amplitude;
        const QList<QPointF> before = seriesPoints(m_panel->chartView(0), QStringLiteral("reference"));
        QVERIFY(!before.isEmpty());
        QVERIFY(axisTitle(m_panel->chartView(0), Qt::AlignLeft).contains(QStringLiteral("[µm]")));
        QVERIFY(axisTitle(m_panel->chartView(1), Qt::AlignLeft).contains(QStringLiteral("[µm]")));
        QCOMPARE(m_panel->amplitudeBox()->suffix(), QStringLiteral(" µm"));
        QVERIFY(m_panel->summaryLabel()->text().contains(QStringLiteral(" µm")));
        const int undoSteps = m_doc->undoStack()->count();

        m_units->setSystem(UnitSystem::SI);
        QVERIFY(!m_panel->isBusy()); // nothing computed again
        QCOMPARE(m_panel->lastRun(), run);
        QVERIFY(!m_panel->isStale());
        QVERIFY(!m_panel->summaryLabel()->text().contains(QStringLiteral("Stale")));
        QVERIFY(!m_panel->chartView(0)->chart()->title().contains(QStringLiteral("stale")));
        QCOMPARE(m_panel->amplitudeBox()->suffix(), QStringLiteral(" m"));
        QCOMPARE(m_panel->reference().amplitude, amplitude);
        QVERIFY(!m_panel->summaryLabel()->text().contains(QStringLiteral("µm")));
        QTRY_VERIFY(!seriesPoints(m_panel->chartView(0), QStringLiteral("reference")).isEmpty());
        QVERIFY(axisTitle(m_panel->chartView(0), Qt::AlignLeft).contains(QStringLiteral("[m]")));
        QVERIFY(axisTitle(m_panel->chartView(1), Qt::AlignLeft).contains(QStringLiteral("[m]")));
        const QList<QPointF> after = seriesPoints(m_panel->chartView(0), QStringLiteral("reference"));
        QCOMPARE(after.size(), before.size());
        QCOMPARE(after.back().x(), before.back().x()); // ms in both systems
        QVERIFY(std::abs(after.back().y() * 1e6 - before.back().y()) <= 1e-9 * std::abs(before.back().y()));
        QCOMPARE(m_doc->undoStack()->count(), undoSteps);
        QVERIFY(!m_doc->isModified());
        QCOMPARE(finished.count(), 1);
    }

    // The dock's closed loop is the core's (control::closedLoopAt) with its stability check: gains that make
    // the loop unstable give no Bode plot and say why.
    void anUnstableLoopHasNoResponse() {
        const ParameterSpec* ki = findParameter("control.ki");
        QVERIFY(ki != nullptr);
        QVERIFY(!m_doc->setParameter(*ki, 1e12).has_value());
        QVERIFY(runFor(2.0));
        const DynamicsRun* run = m_panel->lastRun();
        QVERIFY(run != nullptr);
        QVERIFY(!run->response.has_value());
        QVERIFY(!run->poles.empty());
        const QString summary = m_panel->summaryLabel()->text();
        QVERIFY2(summary.contains(QStringLiteral("unstable")), qPrintable(summary));
        QCOMPARE(summary.count(QStringLiteral("unstable")), 1); // the run and the response refused, said once
        QVERIFY(summary.contains(QStringLiteral("control.ki")));
        QVERIFY(m_panel->chartView(3)->chart()->series().isEmpty());
    }

    // The dock in the main window at 1280 × 720, after a run, in both unit systems: it fits its dock (no
    // horizontal scrolling), and the pictures are written for people to look at.
    void theDockAt1280x720() {
        MainWindow::Options options;
        options.use_settings = false;
        options.render_mode =
            qEnvironmentVariableIsEmpty("DISPLAY") ? RenderMode::Unavailable : RenderMode::Offscreen;
        MainWindow window(options);
        window.resize(1280, 720);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* dock = window.findChild<QDockWidget*>(QStringLiteral("dynamicsDock"));
        QVERIFY(dock != nullptr);
        dock->raise();
        auto* panel = window.findChild<DynamicsPanel*>();
        QTRY_VERIFY(panel->isVisible());
        panel->durationBox()->setValue(5.0);
        QSignalSpy finished(panel, &DynamicsPanel::runFinished);
        panel->run();
        QVERIFY(finished.wait(300000));
        auto* units = window.findChild<DisplayUnits*>();
        QVERIFY(units != nullptr);
        for (const UnitSystem system : {UnitSystem::Engineering, UnitSystem::SI}) {
            units->setSystem(system);
            QTRY_VERIFY(!seriesPoints(panel->chartView(0), QStringLiteral("pose")).isEmpty());
            QCoreApplication::processEvents();
            // That no field of the dock is cut off at 1280 × 720 is checked by everyPanelFitsAtCommonSizes.
            if (auto* scroll = qobject_cast<QScrollArea*>(dock->widget()))
                qInfo("horizontal scroll bar shown: %d", scroll->horizontalScrollBar()->isVisible());
            QVERIFY(!panel->isStale());
            const QString path = QDir::temp().filePath(
                QStringLiteral("stewart-dynamics-dock-%1.png").arg(toQString(enumName(system))));
            QVERIFY(window.grab().save(path));
            qInfo("dock picture: %s", qPrintable(path));
        }
        // During Play: the time cursor on the plot, the 3D view at the magnified pose.
        units->setSystem(UnitSystem::Engineering);
        QTRY_VERIFY(!seriesPoints(panel->chartView(0), QStringLiteral("pose")).isEmpty());
        panel->playButton()->click();
        QTRY_VERIFY(panel->replaySlider()->value() > panel->replaySlider()->maximum() / 3);
        panel->playButton()->click(); // pause there
        if (auto* scroll = qobject_cast<QScrollArea*>(dock->widget()))
            scroll->ensureWidgetVisible(panel->plots()); // the plots with their cursor in the picture
        QCoreApplication::processEvents();
        const QString playing = QDir::temp().filePath(QStringLiteral("stewart-dynamics-dock-replay.png"));
        QVERIFY(window.grab().save(playing));
        qInfo("dock picture: %s", qPrintable(playing));
    }

    // The dock's limits are the core's (control/request_limits.h).
    void theBoxesStopAtTheCoresLimits() {
        QCOMPARE(m_panel->durationBox()->maximum(), control::kMaxSimulationDuration * 1e3);
        QCOMPARE(m_panel->frequencyBox()->maximum(), control::kMaxResponseFrequency);
    }

    // The controller without the widgets: results delivered with the core's closed loop over the default
    // range; stale after a design change (once); a request beyond the core's limit refused, naming it.
    void theControllerDeliversAndGoesStale() {
        DesignDocument doc;
        DynamicsController controller(&doc);
        QSignalSpy delivered(&controller, &DynamicsController::runDelivered);
        QSignalSpy stale(&controller, &DynamicsController::becameStale);
        control::Reference reference;
        reference.start = doc.pose();
        reference.axis = 2;
        reference.amplitude = 1e-6;
        QVERIFY(controller.run(DynamicsRequest{.reference = reference, .duration = 2e-3}).empty());
        QVERIFY(controller.isBusy());
        QVERIFY(delivered.wait(300000));
        const DynamicsRun* run = controller.lastRun();
        QVERIFY(run != nullptr && run->simulation && run->response);
        QCOMPARE(run->response->frequency.size(), std::size_t{DynamicsController::kResponsePoints});
        QCOMPARE(run->response->frequency.front(), control::kDefaultResponseRange.from);
        QCOMPARE(run->response->frequency.back(), control::kDefaultResponseRange.to);
        const control::ClosedLoop loop =
            control::closedLoopAt(doc.design(), doc.pose(), DynamicsController::kResponsePoints);
        QCOMPARE(run->poles.size(), loop.poles.size());
        QCOMPARE(run->response->bandwidth, loop.response->bandwidth);
        QVERIFY(!controller.isStale());
        const ParameterSpec* kp = findParameter("control.ki"); // kp is 0 by default
        QVERIFY(!doc.setParameter(*kp, 0.9 * kp->get(doc.design())).has_value());
        QVERIFY(controller.isStale());
        QVERIFY(!doc.setParameter(*kp, 0.8 * kp->get(doc.design())).has_value());
        QCOMPARE(stale.count(), 1);
        QCOMPARE(controller.lastRun(), run); // kept
    }

    void theControllerRefusesARequestBeyondTheCoresLimit() {
        DesignDocument doc;
        DynamicsController controller(&doc);
        QSignalSpy delivered(&controller, &DynamicsController::runDelivered);
        control::Reference reference;
        reference.start = doc.pose();
        const double tooLong = 2.0 * control::kMaxSimulationDuration;
        const Problems refused = controller.run(DynamicsRequest{.reference = reference, .duration = tooLong});
        QCOMPARE(refused.size(), std::size_t{1});
        QCOMPARE(refused.front().path, std::string("duration"));
        QVERIFY2(refused.front().message.find("at most " + formatValue(control::kMaxSimulationDuration) +
                                              " s") != std::string::npos,
                 refused.front().message.c_str());
        QVERIFY(!controller.isBusy()); // nothing started
        QCOMPARE(delivered.count(), 1);
        QVERIFY(controller.lastRun() != nullptr && !controller.lastRun()->simulation);
        QCOMPARE(controller.lastRun()->problems.front().message, refused.front().message);
    }

private:
    //! Runs the dock for `milliseconds` of simulated time and waits until the run is shown.
    [[nodiscard]] bool runFor(double milliseconds) {
        m_panel->durationBox()->setValue(milliseconds);
        QSignalSpy finished(m_panel, &DynamicsPanel::runFinished);
        m_panel->run();
        return finished.wait(300000) && m_panel->lastRun() != nullptr;
    }

    DesignDocument* m_doc = nullptr;
    DisplayUnits* m_units = nullptr;
    DynamicsPanel* m_panel = nullptr;
};

QTEST_MAIN(TestDynamicsPanel)
#include "test_dynamics_panel.moc"
