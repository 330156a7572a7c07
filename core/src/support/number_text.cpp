#include "stewart/support/number_text.h"

#include <charconv>
#include <cmath>

namespace stewart {

void appendNumber(std::string& out, double value) {
    if (!std::isfinite(value))
        return;
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    out.append(buffer, end);
}

std::string formatNumber(double value) {
    std::string out;
    appendNumber(out, value);
    return out;
}

} // namespace stewart
