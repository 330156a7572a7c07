#include "stewart/report/html.h"

#include "stewart/support/xml.h"

#include <cstdio>
#include <sstream>

namespace stewart::report {
namespace {

std::string number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2f", v);
    return buffer;
}

std::string colour(const Colour& c) {
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c.red, c.green, c.blue);
    return buffer;
}

std::string strokeAttributes(const Stroke& s) {
    std::string a = " stroke=\"" + colour(s.colour) + "\" stroke-width=\"" + number(s.width) + "\"";
    if (s.dashed)
        a += " stroke-dasharray=\"4 3\"";
    return a;
}

struct SvgShape {
    std::ostringstream& out;
    void operator()(const Line& l) const {
        out << "<line x1=\"" << number(l.from.x) << "\" y1=\"" << number(l.from.y) << "\" x2=\""
            << number(l.to.x) << "\" y2=\"" << number(l.to.y) << "\"" << strokeAttributes(l.stroke) << "/>\n";
    }
    void operator()(const Polyline& p) const {
        out << "<polyline fill=\"none\" points=\"";
        for (const auto& q : p.points)
            out << number(q.x) << ',' << number(q.y) << ' ';
        out << "\"" << strokeAttributes(p.stroke) << "/>\n";
    }
    void operator()(const Circle& c) const {
        out << "<circle cx=\"" << number(c.centre.x) << "\" cy=\"" << number(c.centre.y) << "\" r=\""
            << number(c.radius) << "\" fill=\"" << (c.fill ? colour(*c.fill) : "none") << "\""
            << strokeAttributes(c.stroke) << "/>\n";
    }
    void operator()(const Text& t) const {
        const char* anchor = t.anchor == TextAnchor::Start    ? "start"
                             : t.anchor == TextAnchor::Middle ? "middle"
                                                              : "end";
        out << "<text x=\"" << number(t.position.x) << "\" y=\"" << number(t.position.y) << "\" font-size=\""
            << number(t.size) << "\" text-anchor=\"" << anchor << "\" fill=\"" << colour(t.colour) << "\""
            << (t.bold ? " font-weight=\"bold\"" : "") << ">" << xmlEscape(t.text) << "</text>\n";
    }
    void operator()(const FilledRect& r) const {
        out << "<rect x=\"" << number(r.corner.x) << "\" y=\"" << number(r.corner.y) << "\" width=\""
            << number(r.width) << "\" height=\"" << number(r.height) << "\" fill=\"" << colour(r.fill)
            << "\"/>\n";
    }
};

std::string base64(std::string_view bytes) {
    static constexpr char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                           static_cast<unsigned char>(bytes[i + 1]) << 8 |
                           static_cast<unsigned char>(bytes[i + 2]);
        out += digits[v >> 18], out += digits[(v >> 12) & 63], out += digits[(v >> 6) & 63],
            out += digits[v & 63];
    }
    if (i < bytes.size()) {
        unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
        if (i + 1 < bytes.size())
            v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
        out += digits[v >> 18], out += digits[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

struct HtmlBlock {
    std::ostringstream& out;
    void operator()(const Heading& h) const { out << "<h3>" << xmlEscape(h.text) << "</h3>\n"; }
    void operator()(const Paragraph& p) const { out << "<p>" << xmlEscape(p.text) << "</p>\n"; }
    void operator()(const Table& t) const {
        out << "<table>\n";
        if (!t.caption.empty())
            out << "<caption>" << xmlEscape(t.caption) << "</caption>\n";
        if (!t.header.empty()) {
            out << "<tr>";
            for (const auto& h : t.header)
                out << "<th>" << xmlEscape(h) << "</th>";
            out << "</tr>\n";
        }
        for (const auto& row : t.rows) {
            out << "<tr>";
            for (const auto& c : row) {
                out << "<td";
                if (c.pass)
                    out << " class=\"" << (*c.pass ? "pass" : "fail") << "\"";
                else if (c.value)
                    out << " class=\"num\"";
                out << ">" << xmlEscape(c.text);
                if (!c.unit.empty() && c.text != "n/a")
                    out << " " << xmlEscape(c.unit);
                out << "</td>";
            }
            out << "</tr>\n";
        }
        out << "</table>\n";
    }
    void operator()(const Figure& f) const {
        out << "<figure>\n" << figureToSvg(f);
        if (!f.caption.empty())
            out << "<figcaption>" << xmlEscape(f.caption) << "</figcaption>\n";
        out << "</figure>\n";
    }
    void operator()(const Image& i) const {
        out << "<figure><img alt=\"" << xmlEscape(i.caption) << "\" width=\"" << i.width << "\" height=\""
            << i.height << "\" src=\"data:image/png;base64," << base64(i.png) << "\"/>\n";
        if (!i.caption.empty())
            out << "<figcaption>" << xmlEscape(i.caption) << "</figcaption>\n";
        out << "</figure>\n";
    }
};

constexpr const char* kStyle =
    R"(body{font-family:"DejaVu Sans",sans-serif;max-width:60em;margin:2em auto;color:#222}
h1{font-size:1.6em}h2{border-bottom:1px solid #999;margin-top:2em}h3{font-size:1.05em}
table{border-collapse:collapse;margin:0.8em 0}caption{text-align:left;font-style:italic;padding:0.3em 0}
th,td{border:1px solid #bbb;padding:0.2em 0.6em;text-align:left}td.num{text-align:right}
td.pass{background:#d8f0d8}td.fail{background:#f6d0d0}figure{margin:1em 0}figcaption{font-style:italic}
)";

} // namespace

std::string figureToSvg(const Figure& figure) {
    std::ostringstream out;
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << number(figure.width) << "pt\" height=\""
        << number(figure.height) << "pt\" viewBox=\"0 0 " << number(figure.width) << ' '
        << number(figure.height) << "\" font-family=\"DejaVu Sans, sans-serif\">\n";
    for (const auto& shape : figure.shapes)
        std::visit(SvgShape{out}, shape);
    out << "</svg>\n";
    return out.str();
}

std::string renderHtml(const Report& report) {
    std::ostringstream out;
    out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<title>"
        << xmlEscape(report.title) << "</title>\n<style>\n"
        << kStyle << "</style>\n</head>\n<body>\n<h1>" << xmlEscape(report.title) << "</h1>\n";
    for (const auto& section : report.sections) {
        out << "<section id=\"" << xmlEscape(section.id) << "\">\n<h2>" << xmlEscape(section.title)
            << "</h2>\n";
        for (const auto& block : section.blocks)
            std::visit(HtmlBlock{out}, block);
        out << "</section>\n";
    }
    out << "</body>\n</html>\n";
    return out.str();
}

} // namespace stewart::report
