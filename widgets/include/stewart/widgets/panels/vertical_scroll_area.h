#pragma once
//! A panel that scrolls vertically and is as wide as its content needs: the scroll area of every scrolled
//! dock and of the Dynamics dock's parameter rows. Its size hint's width is the content's minimum width
//! (followed as the content changes: rows rebuilt in other units, a longer verdict) plus the vertical scroll
//! bar, which the main window gives each dock area (so at 1280 × 720 no value box is cut at the right edge
//! or hidden behind a horizontal scroll bar). With Width::AtLeastContent that is also its minimum width (a
//! dock made narrow stops there); with Width::PrefersContent a window too small for every dock (under
//! 1280 px) may squeeze it, and it then scrolls horizontally rather than growing the window past the screen.
//! A dock made short scrolls.

#include <QScrollArea>

namespace stewart::widgets {

class VerticalScrollArea : public QScrollArea {
    Q_OBJECT
public:
    enum class Width { AtLeastContent, PrefersContent };

    //! Scroll `content` (which the area owns from now on).
    explicit VerticalScrollArea(QWidget* content, QWidget* parent = nullptr,
                                Width width = Width::AtLeastContent);
    //! The width the content needs, with the vertical scroll bar [px].
    [[nodiscard]] int contentWidth() const;

    [[nodiscard]] QSize minimumSizeHint() const override;
    [[nodiscard]] QSize sizeHint() const override;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    Width m_width;
};

} // namespace stewart::widgets
