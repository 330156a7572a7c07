#pragma once
//! Helpers shared by the render tests: designs and states from the core, image comparison against
//! baselines (docs/rendering.md), pixel sampling.

#include "stewart/kinematics/limits.h"
#include "stewart/model/design.h"
#include "stewart/widgets/render/platform_view.h"

#include <QColor>
#include <QDir>
#include <QImage>
#include <QString>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <vector>

namespace stewart::render_test {

//! The legs of `design` at `pose` and which of them violate a limit.
struct State {
    LegState legs;
    std::array<bool, 6> violated{};
};

inline State stateAt(const Design& design, const Pose& pose) {
    State s;
    inverseKinematics(design, pose, s.legs);
    std::vector<Violation> violations;
    collectViolations(design, s.legs, violations);
    for (const auto& v : violations) {
        s.violated[static_cast<std::size_t>(v.leg - 1)] = true;
        if (v.other_leg > 0)
            s.violated[static_cast<std::size_t>(v.other_leg - 1)] = true;
    }
    return s;
}

//! Largest per-channel difference between two pixels.
inline int pixelDifference(QRgb a, QRgb b) {
    return std::max(
        {std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))});
}

struct ImageDifference {
    double mean = 0.0;          //!< mean of the per-pixel largest channel difference [0..255]
    double fraction_over = 0.0; //!< fraction of pixels whose difference exceeds the tolerance
    QImage diff;                //!< per-pixel difference, amplified, for humans
};

//! Compare two images of equal size; `tolerance` is the per-channel difference still counted as equal.
inline ImageDifference compareImages(const QImage& a_in, const QImage& b_in, int tolerance) {
    const QImage a = a_in.convertToFormat(QImage::Format_RGB32);
    const QImage b = b_in.convertToFormat(QImage::Format_RGB32);
    ImageDifference d;
    d.diff = QImage(a.size(), QImage::Format_RGB32);
    long long sum = 0;
    long long over = 0;
    for (int y = 0; y < a.height(); ++y) {
        const auto* ra = reinterpret_cast<const QRgb*>(a.constScanLine(y));
        const auto* rb = reinterpret_cast<const QRgb*>(b.constScanLine(y));
        auto* rd = reinterpret_cast<QRgb*>(d.diff.scanLine(y));
        for (int x = 0; x < a.width(); ++x) {
            const int diff = pixelDifference(ra[x], rb[x]);
            sum += diff;
            over += diff > tolerance ? 1 : 0;
            const int shown = std::min(255, diff * 4);
            rd[x] = qRgb(shown, shown, shown);
        }
    }
    const double n = static_cast<double>(a.width()) * a.height();
    d.mean = n > 0 ? static_cast<double>(sum) / n : 0.0;
    d.fraction_over = n > 0 ? static_cast<double>(over) / n : 0.0;
    return d;
}

//! Where test images go: <build>/tests/render/output.
inline QString outputDirectory() {
    const QString dir = QStringLiteral(STEWART_BINARY_DIR "/tests/render/output");
    QDir().mkpath(dir);
    return dir;
}

inline QString baselinePath(const QString& name) {
    return QStringLiteral(STEWART_SOURCE_DIR "/tests/render/baselines/%1.png").arg(name);
}

//! Thresholds of a baseline comparison: a pixel differs when a channel differs by more than `tolerance`;
//! the image matches when at most `max_fraction` of the pixels differ and the mean difference is at most
//! `max_mean` (0..255).
struct BaselineThreshold {
    int tolerance = 24;
    double max_fraction = 0.005;
    double max_mean = 1.5;
};

//! QVERIFY-style check of `image` against tests/render/baselines/<name>.png. A missing baseline writes the
//! image to the output directory and fails (adopt it by copying, see docs/rendering.md); a mismatch writes
//! the image and an amplified difference image next to it.
inline bool matchesBaseline(const QImage& image, const QString& name, const BaselineThreshold& threshold,
                            QString& message) {
    const QString actual_path = outputDirectory() + "/" + name + ".png";
    image.save(actual_path);
    const QImage baseline(baselinePath(name));
    if (baseline.isNull()) {
        message = QStringLiteral("missing baseline %1; wrote %2 — look at it, then copy it there to adopt it")
                      .arg(baselinePath(name), actual_path);
        return false;
    }
    if (baseline.size() != image.size()) {
        message = QStringLiteral("baseline %1 is %2x%3, image %4 is %5x%6")
                      .arg(baselinePath(name))
                      .arg(baseline.width())
                      .arg(baseline.height())
                      .arg(actual_path)
                      .arg(image.width())
                      .arg(image.height());
        return false;
    }
    const ImageDifference d = compareImages(image, baseline, threshold.tolerance);
    if (d.fraction_over > threshold.max_fraction || d.mean > threshold.max_mean) {
        const QString diff_path = outputDirectory() + "/" + name + ".diff.png";
        d.diff.save(diff_path);
        message = QStringLiteral("%1 differs from %2: %3 % of pixels over tolerance %4 (max %5 %), mean %6 "
                                 "(max %7); difference image %8")
                      .arg(actual_path, baselinePath(name))
                      .arg(100.0 * d.fraction_over, 0, 'f', 3)
                      .arg(threshold.tolerance)
                      .arg(100.0 * threshold.max_fraction, 0, 'f', 3)
                      .arg(d.mean, 0, 'f', 3)
                      .arg(threshold.max_mean, 0, 'f', 3)
                      .arg(diff_path);
        return false;
    }
    return true;
}

//! Median colour of the (2r+1)² pixels around `p` (robust against edges and specular highlights).
inline QColor medianColour(const QImage& image, QPointF p, int r = 2) {
    std::vector<int> reds, greens, blues;
    const int cx = static_cast<int>(std::lround(p.x()));
    const int cy = static_cast<int>(std::lround(p.y()));
    for (int y = cy - r; y <= cy + r; ++y) {
        for (int x = cx - r; x <= cx + r; ++x) {
            if (x < 0 || y < 0 || x >= image.width() || y >= image.height()) {
                continue;
            }
            const QRgb c = image.pixel(x, y);
            reds.push_back(qRed(c));
            greens.push_back(qGreen(c));
            blues.push_back(qBlue(c));
        }
    }
    if (reds.empty()) {
        return {};
    }
    const auto median = [](std::vector<int>& v) {
        std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
        return v[v.size() / 2];
    };
    return QColor(median(reds), median(greens), median(blues));
}

//! Clearly red: red dominates green and blue by a wide margin (the stroke colour map never does).
inline bool isRed(const QColor& c) {
    return c.red() > 60 && c.green() < c.red() * 0.45 && c.blue() < c.red() * 0.45;
}

inline QString describe(const QColor& c) {
    return QStringLiteral("rgb(%1, %2, %3)").arg(c.red()).arg(c.green()).arg(c.blue());
}

//! Midpoint of leg i (0-based) in B [m].
inline Vector3 legMidpoint(const Design& design, const LegState& legs, int i) {
    return 0.5 * (design.base_joints.col(i) + legs.platform_joints_in_base.col(i));
}

} // namespace stewart::render_test
