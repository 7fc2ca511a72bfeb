// Edit latency (issue 10): from an edit of the graph to its new picture coming back from the render
// worker, as the editor's preview gets it: codegen (LiveProgram), then the worker's compile, JIT,
// draw and readback at the preview's size. Three kinds of edit, on every example:
//   Topology  a new shader (a link, a mute, an add): a source no cache has seen;
//   Undo      back and forth between two shaders the worker has built already;
//   Parameter a value edit: the same shader with another uniform value.
// And what a user sees after a topology edit, the preview and every node's thumbnail
// (EditToAllPictures: a mute, and on the evaluator's way also an unlink and a deletion), with
// thumbnails from one shared program or one program per node (the ways before), or evaluated while
// the compiled program builds (the editor's way, warmed as the editor warms at start-up). And a
// texture's filter changed (TextureFilterEdit).
// It reports and never fails. Run it on an idle machine and write the load average beside it.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>

#include "codegen/pass_plan.h"
#include "editor/live_program.h"
#include "editor/mesh_detail.h"
#include "editor/node_layout.h"
#include "editor/render_worker.h"
#include "editor/thumbnail_plan.h"
#include "graph/commands.h"
#include "graph/json_io.h"
#include "graph/validate.h"
#include "render/egl_context.h"
#include "tests/bench/graph_factory.h"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> examples() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples"))
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

// Thumbnails drawn with the preview's program, or a program per node (before), or (the editor's
// way) the preview and thumbnails from the live evaluator while the preview's program compiles.
enum class ThumbnailPrograms { Shared, PerNode, Evaluated };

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
        job.preview = graph::scenePreview(graph);
        job.settings.width = job.settings.height = 512;
        job.settings.samples = 4;
        job.settings.detail = editor::previewDetail(graph, 512);
        const unsigned long long ticket = m_worker.post(std::move(job));
        while (true) {
            for (const editor::RenderResult& r : m_worker.take(editor::RenderKind::Preview))
                if (r.ticket == ticket) return r.ok;
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
    }

    // As the editor does after an edit: the preview, then a batch of the thumbnails whose key
    // changed; waits for all of them. Seconds from the call to the preview's picture and to the
    // last thumbnail's. False on any failure.
    // Evaluated: *compiledSeconds to the compiled program's picture.
    bool showAll(const graph::Graph& graph, ThumbnailPrograms mode, double* previewSeconds,
                 double* thumbnailSeconds, double* compiledSeconds = nullptr) {
        const auto start = std::chrono::steady_clock::now();
        codegen::Options options;
        if (mode != ThumbnailPrograms::PerNode) options.roots = editor::thumbnailRoots(graph, graph::NodeRegistry::builtin());
        m_live.update(graph, graph::NodeRegistry::builtin(), options);
        if (!m_live.ok()) return false;
        std::shared_ptr<const codegen::PassPlan> evaluation;
        if (mode == ThumbnailPrograms::Evaluated) {
            std::vector<std::string> shown;
            for (const graph::Link& root : options.roots) shown.push_back(root.node);
            codegen::PassPlanResult planned = codegen::planPasses(graph, graph::NodeRegistry::builtin(), shown);
            if (planned.ok()) evaluation = std::make_shared<const codegen::PassPlan>(std::move(planned.plan));
        }
        editor::RenderJob job;
        job.evaluation = evaluation;
        job.program = m_live.program();
        job.preview = graph::scenePreview(graph);
        job.settings.width = job.settings.height = 512;
        job.settings.samples = editor::kPreviewSamples;
        job.settings.detail = editor::previewDetail(graph, 512);
        const unsigned long long ticket = m_worker.post(std::move(job));
        std::vector<std::string> ids;
        for (const graph::Node& n : graph.nodes) ids.push_back(n.id);
        std::vector<editor::ThumbnailItem> changed;
        for (editor::ThumbnailItem& item : editor::thumbnailKeys(graph, graph::NodeRegistry::builtin(), ids))
            if (m_shownKeys[item.node] != item.key) changed.push_back(std::move(item));
        editor::ThumbnailPlan plan = editor::planThumbnails(graph, graph::NodeRegistry::builtin(), std::move(changed),
                                                            mode != ThumbnailPrograms::PerNode ? &m_live.program() : nullptr);
        editor::RenderJob batch;
        batch.kind = editor::RenderKind::Thumbnail;
        batch.preview = graph::scenePreview(graph);
        batch.settings.width = batch.settings.height = static_cast<int>(editor::kThumbnailSize);
        batch.settings.samples = plan.shared ? editor::kPreviewSamples : 1;
        batch.settings.detail = editor::thumbnailDetail(graph);
        batch.sharedProgram = plan.shared;
        if (plan.shared) batch.evaluation = evaluation;
        batch.thumbnails = std::move(plan.items);
        size_t waiting = batch.thumbnails.size();
        batch.programs = std::move(plan.programs);
        const unsigned long long batchTicket = m_worker.post(std::move(batch));
        bool previewDone = false, compiledDone = false, ok = true;
        auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
        *thumbnailSeconds = 0.0;
        while (!previewDone || !compiledDone || waiting > 0) {
            for (const editor::RenderResult& r : m_worker.take(editor::RenderKind::Preview))
                if (r.ticket == ticket) {
                    if (!previewDone) *previewSeconds = seconds();
                    previewDone = true;
                    compiledDone = compiledDone || !r.evaluated;
                    if (!r.evaluated && compiledSeconds) *compiledSeconds = seconds();
                    ok = ok && r.ok;
                    if (!r.ok) m_error = r.error;
                }
            for (const editor::RenderResult& r : m_worker.take(editor::RenderKind::Thumbnail))
                if (r.ticket == batchTicket) {
                    --waiting;
                    ok = ok && r.ok;
                    if (!r.ok) m_error = "thumbnail of \"" + r.node + "\": " + r.error;
                    m_shownKeys[r.node] = r.key;
                    *thumbnailSeconds = seconds();
                }
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        return ok;
    }

    editor::RenderWorker& worker() { return m_worker; }
    const std::string& error() const { return m_error; }  // of the last result that failed

private:
    std::map<std::string, std::string> m_shownKeys;  // per node, the key of its thumbnail on show
    std::string m_error;
    std::unique_ptr<render::EglContext> m_context;  // the worker thread's
    editor::LiveProgram m_live;
    editor::RenderWorker m_worker;
};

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
    graph::Node* muted = bench::feedingTheOutput(g);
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

// Renames node `from` to `to`, links to it included: its GLSL names change, so every program that
// computes it is new, and only those (as after a real link edit downstream of it).
void renameNode(graph::Graph& g, const std::string& from, const std::string& to) {
    for (graph::Node& n : g.nodes) {
        if (n.id == from) n.id = to;
        for (auto& [name, value] : n.inputs)
            if (const graph::Link* link = graph::asLink(value); link && link->node == from)
                value = graph::Link{to, link->output};
    }
}

// The node most others depend on (ties: the first): an edit there changes the most thumbnails.
graph::Node* mostDependedOn(graph::Graph& g) {
    graph::Node* best = nullptr;
    size_t most = 0;
    for (graph::Node& n : g.nodes) {
        if (n.type == "output") continue;
        std::vector<std::string> reached{n.id};
        for (size_t k = 0; k < reached.size(); ++k)
            for (const graph::Node& m : g.nodes)
                for (const auto& [name, value] : m.inputs)
                    if (const graph::Link* link = graph::asLink(value);
                        link && link->node == reached[k] &&
                        std::find(reached.begin(), reached.end(), m.id) == reached.end())
                        reached.push_back(m.id);
        if (reached.size() > most) {
            most = reached.size();
            best = &n;
        }
    }
    return best;
}

enum class Where { Output, Source };

// What each step does to the node (under a new id each step, so that the compiled program is new):
// mute or unmute it; unlink its first linked input or link it back; delete it or undo that.
enum class Change { Mute, Unlink, Delete };

void EditToAllPictures(benchmark::State& state, ThumbnailPrograms mode, Where where, Change change) {
    const fs::path file = examples()[static_cast<size_t>(state.range(0))];
    state.SetLabel(file.stem().string());
    graph::LoadResult loaded = graph::loadGraphFile(file);
    graph::Graph g = loaded.graph;
    graph::Node* feeder = where == Where::Output ? bench::feedingTheOutput(g) : mostDependedOn(g);
    if (!loaded.ok() || !feeder) {
        state.SkipWithError("nothing to edit in this example");
        return;
    }
    const std::string base = feeder->id;
    std::string id = base;
    const std::string tag = (mode == ThumbnailPrograms::Shared ? "shared" : mode == ThumbnailPrograms::PerNode ? "pernode" : "evaluated") +
                            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()) + "_";
    // The input to unlink and link back.
    std::string input;
    graph::InputValue link;
    for (const auto& [name, value] : feeder->inputs)
        if (graph::asLink(value) && input.empty()) {
            input = name;
            link = value;
        }
    if (change == Change::Unlink && input.empty()) {
        state.SkipWithError("the node has no linked input");
        return;
    }
    Preview preview;
    if (mode == ThumbnailPrograms::Evaluated) {  // as the editor does at start-up
        const std::vector<std::string> types = graph::NodeRegistry::builtin().typeNames();
        preview.worker().warm(types);
        while (preview.worker().warmed() < types.size()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    double previewSeconds = 0.0, thumbnailSeconds = 0.0;
    if (!preview.showAll(g, mode, &previewSeconds, &thumbnailSeconds)) {
        state.SkipWithError(("the example does not render: " + preview.error()).c_str());
        return;
    }
    state.counters["open_thumbs_ms"] = 1e3 * thumbnailSeconds;  // every thumbnail, as after opening the file
    double previewTotal = 0.0, thumbnailTotal = 0.0, slowestThumbnails = 0.0, compiledTotal = 0.0, compiledSeconds = 0.0;
    int step = 0;
    graph::CommandPtr deletion;
    for (auto _ : state) {
        ++step;
        if (deletion) {  // the deleted node back, under its id: renamed below
            deletion->revert(g);
            deletion.reset();
        }
        // Unique to this run: Mesa's disk cache must not have seen it in another mode's run.
        const std::string next = base + "_" + tag + std::to_string(step);
        renameNode(g, id, next);
        id = next;
        graph::Node* node = g.find(id);
        switch (change) {
            case Change::Mute: node->mute = !node->mute; break;
            case Change::Unlink:
                if (node->input(input) && graph::asLink(*node->input(input))) node->clearInput(input);
                else node->setInput(input, link);
                break;
            case Change::Delete:
                if (step % 2) {
                    deletion = graph::removeNodes({id});
                    deletion->apply(g);
                }
                break;
        }
        if (!preview.showAll(g, mode, &previewSeconds, &thumbnailSeconds, &compiledSeconds)) {
            state.SkipWithError("an edited graph did not render");
            return;
        }
        compiledTotal += compiledSeconds;
        previewTotal += previewSeconds;
        thumbnailTotal += thumbnailSeconds;
        slowestThumbnails = std::max(slowestThumbnails, thumbnailSeconds);
    }
    state.counters["preview_ms"] = 1e3 * previewTotal / step;
    state.counters["thumbs_ms"] = 1e3 * thumbnailTotal / step;
    state.counters["thumbs_max_ms"] = 1e3 * slowestThumbnails;
    if (mode == ThumbnailPrograms::Evaluated) state.counters["compiled_ms"] = 1e3 * compiledTotal / step;
    state.counters["nodes"] = static_cast<double>(g.nodes.size());
}

// A texture's filter changed (a value edit: the same source, another sampler state), on the
// examples with a texture: each step gives the first texture node's min_filter the next value, so
// each step is a state the worker has not drawn. The preview's first picture (the evaluator's,
// since llvmpipe builds a variant of the compiled program for a new sampler state) and the
// compiled one after it.
void TextureFilterEdit(benchmark::State& state) {
    const fs::path file = examples()[static_cast<size_t>(state.range(0))];
    state.SetLabel(file.stem().string());
    graph::LoadResult loaded = graph::loadGraphFile(file);
    graph::Graph g = loaded.graph;
    graph::Node* texture = nullptr;
    for (graph::Node& n : g.nodes)
        if (n.type == "texture" && !texture) texture = &n;
    if (!loaded.ok() || !texture) return state.SkipWithError("no texture in this example");
    const graph::SettingDef* minFilter = graph::NodeRegistry::builtin().find("texture")->findSetting("min_filter");
    Preview preview;
    double previewSeconds = 0.0, thumbnailSeconds = 0.0, compiledSeconds = 0.0;
    if (!preview.showAll(g, ThumbnailPrograms::Evaluated, &previewSeconds, &thumbnailSeconds))
        return state.SkipWithError(("the example does not render: " + preview.error()).c_str());
    std::vector<std::string> values = minFilter->values;
    values.erase(std::remove(values.begin(), values.end(), graph::settingValue(*texture, *minFilter)), values.end());
    double previewTotal = 0.0, compiledTotal = 0.0, slowest = 0.0;
    size_t step = 0;
    for (auto _ : state) {
        texture->setSetting("min_filter", values[step++ % values.size()]);
        if (!preview.showAll(g, ThumbnailPrograms::Evaluated, &previewSeconds, &thumbnailSeconds, &compiledSeconds))
            return state.SkipWithError("an edited graph did not render");
        previewTotal += previewSeconds;
        compiledTotal += compiledSeconds;
        slowest = std::max(slowest, previewSeconds);
    }
    state.counters["preview_ms"] = 1e3 * previewTotal / static_cast<double>(step);
    state.counters["preview_max_ms"] = 1e3 * slowest;
    state.counters["compiled_ms"] = 1e3 * compiledTotal / static_cast<double>(step);
}

// The editor's warming at start-up (editor/pass_warming.h): every built-in type's evaluator pass
// built on a new worker, from warm() until warmed() names them all. Run it alone, with
// MESA_SHADER_CACHE_DIR a new folder for the first time on a machine.
void Warming(benchmark::State& state) {
    const std::vector<std::string> types = graph::NodeRegistry::builtin().typeNames();
    for (auto _ : state) {
        Preview preview;
        const auto start = std::chrono::steady_clock::now();
        preview.worker().warm(types);
        while (preview.worker().warmed() < types.size()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    state.counters["types"] = static_cast<double>(types.size());
}

void registerAll() {
    for (size_t k = 0; k < examples().size(); ++k)
        benchmark::RegisterBenchmark("TextureFilterEdit", TextureFilterEdit)
            ->Arg(static_cast<int64_t>(k))
            ->Unit(benchmark::kMillisecond)
            ->Iterations(5)
            ->UseRealTime();
    benchmark::RegisterBenchmark("Warming", Warming)->Unit(benchmark::kMillisecond)->Iterations(1)->UseManualTime();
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
    const struct {
        const char* name;
        ThumbnailPrograms mode;
    } modes[] = {{"Shared", ThumbnailPrograms::Shared},
                 {"PerNode", ThumbnailPrograms::PerNode},
                 {"Evaluated", ThumbnailPrograms::Evaluated}};
    const struct {
        const char* name;
        Where where;
    } places[] = {{"AtOutput", Where::Output}, {"AtSource", Where::Source}};
    const struct {
        const char* name;
        Change change;
    } changes[] = {{"", Change::Mute}, {"/Unlink", Change::Unlink}, {"/Delete", Change::Delete}};
    for (const auto& place : places)
        for (const auto& mode : modes)
            for (const auto& change : changes) {
                // Unlinks and deletions on the editor's way only: the ways before are measured with
                // mutes. The node most others depend on is a source: no input to unlink.
                if (change.change != Change::Mute && mode.mode != ThumbnailPrograms::Evaluated) continue;
                if (change.change == Change::Unlink && place.where == Where::Source) continue;
                benchmark::RegisterBenchmark(
                    (std::string("EditToAllPictures/") + place.name + "/" + mode.name + change.name).c_str(),
                    EditToAllPictures, mode.mode, place.where, change.change)
                    ->DenseRange(0, static_cast<int>(examples().size()) - 1)
                    ->Unit(benchmark::kMillisecond)
                    ->Iterations(6)
                    ->UseRealTime();
            }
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
