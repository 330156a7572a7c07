#pragma once
//! Help: the user guide (docs/user-guide.md, built into the program as a resource, so it ships with every
//! binary) and the list of keyboard shortcuts, generated from the window's actions so it never goes stale.
//! Both open as non-modal windows (tests find them by object name and close them).

#include <QString>

class QWidget;

namespace stewart::widgets {

//! The user guide's Markdown text (empty if the resource is missing).
QString userGuideMarkdown();

//! Every action under `window` that has a shortcut, as rows "Shortcut — what it does", sorted by menu text.
QString keyboardShortcutsMarkdown(const QWidget* window);

//! Open the user guide in a window of its own (object name "userGuide"); returns it.
QWidget* showUserGuide(QWidget* parent);

//! Open the keyboard shortcuts list (object name "keyboardShortcuts"); returns it.
QWidget* showKeyboardShortcuts(QWidget* parent);

} // namespace stewart::widgets
