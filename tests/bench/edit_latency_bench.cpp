// Edit latency (issue 10): from an edit of the graph to its new picture coming back from the render
// worker, as the editor's preview gets it: codegen (LiveProgram), then the worker's compile, JIT,
// draw and readback at the preview's size. Three kinds of edit, on every example:
//   Topology  a new shader (a link, a mute, an add): a source no cache has seen;
//   Undo      back and forth between two shaders the worker has built already;
//   Parameter a value edit: the same shader with another uniform value.
// It reports and never fails. Run it on an idle machine and write the load average beside it.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>

#include "editor/live_program.h"
#include "editor/render_worker.h"
#include "graph/json_io.h"
#include "render/egl_context.h"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> examples() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples"))
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

// The editor's preview: a worker thread with its own EGL context, 512x512 at 4 samples.
class Preview {
public:
    Preview()
        : m_worker([this](bool enter, std::string* error) {
              if (!enter) {
                  m_context.reset();
                  return true;
              }
              m_context = render::EglContext::create(error);
              return m_context != nullptr;
          }) {}

    // Regenerates from `graph`, posts the preview and waits for its picture; false on any failure.
    bool show(const graph::Graph& graph) {
        m_live.update(graph, graph::NodeRegistry::builtin());
        if (!m_live.ok()) return false;
        editor::RenderJob job;
        job.program = m_live.program();
        job.preview = graph.preview;
        job.settings.width = job.settings.height = 512;
        job.settings.samples = 4;
        const unsigned long long ticket = m_worker.post(std::move(job));
        while (true) {
            for (const editor::RenderResult& r : m_worker.take(editor::RenderKind::Preview))
                if (r.ticket == ticket) return r.ok;
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
    }

private:
    std::unique_ptr<render::EglContext> m_context;  // the worker thread's
    editor::LiveProgram m_live;
    editor::RenderWorker m_worker;
};

// The node feeding the output's colour, which the edits mute and unmute (a topology edit: the
// shader changes); nothing if the output's colour is not linked.
graph::Node* feedingTheOutput(graph::Graph& g) {
    for (graph::Node& n : g.nodes)
        if (n.type == "output")
            if (const graph::InputValue* v = n.input("color"); v && graph::asLink(*v)) return g.find(graph::asLink(*v)->node);
    return nullptr;
}

// A constant input of some node: what a slider edits.
std::pair<graph::Node*, std::string> aSlider(graph::Graph& g) {
    for (graph::Node& n : g.nodes) {
        if (n.type == "output") continue;
        for (auto& [name, value] : n.inputs)
            if (const graph::Value* c = graph::asConstant(value); c && c->size == 1) return {&n, name};
    }
    return {nullptr, ""};
}

enum class Edit { Topology, Undo, Parameter };

void EditToPicture(benchmark::State& state, Edit edit) {
    const fs::path file = examples()[static_cast<size_t>(state.range(0))];
    state.SetLabel(file.stem().string());
    graph::LoadResult loaded = graph::loadGraphFile(file);
    graph::Graph g = loaded.graph;
    graph::Node* muted = feedingTheOutput(g);
    auto [slider, input] = aSlider(g);
    if (!loaded.ok() || (edit != Edit::Parameter && !muted) || (edit == Edit::Parameter && !slider)) {
        state.SkipWithError("nothing to edit in this example");
        return;
    }
    Preview preview;
    if (!preview.show(g)) {
        state.SkipWithError("the example does not render");
        return;
    }
    if (edit == Edit::Undo) {  // both shaders built once before timing
        muted->mute = true;
        preview.show(g);
        muted->mute = false;
        preview.show(g);
    }
    int step = 0;
    for (auto _ : state) {
        ++step;
        switch (edit) {
            case Edit::Topology:
                muted->mute = !muted->mute;
                g.name = loaded.graph.name + " " + std::to_string(step);  // in the header: a source never seen
                break;
            case Edit::Undo: muted->mute = !muted->mute; break;
            case Edit::Parameter: slider->setInput(input, graph::Value::scalar(0.5 + 0.001 * step)); break;
        }
        if (!preview.show(g)) {
            state.SkipWithError("an edited graph did not render");
            return;
        }
    }
}

void registerAll() {
    const struct {
        const char* name;
        Edit edit;
    } kinds[] = {{"Topology", Edit::Topology}, {"Undo", Edit::Undo}, {"Parameter", Edit::Parameter}};
    for (const auto& kind : kinds)
        benchmark::RegisterBenchmark((std::string("EditToPicture/") + kind.name).c_str(), EditToPicture, kind.edit)
            ->DenseRange(0, static_cast<int>(examples().size()) - 1)
            ->Unit(benchmark::kMillisecond)
            ->Iterations(6)
            ->UseRealTime();
}

}  // namespace

int main(int argc, char** argv) {
    // The editor's defaults: software GL as on CI, Mesa's cache where the build can find it.
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
    registerAll();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
