#pragma once
//! The design report (core: stewart/report/document.h) as PDF through Qt: QPdfWriter and QPainter draw the
//! same figure model as the HTML's SVG, as vector paths, with the text as real (extractable) text. A4
//! portrait, 1 unit = 1 pt. Needs only Qt Gui, so stewart-cli can write PDF without Qt Widgets.
#include "stewart/report/document.h"
#include "stewart/support/problems.h"

#include <string>

namespace stewart::report {

//! The PDF bytes of `report`. Uses the running QGuiApplication, or creates one on Qt's offscreen platform
//! for the call when there is no application (stewart-cli: no X server needed). A problem when the running
//! application is a QCoreApplication (fonts need Qt Gui).
Result<std::string> renderPdf(const Report& report);

} // namespace stewart::report
