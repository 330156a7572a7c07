#pragma once
//! The report as one self-contained HTML file: inline CSS, figures as inline SVG, the 3D view as a data: URI;
//! no external resource. UTF-8.
#include "stewart/report/document.h"

#include <string>

namespace stewart::report {

//! The whole HTML document of `report`.
std::string renderHtml(const Report& report);

//! One figure as an `<svg>` element (width and height in pt).
std::string figureToSvg(const Figure& figure);

} // namespace stewart::report
