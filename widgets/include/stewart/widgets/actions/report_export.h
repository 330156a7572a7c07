#pragma once
//! File > Export report: the design report (core/report, docs/report.md) of the window's design, written as
//! HTML or PDF. The sections are computed off the GUI thread (a JobRunner); the PDF is drawn on the GUI
//! thread (Qt's painter and fonts), and the file is written atomically.
#include "stewart/report/sections.h"
#include "stewart/widgets/jobs/job_runner.h"

#include <QImage>
#include <QObject>
#include <QString>

#include <functional>

namespace stewart::widgets {

class DesignDocument;

class ReportExporter : public QObject {
    Q_OBJECT
public:
    explicit ReportExporter(QObject* parent = nullptr);

    //! What the report needs of `document`: its design, its file (path, and the SHA-256 of the file's bytes
    //! on disk, noted as unsaved when the design has changes) and `view`, the 3D view's image (a null image:
    //! `view_note` says why there is none).
    static report::ReportInput inputFor(const DesignDocument& document, const QImage& view,
                                        const QString& view_note);

    //! Write the report of `input` to `path`: PDF when it ends in .pdf, else HTML; an existing file is
    //! replaced (the file dialog asked). `done(problems)` runs on the GUI thread when it is written or has
    //! failed. A newer request waits for the running one.
    void start(report::ReportInput input, const QString& path, std::function<void(const Problems&)> done);

    [[nodiscard]] bool isBusy() const { return m_runner.isBusy(); }

private:
    JobRunner m_runner;
};

} // namespace stewart::widgets
