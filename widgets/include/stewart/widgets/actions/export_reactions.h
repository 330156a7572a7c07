#pragma once
//! File > Export (the platform's mesh, the plates' sheets) and File > Export report.

#include "stewart/widgets/actions/export_files.h"
#include "stewart/widgets/actions/reaction.h"

#include "stewart/model/validation.h"

#include <QObject>

#include <functional>

class QImage;

namespace stewart::widgets {

class DocumentFileController;
class PlatformView;
class ReportExporter;

//! One File > Export entry: asks where (through the controller's prompter; the dialog asks before replacing
//! a file), then writes `what` of the document's design at its pose (export_files.h).
class ExportFileReaction : public QObject {
    Q_OBJECT
public:
    ExportFileReaction(DocumentFileController* files, ExportWhat what, const QString& text,
                       const QString& name, const QString& filter, const QString& suffix, QObject* parent);
    [[nodiscard]] QAction* action() const { return m_action; }
    //! The handler: true when a file was written.
    bool trigger();

signals:
    void statusMessage(const QString& text, int timeoutMs);

private:
    DocumentFileController* m_files;
    QAction* m_action;
    ExportWhat m_what;
    QString m_filter;
    QString m_suffix;
};

//! The four exports of File > Export (STL, OBJ, base sheet, top sheet), children of `parent`.
std::vector<ExportFileReaction*> makeExportFileReactions(DocumentFileController* files, QObject* parent);

//! File > Export report: ask where (HTML or PDF), then write the design report with the 3D view's image,
//! computed off the GUI thread (report_export.h).
class ExportReportReaction : public QObject {
    Q_OBJECT
public:
    //! `view` gives the 3D view (may return nullptr); it is read when the report starts.
    ExportReportReaction(DocumentFileController* files, std::function<PlatformView*()> view, QObject* parent);
    [[nodiscard]] QAction* action() const { return m_action; }
    //! The handler: true when the report was started.
    bool trigger();

signals:
    void statusMessage(const QString& text, int timeoutMs);
    //! The report has been written to `path`.
    void reportExported(const QString& path);

private:
    DocumentFileController* m_files;
    std::function<PlatformView*()> m_view;
    QAction* m_action;
    ReportExporter* m_exporter = nullptr;
};

} // namespace stewart::widgets
