#pragma once
//! An SVG drawing with its size in millimetres (the plate sheets of stewart/io/plate_sheet.h) as a one-page
//! PDF of exactly that size, no margins, at 1:1 onto QPdfWriter: the graphics by QSvgRenderer (vector paths),
//! the `<text>` elements by QPainter::drawText, as real text that pdftotext reads back (QtSvg draws text as
//! outlines). Qt Gui and Qt Svg only, so stewart-cli (`export --sheet ... --pdf`) and the GUI's File > Export
//! write the same document.
#include "stewart/io/plate_sheet.h"
#include "stewart/support/problems.h"

#include <string>

namespace stewart::report {

//! The PDF of `svg`, whose root element gives `width="..mm" height="..mm"`; the page is that size [mm] and
//! its title `title`. A problem when the SVG has no size in mm or Qt cannot read it. Uses the running
//! QGuiApplication, or one on Qt's offscreen platform for the call (as renderPdf does).
Result<std::string> svgToPdf(const std::string& svg, const std::string& title);

//! The plate sheet as PDF: its SVG (plateSheetSvg) at 1:1, titled plateSheetTitle. What File > Export and
//! `stewart-cli export --sheet SIDE --pdf` write.
Result<std::string> plateSheetPdf(const PlateSheet& sheet);

} // namespace stewart::report
