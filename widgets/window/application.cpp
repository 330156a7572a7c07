#include "stewart/widgets/window/application.h"

#include "measurement.h"

#include "stewart/catalogue/catalogue.h"
#include "stewart/support/version.h"
#include "stewart/widgets/document/autosave.h"
#include "stewart/widgets/document/document_file_controller.h"
#include "stewart/widgets/panels/leg_length_panel.h"
#include "stewart/widgets/panels/pose_panel.h"
#include "stewart/widgets/render/platform_view.h"
#include "stewart/widgets/window/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QIcon>
#include <QImage>
#include <QTimer>

#include <cstdio>
#include <cstring>
#include <optional>

static void initStewartResources() {
    Q_INIT_RESOURCE(stewart_icons);
}

namespace stewart::widgets {

namespace {

bool hasOption(int argc, char** argv, const char* name) {
    const std::size_t n = std::strlen(name);
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--") == 0)
            return false;
        if (std::strncmp(argv[i], name, n) == 0 && (argv[i][n] == '\0' || argv[i][n] == '='))
            return true;
    }
    return false;
}

bool parseSize(const QString& text, QSize& size) {
    const QStringList parts = text.split(QLatin1Char('x'));
    bool okW = false;
    bool okH = false;
    if (parts.size() == 2)
        size = QSize(parts[0].toInt(&okW), parts[1].toInt(&okH));
    return okW && okH && size.width() >= 200 && size.height() >= 150 && size.width() <= 8192 &&
           size.height() <= 8192;
}

void printProblems(const QString& summary, const Problems& problems) {
    std::fprintf(stderr, "stewart-designer: %s\n", qPrintable(summary));
    for (const Problem& p : problems)
        std::fprintf(stderr, "%s\n", formatProblem(p).c_str());
}

//! What the command line asks for (checked: every value is valid).
struct CommandLine {
    QStringList files;    //!< at most one
    QSize size;           //!< --size
    QString screenshot;   //!< --screenshot PNG, or empty
    bool measure = false; //!< --measure
    int workspace = -1;   //!< --workspace: 0 none, 1 surface, 2 points; -1 not given
    std::optional<PosePanel::Drive> drive;
    QStringList catalogues; //!< --catalogue lists
    [[nodiscard]] bool scripted() const { return !screenshot.isEmpty() || measure; }
};

//! The program's options, in the order --help lists them.
struct Options {
    QCommandLineOption screenshot{QStringLiteral("screenshot"),
                                  QStringLiteral("Render the main window off screen to PNG and exit."),
                                  QStringLiteral("PNG")};
    QCommandLineOption drive{
        QStringLiteral("drive"),
        QStringLiteral("What the pose panel's sliders drive: pose or leg-lengths (forward "
                       "kinematics, with every assembly mode listed)."),
        QStringLiteral("MODE")};
    QCommandLineOption size{QStringLiteral("size"),
                            QStringLiteral("Window size for --screenshot and --measure (default 1500x950)."),
                            QStringLiteral("WxH"), QStringLiteral("1500x950")};
    QCommandLineOption workspace{
        QStringLiteral("workspace"),
        QStringLiteral("Draw the workspace at the current orientation in the 3D view: "
                       "none, surface or points (View > Workspace)."),
        QStringLiteral("MODE")};
    QCommandLineOption measure{
        QStringLiteral("measure"),
        QStringLiteral(
            "Print the start-up time to the first 3D frame and slider-to-readout times, then exit.")};
    QCommandLineOption catalogue{
        QStringLiteral("catalogue"),
        QStringLiteral("More catalogue files for the Components dock, after the shipped "
                       "and the user's (folders separated by ':'; may be given more "
                       "than once)."),
        QStringLiteral("DIR")};
};

int usageError(const QString& message) {
    std::fprintf(stderr, "stewart-designer: %s\n", qPrintable(message));
    return 2;
}

//! Parse the command line into `out`; an exit status when the program is done (help, version, bad usage).
std::optional<int> parseCommandLine(CommandLine& out) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Design and analysis of Stewart platforms."));
    parser.addHelpOption();
    parser.addVersionOption();
    const Options o;
    parser.addOptions({o.screenshot, o.drive, o.size, o.workspace, o.measure, o.catalogue});
    parser.addPositionalArgument(QStringLiteral("FILE"),
                                 QStringLiteral("Design file (*.stewart.json) to open."),
                                 QStringLiteral("[FILE]"));
    if (!parser.parse(QApplication::arguments()))
        return usageError(parser.errorText());
    if (parser.isSet(QStringLiteral("help"))) {
        std::printf("%s", qPrintable(parser.helpText()));
        return 0;
    }
    if (parser.isSet(QStringLiteral("version"))) {
        std::printf("stewart-designer %s\n", qPrintable(QApplication::applicationVersion()));
        return 0;
    }
    out.files = parser.positionalArguments();
    if (out.files.size() > 1)
        return usageError(QStringLiteral("at most one FILE, got %1").arg(out.files.size()));
    if (!parseSize(parser.value(o.size), out.size))
        return usageError(QStringLiteral("--size must be WIDTHxHEIGHT (200x150 to 8192x8192), got %1")
                              .arg(parser.value(o.size)));
    const QStringList workspaceModes{QStringLiteral("none"), QStringLiteral("surface"),
                                     QStringLiteral("points")};
    if (parser.isSet(o.workspace)) {
        out.workspace = static_cast<int>(workspaceModes.indexOf(parser.value(o.workspace)));
        if (out.workspace < 0)
            return usageError(QStringLiteral("--workspace must be none, surface or points, got %1")
                                  .arg(parser.value(o.workspace)));
    }
    if (parser.isSet(o.drive)) {
        const QString drive = parser.value(o.drive);
        if (drive != QLatin1String("pose") && drive != QLatin1String("leg-lengths"))
            return usageError(QStringLiteral("--drive must be pose or leg-lengths, got %1").arg(drive));
        out.drive = drive == QLatin1String("pose") ? PosePanel::Drive::Pose : PosePanel::Drive::LegLengths;
    }
    out.measure = parser.isSet(o.measure);
    out.screenshot = parser.isSet(o.screenshot) ? parser.value(o.screenshot) : QString();
    out.catalogues = parser.values(o.catalogue);
    return std::nullopt;
}

void setUpApplication() {
    QApplication::setOrganizationName(QStringLiteral("StewartDesigner"));
    QApplication::setApplicationName(QStringLiteral("stewart-designer"));
    QApplication::setApplicationDisplayName(QStringLiteral("Stewart Designer"));
    QApplication::setApplicationVersion(QString::fromLatin1(stewart::kVersion));
    initStewartResources();
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/stewart-designer.svg")));
}

MainWindow::Options windowOptions(const CommandLine& command) {
    MainWindow::Options options;
    options.use_settings = !command.scripted(); // scripted runs are reproducible and leave the settings alone
    if (!command.scripted())
        options.recovery_folder = defaultRecoveryFolder();
    for (const QString& list : command.catalogues)
        for (const auto& folder : catalogue::catalogueFolderList(list.toStdString()))
            options.catalogue_folders.push_back(folder);
    return options;
}

//! --workspace and --drive on the window.
void applyViewOptions(MainWindow& window, const CommandLine& command) {
    if (command.workspace >= 0) {
        const char* names[] = {"actionWorkspaceHidden", "actionWorkspaceSurface", "actionWorkspacePoints"};
        if (auto* action = window.findChild<QAction*>(QLatin1String(names[command.workspace])))
            action->trigger();
    }
    if (command.drive)
        window.posePanel()->setDrive(*command.drive);
}

//! --screenshot: wait for what the window computes (assembly modes, workspace, the first 3D frame), then
//! write the PNG. `shownFrom` says where the design came from.
int writeScreenshot(MainWindow& window, const QString& path, const QString& shownFrom) {
    PosePanel* posePanel = window.posePanel();
    if (posePanel->drive() == PosePanel::Drive::LegLengths) {
        QElapsedTimer modes;
        modes.start();
        while (posePanel->legLengthPanel()->modesPending() && modes.elapsed() < 60000)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    if (!waitForWorkspace(window, 60000))
        std::fprintf(stderr, "stewart-designer: the workspace was not computed within 60 s; the screenshot "
                             "shows the 3D view without it\n");
    waitForFrame(window, 20000);
    QCoreApplication::processEvents();
    const QImage image = window.grabWindowImage();
    if (image.isNull() || !image.save(path, "PNG")) {
        std::fprintf(stderr, "stewart-designer: could not write the screenshot to %s\n", qPrintable(path));
        return 1;
    }
    std::printf("stewart-designer: wrote %s (%d×%d px): \"%s\" from %s\n", qPrintable(path), image.width(),
                image.height(), window.document()->design().name.c_str(), qPrintable(shownFrom));
    return 0;
}

//! --screenshot or --measure: FILE (if any) opened directly, the window at --size, then the mode.
int runScripted(MainWindow& window, const CommandLine& command, const QElapsedTimer& sinceStart) {
    // Where the design shown came from, for --screenshot's line: FILE, else the shipped example as found
    // (an installed program looks beside itself, <bin>/../share/stewart-designer/designs: relocatable).
    QString shownFrom = findShippedDesign(QStringLiteral("tabletop-sos.stewart.json"));
    if (shownFrom.isEmpty())
        shownFrom = QStringLiteral("the built-in study design");
    if (!command.files.isEmpty()) {
        const Problems problems = window.document()->open(command.files.front());
        if (!problems.empty()) {
            printProblems(QStringLiteral("“%1” could not be opened.").arg(command.files.front()), problems);
            return 3;
        }
        shownFrom = QFileInfo(command.files.front()).canonicalFilePath();
    }
    applyViewOptions(window, command);
    window.resize(command.size);
    window.show();
    if (command.measure)
        return runMeasurements(window, sinceStart);
    return writeScreenshot(window, command.screenshot, shownFrom);
}

//! The window shown; then FILE and the recovery offer (DocumentFileController::openAtStart), so that the
//! questions and a bad file are reported over it (the tabletop design stays open). Work recovered from a
//! crash is what the user is left with: FILE is opened first, not over it.
int runInteractive(MainWindow& window, const CommandLine& command) {
    applyViewOptions(window, command);
    window.show();
    const QString file = command.files.isEmpty() ? QString() : command.files.front();
    QTimer::singleShot(0, &window, [&window, file] { window.files()->openAtStart(file); });
    return QApplication::exec();
}

} // namespace

int runStewartDesigner(int argc, char** argv) {
    QElapsedTimer sinceStart;
    sinceStart.start();

    // --screenshot renders off screen: the platform must be chosen before QApplication exists.
    const bool screenshot = hasOption(argc, argv, "--screenshot");
    // With no display at all Qt's default platform aborts inside QApplication; start on offscreen instead so
    // that --help, usage errors, --screenshot and --measure still work, and say why there is no window.
    const bool platformSet = qEnvironmentVariableIsSet("QT_QPA_PLATFORM");
    const bool noDisplay = !platformSet && qEnvironmentVariableIsEmpty("DISPLAY") &&
                           qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
    if ((screenshot || noDisplay) && !platformSet)
        qputenv("QT_QPA_PLATFORM", "offscreen");
    prepareOpenGLDefaults();

    QApplication app(argc, argv);
    setUpApplication();
    CommandLine command;
    if (const std::optional<int> done = parseCommandLine(command))
        return *done;
    if (noDisplay && !command.scripted()) {
        std::fprintf(stderr,
                     "stewart-designer: no display to show the window on (DISPLAY and WAYLAND_DISPLAY "
                     "are unset); use --screenshot PNG, or set QT_QPA_PLATFORM\n");
        return 1;
    }
    MainWindow window(windowOptions(command));
    window.document()->reset(tabletopDesignFile());
    return command.scripted() ? runScripted(window, command, sinceStart) : runInteractive(window, command);
}

} // namespace stewart::widgets
