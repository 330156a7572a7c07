#include "stewart/widgets/document/autosave.h"

#include "stewart/model/parameters.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <QUuid>

#include <cmath>
#include <filesystem>
#include <memory>

namespace stewart::widgets {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kRecoveryFormat = "stewart-designer/recovery";
constexpr int kRecoveryVersion = 1;
const QString kRecoverySuffix = QStringLiteral(".recovery.json");
const QString kLockSuffix = QStringLiteral(".lock");

std::filesystem::path toPath(const QString& path) {
    return std::filesystem::path(path.toStdU16String());
}

QString lockPathOf(const QString& recoveryPath) {
    QString base = recoveryPath;
    base.chop(kRecoverySuffix.size());
    return base + kLockSuffix;
}

//! What an autosave writes, taken on the GUI thread: small values copied, the file's kept document (up to
//! 4 MiB of unknown keys) shared, never copied — DesignDocument replaces it whole, never changes it.
struct RecoverySnapshot {
    std::string source_path;
    std::string display_name;
    std::string saved_at;
    Pose pose_offset{};
    Design design;
    std::shared_ptr<const Json> kept;
};

RecoverySnapshot snapshotOf(const DesignDocument& document, const QDateTime& now) {
    return RecoverySnapshot{document.filePath().toStdString(),
                            document.displayName().toStdString(),
                            now.toString(Qt::ISODateWithMs).toStdString(),
                            document.poseOffset(),
                            document.design(),
                            document.keptDocument()};
}

//! The recovery file's text (on the worker): "design" is the design file as Save writes it
//! (serializeDesign: designToJson, invalid UTF-8 replaced).
std::string recoveryText(const RecoverySnapshot& snapshot) {
    Json root = Json::object();
    root["format"] = kRecoveryFormat;
    root["version"] = kRecoveryVersion;
    root["source_path"] = snapshot.source_path;
    root["display_name"] = snapshot.display_name;
    root["saved_at"] = snapshot.saved_at;
    Json pose = Json::array();
    for (int k = 0; k < 6; ++k)
        pose.push_back(snapshot.pose_offset[k]);
    root["pose_offset"] = pose;
    root["design"] = designToJson(snapshot.design, *snapshot.kept);
    return root.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

Problem problemIn(const QString& path, std::string message) {
    return Problem{path.toStdString(), "", std::move(message)};
}

//! `value` in the row's display unit, with the unit: "250 mm".
QString displayValue(const ParameterSpec& spec, double value) {
    return QStringLiteral("%1 %2")
        .arg(value * spec.display_scale, 0, 'g', 6)
        .arg(QString::fromUtf8(spec.display_unit.data(), static_cast<qsizetype>(spec.display_unit.size())))
        .trimmed();
}

} // namespace

QString defaultRecoveryFolder() {
    QString state = qEnvironmentVariable("XDG_STATE_HOME");
#ifdef Q_OS_UNIX
    if (state.isEmpty())
        state = QDir::homePath() + QStringLiteral("/.local/state");
#endif
    if (state.isEmpty())
        return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) +
               QStringLiteral("/recovery");
    return state + QStringLiteral("/stewart-designer/recovery");
}

std::optional<Recovery> readRecovery(const QString& path, Problems& problems) {
    QFile in(path);
    if (!in.open(QIODevice::ReadOnly)) {
        problems.push_back(problemIn(path, "cannot be read: " + in.errorString().toStdString()));
        return std::nullopt;
    }
    if (in.size() > static_cast<qint64>(2 * kMaxDesignFileBytes)) {
        problems.push_back(problemIn(path, "is larger than a recovery file can be"));
        return std::nullopt;
    }
    const QByteArray bytes = in.readAll();
    const Json root = Json::parse(bytes.begin(), bytes.end(), nullptr, false);
    if (!root.is_object() || root.value("format", "") != kRecoveryFormat ||
        root.value("version", 0) != kRecoveryVersion || !root.contains("design") ||
        !root["pose_offset"].is_array() || root["pose_offset"].size() != 6) {
        problems.push_back(problemIn(path, "is not a recovery file of this version"));
        return std::nullopt;
    }
    Recovery r;
    r.recovery_path = path;
    r.source_path = QString::fromStdString(root.value("source_path", ""));
    r.display_name = QString::fromStdString(root.value("display_name", ""));
    r.saved_at = QDateTime::fromString(QString::fromStdString(root.value("saved_at", "")), Qt::ISODateWithMs);
    for (int i = 0; i < 6; ++i) {
        const Json& v = root["pose_offset"][static_cast<size_t>(i)];
        r.pose_offset[i] = v.is_number() ? v.get<double>() : 0.0;
        if (!std::isfinite(r.pose_offset[i]))
            r.pose_offset[i] = 0.0;
    }
    Result<DesignFile> design = parseDesign(root["design"].dump(), path.toStdString());
    if (!design.ok()) {
        problems.insert(problems.end(), design.problems.begin(), design.problems.end());
        return std::nullopt;
    }
    r.file = std::move(*design.value);
    return r;
}

void removeRecovery(const QString& recoveryPath) {
    QFile::remove(recoveryPath);
    QFile::remove(lockPathOf(recoveryPath));
}

std::vector<Recovery> orphanedRecoveries(const QString& folder, Problems& problems) {
    std::vector<Recovery> found;
    const QDir dir(folder);
    const QFileInfoList files =
        dir.entryInfoList({QStringLiteral("*") + kRecoverySuffix}, QDir::Files, QDir::Time | QDir::Reversed);
    for (const QFileInfo& info : files) {
        // The owner still runs while its lock is held; tryLock takes a stale lock (its process is gone).
        QLockFile lock(lockPathOf(info.absoluteFilePath()));
        lock.setStaleLockTime(0); // stale only when its process is gone, never from its age
        if (!lock.tryLock(0))
            continue;
        lock.unlock();
        if (auto r = readRecovery(info.absoluteFilePath(), problems))
            found.push_back(std::move(*r));
    }
    return found;
}

QStringList describeDifferences(const Design& recovered, const Design& onDisk) {
    QStringList lines;
    if (recovered.name != onDisk.name)
        lines << QObject::tr("name: “%1” on disk, “%2” recovered")
                     .arg(QString::fromStdString(onDisk.name), QString::fromStdString(recovered.name));
    if (recovered.kind != onDisk.kind)
        lines << QObject::tr("geometry kind differs");
    for (const ParameterSpec& spec : designParameters()) {
        if (!appliesTo(spec, recovered.kind) && !appliesTo(spec, onDisk.kind))
            continue;
        const double a = spec.get(onDisk), b = spec.get(recovered);
        if (a == b)
            continue;
        lines << QStringLiteral("%1: %2 on disk, %3 recovered")
                     .arg(QString::fromUtf8(spec.json_path.data(),
                                            static_cast<qsizetype>(spec.json_path.size())),
                          displayValue(spec, a), displayValue(spec, b));
    }
    if (recovered.kind == GeometryKind::General && onDisk.kind == GeometryKind::General) {
        for (int leg = 0; leg < 6; ++leg) {
            if (recovered.base_joints.col(leg) != onDisk.base_joints.col(leg))
                lines << QObject::tr("base joint %1 moved").arg(leg + 1);
            if (recovered.platform_joints.col(leg) != onDisk.platform_joints.col(leg))
                lines << QObject::tr("platform joint %1 moved").arg(leg + 1);
        }
    }
    return lines;
}

Autosave::Autosave(DesignDocument* document, const QString& folder, QObject* parent)
    : QObject(parent), m_document(document), m_folder(QDir(folder).absolutePath()),
      m_writer(std::make_unique<JobRunner>()) {
    m_timer.setSingleShot(true);
    m_timer.setInterval(kDefaultDelayMs);
    connect(&m_timer, &QTimer::timeout, this, &Autosave::timerFired);

    const QString instance = QUuid::createUuid().toString(QUuid::WithoutBraces);
    m_recoveryPath = QDir(m_folder).filePath(instance + kRecoverySuffix);
    if (!QDir().mkpath(m_folder)) {
        m_lastProblem = tr("the recovery folder %1 cannot be made").arg(m_folder);
    } else {
        auto lock = std::make_unique<QLockFile>(lockPathOf(m_recoveryPath));
        lock->setStaleLockTime(0); // never stale while this process runs, however long
        if (lock->tryLock(0))
            m_lock = std::move(lock);
        else
            m_lastProblem = tr("the recovery lock %1 cannot be taken").arg(lockPathOf(m_recoveryPath));
    }

    connect(document, &DesignDocument::designChanged, this, &Autosave::documentChanged);
    connect(document, &DesignDocument::poseChanged, this, &Autosave::documentChanged);
    connect(document, &DesignDocument::filePathChanged, this, &Autosave::documentChanged);
    connect(document, &DesignDocument::modifiedChanged, this, [this](bool modified) {
        if (!modified)
            discard(); // saved, reverted, replaced or undone back to the file: nothing to recover
        else
            documentChanged();
    });
}

Autosave::~Autosave() {
    m_writer.reset(); // waits for a write in progress; its handler never runs
    QFile::remove(m_recoveryPath);
    if (m_lock)
        m_lock->unlock();
}

void Autosave::documentChanged() {
    if (isActive() && m_document->isModified())
        m_timer.start();
}

void Autosave::timerFired() {
    // Not in the middle of a drag: one write when it ends.
    if (QApplication::mouseButtons() != Qt::NoButton) {
        m_timer.start();
        return;
    }
    saveNow();
}

void Autosave::saveNow() {
    m_timer.stop();
    if (!isActive() || !m_document->isModified())
        return;
    const QDateTime now = QDateTime::currentDateTime();
    auto snapshot = std::make_shared<const RecoverySnapshot>(snapshotOf(*m_document, now));
    const std::filesystem::path path = toPath(m_recoveryPath);
    const quint64 generation = m_generation;
    m_writing = true;
    m_writer->start(
        "autosave",
        [path, snapshot = std::move(snapshot)](JobControl<NoProgress>&) {
            return writeFileAtomically(path, recoveryText(*snapshot), true);
        },
        [this, now, generation](JobOutcome<Problems> outcome) {
            m_writing = m_writer->hasPending();
            const Problems problems = outcome.ok() ? *outcome.value : outcome.problems;
            if (generation != m_generation) {
                // Saved or discarded while this was being written: what it wrote is not unsaved work.
                QFile::remove(m_recoveryPath);
                return;
            }
            m_lastProblem = problems.empty() ? QString() : formatProblems(problems);
            if (problems.empty())
                m_lastWrite = now;
            emit written(problems.empty());
        });
}

void Autosave::discard() {
    m_timer.stop();
    ++m_generation;
    QFile::remove(m_recoveryPath);
}

} // namespace stewart::widgets
