#include "stewart/io/workspace_json.h"

#include "stewart/io/analysis_json.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

namespace stewart {

using namespace stewart::workspace;
using Json = nlohmann::ordered_json;

namespace {

//! Bytes handed to the sink at a time by writeMapCsv: large enough that the sink's cost (a write(2))
//! vanishes, small enough to stay in the cache.
constexpr size_t kCsvChunkBytes = size_t{1} << 16;

} // namespace

void writeMapCsv(const MapResult& result, const TextSink& sink) {
    const MapSpec& spec = result.spec();
    std::string out;
    out.reserve(2 * kCsvChunkBytes);
    out.append(spec.x.name()).append(",").append(spec.y.name()).append(",");
    out.append(metricName(spec.metric)).append(",reason\n");
    // Each column's "X," once, not once per cell.
    std::vector<std::string> x_prefix(static_cast<size_t>(result.columns()));
    for (int column = 0; column < result.columns(); ++column) {
        appendNumber(x_prefix[static_cast<size_t>(column)], spec.x.value(column));
        x_prefix[static_cast<size_t>(column)] += ',';
    }
    std::string y;
    for (int row = 0; row < result.rows(); ++row) {
        y.clear();
        appendNumber(y, spec.y.value(row));
        y += ',';
        for (int column = 0; column < result.columns(); ++column) {
            out += x_prefix[static_cast<size_t>(column)];
            out += y;
            appendNumber(out, result.value(column, row));
            out += ',';
            out += reasonName(primaryReason(result.reasons(column, row)));
            out += '\n';
            if (out.size() >= kCsvChunkBytes) {
                if (!sink(out))
                    return;
                out.clear();
            }
        }
    }
    if (!out.empty())
        sink(out);
}

std::string mapToCsv(const MapResult& result) {
    std::string out;
    out.reserve(static_cast<size_t>(result.columns()) * static_cast<size_t>(result.rows()) * 48 + 128);
    writeMapCsv(result, [&out](std::string_view piece) {
        out += piece;
        return true;
    });
    return out;
}

namespace {

Json boxJson(const CoordinateBox& box, WorkspaceKind kind) {
    Json j;
    Json names = Json::array();
    for (int k : workspaceCoordinates(kind))
        names.push_back(std::string(kPoseCoordinateNames[static_cast<size_t>(k)]));
    j["coordinates"] = names;
    j["minimum"] = box.minimum;
    j["maximum"] = box.maximum;
    return j;
}

} // namespace

namespace {

//! Text made in pieces of about kCsvChunkBytes, handed to a sink; stops writing once the sink refuses.
class Chunks {
public:
    explicit Chunks(const TextSink& sink) : sink_(sink) { out_.reserve(2 * kCsvChunkBytes); }
    std::string& text() { return out_; }
    //! Hand the text so far to the sink when it is a full piece; false once the sink refused.
    bool pieceDone() {
        if (ok_ && out_.size() >= kCsvChunkBytes) {
            ok_ = sink_(out_);
            out_.clear();
        }
        return ok_;
    }
    void finish() {
        if (ok_ && !out_.empty())
            sink_(out_);
        out_.clear();
    }

private:
    const TextSink& sink_;
    std::string out_;
    bool ok_ = true;
};

//! A JSON number, or null when it does not exist (NaN, infinity).
void appendJsonNumber(std::string& out, double value) {
    if (std::isfinite(value))
        appendNumber(out, value);
    else
        out += "null";
}

//! A JSON string (escaped by nlohmann-json: names and units are not per cell).
void appendJsonString(std::string& out, std::string_view text) {
    out += Json(std::string(text)).dump();
}

void appendAxis(std::string& out, const MapAxis& axis) {
    out += "{\"name\":";
    appendJsonString(out, axis.name());
    out += ",\"unit\":";
    appendJsonString(out, axis.unit());
    out += ",\"minimum\":";
    appendJsonNumber(out, axis.minimum);
    out += ",\"maximum\":";
    appendJsonNumber(out, axis.maximum);
    out += ",\"count\":" + std::to_string(axis.count) + ",\"values\":[";
    for (int k = 0; k < axis.count; ++k) {
        if (k > 0)
            out += ',';
        appendJsonNumber(out, axis.value(k));
    }
    out += "]}";
}

} // namespace

void writeMapJson(const MapResult& result, const TextSink& sink) {
    const MapSpec& spec = result.spec();
    Chunks chunks(sink);
    std::string& out = chunks.text();
    out += "{\"metric\":";
    appendJsonString(out, metricName(spec.metric));
    out += ",\"unit\":";
    appendJsonString(out, metricUnit(spec.metric));
    out += ",\"x\":";
    appendAxis(out, spec.x);
    out += ",\"y\":";
    appendAxis(out, spec.y);
    out += ",\"pose\":";
    if (spec.pose) {
        out += '[';
        for (int k = 0; k < 6; ++k) {
            if (k > 0)
                out += ',';
            appendJsonNumber(out, (*spec.pose)[k]);
        }
        out += ']';
    } else {
        out += "null";
    }
    out += ",\"values\":[";
    for (int row = 0; row < result.rows(); ++row) {
        out += row > 0 ? ",[" : "[";
        for (int column = 0; column < result.columns(); ++column) {
            if (column > 0)
                out += ',';
            appendJsonNumber(out, result.value(column, row));
            if (!chunks.pieceDone())
                return;
        }
        out += ']';
    }
    out += "],\"reasons\":[";
    std::array<std::int64_t, kReasons.size()> counts{};
    std::int64_t reachable = 0;
    for (int row = 0; row < result.rows(); ++row) {
        out += row > 0 ? ",[" : "[";
        for (int column = 0; column < result.columns(); ++column) {
            if (column > 0)
                out += ',';
            const Reason reason = primaryReason(result.reasons(column, row));
            if (reason == kReachable) {
                out += "null";
                ++reachable;
            } else {
                out += '"';
                out += reasonName(reason);
                out += '"';
                for (size_t k = 0; k < kReasons.size(); ++k)
                    counts[k] += kReasons[k] == reason ? 1 : 0;
            }
            if (!chunks.pieceDone())
                return;
        }
        out += ']';
    }
    out += "],\"reachable_cells\":" + std::to_string(reachable) + ",\"reason_counts\":{";
    for (size_t k = 0; k < kReasons.size(); ++k) {
        if (k > 0)
            out += ',';
        appendJsonString(out, reasonName(kReasons[k]));
        out += ':' + std::to_string(counts[k]);
    }
    out += "},\"complete\":";
    out += result.complete() ? "true" : "false";
    out += '}';
    chunks.finish();
}

Json mapToJson(const MapResult& result) {
    std::string text;
    writeMapJson(result, [&text](std::string_view piece) {
        text += piece;
        return true;
    });
    return Json::parse(text);
}

Json workspaceToJson(const WorkspaceVolume& v) {
    Json j;
    j["kind"] = std::string(workspaceKindName(v.kind));
    j["pose"] = jsonVector(v.pose.vector());
    j["volume"] = v.volume;
    j["volume_unit"] = std::string(workspaceVolumeUnit(v.kind));
    j["volume_error"] = v.volume_error;
    j["extent"] = boxJson(v.extent, v.kind);
    j["extent_tolerance"] = v.extent_tolerance;
    j["extent_converged"] = v.extent_converged;
    j["bounding_box"] = boxJson(v.bounding_box, v.kind);
    j["sampling_box"] = boxJson(v.sampling_box, v.kind);
    j["singular_fraction"] = v.singular_fraction;
    j["singular_fraction_error"] = v.singular_fraction_error;
    j["samples"] = v.samples;
    j["reachable_samples"] = v.reachable_samples;
    j["singular_samples"] = v.singular_samples;
    j["evaluations"] = v.evaluations;
    j["replicas"] = v.replicas;
    j["seed"] = v.seed;
    j["tolerance"] = v.tolerance;
    j["converged"] = v.converged;
    j["cancelled"] = v.cancelled;
    return j;
}

Json dexterityToJson(const DexterityResult& d) {
    Json j;
    Json region;
    region["pose"] = jsonVector(d.pose.vector());
    region["half_ranges"] = jsonVector(d.half_ranges);
    j["region"] = region;
    j["kappa"] = d.kappa == ConditionKind::Frobenius ? "condition_number_frobenius" : "condition_number_2";
    j["dexterity_index"] = d.dexterity_index;
    j["dexterity_index_error"] = d.dexterity_index_error;
    j["mean_condition_number"] = jsonNumber(d.mean_condition_number);
    j["global_conditioning_index"] = jsonNumber(d.global_conditioning_index);
    j["global_conditioning_index_error"] =
        d.global_conditioning_index ? Json(d.global_conditioning_index_error) : Json(nullptr);
    j["gci_domain"] = std::string(gciDomainName(d.gci_domain));
    j["reachable_fraction"] = d.reachable_fraction;
    j["samples"] = d.samples;
    j["singular_samples"] = d.singular_samples;
    if (d.gci_domain == GciDomain::ReachableWorkspace) {
        j["gci_samples"] = d.gci_samples;
        j["gci_reachable_samples"] = d.gci_reachable_samples;
        j["gci_box"] = boxJson(d.gci_box, WorkspaceKind::Full);
    }
    j["replicas"] = d.replicas;
    j["seed"] = d.seed;
    j["tolerance"] = d.tolerance;
    j["converged"] = d.converged;
    j["cancelled"] = d.cancelled;
    return j;
}

} // namespace stewart
