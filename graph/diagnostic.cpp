// Formatting of diagnostics for terminals and logs.
#include "graph/diagnostic.h"

#include <algorithm>

namespace graph {

std::string Diagnostic::format() const {
    std::string out;
    if (!file.empty()) {
        out += file;
        // A custom node's code line is not the file's: the message names it.
        if (line > 0 && field != "code") out += ":" + std::to_string(line) + ":" + std::to_string(column);
        out += ": ";
    }
    out += severity == Severity::Error ? "error: " : "warning: ";
    out += message;
    if (!path.empty()) out += " [at " + path + "]";
    return out;
}

bool hasErrors(const std::vector<Diagnostic>& diagnostics) {
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

}  // namespace graph
