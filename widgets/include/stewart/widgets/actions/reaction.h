#pragma once
//! The menu actions of the main window, one small reaction class per action or per group of alike actions
//! (after ParaView's pqReaction): each owns its QAction(s) and its handler and is tested alone. The window
//! only puts the actions into menus and tool bars.

#include <QAction>
#include <QKeySequence>
#include <QString>

namespace stewart::widgets {

//! A QAction child of `parent` with its object name (tests and the shortcut list find it by it), shortcut and
//! status tip.
QAction* makeAction(QObject* parent, const QString& text, const QString& name, const QKeySequence& keys = {},
                    const QString& tip = {});

} // namespace stewart::widgets
