#include "options.h"

#include "stewart/support/limits.h"

#include <charconv>
#include <filesystem>
#include <ostream>
#include <sstream>

namespace stewart::cli {

std::vector<std::string> split(std::string_view text, char separator) {
    std::vector<std::string> out;
    size_t start = 0;
    while (true) {
        const size_t at = text.find(separator, start);
        out.emplace_back(
            text.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start));
        if (at == std::string_view::npos)
            return out;
        start = at + 1;
    }
}

bool mayOverwrite(const Arguments& args, std::ostream& err, std::string_view option,
                  const std::string& path) {
    std::error_code ec;
    if (args.flag("force") || !std::filesystem::exists(path, ec))
        return true;
    err << "--" << option << ": " << path << ": exists already; not overwritten (add --force)\n";
    return false;
}

OptionSpec jsonOption() {
    return {"json", "", "print one JSON object on stdout (SI units: m, rad, N, N m, kg, s, Hz)"};
}

OptionSpec poseOption() {
    return {"pose", "x,y,z,rx,ry,rz",
            "pose of the platform frame in the base frame [m, m, m, rad, rad, rad]; z is absolute; "
            "R = Rz(rz) Ry(ry) Rx(rx) (default: home pose 0,0,h,0,0,0)"};
}

OptionSpec toleranceOption() {
    return {"tolerance", "T", "relative standard error to reach (default 0.01)"};
}

OptionSpec threadsOption() {
    return {"threads", "N", "worker threads (default: all cores)"};
}

IntegerRange threadsRange() {
    return {.minimum = 1,
            .maximum = kMaxWorkerThreads,
            .expected = "an integer 1 .. " + std::to_string(kMaxWorkerThreads) + " (the documented limit)"};
}

std::optional<Pose> OptionReader::pose(const Design& design, std::string_view name) {
    const auto text = args_.value(name);
    if (!text)
        return design.homePose();
    std::string error;
    const auto values = parseNumberList(*text, error);
    if (!values || values->size() != 6) {
        err_ << "--" << name << ": ";
        if (!values)
            err_ << error << "; expected six numbers x,y,z,rx,ry,rz [m, m, m, rad, rad, rad]\n";
        else
            err_ << "expected six numbers x,y,z,rx,ry,rz [m, m, m, rad, rad, rad], got " << values->size()
                 << "\n";
        ok_ = false;
        return std::nullopt;
    }
    return Pose{(*values)[0], (*values)[1], (*values)[2], (*values)[3], (*values)[4], (*values)[5]};
}

bool OptionReader::number(std::string_view name, double minimum, double& value) {
    const auto text = args_.value(name);
    if (!text)
        return true;
    std::string error;
    const auto v = parseNumberList(*text, error);
    if (!v || v->size() != 1 || v->front() < minimum) {
        std::ostringstream why;
        why << "expected one number >= " << minimum;
        invalid(name, why.str());
        return false;
    }
    value = v->front();
    return true;
}

std::optional<long long> OptionReader::integerValue(std::string_view name, const IntegerRange& range) {
    const auto text = args_.value(name);
    if (!text)
        return std::nullopt;
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(text->data(), text->data() + text->size(), v);
    if (text->empty() || ec != std::errc() || ptr != text->data() + text->size() || v < range.minimum ||
        v > range.maximum) {
        invalid(name, "expected " + (range.expected.empty() ? "an integer >= " + std::to_string(range.minimum)
                                                            : range.expected));
        return std::nullopt;
    }
    return v;
}

void OptionReader::invalid(std::string_view name, std::string_view why) {
    err_ << "--" << name << ": '" << args_.value(name).value_or("") << "': " << why << "\n";
    ok_ = false;
}

} // namespace stewart::cli
