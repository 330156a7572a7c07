#include "stewart/widgets/document/save_file_name.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QRegularExpression>

namespace stewart::widgets {

namespace {

//! The patterns of one filter: "PNG image (*.png *.PNG)" gives *.png and *.PNG; "*" is left out.
QStringList patternsOf(const QString& filter) {
    static const QRegularExpression inParentheses(QStringLiteral("\\(([^()]*)\\)\\s*$"));
    const QRegularExpressionMatch m = inParentheses.match(filter);
    QStringList out;
    for (const QString& p :
         (m.hasMatch() ? m.captured(1) : filter).split(QLatin1Char(' '), Qt::SkipEmptyParts))
        if (p != QLatin1String("*"))
            out << p;
    return out;
}

//! ".png" of "*.png"; empty for a pattern that is not "*.<extension>".
QString extensionOf(const QString& pattern) {
    return pattern.startsWith(QLatin1String("*.")) && pattern.indexOf(QLatin1Char('*'), 1) < 0
               ? pattern.mid(1)
               : QString();
}

bool matchesAny(const QString& name, const QStringList& patterns) {
    for (const QString& p : patterns)
        if (QRegularExpression::fromWildcard(p, Qt::CaseInsensitive).match(name).hasMatch())
            return true;
    return false;
}

//! The filter of `filters` whose pattern `path` matches, else the first.
QString filterFor(const QString& path, const QStringList& filters) {
    for (const QString& f : filters)
        if (matchesAny(QFileInfo(path).fileName(), patternsOf(f)))
            return f;
    return filters.value(0);
}

} // namespace

QString withFilterExtension(const QString& path, const QString& filters, const QString& chosen) {
    if (path.isEmpty())
        return path;
    const QStringList all = filters.split(QStringLiteral(";;"), Qt::SkipEmptyParts);
    QStringList patterns;
    for (const QString& f : all)
        patterns << patternsOf(f);
    if (matchesAny(QFileInfo(path).fileName(), patterns))
        return path;
    QStringList from = patternsOf(chosen);
    if (from.isEmpty() && !all.isEmpty())
        from = patternsOf(all.front());
    const QString extension = from.isEmpty() ? QString() : extensionOf(from.front());
    return path + extension;
}

QString askSaveFileName(QWidget* parent, const QString& title, const QString& suggestion,
                        const QString& filters, QString* chosen) {
    QFileDialog dialog(parent, title, QString(), filters);
    dialog.setAcceptMode(QFileDialog::AcceptSave);
    dialog.setFileMode(QFileDialog::AnyFile);
    const QStringList all = filters.split(QStringLiteral(";;"), Qt::SkipEmptyParts);
    dialog.selectNameFilter(filterFor(suggestion, all));
    if (!suggestion.isEmpty())
        dialog.selectFile(suggestion);
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty())
        return {};
    const QString typed = dialog.selectedFiles().front();
    const QString path = withFilterExtension(typed, filters, dialog.selectedNameFilter());
    // The extension is completed here, not by the dialog's default suffix: that one is set once, while the
    // filter can change (and a native dialog may not apply it). So the dialog asked about the name as typed,
    // not about the one completed.
    if (path != typed && QFileInfo::exists(path) &&
        QMessageBox::question(
            parent, title, QObject::tr("%1 already exists. Replace it?").arg(QDir::toNativeSeparators(path)),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No) != QMessageBox::Yes)
        return {};
    if (chosen != nullptr)
        *chosen = dialog.selectedNameFilter();
    return path;
}

} // namespace stewart::widgets
