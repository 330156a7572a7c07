#pragma once
// Runs the built stewart-cli and parses its output (shared by the CLI test sources).

#include <nlohmann/json.hpp>

#include <QProcess>
#include <QString>
#include <QStringList>

namespace stewart::testing {

struct CliRun {
    int exit_code = -1;
    QString out;
    QString err;
    [[nodiscard]] nlohmann::json json() const { return nlohmann::json::parse(out.toStdString()); }
};

inline QString cliPath() {
    return QStringLiteral(STEWART_BINARY_DIR "/app/stewart-cli");
}
inline QString shippedDesign() {
    return QStringLiteral(STEWART_SOURCE_DIR "/resources/designs/tabletop-sos.stewart.json");
}

inline CliRun runCli(const QStringList& args) {
    QProcess p;
    p.start(cliPath(), args);
    CliRun r;
    if (!p.waitForFinished(60000))
        return r;
    r.exit_code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

} // namespace stewart::testing
