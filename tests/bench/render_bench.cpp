// Render costs on this machine's GL (llvmpipe here): steady 512x512 frame time per mesh, and one
// batch render per example split into codegen, driver compile+link, first draw (llvmpipe JITs the
// shader there), steady draw, readback and encode. Reports, never fails.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include "codegen/codegen.h"
#include "graph/json_io.h"
#include "render/image_output.h"
#include "render/renderer.h"
#include "tests/bench/bench_gl.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;


double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

graph::Graph load(const std::string& name) {
    return graph::loadGraphFile(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / name).graph;
}

void BM_SteadyFrame(benchmark::State& state, const std::string& mesh) {
    if (!bench::glContext()) return state.SkipWithError("no EGL");
    graph::Graph g = load("blinn_phong_sphere.json");
    g.preview.mesh = mesh;
    const codegen::Result generated = codegen::generate(g, graph::NodeRegistry::builtin());
    render::Renderer renderer;
    render::RenderSettings settings;  // 512x512, 4x MSAA
    std::string error;
    renderer.draw(generated.program, g.preview, settings, &error);  // compile and JIT outside the loop
    glFinish();
    for (auto _ : state) {
        renderer.draw(generated.program, g.preview, settings, &error);
        glFinish();
    }
}

// One example rendered as `shadegraph render` does, each phase timed once on a fresh cache.
void BM_BatchPhases(benchmark::State& state, const std::string& example) {
    if (!bench::glContext()) return state.SkipWithError("no EGL");
    const graph::Graph g = load(example);
    double codegenMs = 0, compileMs = 0, firstMs = 0, steadyMs = 0, readbackMs = 0, encodeMs = 0;
    for (auto _ : state) {
        render::Renderer renderer;
        render::RenderSettings settings;
        std::string error;
        auto t = Clock::now();
        const codegen::Result generated = codegen::generate(g, graph::NodeRegistry::builtin());
        codegenMs = msSince(t);
        t = Clock::now();
        renderer.programs().get(generated.program);
        glFinish();
        compileMs = msSince(t);
        t = Clock::now();
        renderer.draw(generated.program, g.preview, settings, &error);
        glFinish();
        firstMs = msSince(t);
        t = Clock::now();
        renderer.draw(generated.program, g.preview, settings, &error);
        glFinish();
        steadyMs = msSince(t);
        t = Clock::now();
        auto image = renderer.render(generated.program, g.preview, settings, &error);
        readbackMs = msSince(t) - steadyMs;
        t = Clock::now();
        render::writeImage((fs::temp_directory_path() / "shadegraph_bench.png").string(), *image, &error);
        encodeMs = msSince(t);
    }
    state.counters["codegen_ms"] = codegenMs;
    state.counters["compile_link_ms"] = compileMs;
    state.counters["first_draw_ms"] = firstMs;
    state.counters["steady_draw_ms"] = steadyMs;
    state.counters["readback_ms"] = readbackMs;
    state.counters["png_encode_ms"] = encodeMs;
    // What we add above the driver's own work (compile, JIT at first draw, steady draw).
    state.counters["overhead_pct"] = 100.0 * codegenMs / (compileMs + firstMs);
}

const bool registered = [] {
    for (const char* mesh : {"sphere", "plane", "cube", "torus"})
        benchmark::RegisterBenchmark((std::string("BM_SteadyFrame512/") + mesh).c_str(), BM_SteadyFrame, std::string(mesh))
            ->Unit(benchmark::kMillisecond);
    for (const char* example : {"blinn_phong_sphere.json", "bumpy_orange.json", "marble.json", "brick_wall.json", "toon_outline.json"})
        benchmark::RegisterBenchmark((std::string("BM_BatchPhases/") + example).c_str(), BM_BatchPhases, std::string(example))
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond);
    return true;
}();

}  // namespace

BENCHMARK_MAIN();
