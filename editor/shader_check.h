// glslang's check of the preview's program on a thread of its own. With every node a root (the
// thumbnails' program) it takes 6-13 ms at 200 nodes, most of an edit frame's own work on the UI
// thread; here the UI posts the program and shows the verdict a frame or two later, still well
// before the driver's compile on the render worker has said anything.
#pragma once

#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "codegen/program.h"
#include "graph/diagnostic.h"
#include "graph/graph.h"

namespace editor {

class ShaderCheck {
public:
    struct Verdict {
        unsigned long long ticket = 0;  // post()'s return value
        std::vector<graph::Diagnostic> diagnostics;  // codegen::checkWithGlslang's
    };

    ShaderCheck();
    ~ShaderCheck();
    ShaderCheck(const ShaderCheck&) = delete;
    ShaderCheck& operator=(const ShaderCheck&) = delete;

    // Checks `program` (whose source map names `graph`'s nodes); a check posted before and not
    // started yet is dropped, as its verdict would be stale. Wakes the UI loop when done.
    unsigned long long post(codegen::Program program, graph::Graph graph);
    // The newest verdict finished since the last call, if any.
    std::optional<Verdict> take();

private:
    void run();

    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::optional<codegen::Program> m_program;  // posted, not started
    graph::Graph m_graph;
    unsigned long long m_postedTicket = 0;
    std::optional<Verdict> m_done;
    bool m_stop = false;
    std::thread m_thread;  // last: it starts once everything above exists
};

}  // namespace editor
