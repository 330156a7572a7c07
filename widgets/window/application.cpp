#include "stewart/widgets/application.h"

#include "measurement.h"

#include "stewart/catalogue/catalogue.h"
#include "stewart/support/version.h"
#include "stewart/widgets/autosave.h"
#include "stewart/widgets/leg_length_panel.h"
#include "stewart/widgets/main_window.h"
#include "stewart/widgets/platform_view.h"
#include "stewart/widgets/pose_panel.h"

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
    QApplication::setOrganizationName(QStringLiteral("StewartDesigner"));
    QApplication::setApplicationName(QStringLiteral("stewart-designer"));
    QApplication::setApplicationDisplayName(QStringLiteral("Stewart Designer"));
    QApplication::setApplicationVersion(QString::fromLatin1(stewart::kVersion));
    initStewartResources();
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/stewart-designer.svg")));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Design and analysis of Stewart platforms."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption screenshotOption(
        QStringLiteral("screenshot"), QStringLiteral("Render the main window off screen to PNG and exit."),
        QStringLiteral("PNG"));
    const QCommandLineOption sizeOption(
        QStringLiteral("size"),
        QStringLiteral("Window size for --screenshot and --measure (default 1500x950)."),
        QStringLiteral("WxH"), QStringLiteral("1500x950"));
    const QCommandLineOption measureOption(
        QStringLiteral("measure"),
        QStringLiteral(
            "Print the start-up time to the first 3D frame and slider-to-readout times, then exit."));
    const QCommandLineOption workspaceOption(
        QStringLiteral("workspace"),
        QStringLiteral("Draw the workspace at the current orientation in the 3D view: none, surface or "
                       "points (View > Workspace)."),
        QStringLiteral("MODE"));
    const QCommandLineOption driveOption(
        QStringLiteral("drive"),
        QStringLiteral("What the pose panel's sliders drive: pose or leg-lengths (forward kinematics, with "
                       "every assembly mode listed)."),
        QStringLiteral("MODE"));
    const QCommandLineOption catalogueOption(
        QStringLiteral("catalogue"),
        QStringLiteral("More catalogue files for the Components dock, after the shipped and the user's "
                       "(folders separated by ':'; may be given more than once)."),
        QStringLiteral("DIR"));
    parser.addOption(screenshotOption);
    parser.addOption(driveOption);
    parser.addOption(sizeOption);
    parser.addOption(workspaceOption);
    parser.addOption(measureOption);
    parser.addOption(catalogueOption);
    parser.addPositionalArgument(QStringLiteral("FILE"),
                                 QStringLiteral("Design file (*.stewart.json) to open."),
                                 QStringLiteral("[FILE]"));
    if (!parser.parse(QApplication::arguments())) {
        std::fprintf(stderr, "stewart-designer: %s\n", qPrintable(parser.errorText()));
        return 2;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        std::printf("%s", qPrintable(parser.helpText()));
        return 0;
    }
    if (parser.isSet(QStringLiteral("version"))) {
        std::printf("stewart-designer %s\n", qPrintable(QApplication::applicationVersion()));
        return 0;
    }
    const QStringList files = parser.positionalArguments();
    if (files.size() > 1) {
        std::fprintf(stderr, "stewart-designer: at most one FILE, got %lld\n",
                     static_cast<long long>(files.size()));
        return 2;
    }
    QSize size;
    if (!parseSize(parser.value(sizeOption), size)) {
        std::fprintf(stderr, "stewart-designer: --size must be WIDTHxHEIGHT (200x150 to 8192x8192), got %s\n",
                     qPrintable(parser.value(sizeOption)));
        return 2;
    }
    const QString workspaceMode = parser.value(workspaceOption);
    const QStringList workspaceModes{QStringLiteral("none"), QStringLiteral("surface"),
                                     QStringLiteral("points")};
    if (parser.isSet(workspaceOption) && !workspaceModes.contains(workspaceMode)) {
        std::fprintf(stderr, "stewart-designer: --workspace must be none, surface or points, got %s\n",
                     qPrintable(workspaceMode));
        return 2;
    }
    const QString drive = parser.value(driveOption);
    if (parser.isSet(driveOption) && drive != QLatin1String("pose") &&
        drive != QLatin1String("leg-lengths")) {
        std::fprintf(stderr, "stewart-designer: --drive must be pose or leg-lengths, got %s\n",
                     qPrintable(drive));
        return 2;
    }
    const bool measure = parser.isSet(measureOption);
    const bool scripted = screenshot || measure;

    if (noDisplay && !scripted) {
        std::fprintf(stderr,
                     "stewart-designer: no display to show the window on (DISPLAY and WAYLAND_DISPLAY are "
                     "unset); use --screenshot PNG, or set QT_QPA_PLATFORM\n");
        return 1;
    }

    MainWindow::Options options;
    options.use_settings = !scripted; // scripted runs are reproducible and leave the user's settings alone
    if (!scripted)
        options.recovery_folder = defaultRecoveryFolder();
    for (const QString& list : parser.values(catalogueOption))
        for (const auto& folder : catalogue::catalogueFolderList(list.toStdString()))
            options.catalogue_folders.push_back(folder);
    MainWindow window(options);
    window.document()->reset(tabletopDesignFile());
    // Where the design shown came from, for --screenshot's line: FILE, else the shipped example as found
    // (an installed program looks beside itself, <bin>/../share/stewart-designer/designs: relocatable).
    QString shownFrom = findShippedDesign(QStringLiteral("tabletop-sos.stewart.json"));
    if (shownFrom.isEmpty())
        shownFrom = QStringLiteral("the built-in study design");

    if (scripted && !files.isEmpty()) {
        const Problems problems = window.document()->open(files.front());
        if (!problems.empty()) {
            printProblems(QStringLiteral("“%1” could not be opened.").arg(files.front()), problems);
            return 3;
        }
        shownFrom = QFileInfo(files.front()).canonicalFilePath();
    }

    if (parser.isSet(workspaceOption)) {
        const char* names[] = {"actionWorkspaceHidden", "actionWorkspaceSurface", "actionWorkspacePoints"};
        auto* workspaceAction =
            window.findChild<QAction*>(QLatin1String(names[workspaceModes.indexOf(workspaceMode)]));
        if (workspaceAction != nullptr)
            workspaceAction->trigger();
    }

    auto* posePanel = window.findChild<PosePanel*>();
    if (parser.isSet(driveOption) && posePanel != nullptr)
        posePanel->setDrive(drive == QLatin1String("pose") ? PosePanel::Drive::Pose
                                                           : PosePanel::Drive::LegLengths);

    if (scripted) {
        window.resize(size);
        window.show();
        if (measure)
            return runMeasurements(window, sinceStart);
        if (posePanel != nullptr && posePanel->drive() == PosePanel::Drive::LegLengths) {
            QElapsedTimer modes;
            modes.start();
            while (posePanel->legLengthPanel()->modesPending() && modes.elapsed() < 60000)
                QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        }
        if (!waitForWorkspace(window, 60000))
            std::fprintf(stderr,
                         "stewart-designer: the workspace was not computed within 60 s; the screenshot "
                         "shows the 3D view without it\n");
        waitForFrame(window, 20000);
        QCoreApplication::processEvents();
        const QImage image = window.grabWindowImage();
        const QString path = parser.value(screenshotOption);
        if (image.isNull() || !image.save(path, "PNG")) {
            std::fprintf(stderr, "stewart-designer: could not write the screenshot to %s\n",
                         qPrintable(path));
            return 1;
        }
        std::printf("stewart-designer: wrote %s (%d×%d px): \"%s\" from %s\n", qPrintable(path),
                    image.width(), image.height(), window.document()->design().name.c_str(),
                    qPrintable(shownFrom));
        return 0;
    }

    window.show();
    // After the window is up, so that the questions and a bad file are reported over it (the tabletop design
    // stays open). Work recovered from a crash is not replaced by FILE without asking.
    const QString file = files.isEmpty() ? QString() : files.front();
    QTimer::singleShot(0, &window, [&window, file] {
        const bool recovered = window.offerRecovery();
        if (!file.isEmpty())
            window.openFile(file, recovered);
    });
    return QApplication::exec();
}

} // namespace stewart::widgets
