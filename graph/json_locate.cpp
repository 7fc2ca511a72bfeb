// A small JSON scanner that tracks the pointer of the value it is at.
#include "graph/json_locate.h"

#include <cctype>
#include <cstring>

#include "graph/json_io.h"

namespace graph {

namespace {

std::vector<std::string> splitPointer(const std::string& pointer) {
    std::vector<std::string> steps;
    size_t start = 1;
    while (start <= pointer.size() && !pointer.empty()) {
        const size_t slash = pointer.find('/', start);
        std::string step = pointer.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
        for (size_t p; (p = step.find("~1")) != std::string::npos;) step.replace(p, 2, "/");
        for (size_t p; (p = step.find("~0")) != std::string::npos;) step.replace(p, 2, "~");
        steps.push_back(step);
        if (slash == std::string::npos) break;
        start = slash + 1;
    }
    return steps;
}

struct Scanner {
    std::string_view text;
    size_t pos = 0;

    void skipSpace() {
        while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    }
    // Reads a string starting at the quote; its (unescaped enough for keys) contents.
    std::string string() {
        std::string out;
        ++pos;
        while (pos < text.size() && text[pos] != '"') {
            if (text[pos] == '\\' && pos + 1 < text.size()) ++pos;
            out += text[pos++];
        }
        ++pos;
        return out;
    }
    // Skips one whole value, iteratively.
    void skipValue() {
        skipSpace();
        int depth = 0;
        do {
            if (pos >= text.size()) return;
            const char c = text[pos];
            if (c == '"') {
                string();
            } else if (c == '{' || c == '[') {
                ++depth;
                ++pos;
            } else if (c == '}' || c == ']') {
                --depth;
                ++pos;
            } else {
                ++pos;
                while (depth == 0 && pos < text.size() && !std::strchr(",}] \t\r\n", text[pos])) ++pos;
            }
            skipSpace();
        } while (depth > 0);
    }
};

}  // namespace

std::optional<std::pair<int, int>> locateJsonPointer(std::string_view text, const std::string& pointer) {
    const std::vector<std::string> steps = splitPointer(pointer);
    Scanner s{text};
    s.skipSpace();
    size_t found = s.pos;
    for (const std::string& step : steps) {
        s.skipSpace();
        if (s.pos >= text.size()) break;
        const char open = text[s.pos];
        if (open != '{' && open != '[') break;
        ++s.pos;
        bool located = false;
        for (long index = 0;; ++index) {
            s.skipSpace();
            if (s.pos >= text.size() || text[s.pos] == '}' || text[s.pos] == ']') break;
            bool match;
            if (open == '{') {
                const std::string key = s.string();
                s.skipSpace();
                if (s.pos < text.size() && text[s.pos] == ':') ++s.pos;
                match = key == step;
            } else {
                match = std::to_string(index) == step;
            }
            s.skipSpace();
            if (match) {
                found = s.pos;
                located = true;
                break;
            }
            s.skipValue();
            if (s.pos < text.size() && text[s.pos] == ',') ++s.pos;
        }
        if (!located) break;
    }
    return lineAndColumn(text, found);
}

void addLineNumbers(std::vector<Diagnostic>& diagnostics, std::string_view text) {
    for (auto& d : diagnostics) {
        if (d.line > 0 || d.path.empty()) continue;
        if (auto at = locateJsonPointer(text, d.path)) std::tie(d.line, d.column) = *at;
    }
}

}  // namespace graph
