#include "stewart/io/design_file.h"

#include "stewart/model/parameters.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <optional>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace stewart {

using Json = nlohmann::ordered_json;

namespace {

std::string typeName(const Json& j) {
    if (j.is_null())
        return "null";
    if (j.is_boolean())
        return "a boolean";
    if (j.is_number())
        return "a number";
    if (j.is_string())
        return "a string (\"" + j.get<std::string>() + "\")";
    if (j.is_array())
        return "an array of " + std::to_string(j.size());
    return "an object";
}

//! Splits "geometry.base_radius" into its keys.
std::vector<std::string> splitPath(std::string_view path) {
    std::vector<std::string> keys;
    size_t start = 0;
    while (start <= path.size()) {
        const size_t dot = path.find('.', start);
        keys.emplace_back(
            path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
        if (dot == std::string_view::npos)
            break;
        start = dot + 1;
    }
    return keys;
}

//! "center_of_mass[2]" -> {"center_of_mass", {2}}; "inertia[0][1]" -> {"inertia", {0, 1}}; "mass" -> {"mass",
//! {}}.
std::pair<std::string, std::vector<size_t>> splitIndex(const std::string& key) {
    const auto open = key.find('[');
    if (open == std::string::npos || key.back() != ']')
        return {key, {}};
    std::vector<size_t> indices;
    for (size_t at = open; at < key.size() && key[at] == '[';) {
        const size_t close = key.find(']', at);
        indices.push_back(static_cast<size_t>(std::stoul(key.substr(at + 1, close - at - 1))));
        at = close + 1;
    }
    return {key.substr(0, open), indices};
}

//! The node at a parameter-table path (`payload.mass`, `payload.center_of_mass[1]`, `payload.inertia[0][1]`),
//! or nullptr.
const Json* lookup(const Json& root, std::string_view path) {
    const Json* node = &root;
    for (const auto& part : splitPath(path)) {
        const auto [key, indices] = splitIndex(part);
        if (!node->is_object())
            return nullptr;
        auto it = node->find(key);
        if (it == node->end())
            return nullptr;
        node = &*it;
        for (const size_t index : indices) {
            if (!node->is_array() || index >= node->size())
                return nullptr;
            node = &(*node)[index];
        }
    }
    return node;
}

//! The node at `path`, made (objects, and arrays padded with zeros) where missing.
Json& ensure(Json& root, std::string_view path) {
    Json* node = &root;
    for (const auto& part : splitPath(path)) {
        const auto [key, indices] = splitIndex(part);
        if (!node->is_object())
            *node = Json::object();
        node = &(*node)[key];
        for (const size_t index : indices) {
            if (!node->is_array())
                *node = Json::array();
            while (node->size() <= index)
                node->push_back(0.0);
            node = &(*node)[index];
        }
    }
    return *node;
}

//! "payload.center_of_mass[1]" and "payload.inertia[0][1]" -> "payload.center_of_mass", "payload.inertia"
//! (the array a component row lives in), or "" for a scalar path.
std::string arrayOf(std::string_view path) {
    const auto open = path.find('[');
    return open == std::string_view::npos ? std::string() : std::string(path.substr(0, open));
}

//! True for a row of a symmetric matrix (two indices, `payload.inertia[0][1]`): the table holds its diagonal
//! and upper triangle, the file either the diagonal alone (a vector) or the whole matrix.
bool isMatrixRow(std::string_view path) {
    return std::count(path.begin(), path.end(), '[') == 2;
}

//! Number of table rows that are components of the array at `array_path`.
size_t componentCount(const std::string& array_path) {
    size_t n = 0;
    for (const ParameterSpec& spec : designParameters())
        n += arrayOf(spec.json_path) == array_path ? 1 : 0;
    return n;
}

//! The order n of the symmetric matrix at `array_path` (its table rows are the n(n+1)/2 entries i <= j).
size_t matrixOrder(const std::string& array_path) {
    size_t n = 0;
    while (n * (n + 1) / 2 < componentCount(array_path))
        ++n;
    return n;
}

//! The symmetric matrix at `array_path` from its table rows, as the file writes it: the diagonal alone when
//! every off-diagonal entry is 0, else the whole matrix (rows of numbers).
Json matrixJson(const Design& d, const std::string& array_path) {
    const size_t n = matrixOrder(array_path);
    std::vector<std::vector<double>> m(n, std::vector<double>(n, 0.0));
    bool diagonal = true;
    for (const ParameterSpec& spec : designParameters()) {
        if (arrayOf(spec.json_path) != array_path)
            continue;
        const auto [key, ij] = splitIndex(std::string(splitPath(spec.json_path).back()));
        m[ij[0]][ij[1]] = m[ij[1]][ij[0]] = spec.get(d);
        diagonal = diagonal && (ij[0] == ij[1] || spec.get(d) == 0.0);
    }
    if (!diagonal)
        return Json(m);
    std::vector<double> v(n);
    for (size_t i = 0; i < n; ++i)
        v[i] = m[i][i];
    return Json(v);
}

//! "pid" or "none".
std::string describeChoices(const ParameterSpec& spec) {
    std::string out;
    for (size_t k = 0; k < spec.choices.size(); ++k) {
        if (k > 0)
            out += k + 1 == spec.choices.size() ? " or " : ", ";
        out += '"';
        out += spec.choices[k];
        out += '"';
    }
    return out;
}

//! The JSON a row's value is written as.
Json rowJson(const ParameterSpec& spec, double value) {
    switch (spec.type) {
    case ParameterType::Integer:
        return static_cast<long long>(std::llround(value));
    case ParameterType::Boolean:
        return value != 0.0;
    case ParameterType::Choice:
        return std::string(choiceName(spec, value));
    default:
        return value;
    }
}

//! Removes the key at a table path (`struts.actuator_bandwidth`) if it is there; empty parents stay.
void erase(Json& root, std::string_view path) {
    const auto keys = splitPath(path);
    Json* node = &root;
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
        if (!node->is_object() || !node->contains(keys[k]))
            return;
        node = &(*node)[keys[k]];
    }
    if (node->is_object())
        node->erase(keys.back());
}

class Reader {
public:
    Reader(const Json& root, const std::string& source) : root_(root), source_(source) {}

    void problem(const std::string& path, const std::string& message) {
        problems_.push_back(Problem{source_, path, message, 0, 0});
    }

    //! A number at `path` if present and of the right type; reports wrong types.
    std::optional<double> number(const std::string& path, const Json* node) {
        if (!node)
            return std::nullopt;
        if (!node->is_number()) {
            problem(path, "expected a number, got " + typeName(*node));
            return std::nullopt;
        }
        return node->get<double>();
    }

    //! The value of a table row as its type spells it (number, integer, boolean or choice name).
    std::optional<double> value(const ParameterSpec& spec, const Json* node) {
        const std::string path(spec.json_path);
        switch (spec.type) {
        case ParameterType::Real:
            return number(path, node);
        case ParameterType::Integer:
            if (node->is_number_integer())
                return node->get<double>();
            if (node->is_number() && node->get<double>() == std::floor(node->get<double>()))
                return node->get<double>();
            problem(path, "expected an integer, got " + typeName(*node) +
                              (node->is_number() ? " (" + formatValue(node->get<double>()) + ")" : ""));
            return std::nullopt;
        case ParameterType::Boolean:
            if (node->is_boolean())
                return node->get<bool>() ? 1.0 : 0.0;
            problem(path, "expected true or false, got " + typeName(*node));
            return std::nullopt;
        case ParameterType::Choice:
            if (node->is_string())
                if (auto v = choiceValue(spec, node->get<std::string>()))
                    return v;
            problem(path, "expected " + describeChoices(spec) + ", got " + typeName(*node));
            return std::nullopt;
        }
        return std::nullopt;
    }

    std::optional<Vector3> vector3(const std::string& path, const Json* node) {
        if (!node)
            return std::nullopt;
        if (!node->is_array() || node->size() != 3) {
            problem(path, "expected an array of 3 numbers [x, y, z], got " + typeName(*node));
            return std::nullopt;
        }
        Vector3 v;
        bool ok = true;
        for (int k = 0; k < 3; ++k) {
            auto x = number(path + "[" + std::to_string(k) + "]", &(*node)[k]);
            ok = ok && x.has_value();
            v[k] = x.value_or(0.0);
        }
        return ok ? std::optional(v) : std::nullopt;
    }

    std::optional<Joints> joints(const std::string& path, const Json* node) {
        if (!node) {
            problem(path, "missing: a general geometry needs six joints [[x, y, z], ...] in metres");
            return std::nullopt;
        }
        if (!node->is_array() || node->size() != 6) {
            problem(path, "expected an array of 6 joints [[x, y, z], ...], got " + typeName(*node));
            return std::nullopt;
        }
        Joints out;
        bool ok = true;
        for (int i = 0; i < 6; ++i) {
            auto v = vector3(path + "[" + std::to_string(i) + "]", &(*node)[i]);
            ok = ok && v.has_value();
            if (v)
                out.col(i) = *v;
        }
        return ok ? std::optional(out) : std::nullopt;
    }

    void requireObject(const std::string& path, bool required) {
        const Json* node = lookup(root_, path);
        if (!node) {
            if (required)
                problem(path, "missing: expected an object");
            return;
        }
        if (!node->is_object())
            problem(path, "expected an object, got " + typeName(*node));
    }

    const Json& root_;
    const std::string& source_;
    Problems problems_;
};

void locate(std::string_view text, size_t byte, int& line, int& column) {
    line = 1;
    column = 1;
    const size_t end = std::min(byte, text.size());
    for (size_t i = 0; i < end; ++i) {
        if (text[i] == '\n')
            ++line, column = 1;
        else
            ++column;
    }
}

} // namespace

namespace {

//! Where `text` first nests arrays and objects deeper than kMaxDesignNesting (outside strings), or npos.
//! Checked before parsing: nlohmann-json copies and destroys nested values recursively, so a file of a few
//! hundred kB of brackets would overflow the stack (found by fuzz_design_file).
size_t firstTooDeep(std::string_view text) {
    int depth = 0;
    bool in_string = false, escaped = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxDesignNesting)
                return i;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return std::string_view::npos;
}

//! `bytes`: the size when known.
std::string tooLarge(std::optional<std::uintmax_t> bytes) {
    return "is " + (bytes ? std::to_string(*bytes) + " bytes, " : std::string()) +
           "larger than a design file can be (at most " + std::to_string(kMaxDesignFileBytes) +
           " bytes, 4 MiB)";
}

Json componentJson(const ComponentChoice& choice) {
    Json j = Json::object();
    j["id"] = choice.id;
    j["catalogue"] = choice.catalogue;
    return j;
}

//! `components` (docs/catalogue.md): an object whose known kinds are {"id": string, "catalogue": string}.
void readComponents(Reader& r, const Json* node, Components& out) {
    if (!node)
        return;
    if (!node->is_object()) {
        r.problem("components", "expected an object, got " + typeName(*node));
        return;
    }
    for (const std::string_view kind : kComponentKinds) {
        const std::string path = "components." + std::string(kind);
        const Json* choice = lookup(*node, kind);
        if (!choice)
            continue;
        const Json* id = choice->is_object() ? lookup(*choice, "id") : nullptr;
        if (!id || !id->is_string() || id->get<std::string>().empty()) {
            r.problem(path + ".id", "expected the chosen entry's id (a string), got " +
                                        (id ? typeName(*id) : std::string("nothing")));
            continue;
        }
        const Json* from = lookup(*choice, "catalogue");
        if (from && !from->is_string()) {
            r.problem(path + ".catalogue", "expected a string, got " + typeName(*from));
            continue;
        }
        out[std::string(kind)] =
            ComponentChoice{id->get<std::string>(), from ? from->get<std::string>() : ""};
    }
}

} // namespace

Result<DesignFile> parseDesign(std::string_view text, const std::string& source) {
    Result<DesignFile> result;
    if (text.size() > kMaxDesignFileBytes) {
        result.problems.push_back({source, "", tooLarge(text.size()), 0, 0});
        return result;
    }
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);
    if (const size_t at = firstTooDeep(text); at != std::string_view::npos) {
        Problem p{source, "", "", 0, 0};
        locate(text, at, p.line, p.column);
        p.message = "arrays and objects nested deeper than " + std::to_string(kMaxDesignNesting) +
                    " levels; a design file needs at most 4";
        result.problems.push_back(p);
        return result;
    }
    Json root;
    try {
        root = Json::parse(text.begin(), text.end());
    } catch (const Json::parse_error& e) {
        Problem p{source, "", "", 0, 0};
        // e.byte is the 1-based position of the character where parsing stopped.
        locate(text, e.byte > 0 ? e.byte - 1 : 0, p.line, p.column);
        std::string what = e.what();
        const auto colon = what.find(": ", what.find("parse error"));
        p.message = "invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2));
        result.problems.push_back(p);
        return result;
    } catch (const Json::exception& e) {
        // A number too large for a double ("1e999") is reported without a position: find its token.
        Problem p{source, "", "", 0, 0};
        std::string what = e.what();
        const auto open = what.find('\''), close = what.rfind('\'');
        if (open != std::string::npos && close > open) {
            const auto at = text.find(what.substr(open + 1, close - open - 1));
            if (at != std::string_view::npos)
                locate(text, at, p.line, p.column);
        }
        const auto bracket = what.find("] ");
        p.message = "invalid JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2)) +
                    " (a number must be finite and within ±1.8e308)";
        result.problems.push_back(p);
        return result;
    }

    Reader r(root, source);
    if (!root.is_object()) {
        r.problem("", "expected a JSON object at the top level, got " + typeName(root));
        result.problems = r.problems_;
        return result;
    }

    const Json* format = lookup(root, "format");
    if (!format)
        r.problem("format", "missing: expected \"" + std::string(kDesignFormat) + "\"");
    else if (!format->is_string() || format->get<std::string>() != kDesignFormat)
        r.problem("format", "expected \"" + std::string(kDesignFormat) + "\", got " + typeName(*format));
    const Json* version = lookup(root, "version");
    if (!version)
        r.problem("version", "missing: expected " + std::to_string(kDesignVersion));
    else if (!version->is_number_integer())
        r.problem("version", "expected an integer, got " + typeName(*version));
    else if (version->get<long long>() > kDesignVersion || version->get<long long>() < 1)
        r.problem("version", "version " + std::to_string(version->get<long long>()) +
                                 " is not supported; this build reads versions 1 to " +
                                 std::to_string(kDesignVersion));

    Design d;
    if (const Json* name = lookup(root, "name")) {
        if (name->is_string())
            d.name = name->get<std::string>();
        else
            r.problem("name", "expected a string, got " + typeName(*name));
    }

    r.requireObject("geometry", true);
    for (const char* section : {"limits", "payload", "requirements", "environment", "struts", "struts.lower",
                                "struts.upper", "sensors", "sensors.leg_length", "control"})
        r.requireObject(section, false);
    d.kind = GeometryKind::Symmetric;
    if (const Json* k = lookup(root, "geometry.kind")) {
        const auto kind = k->is_string() ? enumFromName<GeometryKind>(k->get<std::string>()) : std::nullopt;
        if (kind)
            d.kind = *kind;
        else
            r.problem("geometry.kind",
                      "expected " + enumNameList<GeometryKind>(", ", " or ", "\"") + ", got " + typeName(*k));
    }

    // A symmetric matrix (`payload.inertia`) is read as its whole n×n form: a vector of n numbers is its
    // diagonal; a whole matrix must be symmetric to a relative kSymmetryTolerance (a matrix computed in a
    // script, R·diag·Rᵀ, is symmetric only to rounding) and is read from its upper triangle. A wrong one is
    // reported once and read as the defaults.
    constexpr double kSymmetryTolerance = 1e-12;
    std::vector<std::string> bad_arrays, matrices;
    Json rows = root;
    for (const ParameterSpec& spec : designParameters()) {
        const std::string array = arrayOf(spec.json_path);
        if (!isMatrixRow(spec.json_path) || !appliesTo(spec, d.kind) ||
            std::find(matrices.begin(), matrices.end(), array) != matrices.end())
            continue;
        matrices.push_back(array);
        const Json* node = lookup(root, array);
        if (!node)
            continue;
        const size_t n = matrixOrder(array);
        const auto at = [&](size_t i) { return array + "[" + std::to_string(i) + "]"; };
        const auto at2 = [&](size_t i, size_t j) { return at(i) + "[" + std::to_string(j) + "]"; };
        auto sized = [n](const Json& a) { return a.is_array() && a.size() == n; };
        const bool vector = sized(*node) && std::none_of(node->begin(), node->end(),
                                                         [](const Json& x) { return x.is_array(); });
        const bool whole = sized(*node) && std::all_of(node->begin(), node->end(), sized);
        if (!vector && !whole) {
            r.problem(array, "expected " + std::to_string(n) + " numbers (the diagonal) or a " +
                                 std::to_string(n) + "×" + std::to_string(n) + " matrix, got " +
                                 typeName(*node));
            bad_arrays.push_back(array);
            continue;
        }
        bool ok = true;
        auto entry = [&](const Json& x, const std::string& path) {
            if (!x.is_number())
                r.problem(path, "expected a number, got " + typeName(x)), ok = false;
        };
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j < (vector ? 1 : n); ++j)
                entry(vector ? (*node)[i] : (*node)[i][j], vector ? at(i) : at2(i, j));
        for (size_t i = 0; ok && whole && i < n; ++i)
            for (size_t j = i + 1; j < n; ++j)
                if (const double upper = (*node)[i][j].get<double>(), lower = (*node)[j][i].get<double>();
                    !(std::abs(upper - lower) <=
                      kSymmetryTolerance * std::max(std::abs(upper), std::abs(lower)))) {
                    r.problem(at2(j, i), "must equal " + at2(i, j) + " (" + formatValue(upper) +
                                             "): the matrix is symmetric (to a relative 1e-12), got " +
                                             formatValue(lower) + ", which differs by " +
                                             formatValue(lower - upper));
                    ok = false;
                }
        if (!ok) {
            bad_arrays.push_back(array);
            continue;
        }
        if (vector) {
            Json m = Json::array();
            for (size_t i = 0; i < n; ++i) {
                m.push_back(Json(std::vector<double>(n, 0.0)));
                m[i][i] = (*node)[i];
            }
            ensure(rows, array) = m;
        }
    }

    // Every row of the parameter table: type, presence and range. A vector component row
    // (`payload.center_of_mass[1]`) needs its array to hold one number per component; a wrong array is
    // reported once, for the array.
    for (const ParameterSpec& spec : designParameters()) {
        if (!appliesTo(spec, d.kind))
            continue;
        const std::string path(spec.json_path);
        if (const std::string array = arrayOf(path); !array.empty()) {
            if (std::find(bad_arrays.begin(), bad_arrays.end(), array) != bad_arrays.end()) {
                spec.set(d, spec.default_value);
                continue;
            }
            const Json* node = lookup(rows, array);
            const size_t n = componentCount(array);
            if (node && !isMatrixRow(path) && (!node->is_array() || node->size() != n)) {
                r.problem(array, "expected an array of " + std::to_string(n) + " numbers" +
                                     (n == 3 ? " [x, y, z]" : "") + ", got " + typeName(*node));
                bad_arrays.push_back(array);
                spec.set(d, spec.default_value);
                continue;
            }
        }
        const Json* node = lookup(rows, path);
        if (!node) {
            if (spec.required && lookup(root, "geometry"))
                r.problem(path, "missing: expected a number in " + std::string(spec.si_unit));
            if (spec.optional)
                spec.clear(d);
            else
                spec.set(d, spec.default_value);
            continue;
        }
        if (auto v = r.value(spec, node)) {
            if (auto p = checkParameter(spec, *v)) {
                p->file = source;
                r.problems_.push_back(*p);
            }
            spec.set(d, *v);
        }
    }
    readComponents(r, lookup(root, "components"), d.components);
    if (d.kind == GeometryKind::General) {
        auto b = r.joints("geometry.base_joints", lookup(root, "geometry.base_joints"));
        auto a = r.joints("geometry.platform_joints", lookup(root, "geometry.platform_joints"));
        if (b)
            d.base_joints = *b;
        if (a)
            d.platform_joints = *a;
    }

    // Cross-field checks (limits in order, coincident joints) run even when a value above was wrong, so every
    // problem is listed at once; a check on a path already reported (or inside/around it) is not repeated.
    d.updateJoints();
    const Problems reported = r.problems_;
    auto overlaps = [&](const std::string& path) {
        for (const Problem& q : reported)
            if (q.path.starts_with(path) || path.starts_with(q.path))
                return true;
        return false;
    };
    for (Problem p : validate(d)) {
        if (overlaps(p.path))
            continue;
        p.file = source;
        r.problems_.push_back(p);
    }
    result.problems = r.problems_;
    if (result.problems.empty())
        result.value = DesignFile{d, root};
    return result;
}

Result<DesignFile> readDesignFile(const std::filesystem::path& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        Result<DesignFile> r;
        r.problems.push_back({path.string(), "", "is a directory, not a design file", 0, 0});
        return r;
    }
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxDesignFileBytes) {
        Result<DesignFile> r;
        r.problems.push_back({path.string(), "", tooLarge(size), 0, 0});
        return r;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        Result<DesignFile> r;
        r.problems.push_back({path.string(), "", std::string("cannot open: ") + std::strerror(errno), 0, 0});
        return r;
    }
    // Never more than the limit, whatever the size said (a pipe has none, a file may be growing).
    std::string text;
    if (!ec)
        text.reserve(static_cast<std::size_t>(size));
    std::array<char, 1 << 16> chunk{};
    while (text.size() <= kMaxDesignFileBytes && (in.read(chunk.data(), chunk.size()) || in.gcount() > 0))
        text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxDesignFileBytes) {
        Result<DesignFile> r;
        r.problems.push_back({path.string(), "", tooLarge(std::nullopt), 0, 0});
        return r;
    }
    return parseDesign(text, path.string());
}

Json designToJson(const DesignFile& file) {
    return designToJson(file.design, file.document);
}

Json designToJson(const Design& d, const Json& document) {
    Json root = document.is_object() ? document : Json::object();
    root["format"] = std::string(kDesignFormat);
    root["version"] = kDesignVersion;
    root["name"] = d.name;

    Json& geometry = ensure(root, "geometry");
    if (!geometry.is_object())
        geometry = Json::object();
    geometry["kind"] = std::string(enumName(d.kind));
    // Drop the keys of the other kind so a design converted from one kind to the other is unambiguous.
    for (const ParameterSpec& spec : designParameters())
        if (!appliesTo(spec, d.kind))
            geometry.erase(std::string(splitPath(spec.json_path).back()));
    if (d.kind == GeometryKind::Symmetric) {
        geometry.erase("base_joints");
        geometry.erase("platform_joints");
    } else {
        auto joints = [](const Joints& j) {
            Json a = Json::array();
            for (int i = 0; i < 6; ++i)
                a.push_back({j(0, i), j(1, i), j(2, i)});
            return a;
        };
        geometry["base_joints"] = joints(d.base_joints);
        geometry["platform_joints"] = joints(d.platform_joints);
    }
    for (const ParameterSpec& spec : designParameters()) {
        if (!appliesTo(spec, d.kind))
            continue;
        if (isMatrixRow(spec.json_path)) {
            ensure(root, arrayOf(spec.json_path)) = matrixJson(d, arrayOf(spec.json_path));
            continue;
        }
        // An array of the wrong shape (kept from the document) is replaced by the design's values.
        if (const std::string array = arrayOf(spec.json_path); !array.empty()) {
            Json& node = ensure(root, array);
            const size_t n = componentCount(array);
            if (!node.is_array() || node.size() != n)
                node = Json(std::vector<double>(n, 0.0));
        }
        if (!isPresent(spec, d))
            erase(root, spec.json_path);
        else
            ensure(root, spec.json_path) = rowJson(spec, spec.get(d));
    }
    // `components`: the chosen entries; other keys inside it are kept like any unknown key.
    Json& components = root["components"];
    if (!components.is_object())
        components = Json::object();
    for (const std::string_view kind : kComponentKinds) {
        const auto chosen = d.components.find(kind);
        if (chosen == d.components.end())
            components.erase(std::string(kind));
        else
            components[std::string(kind)] = componentJson(chosen->second);
    }
    if (components.empty())
        root.erase("components");
    return root;
}

std::string serializeDesign(const DesignFile& file) {
    return designToJson(file).dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

Problems writeFileAtomically(const std::filesystem::path& path, std::string_view text, bool overwrite) {
    return writeFileAtomically(
        path, [text](const TextSink& sink) { sink(text); }, overwrite);
}

Problems writeFileAtomically(const std::filesystem::path& path,
                             const std::function<void(const TextSink&)>& produce, bool overwrite) {
    const std::string name = path.string();
    auto fail = [&](const std::string& what) { return Problems{Problem{name, "", what, 0, 0}}; };
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        return fail("is a directory; choose a file name");
    if (!overwrite && std::filesystem::exists(path, ec))
        return fail("exists already; not overwritten (ask for it explicitly)");
    const std::filesystem::path dir =
        path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    std::string tmpl = (dir / ("." + path.filename().string() + ".tmp-XXXXXX")).string();
    const int fd = ::mkstemp(tmpl.data());
    if (fd < 0)
        return fail(std::string("cannot create a temporary file in ") + dir.string() + ": " +
                    std::strerror(errno));
    int write_error = 0;
    const TextSink sink = [&](std::string_view text) {
        size_t written = 0;
        while (write_error == 0 && written < text.size()) {
            const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
            if (n < 0 && errno != EINTR)
                write_error = errno;
            else if (n > 0)
                written += static_cast<size_t>(n);
        }
        return write_error == 0;
    };
    produce(sink);
    if (write_error != 0) {
        ::close(fd);
        ::unlink(tmpl.c_str());
        return fail(std::string("cannot write: ") + std::strerror(write_error));
    }
    // Keep the permissions of the file being replaced; a new file gets rw-r--r-- (less the umask).
    struct stat st {};
    const mode_t mode = ::stat(name.c_str(), &st) == 0 ? st.st_mode & 07777 : 0644;
    ::fchmod(fd, mode);
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        const std::string err = std::strerror(errno);
        ::unlink(tmpl.c_str());
        return fail("cannot flush to disk: " + err);
    }
    if (::rename(tmpl.c_str(), name.c_str()) != 0) {
        const std::string err = std::strerror(errno);
        ::unlink(tmpl.c_str());
        return fail("cannot replace: " + err);
    }
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
    }
    return {};
}

Problems writeDesignFile(const std::filesystem::path& path, const DesignFile& file, bool overwrite) {
    const Problems problems = validate(file.design);
    if (!problems.empty()) {
        Problems out;
        for (Problem p : problems) {
            p.file = path.string();
            p.message = "not saved: " + p.message;
            out.push_back(p);
        }
        return out;
    }
    return writeFileAtomically(path, serializeDesign(file), overwrite);
}

} // namespace stewart
