#pragma once
//! File > Export: the assembled platform (STL, OBJ) and the plates' manufacturing sheets (SVG, DXF, PDF)
//! written from the GUI (docs/exports.md). The core makes the text; PDF is the sheet's SVG rendered by Qt at
//! 1:1.

#include "stewart/model/design.h"

#include <QByteArray>
#include <QString>

namespace stewart::widgets {

//! What an export writes.
enum class ExportWhat { Model, BaseSheet, PlatformSheet };

//! Write `what` of `design` at `pose` (the model; sheets are at home) to `path`, the format from its suffix:
//! .stl or .obj (in mm) for the model; .svg, .dxf or .pdf for a sheet. Atomic; replaces an existing file only
//! when `overwrite` (the save dialog has asked). Empty on success, else the message to show.
QString writeExport(ExportWhat what, const Design& design, const Pose& pose, const QString& path,
                    bool overwrite);

//! A PDF of one page the size of `svg` (its width and height in mm) with the SVG drawn at 1:1, or empty when
//! the SVG has no size in mm or does not render.
QByteArray svgToPdf(const QByteArray& svg);

} // namespace stewart::widgets
