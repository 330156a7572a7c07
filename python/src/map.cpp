// stewart_designer.map: the core's workspace map, its grid handed to NumPy without a copy.
#include "bindings.h"

#include "stewart/support/limits.h"
#include "stewart/workspace/map.h"

#include <pybind11/numpy.h>

#include <memory>

namespace stewart::python {
namespace {

using namespace stewart::workspace;

//! The computed map; its value and reason buffers are the arrays NumPy sees (the holder is their base).
struct MapGrid {
    std::unique_ptr<MapResult> result;
};

MapAxis axisArgument(const std::string& option, const py::object& value) {
    std::string name;
    double minimum = 0.0, maximum = 0.0;
    long long count = 0;
    try {
        const auto t = value.cast<py::tuple>();
        if (t.size() != 4)
            throw py::cast_error();
        name = t[0].cast<std::string>();
        minimum = t[1].cast<double>();
        maximum = t[2].cast<double>();
        count = t[3].cast<long long>();
    } catch (const py::cast_error&) {
        refuse(option, "expected (AXIS, MIN, MAX, N): an axis name (x y z rx ry rz or a parameter name), two "
                       "numbers in SI units and a count");
    }
    if (count < 1 || count > kMaxMapAxisCount)
        refuse(option, "N " + std::to_string(count) + " is not an integer from 1 to " +
                           std::to_string(kMaxMapAxisCount));
    auto axis = makeMapAxis(name, minimum, maximum, static_cast<int>(count));
    if (!axis.ok())
        throw ProblemsError{std::move(axis.problems)};
    return *axis.value;
}

py::dict axisDict(const MapAxis& axis) {
    py::dict d;
    d["name"] = std::string(axis.name());
    d["unit"] = std::string(axis.unit());
    d["minimum"] = axis.minimum;
    d["maximum"] = axis.maximum;
    d["count"] = axis.count;
    py::array_t<double> values(axis.count);
    auto v = values.mutable_unchecked<1>();
    for (int k = 0; k < axis.count; ++k)
        v(k) = axis.value(k);
    d["values"] = values;
    return d;
}

//! A read-only 2D view of `data` (rows × columns, row-major) whose base is `owner`.
template <class T> py::array view(const MapResult& r, const T* data, const py::object& owner) {
    const auto rows = static_cast<py::ssize_t>(r.rows()), columns = static_cast<py::ssize_t>(r.columns());
    py::array_t<T> array({rows, columns},
                         {columns * static_cast<py::ssize_t>(sizeof(T)), static_cast<py::ssize_t>(sizeof(T))},
                         data, owner);
    array.attr("setflags")(py::arg("write") = false);
    return array;
}

py::dict computeMapDict(PyDesign& self, const py::object& x_argument, const py::object& y_argument,
                        const std::string& metric_name, const py::object& pose_argument, int threads,
                        const py::object& progress) {
    const Design& design = validDesign(self);
    const auto metric = metricFromName(metric_name);
    if (!metric) {
        std::string expected;
        for (const auto& row : kMapMetricNames)
            expected += (expected.empty() ? "" : ", ") + std::string(row.name);
        refuse("metric", "unknown metric \"" + metric_name + "\"; expected one of " + expected);
    }
    if (threads < 0 || threads > kMaxWorkerThreads)
        refuse("threads", "must be 0 (all cores) to " + std::to_string(kMaxWorkerThreads) + ", got " +
                              std::to_string(threads));
    std::optional<Pose> pose;
    if (!pose_argument.is_none())
        pose = poseArgument(design, pose_argument);
    MapSpec spec{design, axisArgument("x", x_argument), axisArgument("y", y_argument), *metric, pose};
    if (Problems problems = validateMapSpec(spec); !problems.empty())
        throw ProblemsError{std::move(problems)};

    auto grid = std::make_unique<MapGrid>();
    grid->result = std::make_unique<MapResult>(std::move(spec));
    MapResult& result = *grid->result;
    MapOptions options;
    // With a progress callback the core's passes (every 8th, 4th, 2nd cell, then all) give its fractions;
    // each cell is computed once either way.
    options.coarsest_stride = progress.is_none() ? 1 : 8;
    options.threads = threads;
    runInterruptible<bool>([&](std::stop_token stop) { return computeMap(result, options, stop); },
                           [&result] {
                               const int s = result.completedStride();
                               return s == 0 ? 0.0 : 1.0 / (static_cast<double>(s) * s);
                           },
                           progress);

    // The primary reason of each cell and the counts, as `stewart-cli map --json` prints them.
    const auto rows = static_cast<py::ssize_t>(result.rows()),
               columns = static_cast<py::ssize_t>(result.columns());
    py::array_t<std::uint8_t> primary({rows, columns});
    std::array<std::int64_t, kReasons.size()> counts{};
    std::int64_t reachable = 0;
    {
        std::uint8_t* out = primary.mutable_data();
        const std::vector<ReasonMask>& masks = result.reasonMasks();
        const py::gil_scoped_release release;
        for (size_t k = 0; k < masks.size(); ++k) {
            const Reason reason = primaryReason(masks[k]);
            out[k] = reason;
            if (reason == kReachable)
                ++reachable;
            for (size_t r = 0; r < kReasons.size(); ++r)
                counts[r] += kReasons[r] == reason ? 1 : 0;
        }
    }
    py::dict d;
    d["metric"] = std::string(metricName(result.spec().metric));
    d["unit"] = std::string(metricUnit(result.spec().metric));
    d["x"] = axisDict(result.spec().x);
    d["y"] = axisDict(result.spec().y);
    d["pose"] = result.spec().pose ? py::object(poseToTuple(*result.spec().pose)) : py::object(py::none());
    const py::object owner = py::cast(std::move(grid));
    const MapGrid& held = owner.cast<const MapGrid&>();
    d["values"] = view(*held.result, held.result->values().data(), owner);
    d["reasons"] = primary;
    d["reason_masks"] = view(*held.result, held.result->reasonMasks().data(), owner);
    d["reachable_cells"] = reachable;
    py::dict reason_counts;
    for (size_t r = 0; r < kReasons.size(); ++r)
        reason_counts[py::str(std::string(reasonName(kReasons[r])))] = counts[r];
    d["reason_counts"] = reason_counts;
    d["complete"] = result.complete();
    return d;
}

} // namespace

void bindMap(py::module_& m) {
    py::class_<MapGrid>(m, "_MapGrid",
                        "The core's map buffers (values float64, reason masks uint8, row-major): the base of "
                        "MapResult.values and MapResult.reason_masks, which are views of them, not copies.");
    m.def("_map", &computeMapDict, py::arg("design"), py::arg("x"), py::arg("y"), py::arg("metric"),
          py::arg("pose"), py::arg("threads"), py::arg("progress"));
    py::dict names;
    names[py::int_(0)] = "reachable";
    for (const auto& row : kReasonNames)
        names[py::int_(static_cast<int>(row.value))] = std::string(row.name);
    m.attr("REASON_NAMES") = names;
    py::list metrics;
    for (const auto& row : kMapMetricNames)
        metrics.append(std::string(row.name));
    m.attr("MAP_METRICS") = metrics;
}

} // namespace stewart::python
