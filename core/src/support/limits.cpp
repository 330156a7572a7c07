#include "stewart/support/limits.h"

#include <string>

namespace stewart {

std::optional<Problem> countProblem(std::string_view path, long long value, long long minimum,
                                    long long maximum) {
    if (value >= minimum && value <= maximum)
        return std::nullopt;
    return Problem{"", std::string(path),
                   "must be " + std::to_string(minimum) + " .. " + std::to_string(maximum) +
                       (value > maximum ? " (the documented limit)" : "") + ", got " + std::to_string(value)};
}

} // namespace stewart
