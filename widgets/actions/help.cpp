#include "stewart/widgets/actions/help.h"

#include "stewart/widgets/panels/screen_fit.h"

#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFile>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <algorithm>
#include <vector>

// The help resource lives in the static widgets library: register it explicitly (Q_INIT_RESOURCE must be
// called outside any namespace).
static void initHelpResource() {
    Q_INIT_RESOURCE(help);
}

namespace stewart::widgets {

namespace {

QWidget* showMarkdown(QWidget* parent, const QString& objectName, const QString& title,
                      const QString& markdown, QSize size) {
    if (parent != nullptr)
        if (auto* open = parent->findChild<QDialog*>(objectName, Qt::FindDirectChildrenOnly)) {
            open->raise();
            open->activateWindow();
            return open;
        }
    auto* dialog = new QDialog(parent);
    dialog->setObjectName(objectName);
    dialog->setWindowTitle(title);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    auto* layout = new QVBoxLayout(dialog);
    auto* text = new QTextBrowser(dialog);
    text->setObjectName(objectName + QStringLiteral("Text"));
    text->setOpenExternalLinks(true);
    text->setMarkdown(markdown);
    layout->addWidget(text);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
    QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
    layout->addWidget(buttons);
    fitToScreen(dialog, size);
    dialog->show();
    return dialog;
}

} // namespace

QString userGuideMarkdown() {
    static const bool registered = [] {
        initHelpResource();
        return true;
    }();
    (void)registered;
    QFile file(QStringLiteral(":/help/user-guide.md"));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(file.readAll());
}

QString keyboardShortcutsMarkdown(const QWidget* window) {
    struct Entry {
        QString keys;
        QString what;
    };
    std::vector<Entry> entries;
    if (window == nullptr)
        return {};
    for (const QAction* action : window->findChildren<QAction*>()) {
        if (action->shortcut().isEmpty())
            continue;
        QString what = action->text().remove(QLatin1Char('&')).remove(QStringLiteral("…"));
        if (!action->statusTip().isEmpty())
            what += QStringLiteral(" — ") + action->statusTip();
        entries.push_back({action->shortcut().toString(QKeySequence::NativeText), what});
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.what < b.what; });
    entries.erase(
        std::unique(entries.begin(), entries.end(),
                    [](const Entry& a, const Entry& b) { return a.keys == b.keys && a.what == b.what; }),
        entries.end());
    QString text = QObject::tr("# Keyboard shortcuts\n\n| Keys | Action |\n| --- | --- |\n");
    for (const Entry& e : entries)
        text += QStringLiteral("| %1 | %2 |\n").arg(e.keys, e.what);
    text +=
        QObject::tr("\nIn a panel: Tab moves between controls, the arrow keys step a slider or a spin box "
                    "by one step, Page Up / Page Down by a larger one; F2 or typing edits a joint cell. "
                    "Shift+F1 and then a click shows what a control does.\n");
    return text;
}

QWidget* showUserGuide(QWidget* parent) {
    QString text = userGuideMarkdown();
    if (text.isEmpty())
        text = QObject::tr("The user guide was not built into this program (docs/user-guide.md).");
    return showMarkdown(parent, QStringLiteral("userGuide"), QObject::tr("Stewart Designer — User guide"),
                        text, {760, 680});
}

QWidget* showKeyboardShortcuts(QWidget* parent) {
    return showMarkdown(
        parent, QStringLiteral("keyboardShortcuts"), QObject::tr("Stewart Designer — Keyboard shortcuts"),
        keyboardShortcutsMarkdown(parent != nullptr ? parent->window() : nullptr), {640, 520});
}

} // namespace stewart::widgets
