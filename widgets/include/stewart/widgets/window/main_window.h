#pragma once
//! The main window assembles the parts and owns none of their logic: the 3D view in the centre (a tab widget,
//! so further views can sit beside it), the panels in docks (window/docks.cpp), the document's file life in a
//! DocumentFileController, the menus from one small reaction per action (stewart/widgets/actions/), and the
//! one DisplayUnits every panel subscribes to. ViewSync keeps the 3D view in step with the document;
//! the window keeps its layout in QSettings.

#include "stewart/widgets/document/design_document.h"
#include "stewart/widgets/document/prompter.h"
#include "stewart/widgets/render/platform_view.h"

#include <QMainWindow>
#include <QSize>

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

namespace stewart::widgets {

class AnalysisPanel;
class Autosave;
class DesignPanel;
class DisplayUnits;
class DocumentFileController;
class ExportReportReaction;
class JointsPanel;
class PosePanel;
class ReadoutsPanel;
class SizingPanel;
class ViewSync;
class WorkspaceShapeController;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    struct Options {
        //! Restore and remember the window layout, the pose range, the units and the recent files
        //! (QSettings).
        bool use_settings = true;
        //! How to show 3D; default: detectRenderMode().
        std::optional<RenderMode> render_mode;
        //! Autosave unsaved work into this folder and offer what is left there
        //! (DocumentFileController::offerRecovery); empty: no autosave. The application uses
        //! defaultRecoveryFolder() (autosave.h).
        QString recovery_folder;
        //! More catalogue folders for the Components dock, after the shipped and the user's
        //! (`stewart-designer --catalogue DIR`, docs/catalogue.md).
        std::vector<std::filesystem::path> catalogue_folders;
    };

    //! The size the window would like on first run [logical px]; fitted to the screen it opens on
    //! (screen_fit.h), so on a 1280 × 720 screen the whole window, status bar included, is on it.
    static constexpr QSize kPreferredSize{1500, 950};

    MainWindow();
    explicit MainWindow(Options options, QWidget* parent = nullptr);
    ~MainWindow() override;

    [[nodiscard]] DesignDocument* document() const { return m_document; }
    //! Open, save, revert, recent files, the file watched on disk, recovery.
    [[nodiscard]] DocumentFileController* files() const { return m_files; }
    //! The units every figure is shown in (View > Units sets it).
    [[nodiscard]] DisplayUnits* displayUnits() const { return m_units; }
    [[nodiscard]] DesignPanel* designPanel() const { return m_designPanel; }
    [[nodiscard]] JointsPanel* jointsPanel() const { return m_jointsPanel; }
    [[nodiscard]] PosePanel* posePanel() const { return m_posePanel; }
    [[nodiscard]] ReadoutsPanel* readoutsPanel() const { return m_readoutsPanel; }
    [[nodiscard]] SizingPanel* sizingPanel() const { return m_sizingPanel; }
    [[nodiscard]] AnalysisPanel* analysisPanel() const { return m_analysisPanel; }
    [[nodiscard]] PlatformView* platformView() const { return m_view; }
    //! The constant-orientation workspace shown in the 3D view (View > Workspace).
    [[nodiscard]] WorkspaceShapeController* workspaceShape() const { return m_workspace; }
    //! File > Export report.
    [[nodiscard]] ExportReportReaction* reportReaction() const { return m_report; }
    //! How often the camera was fitted again because the design grew or shrank (for tests).
    [[nodiscard]] int cameraRefits() const;
    //! The autosave of the document, or nullptr when Options::recovery_folder is empty.
    [[nodiscard]] Autosave* autosave() const;

    //! Replace how the window asks questions (tests install one that answers without dialogs).
    void setPrompter(std::unique_ptr<Prompter> prompter);
    [[nodiscard]] Prompter* prompter() const;

    //! The window as an image, with the 3D view's own rendering drawn in (QWidget::grab may miss GL content).
    QImage grabWindowImage();

protected:
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    bool m_fitDocks = true; //!< on first show, size the dock areas (not over a restored layout)
    void createViews();
    void createMenus();
    void createFileMenu();
    void createViewMenu();
    void showStatus(const QString& text, int timeoutMs);
    void readSettings();
    void writeSettings() const;

    Options m_options;
    DesignDocument* m_document = nullptr;
    DisplayUnits* m_units = nullptr;
    DocumentFileController* m_files = nullptr;
    PlatformView* m_view = nullptr;
    DesignPanel* m_designPanel = nullptr;
    JointsPanel* m_jointsPanel = nullptr;
    PosePanel* m_posePanel = nullptr;
    ReadoutsPanel* m_readoutsPanel = nullptr;
    SizingPanel* m_sizingPanel = nullptr;
    AnalysisPanel* m_analysisPanel = nullptr;
    WorkspaceShapeController* m_workspace = nullptr;
    ExportReportReaction* m_report = nullptr;
    QMenu* m_viewMenu = nullptr;
    ViewSync* m_viewSync = nullptr;
};

} // namespace stewart::widgets
