#pragma once
//! Edit and View menu reactions: Undo and Redo, Optimise geometry, the camera presets, View > Workspace,
//! View > Units.

#include "stewart/widgets/actions/reaction.h"
#include "stewart/widgets/workspace/shape_controller.h"

#include "stewart/support/units.h"

#include <QObject>

#include <functional>
#include <optional>
#include <vector>

class QMenu;
class QWidget;

namespace stewart::widgets {

class DesignDocument;
class DisplayUnits;
class PlatformView;

//! Edit > Undo and Redo on the document's undo stack (their texts name the step). Redo answers both the
//! platform's key (Ctrl+Shift+Z here) and Ctrl+Y, which users of other desktops type.
class UndoRedoReactions : public QObject {
    Q_OBJECT
public:
    UndoRedoReactions(DesignDocument* document, QWidget* window);
    [[nodiscard]] QAction* undo() const { return m_undo; }
    [[nodiscard]] QAction* redo() const { return m_redo; }

private:
    QAction* m_undo;
    QAction* m_redo;
};

//! Edit > Optimise geometry: shows the one Optimise dialog of `window` (made at the first use).
class OptimiseReaction : public QObject {
    Q_OBJECT
public:
    //! The dialog shows its values in `units` (which must outlive it).
    OptimiseReaction(DesignDocument* document, const DisplayUnits& units, QWidget* window);
    [[nodiscard]] QAction* action() const { return m_action; }
    void trigger();

private:
    DesignDocument* m_document;
    const DisplayUnits& m_units;
    QWidget* m_window;
    QAction* m_action;
};

//! View > Isometric, Top, Front, Side and Reset camera on the 3D view `view` gives.
class CameraReactions : public QObject {
    Q_OBJECT
public:
    CameraReactions(std::function<PlatformView*()> view, QObject* parent);
    //! The four presets, then Reset camera.
    [[nodiscard]] const std::vector<QAction*>& actions() const { return m_actions; }

private:
    std::vector<QAction*> m_actions;
};

//! View > Workspace: none, surface or points, and the grid resolution, on `shape`; remembered in QSettings
//! when `useSettings` (and read from there at construction).
class WorkspaceDisplayReaction : public QObject {
    Q_OBJECT
public:
    WorkspaceDisplayReaction(WorkspaceShapeController* shape, bool useSettings, QWidget* parent);
    //! The Workspace menu (a child of the parent widget).
    [[nodiscard]] QMenu* menu() const { return m_menu; }
    void setDisplay(WorkspaceDisplay display);
    void setResolution(int nodes);

private:
    WorkspaceShapeController* m_shape;
    bool m_useSettings;
    QMenu* m_menu;
};

//! View > Units: one choice for every figure the window shows (stewart-cli's --units is the same). It only
//! sets the DisplayUnits (the panels subscribe to it) and remembers the choice when `useSettings`.
class UnitsReaction : public QObject {
    Q_OBJECT
public:
    UnitsReaction(DisplayUnits* units, bool useSettings, QWidget* parent);
    [[nodiscard]] QMenu* menu() const { return m_menu; }
    //! The handler of each choice.
    void choose(UnitSystem system);
    //! The unit system remembered in QSettings, if any.
    static std::optional<UnitSystem> savedSystem();

private:
    void check(UnitSystem system);
    DisplayUnits* m_units;
    bool m_useSettings;
    QMenu* m_menu;
};

} // namespace stewart::widgets
