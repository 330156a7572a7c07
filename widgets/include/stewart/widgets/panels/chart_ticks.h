#pragma once
//! 1-2-5 ticks on Qt Charts value axes: the rule of support/ticks.h, which the report's plots and the heat
//! map use too, so every plot of the program ticks alike (the Dynamics dock's plots, the Optimise dialog's).

class QChart;
class QValueAxis;

namespace stewart::widgets {

//! Ticks of `axis` at the 1-2-5 values of its range, as many as `pixels` [logical px] of axis hold at
//! `spacing` [logical px] each (3..10, and at least two ticks), labelled with the step's decimals.
void setNiceTicks(QValueAxis* axis, double pixels, double spacing);

//! Nice ticks on every value axis of `chart` for its plot area as laid out now (80 px per tick along a
//! horizontal axis, 45 px along a vertical one: room for a label and a gap).
void tickValueAxes(QChart* chart);

//! Set the range of `axis`, one of `chart`'s, to [lo, hi] (in its values) and give the chart nice ticks for
//! it. Use this rather than QValueAxis::setRange on an axis that already has nice ticks: a range far larger
//! than the one the ticks were made for would otherwise be laid out with thousands of ticks at the old
//! interval first.
void setRangeWithNiceTicks(QChart* chart, QValueAxis* axis, double lo, double hi);

//! tickValueAxes now and whenever the chart's plot area changes: a resize, or an export drawn at its own
//! size.
void keepNiceTicks(QChart* chart);

} // namespace stewart::widgets
