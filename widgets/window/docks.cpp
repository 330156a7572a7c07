#include "docks.h"

#include "stewart/widgets/components/components_panel.h"
#include "stewart/widgets/dynamics/dynamics_panel.h"
#include "stewart/widgets/heatmap/panel.h"
#include "stewart/widgets/panels/analysis_panel.h"
#include "stewart/widgets/panels/design_panel.h"
#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/joints_panel.h"
#include "stewart/widgets/panels/pose_panel.h"
#include "stewart/widgets/panels/readouts_panel.h"
#include "stewart/widgets/panels/sizing_panel.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QScrollArea>
#include <QScrollBar>
#include <QUndoView>

namespace stewart::widgets {

namespace {

enum class Scroll { No, Vertical, VerticalNoClip };

QDockWidget* makeDock(const QString& title, const QString& objectName, QWidget* content, QMainWindow* window,
                      Scroll scroll) {
    auto* dock = new QDockWidget(title, window);
    dock->setObjectName(objectName);
    if (scroll == Scroll::No) {
        dock->setWidget(content);
        return dock;
    }
    auto* area = new QScrollArea(dock);
    area->setWidget(content);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    // A dock made narrower than its content scrolls rather than cutting the content off.
    area->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    // Never narrower than the content, so no spin box is cut at the right edge.
    if (scroll == Scroll::VerticalNoClip)
        area->setMinimumWidth(content->minimumSizeHint().width() +
                              area->verticalScrollBar()->sizeHint().width() + 2 * area->frameWidth());
    dock->setWidget(area);
    return dock;
}

} // namespace

WindowPanels addPanelDocks(QMainWindow* window, DesignDocument* document, const DisplayUnits& units,
                           const std::vector<std::filesystem::path>& catalogueFolders) {
    WindowPanels p;
    // The dynamics groups (struts, sensors, controller, environment) are in the Dynamics dock.
    p.design = new DesignPanel(
        document,
        DesignPanel::Options{.groups = [](std::string_view g) { return !DesignPanel::isDynamicsGroup(g); },
                             .units = &units});
    p.joints = new JointsPanel(document, units);
    p.pose = new PosePanel(document, units);
    p.readouts = new ReadoutsPanel(document, units);
    p.sizing = new SizingPanel(document, units);
    p.analysis = new AnalysisPanel(document, units);
    auto* history = new QUndoView(document->undoStack());
    history->setEmptyLabel(QMainWindow::tr("<opened>"));
    history->setObjectName(QStringLiteral("history"));
    const auto tr = [](const char* text) { return QMainWindow::tr(text); };

    auto* designDock =
        makeDock(tr("Design"), QStringLiteral("designDock"), p.design, window, Scroll::VerticalNoClip);
    auto* jointsDock = makeDock(tr("Joints"), QStringLiteral("jointsDock"), p.joints, window, Scroll::No);
    auto* historyDock = makeDock(tr("History"), QStringLiteral("historyDock"), history, window, Scroll::No);
    auto* poseDock = makeDock(tr("Pose"), QStringLiteral("poseDock"), p.pose, window, Scroll::No);
    auto* readoutsDock =
        makeDock(tr("Readouts"), QStringLiteral("readoutsDock"), p.readouts, window, Scroll::Vertical);
    auto* sizingDock =
        makeDock(tr("Sizing"), QStringLiteral("sizingDock"), p.sizing, window, Scroll::Vertical);
    auto* analysisDock =
        makeDock(tr("Analysis"), QStringLiteral("analysisDock"), p.analysis, window, Scroll::Vertical);

    // Design on the left, readouts on the right, the pose under the 3D view; the bottom-left and
    // bottom-right corners belong to the side docks so they run the full height.
    window->setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    window->setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    window->addDockWidget(Qt::LeftDockWidgetArea, designDock);
    window->tabifyDockWidget(designDock, jointsDock);
    window->tabifyDockWidget(jointsDock, historyDock);
    window->addDockWidget(Qt::RightDockWidgetArea, readoutsDock);
    window->addDockWidget(Qt::BottomDockWidgetArea, poseDock);
    // The workspace heat map: a tab beside the readouts (View > Panels shows or hides it like every dock).
    QDockWidget* heatmapDock = addHeatmapDock(window, document, units);
    p.heatmap = window->findChild<HeatmapPanel*>();
    window->tabifyDockWidget(readoutsDock, heatmapDock);
    window->tabifyDockWidget(heatmapDock, sizingDock);
    window->tabifyDockWidget(sizingDock, analysisDock);
    // The dynamics (simulated run, modes, Bode plot): a tab beside the heat map.
    p.dynamics = new DynamicsPanel(document, units);
    auto* dynamicsDock =
        makeDock(tr("Dynamics"), QStringLiteral("dynamicsDock"), p.dynamics, window, Scroll::Vertical);
    window->tabifyDockWidget(analysisDock, dynamicsDock);
    // The components (catalogue entries and their verdicts, choose one): a tab beside the design's (the
    // right-hand area's tab bar is full: one more tab there made the window wider than 1000 px).
    p.components = new ComponentsPanel(document, catalogueFolders);
    auto* componentsDock =
        makeDock(tr("Components"), QStringLiteral("componentsDock"), p.components, window, Scroll::Vertical);
    window->tabifyDockWidget(historyDock, componentsDock);
    designDock->raise();
    readoutsDock->raise();
    window->resizeDocks({designDock, readoutsDock}, {370, 420}, Qt::Horizontal);
    return p;
}

} // namespace stewart::widgets
