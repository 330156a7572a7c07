#pragma once
//! A panel that scrolls vertically and is never narrower than its content: the scroll area of every scrolled
//! dock and of the Dynamics dock's parameter rows. Its minimum width is the content's (its minimumSizeHint,
//! followed as the content changes: rows rebuilt in other units, a longer verdict) plus the vertical scroll
//! bar, so a dock made narrow stops there and no value box is cut at the right edge or hidden behind a
//! horizontal scroll bar; a dock made short scrolls.

#include <QScrollArea>

namespace stewart::widgets {

class VerticalScrollArea : public QScrollArea {
    Q_OBJECT
public:
    //! Scroll `content` (which the area owns from now on).
    explicit VerticalScrollArea(QWidget* content, QWidget* parent = nullptr);

    [[nodiscard]] QSize minimumSizeHint() const override;
    [[nodiscard]] QSize sizeHint() const override;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
};

} // namespace stewart::widgets
