#include "stewart/widgets/window/main_window.h"

#include "docks.h"
#include "view_sync.h"

#include "stewart/widgets/actions/export_reactions.h"
#include "stewart/widgets/actions/file_reactions.h"
#include "stewart/widgets/actions/help_reactions.h"
#include "stewart/widgets/actions/view_reactions.h"
#include "stewart/widgets/components/components_panel.h"
#include "stewart/widgets/document/document_file_controller.h"
#include "stewart/widgets/dynamics/dynamics_panel.h"
#include "stewart/widgets/heatmap/panel.h"
#include "stewart/widgets/panels/design_panel.h"
#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/joints_panel.h"
#include "stewart/widgets/panels/pose_panel.h"
#include "stewart/widgets/panels/screen_fit.h"
#include "stewart/widgets/panels/wheel_guard.h"
#include "stewart/widgets/workspace/shape_controller.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QPainter>
#include <QSettings>
#include <QShowEvent>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>
#include <QToolButton>

namespace stewart::widgets {

namespace {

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
    : QMainWindow(parent), m_options(std::move(options)), m_document(new DesignDocument(this)) {
    setObjectName(QStringLiteral("stewartMainWindow"));
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks |
                   QMainWindow::AllowNestedDocks);
    // The unit preference first: the panels read it when they build their controls.
    m_units = new DisplayUnits(m_options.use_settings
                                   ? UnitsReaction::savedSystem().value_or(UnitSystem::Engineering)
                                   : UnitSystem::Engineering,
                               this);
    m_files = new DocumentFileController(
        m_document, this,
        {.use_settings = m_options.use_settings, .recovery_folder = m_options.recovery_folder}, this);
    connect(m_files, &DocumentFileController::statusMessage, this, &MainWindow::showStatus);
    createViews();
    m_viewSync = new ViewSync(m_document, m_view, this);
    const WindowPanels panels = addPanelDocks(this, m_document, *m_units, m_options.catalogue_folders);
    m_designPanel = panels.design;
    m_jointsPanel = panels.joints;
    m_posePanel = panels.pose;
    m_readoutsPanel = panels.readouts;
    m_sizingPanel = panels.sizing;
    m_analysisPanel = panels.analysis;
    const auto problem = [this](const QString& message) { showStatus(message, 10000); };
    connect(m_designPanel, &DesignPanel::problemReported, this, problem);
    connect(m_jointsPanel, &JointsPanel::problemReported, this, problem);
    connect(panels.components, &ComponentsPanel::problemReported, this, problem);
    // The replay draws the simulated (magnified) pose in the 3D view without touching the document.
    connect(panels.dynamics, &DynamicsPanel::replayPoseChanged, m_viewSync, &ViewSync::showPose);
    connect(panels.dynamics, &DynamicsPanel::replayEnded, m_viewSync, &ViewSync::update);
    connect(m_posePanel, &PosePanel::rangePresetChanged, this, [this](int index) {
        if (m_options.use_settings)
            QSettings().setValue(QStringLiteral("pose/rangePreset"), index);
    });
    createMenus();
    WheelGuard::install(this); // every dock's and dialog's sliders, spin boxes and combo boxes

    if (m_options.use_settings)
        readSettings();
    else
        fitToScreen(this, kPreferredSize);
    m_viewSync->update();
}

MainWindow::~MainWindow() {
    // The document is the first child, so QWidget's destructor deletes it before the panels and reactions:
    // what it emits on the way (the undo stack clearing) must reach none of them, nor this object.
    disconnect(m_document, nullptr, nullptr, nullptr);
    disconnect(m_workspace, nullptr, this, nullptr);
    delete m_files; // it stops watching and autosaving the document
    m_files = nullptr;
}

int MainWindow::cameraRefits() const {
    return m_viewSync->cameraRefits();
}

Autosave* MainWindow::autosave() const {
    return m_files->autosave();
}

void MainWindow::setPrompter(std::unique_ptr<Prompter> prompter) {
    m_files->setPrompter(std::move(prompter));
}

Prompter* MainWindow::prompter() const {
    return m_files->prompter();
}

void MainWindow::showStatus(const QString& text, int timeoutMs) {
    statusBar()->showMessage(text, timeoutMs);
}

void MainWindow::createViews() {
    auto* views = new QTabWidget(this);
    views->setObjectName(QStringLiteral("views"));
    views->setDocumentMode(true);
    views->setTabBarAutoHide(true); // one view today; the heat map joins it as a second tab
    m_view =
        m_options.render_mode ? createPlatformView(views, *m_options.render_mode) : createPlatformView(views);
    m_view->setObjectName(QStringLiteral("platformView"));
    views->addTab(m_view, tr("3D view"));
    setCentralWidget(views);

    auto* renderModeLabel = new QLabel(renderModeText(m_view->renderMode()), this);
    renderModeLabel->setObjectName(QStringLiteral("renderModeLabel"));
    renderModeLabel->setToolTip(m_view->renderReason()); // why this mode
    statusBar()->addPermanentWidget(renderModeLabel);

    m_workspace = new WorkspaceShapeController(m_document, m_units, this);
    auto* workspaceLabel = new QLabel(this);
    workspaceLabel->setObjectName(QStringLiteral("workspaceSummary"));
    workspaceLabel->hide();
    statusBar()->addWidget(workspaceLabel);
    connect(m_workspace, &WorkspaceShapeController::shapeChanged, this,
            [this] { m_view->showWorkspace(m_workspace->grid(), m_workspace->display()); });
    connect(m_workspace, &WorkspaceShapeController::summaryChanged, workspaceLabel, [this, workspaceLabel] {
        workspaceLabel->setText(m_workspace->summary());
        workspaceLabel->setVisible(!workspaceLabel->text().isEmpty());
    });
}

void MainWindow::createFileMenu() {
    auto* fileActions = new FileReactions(m_files, this);
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(fileActions->newAction);
    QMenu* templates = file->addMenu(tr("New from &template"));
    templates->setObjectName(QStringLiteral("templateMenu"));
    for (QAction* a : fileActions->templateActions)
        templates->addAction(a);
    file->addAction(fileActions->openAction);
    new RecentFilesMenu(m_files, file->addMenu(tr("Open &Recent")));
    for (QAction* a : {fileActions->saveAction, fileActions->saveAsAction, fileActions->revertAction})
        file->addAction(a);
    m_report = new ExportReportReaction(
        m_files, [this] { return m_view; }, this);
    connect(m_report, &ExportReportReaction::statusMessage, this, &MainWindow::showStatus);
    file->addAction(m_report->action());
    // File > Export: the assembled platform at the current pose and the plates' manufacturing sheets.
    QMenu* exportMenu = file->addMenu(tr("E&xport"));
    exportMenu->setObjectName(QStringLiteral("exportMenu"));
    for (ExportFileReaction* e : makeExportFileReactions(m_files, this)) {
        exportMenu->addAction(e->action());
        connect(e, &ExportFileReaction::statusMessage, this, &MainWindow::showStatus);
    }
    file->addSeparator();
    file->addAction(fileActions->quitAction);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    auto* undoRedo = new UndoRedoReactions(m_document, this);
    edit->addActions({undoRedo->undo(), undoRedo->redo()});
    edit->addSeparator();
    QAction* home = makeAction(this, tr("&Home pose"), QStringLiteral("actionHome"),
                               QKeySequence(tr("Ctrl+H")), tr("Return the platform to its home pose"));
    connect(home, &QAction::triggered, m_posePanel, &PosePanel::goHome);
    edit->addAction(home);
    edit->addAction((new OptimiseReaction(m_document, *m_units, this))->action());

    QToolBar* fileBar = addToolBar(tr("File"));
    fileBar->setObjectName(QStringLiteral("fileToolBar"));
    fileBar->addActions({fileActions->newAction, fileActions->openAction, fileActions->saveAction});
    fileBar->addSeparator();
    fileBar->addActions({undoRedo->undo(), undoRedo->redo()});
}

void MainWindow::createViewMenu() {
    m_viewMenu = menuBar()->addMenu(tr("&View"));
    QToolBar* cameraBar = addToolBar(tr("Camera"));
    cameraBar->setObjectName(QStringLiteral("cameraToolBar"));
    cameraBar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    for (QAction* a : (new CameraReactions([this] { return m_view; }, this))->actions()) {
        m_viewMenu->addAction(a);
        cameraBar->addAction(a);
    }
    auto* workspace = new WorkspaceDisplayReaction(m_workspace, m_options.use_settings, this);
    m_viewMenu->addMenu(workspace->menu());
    auto* button = new QToolButton(cameraBar);
    button->setObjectName(QStringLiteral("workspaceButton"));
    button->setText(tr("Workspace"));
    button->setToolTip(tr("Show the reachable workspace at the current orientation"));
    button->setMenu(workspace->menu());
    button->setPopupMode(QToolButton::InstantPopup);
    cameraBar->addSeparator();
    cameraBar->addWidget(button);
    m_viewMenu->addSeparator();
    m_viewMenu->addMenu((new UnitsReaction(m_units, m_options.use_settings, this))->menu());
    QMenu* panels = m_viewMenu->addMenu(tr("&Panels"));
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        panels->addAction(dock->toggleViewAction());
    panels->addSeparator();
    for (QToolBar* bar : findChildren<QToolBar*>())
        panels->addAction(bar->toggleViewAction());
}

void MainWindow::createMenus() {
    createFileMenu();
    createViewMenu();
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    auto* helpActions = new HelpReactions(this);
    for (QAction* a : helpActions->actions())
        help->addAction(a);
    help->addSeparator();
    help->addAction(helpActions->about());
}

void MainWindow::readSettings() {
    QSettings settings;
    m_posePanel->setRangePreset(
        settings.value(QStringLiteral("pose/rangePreset"), PosePanel::kDefaultRangePreset).toInt());
    if (auto* heatmap = findChild<HeatmapPanel*>())
        heatmap->restoreSettings(settings);
    m_posePanel->setDrive(settings.value(QStringLiteral("pose/drive")).toString() ==
                                  QLatin1String("leg-lengths")
                              ? PosePanel::Drive::LegLengths
                              : PosePanel::Drive::Pose);
    // Qt moves and shrinks a restored geometry that is off the screen it is restored to.
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray()))
        fitToScreen(this, kPreferredSize);
    if (restoreState(settings.value(QStringLiteral("window/state")).toByteArray()))
        m_fitDocks = false;
}

void MainWindow::writeSettings() const {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    settings.setValue(QStringLiteral("pose/rangePreset"), m_posePanel->rangePreset());
    if (const auto* heatmap = findChild<HeatmapPanel*>())
        heatmap->saveSettings(settings);
    settings.setValue(QStringLiteral("pose/drive"), m_posePanel->drive() == PosePanel::Drive::LegLengths
                                                        ? QStringLiteral("leg-lengths")
                                                        : QStringLiteral("pose"));
}

void MainWindow::showEvent(QShowEvent* event) {
    if (m_fitDocks) {
        m_fitDocks = false;
        fitDockWidths(this);
    }
    QMainWindow::showEvent(event);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!m_files->maybeSave()) {
        event->ignore();
        return;
    }
    if (m_options.use_settings)
        writeSettings();
    event->accept();
}

QImage MainWindow::grabWindowImage() {
    QImage image = grab().toImage();
    if (m_view->isVisible() && m_view->renderMode() != RenderMode::Unavailable) {
        const QImage view = m_view->renderImage();
        if (!view.isNull()) {
            QPainter painter(&image);
            painter.drawImage(QRect(m_view->mapTo(this, QPoint(0, 0)), m_view->size()), view);
        }
    }
    return image;
}

} // namespace stewart::widgets
