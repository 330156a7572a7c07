#pragma once
//! Windows and dialogs that fit the screen they open on: a size a window would like (the main window's
//! 1500 × 950 px on first run, the Optimise dialog's 1000 × 760 px, the guide's) is shrunk to the screen's
//! available geometry (the screen less its panels) less the window frame, never below what the window's
//! layout needs (its minimumSizeHint). Used for every window the application opens; one rule, one place.

#include <QRect>
#include <QSize>

class QWidget;

namespace stewart::widgets {

//! What a window frame (title bar, borders) adds to a window's size before the window is shown and its
//! frame is known [logical px]: a typical title bar of ~30 px and borders of a few px.
inline constexpr QSize kFrameAllowance{8, 40};

//! The size for a window that would like `preferred` on a screen whose available geometry is `available`
//! [logical px]: each side at most the available one less `frame` (what its frame adds), at least
//! `minimum` (what its layout needs, which wins when the screen is smaller still).
[[nodiscard]] QSize fittedSize(QSize preferred, const QRect& available, QSize frame = kFrameAllowance,
                               QSize minimum = {});

//! Resize the top-level `window` to `preferred` fitted (fittedSize) to the available geometry of the screen
//! it is on (the primary screen before it is shown) [logical px]. A window not yet shown is also centred on
//! that screen (a dialog with a parent is placed by Qt, over its parent and on the screen). Returns the size.
QSize fitToScreen(QWidget* window, QSize preferred);

//! Whether `window`'s frame lies inside its screen's available geometry.
[[nodiscard]] bool fitsScreen(const QWidget* window);

} // namespace stewart::widgets
