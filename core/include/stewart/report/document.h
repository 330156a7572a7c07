#pragma once
//! The design report as data (docs/report.md): a document of sections, each a list of blocks — paragraphs,
//! tables whose cells keep their SI value, unit and pass/fail, vector figures and images. The HTML renderer
//! (report/html.h) and the PDF renderer (pdf/report_pdf.h, Qt) draw the same model, so both formats show
//! the same numbers and the same figures.
//!
//! Figures are in points (1/72 in), x to the right and y downwards from the top-left corner, as in SVG and
//! QPainter.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace stewart::report {

struct Colour {
    std::uint8_t red = 0;
    std::uint8_t green = 0;
    std::uint8_t blue = 0;
};

struct Stroke {
    Colour colour{};
    double width = 1.0; //!< [pt]
    bool dashed = false;
};

struct Point {
    double x = 0.0; //!< [pt]
    double y = 0.0; //!< [pt]
};

struct Line {
    Point from{};
    Point to{};
    Stroke stroke{};
};

struct Polyline {
    std::vector<Point> points{};
    Stroke stroke{};
};

struct Circle {
    Point centre{};
    double radius = 1.0; //!< [pt]
    Stroke stroke{};
    std::optional<Colour> fill{}; //!< nullopt: not filled
};

enum class TextAnchor { Start, Middle, End };

//! One line of text; `position` is the start, middle or end of its baseline.
struct Text {
    Point position{};
    std::string text{}; //!< UTF-8
    double size = 9.0;  //!< font size [pt]
    TextAnchor anchor = TextAnchor::Start;
    Colour colour{};
    bool bold = false;
};

//! A filled rectangle without outline: a heat map's cell or a colour bar's step.
struct FilledRect {
    Point corner{};      //!< top-left
    double width = 0.0;  //!< [pt]
    double height = 0.0; //!< [pt]
    Colour fill{};
};

using Shape = std::variant<Line, Polyline, Circle, Text, FilledRect>;

struct Figure {
    double width = 400.0;  //!< [pt]
    double height = 300.0; //!< [pt]
    std::vector<Shape> shapes{};
    std::string caption{};
};

//! A raster image (the 3D view): PNG bytes.
struct Image {
    std::string png{};
    int width = 0;  //!< [px]
    int height = 0; //!< [px]
    std::string caption{};
};

//! A table cell: the text shown, and for a number its SI value and the unit of the text.
struct Cell {
    std::string text{};
    std::optional<double> value{}; //!< [SI] when the cell is a number
    std::string unit{};            //!< unit of `text` ("mm", "N", ""); empty for text
    std::optional<bool> pass{};    //!< a requirement's verdict: shown as pass/fail colour
};

struct Table {
    std::vector<std::string> header{};
    std::vector<std::vector<Cell>> rows{};
    std::string caption{};
};

struct Paragraph {
    std::string text{};
};

struct Heading {
    std::string text{}; //!< a sub-heading within a section
};

using Block = std::variant<Heading, Paragraph, Table, Figure, Image>;

struct Section {
    std::string id{};    //!< `design`, `plan`, ... (--sections)
    std::string title{}; //!< "Design"
    std::vector<Block> blocks{};
};

struct Report {
    std::string title{};
    std::vector<Section> sections{};
};

} // namespace stewart::report
