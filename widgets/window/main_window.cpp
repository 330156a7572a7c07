#include "stewart/widgets/main_window.h"
#include "stewart/widgets/optimise_dialog.h"
#include "stewart/widgets/report_export.h"

#include "stewart/widgets/analysis_panel.h"
#include "stewart/widgets/autosave.h"
#include "stewart/widgets/components_panel.h"
#include "stewart/widgets/design_panel.h"
#include "stewart/widgets/dynamics_panel.h"
#include "stewart/widgets/export_files.h"
#include "stewart/widgets/heatmap_panel.h"
#include "stewart/widgets/help.h"

#include "stewart/io/unknown_keys.h"
#include "stewart/widgets/format.h"
#include "stewart/widgets/joints_panel.h"
#include "stewart/widgets/pose_panel.h"
#include "stewart/widgets/readouts_panel.h"
#include "stewart/widgets/sizing_panel.h"
#include "stewart/widgets/workspace_shape_controller.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QFileSystemWatcher>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTabWidget>
#include <QToolBar>
#include <QToolButton>
#include <QUndoView>
#include <QWhatsThis>

#include <filesystem>
#include <memory>

namespace stewart::widgets {

namespace {

enum class Scroll { No, Vertical, VerticalNoClip };

//! The Design dock's rows: every group but the dynamics ones (struts, sensors, controller, environment),
//! which the Dynamics dock shows; the same when the panel is built again for a change of units.
DesignPanel::Options designDockOptions() {
    return DesignPanel::Options{
        .groups = [](std::string_view group) { return !DesignPanel::isDynamicsGroup(group); }};
}

QDockWidget* makeDock(const QString& title, const QString& objectName, QWidget* content, QMainWindow* window,
                      Scroll scroll) {
    auto* dock = new QDockWidget(title, window);
    dock->setObjectName(objectName);
    if (scroll != Scroll::No) {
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
    } else {
        dock->setWidget(content);
    }
    return dock;
}

//! The designs File > New from template offers: shipped files (resources/designs) and what they are.
struct Template {
    const char* file;
    const char* text;
    const char* name;
};
const Template kTemplates[] = {
    {"tabletop-sos.stewart.json", QT_TRANSLATE_NOOP("MainWindow", "The study's &tabletop platform"),
     "actionTemplateTabletop"},
    {"general-6-6.stewart.json", QT_TRANSLATE_NOOP("MainWindow", "A &general 6-6 platform"),
     "actionTemplateGeneral"},
    {"cubic.stewart.json", QT_TRANSLATE_NOOP("MainWindow", "A &cubic layout"), "actionTemplateCubic"},
};

//! True when `path` is one of the example designs shipped with the program (opened as templates: Save
//! never writes over them).
bool isShippedDesign(const QString& path) {
    const QFileInfo info(path);
    const QString shipped = findShippedDesign(info.fileName());
    return !shipped.isEmpty() && shipped == info.canonicalFilePath();
}

//! A blank symmetric design: every parameter at the parameter table's default.
DesignFile blankDesignFile() {
    DesignFile file;
    for (const ParameterSpec& spec : designParameters())
        spec.set(file.design, spec.default_value);
    file.design.kind = GeometryKind::Symmetric;
    file.design.name = "Untitled design";
    file.design.updateJoints();
    return file;
}

//! Size of the mechanism for the camera: the largest joint distance from B's or P's origin, or the home
//! height [m].
double designExtent(const Design& design) {
    double extent = design.home_height;
    for (int i = 0; i < kLegCount; ++i)
        extent = std::max({extent, design.base_joints.col(i).norm(), design.platform_joints.col(i).norm()});
    return extent;
}

//! The camera fits the mechanism again when its size changes by more than this factor since the last fit.
constexpr double kRefitFactor = 1.4;

QString renderModeText(RenderMode mode) {
    switch (mode) {
    case RenderMode::Interactive:
        return MainWindow::tr("3D: interactive (OpenGL)");
    case RenderMode::Offscreen:
        return MainWindow::tr("3D: software view (drawn as images; rotate and zoom still work)");
    case RenderMode::Unavailable:
        return MainWindow::tr("3D: unavailable (no OpenGL display)");
    }
    return {};
}

} // namespace

MainWindow::MainWindow() : MainWindow(Options{}) {}

MainWindow::MainWindow(Options options, QWidget* parent)
    : QMainWindow(parent), m_options(options), m_document(new DesignDocument(this)),
      m_prompter(makeDialogPrompter()) {
    setObjectName(QStringLiteral("stewartMainWindow"));
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks |
                   QMainWindow::AllowNestedDocks);
    // The unit preference first: the panels read it when they build their controls.
    if (m_options.use_settings)
        if (const auto units = enumFromName<UnitSystem>(
                QSettings().value(QStringLiteral("view/units")).toString().toStdString()))
            stewart::widgets::setUnitSystem(*units);
    createViews();
    createDocks();
    createActions();

    connect(m_document, &DesignDocument::evaluationChanged, this, &MainWindow::updateView);
    connect(m_document, &DesignDocument::documentReplaced, this, [this] {
        if (m_view != nullptr)
            m_view->resetCamera();
        m_fittedExtent = designExtent(m_document->design());
    });
    m_fittedExtent = designExtent(m_document->design());
    connect(m_document, &DesignDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_document, &DesignDocument::modifiedChanged, this, &MainWindow::updateTitle);

    if (!m_options.recovery_folder.isEmpty())
        m_autosave = new Autosave(m_document, m_options.recovery_folder, this);
    m_watcher = new QFileSystemWatcher(this);
    connect(m_watcher, &QFileSystemWatcher::fileChanged, this, &MainWindow::checkFileOnDisk);
    connect(m_document, &DesignDocument::documentReplaced, this, &MainWindow::watchFile);
    connect(m_document, &DesignDocument::filePathChanged, this, &MainWindow::watchFile);

    if (m_options.use_settings)
        readSettings();
    else
        resize(1500, 950);
    updateTitle();
    updateView();
}

MainWindow::~MainWindow() {
    // The document and the workspace controller are children: QWidget's destructor deletes them after this
    // object has stopped being a MainWindow, and what they emit on the way (the undo stack clearing, a job
    // cancelled) must not reach this object's handlers (UBSan: member access within an object that is no
    // longer a MainWindow).
    disconnect(m_document, nullptr, this, nullptr);
    disconnect(m_document->undoStack(), nullptr, this, nullptr);
    disconnect(m_workspace, nullptr, this, nullptr);
    disconnect(m_watcher, nullptr, this, nullptr);
}

void MainWindow::setPrompter(std::unique_ptr<Prompter> prompter) {
    if (prompter)
        m_prompter = std::move(prompter);
}

void MainWindow::createViews() {
    m_views = new QTabWidget(this);
    m_views->setObjectName(QStringLiteral("views"));
    m_views->setDocumentMode(true);
    m_views->setTabBarAutoHide(true); // one view today; the heat map joins it as a second tab
    m_view = m_options.render_mode ? createPlatformView(m_views, *m_options.render_mode)
                                   : createPlatformView(m_views);
    m_view->setObjectName(QStringLiteral("platformView"));
    m_views->addTab(m_view, tr("3D view"));
    setCentralWidget(m_views);

    m_renderModeLabel = new QLabel(renderModeText(m_view->renderMode()), this);
    m_renderModeLabel->setObjectName(QStringLiteral("renderModeLabel"));
    m_renderModeLabel->setToolTip(m_view->renderReason()); // why this mode
    statusBar()->addPermanentWidget(m_renderModeLabel);

    m_workspace = new WorkspaceShapeController(m_document, this);
    m_workspaceLabel = new QLabel(this);
    m_workspaceLabel->setObjectName(QStringLiteral("workspaceSummary"));
    m_workspaceLabel->hide();
    statusBar()->addWidget(m_workspaceLabel);
    connect(m_workspace, &WorkspaceShapeController::shapeChanged, this,
            [this] { m_view->showWorkspace(m_workspace->grid(), m_workspace->display()); });
    connect(m_workspace, &WorkspaceShapeController::summaryChanged, this, [this] {
        const QString text = m_workspace->summary();
        m_workspaceLabel->setText(text);
        m_workspaceLabel->setVisible(!text.isEmpty());
    });
}

void MainWindow::createDocks() {
    // The dynamics groups (struts, sensors, controller, environment) are in the Dynamics dock.
    m_designPanel = new DesignPanel(m_document, designDockOptions());
    m_jointsPanel = new JointsPanel(m_document);
    m_posePanel = new PosePanel(m_document);
    m_readoutsPanel = new ReadoutsPanel(m_document);
    m_sizingPanel = new SizingPanel(m_document);
    m_analysisPanel = new AnalysisPanel(m_document);
    auto* history = new QUndoView(m_document->undoStack());
    history->setEmptyLabel(tr("<opened>"));
    history->setObjectName(QStringLiteral("history"));

    auto* designDock =
        makeDock(tr("Design"), QStringLiteral("designDock"), m_designPanel, this, Scroll::VerticalNoClip);
    auto* jointsDock = makeDock(tr("Joints"), QStringLiteral("jointsDock"), m_jointsPanel, this, Scroll::No);
    auto* historyDock = makeDock(tr("History"), QStringLiteral("historyDock"), history, this, Scroll::No);
    auto* poseDock = makeDock(tr("Pose"), QStringLiteral("poseDock"), m_posePanel, this, Scroll::No);
    auto* readoutsDock =
        makeDock(tr("Readouts"), QStringLiteral("readoutsDock"), m_readoutsPanel, this, Scroll::Vertical);
    auto* sizingDock =
        makeDock(tr("Sizing"), QStringLiteral("sizingDock"), m_sizingPanel, this, Scroll::Vertical);
    auto* analysisDock =
        makeDock(tr("Analysis"), QStringLiteral("analysisDock"), m_analysisPanel, this, Scroll::Vertical);

    // Design on the left, readouts on the right, the pose under the 3D view; the bottom-left and
    // bottom-right corners belong to the side docks so they run the full height.
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    addDockWidget(Qt::LeftDockWidgetArea, designDock);
    tabifyDockWidget(designDock, jointsDock);
    tabifyDockWidget(jointsDock, historyDock);
    designDock->raise();
    addDockWidget(Qt::RightDockWidgetArea, readoutsDock);
    addDockWidget(Qt::BottomDockWidgetArea, poseDock);
    // The workspace heat map: a tab beside the readouts (View > Panels shows or hides it like every dock).
    QDockWidget* heatmapDock = addHeatmapDock(this, m_document);
    tabifyDockWidget(readoutsDock, heatmapDock);
    tabifyDockWidget(heatmapDock, sizingDock);
    tabifyDockWidget(sizingDock, analysisDock);
    // The dynamics (simulated run, modes, Bode plot): a tab beside the heat map.
    auto* dynamicsPanel = new DynamicsPanel(m_document);
    auto* dynamicsDock =
        makeDock(tr("Dynamics"), QStringLiteral("dynamicsDock"), dynamicsPanel, this, Scroll::Vertical);
    // The replay draws the simulated (magnified) pose in the 3D view without touching the document.
    connect(dynamicsPanel, &DynamicsPanel::replayPoseChanged, this, [this](const Pose& pose) {
        if (m_view == nullptr)
            return;
        LegState legs;
        inverseKinematics(m_document->design(), pose, legs);
        m_view->showState(m_document->design(), legs, {});
    });
    connect(dynamicsPanel, &DynamicsPanel::replayEnded, this, &MainWindow::updateView);
    tabifyDockWidget(analysisDock, dynamicsDock);
    // The components (catalogue entries and their verdicts, choose one): a tab beside the design's (the
    // right-hand area's tab bar is full: one more tab there made the window wider than 1000 px).
    auto* componentsPanel = new ComponentsPanel(m_document, m_options.catalogue_folders);
    auto* componentsDock =
        makeDock(tr("Components"), QStringLiteral("componentsDock"), componentsPanel, this, Scroll::Vertical);
    tabifyDockWidget(historyDock, componentsDock);
    designDock->raise();
    connect(componentsPanel, &ComponentsPanel::problemReported, this,
            [this](const QString& m) { statusBar()->showMessage(m, 10000); });
    readoutsDock->raise();
    resizeDocks({designDock, readoutsDock}, {370, 420}, Qt::Horizontal);
    connect(m_designPanel, &DesignPanel::problemReported, this,
            [this](const QString& m) { statusBar()->showMessage(m, 10000); });
    connect(m_jointsPanel, &JointsPanel::problemReported, this,
            [this](const QString& m) { statusBar()->showMessage(m, 10000); });
    connect(m_posePanel, &PosePanel::rangePresetChanged, this, [this](int index) {
        if (m_options.use_settings)
            QSettings().setValue(QStringLiteral("pose/rangePreset"), index);
    });
}

void MainWindow::createActions() {
    auto icon = [this](const char* theme, QStyle::StandardPixmap fallback) {
        return QIcon::fromTheme(QLatin1String(theme), style()->standardIcon(fallback));
    };
    auto add = [this](QMenu* menu, const QString& text, const QString& name, const QKeySequence& keys,
                      const QString& tip) {
        auto* action = new QAction(text, this);
        action->setObjectName(name);
        action->setShortcut(keys);
        action->setStatusTip(tip);
        menu->addAction(action);
        return action;
    };

    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newAction = add(file, tr("&New"), QStringLiteral("actionNew"), QKeySequence::New,
                             tr("Start a new, blank symmetric design (the parameter table's defaults)"));
    newAction->setIcon(icon("document-new", QStyle::SP_FileIcon));
    connect(newAction, &QAction::triggered, this, &MainWindow::newDocument);
    QMenu* templates = file->addMenu(tr("New from &template"));
    templates->setObjectName(QStringLiteral("templateMenu"));
    for (const Template& t : kTemplates) {
        QAction* a = templates->addAction(tr(t.text));
        a->setObjectName(QLatin1String(t.name));
        const QString fileName = QLatin1String(t.file);
        a->setStatusTip(tr("Start a new design from the example %1").arg(fileName));
        connect(a, &QAction::triggered, this, [this, fileName] { newFromTemplate(fileName); });
    }
    QAction* openAction =
        add(file, tr("&Open…"), QStringLiteral("actionOpen"), QKeySequence::Open, tr("Open a design file"));
    openAction->setIcon(icon("document-open", QStyle::SP_DialogOpenButton));
    connect(openAction, &QAction::triggered, this, &MainWindow::open);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    m_recentMenu->setObjectName(QStringLiteral("recentMenu"));
    QAction* saveAction = add(file, tr("&Save"), QStringLiteral("actionSave"), QKeySequence::Save,
                              tr("Save the design to its file"));
    saveAction->setIcon(icon("document-save", QStyle::SP_DialogSaveButton));
    connect(saveAction, &QAction::triggered, this, &MainWindow::save);
    // QKeySequence::SaveAs is empty on some platforms (KDE, offscreen): Ctrl+Shift+S everywhere.
    const QKeySequence saveAsKeys = QKeySequence(QKeySequence::SaveAs).isEmpty()
                                        ? QKeySequence(tr("Ctrl+Shift+S"))
                                        : QKeySequence(QKeySequence::SaveAs);
    QAction* saveAsAction = add(file, tr("Save &As…"), QStringLiteral("actionSaveAs"), saveAsKeys,
                                tr("Save the design to a new file"));
    connect(saveAsAction, &QAction::triggered, this, &MainWindow::saveAs);
    QAction* revertAction = add(file, tr("Re&vert"), QStringLiteral("actionRevert"), QKeySequence(),
                                tr("Discard the changes and read the file again"));
    connect(revertAction, &QAction::triggered, this, &MainWindow::revert);
    auto updateRevert = [this, revertAction] {
        revertAction->setEnabled(!m_document->filePath().isEmpty() && m_document->isModified());
    };
    connect(m_document, &DesignDocument::modifiedChanged, this, updateRevert);
    connect(m_document, &DesignDocument::filePathChanged, this, updateRevert);
    updateRevert();
    QAction* reportAction =
        add(file, tr("Export &report…"), QStringLiteral("actionExportReport"), QKeySequence(),
            tr("Write the design report (HTML or PDF): parameters, plan view, figures of "
               "merit, sizing, workspace, maps, dynamics, pass/fail of every requirement"));
    connect(reportAction, &QAction::triggered, this, &MainWindow::exportReport);
    // File > Export: the assembled platform at the current pose and the plates' manufacturing sheets.
    QMenu* exportMenu = file->addMenu(tr("E&xport"));
    exportMenu->setObjectName(QStringLiteral("exportMenu"));
    const struct {
        const char* name;
        const char* text;
        ExportWhat what;
        const char* filter;
        const char* suffix;
    } exports[] = {
        {"actionExportStl", QT_TR_NOOP("3D model as &STL…"), ExportWhat::Model, "STL (*.stl)", "stl"},
        {"actionExportObj", QT_TR_NOOP("3D model as &OBJ…"), ExportWhat::Model, "OBJ (*.obj)", "obj"},
        {"actionExportBaseSheet", QT_TR_NOOP("&Base plate sheet…"), ExportWhat::BaseSheet,
         "PDF (*.pdf);;SVG (*.svg);;DXF R12 (*.dxf)", "pdf"},
        {"actionExportPlatformSheet", QT_TR_NOOP("&Top plate sheet…"), ExportWhat::PlatformSheet,
         "PDF (*.pdf);;SVG (*.svg);;DXF R12 (*.dxf)", "pdf"},
    };
    for (const auto& e : exports) {
        QAction* a = exportMenu->addAction(tr(e.text));
        a->setObjectName(QLatin1String(e.name));
        a->setStatusTip(e.what == ExportWhat::Model
                            ? tr("Write the platform at the current pose as a mesh in millimetres")
                            : tr("Write the plate's manufacturing sheet at 1:1 (PDF, SVG or DXF)"));
        const ExportWhat what = e.what;
        const QString filter = QLatin1String(e.filter);
        const QString suffix = QLatin1String(e.suffix);
        connect(a, &QAction::triggered, this, [this, what, filter, suffix, text = a->text()] {
            const QString folder = m_document->filePath().isEmpty()
                                       ? QDir::homePath()
                                       : QFileInfo(m_document->filePath()).absolutePath();
            const QString base = what == ExportWhat::Model       ? QStringLiteral("platform")
                                 : what == ExportWhat::BaseSheet ? QStringLiteral("base-plate")
                                                                 : QStringLiteral("top-plate");
            const QString path = m_prompter->fileToExport(
                this, QString(text).remove(QLatin1Char('&')),
                folder + QLatin1Char('/') + base + QLatin1Char('.') + suffix, filter);
            if (path.isEmpty())
                return;
            // The dialog asked before replacing an existing file.
            const QString error = writeExport(what, m_document->design(), m_document->pose(), path, true);
            if (error.isEmpty())
                statusBar()->showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 5000);
            else
                m_prompter->showProblems(this, tr("Could not export"), error);
        });
    }
    file->addSeparator();
    QAction* quitAction =
        add(file, tr("&Quit"), QStringLiteral("actionQuit"), QKeySequence::Quit, tr("Close the window"));
    connect(quitAction, &QAction::triggered, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undoAction = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
    undoAction->setObjectName(QStringLiteral("actionUndo"));
    undoAction->setShortcut(QKeySequence::Undo);
    undoAction->setIcon(icon("edit-undo", QStyle::SP_ArrowBack));
    QAction* redoAction = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
    redoAction->setObjectName(QStringLiteral("actionRedo"));
    redoAction->setShortcut(QKeySequence::Redo);
    redoAction->setIcon(icon("edit-redo", QStyle::SP_ArrowForward));
    edit->addAction(undoAction);
    edit->addAction(redoAction);
    edit->addSeparator();
    QAction* homeAction = add(edit, tr("&Home pose"), QStringLiteral("actionHome"),
                              QKeySequence(tr("Ctrl+H")), tr("Return the platform to its home pose"));
    connect(homeAction, &QAction::triggered, m_posePanel, &PosePanel::goHome);
    QAction* optimiseAction =
        add(edit, tr("&Optimise geometry…"), QStringLiteral("actionOptimise"), QKeySequence(),
            tr("Optimise chosen design parameters for an objective under constraints (NLopt)"));
    connect(optimiseAction, &QAction::triggered, this, [this] {
        auto* dialog = findChild<OptimiseDialog*>();
        if (!dialog)
            dialog = new OptimiseDialog(m_document, this);
        dialog->show();
        dialog->raise();
    });

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    QToolBar* fileBar = addToolBar(tr("File"));
    fileBar->setObjectName(QStringLiteral("fileToolBar"));
    fileBar->addAction(newAction);
    fileBar->addAction(openAction);
    fileBar->addAction(saveAction);
    fileBar->addSeparator();
    fileBar->addAction(undoAction);
    fileBar->addAction(redoAction);
    QToolBar* cameraBar = addToolBar(tr("Camera"));
    cameraBar->setObjectName(QStringLiteral("cameraToolBar"));
    cameraBar->setToolButtonStyle(Qt::ToolButtonTextOnly);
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
        QAction* a = add(m_viewMenu, p.text, QLatin1String(p.name), p.keys,
                         tr("Look at the platform: %1").arg(p.text));
        const CameraPreset preset = p.preset;
        connect(a, &QAction::triggered, this, [this, preset] { m_view->setCameraPreset(preset); });
        cameraBar->addAction(a);
    }
    QAction* resetAction = add(m_viewMenu, tr("&Reset camera"), QStringLiteral("actionResetCamera"),
                               QKeySequence(tr("Ctrl+0")), tr("Fit the platform in the view"));
    connect(resetAction, &QAction::triggered, this, [this] { m_view->resetCamera(); });
    cameraBar->addAction(resetAction);
    createWorkspaceActions(cameraBar);
    m_viewMenu->addSeparator();
    createUnitActions();
    QMenu* panels = m_viewMenu->addMenu(tr("&Panels"));
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        panels->addAction(dock->toggleViewAction());
    panels->addSeparator();
    panels->addAction(fileBar->toggleViewAction());
    panels->addAction(cameraBar->toggleViewAction());

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* guide =
        add(help, tr("&User guide"), QStringLiteral("actionUserGuide"), QKeySequence::HelpContents,
            tr("The panels, a worked example reproducing the study's Table 1, the command line"));
    if (guide->shortcut().isEmpty())
        guide->setShortcut(QKeySequence(Qt::Key_F1));
    connect(guide, &QAction::triggered, this, [this] { showUserGuide(this); });
    QAction* shortcuts = add(help, tr("&Keyboard shortcuts"), QStringLiteral("actionKeyboardShortcuts"),
                             QKeySequence(tr("Ctrl+/")), tr("Every keyboard shortcut of the window"));
    connect(shortcuts, &QAction::triggered, this, [this] { showKeyboardShortcuts(this); });
    QAction* whatsThis = QWhatsThis::createAction(this);
    whatsThis->setObjectName(QStringLiteral("actionWhatsThis"));
    whatsThis->setStatusTip(tr("Click a control to see what it does"));
    help->addAction(whatsThis);
    help->addSeparator();
    QAction* about = add(help, tr("&About Stewart Designer"), QStringLiteral("actionAbout"), QKeySequence(),
                         tr("About this application"));
    connect(about, &QAction::triggered, this, [this] {
        QMessageBox::about(
            this, tr("About Stewart Designer"),
            tr("<b>Stewart Designer %1</b><p>Design and analysis of Stewart platforms, after "
               "L. Singer's design study of a tabletop platform for a small optic suspension.</p>")
                .arg(QApplication::applicationVersion()));
    });
    updateRecentMenu();
}

void MainWindow::createUnitActions() {
    // View > Units: one choice for every figure the window shows (stewart-cli's --units is the same).
    QMenu* menu = m_viewMenu->addMenu(tr("&Units"));
    menu->setObjectName(QStringLiteral("unitsMenu"));
    auto* group = new QActionGroup(this);
    const std::pair<UnitSystem, QString> choices[] = {
        {UnitSystem::Engineering, tr("&Engineering (mm, deg, N)")},
        {UnitSystem::SI, tr("&SI (m, rad, N)")},
    };
    for (const auto& [system, text] : choices) {
        QAction* action = menu->addAction(text);
        action->setObjectName(QStringLiteral("actionUnits_%1").arg(toQString(enumName(system))));
        action->setStatusTip(tr("Show every length, angle, speed and volume in %1 units").arg(text));
        action->setCheckable(true);
        action->setChecked(system == unitSystem());
        group->addAction(action);
        const UnitSystem chosen = system;
        connect(action, &QAction::triggered, this, [this, chosen] { setUnits(chosen); });
    }
}

void MainWindow::setUnits(UnitSystem system) {
    if (auto* action = findChild<QAction*>(QStringLiteral("actionUnits_%1").arg(toQString(enumName(system)))))
        action->setChecked(true);
    if (system == unitSystem())
        return;
    stewart::widgets::setUnitSystem(system);
    if (m_options.use_settings)
        QSettings().setValue(QStringLiteral("view/units"), toQString(enumName(system)));
    // The design and analysis panels carry their units in their controls: built again. The others format
    // when they refresh.
    auto replace = [this](const char* dockName, QWidget* fresh) {
        auto* dock = findChild<QDockWidget*>(QLatin1String(dockName));
        auto* area = dock != nullptr ? qobject_cast<QScrollArea*>(dock->widget()) : nullptr;
        if (area == nullptr) {
            delete fresh;
            return false;
        }
        area->setWidget(fresh); // deletes the old panel
        return true;
    };
    auto* design = new DesignPanel(m_document, designDockOptions());
    if (replace("designDock", design)) {
        m_designPanel = design;
        connect(m_designPanel, &DesignPanel::problemReported, this,
                [this](const QString& m) { statusBar()->showMessage(m, 10000); });
    }
    auto* analysis = new AnalysisPanel(m_document);
    if (replace("analysisDock", analysis))
        m_analysisPanel = analysis;
    if (auto* model = m_jointsPanel->model())
        emit model->headerDataChanged(Qt::Horizontal, 0, model->columnCount() - 1);
    if (auto* heatmap = findChild<HeatmapPanel*>())
        heatmap->controller()->setSettings(heatmap->controller()->settings()); // spin boxes in the new unit
    // The pose panel sets its units with its range preset: choose another preset and back (no change to
    // the pose, the preset ends where it was).
    const int preset = m_posePanel->rangePreset();
    m_posePanel->setRangePreset(preset == 0 ? 1 : 0);
    m_posePanel->setRangePreset(preset);
    emit m_document->designChanged();     // joints, heat map
    emit m_document->evaluationChanged(); // readouts, sizing and the 3D view format again
}

void MainWindow::updateTitle() {
    setWindowTitle(tr("%1[*] — %2 — Stewart Designer")
                       .arg(m_document->displayName(), QString::fromStdString(m_document->design().name)));
    setWindowModified(m_document->isModified());
    setWindowFilePath(m_document->filePath());
}

void MainWindow::createWorkspaceActions(QToolBar* bar) {
    // View > Workspace: none, the boundary as a translucent surface, or the reachable grid nodes as points.
    QMenu* menu = m_viewMenu->addMenu(tr("&Workspace"));
    menu->setObjectName(QStringLiteral("workspaceMenu"));
    auto* group = new QActionGroup(this);
    struct Choice {
        QString text;
        const char* name;
        WorkspaceDisplay display;
        QString tip;
    };
    const Choice choices[] = {
        {tr("&None"), "actionWorkspaceHidden", WorkspaceDisplay::Hidden, tr("Do not draw the workspace")},
        {tr("&Surface"), "actionWorkspaceSurface", WorkspaceDisplay::Surface,
         tr("Draw the positions the platform centre can reach at the current orientation as a translucent "
            "surface")},
        {tr("&Points"), "actionWorkspacePoints", WorkspaceDisplay::Points,
         tr("Draw the reachable positions at the current orientation as a point cloud")},
    };
    int saved = 0;
    if (m_options.use_settings)
        saved = std::clamp(QSettings().value(QStringLiteral("view/workspace"), 0).toInt(), 0, 2);
    for (const Choice& c : choices) {
        auto* action = menu->addAction(c.text);
        action->setObjectName(QLatin1String(c.name));
        action->setStatusTip(c.tip);
        action->setCheckable(true);
        group->addAction(action);
        const WorkspaceDisplay display = c.display;
        action->setChecked(static_cast<int>(display) == saved);
        connect(action, &QAction::triggered, this, [this, display] {
            m_workspace->setDisplay(display);
            if (m_options.use_settings)
                QSettings().setValue(QStringLiteral("view/workspace"), static_cast<int>(display));
        });
    }
    // Grid resolution: nodes along the workspace box's longest edge (docs/workspace.md; 26 ms at 48 and
    // 171 ms at 96 on the shipped design).
    menu->addSeparator();
    auto* resolutions = new QActionGroup(this);
    struct Resolution {
        QString text;
        const char* name;
        int nodes;
    };
    const Resolution levels[] = {
        {tr("&Coarse grid (32 nodes)"), "actionWorkspaceCoarse", 32},
        {tr("&Normal grid (48 nodes)"), "actionWorkspaceNormal", 48},
        {tr("&Fine grid (96 nodes)"), "actionWorkspaceFine", 96},
    };
    int saved_nodes = m_workspace->resolution();
    if (m_options.use_settings)
        saved_nodes = QSettings().value(QStringLiteral("view/workspaceNodes"), saved_nodes).toInt();
    for (const Resolution& level : levels) {
        auto* action = menu->addAction(level.text);
        action->setObjectName(QLatin1String(level.name));
        action->setStatusTip(
            tr("Sample the workspace with %1 grid nodes along its longest edge").arg(level.nodes));
        action->setCheckable(true);
        resolutions->addAction(action);
        const int nodes = level.nodes;
        action->setChecked(nodes == saved_nodes);
        connect(action, &QAction::triggered, this, [this, nodes] {
            m_workspace->setResolution(nodes);
            if (m_options.use_settings)
                QSettings().setValue(QStringLiteral("view/workspaceNodes"), nodes);
        });
    }
    m_workspace->setResolution(saved_nodes);
    m_workspace->setDisplay(static_cast<WorkspaceDisplay>(saved));
    auto* button = new QToolButton(bar);
    button->setObjectName(QStringLiteral("workspaceButton"));
    button->setText(tr("Workspace"));
    button->setToolTip(tr("Show the reachable workspace at the current orientation"));
    button->setMenu(menu);
    button->setPopupMode(QToolButton::InstantPopup);
    bar->addSeparator();
    bar->addWidget(button);
}

void MainWindow::updateView() {
    if (m_view == nullptr)
        return;
    m_view->showState(m_document->design(), m_document->evaluation().legs, m_document->violatedLegs());
    // A design that grows out of the view (or shrinks to a speck) is fitted again.
    const double extent = designExtent(m_document->design());
    if (extent > kRefitFactor * m_fittedExtent || kRefitFactor * extent < m_fittedExtent) {
        m_view->resetCamera();
        m_fittedExtent = extent;
        ++m_cameraFits;
    }
    // The name is part of the title.
    updateTitle();
}

bool MainWindow::maybeSave() {
    if (!m_document->isModified())
        return true;
    switch (m_prompter->askToSaveChanges(this, m_document->displayName())) {
    case Prompter::SaveChoice::Save:
        return save();
    case Prompter::SaveChoice::Discard:
        return true;
    case Prompter::SaveChoice::Cancel:
        return false;
    }
    return false;
}

void MainWindow::newDocument() {
    if (!maybeSave())
        return;
    m_document->reset(blankDesignFile());
    statusBar()->showMessage(tr("New blank symmetric design"), 5000);
}

bool MainWindow::newFromTemplate(const QString& fileName) {
    if (!maybeSave())
        return false;
    const QString path = findShippedDesign(fileName);
    if (path.isEmpty()) {
        reportProblems(tr("The template %1 is not installed.").arg(fileName), {});
        return false;
    }
    return openFile(path, false);
}

void MainWindow::open() {
    if (!maybeSave())
        return;
    const QString path = m_prompter->fileToOpen(this, startFolder());
    if (!path.isEmpty())
        openFile(path, false);
}

bool MainWindow::openFile(const QString& path, bool ask) {
    if (ask && !maybeSave())
        return false;
    const Problems problems = m_document->open(path);
    if (!problems.empty()) {
        reportProblems(tr("“%1” could not be opened; the current design is unchanged.").arg(path), problems);
        return false;
    }
    // Unknown keys are kept, but a typo should not pass unnoticed.
    const Problems warnings = unknownKeyWarnings(m_document->designFile(), path.toStdString());
    if (!warnings.empty()) {
        QStringList lines;
        for (const Problem& w : warnings)
            lines << QString::fromStdString(w.path + ": " + w.message);
        m_lastWarnings = lines.join(QLatin1Char('\n'));
        statusBar()->showMessage(tr("Opened %1 with %n unknown key(s): %2", nullptr, int(lines.size()))
                                     .arg(QFileInfo(path).fileName(), lines.join(QStringLiteral("; "))),
                                 30000);
    } else {
        m_lastWarnings.clear();
    }
    if (isShippedDesign(path)) {
        // An example is a template: the document forgets its path, so Save asks where to write.
        m_document->reset(m_document->designFile());
        statusBar()->showMessage(tr("Opened the example %1 as a template: Save asks for a new file")
                                     .arg(QFileInfo(path).fileName()),
                                 8000);
        return true;
    }
    addRecentFile(m_document->filePath());
    if (warnings.empty())
        statusBar()->showMessage(tr("Opened %1").arg(m_document->filePath()), 5000);
    return true;
}

bool MainWindow::save() {
    if (m_document->filePath().isEmpty())
        return saveAs();
    const Problems problems = m_document->save();
    if (!problems.empty()) {
        reportProblems(
            tr("The design could not be saved to “%1”; it is still unsaved and the file is as it was.")
                .arg(m_document->filePath()),
            problems);
        return false;
    }
    watchFile();
    addRecentFile(m_document->filePath());
    statusBar()->showMessage(tr("Saved %1").arg(m_document->filePath()), 5000);
    return true;
}

bool MainWindow::saveAs() {
    QString suggestion = m_document->filePath();
    if (suggestion.isEmpty())
        suggestion = QDir(startFolder()).filePath(QStringLiteral("design.stewart.json"));
    const QString path = m_prompter->fileToSave(this, suggestion);
    if (path.isEmpty())
        return false;
    const Problems problems = m_document->saveAs(path);
    if (!problems.empty()) {
        reportProblems(tr("The design could not be saved to “%1”; it is still unsaved.").arg(path), problems);
        return false;
    }
    watchFile();
    addRecentFile(m_document->filePath());
    statusBar()->showMessage(tr("Saved %1").arg(m_document->filePath()), 5000);
    return true;
}

void MainWindow::revert() {
    if (m_document->filePath().isEmpty())
        return;
    if (m_document->isModified() && !m_prompter->confirmRevert(this, m_document->displayName()))
        return;
    const Problems problems = m_document->revert();
    if (!problems.empty())
        reportProblems(tr("The file could not be read again; the current design is unchanged."), problems);
}

void MainWindow::watchFile() {
    if (!m_watcher->files().isEmpty())
        m_watcher->removePaths(m_watcher->files());
    const QString path = m_document->filePath();
    m_diskBytes.clear();
    if (path.isEmpty())
        return;
    QFile file(path);
    if (file.open(QIODevice::ReadOnly))
        m_diskBytes = file.readAll();
    m_watcher->addPath(path);
}

void MainWindow::checkFileOnDisk() {
    const QString path = m_document->filePath();
    if (path.isEmpty() || m_askingAboutDisk)
        return;
    // A save replaces the file by a rename, which ends the watch: watch the new file again.
    if (!m_watcher->files().contains(path) && QFileInfo::exists(path))
        m_watcher->addPath(path);
    QFile file(path);
    QByteArray bytes;
    const bool exists = file.open(QIODevice::ReadOnly);
    if (exists)
        bytes = file.readAll();
    if (exists && bytes == m_diskBytes)
        return; // our own save, or a touch that changed nothing
    m_diskBytes = bytes;
    if (!exists) {
        m_document->markModified();
        statusBar()->showMessage(
            tr("“%1” was removed or renamed on disk; save to write it again.").arg(m_document->displayName()),
            10000);
        return;
    }
    m_askingAboutDisk = true;
    const bool reload =
        m_prompter->askToReloadChangedFile(this, m_document->displayName(), m_document->isModified());
    m_askingAboutDisk = false;
    if (reload) {
        const Problems problems = m_document->revert();
        if (!problems.empty()) {
            m_document->markModified();
            reportProblems(tr("The changed file could not be read; the design in the window is unchanged."),
                           problems);
        }
    } else {
        m_document->markModified(); // it differs from the file now: saving it is the user's choice
    }
}

bool MainWindow::offerRecovery() {
    if (m_autosave == nullptr)
        return false;
    Problems problems;
    for (const Recovery& r : orphanedRecoveries(m_autosave->folder(), problems)) {
        if (r.recovery_path == m_autosave->recoveryPath())
            continue;
        QStringList differences;
        if (r.source_path.isEmpty()) {
            differences << tr("never saved to a file");
        } else {
            const Result<DesignFile> disk =
                readDesignFile(std::filesystem::path(r.source_path.toStdU16String()));
            if (disk.ok())
                differences = describeDifferences(r.file.design, disk.value->design);
            else
                differences << tr("the file %1 cannot be read now").arg(r.source_path);
        }
        const QString name = r.display_name.isEmpty() ? QFileInfo(r.source_path).fileName() : r.display_name;
        switch (m_prompter->askToRecover(this, name, r.saved_at, differences)) {
        case Prompter::RecoveryChoice::Recover: {
            m_document->restore(r.file, r.source_path, r.pose_offset);
            // The other instance's file goes once this instance's own copy is on disk.
            const QString old = r.recovery_path;
            auto connection = std::make_shared<QMetaObject::Connection>();
            *connection = connect(m_autosave, &Autosave::written, this, [old, connection](bool ok) {
                if (ok)
                    removeRecovery(old);
                QObject::disconnect(*connection);
            });
            m_autosave->saveNow();
            statusBar()->showMessage(tr("Recovered unsaved work on %1 (autosaved %2); it is not saved yet.")
                                         .arg(name, QLocale().toString(r.saved_at, QLocale::ShortFormat)),
                                     10000);
            return true;
        }
        case Prompter::RecoveryChoice::Discard:
            removeRecovery(r.recovery_path);
            break;
        case Prompter::RecoveryChoice::Later:
            break;
        }
    }
    if (!problems.empty())
        statusBar()->showMessage(tr("Some recovery files could not be read: %1")
                                     .arg(QString::fromStdString(problems.front().file)),
                                 10000);
    return false;
}

void MainWindow::clearRecentFiles() {
    m_recentFiles.clear();
    if (m_options.use_settings)
        QSettings().setValue(QStringLiteral("recentFiles"), m_recentFiles);
    updateRecentMenu();
}

void MainWindow::addRecentFile(const QString& path) {
    if (path.isEmpty())
        return;
    m_recentFiles.removeAll(path);
    m_recentFiles.prepend(path);
    while (m_recentFiles.size() > kMaxRecentFiles)
        m_recentFiles.removeLast();
    if (m_options.use_settings) {
        QSettings settings;
        settings.setValue(QStringLiteral("recentFiles"), m_recentFiles);
        settings.setValue(QStringLiteral("files/lastFolder"), QFileInfo(path).absolutePath());
    }
    updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
    m_recentMenu->clear();
    int number = 1;
    for (const QString& path : m_recentFiles) {
        // The name and its folder, so two files of the same name are told apart.
        const QFileInfo info(path);
        QAction* a =
            m_recentMenu->addAction(QStringLiteral("&%1 %2  —  %3")
                                        .arg(number++)
                                        .arg(info.fileName(), QDir::toNativeSeparators(info.absolutePath())));
        a->setToolTip(path);
        a->setStatusTip(path);
        connect(a, &QAction::triggered, this, [this, path] { openFile(path); });
    }
    if (!m_recentFiles.isEmpty())
        m_recentMenu->addSeparator();
    QAction* clear = m_recentMenu->addAction(tr("&Clear list"));
    clear->setObjectName(QStringLiteral("actionClearRecent"));
    clear->setEnabled(!m_recentFiles.isEmpty());
    connect(clear, &QAction::triggered, this, &MainWindow::clearRecentFiles);
    m_recentMenu->setEnabled(true);
}

void MainWindow::reportProblems(const QString& summary, const Problems& problems) {
    statusBar()->showMessage(summary, 10000);
    m_prompter->showProblems(this, summary, formatProblems(problems));
}

QString MainWindow::startFolder() const {
    // The folder of the last file opened or saved, then the document's, then home.
    if (m_options.use_settings) {
        const QString last = QSettings().value(QStringLiteral("files/lastFolder")).toString();
        if (!last.isEmpty() && QFileInfo(last).isDir())
            return last;
    }
    if (!m_document->filePath().isEmpty())
        return QFileInfo(m_document->filePath()).absolutePath();
    return QDir::homePath();
}

void MainWindow::readSettings() {
    QSettings settings;
    m_recentFiles = settings.value(QStringLiteral("recentFiles")).toStringList();
    updateRecentMenu();
    m_posePanel->setRangePreset(
        settings.value(QStringLiteral("pose/rangePreset"), PosePanel::kDefaultRangePreset).toInt());
    if (auto* heatmap = findChild<HeatmapPanel*>())
        heatmap->restoreSettings(settings);
    m_posePanel->setDrive(settings.value(QStringLiteral("pose/drive")).toString() ==
                                  QLatin1String("leg-lengths")
                              ? PosePanel::Drive::LegLengths
                              : PosePanel::Drive::Pose);
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray()))
        resize(1500, 950);
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
}

void MainWindow::writeSettings() const {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    settings.setValue(QStringLiteral("recentFiles"), m_recentFiles);
    settings.setValue(QStringLiteral("pose/rangePreset"), m_posePanel->rangePreset());
    if (const auto* heatmap = findChild<HeatmapPanel*>())
        heatmap->saveSettings(settings);
    settings.setValue(QStringLiteral("pose/drive"), m_posePanel->drive() == PosePanel::Drive::LegLengths
                                                        ? QStringLiteral("leg-lengths")
                                                        : QStringLiteral("pose"));
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    if (m_options.use_settings)
        writeSettings();
    event->accept();
}

bool MainWindow::exportReport() {
    const QFileInfo info(m_document->filePath());
    const QString suggestion =
        m_document->filePath().isEmpty()
            ? QDir(startFolder()).filePath(QStringLiteral("report.html"))
            : info.dir().filePath(info.completeBaseName().section('.', 0, 0) + ".report.html");
    const QString path = m_prompter->reportFileToSave(this, suggestion);
    if (path.isEmpty())
        return false;
    QImage view;
    QString note;
    if (m_view == nullptr || m_view->renderMode() == RenderMode::Unavailable)
        note = tr("the 3D view cannot render here (%1).")
                   .arg(m_view ? renderModeName(m_view->renderMode()) : tr("no view"));
    else
        view = m_view->renderImage();
    if (view.isNull() && note.isEmpty())
        note = tr("the 3D view gave no image.");
    if (m_reportExporter == nullptr)
        m_reportExporter = new ReportExporter(this);
    statusBar()->showMessage(tr("Writing the report to %1…").arg(path));
    m_reportExporter->start(
        ReportExporter::inputFor(*m_document, view, note), path, [this, path](const Problems& problems) {
            if (!problems.empty()) {
                reportProblems(tr("The report could not be written to “%1”.").arg(path), problems);
                return;
            }
            statusBar()->showMessage(tr("Wrote the report %1").arg(path), 5000);
            emit reportExported(path);
        });
    return true;
}

QImage MainWindow::grabWindowImage() {
    QImage image = grab().toImage();
    if (m_view != nullptr && m_view->isVisible() && m_view->renderMode() != RenderMode::Unavailable) {
        const QImage view = m_view->renderImage();
        if (!view.isNull()) {
            QPainter painter(&image);
            painter.drawImage(QRect(m_view->mapTo(this, QPoint(0, 0)), m_view->size()), view);
        }
    }
    return image;
}

} // namespace stewart::widgets
