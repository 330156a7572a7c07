#pragma once
//! The main window's docks: every panel made (with the window's DisplayUnits) and put in its place: Design,
//! Joints, History, Components, Dynamics and Workspace map on the left (the full height), Readouts, Sizing
//! and Analysis on the right, the Pose under the 3D view and the right-hand docks.

#include <filesystem>
#include <vector>

class QMainWindow;

namespace stewart::widgets {

class AnalysisPanel;
class DesignDocument;
class DesignPanel;
class DisplayUnits;
class DynamicsPanel;
class ComponentsPanel;
class HeatmapPanel;
class JointsPanel;
class PosePanel;
class ReadoutsPanel;
class SizingPanel;

struct WindowPanels {
    DesignPanel* design = nullptr;
    JointsPanel* joints = nullptr;
    PosePanel* pose = nullptr;
    ReadoutsPanel* readouts = nullptr;
    SizingPanel* sizing = nullptr;
    AnalysisPanel* analysis = nullptr;
    HeatmapPanel* heatmap = nullptr;
    DynamicsPanel* dynamics = nullptr;
    ComponentsPanel* components = nullptr;
};

//! Make the panels of `document` and dock them in `window`.
WindowPanels addPanelDocks(QMainWindow* window, DesignDocument* document, const DisplayUnits& units,
                           const std::vector<std::filesystem::path>& catalogueFolders);
//! Give each side's dock area the width its widest dock needs (the 3D view takes what is left). Once the
//! window has its size (a dock area cannot be made wider than the window allows); not over a restored
//! layout.
void fitDockWidths(QMainWindow* window);

} // namespace stewart::widgets
