#pragma once
//! Text for XML, SVG and HTML documents (the report's HTML, the plate sheets' SVG).

#include <string>
#include <string_view>

namespace stewart {

//! `text` with &, <, > and " replaced by their entities, for element text and double-quoted attributes.
inline std::string xmlEscape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

} // namespace stewart
