#include "stewart/io/unknown_keys.h"

#include "stewart/model/parameters.h"

#include <algorithm>

namespace stewart {

namespace {

//! Edits (insertions, deletions, substitutions) turning `a` into `b`.
std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

bool isKnownOrPrefix(const std::string& path, bool& exact) {
    exact = false;
    for (const std::string& known : knownDesignKeys()) {
        if (known == path) {
            exact = true;
            return true;
        }
        if (known.starts_with(path + "."))
            return true;
    }
    return false;
}

void walk(const nlohmann::ordered_json& node, const std::string& prefix, const std::string& source,
          Problems& out) {
    for (const auto& [key, value] : node.items()) {
        const std::string path = prefix.empty() ? key : prefix + "." + key;
        bool exact = false;
        if (isKnownOrPrefix(path, exact)) {
            if (!exact && value.is_object())
                walk(value, path, source, out);
            continue;
        }
        if (key.starts_with("x_"))
            continue;
        std::string message = "unknown key, kept as it is";
        if (const std::string nearest = nearestName(path, knownDesignKeys()); !nearest.empty())
            message += "; did you mean \"" + nearest + "\"?";
        out.push_back(Problem{source, path, message, 0, 0});
    }
}

} // namespace

std::string nearestName(const std::string& name, const std::vector<std::string>& candidates) {
    const std::string* nearest = nullptr;
    std::size_t best = 0;
    for (const std::string& known : candidates) {
        const std::size_t d = editDistance(name, known);
        if (nearest == nullptr || d < best) {
            nearest = &known;
            best = d;
        }
    }
    return nearest != nullptr && 3 * best <= nearest->size() ? *nearest : std::string();
}

const std::vector<std::string>& knownDesignKeys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k{
            "format", "version", "name", "geometry.kind", "geometry.base_joints", "geometry.platform_joints"};
        for (const ParameterSpec& spec : designParameters()) {
            std::string path(spec.json_path);
            if (const auto open = path.find('['); open != std::string::npos)
                path.resize(open);
            if (std::find(k.begin(), k.end(), path) == k.end())
                k.push_back(path);
        }
        for (const std::string_view kind : kComponentKinds)
            for (const char* field : {".id", ".catalogue"})
                k.push_back("components." + std::string(kind) + field);
        return k;
    }();
    return keys;
}

Problems unknownKeyWarnings(const DesignFile& file, const std::string& source) {
    Problems out;
    if (file.document.is_object())
        walk(file.document, "", source, out);
    return out;
}

} // namespace stewart
