#pragma once
//! File menu reactions over the DocumentFileController: New, New from template, Open, Open Recent, Save,
//! Save As, Revert, Quit. The file logic is the controller's; these only own the actions.

#include "stewart/widgets/actions/reaction.h"

#include <QObject>
#include <QStringList>

#include <vector>

class QMenu;
class QWidget;

namespace stewart::widgets {

class DocumentFileController;

//! New, the template menu, Open, Save, Save As, Revert (enabled when there is a file with changes) and Quit
//! (closes `window`).
class FileReactions : public QObject {
    Q_OBJECT
public:
    FileReactions(DocumentFileController* files, QWidget* window);

    QAction* newAction = nullptr;
    QAction* openAction = nullptr;
    QAction* saveAction = nullptr;
    QAction* saveAsAction = nullptr;
    QAction* revertAction = nullptr;
    QAction* quitAction = nullptr;
    //! One action per shipped template (File > New from template).
    std::vector<QAction*> templateActions;

private:
    void updateRevert();
    DocumentFileController* m_files;
};

//! File > Open Recent: one entry per recent file ("&1 name  —  folder"), then "Clear list"; rebuilt when the
//! controller's list changes.
class RecentFilesMenu : public QObject {
    Q_OBJECT
public:
    RecentFilesMenu(DocumentFileController* files, QMenu* menu);
    [[nodiscard]] QMenu* menu() const { return m_menu; }

private:
    void rebuild(const QStringList& files);
    DocumentFileController* m_files;
    QMenu* m_menu;
};

} // namespace stewart::widgets
