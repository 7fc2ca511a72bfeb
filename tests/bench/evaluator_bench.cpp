// The live evaluator (render/evaluator.h) per example at the editor's preview size (512x512):
// planning (codegen of every pass, CPU) and drawing the passes (llvmpipe), cold (a new renderer
// and an empty Mesa cache: every kind of pass compiled and JIT-compiled) and warm, where a topology
// edit (the node feeding the output muted, unmuted, under a new graph name each step) needs at
// most one new kind of pass. Beside it the compiled program's first draw after the same edit,
// what the editor waits for today. Also the draws alone, what a new kind of pass costs, a link to
// a new node, a texture's settings, and large graphs (BM_EvaluatorLarge). Reports, never fails.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <unistd.h>

#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include "codegen/codegen.h"
#include "codegen/pass_plan.h"
#include "graph/groups.h"
#include "graph/json_io.h"
#include "graph/validate.h"
#include "render/evaluator.h"
#include "render/renderer.h"
#include "tests/bench/bench_gl.h"
#include "tests/bench/graph_factory.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

struct Timing {
    double planMs = 0, drawMs = 0;
};

Timing evaluate(render::Evaluator& evaluator, const graph::Graph& g, const render::RenderSettings& settings) {
    Timing t;
    auto start = Clock::now();
    const codegen::PassPlanResult planned = codegen::planPasses(g, graph::NodeRegistry::builtin());
    t.planMs = msSince(start);
    start = Clock::now();
    std::string error;
    if (!planned.ok() || !evaluator.draw(planned.plan, graph::scenePreview(g), settings, &error)) return Timing{-1, -1};
    glFinish();
    t.drawMs = msSince(start);
    return t;
}

void BM_Evaluator(benchmark::State& state, const std::string& example) {
    if (!bench::glContext()) return state.SkipWithError("no EGL");
    graph::Graph g = graph::loadGraphFile(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / example).graph;
    if (!codegen::planPasses(g, graph::NodeRegistry::builtin()).ok()) return state.SkipWithError("not evaluated");
    render::RenderSettings settings;
    settings.samples = 1;
    settings.detail = render::MeshDetail::Medium;  // the editor's preview mesh up to 600 px
    Timing cold, steady;
    std::vector<double> editMs, editPlanMs, compiledMs;
    size_t passes = 0, peakValues = 0, peakBytes = 0;
    for (auto _ : state) {
        render::Renderer renderer;
        render::Evaluator evaluator(renderer);
        cold = evaluate(evaluator, g, settings);
        steady = evaluate(evaluator, g, settings);  // a parameter edit: the same passes again
        peakValues = evaluator.peakValueTextures();
        peakBytes = evaluator.peakBytes();
        passes = codegen::planPasses(g, graph::NodeRegistry::builtin()).plan.passes.size();
        render::RenderSettings compiledSettings = settings;
        compiledSettings.samples = 4;
        for (int step = 0; step < 6; ++step) {
            graph::Node* fed = bench::feedingTheOutput(g);
            if (!fed) break;
            fed->mute = !fed->mute;
            g.name = example + " edit " + std::to_string(step);
            const Timing t = evaluate(evaluator, g, settings);
            editMs.push_back(t.planMs + t.drawMs);
            editPlanMs.push_back(t.planMs);
            const auto types = graph::registryWithGroups(g, graph::NodeRegistry::builtin());
            const auto start = Clock::now();
            const codegen::Result compiled = codegen::generate(g, *types);
            std::string error;
            renderer.draw(compiled.program, graph::scenePreview(g), compiledSettings, &error);
            glFinish();
            compiledMs.push_back(msSince(start));
        }
    }
    state.counters["passes"] = static_cast<double>(passes);
    state.counters["peak_values"] = static_cast<double>(peakValues);  // value textures at once
    state.counters["peak_mb"] = static_cast<double>(peakBytes) / (1 << 20);
    state.counters["cold_ms"] = cold.planMs + cold.drawMs;
    state.counters["warm_ms"] = steady.planMs + steady.drawMs;
    state.counters["warm_plan_ms"] = steady.planMs;
    state.counters["topology_edit_ms"] = median(editMs);
    state.counters["topology_plan_ms"] = median(editPlanMs);
    state.counters["compiled_edit_ms"] = median(compiledMs);
}

// The evaluator's draw of an example whose passes are all built (a parameter edit's), timed over
// many draws: what a change to the passes' code costs per draw. With `own`, every pass's own
// program (the kind of its links), else the generic ones (the first draw after a link).
void BM_EvaluatorDraw(benchmark::State& state, const std::string& example, bool own) {
    if (!bench::glContext()) return state.SkipWithError("no EGL");
    const graph::Graph g = graph::loadGraphFile(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / example).graph;
    const graph::Preview scene = graph::scenePreview(g);  // once: not in the timed draws
    const codegen::PassPlanResult planned = codegen::planPasses(g, graph::NodeRegistry::builtin());
    if (!planned.ok()) return state.SkipWithError("not evaluated");
    render::RenderSettings settings;
    settings.samples = 1;
    settings.detail = render::MeshDetail::Medium;
    render::Renderer renderer;
    render::Evaluator evaluator(renderer);
    std::string error;
    if (!evaluator.draw(planned.plan, scene, settings, &error)) return state.SkipWithError(error.c_str());
    for (const codegen::Pass& pass : evaluator.takeUnbuilt())
        if (own) evaluator.buildOwnProgram(pass, scene, settings, &error);
    glFinish();
    for (auto _ : state) {
        const auto start = Clock::now();
        evaluator.draw(planned.plan, scene, settings, &error);
        glFinish();
        state.SetIterationTime(msSince(start) / 1000.0);
    }
    state.counters["passes"] = static_cast<double>(planned.plan.passes.size());
}

// What a kind of pass no one has drawn yet costs (what warming the kinds at start-up would save):
// per built-in node type, blinn_phong_sphere with one node of that type added (its inputs at their
// defaults, as the palette adds it) and shown, as for its thumbnail: the first evaluation, which
// compiles and JIT-compiles the new node's pass, against the same evaluation again. Run it alone
// (--benchmark_filter=NewKind) for a Mesa cache that the examples have not filled.
void BM_NewKind(benchmark::State& state) {
    if (!bench::glContext()) return state.SkipWithError("no EGL");
    const graph::Graph base = graph::loadGraphFile(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / "blinn_phong_sphere.json").graph;
    const graph::Preview scene = graph::scenePreview(base);  // an added node does not change it
    render::RenderSettings settings;
    settings.samples = 1;
    settings.detail = render::MeshDetail::Medium;
    std::vector<std::pair<double, std::string>> extraMs;  // per type: ms, type
    for (auto _ : state) {
        render::Renderer renderer;
        render::Evaluator evaluator(renderer);
        std::string error;
        const codegen::PassPlanResult first = codegen::planPasses(base, graph::NodeRegistry::builtin());
        if (!first.ok() || !evaluator.draw(first.plan, scene, settings, &error)) return state.SkipWithError(error.c_str());
        for (const std::string& type : graph::NodeRegistry::builtin().typeNames()) {
            graph::Graph g = base;
            graph::Node node;
            node.id = "new_kind";
            node.type = type;
            g.nodes.push_back(node);
            const codegen::PassPlanResult planned = codegen::planPasses(g, graph::NodeRegistry::builtin(), {"new_kind"});
            if (!planned.ok() || planned.plan.shown.empty()) continue;  // needs a file, code or links to be drawn
            // A pass that feeds nothing is drawn for its thumbnail only.
            render::EvaluatedThumbnails thumbnail;
            thumbnail.nodes = {"new_kind"};
            auto start = Clock::now();
            if (!evaluator.draw(planned.plan, scene, settings, &error, &thumbnail)) continue;
            glFinish();
            const double newMs = msSince(start);
            start = Clock::now();
            evaluator.draw(planned.plan, scene, settings, &error, &thumbnail);
            glFinish();
            const double againMs = msSince(start);
            extraMs.emplace_back(newMs - againMs, type);
        }
    }
    if (extraMs.empty()) return state.SkipWithError("no node type could be drawn");
    std::sort(extraMs.begin(), extraMs.end());
    double total = 0.0;
    for (const auto& [ms, type] : extraMs) total += ms;
    state.counters["types"] = static_cast<double>(extraMs.size());
    state.counters["new_kind_min_ms"] = extraMs.front().first;
    state.counters["new_kind_median_ms"] = extraMs[extraMs.size() / 2].first;
    state.counters["new_kind_max_ms"] = extraMs.back().first;
    state.counters["all_kinds_ms"] = total;  // what warming every type's palette kind would take
    std::string slowest = "slowest:";
    for (size_t k = 0; k < extraMs.size() && k < 4; ++k) {
        const auto& [ms, type] = extraMs[extraMs.size() - 1 - k];
        slowest += " " + type + " " + std::to_string(static_cast<int>(ms)) + " ms";
    }
    state.SetLabel(slowest);
}

// A new node linked into the specular colour (ks, a constant until then) of blinn_phong_sphere's shading node, per built-in
// type whose first output can feed it: that evaluation's extra cost over the same evaluation again.
// Linking into a node does not change its kind of pass (codegen/pass_plan.h), so what is left is
// the new node's own pass: compiled then (`warmed` false), or warmed beforehand as the editor's
// render worker does at start-up by drawing the node as the palette adds it (`warmed` true).
void BM_LinkNewNode(benchmark::State& state, bool warmed, int size, int warmSize) {
    if (!bench::glContext()) return state.SkipWithError("no EGL");
    const graph::Graph base = graph::loadGraphFile(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / "blinn_phong_sphere.json").graph;
    const graph::Preview scene = graph::scenePreview(base);  // an added node does not change it
    render::RenderSettings settings;
    settings.samples = 1;
    settings.detail = render::MeshDetail::Medium;
    settings.width = settings.height = size;
    render::RenderSettings warmSettings = settings;
    warmSettings.width = warmSettings.height = warmSize;
    std::vector<std::pair<double, std::string>> extraMs;  // per type: ms, type
    for (auto _ : state) {
        render::Renderer renderer;
        render::Evaluator evaluator(renderer), warmer(renderer);
        std::string error;
        const codegen::PassPlanResult first = codegen::planPasses(base, graph::NodeRegistry::builtin());
        if (!first.ok() || !evaluator.draw(first.plan, scene, settings, &error)) return state.SkipWithError(error.c_str());
        for (const std::string& type : graph::NodeRegistry::builtin().typeNames()) {
            const graph::NodeDefinition* def = graph::NodeRegistry::builtin().find(type);
            if (!def || def->outputs.empty() || def->isOutput) continue;
            graph::Graph g = base;
            graph::Node node;
            node.id = "new_node";
            node.type = type;
            g.nodes.push_back(node);
            if (warmed) {
                const codegen::PassPlanResult palette = codegen::planPasses(g, graph::NodeRegistry::builtin(), {"new_node"});
                if (!palette.ok() || palette.plan.shown.empty()) continue;
                render::EvaluatedThumbnails thumbnail;
                thumbnail.nodes = {"new_node"};
                warmer.draw(palette.plan, scene, warmSettings, &error, &thumbnail);
            }
            bench::feedingTheOutput(g)->setInput("ks", graph::Link{"new_node", def->outputs.front().name});
            const codegen::PassPlanResult linked = codegen::planPasses(g, graph::NodeRegistry::builtin());
            if (!linked.ok()) continue;  // its output cannot feed a colour, or it needs a file, code or links
            auto start = Clock::now();
            if (!evaluator.draw(linked.plan, scene, settings, &error)) continue;
            glFinish();
            const double newMs = msSince(start);
            start = Clock::now();
            evaluator.draw(linked.plan, scene, settings, &error);
            glFinish();
            extraMs.emplace_back(newMs - msSince(start), type);
        }
    }
    if (extraMs.empty()) return state.SkipWithError("no node type could be linked");
    std::sort(extraMs.begin(), extraMs.end());
    state.counters["types"] = static_cast<double>(extraMs.size());
    state.counters["extra_min_ms"] = extraMs.front().first;
    state.counters["extra_median_ms"] = extraMs[extraMs.size() / 2].first;
    state.counters["extra_max_ms"] = extraMs.back().first;
    std::string slowest = "slowest:";
    for (size_t k = 0; k < extraMs.size() && k < 3; ++k) {
        const auto& [ms, type] = extraMs[extraMs.size() - 1 - k];
        slowest += " " + type + " " + std::to_string(static_cast<int>(ms)) + " ms";
    }
    state.SetLabel(slowest);
}

// A texture's settings (filters, wraps, anisotropy) are not in a program's source but in its
// sampler state, and the colour space picks the texture (a file read): per value of each of
// textured_material's diffuse texture's settings, one changed at a time from the example's own,
// the extra cost of the first draw over the same draw again (what llvmpipe's variant of the program
// for the new state costs), for the compiled program at 4 samples (such an edit leaves the source
// as it is: a value edit) and for the evaluator's passes.
void BM_TextureSetting(benchmark::State& state) {
    if (!bench::glContext()) return state.SkipWithError("no EGL");
    const graph::Graph base = graph::loadGraphFile(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / "textured_material.json").graph;
    const graph::Preview scene = graph::scenePreview(base);
    const graph::NodeDefinition* texture = graph::NodeRegistry::builtin().find("texture");
    render::RenderSettings settings;
    settings.samples = 1;
    settings.detail = render::MeshDetail::Medium;
    render::RenderSettings compiledSettings = settings;
    compiledSettings.samples = 4;
    std::vector<std::pair<double, std::string>> compiledExtraMs, evaluatedExtraMs;  // per value: ms, "setting=value"
    for (auto _ : state) {
        render::Renderer renderer;
        render::Evaluator evaluator(renderer);
        std::string error;
        auto timed = [&](auto draw) {
            const auto start = Clock::now();
            const bool drawn = draw();
            glFinish();
            return drawn ? msSince(start) : -1.0;
        };
        auto extra = [&](auto draw) -> std::optional<double> {
            const double first = timed(draw), again = timed(draw);
            if (first < 0 || again < 0) return std::nullopt;
            return first - again;  // may be a little under 0 where no variant is built
        };
        const codegen::PassPlanResult first = codegen::planPasses(base, graph::NodeRegistry::builtin());
        const codegen::Result compiled = codegen::generate(base, graph::NodeRegistry::builtin());
        if (!first.ok() || !compiled.ok() || !evaluator.draw(first.plan, scene, settings, &error) ||
            !renderer.draw(compiled.program, scene, compiledSettings, &error))
            return state.SkipWithError(error.c_str());
        for (const graph::SettingDef& setting : texture->settings) {
            if (setting.kind != graph::SettingDef::Kind::Enum) continue;
            for (const std::string& value : setting.values) {
                graph::Graph g = base;
                graph::Node* kd = g.find("kd");
                if (graph::settingValue(*kd, setting) == value) continue;
                kd->setSetting(setting.name, value);
                const std::string name = setting.name + "=" + value;
                const codegen::Result program = codegen::generate(g, graph::NodeRegistry::builtin());
                const codegen::PassPlanResult planned = codegen::planPasses(g, graph::NodeRegistry::builtin());
                if (!program.ok() || !planned.ok()) continue;
                if (const auto ms = extra([&] { return renderer.draw(program.program, scene, compiledSettings, &error); }))
                    compiledExtraMs.emplace_back(*ms, name);
                if (const auto ms = extra([&] { return evaluator.draw(planned.plan, scene, settings, &error); }))
                    evaluatedExtraMs.emplace_back(*ms, name);
            }
        }
    }
    if (compiledExtraMs.empty() || evaluatedExtraMs.empty()) return state.SkipWithError("no setting could be drawn");
    std::string slowest = "slowest compiled:";
    for (auto* extraMs : {&compiledExtraMs, &evaluatedExtraMs}) {
        std::sort(extraMs->begin(), extraMs->end());
        const std::string prefix = extraMs == &compiledExtraMs ? "compiled_" : "evaluated_";
        state.counters[prefix + "values"] = static_cast<double>(extraMs->size());
        state.counters[prefix + "extra_min_ms"] = extraMs->front().first;
        state.counters[prefix + "extra_median_ms"] = (*extraMs)[extraMs->size() / 2].first;
        state.counters[prefix + "extra_max_ms"] = extraMs->back().first;
        if (extraMs == &evaluatedExtraMs) slowest += "; evaluated:";
        for (size_t k = 0; k < extraMs->size() && k < 3; ++k) {
            const auto& [ms, name] = (*extraMs)[extraMs->size() - 1 - k];
            slowest += " " + name + " " + std::to_string(static_cast<int>(ms)) + " ms";
        }
    }
    state.SetLabel(slowest);
}

// A large graph (bench::chainGraph, wideGraph, gridGraph) planned with every node shown, as the editor plans
// it for the thumbnails, then drawn for the preview: planning (CPU), the first draw (generic
// programs, from the Mesa cache folder if an earlier benchmark of the run filled it), the same
// draw again (still the generic programs), the peak memory; beside it the compiled program's
// codegen, compile, JIT and first draw at 4 samples, what such a graph waits for when the
// evaluator leaves it out. One iteration: the first use of a node type's code lands in the first row.
void BM_EvaluatorLarge(benchmark::State& state, graph::Graph (*make)(int)) {
    if (!bench::glContext()) return state.SkipWithError("no EGL");
    const int n = static_cast<int>(state.range(0));
    graph::Graph g = make(n);
    std::vector<std::string> shown;
    for (const graph::Node& node : g.nodes) shown.push_back(node.id);
    render::RenderSettings settings;
    settings.samples = 1;
    settings.detail = render::MeshDetail::Medium;
    double planMs = 0, firstMs = 0, againMs = 0, compiledMs = 0;
    size_t passes = 0, previewPasses = 0, peakBytes = 0, peakValues = 0;
    int round = 0;
    for (auto _ : state) {
        render::Renderer renderer;
        render::Evaluator evaluator(renderer);
        const graph::Preview scene = graph::scenePreview(g);
        auto start = Clock::now();
        const codegen::PassPlanResult planned = codegen::planPasses(g, graph::NodeRegistry::builtin(), shown);
        planMs = msSince(start);
        if (!planned.ok()) return state.SkipWithError(planned.fallback.c_str());
        passes = planned.plan.passes.size();
        previewPasses = planned.plan.resultPasses;
        std::string error;
        start = Clock::now();
        if (!evaluator.draw(planned.plan, scene, settings, &error)) return state.SkipWithError(error.c_str());
        glFinish();
        firstMs = msSince(start);
        start = Clock::now();
        if (!evaluator.draw(planned.plan, scene, settings, &error)) return state.SkipWithError(error.c_str());
        glFinish();
        againMs = msSince(start);
        peakBytes = evaluator.peakBytes();
        peakValues = evaluator.peakValueTextures();
        g.name = "large " + std::to_string(n) + " round " + std::to_string(round++);  // a new program
        render::RenderSettings compiledSettings = settings;
        compiledSettings.samples = 4;
        start = Clock::now();
        const codegen::Result compiled = codegen::generate(g, graph::NodeRegistry::builtin());
        if (!compiled.ok()) return state.SkipWithError("the compiled program does not generate");
        if (!renderer.draw(compiled.program, scene, compiledSettings, &error)) return state.SkipWithError(error.c_str());
        glFinish();
        compiledMs = msSince(start);
    }
    state.counters["passes"] = static_cast<double>(passes);
    state.counters["preview_passes"] = static_cast<double>(previewPasses);  // the ones the preview draws
    state.counters["plan_ms"] = planMs;
    state.counters["first_draw_ms"] = firstMs;
    state.counters["again_draw_ms"] = againMs;
    state.counters["peak_values"] = static_cast<double>(peakValues);  // value textures at once
    state.counters["peak_mb"] = static_cast<double>(peakBytes) / (1 << 20);
    state.counters["compiled_ms"] = compiledMs;
}

}  // namespace

int main(int argc, char** argv) {
    // A new empty Mesa cache, so that the cold evaluation compiles every kind of pass.
    const fs::path cache = fs::temp_directory_path() / ("shadegraph_evaluator_bench_" + std::to_string(::getpid()));
    fs::create_directories(cache);
    ::setenv("MESA_SHADER_CACHE_DIR", cache.c_str(), 1);
    ::unsetenv("MESA_SHADER_CACHE_DISABLE");
    std::vector<std::string> examples;
    for (const auto& e : fs::directory_iterator(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples"))
        if (e.path().extension() == ".json") examples.push_back(e.path().filename().string());
    std::sort(examples.begin(), examples.end());
    for (const std::string& example : examples)
        benchmark::RegisterBenchmark(("BM_Evaluator/" + example).c_str(), BM_Evaluator, example)
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond);
    for (const bool own : {true, false})
        for (const std::string& example : examples)
            benchmark::RegisterBenchmark(("BM_EvaluatorDraw/" + std::string(own ? "own/" : "generic/") + example).c_str(),
                                         BM_EvaluatorDraw, example, own)
                ->UseManualTime()
                ->MinTime(0.5)
                ->Unit(benchmark::kMillisecond);
    using Make = graph::Graph (*)(int);
    for (const auto& [name, make] : {std::make_pair("chain", Make(bench::chainGraph)),
                                     std::make_pair("wide", Make([](int n) { return bench::wideGraph(n); })),
                                     std::make_pair("grid", Make(bench::gridGraph))})
        benchmark::RegisterBenchmark((std::string("BM_EvaluatorLarge/") + name).c_str(), BM_EvaluatorLarge, make)
            ->Arg(200)
            ->Arg(400)
            ->Arg(1000)
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("BM_NewKind", BM_NewKind)->Iterations(1)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("BM_TextureSetting", BM_TextureSetting)->Iterations(1)->Unit(benchmark::kMillisecond);
    // Not warmed first: warming fills the Mesa cache the other would find.
    for (const auto& [name, warmed, size, warmSize] : {std::make_tuple("not_warmed/512", false, 512, 512),
                                                        std::make_tuple("warmed/512/at_512", true, 512, 512),
                                                        std::make_tuple("warmed/417/at_16", true, 417, 16), std::make_tuple("warmed/417/at_15", true, 417, 15),
                                                        std::make_tuple("warmed/417/at_417", true, 417, 417)})
        benchmark::RegisterBenchmark((std::string("BM_LinkNewNode/") + name).c_str(), BM_LinkNewNode, warmed, size, warmSize)
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    std::error_code ec;
    fs::remove_all(cache, ec);
    return 0;
}
