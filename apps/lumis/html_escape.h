// Text put into an HTML page (the study report, the figures' page): the characters that HTML
// reads as markup, written as entities.
#pragma once

#include <string>

namespace lumis::cli {

inline std::string html_escaped(const std::string& text) {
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

} // namespace lumis::cli
