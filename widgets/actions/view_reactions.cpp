#include "stewart/widgets/actions/view_reactions.h"

#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/optimise/optimise_dialog.h"
#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/format.h"
#include "stewart/widgets/render/platform_view.h"

#include <QActionGroup>
#include <QMenu>
#include <QSettings>
#include <QStyle>
#include <QUndoStack>
#include <QWidget>

#include <algorithm>

namespace stewart::widgets {

UndoRedoReactions::UndoRedoReactions(DesignDocument* document, QWidget* window)
    : QObject(window), m_undo(document->undoStack()->createUndoAction(this, tr("&Undo"))),
      m_redo(document->undoStack()->createRedoAction(this, tr("&Redo"))) {
    m_undo->setObjectName(QStringLiteral("actionUndo"));
    m_undo->setShortcut(QKeySequence::Undo);
    m_undo->setIcon(
        QIcon::fromTheme(QStringLiteral("edit-undo"), window->style()->standardIcon(QStyle::SP_ArrowBack)));
    m_redo->setObjectName(QStringLiteral("actionRedo"));
    QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
    if (!redoKeys.contains(QKeySequence(Qt::CTRL | Qt::Key_Y)))
        redoKeys.append(QKeySequence(Qt::CTRL | Qt::Key_Y));
    m_redo->setShortcuts(redoKeys);
    m_redo->setIcon(QIcon::fromTheme(QStringLiteral("edit-redo"),
                                     window->style()->standardIcon(QStyle::SP_ArrowForward)));
}

OptimiseReaction::OptimiseReaction(DesignDocument* document, const DisplayUnits& units, QWidget* window)
    : QObject(window), m_document(document), m_units(units), m_window(window),
      m_action(
          makeAction(this, tr("&Optimise geometry…"), QStringLiteral("actionOptimise"), QKeySequence(),
                     tr("Optimise chosen design parameters for an objective under constraints (NLopt)"))) {
    connect(m_action, &QAction::triggered, this, &OptimiseReaction::trigger);
}

void OptimiseReaction::trigger() {
    auto* dialog = m_window->findChild<OptimiseDialog*>();
    if (dialog == nullptr)
        dialog = new OptimiseDialog(m_document, m_units, m_window);
    dialog->show();
    dialog->raise();
}

CameraReactions::CameraReactions(std::function<PlatformView*()> view, QObject* parent) : QObject(parent) {
    struct Preset {
        QString text;
        const char* name;
        CameraPreset preset;
        QKeySequence keys;
    };
    const Preset presets[] = {
        {tr("Isometric"), "actionCameraIsometric", CameraPreset::Isometric, QKeySequence(tr("Ctrl+1"))},
        {tr("Top"), "actionCameraTop", CameraPreset::Top, QKeySequence(tr("Ctrl+2"))},
        {tr("Front"), "actionCameraFront", CameraPreset::Front, QKeySequence(tr("Ctrl+3"))},
        {tr("Side"), "actionCameraSide", CameraPreset::Side, QKeySequence(tr("Ctrl+4"))},
    };
    for (const Preset& p : presets) {
        QAction* a = makeAction(this, p.text, QLatin1String(p.name), p.keys,
                                tr("Look at the platform: %1").arg(p.text));
        connect(a, &QAction::triggered, this, [view, preset = p.preset] {
            if (PlatformView* v = view())
                v->setCameraPreset(preset);
        });
        m_actions.push_back(a);
    }
    QAction* reset = makeAction(this, tr("&Reset camera"), QStringLiteral("actionResetCamera"),
                                QKeySequence(tr("Ctrl+0")), tr("Fit the platform in the view"));
    connect(reset, &QAction::triggered, this, [view] {
        if (PlatformView* v = view())
            v->resetCamera();
    });
    m_actions.push_back(reset);
}

WorkspaceDisplayReaction::WorkspaceDisplayReaction(WorkspaceShapeController* shape, bool useSettings,
                                                   QWidget* parent)
    : QObject(parent), m_shape(shape), m_useSettings(useSettings),
      m_menu(new QMenu(tr("&Workspace"), parent)) {
    // View > Workspace: none, the boundary as a translucent surface, or the reachable grid nodes as points.
    m_menu->setObjectName(QStringLiteral("workspaceMenu"));
    auto* group = new QActionGroup(this);
    const struct {
        QString text;
        const char* name;
        WorkspaceDisplay display;
        QString tip;
    } choices[] = {
        {tr("&None"), "actionWorkspaceHidden", WorkspaceDisplay::Hidden, tr("Do not draw the workspace")},
        {tr("&Surface"), "actionWorkspaceSurface", WorkspaceDisplay::Surface,
         tr("Draw the positions the platform centre can reach at the current orientation as a translucent "
            "surface")},
        {tr("&Points"), "actionWorkspacePoints", WorkspaceDisplay::Points,
         tr("Draw the reachable positions at the current orientation as a point cloud")},
    };
    const int saved =
        useSettings ? std::clamp(QSettings().value(QStringLiteral("view/workspace"), 0).toInt(), 0, 2) : 0;
    for (const auto& c : choices) {
        QAction* action = makeAction(group, c.text, QLatin1String(c.name), {}, c.tip);
        action->setCheckable(true);
        action->setChecked(static_cast<int>(c.display) == saved);
        group->addAction(action);
        m_menu->addAction(action);
        connect(action, &QAction::triggered, this, [this, display = c.display] { setDisplay(display); });
    }
    // Grid resolution: nodes along the workspace box's longest edge (docs/workspace.md; 26 ms at 48 and
    // 171 ms at 96 on the shipped design).
    m_menu->addSeparator();
    auto* resolutions = new QActionGroup(this);
    const struct {
        QString text;
        const char* name;
        int nodes;
    } levels[] = {
        {tr("&Coarse grid (32 nodes)"), "actionWorkspaceCoarse", 32},
        {tr("&Normal grid (48 nodes)"), "actionWorkspaceNormal", 48},
        {tr("&Fine grid (96 nodes)"), "actionWorkspaceFine", 96},
    };
    int savedNodes = shape->resolution();
    if (useSettings)
        savedNodes = QSettings().value(QStringLiteral("view/workspaceNodes"), savedNodes).toInt();
    for (const auto& level : levels) {
        QAction* action =
            makeAction(resolutions, level.text, QLatin1String(level.name), {},
                       tr("Sample the workspace with %1 grid nodes along its longest edge").arg(level.nodes));
        action->setCheckable(true);
        action->setChecked(level.nodes == savedNodes);
        resolutions->addAction(action);
        m_menu->addAction(action);
        connect(action, &QAction::triggered, this, [this, nodes = level.nodes] { setResolution(nodes); });
    }
    shape->setResolution(savedNodes);
    shape->setDisplay(static_cast<WorkspaceDisplay>(saved));
}

void WorkspaceDisplayReaction::setDisplay(WorkspaceDisplay display) {
    m_shape->setDisplay(display);
    if (m_useSettings)
        QSettings().setValue(QStringLiteral("view/workspace"), static_cast<int>(display));
}

void WorkspaceDisplayReaction::setResolution(int nodes) {
    m_shape->setResolution(nodes);
    if (m_useSettings)
        QSettings().setValue(QStringLiteral("view/workspaceNodes"), nodes);
}

UnitsReaction::UnitsReaction(DisplayUnits* units, bool useSettings, QWidget* parent)
    : QObject(parent), m_units(units), m_useSettings(useSettings), m_menu(new QMenu(tr("&Units"), parent)) {
    m_menu->setObjectName(QStringLiteral("unitsMenu"));
    auto* group = new QActionGroup(this);
    const std::pair<UnitSystem, QString> choices[] = {
        {UnitSystem::Engineering, tr("&Engineering (mm, deg, N)")},
        {UnitSystem::SI, tr("&SI (m, rad, N)")},
    };
    for (const auto& [system, text] : choices) {
        QAction* action =
            makeAction(group, text, QStringLiteral("actionUnits_%1").arg(toQString(enumName(system))), {},
                       tr("Show every length, angle, speed and volume in %1 units").arg(text));
        action->setCheckable(true);
        group->addAction(action);
        m_menu->addAction(action);
        connect(action, &QAction::triggered, this, [this, chosen = system] { choose(chosen); });
    }
    check(units->system());
    connect(units, &DisplayUnits::changed, this, &UnitsReaction::check);
}

void UnitsReaction::choose(UnitSystem system) {
    m_units->setSystem(system);
    if (m_useSettings)
        QSettings().setValue(QStringLiteral("view/units"), toQString(enumName(system)));
}

void UnitsReaction::check(UnitSystem system) {
    if (auto* action = findChild<QAction*>(QStringLiteral("actionUnits_%1").arg(toQString(enumName(system)))))
        action->setChecked(true);
}

std::optional<UnitSystem> UnitsReaction::savedSystem() {
    return enumFromName<UnitSystem>(QSettings().value(QStringLiteral("view/units")).toString().toStdString());
}

} // namespace stewart::widgets
