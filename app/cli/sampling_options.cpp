#include "sampling_options.h"

#include <charconv>
#include <ostream>

namespace stewart::cli {

bool numberOption(const Arguments& args, const std::string& name, double minimum,
                  std::optional<double>& value, std::ostream& err) {
    const auto text = args.value(name);
    if (!text)
        return true;
    std::string error;
    const auto v = parseNumberList(*text, error);
    if (!v || v->size() != 1 || v->front() < minimum) {
        err << "--" << name << ": '" << *text << "': expected one number >= " << minimum << "\n";
        return false;
    }
    value = v->front();
    return true;
}

bool integerOption(const Arguments& args, const std::string& name, long long minimum,
                   std::optional<long long>& value, std::ostream& err) {
    const auto text = args.value(name);
    if (!text)
        return true;
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(text->data(), text->data() + text->size(), v);
    if (text->empty() || ec != std::errc() || ptr != text->data() + text->size() || v < minimum) {
        err << "--" << name << ": '" << *text << "': expected an integer >= " << minimum << "\n";
        return false;
    }
    value = v;
    return true;
}

} // namespace stewart::cli
