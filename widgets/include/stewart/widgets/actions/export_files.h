#pragma once
//! File > Export: the assembled platform (STL, OBJ) and the plates' manufacturing sheets (SVG, DXF, PDF)
//! written from the GUI (docs/exports.md). The core makes the text; PDF is the sheet's SVG rendered by Qt at
//! 1:1 (stewart/pdf/svg_pdf.h, which stewart-cli uses too).

#include "stewart/model/design.h"

#include <QString>

namespace stewart::widgets {

//! What an export writes.
enum class ExportWhat { Model, BaseSheet, PlatformSheet };

//! Write `what` of `design` at `pose` (the model; sheets are at home) to `path`, the format from its suffix:
//! .stl or .obj (in mm) for the model; .svg, .dxf or .pdf for a sheet. Atomic; replaces an existing file only
//! when `overwrite` (the save dialog has asked). Empty on success, else the message to show.
QString writeExport(ExportWhat what, const Design& design, const Pose& pose, const QString& path,
                    bool overwrite);

} // namespace stewart::widgets
