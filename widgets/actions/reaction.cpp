#include "stewart/widgets/actions/reaction.h"

namespace stewart::widgets {

QAction* makeAction(QObject* parent, const QString& text, const QString& name, const QKeySequence& keys,
                    const QString& tip) {
    auto* action = new QAction(text, parent);
    action->setObjectName(name);
    action->setShortcut(keys);
    action->setStatusTip(tip);
    return action;
}

} // namespace stewart::widgets
