#pragma once
//! The size and resolution of an exported PNG, chosen the same way for every plot and map (the heat map, the
//! Dynamics dock's plots): a layout size in logical pixels (text and lines are laid out at it) and a scale,
//! pixels per logical pixel — 1× for the screen, 2× and 3× for print. A logical pixel is 1/96 in, so the
//! PNG's resolution metadata (pHYs) is 96 × scale dpi and the image prints at the layout's size.

#include <QComboBox>
#include <QSize>

#include <optional>

class QImage;
class QWidget;

namespace stewart::widgets {

//! Dots per inch of one logical pixel [1/in].
inline constexpr double kLogicalDpi = 96.0;

//! The choice of scale: "1× (screen)", "2× (print, 192 dpi)", "3× (print, 288 dpi)".
class PngScaleBox : public QComboBox {
    Q_OBJECT
public:
    explicit PngScaleBox(QWidget* parent = nullptr);
    //! Pixels per logical pixel of the chosen entry.
    [[nodiscard]] double scale() const;
    //! Choose the entry of `scale` (the nearest one).
    void setScale(double scale);
};

//! What a PNG export writes.
struct PngExportChoice {
    QSize size;         //!< layout size [logical px]
    double scale = 1.0; //!< pixels per logical pixel
    //! The PNG's size [px]: size × scale.
    [[nodiscard]] QSize pixelSize() const;
};

//! Ask for width, height and resolution (a modal dialog titled `title`, starting at `initial`); nothing when
//! cancelled. Tests call the panels' export functions with a choice instead.
std::optional<PngExportChoice> askPngExport(QWidget* parent, const QString& title,
                                            const PngExportChoice& initial);

//! An image of `choice.pixelSize()` pixels, device pixel ratio `choice.scale` (paint on it in logical
//! pixels), resolution 96 × scale dpi, filled with `fill`.
QImage pngExportImage(const PngExportChoice& choice, const QColor& fill);

//! How much larger than its layout an exported figure of `size` [logical px] is drawn, so that its text,
//! lines and gaps read as they do on screen: the figure is laid out at `size` / f and drawn f times larger,
//! f = max(1, min(w / 800, h / 600)) [unitless] (a 1600 × 1200 export: 2, so 12 px text is 24 px).
double exportDrawScale(QSize size);

//! Give `image` the resolution of `scale`: 96 × scale dpi in both directions (written as the PNG's pHYs).
void setPngScaleResolution(QImage& image, double scale);

} // namespace stewart::widgets
