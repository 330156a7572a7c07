#include "stewart/workspace/map.h"
#include "stewart/support/limits.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

namespace stewart::workspace {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

} // namespace

std::string_view MapAxis::name() const {
    if (kind == Kind::DesignParameter)
        return parameter ? parameter->name : std::string_view{};
    return kPoseCoordinateNames[static_cast<size_t>(pose_index)];
}

std::string_view MapAxis::unit() const {
    if (kind == Kind::DesignParameter)
        return parameter ? parameter->si_unit : std::string_view{};
    return pose_index < 3 ? "m" : "rad";
}

double MapAxis::value(int k) const {
    if (count <= 1)
        return minimum;
    if (k == count - 1)
        return maximum;
    return minimum + (maximum - minimum) * (static_cast<double>(k) / static_cast<double>(count - 1));
}

Result<MapAxis> makeMapAxis(std::string_view name, double minimum, double maximum, int count) {
    Result<MapAxis> r;
    const std::string path(name);
    auto problem = [&](const std::string& message) { r.problems.push_back(Problem{"", path, message}); };
    MapAxis axis;
    if (const int k = poseCoordinateIndex(name); k >= 0) {
        axis.kind = MapAxis::Kind::PoseCoordinate;
        axis.pose_index = k;
    } else if (const ParameterSpec* spec = findParameter(name)) {
        axis.kind = MapAxis::Kind::DesignParameter;
        axis.parameter = spec;
    } else {
        problem("unknown axis: expected a pose coordinate (x y z rx ry rz) or a design parameter name");
        return r;
    }
    if (!std::isfinite(minimum) || !std::isfinite(maximum))
        problem("the range must be finite, got " + formatValue(minimum) + " to " + formatValue(maximum));
    else if (minimum > maximum)
        problem("the minimum " + formatValue(minimum) + " is greater than the maximum " +
                formatValue(maximum));
    else if (count > 1 && minimum == maximum)
        problem("the range is empty (minimum = maximum = " + formatValue(minimum) + ") for " +
                std::to_string(count) + " values; give a range or a count of 1");
    if (count < 1 || count > kMaxMapAxisCount)
        problem("the number of values must be between 1 and " + std::to_string(kMaxMapAxisCount) + ", got " +
                std::to_string(count));
    if (axis.parameter && r.problems.empty())
        for (double v : {minimum, maximum})
            if (auto p = checkParameter(*axis.parameter, v))
                problem("value " + formatValue(v) + " out of range: " + p->message);
    if (!r.problems.empty())
        return r;
    axis.minimum = minimum;
    axis.maximum = maximum;
    axis.count = count;
    r.value = axis;
    return r;
}

Problems validateMapSpec(const MapSpec& spec) {
    Problems out = validate(spec.design);
    if (spec.x.name() == spec.y.name())
        out.push_back({"", std::string(spec.y.name()),
                       "the two axes must differ, both are " + std::string(spec.x.name())});
    for (const MapAxis* axis : {&spec.x, &spec.y}) {
        if (axis->kind == MapAxis::Kind::DesignParameter && !axis->parameter)
            out.push_back({"", "", "a design-parameter axis without a parameter"});
        else if (axis->kind == MapAxis::Kind::DesignParameter && axis->parameter->symmetric_only &&
                 spec.design.kind != GeometryKind::Symmetric)
            out.push_back({"", std::string(axis->name()),
                           "applies only to a symmetric geometry; this design is general"});
        if (axis->count < 1 || axis->count > kMaxMapAxisCount)
            out.push_back({"", std::string(axis->name()),
                           "the number of values must be between 1 and " + std::to_string(kMaxMapAxisCount)});
    }
    if (spec.pose && !isFinite(*spec.pose))
        out.push_back({"", "pose", "must be finite"});
    return out;
}

MapResult::MapResult(MapSpec spec) : spec_(std::move(spec)) {
    const size_t cells =
        static_cast<size_t>(std::max(0, spec_.x.count)) * static_cast<size_t>(std::max(0, spec_.y.count));
    values_.assign(cells, kNaN);
    reasons_.assign(cells, kReachable);
}

std::optional<std::pair<int, int>> MapResult::previewCell(int column, int row) const {
    const int s = completedStride();
    if (s == 0)
        return std::nullopt;
    return std::pair{column - column % s, row - row % s};
}

double MapResult::previewValue(int column, int row) const {
    const auto cell = previewCell(column, row);
    return cell ? value(cell->first, cell->second) : kNaN;
}

ReasonMask MapResult::previewReasons(int column, int row) const {
    const auto cell = previewCell(column, row);
    return cell ? reasons(cell->first, cell->second) : ReasonMask{kReachable};
}

namespace {

void setAxis(const MapAxis& axis, double value, Design& design, Pose& pose) {
    if (axis.kind == MapAxis::Kind::DesignParameter)
        axis.parameter->set(design, value);
    else
        pose[axis.pose_index] = value;
}

} // namespace

bool cellDesignAndPose(const MapSpec& spec, int column, int row, Design& design, Pose& pose) {
    design = spec.design;
    Pose unused;
    if (spec.y.kind == MapAxis::Kind::DesignParameter)
        setAxis(spec.y, spec.y.value(row), design, unused);
    if (spec.x.kind == MapAxis::Kind::DesignParameter)
        setAxis(spec.x, spec.x.value(column), design, unused);
    design.updateJoints();
    pose = spec.pose ? *spec.pose : design.homePose();
    if (spec.y.kind == MapAxis::Kind::PoseCoordinate)
        pose[spec.y.pose_index] = spec.y.value(row);
    if (spec.x.kind == MapAxis::Kind::PoseCoordinate)
        pose[spec.x.pose_index] = spec.x.value(column);
    return crossFieldValid(design);
}

class MapComputation {
public:
    static bool run(MapResult& result, const MapOptions& options, std::stop_token stop,
                    const MapProgress& progress, WorkerPool* pool) {
        const MapSpec& spec = result.spec_;
        if (const Problems p = validateMapSpec(spec); !p.empty())
            throw StewartError("computeMap: invalid map: " + formatProblem(p.front()));
        if (const auto p = countProblem("threads", options.threads, 0, kMaxWorkerThreads))
            throw StewartError("computeMap: " + formatProblem(*p));
        std::unique_ptr<WorkerPool> own;
        if (!pool) {
            own = std::make_unique<WorkerPool>(options.threads);
            pool = own.get();
        }
        int coarsest = 1;
        while (coarsest * 2 <= std::max(1, options.coarsest_stride) && coarsest < 1024)
            coarsest *= 2;
        result.completed_stride_.store(0, std::memory_order_release);
        std::vector<CellScratch> scratches(static_cast<size_t>(pool->size()));
        std::vector<Design> designs(static_cast<size_t>(pool->size()), spec.design);
        for (int s = coarsest; s >= 1; s /= 2) {
            const bool first = s == coarsest;
            const int lattice_rows = (spec.y.count + s - 1) / s;
            std::atomic<int> next{0};
            std::atomic<bool> stopped{false};
            pool->run([&](int worker) {
                CellScratch& scratch = scratches[static_cast<size_t>(worker)];
                Design& design = designs[static_cast<size_t>(worker)];
                computeRows(result, s, first, lattice_rows, next, stopped, stop, scratch, design);
            });
            if (stopped.load())
                return false;
            result.completed_stride_.store(s, std::memory_order_release);
            if (progress)
                progress(result, s);
        }
        return true;
    }

private:
    static void computeRows(MapResult& result, int s, bool first, int lattice_rows, std::atomic<int>& next,
                            std::atomic<bool>& stopped, const std::stop_token& stop, CellScratch& scratch,
                            Design& design) {
        const MapSpec& spec = result.spec_;
        const bool design_x = spec.x.kind == MapAxis::Kind::DesignParameter;
        const bool design_y = spec.y.kind == MapAxis::Kind::DesignParameter;
        const bool design_axes = design_x || design_y;
        design = spec.design;
        prepareDesign(design, scratch);
        bool valid = true;
        Pose unused;
        while (true) {
            const int lattice_row = next.fetch_add(1, std::memory_order_relaxed);
            if (lattice_row >= lattice_rows)
                return;
            if (stop.stop_requested()) {
                stopped.store(true);
                return;
            }
            const int row = lattice_row * s;
            // Cells of a coarser lattice are done: on its rows only the odd multiples of s remain.
            const bool coarse_row = !first && row % (2 * s) == 0;
            const int column_start = coarse_row ? s : 0;
            const int column_step = coarse_row ? 2 * s : s;
            if (design_y) {
                setAxis(spec.y, spec.y.value(row), design, unused);
                if (!design_x) {
                    design.updateJoints();
                    valid = crossFieldValid(design);
                    prepareDesign(design, scratch);
                }
            }
            for (int column = column_start; column < spec.x.count; column += column_step) {
                if (design_x) {
                    setAxis(spec.x, spec.x.value(column), design, unused);
                    design.updateJoints();
                    valid = crossFieldValid(design);
                    prepareDesign(design, scratch);
                }
                const size_t index = result.index(column, row);
                if (design_axes && !valid) {
                    result.values_[index] = kNaN;
                    result.reasons_[index] = kInvalidDesign;
                    continue;
                }
                Pose pose = spec.pose ? *spec.pose : design.homePose();
                if (!design_y)
                    pose[spec.y.pose_index] = spec.y.value(row);
                if (!design_x)
                    pose[spec.x.pose_index] = spec.x.value(column);
                const CellValue v = evaluateCell(design, pose, spec.metric, scratch);
                result.values_[index] = v.value;
                result.reasons_[index] = v.reasons;
            }
        }
    }
};

bool computeMap(MapResult& result, const MapOptions& options, std::stop_token stop,
                const MapProgress& progress, WorkerPool* pool) {
    return MapComputation::run(result, options, std::move(stop), progress, pool);
}

} // namespace stewart::workspace
