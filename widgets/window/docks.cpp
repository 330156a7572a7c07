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
#include "stewart/widgets/panels/vertical_scroll_area.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QUndoView>

namespace stewart::widgets {

namespace {

enum class Scroll { No, Vertical };

QDockWidget* makeDock(const QString& title, const QString& objectName, QWidget* content, QMainWindow* window,
                      Scroll scroll) {
    auto* dock = new QDockWidget(title, window);
    dock->setObjectName(objectName);
    // A dock made narrow stops at its content's width (no value box cut at the right); made short, it
    // scrolls.
    dock->setWidget(scroll == Scroll::No ? content : new VerticalScrollArea(content, dock));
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
        makeDock(tr("Design"), QStringLiteral("designDock"), p.design, window, Scroll::Vertical);
    auto* jointsDock = makeDock(tr("Joints"), QStringLiteral("jointsDock"), p.joints, window, Scroll::No);
    auto* historyDock = makeDock(tr("History"), QStringLiteral("historyDock"), history, window, Scroll::No);
    auto* poseDock = makeDock(tr("Pose"), QStringLiteral("poseDock"), p.pose, window, Scroll::No);
    auto* readoutsDock =
        makeDock(tr("Readouts"), QStringLiteral("readoutsDock"), p.readouts, window, Scroll::Vertical);
    auto* sizingDock =
        makeDock(tr("Sizing"), QStringLiteral("sizingDock"), p.sizing, window, Scroll::Vertical);
    auto* analysisDock =
        makeDock(tr("Analysis"), QStringLiteral("analysisDock"), p.analysis, window, Scroll::Vertical);

    // Design on the left, running the full height, with the docks that need height (the Dynamics dock's
    // plots) as its tabs; the readouts on the right; the pose under the 3D view and the readouts (the
    // bottom-right corner is the bottom area's), wide enough for every pose control. At 1280 × 720 the three
    // columns fit side by side and every dock tab's name is whole (test_gui_main_window measures it).
    window->setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    window->setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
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
    // The components (catalogue entries and their verdicts, choose one): a tab beside the design's.
    p.components = new ComponentsPanel(document, catalogueFolders);
    auto* componentsDock =
        makeDock(tr("Components"), QStringLiteral("componentsDock"), p.components, window, Scroll::Vertical);
    window->tabifyDockWidget(historyDock, componentsDock);
    // The dynamics (simulated run, modes, Bode plot): a tab beside the design's, the full height for its
    // plots; it scrolls its parameter rows itself, its run controls stay in view.
    p.dynamics = new DynamicsPanel(document, units);
    auto* dynamicsDock =
        makeDock(tr("Dynamics"), QStringLiteral("dynamicsDock"), p.dynamics, window, Scroll::No);
    window->tabifyDockWidget(componentsDock, dynamicsDock);
    designDock->raise();
    readoutsDock->raise();
    window->resizeDocks({designDock, readoutsDock}, {400, 420}, Qt::Horizontal);
    return p;
}

} // namespace stewart::widgets
