#include "arguments.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace stewart::cli {

bool Arguments::flag(std::string_view name) const {
    return std::find(flags.begin(), flags.end(), name) != flags.end();
}

std::optional<std::string> Arguments::value(std::string_view name) const {
    auto it = values.find(std::string(name));
    if (it == values.end())
        return std::nullopt;
    return it->second;
}

std::optional<Arguments> parseArguments(const std::vector<std::string>& args,
                                        const std::vector<OptionSpec>& options, std::string& error) {
    Arguments out;
    bool only_positional = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (only_positional || a.size() < 3 || a.rfind("--", 0) != 0) {
            if (a == "--") {
                only_positional = true;
                continue;
            }
            if (!only_positional && a.size() > 1 && a[0] == '-' &&
                !std::isdigit(static_cast<unsigned char>(a[1])) && a[1] != '.') {
                error = "unknown option '" + a + "' (options are spelled --name)";
                return std::nullopt;
            }
            out.positional.push_back(a);
            continue;
        }
        const auto eq = a.find('=');
        const std::string name = a.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
        auto spec =
            std::find_if(options.begin(), options.end(), [&](const OptionSpec& o) { return o.name == name; });
        if (spec == options.end()) {
            error = "unknown option '--" + name + "'";
            return std::nullopt;
        }
        if (spec->value_name.empty()) {
            if (eq != std::string::npos) {
                error = "option '--" + name + "' takes no value";
                return std::nullopt;
            }
            out.flags.push_back(name);
            continue;
        }
        std::string value;
        if (eq != std::string::npos) {
            value = a.substr(eq + 1);
        } else if (i + 1 < args.size()) {
            value = args[++i]; // taken as is, so a value may begin with '-'
        } else {
            error = "option '--" + name + "' needs a value " + spec->value_name;
            return std::nullopt;
        }
        if (out.values.count(name)) {
            error = "option '--" + name + "' given twice";
            return std::nullopt;
        }
        out.values[name] = value;
    }
    return out;
}

std::optional<std::vector<double>> parseNumberList(std::string_view text, std::string& error) {
    std::vector<double> out;
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        std::string_view item =
            text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
        while (!item.empty() && item.front() == ' ')
            item.remove_prefix(1);
        while (!item.empty() && item.back() == ' ')
            item.remove_suffix(1);
        if (!item.empty() && item.front() == '+')
            item.remove_prefix(1);
        double v = 0.0;
        const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
        if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(v)) {
            error = "'" + std::string(item) + "' is not a finite number";
            return std::nullopt;
        }
        out.push_back(v);
        if (comma == std::string_view::npos)
            break;
        start = comma + 1;
    }
    return out;
}

} // namespace stewart::cli
