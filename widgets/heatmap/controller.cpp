#include "stewart/widgets/heatmap/controller.h"

#include "stewart/io/workspace_json.h"
#include "stewart/widgets/heatmap/labels.h"

#include <QFile>
#include <QMetaObject>
#include <QUndoStack>

#include <cmath>
#include <filesystem>
#include <string>

namespace stewart::widgets {

using workspace::MapAxis;
using workspace::MapResult;
using workspace::MapSpec;

namespace {

bool sameAxis(const MapAxis& a, const MapAxis& b) {
    return a.kind == b.kind && a.pose_index == b.pose_index && a.parameter == b.parameter &&
           a.minimum == b.minimum && a.maximum == b.maximum && a.count == b.count;
}

bool sameDesign(const Design& a, const Design& b) {
    const auto& sa = a.symmetric;
    const auto& sb = b.symmetric;
    return a.kind == b.kind && sa.base_radius == sb.base_radius && sa.platform_radius == sb.platform_radius &&
           sa.base_half_angle == sb.base_half_angle && sa.platform_half_angle == sb.platform_half_angle &&
           a.base_joints == b.base_joints && a.platform_joints == b.platform_joints &&
           a.home_height == b.home_height && a.weighting_length == b.weighting_length &&
           a.limits.leg_length_min == b.limits.leg_length_min &&
           a.limits.leg_length_max == b.limits.leg_length_max &&
           a.limits.joint_angle_max == b.limits.joint_angle_max &&
           a.limits.leg_diameter == b.limits.leg_diameter && a.payload.mass == b.payload.mass &&
           a.payload.inertia == b.payload.inertia &&
           a.requirements.linear_travel_pp == b.requirements.linear_travel_pp &&
           a.requirements.angular_travel_pp == b.requirements.angular_travel_pp &&
           a.requirements.bandwidth == b.requirements.bandwidth;
}

//! The spec with what its axes overwrite in every cell set to fixed values: two specs that normalise alike
//! give the same map.
MapSpec normalised(MapSpec spec) {
    for (const MapAxis* axis : {&spec.x, &spec.y}) {
        if (axis->kind == MapAxis::Kind::DesignParameter)
            axis->parameter->set(spec.design, axis->minimum);
        else if (spec.pose)
            (*spec.pose)[axis->pose_index] = 0.0;
    }
    spec.design.updateJoints();
    return spec;
}

bool sameMap(const MapSpec& a, const MapSpec& b) {
    if (a.metric != b.metric || !sameAxis(a.x, b.x) || !sameAxis(a.y, b.y) ||
        a.pose.has_value() != b.pose.has_value())
        return false;
    const MapSpec na = normalised(a);
    const MapSpec nb = normalised(b);
    return sameDesign(na.design, nb.design) && na.pose == nb.pose;
}

//! Fraction of the cells that are final once the pass of `stride` has finished.
double finishedFraction(int columns, int rows, int stride) {
    if (stride <= 0 || columns <= 0 || rows <= 0)
        return 0.0;
    const double lattice =
        std::ceil(static_cast<double>(columns) / stride) * std::ceil(static_cast<double>(rows) / stride);
    return lattice / (static_cast<double>(columns) * rows);
}

std::filesystem::path toPath(const QString& path) {
    return std::filesystem::path(QFile::encodeName(path).toStdString());
}

Problem problem(const QString& message, const std::string& path = {}) {
    return Problem{"", path, message.toStdString()};
}

} // namespace

HeatmapSettings defaultHeatmapSettings(const DesignDocument& document) {
    HeatmapSettings settings;
    settings.x = *defaultHeatmapAxis("x", document, 128);
    settings.y = *defaultHeatmapAxis("y", document, 128);
    settings.metric = workspace::MapMetric::InverseConditionNumber2;
    return settings;
}

//! What the job reports after each pass: the map (shared with the job, which writes only cells of finer
//! lattices than `stride` from now on) and the stride of the finished pass.
struct HeatmapController::Pass {
    std::shared_ptr<const MapResult> result;
    int stride = 0;
};

//! What the job returns: the map (null when stopped before it started) and whether every cell is computed.
struct HeatmapController::Computed {
    std::shared_ptr<const MapResult> result;
    bool complete = false;
};

HeatmapController::HeatmapController(DesignDocument* document, QObject* parent)
    : QObject(parent), m_document(document), m_settings(defaultHeatmapSettings(*document)),
      m_pool(std::make_unique<WorkerPool>(0)) {
    connect(m_document, &DesignDocument::designChanged, this, &HeatmapController::documentChanged);
    connect(m_document, &DesignDocument::poseChanged, this, &HeatmapController::documentChanged);
    connect(m_document, &DesignDocument::documentReplaced, this, &HeatmapController::documentChanged);
    connect(&m_runner, &JobRunner::discarded, this, &HeatmapController::onDiscarded);
    // The default map once the owner has had its chance to set other settings (which start at once).
    QMetaObject::invokeMethod(
        this,
        [this] {
            if (m_generation == 0)
                startRequest(false);
        },
        Qt::QueuedConnection);
}

HeatmapController::~HeatmapController() = default;

Result<MapSpec> HeatmapController::currentSpec() const {
    Result<MapSpec> out;
    // The core's own checks of an axis (finite, ordered, count, parameter values in range).
    for (const MapAxis* axis : {&m_settings.x, &m_settings.y}) {
        if (axis->kind == MapAxis::Kind::DesignParameter && axis->parameter == nullptr) {
            out.problems.push_back(problem(tr("a design-parameter axis without a parameter")));
            continue;
        }
        auto checked = workspace::makeMapAxis(axis->name(), axis->minimum, axis->maximum, axis->count);
        for (Problem& p : checked.problems) {
            p.path = (axis == &m_settings.x ? "x axis: " : "y axis: ") + p.path;
            out.problems.push_back(std::move(p));
        }
    }
    if (!out.problems.empty())
        return out;
    MapSpec spec{m_document->design(), m_settings.x, m_settings.y, m_settings.metric, std::nullopt};
    const bool designAxis = m_settings.x.kind == MapAxis::Kind::DesignParameter ||
                            m_settings.y.kind == MapAxis::Kind::DesignParameter;
    if (!designAxis || !m_settings.at_home_pose)
        spec.pose = m_document->pose();
    out.problems = workspace::validateMapSpec(spec);
    if (out.problems.empty())
        out.value = std::move(spec);
    return out;
}

double HeatmapController::elapsedSeconds() const {
    return std::chrono::duration<double>(Clock::now() - m_startTime).count();
}

std::pair<double, double> HeatmapController::currentPoint() const {
    return {currentAxisValue(m_settings.x, *m_document), currentAxisValue(m_settings.y, *m_document)};
}

void HeatmapController::setSettings(const HeatmapSettings& settings) {
    m_settings = settings;
    emit settingsChanged();
    emit currentPointChanged();
    // A deliberate change: start now, so that cancel() right after stops this very map.
    startRequest(true);
}

void HeatmapController::setMetric(workspace::MapMetric metric) {
    HeatmapSettings s = m_settings;
    s.metric = metric;
    setSettings(s);
}

void HeatmapController::setResolution(int columns, int rows) {
    HeatmapSettings s = m_settings;
    s.x.count = columns;
    s.y.count = rows;
    setSettings(s);
}

void HeatmapController::setAtHomePose(bool at_home_pose) {
    HeatmapSettings s = m_settings;
    s.at_home_pose = at_home_pose;
    setSettings(s);
}

void HeatmapController::setLive(bool live) {
    m_live = live;
    if (live)
        startRequest(false);
}

void HeatmapController::recompute() {
    startRequest(true);
}

void HeatmapController::cancel() {
    // The running computation reports finished(false); a request still waiting is dropped (onDiscarded).
    if (m_running)
        m_runner.cancel();
}

void HeatmapController::documentChanged() {
    emit currentPointChanged();
    if (m_live)
        startRequest(false);
}

void HeatmapController::startRequest(bool force) {
    Result<MapSpec> spec = currentSpec();
    if (!spec.ok()) {
        m_runner.cancel();
        ++m_generation; // whatever still runs is stale
        m_shownGeneration = m_generation;
        m_requestedSpec.reset();
        m_running = false;
        m_shown.reset();
        m_latest.reset();
        m_shownStride = 0;
        m_progress = 0.0;
        setProblems(std::move(spec.problems));
        emit mapUpdated(0);
        return;
    }
    if (!force && m_requestedSpec && sameMap(*m_requestedSpec, *spec.value))
        return; // the map does not depend on what changed
    setProblems({});
    const quint64 generation = ++m_generation;
    m_requestedSpec = *spec.value;
    m_running = true;
    m_cancelled = false;
    m_progress = 0.0;
    m_latest.reset();
    m_startTime = Clock::now();
    m_timing = HeatmapTiming{};
    m_timing.request = generation;
    m_timing.columns = spec.value->x.count;
    m_timing.rows = spec.value->y.count;
    // Throttled to the latest request: the runner keeps only the newest one waiting, and the running map
    // stops as soon as one waits — but not before its first pass is on its way, so that even a map whose
    // coarse pass takes longer than the interval between two changes keeps following them.
    m_job = m_runner.start<Pass>(
        "heat map",
        [spec = std::move(*spec.value), pool = m_pool.get()](JobControl<Pass>& job) mutable {
            if (job.stopRequested())
                return Computed{};
            auto result = std::make_shared<MapResult>(std::move(spec));
            std::stop_source stop;
            auto stopMap = [&stop] { stop.request_stop(); };
            const std::stop_callback onCancel(job.stopToken(), stopMap);
            std::optional<std::stop_callback<decltype(stopMap)>> onSuperseded;
            const bool complete = workspace::computeMap(
                *result, workspace::MapOptions{}, stop.get_token(),
                [&](const MapResult&, int stride) {
                    job.report(Pass{result, stride});
                    if (!onSuperseded) // from now on (or at once) a newer request stops this map
                        onSuperseded.emplace(job.supersededToken(), stopMap);
                },
                pool);
            return Computed{result, complete};
        },
        [this, generation](const Pass& pass) { onPass(generation, pass.result, pass.stride); },
        [this, generation](JobOutcome<Computed> outcome) {
            const Computed computed = outcome.value.value_or(Computed{});
            onFinished(generation, computed.result, computed.complete, outcome.problems);
        });
    emit started();
}

void HeatmapController::onDiscarded(JobId job) {
    // The latest request was dropped before it ran (cancel() while an older computation still ran).
    if (job != m_job || !m_running)
        return;
    onFinished(m_generation, nullptr, false, {});
}

void HeatmapController::onPass(quint64 generation, const std::shared_ptr<const MapResult>& result,
                               int stride) {
    // A pass of a computation that was superseded still shows, until the newer one has a pass of its own:
    // while a slider moves, the view keeps following.
    if (generation < m_shownGeneration)
        return;
    m_shown = result;
    m_shownGeneration = generation;
    m_shownStride = stride;
    const bool latest = generation == m_generation;
    if (latest)
        m_progress = finishedFraction(result->columns(), result->rows(), stride);
    emit mapUpdated(stride);
    if (latest) {
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - m_startTime).count();
        if (std::isnan(m_timing.first_pass_ms))
            m_timing.first_pass_ms = ms;
        if (stride == 1)
            m_timing.complete_ms = ms;
    }
}

void HeatmapController::onFinished(quint64 generation, const std::shared_ptr<const MapResult>& result,
                                   bool complete, const Problems& problems) {
    if (generation != m_generation)
        return; // superseded: the newer request reports
    m_running = false;
    m_latest = result;
    m_cancelled = !complete && problems.empty();
    if (complete)
        m_progress = 1.0;
    if (!problems.empty())
        setProblems(problems);
    emit finished(complete);
}

void HeatmapController::setProblems(Problems problems) {
    const bool changed = !(problems.empty() && m_problems.empty());
    m_problems = std::move(problems);
    if (changed)
        emit problemsChanged();
}

Problems HeatmapController::moveToCell(int column, int row) {
    if (!m_shown)
        return {problem(tr("there is no map yet"))};
    if (column < 0 || row < 0 || column >= m_shown->columns() || row >= m_shown->rows())
        return {problem(tr("cell (%1, %2) is outside the map").arg(column).arg(row))};
    Result<MapSpec> now = currentSpec();
    if (!now.ok())
        return now.problems;
    // The grid that was clicked, on the document as it is now.
    MapSpec spec = std::move(*now.value);
    spec.x = m_shown->spec().x;
    spec.y = m_shown->spec().y;
    Design design;
    Pose pose;
    if (!workspace::cellDesignAndPose(spec, column, row, design, pose))
        return {problem(tr("the design at this cell is not valid (%1)")
                            .arg(reasonDescription(workspace::kInvalidDesign, nullptr, m_system)))};

    struct ParameterEdit {
        const ParameterSpec* spec;
        double value;
    };
    std::vector<ParameterEdit> parameters;
    for (const MapAxis* axis : {&spec.x, &spec.y})
        if (axis->kind == MapAxis::Kind::DesignParameter) {
            const double value = axis->parameter->get(design);
            if (value != axis->parameter->get(m_document->design()))
                parameters.push_back({axis->parameter, value});
        }
    const Pose home = design.homePose();
    Pose offset;
    for (int k = 0; k < 6; ++k)
        offset[k] = pose[k] - home[k];
    const bool movePose = offset != m_document->poseOffset();
    const int edits = static_cast<int>(parameters.size()) + (movePose ? 1 : 0);
    if (edits == 0)
        return {};

    QString where;
    for (const MapAxis* axis : {&spec.x, &spec.y}) {
        const double value = axis == &spec.x ? spec.x.value(column) : spec.y.value(row);
        where += (where.isEmpty() ? QString() : QStringLiteral(", ")) + heatmapAxisLabel(*axis) +
                 QStringLiteral(" = ") + formatQuantity(value, heatmapAxisUnit(*axis, m_system));
    }
    const QString text = tr("Move to map cell %1").arg(where);
    QUndoStack* undo = m_document->undoStack();
    // One undo step: the edits share a gesture and, when there are several, a macro.
    const quint64 gesture = m_document->newGesture();
    if (edits > 1)
        undo->beginMacro(text);
    Problems problems;
    for (const ParameterEdit& edit : parameters)
        if (auto p = m_document->setParameter(*edit.spec, edit.value, gesture))
            problems.push_back(*p);
    if (movePose && problems.empty())
        m_document->setPoseOffset(offset, text);
    if (edits > 1)
        undo->endMacro();
    return problems;
}

Problems HeatmapController::exportCsv(const QString& path, bool overwrite) const {
    if (!m_shown)
        return {problem(tr("there is no map to export"), path.toStdString())};
    if (!m_shown->complete())
        return {problem(tr("the map is not complete yet (%1 % of its cells computed); let it finish first")
                            .arg(std::round(finishedFraction(m_shown->columns(), m_shown->rows(),
                                                             m_shown->completedStride()) *
                                            100.0)),
                        path.toStdString())};
    // Streamed through the core's writer (as stewart-cli map --csv): the largest map's CSV is never held
    // whole.
    const workspace::MapResult& shown = *m_shown;
    return writeFileAtomically(
        toPath(path), [&shown](const TextSink& sink) { writeMapCsv(shown, sink); }, overwrite);
}

} // namespace stewart::widgets
