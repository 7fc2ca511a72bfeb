// Frame time of the node canvas with 200, 1,000 and 10,000 nodes (and their links), framed as the
// editor frames a graph it opens (at its smallest zoom, part of them on screen): layout, hit testing,
// interaction and draw-list building, as the editor does every frame. Headless ImGui, so this is
// the CPU side of a frame; it reports and never fails.
//
// EditAnalysis: what the UI thread does once after a topology edit, phase by phase, on the same
// grids (issue 10: no UI frame over 33 ms): validation, the preview's program, the program with
// every node a root (thumbnails), glslang's check of it, the evaluator's plan, the thumbnails' keys.
#include <array>

#include <benchmark/benchmark.h>

#include "codegen/codegen.h"
#include "codegen/glsl_check.h"
#include "codegen/pass_plan.h"
#include "editor/canvas.h"
#include "editor/thumbnail_plan.h"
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

enum Phase { Validate, Program, SharedProgram, Glslang, Plan, ThumbnailKeys };

void EditAnalysis(benchmark::State& state) {
    const graph::NodeRegistry& registry = graph::NodeRegistry::builtin();
    const graph::Graph g = bench::gridGraph(static_cast<int>(state.range(0)));
    const auto phase = static_cast<Phase>(state.range(1));
    codegen::Options shared;
    shared.roots = editor::thumbnailRoots(g, registry);
    const codegen::Result sharedProgram = codegen::generate(g, registry, shared);
    std::vector<std::string> shown, ids;
    for (const graph::Link& root : shared.roots) shown.push_back(root.node);
    for (const graph::Node& n : g.nodes) ids.push_back(n.id);
    for (auto _ : state) {
        switch (phase) {
            case Validate: {
                graph::GraphTyping typing;
                benchmark::DoNotOptimize(graph::validateGraph(g, registry, &typing, true));
                break;
            }
            case Program: benchmark::DoNotOptimize(codegen::generate(g, registry)); break;
            case SharedProgram: benchmark::DoNotOptimize(codegen::generate(g, registry, shared)); break;
            case Glslang: benchmark::DoNotOptimize(codegen::checkWithGlslang(sharedProgram.program, g)); break;
            case Plan: benchmark::DoNotOptimize(codegen::planPasses(g, registry, shown)); break;
            case ThumbnailKeys: benchmark::DoNotOptimize(editor::thumbnailKeys(g, registry, ids)); break;
        }
    }
    state.counters["roots"] = static_cast<double>(shared.roots.size());
    state.SetLabel(std::array<const char*, 6>{"validate", "program", "shared program", "glslang", "plan", "thumbnail keys"}[phase]);
}
BENCHMARK(EditAnalysis)->ArgsProduct({{50, 200, 400}, {Validate, Program, SharedProgram, Glslang, Plan, ThumbnailKeys}})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
