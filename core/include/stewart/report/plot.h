#pragma once
//! Figures the sections share: a line plot with axes and ticks (linear or logarithmic x), and a heat map
//! with its colour bar. Both are vector drawings in the report model (document.h).
#include "stewart/report/document.h"

#include <string>
#include <vector>

namespace stewart::report {

struct PlotSeries {
    std::string label{};
    std::vector<double> x{}; //!< in the axis unit
    std::vector<double> y{}; //!< in the axis unit; non-finite points break the line
    Colour colour{};
};

struct LinePlot {
    std::string x_label{}; //!< with its unit: "frequency [Hz]"
    std::string y_label{};
    bool log_x = false;
    std::vector<PlotSeries> series{};
    //! Horizontal and vertical marker lines (a requirement), dashed, in the axis units.
    std::vector<double> y_markers{};
    std::vector<double> x_markers{};
};

//! A line plot of `plot` in a figure of `width` × `height` [pt], with a legend.
Figure linePlotFigure(const LinePlot& plot, double width, double height, std::string caption);

struct HeatMap {
    int columns = 0;
    int rows = 0;
    std::vector<double> values{}; //!< row-major, row 0 at the bottom; NaN = no value (drawn grey)
    double x_minimum = 0.0;       //!< in the axis unit
    double x_maximum = 1.0;
    double y_minimum = 0.0;
    double y_maximum = 1.0;
    std::string x_label{}; //!< with its unit
    std::string y_label{};
    std::string value_label{}; //!< the colour bar's, with its unit
};

//! The heat map (viridis-like colours from the smallest to the largest finite value) with a colour bar.
Figure heatMapFigure(const HeatMap& map, double width, double height, std::string caption);

//! The colour of `t` ∈ [0, 1] on the heat maps' scale.
Colour heatColour(double t);

} // namespace stewart::report
