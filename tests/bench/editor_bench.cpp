// Frame time of the node canvas with 200, 1,000 and 10,000 nodes (and their links), framed as the
// editor frames a graph it opens (at its smallest zoom, part of them on screen): layout, hit testing,
// interaction and draw-list building, as the editor does every frame. Headless ImGui, so this is
// the CPU side of a frame; it reports and never fails.
#include <benchmark/benchmark.h>

#include "editor/canvas.h"
#include "graph/validate.h"
#include "headless_imgui.h"
#include "tests/bench/graph_factory.h"

namespace {

void CanvasFrame(benchmark::State& state) {
    editor_test::HeadlessImGui imgui(ImVec2(1920, 1080));
    const graph::NodeRegistry& registry = graph::NodeRegistry::builtin();
    const graph::Graph g = bench::gridGraph(static_cast<int>(state.range(0)));
    graph::GraphTyping typing;
    graph::validateGraph(g, registry, &typing, false);
    const std::map<std::string, std::string> errors;
    editor::Canvas canvas;
    const editor::CanvasContext context{g, registry, typing, errors, false, nullptr};
    int frame = 0;
    size_t vertices = 0;
    for (auto _ : state) {
        // The mouse sweeps across the canvas so that hovering and hit testing do real work.
        imgui.input.mouse = ImVec2(static_cast<float>(100 + (frame * 37) % 1700), static_cast<float>(100 + (frame * 23) % 900));
        ++frame;
        imgui.frame([&] { benchmark::DoNotOptimize(canvas.draw(context, ImVec2(1900, 1060))); });
        vertices = static_cast<size_t>(ImGui::GetDrawData()->TotalVtxCount);
    }
    state.counters["nodes"] = static_cast<double>(g.nodes.size());
    state.counters["vertices"] = static_cast<double>(vertices);
}
BENCHMARK(CanvasFrame)->Arg(200)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
