#include "stewart/widgets/document/design_document.h"

#include "undo_commands.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>

namespace stewart::widgets {

namespace {

std::filesystem::path toPath(const QString& path) {
    return {QFile::encodeName(path).toStdString()};
}

QString qstr(std::string_view text) {
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

} // namespace

DesignDocument::DesignDocument(QObject* parent)
    : QObject(parent), m_design(tabletopDesign()),
      m_kept(std::make_shared<const nlohmann::ordered_json>(nlohmann::ordered_json::object())) {
    connect(&m_undo, &QUndoStack::indexChanged, this, &DesignDocument::updateModified);
    connect(&m_undo, &QUndoStack::cleanChanged, this, &DesignDocument::updateModified);
    evaluate();
}

DesignDocument::~DesignDocument() {
    // The commands point at this document: drop them before the members they use go away.
    m_undo.clear();
}

Pose DesignDocument::pose() const {
    Pose q = m_offset;
    q.z += m_design.home_height;
    return q;
}

std::array<bool, 6> DesignDocument::violatedLegs() const {
    std::array<bool, 6> violated{};
    for (const Violation& v : m_violations)
        for (int leg : {v.leg, v.other_leg})
            if (leg >= 1 && leg <= kLegCount)
                violated[static_cast<std::size_t>(leg - 1)] = true;
    return violated;
}

QString DesignDocument::displayName() const {
    return m_path.isEmpty() ? tr("Untitled") : QFileInfo(m_path).fileName();
}

std::optional<Problem> DesignDocument::setParameter(const ParameterSpec& spec, double value,
                                                    quint64 gesture) {
    Design after = m_design;
    if (auto problem = stewart::setParameter(after, spec, value))
        return problem;
    if (spec.get(after) == spec.get(m_design) && isPresent(spec, after) == isPresent(spec, m_design))
        return std::nullopt; // nothing changes: no undo step
    m_undo.push(new DesignEditCommand(this, m_design, after, qstr(spec.name), gesture,
                                      tr("Set %1").arg(qstr(spec.label))));
    return std::nullopt;
}

void DesignDocument::clearParameter(const ParameterSpec& spec) {
    if (!spec.optional || spec.clear == nullptr || !isPresent(spec, m_design))
        return;
    Design after = m_design;
    spec.clear(after);
    m_undo.push(new DesignEditCommand(this, m_design, after, qstr(spec.name), 0,
                                      tr("Clear %1").arg(qstr(spec.label))));
}

Problems DesignDocument::setJointCoordinate(JointSide side, int leg, int axis, double value) {
    Design after = m_design;
    if (Problems problems = stewart::setJointCoordinate(after, side, leg, axis, value); !problems.empty())
        return problems;
    if (after.base_joints == m_design.base_joints && after.platform_joints == m_design.platform_joints)
        return {}; // nothing changes: no undo step
    const QString which = side == JointSide::Base ? QStringLiteral("b%1") : QStringLiteral("a%1");
    const QString target = which.arg(leg + 1) + QLatin1Char('.') + QLatin1Char("xyz"[axis]);
    m_undo.push(new DesignEditCommand(this, m_design, after, target, 0, tr("Move joint %1").arg(target)));
    return {};
}

void DesignDocument::setGeometryKind(GeometryKind kind) {
    if (kind == m_design.kind)
        return;
    Design after = m_design;
    after.kind = kind;
    after.updateJoints();
    m_undo.push(new DesignEditCommand(this, m_design, after, QStringLiteral("kind"), 0,
                                      kind == GeometryKind::General ? tr("Make geometry general")
                                                                    : tr("Make geometry symmetric")));
}

Problems DesignDocument::setDesign(const Design& after, const QString& text) {
    Problems problems = validate(after);
    if (!problems.empty())
        return problems;
    m_undo.push(new DesignEditCommand(this, m_design, after, QStringLiteral("design"), 0, text));
    return {};
}

void DesignDocument::setName(const QString& name) {
    if (name.toStdString() == m_design.name)
        return;
    Design after = m_design;
    after.name = name.toStdString();
    m_undo.push(new DesignEditCommand(this, m_design, after, QStringLiteral("name"), 0, tr("Rename design")));
}

void DesignDocument::setPoseCoordinate(int index, double value, quint64 gesture) {
    if (index < 0 || index > 5 || !std::isfinite(value))
        return;
    Pose after = m_offset;
    after[index] = value;
    if (after == m_offset)
        return;
    m_undo.push(new PoseEditCommand(
        this, m_offset, after, index, gesture,
        tr("Move platform %1").arg(qstr(kPoseCoordinates[static_cast<size_t>(index)].name))));
}

void DesignDocument::setPoseOffset(const Pose& offset, const QString& text) {
    if (offset == m_offset || !isFinite(offset))
        return;
    m_undo.push(new PoseEditCommand(this, m_offset, offset, -1, 0, text));
}

void DesignDocument::goHome() {
    setPoseOffset(Pose{}, tr("Go to home pose"));
}

DesignDocument::LegDrive DesignDocument::driveLegLengths(const Vector6& lengths, quint64 gesture) {
    LegDrive drive;
    const Vector6& now = m_evaluation.legs.lengths;
    if (!lengths.allFinite() || (lengths.array() <= 0.0).any())
        return drive; // InvalidPath: nothing moves
    if (lengthsViolateTriangleInequality(m_design, lengths)) {
        drive.impossible = true; // no pose has them: nothing moves
        return drive;
    }
    if (lengths == now) {
        drive.status = ContinuationStatus::Completed;
        drive.reached = 1.0;
        drive.inverse_condition_number_2 = m_evaluation.inverse_condition_number_2;
        return drive;
    }
    const std::array<Vector6, 2> waypoints{now, lengths};
    const ContinuationOptions options;
    const ContinuationResult path = followAssemblyMode(m_design, waypoints, pose(), options);
    drive.status = path.status;
    if (path.points.size() < 2)
        return drive; // stopped where it started: nothing moves, no undo step
    // The drive never ends further into a singularity than it started: a point above the κ limit is kept
    // only while κ is not above its value at the start (a drive that stopped there may then lead away).
    const double start_inverse = path.points.front().inverse_condition_number_2;
    const double floor = std::min(1.0 / options.condition_number_2_limit, start_inverse);
    std::size_t end = path.points.size() - 1;
    while (end > 0 && path.points[end].inverse_condition_number_2 < floor)
        --end;
    if (end == 0)
        return drive;
    const ContinuationPoint& last = path.points[end];
    drive.reached = std::clamp(last.s, 0.0, 1.0);
    drive.inverse_condition_number_2 = last.inverse_condition_number_2;
    Pose after = last.pose;
    after.z -= m_design.home_height;
    // Leg-length targets are kept apart from the pose coordinates (0..5) so drags never merge across them.
    constexpr int kLegLengthTarget = 6;
    if (isFinite(after) && !(after == m_offset))
        m_undo.push(
            new PoseEditCommand(this, m_offset, after, kLegLengthTarget, gesture, tr("Drive leg lengths")));
    return drive;
}

void DesignDocument::reset(const DesignFile& file) {
    replace(file, QString());
}

Problems DesignDocument::open(const QString& path) {
    Result<DesignFile> result = readDesignFile(toPath(path));
    if (!result.ok()) {
        if (result.problems.empty())
            result.problems.push_back(Problem{path.toStdString(), "", "could not be read"});
        return result.problems;
    }
    replace(std::move(*result.value), QFileInfo(path).absoluteFilePath());
    return {};
}

Problems DesignDocument::save() {
    if (m_path.isEmpty())
        return {Problem{"", "", "the document has no file name yet; use Save As"}};
    return saveAs(m_path);
}

Problems DesignDocument::saveAs(const QString& path) {
    Problems problems = writeDesignFile(toPath(path), designFile(), true);
    if (!problems.empty())
        return problems;
    const QString absolute = QFileInfo(path).absoluteFilePath();
    if (absolute != m_path) {
        m_path = absolute;
        emit filePathChanged(m_path);
    }
    m_undo.setClean();
    updateModified();
    return {};
}

Problems DesignDocument::revert() {
    if (m_path.isEmpty())
        return {Problem{"", "", "the document has never been saved; there is nothing to revert to"}};
    return open(m_path);
}

void DesignDocument::restore(const DesignFile& file, const QString& path, const Pose& offset) {
    replace(file, path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath());
    if (isFinite(offset) && offset != m_offset)
        applyPoseOffset(offset);
    markModified();
}

void DesignDocument::markModified() {
    m_undo.resetClean();
    updateModified();
}

void DesignDocument::applyDesign(const Design& design) {
    m_design = design;
    emit designChanged();
    evaluate();
    emit evaluationChanged();
}

void DesignDocument::applyPoseOffset(const Pose& offset) {
    m_offset = offset;
    emit poseChanged();
    evaluate();
    emit evaluationChanged();
}

void DesignDocument::evaluate() {
    m_violations.clear();
    evaluatePose(m_design, pose(), m_evaluation, ConditionMetric::Both);
    collectViolations(m_design, m_evaluation.legs, m_violations);
    m_strokeFractions = strokeFraction(m_design, m_evaluation.legs);
}

void DesignDocument::updateModified() {
    // Modified when a design-changing command lies between the saved state and the current one. Pose steps
    // are undoable but are not saved, so they alone do not make the document modified.
    bool modified = false;
    const int clean = m_undo.cleanIndex();
    const int index = m_undo.index();
    if (clean < 0) {
        modified = true;
    } else {
        for (int i = std::min(clean, index); i < std::max(clean, index); ++i) {
            const auto* command = dynamic_cast<const DocumentCommand*>(m_undo.command(i));
            if (command == nullptr || command->changesDesign()) {
                modified = true;
                break;
            }
        }
    }
    if (modified != m_modified) {
        m_modified = modified;
        emit modifiedChanged(m_modified);
    }
}

void DesignDocument::replace(DesignFile file, const QString& path) {
    m_undo.clear();
    // A replaced document is clean. QUndoStack::clear() of an empty stack returns early and would keep a
    // clean index that markModified() reset, leaving a reloaded file marked modified.
    m_undo.setClean();
    m_design = std::move(file.design);
    m_kept = std::make_shared<const nlohmann::ordered_json>(std::move(file.document));
    m_offset = Pose{};
    const bool pathChanged = path != m_path;
    m_path = path;
    evaluate();
    emit documentReplaced();
    emit designChanged();
    emit poseChanged();
    emit evaluationChanged();
    if (pathChanged)
        emit filePathChanged(m_path);
    updateModified();
}

QString formatProblems(const Problems& problems) {
    QStringList lines;
    for (const Problem& p : problems)
        lines << QString::fromStdString(formatProblem(p));
    return lines.join(QLatin1Char('\n'));
}

QString findShippedDesign(const QString& fileName) {
    QStringList folders;
    const QString appDir = QCoreApplication::applicationDirPath();
    if (!appDir.isEmpty())
        folders << appDir + QStringLiteral("/../share/stewart-designer/designs");
#ifdef STEWART_SHIPPED_DESIGNS_DIR
    folders << QStringLiteral(STEWART_SHIPPED_DESIGNS_DIR);
#endif
    for (const QString& folder : folders) {
        const QFileInfo info(QDir(folder).filePath(fileName));
        if (info.isFile())
            return info.canonicalFilePath();
    }
    return {};
}

DesignFile tabletopDesignFile() {
    const QString path = findShippedDesign(QStringLiteral("tabletop-sos.stewart.json"));
    if (!path.isEmpty()) {
        Result<DesignFile> result = readDesignFile(toPath(path));
        if (result.ok())
            return std::move(*result.value);
    }
    DesignFile file;
    file.design = tabletopDesign();
    return file;
}

} // namespace stewart::widgets
