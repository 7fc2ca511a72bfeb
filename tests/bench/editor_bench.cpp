// Frame time of the node canvas with 200 nodes (and their links) on screen: layout, hit testing,
// interaction and draw-list building, as the editor does every frame. Headless ImGui, so this is
// the CPU side of a frame; it reports and never fails.
#include <benchmark/benchmark.h>

#include "editor/canvas.h"
#include "graph/validate.h"
#include "headless_imgui.h"

namespace {

// A grid of 200 nodes: chains of noise -> multiply -> mix, each chain feeding the next.
graph::Graph bigGraph(int count) {
    graph::Graph g;
    const char* types[] = {"noise", "multiply", "mix", "one_minus"};
    for (int i = 0; i < count; ++i) {
        graph::Node node;
        node.id = "n" + std::to_string(i);
        node.type = types[i % 4];
        node.pos = {static_cast<double>((i % 20) * 200), static_cast<double>((i / 20) * 160)};
        if (i > 0 && node.type != "noise") node.setInput(node.type == "one_minus" ? "x" : "a", graph::Link{"n" + std::to_string(i - 1), "value"});
        g.nodes.push_back(std::move(node));
    }
    graph::Node out;
    out.id = "out";
    out.type = "output";
    out.pos = {4200, 0};
    out.setInput("color", graph::Link{"n" + std::to_string(count - 1), "value"});
    g.nodes.push_back(std::move(out));
    return g;
}

void CanvasFrame200Nodes(benchmark::State& state) {
    editor_test::HeadlessImGui imgui(ImVec2(1920, 1080));
    const graph::NodeRegistry& registry = graph::NodeRegistry::builtin();
    const graph::Graph g = bigGraph(200);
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
BENCHMARK(CanvasFrame200Nodes)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
