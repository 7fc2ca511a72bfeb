// A problem found in user data (a graph file, a node definition), located by node, field and JSON path.
#pragma once

#include <string>
#include <vector>

namespace graph {

enum class Severity { Error, Warning };

struct Diagnostic {
    Severity severity = Severity::Error;
    std::string message;  // names the thing and, where it can, the fix
    std::string node;     // node id, "" when the problem is not in a node
    std::string field;    // input, setting or key name, "" when none
    std::string path;     // JSON pointer, e.g. "/nodes/2/inputs/kd"
    std::string file;
    int line = 0;         // 1-based, 0 when unknown; in the node's code when field is "code"
    int column = 0;

    // "file:line:col: error: message [at /nodes/2/inputs/kd]"
    std::string format() const;
};

bool hasErrors(const std::vector<Diagnostic>& diagnostics);

}  // namespace graph
