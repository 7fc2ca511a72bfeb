#include "editor/shader_check.h"

#include <utility>

#include "codegen/glsl_check.h"
#include "editor/wake.h"

namespace editor {

ShaderCheck::ShaderCheck() : m_thread([this] { run(); }) {}

ShaderCheck::~ShaderCheck() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_one();
    m_thread.join();
}

unsigned long long ShaderCheck::post(codegen::Program program, graph::Graph graph) {
    unsigned long long ticket = 0;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_program = std::move(program);
        m_graph = std::move(graph);
        ticket = ++m_postedTicket;
    }
    m_wake.notify_one();
    return ticket;
}

std::optional<ShaderCheck::Verdict> ShaderCheck::take() {
    std::lock_guard<std::mutex> lock(m_mutex);
    std::optional<Verdict> done = std::move(m_done);
    m_done.reset();
    return done;
}

void ShaderCheck::run() {
    for (;;) {
        codegen::Program program;
        graph::Graph graph;
        Verdict verdict;
        {
            std::unique_lock<std::mutex> lock(m_mutex);
            m_wake.wait(lock, [this] { return m_stop || m_program; });
            if (m_stop) return;
            program = std::move(*m_program);
            m_program.reset();
            graph = std::move(m_graph);
            verdict.ticket = m_postedTicket;
        }
        verdict.diagnostics = codegen::checkWithGlslang(program, graph);
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_done = std::move(verdict);
        }
        wakeMainLoop();
    }
}

}  // namespace editor
