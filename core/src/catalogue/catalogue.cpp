#include "stewart/catalogue/catalogue.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>

namespace stewart::catalogue {

namespace {

using Json = nlohmann::json;
using D = Dimension;

//! A known quantity key and its dimension; `sensor_q` marks the sensor keys whose dimension `measures` fixes
//! (`noise` their noise density).
struct KeyRow {
    std::string_view key;
    D dimension = D::Dimensionless;
    bool sensor_q = false;
    bool sensor_noise_density = false;
};

const KeyRow kActuatorKeys[] = {
    {"force_blocked", D::Force},
    {"force_continuous", D::Force},
    {"force_peak", D::Force},
    {"stroke", D::Length},
    {"stiffness", D::Stiffness},
    {"first_resonance", D::Frequency},
    {"bandwidth", D::Frequency},
    {"speed_max", D::Speed},
    {"resolution", D::Length},
    {"step_size", D::Length},
    {"step_rate_max", D::Frequency},
    {"repeatability", D::Length},
    {"mass", D::Mass},
    {"moving_mass", D::Mass},
    {"length", D::Length},
    {"capacitance", D::Capacitance},
    {"drive_voltage", D::Voltage},
    {"supply_pressure", D::Pressure},
    {"valve_rated_flow", D::Flow},
    {"tensile_force_max_fraction", D::Dimensionless},
    {"friction_fraction", D::Dimensionless},
    {"holding_to_stall_ratio", D::Dimensionless},
    {"load_fraction_recommended", D::Dimensionless},
    {"valve_phase90_to_resonance_ratio", D::Dimensionless},
};

const KeyRow kSensorKeys[] = {
    {"range", D::Length, true},
    {"resolution", D::Length, true},
    {"noise_density", D::LengthNoiseDensity, true, true},
    {"noise_rms", D::Length, true},
    {"bias_stability", D::AngularRate},
    {"bandwidth", D::Frequency},
    {"linearity", D::Dimensionless},
    {"cyclic_error", D::Length},
    {"speed_max", D::Speed},
    {"scale_accuracy", D::Strain},
    {"sample_rate", D::Frequency},
    {"sensitivity", D::Sensitivity},
    {"vacuum_max", D::Pressure},
};

const KeyRow kJointKeys[] = {
    {"angle_max", D::Angle},
    {"angle_max_infinite_life", D::Angle},
    {"angle_recommended", D::Angle},
    {"angular_stiffness_bending", D::AngularStiffness},
    {"angular_stiffness_torsion", D::AngularStiffness},
    {"axial_stiffness", D::Stiffness},
    {"radial_stiffness", D::Stiffness},
    {"backlash", D::Length},
    {"friction_torque", D::Torque},
    {"diameter", D::Length},
};

const KeyRow kMaterialKeys[] = {
    {"density", D::Density},
    {"youngs_modulus", D::Pressure},
    {"youngs_modulus_transverse", D::Pressure},
    {"poissons_ratio", D::Dimensionless},
    {"cte", D::ThermalExpansion},
    {"cte_transverse", D::ThermalExpansion},
    {"loss_factor", D::Dimensionless},
};

std::span<const KeyRow> keysOf(Kind kind) {
    switch (kind) {
    case Kind::Actuators:
        return kActuatorKeys;
    case Kind::Sensors:
        return kSensorKeys;
    case Kind::Joints:
        return kJointKeys;
    case Kind::Materials:
        return kMaterialKeys;
    }
    return {};
}

//! Keys that are not quantities.
const std::set<std::string, std::less<>> kTextKeys{
    "id",    "name",  "technology", "level",         "class_id", "source",   "notes",
    "drive", "needs", "vacuum",     "relative_cost", "measures", "isotropic"};

const std::array<std::string_view, 6> kTechnologies[] = {
    {"piezoelectric", "piezoelectric_stepper", "inductive", "pneumatic", "hydraulic", "electric_motor"},
    {"capacitive", "linear_encoder", "interferometer", "optical_lever", "accelerometer", "rate_gyro"},
    {"ball_joint", "universal_joint", "flexure", "", "", ""},
    {"aluminium", "steel", "stainless_steel", "invar", "titanium", "granite"},
};

const std::array<std::string_view, 5> kMeasures{"leg_length", "displacement", "angle", "acceleration",
                                                "angular_rate"};

//! The dimension of a sensor's range/resolution/noise for what it `measures`.
D sensorDimension(std::string_view measures, bool density) {
    if (measures == "angle")
        return density ? D::AngleNoiseDensity : D::Angle;
    if (measures == "acceleration")
        return density ? D::AccelerationNoiseDensity : D::Acceleration;
    if (measures == "angular_rate")
        return density ? D::RateNoiseDensity : D::AngularRate;
    return density ? D::LengthNoiseDensity : D::Length;
}

std::string typeName(const Json& j) {
    switch (j.type()) {
    case Json::value_t::null:
        return "null";
    case Json::value_t::boolean:
        return j.get<bool>() ? "true" : "false";
    case Json::value_t::string:
        return "a string (\"" + j.get<std::string>().substr(0, 40) + "\")";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
        return "a number (" + formatValue(j.get<double>()) + ")";
    case Json::value_t::array:
        return "an array";
    case Json::value_t::object:
        return "an object";
    default:
        return "an unsupported value";
    }
}

//! Reads one file, collecting problems with the file's name.
class FileReader {
public:
    FileReader(Catalogue& catalogue, std::string file, std::string origin)
        : catalogue_(catalogue), file_(std::move(file)), origin_(std::move(origin)) {}

    void read(std::string_view text);

private:
    void error(const std::string& path, const std::string& message) {
        catalogue_.errors.push_back(Problem{file_, path, message, 0, 0});
    }
    void warning(const std::string& path, const std::string& message) {
        catalogue_.warnings.push_back(Problem{file_, path, message, 0, 0});
    }
    std::optional<SourceRef> sourceRef(const Json& j, const std::string& path, Problems& out) const;
    std::optional<Quantity> quantity(const Json& j, const std::string& path, const std::string& key,
                                     D dimension, bool known, Problems& out) const;
    void entry(const Json& j, size_t index, Kind kind, std::set<std::string>& ids);

    Catalogue& catalogue_;
    std::string file_;
    std::string origin_;
    std::set<std::string, std::less<>> source_keys_;
};

std::optional<SourceRef> FileReader::sourceRef(const Json& j, const std::string& path, Problems& out) const {
    auto bad = [&](const std::string& m) {
        out.push_back(Problem{file_, path, m, 0, 0});
        return std::nullopt;
    };
    if (!j.is_object())
        return bad("expected {\"ref\": KEY, \"where\": TEXT}, got " + typeName(j));
    const auto ref = j.find("ref");
    if (ref == j.end() || !ref->is_string())
        return bad("ref: expected the key of a source, got " + (ref == j.end() ? "nothing" : typeName(*ref)));
    if (!source_keys_.contains(ref->get<std::string>()))
        return bad("ref \"" + ref->get<std::string>() + "\" is not in \"sources\"");
    SourceRef r{ref->get<std::string>(), ""};
    if (const auto where = j.find("where"); where != j.end() && where->is_string())
        r.where = where->get<std::string>();
    return r;
}

std::optional<Quantity> FileReader::quantity(const Json& j, const std::string& path, const std::string& key,
                                             D dimension, bool known, Problems& out) const {
    auto bad = [&](const std::string& m) {
        out.push_back(Problem{file_, path, m, 0, 0});
        return std::nullopt;
    };
    if (!j.is_object())
        return bad("expected {\"value\"|\"min\"|\"max\", \"unit\"}, got " + typeName(j) +
                   (j.is_number() || j.is_string() ? ": a figure needs a unit" : ""));
    Quantity q;
    for (const auto& [member, v] : j.items()) {
        if (member == "value" || member == "min" || member == "max") {
            if (!v.is_number())
                return bad(member + ": expected a number, got " + typeName(v));
            const double x = v.get<double>();
            if (!std::isfinite(x))
                return bad(member + ": must be finite, got " + formatValue(x));
            (member == "value" ? q.value : member == "min" ? q.min : q.max) = x;
        } else if (member == "unit") {
            if (!v.is_string())
                return bad("unit: expected a string, got " + typeName(v));
            q.unit = v.get<std::string>();
        } else if (member == "note") {
            if (v.is_string())
                q.note = v.get<std::string>();
        } else if (member == "source") {
            const std::vector<Json> refs = v.is_array() ? v.get<std::vector<Json>>() : std::vector<Json>{v};
            for (const Json& r : refs) {
                auto ref = sourceRef(r, path, out);
                if (!ref) {
                    out.back().message = "source: " + out.back().message;
                    return std::nullopt;
                }
                q.sources.push_back(*ref);
            }
        } else {
            return bad("unexpected member \"" + member +
                       "\" (a quantity has value, min, max, unit, note, source)");
        }
    }
    if (!q.value && !q.min && !q.max)
        return bad("expected {\"value\"|\"min\"|\"max\", \"unit\"}, got no value, min or max");
    if (q.value && (q.min || q.max))
        return bad("give either value or min/max, not both");
    if (q.unit.empty())
        return bad("unit: required (a figure needs a unit)");
    const auto unit = findUnit(q.unit);
    if (!unit) {
        if (known)
            return bad("unit \"" + q.unit + "\" is not accepted (expected " +
                       std::string(dimensionName(dimension)) + ": " + unitList(dimension) + ")");
        return bad("unit \"" + q.unit + "\" is not accepted (docs/catalogue.md lists the units)");
    }
    if (known && unit->dimension != dimension)
        return bad("unit \"" + q.unit + "\" has the wrong dimension (expected " +
                   std::string(dimensionName(dimension)) + ", got " +
                   std::string(dimensionName(unit->dimension)) + ")");
    q.dimension = unit->dimension;
    if (q.min && q.max && *q.min > *q.max)
        return bad("min " + formatValue(*q.min) + " is greater than max " + formatValue(*q.max));
    for (auto* x : {&q.value, &q.min, &q.max})
        if (*x)
            **x *= unit->to_si;
    // Signs (docs/catalogue.md "Bad data").
    const std::string si(siUnit(q.dimension));
    const bool signed_ok = key == "cte" || key == "cte_transverse" || key == "drive_voltage";
    const bool positive = q.dimension == D::Stiffness || q.dimension == D::Pressure ||
                          q.dimension == D::Density || q.dimension == D::Force ||
                          q.dimension == D::Frequency || q.dimension == D::Mass || key == "stroke" ||
                          key == "range";
    if (key == "poissons_ratio") {
        for (double x : {q.low(), q.high()})
            if (!(x > -1.0 && x <= 0.5))
                return bad("must lie in (-1, 0.5], got " + formatValue(x));
    } else if (!signed_ok) {
        const double x = q.low();
        if (positive && !(x > 0))
            return bad("must be > 0 " + si + ", got " + formatValue(x) + " " + si);
        if (!(x >= 0))
            return bad("must be >= 0 " + si + ", got " + formatValue(x) + " " + si);
    }
    return q;
}

void FileReader::entry(const Json& j, size_t index, Kind kind, std::set<std::string>& ids) {
    std::string label = "entry " + std::to_string(index + 1) + " (no id)";
    if (!j.is_object()) {
        error(label, "expected an object, got " + typeName(j));
        return;
    }
    Problems problems;
    Entry e;
    e.kind = kind;
    e.file = file_;
    e.catalogue = origin_;
    const auto id = j.find("id");
    if (id == j.end()) {
        error(label, "id: required");
        return;
    }
    if (!id->is_string() || id->get<std::string>().empty() ||
        !std::all_of(id->get_ref<const std::string&>().begin(), id->get_ref<const std::string&>().end(),
                     [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'; })) {
        error(label, "id: expected lower-case letters, digits and '-', got " + typeName(*id));
        return;
    }
    e.id = id->get<std::string>();
    label = "entry \"" + e.id + "\"";
    auto bad = [&](const std::string& field, const std::string& m) {
        problems.push_back(Problem{file_, label, field + ": " + m, 0, 0});
    };
    auto text = [&](const char* key, bool required, std::string& out) {
        const auto it = j.find(key);
        if (it == j.end()) {
            if (required)
                bad(key, "required");
        } else if (!it->is_string()) {
            bad(key, "expected a string, got " + typeName(*it));
        } else {
            out = it->get<std::string>();
        }
    };
    text("name", true, e.name);
    text("technology", true, e.technology);
    text("level", true, e.level);
    text("class_id", false, e.class_id);
    if (!e.level.empty() && e.level != "class" && e.level != "example")
        bad("level", "expected \"class\" or \"example\", got \"" + e.level + "\"");
    const auto& known_tech = kTechnologies[static_cast<int>(kind)];
    if (!e.technology.empty() &&
        std::find(known_tech.begin(), known_tech.end(), e.technology) == known_tech.end() &&
        !(kind == Kind::Materials && e.technology == "carbon_fibre_composite"))
        warning(label + ": technology",
                "\"" + e.technology + "\" is not a known technology; only generic rules apply");
    if (const auto s = j.find("source"); s == j.end()) {
        bad("source", "required");
    } else if (auto ref = sourceRef(*s, label + ": source", problems)) {
        e.source = *ref;
    }
    if (kind == Kind::Sensors) {
        text("measures", true, e.measures);
        if (!e.measures.empty() &&
            std::find(kMeasures.begin(), kMeasures.end(), e.measures) == kMeasures.end()) {
            bad("measures",
                "expected one of leg_length, displacement, angle, acceleration, angular_rate, got \"" +
                    e.measures + "\"");
            e.measures.clear();
        }
    }
    if (kind == Kind::Materials) {
        const auto iso = j.find("isotropic");
        if (iso == j.end())
            bad("isotropic", "required (true, or false for a laminate)");
        else if (!iso->is_boolean())
            bad("isotropic", "expected true or false, got " + typeName(*iso));
        else
            e.isotropic = iso->get<bool>();
    }
    auto strings = [&](const char* key, std::vector<std::string>& out) {
        const auto it = j.find(key);
        if (it == j.end())
            return;
        if (!it->is_array()) {
            bad(key, "expected an array of strings, got " + typeName(*it));
            return;
        }
        for (const Json& s : *it) {
            if (!s.is_string()) {
                bad(key, "expected an array of strings, got " + typeName(s) + " in it");
                return;
            }
            out.push_back(s.get<std::string>());
        }
    };
    strings("needs", e.needs);
    strings("notes", e.notes);
    for (const char* key : {"drive", "vacuum", "relative_cost"}) {
        std::string value;
        text(key, false, value);
        if (!value.empty())
            e.texts[key] = value;
    }
    for (const auto& [key, value] : j.items()) {
        if (kTextKeys.contains(key))
            continue;
        if (key.ends_with("_source") && kTextKeys.contains(key.substr(0, key.size() - 7))) {
            sourceRef(value, label + ": " + key, problems);
            continue;
        }
        const auto keys = keysOf(kind);
        const auto row =
            std::find_if(keys.begin(), keys.end(), [&k = key](const KeyRow& r) { return r.key == k; });
        const bool known = row != keys.end();
        D dimension = known ? row->dimension : D::Dimensionless;
        if (known && row->sensor_q)
            dimension = sensorDimension(e.measures, row->sensor_noise_density);
        if (!known) {
            warning(label + ": " + key, "unknown key, kept as it is");
            if (!value.is_object())
                continue;
        }
        const size_t before = problems.size();
        auto q = quantity(value, label, key, dimension, known, problems);
        for (size_t k = before; k < problems.size(); ++k)
            problems[k].message = key + ": " + problems[k].message;
        if (q)
            e.quantities.emplace(key, std::move(*q));
    }
    if (!problems.empty()) {
        catalogue_.errors.insert(catalogue_.errors.end(), problems.begin(), problems.end());
        return;
    }
    if (!ids.insert(e.id).second) {
        error(label, "id: \"" + e.id + "\" appears twice in this file; the second is skipped");
        return;
    }
    for (Entry& old : catalogue_.entries) {
        if (old.kind == kind && old.id == e.id) {
            warning(label, "replaces the entry of the same id from " + old.file + " (" + old.catalogue + ")");
            old = std::move(e);
            return;
        }
    }
    catalogue_.entries.push_back(std::move(e));
}

void FileReader::read(std::string_view text) {
    if (text.size() > kMaxCatalogueFileBytes) {
        error("", "larger than a catalogue file can be (at most " + std::to_string(kMaxCatalogueFileBytes) +
                      " bytes)");
        return;
    }
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);
    // nlohmann's parser recurses: refuse deep nesting before parsing (as the design-file reader does).
    int depth = 0;
    bool in_string = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > 64) {
                error("", "arrays and objects nested deeper than 64 levels; a catalogue needs 4");
                return;
            }
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    Json root;
    try {
        root = Json::parse(text.begin(), text.end());
    } catch (const Json::exception& e) {
        std::string what = e.what();
        const auto colon = what.find(": ", what.find("parse error"));
        const auto bracket = what.find("] ");
        Problem p{file_, "",
                  "invalid JSON: " + (colon != std::string::npos     ? what.substr(colon + 2)
                                      : bracket != std::string::npos ? what.substr(bracket + 2)
                                                                     : what),
                  0, 0};
        if (const auto* parse = dynamic_cast<const Json::parse_error*>(&e)) {
            // byte: the 1-based position where parsing stopped.
            p.line = 1;
            p.column = 1;
            for (size_t i = 0; i + 1 < parse->byte && i < text.size(); ++i) {
                if (text[i] == '\n') {
                    ++p.line;
                    p.column = 1;
                } else {
                    ++p.column;
                }
            }
        }
        catalogue_.errors.push_back(p);
        return;
    }
    if (!root.is_object()) {
        error("", "expected a JSON object at the top level, got " + typeName(root));
        return;
    }
    const auto format = root.find("format");
    if (format == root.end() || !format->is_string() || format->get<std::string>() != kCatalogueFormat) {
        error("format", "expected \"" + std::string(kCatalogueFormat) + "\", got " +
                            (format == root.end() ? "nothing" : typeName(*format)));
        return;
    }
    const auto version = root.find("version");
    if (version == root.end() || !version->is_number_integer() ||
        version->get<long long>() != kCatalogueVersion) {
        error("version", "expected " + std::to_string(kCatalogueVersion) + ", got " +
                             (version == root.end() ? "nothing" : typeName(*version)));
        return;
    }
    const auto kind_node = root.find("kind");
    const auto kind = kind_node != root.end() && kind_node->is_string()
                          ? enumFromName<Kind>(kind_node->get<std::string>())
                          : std::nullopt;
    if (!kind) {
        error("kind", "expected " + enumNameList<Kind>(", ", " or ", "\"") + ", got " +
                          (kind_node == root.end() ? "nothing" : typeName(*kind_node)));
        return;
    }
    const auto sources = root.find("sources");
    if (sources == root.end() || !sources->is_object()) {
        error("sources", "expected an object of sources, got " +
                             (sources == root.end() ? "nothing" : typeName(*sources)));
        return;
    }
    for (const auto& [key, s] : sources->items()) {
        Source source;
        bool ok = s.is_object();
        for (auto [field, out] : {std::pair{"document", &source.document},
                                  std::pair{"publisher", &source.publisher}, std::pair{"url", &source.url}}) {
            const auto it = ok ? s.find(field) : s.end();
            if (!ok || it == s.end() || !it->is_string()) {
                error("sources." + key, std::string(field) + ": required (a string)");
                ok = false;
                break;
            }
            *out = it->get<std::string>();
        }
        if (!ok)
            continue;
        source_keys_.insert(key);
        catalogue_.sources[key] = source;
    }
    const auto entries = root.find("entries");
    if (entries == root.end() || !entries->is_array()) {
        error("entries", "expected an array of entries, got " +
                             (entries == root.end() ? "nothing" : typeName(*entries)));
        return;
    }
    std::set<std::string> ids;
    for (size_t i = 0; i < entries->size(); ++i)
        entry((*entries)[i], i, *kind, ids);
    for (const Entry& e : catalogue_.entries)
        if (e.file == file_ && !e.class_id.empty() && !catalogue_.find(e.kind, e.class_id))
            warning("entry \"" + e.id + "\": class_id", "\"" + e.class_id + "\" is not loaded");
}

} // namespace

const Quantity* Entry::quantity(std::string_view key) const {
    const auto it = quantities.find(key);
    return it == quantities.end() ? nullptr : &it->second;
}

const Entry* Catalogue::find(Kind kind, std::string_view id) const {
    for (const Entry& e : entries)
        if (e.kind == kind && e.id == id)
            return &e;
    return nullptr;
}

std::vector<const Entry*> Catalogue::ofKind(Kind kind) const {
    std::vector<const Entry*> out;
    for (const Entry& e : entries)
        if (e.kind == kind)
            out.push_back(&e);
    return out;
}

void addCatalogueText(Catalogue& catalogue, std::string_view text, const std::string& file,
                      const std::string& origin) {
    FileReader(catalogue, file, origin).read(text);
}

void addCatalogueFolder(Catalogue& catalogue, const std::filesystem::path& folder, const std::string& origin,
                        bool required) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) {
        if (required)
            catalogue.errors.push_back(
                Problem{folder.string(), "", "is not a folder of catalogue files", 0, 0});
        return;
    }
    std::vector<fs::path> files;
    for (const auto& item : fs::directory_iterator(folder, ec))
        if (item.path().extension() == ".json" && item.is_regular_file(ec))
            files.push_back(item.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& path : files) {
        const std::string name = origin == "shipped" ? path.filename().string() : path.string();
        const auto size = fs::file_size(path, ec);
        if (!ec && size > kMaxCatalogueFileBytes) {
            catalogue.errors.push_back(Problem{name, "",
                                               "larger than a catalogue file can be (at most " +
                                                   std::to_string(kMaxCatalogueFileBytes) + " bytes)",
                                               0, 0});
            continue;
        }
        std::ifstream in(path, std::ios::binary);
        if (!in) {
            catalogue.errors.push_back(Problem{name, "", "cannot open", 0, 0});
            continue;
        }
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        addCatalogueText(catalogue, text, name, origin);
    }
}

std::filesystem::path shippedCatalogueFolder() {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path() / ".." / "share" / "stewart-designer" / "catalogue";
        if (fs::is_directory(installed, ec))
            return fs::weakly_canonical(installed, ec);
    }
#ifdef STEWART_SHIPPED_CATALOGUE_DIR
    if (fs::is_directory(STEWART_SHIPPED_CATALOGUE_DIR, ec))
        return STEWART_SHIPPED_CATALOGUE_DIR;
#endif
    return {};
}

std::filesystem::path userCatalogueFolder() {
    if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg)
        return std::filesystem::path(xdg) / "stewart-designer" / "catalogue";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::filesystem::path(home) / ".local" / "share" / "stewart-designer" / "catalogue";
    return {};
}

std::vector<std::filesystem::path> catalogueFolderList(std::string_view list) {
    std::vector<std::filesystem::path> out;
    while (!list.empty()) {
        const std::size_t colon = std::min(list.find(':'), list.size());
        if (colon > 0)
            out.emplace_back(std::string(list.substr(0, colon)));
        list.remove_prefix(std::min(colon + 1, list.size()));
    }
    return out;
}

Catalogue loadCatalogues(const std::vector<std::filesystem::path>& extra) {
    Catalogue catalogue;
    const auto shipped = shippedCatalogueFolder();
    if (shipped.empty())
        catalogue.errors.push_back(
            Problem{"resources/catalogue", "", "the shipped catalogue was not found", 0, 0});
    else
        addCatalogueFolder(catalogue, shipped, "shipped", true);
    if (const auto user = userCatalogueFolder(); !user.empty())
        addCatalogueFolder(catalogue, user, "user", false);
    for (const auto& folder : extra)
        addCatalogueFolder(catalogue, folder, folder.string(), true);
    return catalogue;
}

} // namespace stewart::catalogue
