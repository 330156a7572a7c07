#include "stewart/control/reference.h"
#include "stewart/control/request_limits.h"

#include "stewart/kinematics/limits.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace stewart::control {

namespace {

std::vector<std::string_view> split(std::string_view s, char sep) {
    std::vector<std::string_view> out;
    size_t start = 0;
    while (true) {
        const size_t at = s.find(sep, start);
        out.push_back(s.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start));
        if (at == std::string_view::npos)
            return out;
        start = at + 1;
    }
}

std::optional<double> toNumber(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
        return std::nullopt;
    return v;
}

} // namespace

Pose Reference::at(double t) const {
    Pose q = start;
    switch (kind) {
    case ReferenceKind::Step:
        q[axis] += t >= step_time ? amplitude : 0.0;
        break;
    case ReferenceKind::Sine:
        q[axis] += amplitude * std::sin(2 * std::numbers::pi * frequency * t);
        break;
    case ReferenceKind::Chirp: {
        const double tt = std::min(t, chirp_duration);
        const double phase = 2 * std::numbers::pi *
                             (chirp_start * tt + 0.5 * (chirp_end - chirp_start) * tt * tt / chirp_duration);
        const double extra = 2 * std::numbers::pi * chirp_end * (t - tt);
        q[axis] += amplitude * std::sin(phase + extra);
        break;
    }
    case ReferenceKind::File: {
        if (times.empty())
            break;
        if (t <= times.front())
            return Pose::fromVector(poses.front());
        if (t >= times.back())
            return Pose::fromVector(poses.back());
        const auto it = std::upper_bound(times.begin(), times.end(), t);
        const size_t k = static_cast<size_t>(it - times.begin());
        const double s = (t - times[k - 1]) / (times[k] - times[k - 1]);
        return Pose::fromVector((1 - s) * poses[k - 1] + s * poses[k]);
    }
    }
    return q;
}

int Reference::mainAxis() const {
    if (kind != ReferenceKind::File || poses.empty())
        return axis;
    Vector6 lo = poses.front(), hi = poses.front();
    for (const Vector6& p : poses) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    Vector6 span = hi - lo;
    span.tail<3>() *= 0.15; // compare angles as arcs at a 0.15 m radius
    Eigen::Index k = 2;
    span.maxCoeff(&k);
    return static_cast<int>(k);
}

Result<Reference> parseReferenceCsv(std::string_view text, const std::string& name, const Pose& start) {
    Result<Reference> r;
    Reference ref;
    ref.kind = ReferenceKind::File;
    ref.start = start;
    size_t refused = 0; // problems beyond the first kMaxReferenceCsvProblems are counted, not listed
    auto bad = [&](int number, const std::string& what) {
        if (r.problems.size() < kMaxReferenceCsvProblems)
            r.problems.push_back(Problem{name, "", what, number, 0});
        else
            ++refused;
    };
    int number = 0;
    for (size_t at = 0; at < text.size();) {
        const size_t end = std::min(text.find('\n', at), text.size());
        const std::string_view line = text.substr(at, end - at);
        at = end + 1;
        ++number;
        if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string_view::npos)
            continue;
        const auto fields = split(line, ',');
        if (ref.times.empty() && number == 1 && !toNumber(fields[0]))
            continue; // a header
        if (fields.size() != 7) {
            bad(number, "expected 7 comma-separated numbers t,x,y,z,rx,ry,rz, got " +
                            std::to_string(fields.size()) + " fields");
            continue;
        }
        Vector6 q;
        std::optional<double> t = toNumber(fields[0]);
        bool ok = t.has_value();
        for (int k = 0; k < 6 && ok; ++k) {
            const auto v = toNumber(fields[static_cast<size_t>(k + 1)]);
            ok = v.has_value();
            q[k] = v.value_or(0);
        }
        if (!ok) {
            // Quote the line, but not a megabyte of it.
            constexpr size_t kQuoted = 120;
            const std::string quoted =
                line.size() <= kQuoted ? std::string(line) : std::string(line.substr(0, kQuoted)) + "...";
            bad(number, "expected 7 finite numbers t,x,y,z,rx,ry,rz, got '" + quoted + "'");
            continue;
        }
        if (!ref.times.empty() && *t <= ref.times.back()) {
            bad(number, "time " + formatValue(*t) + " s is not after the previous row's " +
                            formatValue(ref.times.back()) + " s");
            continue;
        }
        if (ref.times.size() == kMaxReferenceCsvRows) {
            bad(number,
                "more than " + std::to_string(kMaxReferenceCsvRows) + " rows (the reference CSV row limit)");
            break;
        }
        ref.times.push_back(*t);
        ref.poses.push_back(q);
    }
    if (refused > 0)
        r.problems.push_back(Problem{name, "", "and " + std::to_string(refused) + " more problems", 0, 0});
    if (r.problems.empty() && ref.times.empty())
        r.problems.push_back({name, "", "no rows: expected lines t,x,y,z,rx,ry,rz"});
    if (r.problems.empty())
        r.value = std::move(ref);
    return r;
}

Result<Reference> readReferenceCsv(const std::filesystem::path& path, const Pose& start) {
    Result<Reference> r;
    const std::string name = path.string();
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        r.problems.push_back({name, "", "is a directory, not a reference file"});
        return r;
    }
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxReferenceCsvBytes) {
        r.problems.push_back({name, "",
                              "is " + std::to_string(size) + " bytes, beyond the reference CSV limit of " +
                                  std::to_string(kMaxReferenceCsvBytes) + " bytes"});
        return r;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        r.problems.push_back({name, "", "cannot open the reference file"});
        return r;
    }
    // Never more than the limit, whatever the size said (a pipe has none, a file may be growing).
    std::string text;
    std::array<char, 1 << 16> chunk{};
    while (text.size() <= kMaxReferenceCsvBytes && (in.read(chunk.data(), chunk.size()) || in.gcount() > 0))
        text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxReferenceCsvBytes) {
        r.problems.push_back(
            {name, "",
             "is beyond the reference CSV limit of " + std::to_string(kMaxReferenceCsvBytes) + " bytes"});
        return r;
    }
    return parseReferenceCsv(text, name, start);
}

Result<Reference> parseReference(std::string_view spec, const Pose& start, double duration) {
    Result<Reference> r;
    auto problem = [&](const std::string& what) { r.problems.push_back({"", "reference", what}); };
    const auto colon = spec.find(':');
    const std::string_view kind_name = spec.substr(0, colon);
    const auto kind = enumFromName<ReferenceKind>(kind_name);
    if (!kind) {
        problem("'" + std::string(spec) + "': expected " + enumNameList<ReferenceKind>() +
                " (step:AXIS:AMPLITUDE[:START], sine:AXIS:AMPLITUDE:FREQUENCY, chirp:AXIS:AMPLITUDE:F0:F1, "
                "file:PATH.csv)");
        return r;
    }
    if (*kind == ReferenceKind::File) {
        if (colon == std::string_view::npos || colon + 1 >= spec.size()) {
            problem("'" + std::string(spec) + "': expected file:PATH.csv");
            return r;
        }
        return readReferenceCsv(std::string(spec.substr(colon + 1)), start);
    }
    const auto parts = split(spec, ':');
    const size_t want_min = *kind == ReferenceKind::Step ? 3 : *kind == ReferenceKind::Sine ? 4 : 5;
    const size_t want_max = *kind == ReferenceKind::Step ? 4 : want_min;
    const char* form = *kind == ReferenceKind::Step   ? "step:AXIS:AMPLITUDE[:START]"
                       : *kind == ReferenceKind::Sine ? "sine:AXIS:AMPLITUDE:FREQUENCY"
                                                      : "chirp:AXIS:AMPLITUDE:F0:F1";
    if (parts.size() < want_min || parts.size() > want_max) {
        problem("'" + std::string(spec) + "': expected " + form);
        return r;
    }
    Reference ref;
    ref.kind = *kind;
    ref.start = start;
    ref.axis = poseCoordinateIndex(parts[1]);
    if (ref.axis < 0)
        problem("'" + std::string(spec) + "': axis '" + std::string(parts[1]) +
                "': expected x, y, z, rx, ry or rz");
    std::vector<double> values;
    for (size_t k = 2; k < parts.size(); ++k) {
        const auto v = toNumber(parts[k]);
        if (!v)
            problem("'" + std::string(spec) + "': '" + std::string(parts[k]) + "' is not a finite number");
        values.push_back(v.value_or(0));
    }
    if (!r.problems.empty())
        return r;
    ref.amplitude = values[0];
    if (*kind == ReferenceKind::Step && values.size() > 1)
        ref.step_time = values[1];
    if (*kind == ReferenceKind::Sine)
        ref.frequency = values[1];
    if (*kind == ReferenceKind::Chirp) {
        ref.chirp_start = values[1];
        ref.chirp_end = values[2];
        ref.chirp_duration = duration;
    }
    if (*kind == ReferenceKind::Step && ref.step_time < 0)
        problem("'" + std::string(spec) + "': the step time must be >= 0 s, got " +
                formatValue(ref.step_time));
    if ((*kind == ReferenceKind::Sine && !(ref.frequency > 0)) ||
        (*kind == ReferenceKind::Chirp && !(ref.chirp_start > 0 && ref.chirp_end > 0)))
        problem("'" + std::string(spec) + "': frequencies must be > 0 Hz");
    if (r.problems.empty())
        r.value = std::move(ref);
    return r;
}

std::optional<Problem> checkReference(const Design& design, const Reference& reference, double duration,
                                      double step) {
    LegState legs;
    std::vector<Violation> violations;
    auto check = [&](double t) -> std::optional<Problem> {
        const Pose q = reference.at(t);
        inverseKinematics(design, q, legs);
        violations.clear();
        collectViolations(design, legs, violations);
        if (violations.empty())
            return std::nullopt;
        const Violation& v = violations.front();
        std::ostringstream msg;
        msg.precision(6);
        msg << "leaves the workspace: at t = " << t << " s the reference pose needs ";
        if (v.kind == LimitKind::LegInterference)
            msg << "legs " << v.leg << " and " << v.other_leg << " " << v.value
                << " m apart, closer than limits.leg_diameter " << v.bound << " m";
        else
            msg << "leg " << v.leg << " "
                << (v.kind == LimitKind::LegLengthMin || v.kind == LimitKind::LegLengthMax
                        ? "length "
                        : std::string(limitSide(v.kind)) + " joint angle ")
                << v.value
                << (v.kind == LimitKind::LegLengthMin   ? " m, below"
                    : v.kind == LimitKind::LegLengthMax ? " m, beyond"
                                                        : " rad, beyond")
                << " limits." << limitName(v.kind) << " " << v.bound;
        return Problem{"", "reference", msg.str()};
    };
    for (double t = 0; t <= duration; t += step)
        if (auto p = check(t))
            return p;
    for (double t : reference.times)
        if (t <= duration)
            if (auto p = check(t))
                return p;
    return check(duration);
}

} // namespace stewart::control
