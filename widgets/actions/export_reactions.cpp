#include "stewart/widgets/actions/export_reactions.h"

#include "stewart/widgets/actions/report_export.h"
#include "stewart/widgets/document/document_file_controller.h"
#include "stewart/widgets/render/platform_view.h"

#include <QDir>
#include <QFileInfo>
#include <QImage>

namespace stewart::widgets {

ExportFileReaction::ExportFileReaction(DocumentFileController* files, ExportWhat what, const QString& text,
                                       const QString& name, const QString& filter, const QString& suffix,
                                       QObject* parent)
    : QObject(parent), m_files(files), m_action(makeAction(this, text, name)), m_what(what), m_filter(filter),
      m_suffix(suffix) {
    m_action->setStatusTip(what == ExportWhat::Model
                               ? tr("Write the platform at the current pose as a mesh in millimetres")
                               : tr("Write the plate's manufacturing sheet at 1:1 (PDF, SVG or DXF)"));
    connect(m_action, &QAction::triggered, this, &ExportFileReaction::trigger);
}

bool ExportFileReaction::trigger() {
    const DesignDocument* document = m_files->document();
    const QString folder =
        document->filePath().isEmpty() ? QDir::homePath() : QFileInfo(document->filePath()).absolutePath();
    const QString base = m_what == ExportWhat::Model       ? QStringLiteral("platform")
                         : m_what == ExportWhat::BaseSheet ? QStringLiteral("base-plate")
                                                           : QStringLiteral("top-plate");
    const QString path = m_files->prompter()->fileToExport(
        m_files->window(), QString(m_action->text()).remove(QLatin1Char('&')),
        folder + QLatin1Char('/') + base + QLatin1Char('.') + m_suffix, m_filter);
    if (path.isEmpty())
        return false;
    // The dialog asked before replacing an existing file.
    const QString error = writeExport(m_what, document->design(), document->pose(), path, true);
    if (!error.isEmpty()) {
        m_files->prompter()->showProblems(m_files->window(), tr("Could not export"), error);
        return false;
    }
    emit statusMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 5000);
    return true;
}

std::vector<ExportFileReaction*> makeExportFileReactions(DocumentFileController* files, QObject* parent) {
    const QString sheets = QStringLiteral("PDF (*.pdf);;SVG (*.svg);;DXF R12 (*.dxf)");
    return {
        new ExportFileReaction(files, ExportWhat::Model, ExportFileReaction::tr("3D model as &STL…"),
                               QStringLiteral("actionExportStl"), QStringLiteral("STL (*.stl)"),
                               QStringLiteral("stl"), parent),
        new ExportFileReaction(files, ExportWhat::Model, ExportFileReaction::tr("3D model as &OBJ…"),
                               QStringLiteral("actionExportObj"), QStringLiteral("OBJ (*.obj)"),
                               QStringLiteral("obj"), parent),
        new ExportFileReaction(files, ExportWhat::BaseSheet, ExportFileReaction::tr("&Base plate sheet…"),
                               QStringLiteral("actionExportBaseSheet"), sheets, QStringLiteral("pdf"),
                               parent),
        new ExportFileReaction(files, ExportWhat::PlatformSheet, ExportFileReaction::tr("&Top plate sheet…"),
                               QStringLiteral("actionExportPlatformSheet"), sheets, QStringLiteral("pdf"),
                               parent),
    };
}

ExportReportReaction::ExportReportReaction(DocumentFileController* files, std::function<PlatformView*()> view,
                                           QObject* parent)
    : QObject(parent), m_files(files), m_view(std::move(view)),
      m_action(makeAction(this, tr("Export &report…"), QStringLiteral("actionExportReport"), QKeySequence(),
                          tr("Write the design report (HTML or PDF): parameters, plan view, figures of "
                             "merit, sizing, workspace, maps, dynamics, pass/fail of every requirement"))) {
    connect(m_action, &QAction::triggered, this, &ExportReportReaction::trigger);
}

bool ExportReportReaction::trigger() {
    const DesignDocument& document = *m_files->document();
    const QFileInfo info(document.filePath());
    const QString suggestion =
        document.filePath().isEmpty()
            ? QDir(m_files->startFolder()).filePath(QStringLiteral("report.html"))
            : info.dir().filePath(info.completeBaseName().section('.', 0, 0) + ".report.html");
    const QString path = m_files->prompter()->reportFileToSave(m_files->window(), suggestion);
    if (path.isEmpty())
        return false;
    QImage image;
    QString note;
    PlatformView* view = m_view ? m_view() : nullptr;
    if (view == nullptr || view->renderMode() == RenderMode::Unavailable)
        note = tr("the 3D view cannot render here (%1).")
                   .arg(view ? renderModeName(view->renderMode()) : tr("no view"));
    else
        image = view->renderImage();
    if (image.isNull() && note.isEmpty())
        note = tr("the 3D view gave no image.");
    if (m_exporter == nullptr)
        m_exporter = new ReportExporter(this);
    emit statusMessage(tr("Writing the report to %1…").arg(path), 0);
    m_exporter->start(
        ReportExporter::inputFor(document, image, note), path, [this, path](const Problems& problems) {
            if (!problems.empty()) {
                m_files->reportProblems(tr("The report could not be written to “%1”.").arg(path), problems);
                return;
            }
            emit statusMessage(tr("Wrote the report %1").arg(path), 5000);
            emit reportExported(path);
        });
    return true;
}

} // namespace stewart::widgets
