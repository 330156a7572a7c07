#include "stewart/pdf/svg_pdf.h"

#include "gui_application.h"

#include <QBuffer>
#include <QColor>
#include <QFont>
#include <QFontMetricsF>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QRegularExpression>
#include <QSvgRenderer>
#include <QXmlStreamReader>
#include <QXmlStreamWriter>

#include <vector>

namespace stewart::report {
namespace {

//! One SVG `<text>` as QPainter draws it: at (x, y) in user units, the baseline's start (or middle, or end).
struct SvgText {
    QString text;
    double x = 0.0, y = 0.0; //!< [user units]
    QString anchor;          //!< start, middle or end
    QString family;
    double size = 16.0; //!< [user units]
    bool bold = false;
    QColor fill = Qt::black;
};

//! What the sheet's SVG becomes for the PDF: QtSvg (6.4) draws `<text>` as outlines, so a PDF of it has no
//! text to read back (pdftotext, search, a screen reader). The texts outside any transformed group are
//! taken out of the SVG and drawn by QPainter::drawText as real text; the rest is left to QSvgRenderer.
struct SplitSvg {
    QByteArray graphics; //!< the SVG without those texts
    std::vector<SvgText> texts;
};

SplitSvg splitTexts(const QByteArray& svg) {
    SplitSvg out;
    QXmlStreamReader reader(svg);
    QXmlStreamWriter writer(&out.graphics);
    // Per open element: its font family and size (inherited) and whether it or an ancestor transforms.
    struct Scope {
        QString family;
        double size = 16.0;
        bool transformed = false;
    };
    std::vector<Scope> scopes{Scope{QStringLiteral("sans-serif")}};
    while (!reader.atEnd()) {
        reader.readNext();
        if (reader.isStartElement()) {
            const QXmlStreamAttributes a = reader.attributes();
            Scope scope = scopes.back();
            if (a.hasAttribute(QLatin1String("font-family")))
                scope.family = a.value(QLatin1String("font-family")).toString();
            if (a.hasAttribute(QLatin1String("font-size")))
                scope.size = a.value(QLatin1String("font-size")).toDouble();
            scope.transformed = scope.transformed || a.hasAttribute(QLatin1String("transform"));
            if (reader.name() == QLatin1String("text") && !scope.transformed) {
                SvgText t;
                t.x = a.value(QLatin1String("x")).toDouble();
                t.y = a.value(QLatin1String("y")).toDouble();
                t.anchor = a.value(QLatin1String("text-anchor")).toString();
                t.family = scope.family;
                t.size = scope.size;
                t.bold = a.value(QLatin1String("font-weight")) == QLatin1String("bold");
                if (a.hasAttribute(QLatin1String("fill")))
                    t.fill = QColor(a.value(QLatin1String("fill")).toString());
                t.text = reader.readElementText(QXmlStreamReader::IncludeChildElements);
                out.texts.push_back(std::move(t));
                continue; // its end element is consumed
            }
            scopes.push_back(scope);
        } else if (reader.isEndElement()) {
            scopes.pop_back();
        }
        writer.writeCurrentToken(reader);
    }
    if (reader.hasError())
        return {};
    return out;
}

void drawText(QPainter& painter, const QPaintDevice& device, const SvgText& t, double scale) {
    // Laid out at 100 px and scaled to the text's size, so a 3.5 mm font keeps its metrics.
    constexpr double kLayoutPixels = 100.0;
    QFont font(t.family);
    if (t.family == QLatin1String("monospace"))
        font.setStyleHint(QFont::Monospace);
    font.setPixelSize(static_cast<int>(kLayoutPixels));
    font.setBold(t.bold);
    font.setStyleStrategy(QFont::PreferNoShaping); // no ligatures: the text extracts as written
    const double width = QFontMetricsF(font, &device).horizontalAdvance(t.text);
    const double shift = t.anchor == QLatin1String("middle") ? width / 2
                         : t.anchor == QLatin1String("end")  ? width
                                                             : 0;
    painter.save();
    painter.scale(scale, scale);
    painter.translate(t.x, t.y);
    painter.scale(t.size / kLayoutPixels, t.size / kLayoutPixels);
    painter.setFont(font);
    painter.setPen(t.fill);
    painter.drawText(QPointF(-shift, 0.0), t.text);
    painter.restore();
}

} // namespace

Result<std::string> svgToPdf(const std::string& svg, const std::string& title) {
    const detail::PdfApplication application;
    if (!application.problems().empty())
        return {std::nullopt, application.problems()};
    const QByteArray bytes(svg.data(), static_cast<qsizetype>(svg.size()));
    static const QRegularExpression size(
        QStringLiteral(R"(<svg[^>]*\swidth="([0-9.]+)mm"\s+height="([0-9.]+)mm")"));
    const auto m = size.match(QString::fromUtf8(bytes));
    if (!m.hasMatch())
        return {std::nullopt, {Problem{"", "", "the SVG gives no width and height in mm"}}};
    const SplitSvg split = splitTexts(bytes);
    QSvgRenderer renderer(split.graphics);
    if (split.graphics.isEmpty() || !renderer.isValid())
        return {std::nullopt, {Problem{"", "", "Qt could not read the SVG"}}};
    const QSizeF mm(m.captured(1).toDouble(), m.captured(2).toDouble());
    QByteArray pdf;
    {
        QBuffer buffer(&pdf);
        buffer.open(QIODevice::WriteOnly);
        QPdfWriter writer(&buffer);
        writer.setResolution(1200);
        writer.setPageSize(QPageSize(mm, QPageSize::Millimeter, QString(), QPageSize::ExactMatch));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter);
        writer.setTitle(QString::fromStdString(title));
        writer.setCreator(QStringLiteral("Stewart Designer"));
        QPainter painter(&writer);
        if (!painter.isActive())
            return {std::nullopt, {Problem{"", "", "Qt could not start the PDF writer"}}};
        // The page is the SVG's size: its whole viewBox onto the whole page is 1:1.
        const QRectF page(0, 0, writer.width(), writer.height());
        renderer.render(&painter, page);
        const QRectF view = renderer.viewBoxF();
        const double scale = view.width() > 0 ? page.width() / view.width() : 1.0;
        painter.translate(-view.left() * scale, -view.top() * scale);
        for (const SvgText& t : split.texts)
            drawText(painter, writer, t, scale);
    }
    return {std::string(pdf.constData(), static_cast<size_t>(pdf.size())), {}};
}

Result<std::string> plateSheetPdf(const PlateSheet& sheet) {
    return svgToPdf(plateSheetSvg(sheet), plateSheetTitle(sheet));
}

} // namespace stewart::report
