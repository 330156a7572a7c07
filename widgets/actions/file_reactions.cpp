#include "stewart/widgets/actions/file_reactions.h"

#include "stewart/widgets/document/document_file_controller.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QIcon>
#include <QMenu>
#include <QStyle>
#include <QWidget>

namespace stewart::widgets {

namespace {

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

QIcon themeIcon(const QWidget* window, const char* theme, QStyle::StandardPixmap fallback) {
    return QIcon::fromTheme(QLatin1String(theme), window->style()->standardIcon(fallback));
}

} // namespace

FileReactions::FileReactions(DocumentFileController* files, QWidget* window)
    : QObject(window), m_files(files) {
    newAction = makeAction(this, tr("&New"), QStringLiteral("actionNew"), QKeySequence::New,
                           tr("Start a new, blank symmetric design (the parameter table's defaults)"));
    newAction->setIcon(themeIcon(window, "document-new", QStyle::SP_FileIcon));
    connect(newAction, &QAction::triggered, files, &DocumentFileController::newDocument);
    for (const Template& t : kTemplates) {
        QAction* a =
            makeAction(this, QCoreApplication::translate("MainWindow", t.text), QLatin1String(t.name));
        const QString fileName = QLatin1String(t.file);
        a->setStatusTip(tr("Start a new design from the example %1").arg(fileName));
        connect(a, &QAction::triggered, files, [files, fileName] { files->newFromTemplate(fileName); });
        templateActions.push_back(a);
    }
    openAction = makeAction(this, tr("&Open…"), QStringLiteral("actionOpen"), QKeySequence::Open,
                            tr("Open a design file"));
    openAction->setIcon(themeIcon(window, "document-open", QStyle::SP_DialogOpenButton));
    connect(openAction, &QAction::triggered, files, &DocumentFileController::open);
    saveAction = makeAction(this, tr("&Save"), QStringLiteral("actionSave"), QKeySequence::Save,
                            tr("Save the design to its file"));
    saveAction->setIcon(themeIcon(window, "document-save", QStyle::SP_DialogSaveButton));
    connect(saveAction, &QAction::triggered, files, &DocumentFileController::save);
    // QKeySequence::SaveAs is empty on some platforms (KDE, offscreen): Ctrl+Shift+S everywhere.
    const QKeySequence saveAsKeys = QKeySequence(QKeySequence::SaveAs).isEmpty()
                                        ? QKeySequence(tr("Ctrl+Shift+S"))
                                        : QKeySequence(QKeySequence::SaveAs);
    saveAsAction = makeAction(this, tr("Save &As…"), QStringLiteral("actionSaveAs"), saveAsKeys,
                              tr("Save the design to a new file"));
    connect(saveAsAction, &QAction::triggered, files, &DocumentFileController::saveAs);
    revertAction = makeAction(this, tr("Re&vert"), QStringLiteral("actionRevert"), QKeySequence(),
                              tr("Discard the changes and read the file again"));
    connect(revertAction, &QAction::triggered, files, &DocumentFileController::revert);
    connect(files->document(), &DesignDocument::modifiedChanged, this, &FileReactions::updateRevert);
    connect(files->document(), &DesignDocument::filePathChanged, this, &FileReactions::updateRevert);
    updateRevert();
    quitAction = makeAction(this, tr("&Quit"), QStringLiteral("actionQuit"), QKeySequence::Quit,
                            tr("Close the window"));
    connect(quitAction, &QAction::triggered, window, &QWidget::close);
}

void FileReactions::updateRevert() {
    const DesignDocument* document = m_files->document();
    revertAction->setEnabled(!document->filePath().isEmpty() && document->isModified());
}

RecentFilesMenu::RecentFilesMenu(DocumentFileController* files, QMenu* menu)
    : QObject(menu), m_files(files), m_menu(menu) {
    m_menu->setObjectName(QStringLiteral("recentMenu"));
    connect(files, &DocumentFileController::recentFilesChanged, this, &RecentFilesMenu::rebuild);
    rebuild(files->recentFiles());
}

void RecentFilesMenu::rebuild(const QStringList& files) {
    m_menu->clear();
    int number = 1;
    for (const QString& path : files) {
        // The name and its folder, so two files of the same name are told apart.
        const QFileInfo info(path);
        QAction* a =
            m_menu->addAction(QStringLiteral("&%1 %2  —  %3")
                                  .arg(number++)
                                  .arg(info.fileName(), QDir::toNativeSeparators(info.absolutePath())));
        a->setToolTip(path);
        a->setStatusTip(path);
        connect(a, &QAction::triggered, m_files, [this, path] { m_files->openFile(path); });
    }
    if (!files.isEmpty())
        m_menu->addSeparator();
    QAction* clear = m_menu->addAction(tr("&Clear list"));
    clear->setObjectName(QStringLiteral("actionClearRecent"));
    clear->setEnabled(!files.isEmpty());
    connect(clear, &QAction::triggered, m_files, &DocumentFileController::clearRecentFiles);
    m_menu->setEnabled(true);
}

} // namespace stewart::widgets
