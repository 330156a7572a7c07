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

#include <algorithm>
#include <utility>

namespace stewart::widgets {

namespace {

//! How a dock holds its panel: as it is (the panel scrolls what it must itself) or in a VerticalScrollArea,
//! whose width is the panel's (Strict: never less; Soft: less in a window too small for every dock, which
//! then scrolls horizontally).
enum class Scroll { No, Strict, Soft };

QDockWidget* makeDock(const QString& title, const QString& objectName, QWidget* content, QMainWindow* window,
                      Scroll scroll) {
    auto* dock = new QDockWidget(title, window);
    dock->setObjectName(objectName);
    if (scroll == Scroll::No)
        dock->setWidget(content);
    else
        dock->setWidget(new VerticalScrollArea(content, dock,
                                               scroll == Scroll::Strict
                                                   ? VerticalScrollArea::Width::AtLeastContent
                                                   : VerticalScrollArea::Width::PrefersContent));
    return dock;
}

//! The width a dock area needs for the docks in it: the widest one's size hint [px], and that one.
std::pair<QDockWidget*, int> widest(QMainWindow* window, Qt::DockWidgetArea area) {
    std::pair<QDockWidget*, int> found{nullptr, 0};
    for (QDockWidget* dock : window->findChildren<QDockWidget*>())
        if (window->dockWidgetArea(dock) == area && !dock->isFloating() &&
            dock->sizeHint().width() > found.second)
            found = {dock, dock->sizeHint().width()};
    return found;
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

    auto* designDock = makeDock(tr("Design"), QStringLiteral("designDock"), p.design, window, Scroll::Strict);
    auto* jointsDock = makeDock(tr("Joints"), QStringLiteral("jointsDock"), p.joints, window, Scroll::No);
    auto* historyDock = makeDock(tr("History"), QStringLiteral("historyDock"), history, window, Scroll::No);
    auto* poseDock = makeDock(tr("Pose"), QStringLiteral("poseDock"), p.pose, window, Scroll::No);
    auto* readoutsDock =
        makeDock(tr("Readouts"), QStringLiteral("readoutsDock"), p.readouts, window, Scroll::Soft);
    auto* sizingDock = makeDock(tr("Sizing"), QStringLiteral("sizingDock"), p.sizing, window, Scroll::Soft);
    auto* analysisDock =
        makeDock(tr("Analysis"), QStringLiteral("analysisDock"), p.analysis, window, Scroll::Soft);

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
    window->tabifyDockWidget(readoutsDock, sizingDock);
    window->tabifyDockWidget(sizingDock, analysisDock);
    // The components (catalogue entries and their verdicts, choose one): a tab beside the design's.
    p.components = new ComponentsPanel(document, catalogueFolders);
    auto* componentsDock =
        makeDock(tr("Components"), QStringLiteral("componentsDock"), p.components, window, Scroll::Soft);
    window->tabifyDockWidget(historyDock, componentsDock);
    // The dynamics (simulated run, modes, Bode plot): a tab beside the design's, the full height for its
    // plots; it scrolls its parameter rows itself, its run controls stay in view (the dock scrolls only in a
    // window too small for every dock).
    p.dynamics = new DynamicsPanel(document, units);
    auto* dynamicsDock =
        makeDock(tr("Dynamics"), QStringLiteral("dynamicsDock"), p.dynamics, window, Scroll::Soft);
    window->tabifyDockWidget(componentsDock, dynamicsDock);
    // The workspace heat map (View > Panels shows or hides it like every dock): a tab there too, the
    // widest of the docks, so the right-hand column stays as narrow as the readouts.
    QDockWidget* heatmapDock = addHeatmapDock(window, document, units);
    p.heatmap = window->findChild<HeatmapPanel*>();
    window->tabifyDockWidget(dynamicsDock, heatmapDock);
    designDock->raise();
    readoutsDock->raise();
    return p;
}

void fitDockWidths(QMainWindow* window) {
    QList<QDockWidget*> docks;
    QList<int> widths;
    for (const Qt::DockWidgetArea area : {Qt::LeftDockWidgetArea, Qt::RightDockWidgetArea})
        if (const auto [dock, width] = widest(window, area); dock != nullptr) {
            docks << dock;
            widths << width;
        }
    window->resizeDocks(docks, widths, Qt::Horizontal);
}

} // namespace stewart::widgets
