#pragma once
//! The mouse wheel scrolls a panel; it does not edit the value under the cursor on the way.
//!
//! In a scrolled panel (a QAbstractScrollArea: the docks' scroll areas, a table) a slider, spin box or combo
//! box takes the wheel only when it has the keyboard focus (a click or Tab gives it). An unfocused one passes
//! the wheel to the nearest scroll area around it, which scrolls. Those widgets get Qt::StrongFocus (Qt's
//! default Qt::WheelFocus would let the first notch focus them and the next ones edit). A widget in no scroll
//! area keeps Qt's behaviour. This is the usual Qt remedy, written once: install it on a window and every
//! such widget in it, now or later (rebuilt rows, floating docks, dialogs parented to it), follows it.

#include <QObject>

class QWidget;

namespace stewart::widgets {

class WheelGuard : public QObject {
    Q_OBJECT
public:
    //! Guard every slider, spin box and combo box that is or will be a descendant of `root` (across
    //! floating docks and child dialogs). Once per window; a second call for the same root does nothing.
    static void install(QWidget* root);
    //! Whether `widget` edits a value on the wheel (a slider other than a scroll bar, a spin box, a combo
    //! box): the kind the guard holds back.
    [[nodiscard]] static bool isValueWidget(const QWidget* widget);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    explicit WheelGuard(QWidget* root);
    [[nodiscard]] bool guards(const QWidget* widget) const;

    QWidget* m_root;
};

} // namespace stewart::widgets
