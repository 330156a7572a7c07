#include "stewart/widgets/actions/help_reactions.h"

#include "stewart/widgets/actions/help.h"

#include <QApplication>
#include <QMessageBox>
#include <QWhatsThis>
#include <QWidget>

namespace stewart::widgets {

HelpReactions::HelpReactions(QWidget* window) : QObject(window) {
    QAction* guide =
        makeAction(this, tr("&User guide"), QStringLiteral("actionUserGuide"), QKeySequence::HelpContents,
                   tr("The panels, a worked example reproducing the study's Table 1, the command line"));
    if (guide->shortcut().isEmpty())
        guide->setShortcut(QKeySequence(Qt::Key_F1));
    connect(guide, &QAction::triggered, this, [window] { showUserGuide(window); });
    QAction* shortcuts =
        makeAction(this, tr("&Keyboard shortcuts"), QStringLiteral("actionKeyboardShortcuts"),
                   QKeySequence(tr("Ctrl+/")), tr("Every keyboard shortcut of the window"));
    connect(shortcuts, &QAction::triggered, this, [window] { showKeyboardShortcuts(window); });
    QAction* whatsThis = QWhatsThis::createAction(this);
    whatsThis->setObjectName(QStringLiteral("actionWhatsThis"));
    whatsThis->setStatusTip(tr("Click a control to see what it does"));
    m_actions = {guide, shortcuts, whatsThis};
    m_about = makeAction(this, tr("&About Stewart Designer"), QStringLiteral("actionAbout"), QKeySequence(),
                         tr("About this application"));
    connect(m_about, &QAction::triggered, this, [window] {
        QMessageBox::about(
            window, tr("About Stewart Designer"),
            tr("<b>Stewart Designer %1</b><p>Design and analysis of Stewart platforms, after "
               "L. Singer's design study of a tabletop platform for a small optic suspension.</p>")
                .arg(QApplication::applicationVersion()));
    });
}

} // namespace stewart::widgets
