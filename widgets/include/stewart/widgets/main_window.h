#pragma once
//! The main window: the 3D view in the centre (a tab widget, so further views such as the heat map can sit
//! beside it), the design, joints, history, pose and readout panels in docks, and the document actions.
//! Each action is wired to one handler below; the handlers are public so tests can call them.

#include "stewart/widgets/design_document.h"
#include "stewart/widgets/platform_view.h"
#include "stewart/widgets/prompter.h"

#include "stewart/support/units.h"

#include <QMainWindow>

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

class QFileSystemWatcher;
class QLabel;
class QMenu;
class QTabWidget;
class QToolBar;

namespace stewart::widgets {

class ReportExporter;

class AnalysisPanel;
class Autosave;
class DesignPanel;
class WorkspaceShapeController;
class JointsPanel;
class PosePanel;
class ReadoutsPanel;
class SizingPanel;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    struct Options {
        //! Restore and remember the window layout, the pose range and the recent files (QSettings).
        bool use_settings = true;
        //! How to show 3D; default: detectRenderMode().
        std::optional<RenderMode> render_mode;
        //! Autosave unsaved work into this folder and offer what is left there (offerRecovery); empty: no
        //! autosave. The application uses defaultRecoveryFolder() (autosave.h).
        QString recovery_folder;
        //! More catalogue folders for the Components dock, after the shipped and the user's
        //! (`stewart-designer --catalogue DIR`, docs/catalogue.md).
        std::vector<std::filesystem::path> catalogue_folders;
    };
    //! Most recent files remembered.
    static constexpr int kMaxRecentFiles = 8;

    MainWindow();
    explicit MainWindow(Options options, QWidget* parent = nullptr);
    ~MainWindow() override;

    [[nodiscard]] DesignDocument* document() const { return m_document; }
    [[nodiscard]] DesignPanel* designPanel() const { return m_designPanel; }
    [[nodiscard]] JointsPanel* jointsPanel() const { return m_jointsPanel; }
    [[nodiscard]] PosePanel* posePanel() const { return m_posePanel; }
    [[nodiscard]] ReadoutsPanel* readoutsPanel() const { return m_readoutsPanel; }
    [[nodiscard]] SizingPanel* sizingPanel() const { return m_sizingPanel; }
    [[nodiscard]] AnalysisPanel* analysisPanel() const { return m_analysisPanel; }
    [[nodiscard]] PlatformView* platformView() const { return m_view; }
    //! The constant-orientation workspace shown in the 3D view (View > Workspace).
    [[nodiscard]] WorkspaceShapeController* workspaceShape() const { return m_workspace; }
    [[nodiscard]] QStringList recentFiles() const { return m_recentFiles; }
    //! The unknown-key warnings of the last file opened, one per line ("payload.mas: unknown key, ..."), or
    //! empty.
    [[nodiscard]] QString lastWarnings() const { return m_lastWarnings; }
    //! How often the camera was fitted again because the design grew or shrank (for tests).
    [[nodiscard]] int cameraRefits() const { return m_cameraFits; }
    //! The autosave of the document, or nullptr when Options::recovery_folder is empty.
    [[nodiscard]] Autosave* autosave() const { return m_autosave; }

    //! Replace how the window asks questions (tests install one that answers without dialogs).
    void setPrompter(std::unique_ptr<Prompter> prompter);
    [[nodiscard]] Prompter* prompter() const { return m_prompter.get(); }

    //! The window as an image, with the 3D view's own rendering drawn in (QWidget::grab may miss GL content).
    QImage grabWindowImage();

public slots:
    // One handler per action.
    //! A blank symmetric design (every parameter at the table's default).
    void newDocument();
    //! A new, unsaved document from the shipped example `fileName` (File > New from template).
    bool newFromTemplate(const QString& fileName);
    void open();
    //! Open `path` (after asking about unsaved changes when `ask`); on problems the current document is left
    //! as it was and the problems are shown. True when the file was opened.
    bool openFile(const QString& path, bool ask = true);
    bool save();
    bool saveAs();
    void revert();
    //! File > Export report: ask where (HTML or PDF), then write the design report of the window's design
    //! with the 3D view's image, computed off the GUI thread (report_export.h). True when it was started.
    bool exportReport();
    void clearRecentFiles();
    //! View > Units: show every figure in `system` (remembered; the design and analysis panels are built
    //! again in the new units).
    void setUnits(UnitSystem system);
    //! Unsaved changes: ask whether to save them. True when it is fine to go on.
    bool maybeSave();
    //! Offer the work other instances left unsaved in the recovery folder (a crash, a kill), one question
    //! each with its name, time and differences from the file on disk; stops at the first one recovered
    //! (the window holds one document: the others are offered at the next start). True when one was.
    bool offerRecovery();
    //! The open file changed on disk (the file watcher calls this): when its bytes differ from what was
    //! last read or written, ask to reload it or keep the window's version (then marked modified).
    void checkFileOnDisk();

signals:
    //! File > Export report has written `path`.
    void reportExported(const QString& path);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createViews();
    void createDocks();
    void createActions();
    void createWorkspaceActions(QToolBar* bar);
    void createUnitActions();
    void updateTitle();
    //! Watch the document's file and remember its bytes as they are now.
    void watchFile();
    void updateView();
    void updateRecentMenu();
    void addRecentFile(const QString& path);
    void reportProblems(const QString& summary, const Problems& problems);
    void readSettings();
    void writeSettings() const;
    [[nodiscard]] QString startFolder() const;

    Options m_options;
    DesignDocument* m_document = nullptr;
    std::unique_ptr<Prompter> m_prompter;
    QTabWidget* m_views = nullptr;
    PlatformView* m_view = nullptr;
    DesignPanel* m_designPanel = nullptr;
    JointsPanel* m_jointsPanel = nullptr;
    PosePanel* m_posePanel = nullptr;
    ReadoutsPanel* m_readoutsPanel = nullptr;
    SizingPanel* m_sizingPanel = nullptr;
    AnalysisPanel* m_analysisPanel = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_viewMenu = nullptr;
    QLabel* m_renderModeLabel = nullptr;
    WorkspaceShapeController* m_workspace = nullptr;
    QLabel* m_workspaceLabel = nullptr;
    QStringList m_recentFiles;
    QString m_lastWarnings;
    double m_fittedExtent = 0.0; //!< designExtent when the camera was last fitted [m]
    int m_cameraFits = 0;
    Autosave* m_autosave = nullptr;
    QFileSystemWatcher* m_watcher = nullptr;
    QByteArray m_diskBytes; //!< the file's bytes as last read, written or seen
    bool m_askingAboutDisk = false;
    ReportExporter* m_reportExporter = nullptr;
};

} // namespace stewart::widgets
