#include "stewart/widgets/workspace/shape_controller.h"

#include "stewart/widgets/panels/display_units.h"
#include "stewart/widgets/panels/format.h"

#include <algorithm>
#include <string>

namespace stewart::widgets {

namespace {

bool sameOrientation(const Pose& a, const Pose& b) {
    return a.rx == b.rx && a.ry == b.ry && a.rz == b.rz;
}

//! The grid grown from `pose`, or from the home position at its orientation when `pose` is not reachable.
Result<workspace::WorkspaceGrid> computeGrid(const Design& design, const Pose& pose, int resolution,
                                             const std::stop_token& stop, WorkerPool* pool) {
    workspace::WorkspaceGridOptions options;
    options.resolution = resolution;
    Result<workspace::WorkspaceGrid> r = workspace::sampleWorkspaceGrid(design, pose, options, stop, pool);
    if (r.ok() || r.problems.size() != 1 || r.problems.front().path != "pose")
        return r;
    Pose home = design.homePose();
    home.rx = pose.rx, home.ry = pose.ry, home.rz = pose.rz;
    Result<workspace::WorkspaceGrid> fallback =
        workspace::sampleWorkspaceGrid(design, home, options, stop, pool);
    if (!fallback.ok() && !fallback.problems.empty() && fallback.problems.front().path == "pose") {
        const double deg = unitSpec(Dimension::Angle).scale; // the message is in engineering units
        fallback.problems.front().message =
            "the home position at orientation (rx, ry, rz) = (" + formatValue(pose.rx * deg) + ", " +
            formatValue(pose.ry * deg) + ", " + formatValue(pose.rz * deg) +
            ") deg, like the current pose, is " + fallback.problems.front().message;
    }
    return fallback;
}

} // namespace

WorkspaceShapeController::WorkspaceShapeController(DesignDocument* document, const DisplayUnits* units,
                                                   QObject* parent)
    : QObject(parent), m_document(document), m_units(units), m_pool(std::make_unique<WorkerPool>()),
      m_runner(JobRunner::WhenSuperseded::Finish) {
    connect(document, &DesignDocument::designChanged, this, [this] { documentChanged(true); });
    connect(document, &DesignDocument::documentReplaced, this, [this] { documentChanged(true); });
    connect(document, &DesignDocument::poseChanged, this, [this] { documentChanged(false); });
    connect(&m_runner, &JobRunner::started, this, &WorkspaceShapeController::summaryChanged);
    if (m_units != nullptr)
        connect(m_units, &DisplayUnits::changed, this, &WorkspaceShapeController::summaryChanged);
}

WorkspaceShapeController::~WorkspaceShapeController() = default;

void WorkspaceShapeController::setDisplay(WorkspaceDisplay display) {
    if (display == m_display)
        return;
    m_display = display;
    if (display == WorkspaceDisplay::Hidden)
        m_runner.cancel(); // the running result is dropped when it arrives; m_stale stays as it is
    else if (m_stale || !m_grid)
        request();
    emit shapeChanged();
    emit summaryChanged();
}

void WorkspaceShapeController::setResolution(int resolution) {
    resolution = std::clamp(resolution, 4, workspace::kMaxGridResolution);
    if (resolution == m_resolution)
        return;
    m_resolution = resolution;
    m_stale = true;
    request();
}

void WorkspaceShapeController::documentChanged(bool design_changed) {
    // A move at the same orientation keeps the grid, unless the latest request failed: the new position
    // may be a reachable one to grow it from.
    if (!design_changed && m_problems.empty() && sameOrientation(m_orientation, m_document->pose()))
        return;
    m_stale = true;
    request();
}

void WorkspaceShapeController::request() {
    if (m_display == WorkspaceDisplay::Hidden)
        return;
    m_orientation = m_document->pose();
    m_latest = m_runner.start(
        "workspace",
        [design = m_document->design(), pose = m_document->pose(), resolution = m_resolution,
         pool = m_pool.get()](const JobControl<NoProgress>& job) {
            return computeGrid(design, pose, resolution, job.stopToken(), pool);
        },
        [this](JobOutcome<Result<workspace::WorkspaceGrid>> outcome) { finished(std::move(outcome)); });
    emit summaryChanged();
}

void WorkspaceShapeController::finished(JobOutcome<Result<workspace::WorkspaceGrid>> outcome) {
    ++m_computations;
    // A failure of the job itself (an exception) is shown like the core's problems.
    Result<workspace::WorkspaceGrid> r =
        outcome.ok() ? std::move(*outcome.value) : Result<workspace::WorkspaceGrid>{};
    if (!outcome.ok())
        r.problems = std::move(outcome.problems);
    const bool used =
        m_display != WorkspaceDisplay::Hidden && !outcome.stopped && !(r.ok() && r.value->cancelled);
    if (used) {
        if (r.ok()) {
            m_grid = std::make_shared<const workspace::WorkspaceGrid>(std::move(*r.value));
            m_problems.clear();
        } else {
            m_grid.reset();
            m_problems = std::move(r.problems);
        }
        if (outcome.id == m_latest)
            m_stale = false; // else the newest request waits and will be shown next
        emit shapeChanged();
    }
    emit summaryChanged();
}

QString WorkspaceShapeController::summary() const {
    if (m_display == WorkspaceDisplay::Hidden)
        return {};
    if (!m_problems.empty())
        return tr("Workspace not drawn: %1").arg(toQString(formatProblem(m_problems.front())));
    if (!m_grid)
        return tr("Workspace: computing…");
    const workspace::WorkspaceGrid& g = *m_grid;
    const UnitSystem system = m_units != nullptr ? m_units->system() : UnitSystem::Engineering;
    const DisplayUnit deg = degrees(system, 2);
    const DisplayUnit volume = displayUnit(Dimension::Volume, system, 3);
    return tr("Workspace at rx %1, ry %2, rz %3: %4 reachable nodes, ≈ %5 (grid %6 × %7 × %8, "
              "spacing %9)%10")
        .arg(formatQuantity(g.pose.rx, deg), formatQuantity(g.pose.ry, deg), formatQuantity(g.pose.rz, deg))
        .arg(g.reachable_nodes)
        .arg(formatNumber(g.nodeVolume() * volume.scale, 3) + QLatin1Char(' ') + volume.symbol)
        .arg(g.counts[0])
        .arg(g.counts[1])
        .arg(g.counts[2])
        .arg(formatQuantity(g.spacing, millimetres(system, 2)))
        .arg(isRunning() ? tr(", updating…") : QString());
}

} // namespace stewart::widgets
