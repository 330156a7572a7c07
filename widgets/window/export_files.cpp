#include "stewart/widgets/export_files.h"

#include "stewart/io/design_file.h"
#include "stewart/io/plate_sheet.h"
#include "stewart/io/platform_mesh.h"

#include <QBuffer>
#include <QFileInfo>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QRegularExpression>
#include <QSvgRenderer>

namespace stewart::widgets {

QByteArray svgToPdf(const QByteArray& svg) {
    static const QRegularExpression size(
        QStringLiteral(R"(<svg[^>]*\swidth="([0-9.]+)mm"\s+height="([0-9.]+)mm")"));
    const auto m = size.match(QString::fromUtf8(svg));
    QSvgRenderer renderer(svg);
    if (!m.hasMatch() || !renderer.isValid())
        return {};
    const QSizeF mm(m.captured(1).toDouble(), m.captured(2).toDouble());
    QByteArray pdf;
    QBuffer buffer(&pdf);
    buffer.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&buffer);
        writer.setResolution(1200);
        writer.setPageSize(QPageSize(mm, QPageSize::Millimeter, QString(), QPageSize::ExactMatch));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter);
        writer.setTitle(QStringLiteral("Stewart Designer plate sheet"));
        QPainter painter(&writer);
        // The page is the SVG's size: its whole viewBox onto the whole page is 1:1.
        renderer.render(&painter, QRectF(0, 0, writer.width(), writer.height()));
    }
    return pdf;
}

QString writeExport(ExportWhat what, const Design& design, const Pose& pose, const QString& path,
                    bool overwrite) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    std::string text;
    if (what == ExportWhat::Model) {
        const auto mesh = platformMesh(design, pose);
        if (!mesh.ok())
            return QString::fromStdString(formatProblem(mesh.problems.front()));
        if (suffix == QLatin1String("stl"))
            text = meshToStl(*mesh.value, LengthUnit::Millimetre, design.name);
        else if (suffix == QLatin1String("obj"))
            text = meshToObj(*mesh.value, LengthUnit::Millimetre, design.name);
        else
            return QObject::tr("%1: the 3D model is written as .stl or .obj").arg(path);
    } else {
        const PlateSheet sheet =
            plateSheet(design, what == ExportWhat::BaseSheet ? PlateSide::Base : PlateSide::Platform);
        if (suffix == QLatin1String("svg")) {
            text = plateSheetSvg(sheet);
        } else if (suffix == QLatin1String("dxf")) {
            text = plateSheetDxf(sheet);
        } else if (suffix == QLatin1String("pdf")) {
            const QByteArray pdf = svgToPdf(QByteArray::fromStdString(plateSheetSvg(sheet)));
            if (pdf.isEmpty())
                return QObject::tr("%1: the sheet could not be rendered as PDF").arg(path);
            text = pdf.toStdString();
        } else {
            return QObject::tr("%1: a plate sheet is written as .svg, .dxf or .pdf").arg(path);
        }
    }
    const Problems problems = writeFileAtomically(path.toStdString(), text, overwrite);
    return problems.empty() ? QString() : QString::fromStdString(formatProblem(problems.front()));
}

} // namespace stewart::widgets
