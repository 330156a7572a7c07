#include "stewart/pdf/report_pdf.h"

#include "gui_application.h"

#include <QBuffer>
#include <QFont>
#include <QFontMetricsF>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>

#include <algorithm>

namespace stewart::report {
namespace {

constexpr double kPageWidth = 595.0;  // A4 [pt]
constexpr double kPageHeight = 842.0; // [pt]
constexpr double kMargin = 50.0;      // [pt]
constexpr double kContentWidth = kPageWidth - 2 * kMargin;
const char* const kFamily = "DejaVu Sans";

//! The report's font, without shaping: no ligatures, so the PDF's text extracts as typed ("file", not the
//! "fi" ligature).
QFont reportFont(double size, bool bold = false, bool italic = false) {
    QFont font(QString::fromLatin1(kFamily));
    font.setPointSizeF(size);
    font.setBold(bold);
    font.setItalic(italic);
    font.setStyleStrategy(QFont::PreferNoShaping);
    return font;
}

QColor qcolour(const Colour& c) {
    return QColor(c.red, c.green, c.blue);
}

QString qtext(const std::string& text) {
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

QPen qpen(const Stroke& s) {
    QPen pen(qcolour(s.colour), s.width);
    if (s.dashed)
        pen.setStyle(Qt::DashLine);
    return pen;
}

//! Lays the report out top to bottom, starting a page when a block does not fit.
class PdfLayout {
public:
    PdfLayout(QPdfWriter& writer, QPainter& painter) : writer_(writer), painter_(painter) {}

    void title(const std::string& text) { textBlock(text, 16.0, true, 12.0); }
    //! A heading, kept on one page with the first `lead` [pt] of what follows it (keep-with-next).
    void heading(const std::string& text, double size, double lead = 0.0) {
        painter_.setFont(reportFont(size, true));
        const double height =
            painter_.boundingRect(QRectF(kMargin, 0, kContentWidth, 10000), Qt::TextWordWrap, qtext(text))
                .height();
        need(std::max(size * 3, height + 6.0 + lead));
        textBlock(text, size, true, 6.0);
    }

    //! The height [pt] a heading must keep with it of `block`: a paragraph's first three lines, a table's
    //! caption, header and first row, a whole figure or image (they are never split), another heading's.
    double leadHeight(const Block& block) {
        return std::visit(
            [this](const auto& b) -> double {
                using B = std::decay_t<decltype(b)>;
                if constexpr (std::is_same_v<B, Heading>) {
                    return 11.0 * 3;
                } else if constexpr (std::is_same_v<B, Paragraph>) {
                    return std::min(textHeight(b.text, 9.5, false), 3 * 9.5 * 1.3);
                } else if constexpr (std::is_same_v<B, Table>) {
                    return (b.caption.empty() ? 0.0 : textHeight(b.caption, 8.5, false, true) + 2.0) +
                           2 * 16.0;
                } else if constexpr (std::is_same_v<B, Figure>) {
                    return b.height * std::min(1.0, kContentWidth / b.width) + 4;
                } else {
                    const double width = std::min(kContentWidth, 0.75 * b.width);
                    return b.width > 0 ? width * b.height / b.width + 4 : 0.0;
                }
            },
            block);
    }
    void paragraph(const std::string& text) { textBlock(text, 9.5, false, 6.0); }

    void table(const Table& t) {
        const QFont font = reportFont(8.0);
        const QFont bold = reportFont(8.0, true);
        const size_t columns = std::max(t.header.size(), t.rows.empty() ? size_t{0} : t.rows.front().size());
        if (columns == 0)
            return;
        auto cellText = [](const Cell& c) {
            return c.text + (c.unit.empty() || c.text == "n/a" ? "" : " " + c.unit);
        };
        // Column widths: each column's widest text when they all fit; otherwise every column keeps its
        // longest word (so no word runs into the next column: "pneumatic" and "unknown" stay apart) and the
        // space left is shared in proportion to how much more each column would like.
        std::vector<double> widths(columns, 20.0), least(columns, 20.0);
        const QFontMetricsF metrics(font, &writer_), bold_metrics(bold, &writer_);
        auto measure = [&](size_t k, const std::string& text, const QFontMetricsF& m) {
            const QString q = qtext(text);
            widths[k] = std::max(widths[k], m.horizontalAdvance(q) + 8);
            for (const QString& word : q.split(QLatin1Char(' '), Qt::SkipEmptyParts))
                least[k] = std::max(least[k], m.horizontalAdvance(word) + 8);
        };
        for (size_t k = 0; k < t.header.size(); ++k)
            measure(k, t.header[k], bold_metrics);
        for (const auto& row : t.rows)
            for (size_t k = 0; k < std::min(columns, row.size()); ++k)
                measure(k, cellText(row[k]), metrics);
        double total = 0, total_least = 0;
        for (size_t k = 0; k < columns; ++k) {
            least[k] = std::min(least[k], widths[k]);
            total += widths[k];
            total_least += least[k];
        }
        if (total > kContentWidth) {
            if (total_least >= kContentWidth) {
                for (size_t k = 0; k < columns; ++k)
                    widths[k] = least[k] * kContentWidth / total_least;
            } else {
                const double share = (kContentWidth - total_least) / (total - total_least);
                for (size_t k = 0; k < columns; ++k)
                    widths[k] = least[k] + (widths[k] - least[k]) * share;
            }
        }
        // The caption, the header and the first row on one page (no caption or header alone at a foot).
        need((t.caption.empty() ? 0.0 : textHeight(t.caption, 8.5, false, true) + 2.0) + 2 * 16.0);
        if (!t.caption.empty())
            textBlock(t.caption, 8.5, false, 2.0, true);
        auto drawRow = [&](const std::vector<std::string>& texts, const std::vector<const Cell*>& cells,
                           bool header) {
            painter_.setFont(header ? bold : font);
            double height = 0;
            for (size_t k = 0; k < texts.size(); ++k)
                height = std::max(height, painter_
                                              .boundingRect(QRectF(0, 0, widths[k] - 6, 1000),
                                                            Qt::TextWordWrap, qtext(texts[k]))
                                              .height());
            height += 4;
            need(height);
            double x = kMargin;
            for (size_t k = 0; k < texts.size(); ++k) {
                const QRectF box(x, y_, widths[k], height);
                const Cell* cell = k < cells.size() ? cells[k] : nullptr;
                if (header)
                    painter_.fillRect(box, QColor(235, 235, 235));
                else if (cell && cell->pass)
                    painter_.fillRect(box, *cell->pass ? QColor(216, 240, 216) : QColor(246, 208, 208));
                painter_.setPen(QPen(QColor(170, 170, 170), 0.5));
                painter_.drawRect(box);
                painter_.setPen(Qt::black);
                const bool number = cell && cell->value && !cell->pass;
                painter_.drawText(box.adjusted(3, 2, -3, -2),
                                  Qt::TextWordWrap | (number ? Qt::AlignRight : Qt::AlignLeft),
                                  qtext(texts[k]));
                x += widths[k];
            }
            y_ += height;
        };
        if (!t.header.empty())
            drawRow(t.header, {}, true);
        for (const auto& row : t.rows) {
            std::vector<std::string> texts;
            std::vector<const Cell*> cells;
            for (const auto& c : row) {
                texts.push_back(cellText(c));
                cells.push_back(&c);
            }
            drawRow(texts, cells, false);
        }
        y_ += 8;
    }

    void figure(const Figure& f) {
        const double scale = std::min(1.0, kContentWidth / f.width);
        need(f.height * scale + 4);
        painter_.save();
        painter_.translate(kMargin + (kContentWidth - f.width * scale) / 2, y_);
        painter_.scale(scale, scale);
        painter_.setRenderHint(QPainter::Antialiasing);
        for (const auto& shape : f.shapes)
            std::visit([this](const auto& s) { draw(s); }, shape);
        painter_.restore();
        y_ += f.height * scale + 4;
        if (!f.caption.empty())
            textBlock(f.caption, 8.5, false, 8.0, true);
    }

    void image(const Image& i) {
        QImage picture;
        picture.loadFromData(reinterpret_cast<const uchar*>(i.png.data()), static_cast<int>(i.png.size()),
                             "PNG");
        if (picture.isNull()) {
            paragraph("(the 3D view image could not be decoded)");
            return;
        }
        const double width = std::min(kContentWidth, 0.75 * picture.width());
        const double height = width * picture.height() / picture.width();
        need(height + 4);
        painter_.drawImage(QRectF(kMargin, y_, width, height), picture);
        y_ += height + 4;
        if (!i.caption.empty())
            textBlock(i.caption, 8.5, false, 8.0, true);
    }

private:
    void draw(const Line& l) {
        painter_.setPen(qpen(l.stroke));
        painter_.drawLine(QPointF(l.from.x, l.from.y), QPointF(l.to.x, l.to.y));
    }
    void draw(const Polyline& p) {
        if (p.points.size() < 2)
            return;
        QPainterPath path(QPointF(p.points[0].x, p.points[0].y));
        for (size_t k = 1; k < p.points.size(); ++k)
            path.lineTo(p.points[k].x, p.points[k].y);
        painter_.setPen(qpen(p.stroke));
        painter_.setBrush(Qt::NoBrush);
        painter_.drawPath(path);
    }
    void draw(const Circle& c) {
        painter_.setPen(qpen(c.stroke));
        painter_.setBrush(c.fill ? QBrush(qcolour(*c.fill)) : QBrush(Qt::NoBrush));
        painter_.drawEllipse(QPointF(c.centre.x, c.centre.y), c.radius, c.radius);
    }
    void draw(const Text& t) {
        const QFont font = reportFont(t.size, t.bold);
        painter_.setFont(font);
        painter_.setPen(qcolour(t.colour));
        const QString text = qtext(t.text);
        const double width = QFontMetricsF(font, &writer_).horizontalAdvance(text);
        const double x = t.anchor == TextAnchor::Start    ? t.position.x
                         : t.anchor == TextAnchor::Middle ? t.position.x - width / 2
                                                          : t.position.x - width;
        painter_.drawText(QPointF(x, t.position.y), text);
    }
    void draw(const FilledRect& r) {
        painter_.fillRect(QRectF(r.corner.x, r.corner.y, r.width, r.height), qcolour(r.fill));
    }

    double textHeight(const std::string& text, double size, bool bold, bool italic = false) {
        painter_.setFont(reportFont(size, bold, italic));
        return painter_.boundingRect(QRectF(kMargin, 0, kContentWidth, 10000), Qt::TextWordWrap, qtext(text))
            .height();
    }

    void textBlock(const std::string& text, double size, bool bold, double after, bool italic = false) {
        painter_.setFont(reportFont(size, bold, italic));
        const QRectF bounds =
            painter_.boundingRect(QRectF(kMargin, 0, kContentWidth, 10000), Qt::TextWordWrap, qtext(text));
        need(bounds.height());
        painter_.setPen(Qt::black);
        painter_.drawText(QRectF(kMargin, y_, kContentWidth, bounds.height() + 2), Qt::TextWordWrap,
                          qtext(text));
        y_ += bounds.height() + after;
    }

    //! Start a new page unless `height` [pt] fits below the current position.
    void need(double height) {
        if (y_ + height > kPageHeight - kMargin && y_ > kMargin) {
            writer_.newPage();
            y_ = kMargin;
        }
    }

    QPdfWriter& writer_;
    QPainter& painter_;
    double y_ = kMargin;
};

} // namespace

Result<std::string> renderPdf(const Report& report) {
    const detail::PdfApplication application;
    if (!application.problems().empty())
        return {std::nullopt, application.problems()};
    QByteArray bytes;
    {
        QBuffer buffer(&bytes);
        buffer.open(QIODevice::WriteOnly);
        QPdfWriter writer(&buffer);
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        writer.setResolution(72);
        writer.setTitle(qtext(report.title));
        writer.setCreator(QStringLiteral("Stewart Designer"));
        QPainter painter(&writer);
        if (!painter.isActive())
            return {std::nullopt, {Problem{"", "", "Qt could not start the PDF writer"}}};
        PdfLayout layout(writer, painter);
        layout.title(report.title);
        for (const auto& section : report.sections) {
            // Headings are kept with the start of what follows them (no heading alone at a page's foot).
            layout.heading(section.title, 13.0,
                           section.blocks.empty() ? 0.0 : layout.leadHeight(section.blocks.front()));
            for (size_t n = 0; n < section.blocks.size(); ++n)
                std::visit(
                    [&layout, &section, n](const auto& b) {
                        using B = std::decay_t<decltype(b)>;
                        if constexpr (std::is_same_v<B, Heading>)
                            layout.heading(b.text, 11.0,
                                           n + 1 < section.blocks.size()
                                               ? layout.leadHeight(section.blocks[n + 1])
                                               : 0.0);
                        else if constexpr (std::is_same_v<B, Paragraph>)
                            layout.paragraph(b.text);
                        else if constexpr (std::is_same_v<B, Table>)
                            layout.table(b);
                        else if constexpr (std::is_same_v<B, Figure>)
                            layout.figure(b);
                        else
                            layout.image(b);
                    },
                    section.blocks[n]);
        }
        painter.end();
    }
    return {std::string(bytes.constData(), static_cast<size_t>(bytes.size())), {}};
}

} // namespace stewart::report
