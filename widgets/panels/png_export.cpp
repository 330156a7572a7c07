#include "stewart/widgets/panels/png_export.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QImage>
#include <QSpinBox>

#include <algorithm>
#include <cmath>

namespace stewart::widgets {

PngScaleBox::PngScaleBox(QWidget* parent) : QComboBox(parent) {
    addItem(tr("1× (screen)"), 1.0);
    addItem(tr("2× (print, 192 dpi)"), 2.0);
    addItem(tr("3× (print, 288 dpi)"), 3.0);
    setToolTip(tr("Pixels per logical pixel: the same layout with sharper text and lines."));
}

double PngScaleBox::scale() const {
    return currentData().toDouble();
}

void PngScaleBox::setScale(double scale) {
    int best = 0;
    for (int i = 1; i < count(); ++i)
        if (std::abs(itemData(i).toDouble() - scale) < std::abs(itemData(best).toDouble() - scale))
            best = i;
    setCurrentIndex(best);
}

QSize PngExportChoice::pixelSize() const {
    return (QSizeF(size) * scale).toSize();
}

std::optional<PngExportChoice> askPngExport(QWidget* parent, const QString& title,
                                            const PngExportChoice& initial) {
    QDialog ask(parent);
    ask.setWindowTitle(title);
    auto* form = new QFormLayout(&ask);
    auto* width = new QSpinBox(&ask);
    auto* height = new QSpinBox(&ask);
    for (QSpinBox* box : {width, height}) {
        box->setRange(200, 8000);
        box->setSuffix(QObject::tr(" px"));
    }
    width->setValue(initial.size.width());
    height->setValue(initial.size.height());
    width->setToolTip(QObject::tr("Width of the image's layout in logical pixels (titles wrap to it)."));
    auto* scale = new PngScaleBox(&ask);
    scale->setScale(initial.scale);
    form->addRow(QObject::tr("Width"), width);
    form->addRow(QObject::tr("Height"), height);
    form->addRow(QObject::tr("Resolution"), scale);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &ask);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &ask, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &ask, &QDialog::reject);
    form->addRow(buttons);
    if (ask.exec() != QDialog::Accepted)
        return std::nullopt;
    return PngExportChoice{.size = QSize(width->value(), height->value()), .scale = scale->scale()};
}

double exportDrawScale(QSize size) {
    // The layout of a figure that reads as the dock's do [logical px].
    constexpr double kReadableWidth = 800.0, kReadableHeight = 600.0;
    return std::max(1.0, std::min(size.width() / kReadableWidth, size.height() / kReadableHeight));
}

void setPngScaleResolution(QImage& image, double scale) {
    const int dots_per_metre = static_cast<int>(std::lround(kLogicalDpi * scale / 0.0254));
    image.setDotsPerMeterX(dots_per_metre);
    image.setDotsPerMeterY(dots_per_metre);
}

QImage pngExportImage(const PngExportChoice& choice, const QColor& fill) {
    QImage image(choice.pixelSize(), QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(choice.scale);
    setPngScaleResolution(image, choice.scale);
    image.fill(fill);
    return image;
}

} // namespace stewart::widgets
