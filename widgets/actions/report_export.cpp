#include "stewart/widgets/actions/report_export.h"

#include "stewart/io/design_file.h"
#include "stewart/pdf/report_pdf.h"
#include "stewart/report/content_hash.h"
#include "stewart/report/html.h"
#include "stewart/widgets/document/design_document.h"

#include <QBuffer>
#include <QFile>

namespace stewart::widgets {

ReportExporter::ReportExporter(QObject* parent)
    : QObject(parent), m_runner(JobRunner::WhenSuperseded::Finish) {}

report::ReportInput ReportExporter::inputFor(const DesignDocument& document, const QImage& view,
                                             const QString& view_note) {
    report::ReportInput input;
    input.design = document.design();
    input.design_path = document.filePath().isEmpty() ? std::string("(not saved to a file)")
                                                      : document.filePath().toStdString();
    QFile file(document.filePath());
    if (!document.filePath().isEmpty() && file.open(QIODevice::ReadOnly)) {
        const QByteArray bytes = file.readAll();
        input.content_hash =
            report::sha256Hex(std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())));
        if (document.isModified())
            input.content_hash += " (of the file on disk; the window's design has unsaved changes)";
    } else {
        input.content_hash = "n/a (the design is not saved to a file)";
    }
    if (!view.isNull()) {
        QByteArray png;
        QBuffer buffer(&png);
        buffer.open(QIODevice::WriteOnly);
        view.save(&buffer, "PNG");
        input.options.view_image = {.png = std::string(png.constData(), static_cast<size_t>(png.size())),
                                    .width = view.width(),
                                    .height = view.height(),
                                    .caption =
                                        "The 3D view as shown in the window when the report was made."};
    } else {
        input.options.view_note = view_note.toStdString();
    }
    return input;
}

void ReportExporter::start(report::ReportInput input, const QString& path,
                           std::function<void(const Problems&)> done) {
    const bool pdf = path.endsWith(QStringLiteral(".pdf"), Qt::CaseInsensitive);
    m_runner.start(
        "report",
        [input = std::move(input)](JobControl<NoProgress>&) {
            auto made = report::makeReport(input);
            if (!made.ok())
                throw StewartError(made.problems.front().message);
            return std::move(*made.value);
        },
        [path, pdf, done = std::move(done)](JobOutcome<report::Report> outcome) {
            if (!outcome.ok()) {
                done(outcome.problems);
                return;
            }
            std::string bytes;
            if (pdf) {
                auto rendered = report::renderPdf(*outcome.value);
                if (!rendered.ok()) {
                    done(rendered.problems);
                    return;
                }
                bytes = std::move(*rendered.value);
            } else {
                bytes = report::renderHtml(*outcome.value);
            }
            done(writeFileAtomically(path.toStdString(), bytes, true));
        });
}

} // namespace stewart::widgets
