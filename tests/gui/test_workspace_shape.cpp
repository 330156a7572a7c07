//! The workspace shown in the 3D view (WorkspaceShapeController) under Qt's offscreen platform: nothing is
//! computed while hidden; the grid is the core's for the document's design and orientation; a move at the
//! same orientation keeps it, an orientation or design change recomputes it; an unreachable pose falls back
//! to the home position; an orientation with no workspace gives a message, not a crash; requests during a
//! computation are coalesced to the newest; the main window's View > Workspace and status line.

#include "stewart/model/parameters.h"
#include "stewart/test/gui_support.h"
#include "stewart/widgets/window/main_window.h"
#include "stewart/widgets/workspace/shape_controller.h"

#include <QAction>
#include <QLabel>
#include <QtTest/QtTest>

#include <algorithm>

using namespace stewart;
using namespace stewart::widgets;
using stewart::widgets::testing::kHangDeadlineMs;
using stewart::widgets::testing::runIdlePeriod;

namespace {

//! Wait until the controller is idle with a grid or problems.
bool settle(WorkspaceShapeController& c) {
    return QTest::qWaitFor([&] { return !c.isRunning() && (c.grid() || !c.problems().empty()); },
                           kHangDeadlineMs);
}

//! The grid computed directly by the core for `design` grown from `pose`.
workspace::WorkspaceGrid direct(const Design& design, const Pose& pose, int resolution) {
    workspace::WorkspaceGridOptions o;
    o.resolution = resolution;
    return *workspace::sampleWorkspaceGrid(design, pose, o).value;
}

} // namespace

class TestWorkspaceShape : public QObject {
    Q_OBJECT

private slots:
    void hiddenComputesNothing() {
        DesignDocument doc;
        WorkspaceShapeController c(&doc);
        doc.setPoseCoordinate(5, 0.01);
        runIdlePeriod(); // nothing to wait for: this proves that nothing is computed while hidden
        QCOMPARE(c.computations(), 0);
        QVERIFY(!c.grid());
        QVERIFY(c.summary().isEmpty());
    }

    void gridIsTheCoresAndFollowsTheOrientation() {
        DesignDocument doc;
        WorkspaceShapeController c(&doc);
        c.setResolution(32);
        QSignalSpy shapes(&c, &WorkspaceShapeController::shapeChanged);
        c.setDisplay(WorkspaceDisplay::Surface);
        QVERIFY(settle(c));
        QVERIFY(shapes.count() >= 2); // the display, then the grid
        QVERIFY(c.problems().empty());
        const workspace::WorkspaceGrid expected = direct(doc.design(), doc.pose(), 32);
        QCOMPARE(c.grid()->counts, expected.counts);
        QCOMPARE(c.grid()->reachable_nodes, expected.reachable_nodes);
        QVERIFY(c.grid()->margin == expected.margin);
        QVERIFY(c.summary().contains(QString::number(expected.reachable_nodes)));
        QVERIFY(c.summary().contains(QStringLiteral("32 × 32")) ||
                c.summary().contains(QStringLiteral("× 32")));

        // A move at the same orientation keeps the grid.
        const auto kept = c.grid();
        const int before = c.computations();
        doc.setPoseCoordinate(0, 0.01);
        doc.setPoseCoordinate(2, -0.005);
        QVERIFY(!c.isRunning()); // a computation would have started at once
        runIdlePeriod();         // and this proves that none starts later
        QCOMPARE(c.computations(), before);
        QCOMPARE(c.grid(), kept);

        // A turn recomputes it at the new orientation.
        doc.setPoseCoordinate(5, 0.05);
        QVERIFY(QTest::qWaitFor([&] { return !c.isRunning() && c.grid() && c.grid()->pose.rz == 0.05; },
                                kHangDeadlineMs));
        QCOMPARE(c.grid()->reachable_nodes, direct(doc.design(), doc.pose(), 32).reachable_nodes);

        // So does a design change.
        const ParameterSpec* radius = findParameter("platform_radius");
        QVERIFY(radius != nullptr);
        QVERIFY(!doc.setParameter(*radius, 0.16));
        QVERIFY(QTest::qWaitFor([&] { return !c.isRunning() && c.computations() > before + 1; },
                                kHangDeadlineMs));
        QCOMPARE(c.grid()->reachable_nodes, direct(doc.design(), doc.pose(), 32).reachable_nodes);
    }

    void unreachablePoseFallsBackToHomePosition() {
        DesignDocument doc;
        WorkspaceShapeController c(&doc);
        c.setResolution(24);
        doc.setPoseCoordinate(2, 0.2); // 200 mm up: every leg too long
        QVERIFY(!doc.violations().empty());
        c.setDisplay(WorkspaceDisplay::Points);
        QVERIFY(settle(c));
        QVERIFY(c.problems().empty());
        QCOMPARE(c.grid()->pose.z, doc.design().home_height);
        QCOMPARE(c.grid()->reachable_nodes,
                 direct(doc.design(), doc.design().homePose(), 24).reachable_nodes);
    }

    void orientationWithoutWorkspaceIsReported() {
        DesignDocument doc;
        WorkspaceShapeController c(&doc);
        c.setResolution(24);
        doc.setPoseCoordinate(3, 1.2); // 69° about x: no position reaches it
        c.setDisplay(WorkspaceDisplay::Surface);
        QVERIFY(settle(c));
        QVERIFY(!c.grid());
        QCOMPARE(c.problems().size(), size_t(1));
        QVERIFY2(c.summary().startsWith(QStringLiteral("Workspace not drawn: pose:")),
                 qPrintable(c.summary()));
        QVERIFY(!c.summary().contains(QStringLiteral("nan")));
        qInfo("%s", qPrintable(c.summary()));
        // Back to a reachable orientation, the grid returns.
        doc.setPoseCoordinate(3, 0.0);
        QVERIFY(settle(c));
        QVERIFY(c.grid());
        QVERIFY(c.problems().empty());
    }

    void requestsAreCoalesced() {
        DesignDocument doc;
        WorkspaceShapeController c(&doc);
        c.setResolution(64);
        c.setDisplay(WorkspaceDisplay::Surface);
        // Ten turns while the first grid is being computed: the first finishes, then only the newest runs.
        for (int k = 1; k <= 10; ++k)
            doc.setPoseCoordinate(5, 0.005 * k);
        QVERIFY(settle(c));
        QVERIFY(
            QTest::qWaitFor([&] { return !c.isRunning() && c.grid()->pose.rz == 0.05; }, kHangDeadlineMs));
        runIdlePeriod(); // nothing to wait for: this proves that no third computation follows
        // The first request and the newest one; the eight in between were never started.
        QCOMPARE(c.computations(), 2);
        QCOMPARE(c.grid()->reachable_nodes, direct(doc.design(), doc.pose(), 64).reachable_nodes);
        // Hiding stops and clears the summary; showing again needs no new computation.
        const int done = c.computations();
        c.setDisplay(WorkspaceDisplay::Hidden);
        QVERIFY(c.summary().isEmpty());
        c.setDisplay(WorkspaceDisplay::Points);
        QVERIFY(!c.isRunning());
        runIdlePeriod(); // nothing to wait for: this proves that nothing is recomputed
        QCOMPARE(c.computations(), done);
    }

    void hidingDuringAComputationDoesNotLeaveAStaleGrid() {
        DesignDocument doc;
        WorkspaceShapeController c(&doc);
        c.setResolution(64);
        c.setDisplay(WorkspaceDisplay::Surface);
        QVERIFY(settle(c));
        // Turn, and hide before the new grid is in: it is dropped. Shown again, the grid is recomputed for
        // the new orientation rather than the old one shown.
        doc.setPoseCoordinate(5, 0.04);
        QVERIFY(c.isRunning());
        c.setDisplay(WorkspaceDisplay::Hidden);
        c.setDisplay(WorkspaceDisplay::Points);
        QVERIFY(QTest::qWaitFor([&] { return !c.isRunning() && c.grid() && c.grid()->pose.rz == 0.04; },
                                kHangDeadlineMs));
        QCOMPARE(c.grid()->reachable_nodes, direct(doc.design(), doc.pose(), 64).reachable_nodes);
    }

    void mainWindowMenuAndStatus() {
        MainWindow::Options options;
        options.use_settings = false;
        MainWindow window(options);
        window.show();
        auto* surface = window.findChild<QAction*>(QStringLiteral("actionWorkspaceSurface"));
        auto* hidden = window.findChild<QAction*>(QStringLiteral("actionWorkspaceHidden"));
        auto* label = window.findChild<QLabel*>(QStringLiteral("workspaceSummary"));
        QVERIFY(surface && hidden && label);
        QVERIFY(hidden->isChecked());
        QVERIFY(!label->isVisible());
        surface->trigger();
        QCOMPARE(window.workspaceShape()->display(), WorkspaceDisplay::Surface);
        QVERIFY(settle(*window.workspaceShape()));
        QVERIFY(label->isVisible());
        QVERIFY2(label->text().contains(QStringLiteral("reachable nodes")), qPrintable(label->text()));
        // View > Workspace > Fine grid: 96 nodes along the longest edge, recomputed at once.
        auto* fine = window.findChild<QAction*>(QStringLiteral("actionWorkspaceFine"));
        QVERIFY(fine != nullptr);
        QVERIFY(window.findChild<QAction*>(QStringLiteral("actionWorkspaceNormal"))->isChecked());
        fine->trigger();
        QCOMPARE(window.workspaceShape()->resolution(), 96);
        QVERIFY(QTest::qWaitFor(
            [&] {
                const auto g = window.workspaceShape()->grid();
                return !window.workspaceShape()->isRunning() && g &&
                       std::max({g->counts[0], g->counts[1], g->counts[2]}) == 96;
            },
            kHangDeadlineMs));
        QVERIFY(label->text().contains(QStringLiteral("96")));
        hidden->trigger();
        QVERIFY(!label->isVisible());
    }
};

QTEST_MAIN(TestWorkspaceShape)
#include "test_workspace_shape.moc"
