#pragma once
//! The one save dialog of every file the GUI writes (Save as, Export report, File > Export, the heat map's
//! and the Dynamics dock's exports): a name typed without an extension gets the chosen filter's, so "run"
//! with "SVG (*.svg)" chosen writes run.svg, never a file with no extension or a refusal.

#include <QString>

class QWidget;

namespace stewart::widgets {

//! `path` with the extension of the chosen filter `chosen` ("PNG image (*.png)": ".png") appended when its
//! file name matches none of the patterns of `filters` (QFileDialog's ";;"-separated list; "*" matches
//! nothing here). The first pattern of `chosen` gives the extension, or of the first filter when `chosen`
//! has none but "*". Empty stays empty; a path that matches a pattern is returned as it is.
QString withFilterExtension(const QString& path, const QString& filters, const QString& chosen);

//! Ask where to save (a QFileDialog in save mode titled `title`, starting at `suggestion`, offering
//! `filters`; the filter of `suggestion`'s extension chosen first), the name completed by
//! withFilterExtension. The dialog asks before replacing an existing file, and a question of its own
//! before replacing one whose name the extension completed. `chosen` (optional) receives the chosen filter.
//! Empty when cancelled.
QString askSaveFileName(QWidget* parent, const QString& title, const QString& suggestion,
                        const QString& filters, QString* chosen = nullptr);

} // namespace stewart::widgets
