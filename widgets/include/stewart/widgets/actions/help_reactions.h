#pragma once
//! Help menu reactions: the user guide, the keyboard shortcuts, What's This and About.

#include "stewart/widgets/actions/reaction.h"

#include <QObject>

#include <vector>

class QWidget;

namespace stewart::widgets {

class HelpReactions : public QObject {
    Q_OBJECT
public:
    //! Windows and boxes open over `window`.
    explicit HelpReactions(QWidget* window);
    //! User guide, Keyboard shortcuts, What's This; a separator goes before about().
    [[nodiscard]] const std::vector<QAction*>& actions() const { return m_actions; }
    [[nodiscard]] QAction* about() const { return m_about; }

private:
    std::vector<QAction*> m_actions;
    QAction* m_about = nullptr;
};

} // namespace stewart::widgets
