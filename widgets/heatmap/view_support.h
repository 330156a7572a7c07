#pragma once
// What the heat-map view's two sources (view.cpp: layout, texts, image; view_paint.cpp: painting) share:
// the layout's spacing [logical px], the plot's extent along an axis, the hatch of unreachable cells.

#include "stewart/workspace/map.h"

#include <QRgb>

#include <algorithm>
#include <cmath>
#include <utility>

namespace stewart::widgets::heatmap_view_detail {

using workspace::MapAxis;
using workspace::Reason;

constexpr double kGap = 8.0;
constexpr double kBarWidth = 16.0;
constexpr double kTickLength = 5.0;
constexpr double kSwatch = 13.0;

//! The plot's extent along an axis [SI]: from half a cell before the first value to half after the last.
inline std::pair<double, double> axisEdges(const MapAxis& axis) {
    if (axis.count <= 1) {
        const double half = std::max(1e-6, std::abs(axis.minimum) * 0.05);
        return {axis.minimum - half, axis.minimum + half};
    }
    const double step = (axis.maximum - axis.minimum) / (axis.count - 1);
    return {axis.minimum - 0.5 * step, axis.maximum + 0.5 * step};
}

//! The grey of a cell that is not reachable, one hatch per reason (device pixel coordinates, so the hatch
//! stays crisp whatever the cell size).
inline QRgb reasonPixel(Reason reason, int px, int py) {
    // Light greys, far from every viridis colour; each reason its own tone and hatch direction.
    const int rising = ((px + py) % 8 + 8) % 8;
    const int falling = ((px - py) % 8 + 8) % 8;
    switch (reason) {
    case workspace::kLegTooShort:
        return falling < 2 ? 0xFFA9A9A9 : 0xFFDCDCDC;
    case workspace::kLegTooLong:
        return rising < 2 ? 0xFFDADADA : 0xFFB2B2B2;
    case workspace::kJointAngle:
        return (rising < 2 || falling < 2) ? 0xFF9C9C9C : 0xFFD2D2D2;
    case workspace::kLegInterference:
        return (py % 6) < 2 ? 0xFF9C9C9C : 0xFFD6D6D6;
    case workspace::kSingular:
        return rising < 2 ? 0xFF8A8A8A : 0xFF474747;
    case workspace::kInvalidDesign:
        return (px % 8) < 2 ? 0xFFC2C2C2 : 0xFFEDEDED;
    default:
        return 0xFFD0D0D0;
    }
}

} // namespace stewart::widgets::heatmap_view_detail
