#include "stewart/widgets/dynamics/plot_decimation.h"

#include <algorithm>

namespace stewart::widgets {

QList<QPointF> decimateMinMax(const QList<QPointF>& points, qsizetype max_points) {
    max_points = std::max<qsizetype>(max_points, 4);
    const qsizetype n = points.size();
    if (n <= max_points)
        return points;
    const qsizetype buckets = (max_points - 2) / 2, interior = n - 2;
    QList<QPointF> out;
    out.reserve(2 * buckets + 2);
    out.append(points.front());
    for (qsizetype b = 0; b < buckets; ++b) {
        const qsizetype begin = 1 + b * interior / buckets, end = 1 + (b + 1) * interior / buckets;
        qsizetype low = begin, high = begin;
        for (qsizetype i = begin + 1; i < end; ++i) {
            if (points[i].y() < points[low].y())
                low = i;
            if (points[i].y() > points[high].y())
                high = i;
        }
        out.append(points[std::min(low, high)]);
        if (low != high)
            out.append(points[std::max(low, high)]);
    }
    out.append(points.back());
    return out;
}

} // namespace stewart::widgets
