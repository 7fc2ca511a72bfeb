// Batch throughput through the real command line, a `shadegraph render` process per run as a
// pipeline starts it:
// - BM_Variations: N variations of one example at 256x256 (one program; only uniforms change),
//   with images encoded between draws (--encode-threads 0) and beside them (the default). From
//   the manifest's timings: the share of the wall time spent drawing (compile when new, draw,
//   read back: the driver's floor), preparing (our load, check, codegen) and encoding.
// - BM_RandomGraphs: N distinct random graphs (tests/property's generator, small ones), rendered
//   with Mesa's disk cache empty and then again with it full.
// SHADEGRAPH_BENCH_VARIATIONS and SHADEGRAPH_BENCH_GRAPHS set N (default 1000 each). Reports,
// never fails.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "graph/json_io.h"
#include "tests/property/random_graph.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

int countFromEnvironment(const char* name, int fallback) {
    const char* text = std::getenv(name);
    return text && std::atoi(text) > 0 ? std::atoi(text) : fallback;
}

fs::path scratch() {
    static const fs::path dir = [] {
        fs::path d = fs::temp_directory_path() / ("sg_batch_bench_" + std::to_string(::getpid()));
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

struct Run {
    int status = -1;
    double wallSeconds = 0.0;
    double cpuSeconds = 0.0;  // the process's user + system time (llvmpipe's threads and encoders included)
};

// `arguments` to the shadegraph command, with Mesa's disk cache in `cache`.
Run runCli(const std::string& arguments, const fs::path& cache) {
    // scripts/bench.sh turns Mesa's cache off for the other benchmarks; this one measures it.
    const std::string command = "env -u MESA_SHADER_CACHE_DISABLE MESA_SHADER_CACHE_DIR='" + cache.string() +
                                "' LIBGL_ALWAYS_SOFTWARE=1 '" SHADEGRAPH_CLI "' " +
                                arguments + " > /dev/null";
    rusage before{}, after{};
    ::getrusage(RUSAGE_CHILDREN, &before);
    const auto start = Clock::now();
    Run run;
    run.status = std::system(command.c_str());
    run.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    ::getrusage(RUSAGE_CHILDREN, &after);
    auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; };
    run.cpuSeconds = seconds(after.ru_utime) - seconds(before.ru_utime) + seconds(after.ru_stime) - seconds(before.ru_stime);
    return run;
}

struct Phases {
    size_t images = 0;
    double prepare = 0.0, draw = 0.0, encode = 0.0;
};

Phases readManifest(const fs::path& file) {
    Phases sum;
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
        const nlohmann::json entry = nlohmann::json::parse(line);
        ++sum.images;
        sum.prepare += entry["timings"]["prepare"].get<double>();
        sum.draw += entry["timings"]["draw"].get<double>();
        sum.encode += entry["timings"]["encode"].get<double>();
    }
    return sum;
}

void BM_Variations(benchmark::State& state, const std::string& example, int encodeThreads) {
    const int count = countFromEnvironment("SHADEGRAPH_BENCH_VARIATIONS", 1000);
    const fs::path graph = fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / example;
    const fs::path cache = scratch() / "variations_cache", out = scratch() / "variations";
    Run run;
    Phases phases;
    for (auto _ : state) {
        fs::remove_all(out);
        // The program compiled once into Mesa's disk cache first: this measures the steady batch.
        runCli("render '" + graph.string() + "' --size 256 --manifest none -o '" + (scratch() / "warm.png").string() + "'", cache);
        run = runCli("render '" + graph.string() + "' --variations " + std::to_string(count) + " --seed 1 --size 256 -q -o '" +
                         out.string() + "'" + (encodeThreads >= 0 ? " --encode-threads " + std::to_string(encodeThreads) : ""),
                     cache);
        phases = readManifest(out / "manifest.jsonl");
    }
    if (run.status != 0 || phases.images != static_cast<size_t>(count)) return state.SkipWithError("the render failed");
    state.counters["images_per_s"] = static_cast<double>(count) / run.wallSeconds;
    state.counters["ms_per_image"] = 1000.0 * run.wallSeconds / count;
    state.counters["draw_share"] = phases.draw / run.wallSeconds;
    state.counters["prepare_share"] = phases.prepare / run.wallSeconds;
    state.counters["encode_ms"] = 1000.0 * phases.encode / count;
    state.counters["cpu_ms_per_image"] = 1000.0 * run.cpuSeconds / count;
}

void BM_RandomGraphs(benchmark::State& state) {
    const int count = countFromEnvironment("SHADEGRAPH_BENCH_GRAPHS", 1000);
    const fs::path folder = scratch() / "random", out = scratch() / "random_out", cache = scratch() / "random_cache";
    fs::create_directories(folder);
    // Relative file names in the graphs (textures/...) resolve as they do beside the examples.
    for (const auto& entry : fs::directory_iterator(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples"))
        if (entry.is_directory()) fs::create_directory_symlink(entry.path(), folder / entry.path().filename());
    proptest::GeneratorOptions options;
    options.maxNodes = 20;  // small graphs: compile cost per graph near an example's
    options.maxLoops = 2;
    options.maxTextures = 2;
    std::string files;
    for (int i = 0; i < count; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "g%04d.json", i);
        std::string error;
        if (!graph::saveGraphFile(proptest::randomGraph(0x5eed0000u + static_cast<uint64_t>(i), options), folder / name, &error))
            return state.SkipWithError(error.c_str());
        files += " '" + (folder / name).string() + "'";
    }
    Run cold, warm;
    for (auto _ : state) {
        fs::remove_all(cache);
        fs::remove_all(out);
        cold = runCli("render" + files + " --size 256 -q --manifest none -o '" + out.string() + "'", cache);
        fs::remove_all(out);
        warm = runCli("render" + files + " --size 256 -q --manifest none -o '" + out.string() + "'", cache);
    }
    if (cold.status != 0 || warm.status != 0) return state.SkipWithError("a random graph failed to render");
    state.counters["cold_images_per_s"] = count / cold.wallSeconds;
    state.counters["warm_images_per_s"] = count / warm.wallSeconds;
    state.counters["cold_cpu_ms_per_image"] = 1000.0 * cold.cpuSeconds / count;
    state.counters["warm_cpu_ms_per_image"] = 1000.0 * warm.cpuSeconds / count;
    state.counters["disk_cache_saves"] = 1.0 - warm.wallSeconds / cold.wallSeconds;
}

}  // namespace

// Three runs each, their median reported: on this machine a whole process sometimes draws 4x
// slower than the next one (docs/performance.md), whatever it runs.
BENCHMARK_CAPTURE(BM_Variations, marble_encode_between_draws, std::string("marble.json"), 0)
    ->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_Variations, marble_encode_beside, std::string("marble.json"), -1)
    ->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_Variations, bumpy_orange_encode_between_draws, std::string("bumpy_orange.json"), 0)
    ->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_Variations, bumpy_orange_encode_beside, std::string("bumpy_orange.json"), -1)
    ->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_RandomGraphs)->Unit(benchmark::kSecond)->Iterations(1);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    std::error_code ignored;
    fs::remove_all(scratch(), ignored);
    return 0;
}
