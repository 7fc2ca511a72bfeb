// Codegen and JSON load/save of chains and wide DAGs of 10 to 10,000 nodes (reports, never fails).
// Counters: nodes, GLSL bytes. Run: build/tests/bench/codegen_bench (scripts/bench.sh runs all).
#include <benchmark/benchmark.h>

#include "codegen/codegen.h"
#include "editor/heap_policy.h"
#include "graph/json_io.h"
#include "graph/node_registry.h"
#include "tests/bench/graph_factory.h"

namespace {

void report(benchmark::State& state, const graph::Graph& g, size_t bytes) {
    state.counters["nodes"] = static_cast<double>(g.nodes.size());
    state.counters["glsl_bytes"] = static_cast<double>(bytes);
    state.counters["us_per_node"] = benchmark::Counter(static_cast<double>(g.nodes.size()),
                                                       benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void codegenOf(benchmark::State& state, const graph::Graph& g) {
    const auto& registry = graph::NodeRegistry::builtin();
    size_t bytes = 0;
    for (auto _ : state) {
        codegen::Result r = codegen::generate(g, registry);
        if (!r.ok()) state.SkipWithError(r.diagnostics[0].format().c_str());
        bytes = r.program.fragmentSource.size();
        benchmark::DoNotOptimize(bytes);
    }
    report(state, g, bytes);
}

void BM_CodegenChain(benchmark::State& state) { codegenOf(state, bench::chainGraph(static_cast<int>(state.range(0)))); }
void BM_CodegenWide(benchmark::State& state) { codegenOf(state, bench::wideGraph(static_cast<int>(state.range(0)))); }

void BM_SaveChain(benchmark::State& state) {
    const graph::Graph g = bench::chainGraph(static_cast<int>(state.range(0)));
    size_t bytes = 0;
    for (auto _ : state) {
        std::string text = graph::serializeGraph(g);
        bytes = text.size();
        benchmark::DoNotOptimize(text);
    }
    state.counters["json_bytes"] = static_cast<double>(bytes);
}

void BM_LoadChain(benchmark::State& state) {
    const std::string text = graph::serializeGraph(bench::chainGraph(static_cast<int>(state.range(0))));
    for (auto _ : state) {
        graph::LoadResult r = graph::parseGraph(text);
        if (!r.ok()) state.SkipWithError("load failed");
        benchmark::DoNotOptimize(r);
    }
    state.counters["json_bytes"] = static_cast<double>(text.size());
}

BENCHMARK(BM_CodegenChain)->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CodegenWide)->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SaveChain)->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadChain)->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMillisecond);

// The same codegen with the editor's heap policy (editor/heap_policy.h: freed memory stays in the
// process, so a regeneration does not page-fault its buffers in again). Last: it changes malloc
// for the rest of the process.
void BM_CodegenChainRetainedHeap(benchmark::State& state) {
    editor::retainFreedMemory();
    codegenOf(state, bench::chainGraph(static_cast<int>(state.range(0))));
}
void BM_CodegenWideRetainedHeap(benchmark::State& state) {
    editor::retainFreedMemory();
    codegenOf(state, bench::wideGraph(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_CodegenChainRetainedHeap)->RangeMultiplier(10)->Range(1000, 10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CodegenWideRetainedHeap)->RangeMultiplier(10)->Range(1000, 10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
