#include "stewart/widgets/heatmap/colormap.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace stewart::widgets {

const std::array<ColourMapPoint, 17>& viridisControlPoints() {
    // Entries 16 k (and the last, 255) of the published viridis table, t = entry / 255.
    static const std::array<ColourMapPoint, 17> points{{
        {0.0 / 255.0, 0.2670, 0.0049, 0.3294},
        {16.0 / 255.0, 0.2823, 0.0950, 0.4173},
        {32.0 / 255.0, 0.2788, 0.1755, 0.4834},
        {48.0 / 255.0, 0.2590, 0.2515, 0.5247},
        {64.0 / 255.0, 0.2297, 0.3224, 0.5457},
        {80.0 / 255.0, 0.1994, 0.3876, 0.5546},
        {96.0 / 255.0, 0.1727, 0.4488, 0.5579},
        {112.0 / 255.0, 0.1490, 0.5081, 0.5573},
        {128.0 / 255.0, 0.1276, 0.5669, 0.5506},
        {144.0 / 255.0, 0.1206, 0.6258, 0.5335},
        {160.0 / 255.0, 0.1579, 0.6838, 0.5017},
        {176.0 / 255.0, 0.2461, 0.7389, 0.4520},
        {192.0 / 255.0, 0.3692, 0.7889, 0.3829},
        {208.0 / 255.0, 0.5160, 0.8312, 0.2943},
        {224.0 / 255.0, 0.6785, 0.8637, 0.1895},
        {240.0 / 255.0, 0.8456, 0.8873, 0.0997},
        {255.0 / 255.0, 0.9932, 0.9062, 0.1439},
    }};
    return points;
}

QColor viridisColour(double t) {
    const auto& points = viridisControlPoints();
    t = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
    const auto upper = std::upper_bound(points.begin() + 1, points.end() - 1, t,
                                        [](double v, const ColourMapPoint& p) { return v < p.t; });
    const ColourMapPoint& b = *upper;
    const ColourMapPoint& a = *(upper - 1);
    const double f = (t - a.t) / (b.t - a.t);
    auto mix = [f](double u, double v) { return u + (v - u) * f; };
    return QColor::fromRgbF(static_cast<float>(mix(a.red, b.red)), static_cast<float>(mix(a.green, b.green)),
                            static_cast<float>(mix(a.blue, b.blue)));
}

QRgb viridisRgb(double t) {
    constexpr int kEntries = 1024;
    static const std::vector<QRgb> table = [] {
        std::vector<QRgb> out(kEntries);
        for (int k = 0; k < kEntries; ++k)
            out[static_cast<size_t>(k)] = viridisColour(static_cast<double>(k) / (kEntries - 1)).rgb();
        return out;
    }();
    t = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
    return table[static_cast<size_t>(std::lround(t * (kEntries - 1)))];
}

} // namespace stewart::widgets
