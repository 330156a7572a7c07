#pragma once
//! Decimation of a plotted line for Qt Charts: a chart a thousand pixels wide cannot show 10 001 samples,
//! and building and drawing them blocks the GUI thread (docs/dynamics.md, "The GUI during a run").

#include <QList>
#include <QPointF>

namespace stewart::widgets {

//! Points of a plotted series [unitless]: about 2 per horizontal pixel of a wide chart.
inline constexpr qsizetype kMaxPlotPoints = 2000;

//! `points` (ordered by x) thinned to at most `max_points` (at least 4) by min/max per bucket, so every peak
//! stays visible: the first and the last point, then the interior points 1 … n − 2 split into
//! B = (max_points − 2) / 2 buckets by index, bucket b holding indices [1 + b·(n − 2)/B, 1 + (b + 1)·(n −
//! 2)/B) (integer division), of which the point of smallest y and the point of largest y (the first of
//! equals) are kept, in their order. `points` with at most `max_points` points are returned as they are.
[[nodiscard]] QList<QPointF> decimateMinMax(const QList<QPointF>& points,
                                            qsizetype max_points = kMaxPlotPoints);

} // namespace stewart::widgets
