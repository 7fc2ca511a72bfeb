// ImGui edits values as floats; the graph keeps doubles and saves them as JSON numbers. A float
// widened as it is would save 0.45 as 0.44999998807907104, so a value coming back from a widget
// becomes the double nearest the shortest decimal that reads back as the same float ("0.45").
#pragma once

#include <charconv>
#include <cstdlib>

namespace editor {

inline double fromWidget(float value) {
    char text[32];
    const auto [end, ec] = std::to_chars(text, text + sizeof text - 1, value);
    if (ec != std::errc()) return value;
    *end = '\0';
    return std::strtod(text, nullptr);
}

}  // namespace editor
