// What the caches save: an example's program compiled, linked and first drawn (llvmpipe JITs the
// shader at the first draw) with nothing cached, again in a new renderer once Mesa's disk cache
// (MESA_SHADER_CACHE_DIR) holds it, and looked up in the renderer's own ProgramCache. This program
// points Mesa's cache at a new empty folder before the GL context exists, so the first
// compile is a true miss. Reports, never fails.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include "codegen/codegen.h"
#include "graph/json_io.h"
#include "render/renderer.h"
#include "tests/bench/bench_gl.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }


// Compile, link and first draw of `program` in `renderer`, in ms.
double firstDrawMs(render::Renderer& renderer, const codegen::Program& program, const graph::Preview& preview) {
    render::RenderSettings settings;
    std::string error;
    const auto t = Clock::now();
    renderer.draw(program, preview, settings, &error);
    glFinish();
    return msSince(t);
}

void BM_ProgramCaches(benchmark::State& state, const std::string& example) {
    if (!bench::glContext()) return state.SkipWithError("no EGL");
    const graph::Graph g = graph::loadGraphFile(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / example).graph;
    const codegen::Program program = codegen::generate(g, graph::NodeRegistry::builtin()).program;
    double missMs = 0, diskHitMs = 0, lookupUs = 0, steadyMs = 0;
    for (auto _ : state) {
        {
            render::Renderer cold;  // nothing cached anywhere: compile, link, JIT
            missMs = firstDrawMs(cold, program, g.preview);
            const auto t = Clock::now();
            for (int k = 0; k < 1000; ++k) benchmark::DoNotOptimize(cold.programs().get(program));
            lookupUs = msSince(t);  // 1000 lookups in ms = one lookup in us
            steadyMs = firstDrawMs(cold, program, g.preview);  // the program cache hit: a plain draw
        }
        render::Renderer fresh;  // a new ProgramCache, as in a second `shadegraph render`: Mesa's disk cache
        diskHitMs = firstDrawMs(fresh, program, g.preview);
    }
    state.counters["miss_ms"] = missMs;
    state.counters["mesa_disk_hit_ms"] = diskHitMs;
    state.counters["program_cache_hit_draw_ms"] = steadyMs;
    state.counters["program_cache_lookup_us"] = lookupUs;
}

}  // namespace

int main(int argc, char** argv) {
    // A new empty cache for this run, so that the first compile of each example is a miss.
    const fs::path cache = fs::temp_directory_path() / ("shadegraph_cache_bench_" + std::to_string(::getpid()));
    fs::create_directories(cache);
    ::setenv("MESA_SHADER_CACHE_DIR", cache.c_str(), 1);
    ::unsetenv("MESA_SHADER_CACHE_DISABLE");
    for (const char* example : {"blinn_phong_sphere.json", "bumpy_orange.json", "marble.json", "brick_wall.json", "toon_outline.json"})
        benchmark::RegisterBenchmark((std::string("BM_ProgramCaches/") + example).c_str(), BM_ProgramCaches, std::string(example))
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    std::error_code ec;
    fs::remove_all(cache, ec);
    return 0;
}
