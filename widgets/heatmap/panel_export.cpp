// The heat-map panel's exports: the map as PNG and SVG (a view of its own at the export size) and CSV (the
// controller's), and the dialogs that ask for them.
#include "stewart/io/design_file.h"
#include "stewart/widgets/document/save_file_name.h"
#include "stewart/widgets/heatmap/panel.h"
#include "stewart/widgets/heatmap/view.h"
#include "stewart/widgets/panels/png_export.h"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QPainter>
#include <QSvgGenerator>

#include <filesystem>
#include <string>

namespace stewart::widgets {

namespace {

//! A view of its own for an export of `size` [logical px] over `shown`'s controller, font and palette, laid
//! out at `size` / exportDrawScale(size): the layout (and so the titles, which elide only when the view is
//! too narrow) follows the export's size, not the dock's width.
void prepareExportView(HeatmapView& view, const HeatmapView& shown, QSize size) {
    view.setAttribute(Qt::WA_DontShowOnScreen);
    view.setFont(shown.font());
    view.setPalette(shown.palette());
    view.setUnitSystem(shown.unitSystem());
    view.resize((QSizeF(size) / exportDrawScale(size)).toSize());
}

} // namespace

QImage HeatmapPanel::renderImage(QSize size, double scale) const {
    if (size.isEmpty() && scale == 1.0) {
        QImage grabbed = m_view->grab().toImage();
        setPngScaleResolution(grabbed, grabbed.devicePixelRatio());
        return grabbed;
    }
    if (size.isEmpty())
        size = m_view->size();
    HeatmapView view(m_controller);
    prepareExportView(view, *m_view, size);
    QImage image = pngExportImage(PngExportChoice{.size = size, .scale = scale}, Qt::transparent);
    image.setDevicePixelRatio(scale * exportDrawScale(size)); // the layout drawn to fill the image
    view.render(&image);
    image.setDevicePixelRatio(scale);
    return image;
}

Problems HeatmapPanel::exportSvg(const QString& path, bool overwrite, QSize size) const {
    if (size.isEmpty())
        size = kExportSize;
    if (size.width() > 16384 || size.height() > 16384)
        return {Problem{"", path.toStdString(),
                        "size must be at most 16384 px a side, got " + std::to_string(size.width()) + " x " +
                            std::to_string(size.height())}};
    HeatmapView view(m_controller);
    prepareExportView(view, *m_view, size);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setResolution(96);
    svg.setTitle(view.titleText());
    svg.setDescription(tr("Stewart Designer workspace map"));
    QPainter painter;
    if (!painter.begin(&svg))
        return {Problem{"", path.toStdString(), "could not draw the map as SVG"}};
    painter.scale(exportDrawScale(size), exportDrawScale(size)); // the layout drawn to fill the drawing
    view.render(&painter);
    painter.end();
    return writeFileAtomically(std::filesystem::path(QFile::encodeName(path).toStdString()),
                               std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())),
                               overwrite);
}

Problems HeatmapPanel::exportPng(const QString& path, bool overwrite, QSize size, double scale) const {
    if (!(scale > 0.0 && scale <= 8.0))
        return {Problem{"", path.toStdString(), "scale must be in (0, 8], got " + std::to_string(scale)}};
    if (!size.isEmpty() && (size.width() > 16384 || size.height() > 16384))
        return {Problem{"", path.toStdString(),
                        "size must be at most 16384 px a side, got " + std::to_string(size.width()) + " x " +
                            std::to_string(size.height())}};
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!renderImage(size, scale).save(&buffer, "PNG"))
        return {Problem{"", path.toStdString(), "could not encode the map as PNG"}};
    return writeFileAtomically(std::filesystem::path(QFile::encodeName(path).toStdString()),
                               std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())),
                               overwrite);
}

Problems HeatmapPanel::exportCsv(const QString& path, bool overwrite) const {
    return m_controller->exportCsv(path, overwrite);
}

QString HeatmapPanel::suggestedFileName(const QString& suffix) const {
    const HeatmapSettings& s = m_controller->settings();
    QString base = m_document->filePath().isEmpty() ? QDir::homePath() + QStringLiteral("/map")
                                                    : m_document->filePath().section(QLatin1Char('.'), 0, 0);
    if (base.endsWith(QStringLiteral(".stewart")))
        base.chop(8);
    return QStringLiteral("%1-%2-%3-%4.%5")
        .arg(base, toQString(workspace::metricName(s.metric)), toQString(s.x.name()), toQString(s.y.name()),
             suffix);
}

void HeatmapPanel::exportPngInteractively() {
    // Size and resolution first, then where.
    const auto choice =
        askPngExport(this, tr("Export the map as PNG"), PngExportChoice{.size = kExportSize, .scale = 1.0});
    if (!choice)
        return;
    const QString path = askSaveFileName(this, tr("Export the map as PNG"),
                                         suggestedFileName(QStringLiteral("png")), tr("PNG images (*.png)"));
    if (path.isEmpty())
        return;
    if (const Problems p = exportPng(path, true, choice->size, choice->scale); !p.empty())
        report(p, tr("PNG export failed"));
}

void HeatmapPanel::exportCsvInteractively() {
    const QString path = askSaveFileName(this, tr("Export the map as CSV"),
                                         suggestedFileName(QStringLiteral("csv")), tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    if (const Problems p = exportCsv(path); !p.empty())
        report(p, tr("CSV export failed"));
}

void HeatmapPanel::exportSvgInteractively() {
    const QString path =
        askSaveFileName(this, tr("Export the map as SVG"), suggestedFileName(QStringLiteral("svg")),
                        tr("SVG drawings (*.svg)"));
    if (path.isEmpty())
        return;
    if (const Problems p = exportSvg(path); !p.empty())
        report(p, tr("SVG export failed"));
}

} // namespace stewart::widgets
