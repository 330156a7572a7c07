#pragma once
//! The heat map's colour map: viridis (van der Walt and Smith, 2015; matplotlib's default), perceptually
//! uniform in CAM02-UCS, monotonic in lightness, readable in grey scale and by the common colour-vision
//! deficiencies. Defined here by 17 control points taken from the published 256-entry table
//! (entries 0, 16, ..., 240, 255, sRGB), interpolated linearly in sRGB.

#include <QColor>
#include <QRgb>

#include <array>

namespace stewart::widgets {

//! One control point of the colour map: position t ∈ [0, 1] and sRGB components in [0, 1].
struct ColourMapPoint {
    double t;
    double red;
    double green;
    double blue;
};

//! The viridis control points, t increasing from 0 to 1.
const std::array<ColourMapPoint, 17>& viridisControlPoints();

//! The colour at t ∈ [0, 1] (clamped; NaN gives the colour at 0). Exact interpolation of the control points.
QColor viridisColour(double t);

//! The same from a 1024-entry table built once: for painting many pixels.
QRgb viridisRgb(double t);

} // namespace stewart::widgets
