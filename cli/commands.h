// The subcommands of the `shadegraph` command line; each returns the process exit code.
#pragma once

#include <string>
#include <vector>

namespace cli {

// Exit codes (DESIGN.md): 0 success, 1 invalid graph or input, 2 usage error, 3 GL or system failure.
enum ExitCode { kOk = 0, kInvalid = 1, kUsage = 2, kSystem = 3 };

struct CompileArgs {
    std::string graph;
    std::string output;     // "" prints to stdout
    std::string node;       // "id" or "id.output": compile the graph cut there
    std::string stage = "auto";  // vertex | fragment | auto (the stage that evaluates the graph)
};
int runCompile(const CompileArgs& args);

int runValidate(const std::vector<std::string>& graphs);

int runNodes(bool json);

// Rewrites graphs in the canonical layout (or, with `check`, only reports those that differ).
int runFormat(const std::vector<std::string>& graphs, bool check);

}  // namespace cli
