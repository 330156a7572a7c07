// stewart-cli map: a metric on a 2D grid of pose coordinates and/or design parameters (docs/workspace.md).
#include "command.h"
#include "options.h"
#include "output.h"

#include "stewart/io/workspace_json.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <ostream>

namespace stewart::cli {
namespace {

using namespace stewart::workspace;

//! --x / --y: AXIS:MIN:MAX:N; nullopt when bad (printed).
std::optional<MapAxis> axisOption(OptionReader& read, const std::string& option, const std::string& text) {
    const auto fail = [&](const std::string& why) {
        read.invalid(option, why);
        return std::nullopt;
    };
    const auto parts = split(text, ':');
    if (parts.size() != 4)
        return fail("expected AXIS:MIN:MAX:N (an axis name, two numbers in SI units and a count)");
    std::string error;
    const auto lo = parseNumberList(parts[1], error);
    if (!lo || lo->size() != 1)
        return fail("MIN " + (error.empty() ? "must be one number" : error));
    const auto hi = parseNumberList(parts[2], error);
    if (!hi || hi->size() != 1)
        return fail("MAX " + (error.empty() ? "must be one number" : error));
    int count = 0;
    const auto [ptr, ec] = std::from_chars(parts[3].data(), parts[3].data() + parts[3].size(), count);
    if (parts[3].empty() || ec != std::errc() || ptr != parts[3].data() + parts[3].size())
        return fail("N '" + std::string(parts[3]) + "' is not an integer (1 to " +
                    std::to_string(kMaxMapAxisCount) + ")");
    auto axis = makeMapAxis(parts[0], lo->front(), hi->front(), count);
    for (const auto& p : axis.problems)
        read.invalid(option, p.path + ": " + p.message);
    return axis.value;
}

void printSummary(std::ostream& out, const Design& design, const MapResult& result, double seconds,
                  UnitSystem units) {
    const MapSpec& spec = result.spec();
    out << "design: " << design.name << "\n";
    out << "metric: " << metricName(spec.metric)
        << (metricUnit(spec.metric).empty() ? "" : " [" + std::string(metricUnit(spec.metric)) + "]") << "\n";
    for (const MapAxis* a : {&spec.x, &spec.y})
        out << (a == &spec.x ? "x axis: " : "y axis: ") << a->name() << " from "
            << humanSi(a->minimum, a->unit(), units) << " to " << humanSi(a->maximum, a->unit(), units)
            << ", " << a->count << " values\n";
    out << "pose: " << (spec.pose ? "fixed" : "home pose of each cell's design") << "\n";
    double lo = INFINITY, hi = -INFINITY;
    long reachable = 0;
    long counts[kReasons.size()] = {};
    for (int r = 0; r < result.rows(); ++r)
        for (int c = 0; c < result.columns(); ++c) {
            const ReasonMask m = result.reasons(c, r);
            const Reason p = primaryReason(m);
            for (size_t k = 0; k < kReasons.size(); ++k)
                if (p == kReasons[k])
                    ++counts[k];
            if (p != kReachable)
                continue;
            ++reachable;
            const double v = result.value(c, r);
            if (std::isfinite(v))
                lo = std::min(lo, v), hi = std::max(hi, v);
        }
    const long cells = static_cast<long>(result.rows()) * result.columns();
    out << "cells: " << cells << ", reachable " << reachable << "\n";
    for (size_t k = 0; k < kReasons.size(); ++k)
        if (counts[k])
            out << "  " << reasonName(kReasons[k]) << ": " << counts[k] << "\n";
    if (reachable)
        out << "metric over the reachable cells: " << (std::isfinite(lo) ? formatNumber(lo) : "n/a") << " to "
            << (std::isfinite(hi) ? formatNumber(hi) : "n/a") << "\n";
    out << "computed in " << milliseconds(seconds) << "\n";
}

int run(const Invocation& in) {
    const UnitSystem units = in.units;
    const Design& design = in.file.design;
    OptionReader read(in.args, in.err);
    const auto x = axisOption(read, "x", *in.args.value("x"));
    const auto y = axisOption(read, "y", *in.args.value("y"));
    MapMetric metric{};
    read.choice("metric", metric,
                {.lead = "unknown metric; expected one of ", .separator = " ", .last = " "});
    std::optional<Pose> pose; // without --pose, each cell's design's home pose
    if (in.args.value("pose") && !(pose = read.pose(design)))
        return kExitInvalid;
    MapOptions options;
    options.coarsest_stride = 1;
    if (!read.integer("threads", threadsRange(), options.threads))
        return kExitInvalid;
    if (!x || !y || !read.ok())
        return kExitInvalid;
    MapSpec spec{design, *x, *y, metric, pose};
    if (const Problems problems = validateMapSpec(spec); !problems.empty()) {
        for (const auto& p : problems)
            in.err << (p.path == std::string(spec.y.name()) ? "--y: " : "--x: ") << p.path << ": "
                   << p.message << "\n";
        return kExitInvalid;
    }
    const auto csv = in.args.value("csv");
    const bool force = in.args.flag("force");
    if (csv && !mayOverwrite(in.args, in.err, "csv", *csv))
        return kExitInvalid;

    MapResult result(std::move(spec));
    const Stopwatch stopwatch;
    computeMap(result, options);
    const double seconds = stopwatch.seconds();

    if (csv) {
        const Problems problems = writeFileAtomically(
            *csv, [&result](const TextSink& sink) { writeMapCsv(result, sink); }, force);
        printProblems(in.err, problems, "--csv: ");
        if (!problems.empty())
            return kExitInvalid;
    }
    if (in.args.flag("json")) {
        writeMapJson(result, [&in](std::string_view piece) {
            in.out << piece;
            return static_cast<bool>(in.out);
        });
        in.out << "\n";
    } else if (!csv)
        printSummary(in.out, design, result, seconds, units);
    else
        in.out << "wrote " << *csv << ": " << result.rows() * result.columns() << " cells ("
               << milliseconds(seconds) << ")\n";
    return kExitSuccess;
}

//! What `--help` prints after the option list.
constexpr const char* kDetails =
    R"(AXIS: a pose coordinate x y z [m] or rx ry rz [rad], or a design parameter name (base_radius,
platform_half_angle, home_height, leg_length_max, ...; SI units). N: 1 to 2048 values, MIN and MAX
included. The other pose coordinates come from --pose; without it each cell is at its design's home
pose.

metrics: inverse_condition_number_2 (σmin/σmax of J'), inverse_condition_number_frobenius
(1/(‖J'‖F ‖J'⁻¹‖F)) - both 0 at a singularity -, det_weighted_jacobian (|det J'|), actuator_force_box
and actuator_force_ball (peak actuator force with the force and torque requirements at once [N]),
stroke_used (largest (ℓ-ℓmin)/(ℓmax-ℓmin) of the legs), leg_clearance (smallest distance between two
legs [m]). Metrics are given at unreachable cells too; the reason says why a cell is not reachable:
invalid_design, leg_too_short, leg_too_long, joint_angle, leg_interference (legs closer than
limits.leg_diameter), singular (the first that applies).

output: --csv FILE: header 'X,Y,METRIC,reason', one row per cell (metric empty where it does not
exist, reason empty when reachable); written atomically, never over an existing file unless --force.
--json: {metric, unit, x{name, unit, minimum, maximum, count, values}, y{...}, pose, values (arrays of
rows, one per y value), reasons (null = reachable), reachable_cells, reason_counts, complete}.
Otherwise a summary.

exit status: 0 success; 2 bad usage; 3 invalid design file, axis, metric, range or pose, or a CSV
file that exists.
)";

} // namespace

Command mapCommand() {
    return {
        .name = "map",
        .synopsis =
            "DESIGN --x AXIS:MIN:MAX:N --y AXIS:MIN:MAX:N --metric NAME [--pose x,y,z,rx,ry,rz] [--csv FILE "
            "[--force]] [--json]",
        .summary =
            "A metric on a grid of two pose coordinates or design parameters: condition-number heat maps.",
        .details = kDetails,
        .options = {{.name = "x",
                     .value_name = "AXIS:MIN:MAX:N",
                     .help = "columns: axis name, range [SI], number of values (1-2048)",
                     .required = true},
                    {.name = "y",
                     .value_name = "AXIS:MIN:MAX:N",
                     .help = "rows: axis name, range [SI], number of values (1-2048)",
                     .required = true},
                    {.name = "metric",
                     .value_name = "NAME",
                     .help = "the metric of each cell (see below)",
                     .required = true},
                    poseOption(),
                    {"csv", "FILE", "write the cells as CSV to FILE"},
                    {"force", "", "replace an existing --csv FILE"},
                    threadsOption(),
                    jsonOption()},
        .run = run,
    };
}

} // namespace stewart::cli
