// The scene's colours and scales, which tests check without a renderer (platform_scene.h).
#include "platform_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stewart::widgets {

namespace {

// Viridis (matplotlib, CC0) sampled at 9 points; linear interpolation between them is within 1% of the map.
constexpr std::array<std::array<double, 3>, 9> kViridis{{
    {0.267004, 0.004874, 0.329415},
    {0.277018, 0.185228, 0.489898},
    {0.229739, 0.322361, 0.545706},
    {0.172719, 0.448791, 0.557885},
    {0.127568, 0.566949, 0.550556},
    {0.157851, 0.683765, 0.501686},
    {0.369214, 0.788888, 0.382914},
    {0.678489, 0.863742, 0.189503},
    {0.993248, 0.906157, 0.143936},
}};

} // namespace

std::array<double, 3> strokeColour(double stroke_fraction) {
    if (!std::isfinite(stroke_fraction)) {
        stroke_fraction = 0.0;
    }
    const double t = std::clamp(stroke_fraction, 0.0, 1.0) * static_cast<double>(kViridis.size() - 1);
    const auto i = std::min(static_cast<std::size_t>(t), kViridis.size() - 2);
    const double f = t - static_cast<double>(i);
    std::array<double, 3> c{};
    for (std::size_t k = 0; k < 3; ++k) {
        c[k] = (1.0 - f) * kViridis[i][k] + f * kViridis[i + 1][k];
    }
    return c;
}

std::array<double, 3> violationColour() {
    return {0.86, 0.06, 0.06};
}

double gridSpacing(double size) {
    if (!(size > 0.0) || !std::isfinite(size)) {
        return 1.0;
    }
    const double target = size / 3.0;
    const double decade = std::pow(10.0, std::floor(std::log10(target)));
    const double mantissa = target / decade;
    const double nice = mantissa < 1.5 ? 1.0 : mantissa < 3.5 ? 2.0 : mantissa < 7.5 ? 5.0 : 10.0;
    return nice * decade;
}

std::string formatLength(double length) {
    char text[64];
    const double a = std::abs(length);
    if (a >= 1.0) {
        std::snprintf(text, sizeof text, "%g m", length);
    } else if (a >= 1e-3) {
        std::snprintf(text, sizeof text, "%g mm", std::round(length * 1e6) / 1e3);
    } else {
        std::snprintf(text, sizeof text, "%g \xC2\xB5m", std::round(length * 1e9) / 1e3);
    }
    return text;
}

} // namespace stewart::widgets
