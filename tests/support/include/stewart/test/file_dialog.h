#pragma once
//! Answering a real save dialog as a user would (the interactive exports open QFileDialog, not the
//! prompter): pick a filter in its list, type a name, press Save. Needs Qt's own dialog, not a native one:
//! call useQtDialogs() first. A message box that follows (an export refused) is closed and recorded, so a
//! test fails on it instead of blocking.

#include <QApplication>
#include <QComboBox>
#include <QFileDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QStringList>
#include <QTimer>

#include <memory>

namespace stewart::widgets::testing {

//! What answerNextFileDialog saw.
struct DialogAnswer {
    bool answered = false; //!< a file dialog opened and was answered
    QStringList filters;   //!< the dialog's filters
    QStringList messages;  //!< the texts of message boxes closed after it
};

inline void useQtDialogs() {
    QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
}

//! Answer the next file dialog: choose the first filter whose text contains `filter` (as a click in the list
//! does, so the dialog hears of it), type `name` (a path) and accept; then, for `watchMs`, close every
//! message box that opens. Polls every 10 ms.
inline std::shared_ptr<DialogAnswer> answerNextFileDialog(const QString& name, const QString& filter,
                                                          int watchMs = 3000) {
    auto answer = std::make_shared<DialogAnswer>();
    auto* timer = new QTimer(qApp);
    auto ticks = std::make_shared<int>(0);
    QObject::connect(timer, &QTimer::timeout, timer, [=] {
        QWidget* modal = QApplication::activeModalWidget();
        if (!answer->answered) {
            auto* dialog = qobject_cast<QFileDialog*>(modal);
            if (dialog == nullptr)
                return;
            answer->filters = dialog->nameFilters();
            if (auto* combo = dialog->findChild<QComboBox*>(QStringLiteral("fileTypeCombo")))
                for (int i = 0; i < combo->count(); ++i)
                    if (combo->itemText(i).contains(filter)) {
                        combo->setCurrentIndex(i);
                        emit combo->activated(i);
                        emit combo->textActivated(combo->itemText(i));
                        break;
                    }
            if (auto* edit = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit")))
                edit->setText(name);
            answer->answered = true;
            static_cast<QDialog*>(dialog)->accept(); // public in QDialog, QFileDialog::accept runs
            return;
        }
        if (qobject_cast<QFileDialog*>(modal) != nullptr)
            *ticks = watchMs; // the next dialog: what follows it is not this answer's
        else if (auto* box = qobject_cast<QMessageBox*>(modal)) {
            answer->messages << box->text() + QLatin1Char('\n') + box->informativeText();
            box->reject();
        }
        if (++*ticks * 10 > watchMs) {
            timer->stop();
            timer->deleteLater();
        }
    });
    timer->start(10);
    return answer;
}

} // namespace stewart::widgets::testing
