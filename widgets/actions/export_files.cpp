#include "stewart/widgets/actions/export_files.h"

#include "stewart/io/design_file.h"
#include "stewart/io/plate_sheet.h"
#include "stewart/io/platform_mesh.h"
#include "stewart/pdf/svg_pdf.h"

#include <QFileInfo>

namespace stewart::widgets {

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
            auto pdf = report::plateSheetPdf(sheet);
            if (!pdf.ok())
                return QObject::tr("%1: the sheet could not be rendered as PDF: %2")
                    .arg(path, QString::fromStdString(formatProblem(pdf.problems.front())));
            text = std::move(*pdf.value);
        } else {
            return QObject::tr("%1: a plate sheet is written as .svg, .dxf or .pdf").arg(path);
        }
    }
    const Problems problems = writeFileAtomically(path.toStdString(), text, overwrite);
    return problems.empty() ? QString() : QString::fromStdString(formatProblem(problems.front()));
}

} // namespace stewart::widgets
