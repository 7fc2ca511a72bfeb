// The render worker on a headless EGL context of its own thread: renders, coalescing, compile
// errors with their nodes, exports, a missing context, and shutting down with work pending.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <thread>

#include <unistd.h>

#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "editor/live_program.h"
#include "editor/render_worker.h"
#include "editor/starter_graph.h"
#include "editor/thumbnail_plan.h"
#include "graph/commands.h"
#include "graph/json_io.h"
#include "render/egl_context.h"
#include "tests/support/test_paths.h"

namespace {

// A worker whose thread makes an EGL surfaceless context (EGL allows one per process at a time:
// each test's worker makes and ends its own).
class RenderWorkerTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::string why;
        if (!render::EglContext::platformAvailable(&why))
            GTEST_SKIP() << "no EGL on this machine, GL test skipped: " << why;
        setenv("MESA_SHADER_CACHE_DIR", EDITOR_TEST_SHADER_CACHE, 0);
    }
    std::unique_ptr<editor::RenderWorker> makeWorker() {
        return std::make_unique<editor::RenderWorker>([this](bool enter, std::string* error) {
            if (!enter) {
                m_context.reset();
                m_released = true;
                return true;
            }
            m_context = render::EglContext::create(error);
            return m_context != nullptr;
        });
    }
    static bool waitIdle(editor::RenderWorker& worker) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (!worker.idle()) {
            if (std::chrono::steady_clock::now() > deadline) return false;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        return true;
    }
    // A batch of `count` thumbnails of the starter graph's nodes, in turn, drawn with the preview's
    // program (every node a root), as the editor posts it; node ids "<prefix><k>".
    static editor::RenderJob thumbnailBatch(size_t count, const std::string& prefix) {
        const graph::Graph graph = editor::starterGraph();
        codegen::Options options;
        options.roots = editor::thumbnailRoots(graph, graph::NodeRegistry::builtin());
        editor::LiveProgram live;
        live.update(graph, graph::NodeRegistry::builtin(), options);
        EXPECT_TRUE(live.ok());
        editor::RenderJob job;
        job.kind = editor::RenderKind::Thumbnail;
        job.preview = graph.preview;
        job.settings.width = job.settings.height = 32;
        job.settings.samples = editor::kPreviewSamples;
        job.settings.detail = render::MeshDetail::Thumbnail;
        job.sharedProgram = true;
        job.programs.push_back(live.program());
        for (size_t k = 0; k < count; ++k)
            job.thumbnails.push_back(
                {prefix + std::to_string(k), "key " + std::to_string(k), 0, static_cast<int>(k % options.roots.size())});
        return job;
    }
    // Waits (up to a minute) for the first thumbnails of a batch; how many came.
    static size_t firstThumbnails(editor::RenderWorker& worker) {
        size_t thumbnails = 0;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (thumbnails == 0 && std::chrono::steady_clock::now() < deadline) {
            thumbnails += worker.take(editor::RenderKind::Thumbnail).size();
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        return thumbnails;
    }
    static editor::RenderJob previewJob(const graph::Graph& graph) {
        editor::LiveProgram live;
        live.update(graph, graph::NodeRegistry::builtin());
        EXPECT_TRUE(live.ok());
        editor::RenderJob job;
        job.program = live.program();
        job.preview = graph.preview;
        job.settings.width = job.settings.height = 64;
        return job;
    }

    std::unique_ptr<render::EglContext> m_context;  // the worker thread's
    bool m_released = false;
};

TEST_F(RenderWorkerTest, RendersTheNewestJobOfASlotOnly) {
    std::unique_ptr<editor::RenderWorker> worker = makeWorker();
    graph::Graph g = editor::starterGraph();
    worker->post(previewJob(g));
    // Three value edits in a row while the first render compiles: only the newest is drawn.
    unsigned long long last = 0;
    for (double shininess : {5.0, 10.0, 20.0}) {
        graph::setInput("shade", "shininess", graph::InputValue(graph::Value::scalar(shininess)))->apply(g);
        last = worker->post(previewJob(g));
    }
    ASSERT_TRUE(waitIdle(*worker));
    EXPECT_LE(worker->rendered(), 2u) << "jobs replaced while pending must not be rendered";
    std::vector<editor::RenderResult> results = worker->take(editor::RenderKind::Preview);
    ASSERT_EQ(results.size(), 1u) << "of a slot's results only the newest is kept";
    const editor::RenderResult& r = results.front();
    EXPECT_EQ(r.ticket, last);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.width, 64);
    ASSERT_EQ(r.rgba.size(), 64u * 64u * 4u);
    // The sphere covers the centre and is lit orange; the corner is the background.
    const unsigned char* centre = &r.rgba[(32u * 64u + 32u) * 4u];
    const unsigned char* corner = &r.rgba[0];
    EXPECT_GT(centre[0], centre[2] + 40);
    EXPECT_LT(corner[0], 100);
    EXPECT_EQ(worker->previewPrograms(), 1u) << "value edits share one program";
    EXPECT_TRUE(worker->take(editor::RenderKind::Preview).empty()) << "taken results are gone";
}

// A new shader's preview comes first from the live evaluator (its passes' programs are built once
// for every graph), then from the compiled program; the two pictures agree away from the edges.
TEST_F(RenderWorkerTest, ANewShadersPreviewIsEvaluatedFirstThenCompiled) {
    std::unique_ptr<editor::RenderWorker> worker = makeWorker();
    const graph::Graph g = editor::starterGraph();
    editor::RenderJob job = previewJob(g);
    const codegen::PassPlanResult planned = codegen::planPasses(g, graph::NodeRegistry::builtin());
    ASSERT_TRUE(planned.ok()) << planned.fallback;
    job.evaluation = std::make_shared<const codegen::PassPlan>(planned.plan);
    const unsigned long long ticket = worker->post(job);
    ASSERT_TRUE(waitIdle(*worker));
    // The evaluated picture keeps a slot of its own: the compiled one never replaces it untaken.
    const std::vector<editor::RenderResult> results = worker->take(editor::RenderKind::Preview);
    ASSERT_EQ(results.size(), 2u) << "the evaluated picture, then the compiled one";
    EXPECT_TRUE(results[0].evaluated);
    EXPECT_EQ(results[0].node, editor::kEvaluatedNode);
    EXPECT_FALSE(results[1].evaluated);
    for (const editor::RenderResult& r : results) {
        EXPECT_EQ(r.ticket, ticket);
        ASSERT_TRUE(r.ok) << r.error;
        ASSERT_EQ(r.rgba.size(), 64u * 64u * 4u);
    }
    const unsigned char* evaluated = &results[0].rgba[(32u * 64u + 32u) * 4u];
    const unsigned char* compiled = &results[1].rgba[(32u * 64u + 32u) * 4u];
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(evaluated[c], compiled[c], 1) << "channel " << c << " at the centre";

    // The same shader again (an undo back to it) is compiled already: no evaluation.
    job.settings.width = job.settings.height = 48;
    worker->post(job);
    ASSERT_TRUE(waitIdle(*worker));
    const std::vector<editor::RenderResult> again = worker->take(editor::RenderKind::Preview);
    ASSERT_EQ(again.size(), 1u);
    EXPECT_FALSE(again[0].evaluated);
}

// While nothing is asked for, the worker builds each node type's evaluator pass as the palette adds
// it. A graph of warmed types, linked as no graph was before, is then evaluated without building a
// program: of the programs the preview's renderer holds afterwards, only the compiled one is new.
TEST_F(RenderWorkerTest, WarmedNodeTypesAreEvaluatedWithoutANewProgram) {
    std::unique_ptr<editor::RenderWorker> worker = makeWorker();
    auto parsed = [](const std::string& nodes) {
        graph::LoadResult r = graph::parseGraph(R"({"format": "shadegraph", "version": 2, "name": "w", "nodes": [)" + nodes + "]}");
        EXPECT_TRUE(r.ok());
        return r.graph;
    };
    auto evaluatedJob = [&](const graph::Graph& g) {
        editor::RenderJob job = previewJob(g);
        const codegen::PassPlanResult planned = codegen::planPasses(g, graph::NodeRegistry::builtin());
        EXPECT_TRUE(planned.ok()) << planned.fallback;
        job.evaluation = std::make_shared<const codegen::PassPlan>(planned.plan);
        return job;
    };
    // "texture" cannot be drawn without a file: counted as done, not drawn.
    const std::vector<std::string> types = {"checker", "fresnel", "blinn_phong", "add", "bump", "texture"};
    worker->warm(types);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (worker->warmed() < types.size() && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_EQ(worker->warmed(), types.size());
    // A first graph: previewPrograms() is brought up to date after a job (without what warming built).
    worker->post(evaluatedJob(parsed(R"({"id": "out", "type": "output"})")));
    ASSERT_TRUE(waitIdle(*worker));
    worker->take(editor::RenderKind::Preview);
    const size_t before = worker->previewPrograms();
    auto waitForOwnPrograms = [&](size_t count) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
        while (worker->ownProgramsBuilt() < count && std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        std::this_thread::sleep_for(std::chrono::milliseconds(200));  // and no more come
        return worker->ownProgramsBuilt();
    };
    ASSERT_EQ(waitForOwnPrograms(1), 1u) << "the output's own program, built while nothing was pending";

    // add's type parameter is a vec3 here (a colour linked in): warmed too.
    auto linked = [&](const std::string& fresnelMuted) {
        return parsed(R"({"id": "c", "type": "checker", "inputs": {"scale": 3}},
        {"id": "f", "type": "fresnel", )" + fresnelMuted + R"("inputs": {"f0": 0.2}},
        {"id": "a", "type": "add", "inputs": {"a": {"link": "c.color"}, "b": 0.1}},
        {"id": "s", "type": "blinn_phong", "inputs": {"kd": {"link": "a.value"}, "ks": {"link": "f.value"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "s.color"}, "alpha": {"link": "f.value"}}})");
    };
    worker->post(evaluatedJob(linked("")));
    ASSERT_TRUE(waitIdle(*worker));
    const std::vector<editor::RenderResult> results = worker->take(editor::RenderKind::Preview);
    ASSERT_EQ(results.size(), 2u);
    EXPECT_TRUE(results[0].evaluated);
    EXPECT_TRUE(results[0].ok) << results[0].error;
    EXPECT_EQ(worker->previewPrograms(), before + 1) << "the compiled program alone: every pass was warm";

    // Then, with nothing pending, each pass's own program (the kind of these links, faster to draw).
    EXPECT_EQ(waitForOwnPrograms(6), 6u) << "checker's, fresnel's, add's, blinn_phong's and the linked output's";

    // A muted fresnel passes its f0 on: a float's choice, warmed with fresnel muted.
    const size_t beforeMute = worker->previewPrograms();
    worker->post(evaluatedJob(linked(R"("mute": true, )")));
    ASSERT_TRUE(waitIdle(*worker));
    const std::vector<editor::RenderResult> muted = worker->take(editor::RenderKind::Preview);
    ASSERT_EQ(muted.size(), 2u);
    EXPECT_TRUE(muted[0].evaluated && muted[0].ok) << muted[0].error;
    EXPECT_EQ(worker->previewPrograms(), beforeMute + 1) << "the compiled program alone";
    EXPECT_EQ(waitForOwnPrograms(6), 6u) << "a muted node's pass is its own program already";

    // A height linked into bump: its sample coordinates' passes were warmed with bump's height
    // linked, fresnel's pass at those coordinates is the one at the main coordinate.
    const size_t beforeBump = worker->previewPrograms();
    worker->post(evaluatedJob(parsed(R"({"id": "f", "type": "fresnel"},
        {"id": "b", "type": "bump", "inputs": {"height": {"link": "f.value"}, "strength": 0.2}},
        {"id": "s", "type": "blinn_phong", "inputs": {"normal": {"link": "b.normal"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "s.color"}}})")));
    ASSERT_TRUE(waitIdle(*worker));
    const std::vector<editor::RenderResult> bumped = worker->take(editor::RenderKind::Preview);
    ASSERT_EQ(bumped.size(), 2u);
    EXPECT_TRUE(bumped[0].evaluated && bumped[0].ok) << bumped[0].error;
    EXPECT_EQ(worker->previewPrograms(), beforeBump + 1) << "the compiled program alone";

    // A constant typed into an input that defaults to the context (blinn_phong's normal), and into
    // checker's texture coordinate: read through a uniform bit, no new kind of pass.
    const size_t beforeTyped = worker->previewPrograms();
    worker->post(evaluatedJob(parsed(R"({"id": "c", "type": "checker", "inputs": {"uv": [0.2, 0.4]}},
        {"id": "s", "type": "blinn_phong", "inputs": {"kd": {"link": "c.color"}, "normal": [0.0, 0.6, 0.8]}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "s.color"}}})")));
    ASSERT_TRUE(waitIdle(*worker));
    const std::vector<editor::RenderResult> typed = worker->take(editor::RenderKind::Preview);
    ASSERT_EQ(typed.size(), 2u);
    EXPECT_TRUE(typed[0].evaluated && typed[0].ok) << typed[0].error;
    EXPECT_EQ(worker->previewPrograms(), beforeTyped + 1) << "the compiled program alone";
}

// A texture sampled in a way the built program has not drawn it yet (another filter): llvmpipe
// builds a variant of the whole compiled program for it, so the evaluator's picture comes first,
// as for a new shader. Sampled that way again, the compiled program draws at once.
TEST_F(RenderWorkerTest, ATextureSettingEditIsEvaluatedFirstOncePerSamplerState) {
    std::unique_ptr<editor::RenderWorker> worker = makeWorker();
    const std::string file = (testing_support::examplesDir() / "textures" / "diffuse.png").string();
    auto textured = [&](const std::string& minFilter) {
        graph::LoadResult r = graph::parseGraph(R"({"format": "shadegraph", "version": 1, "name": "t", "nodes": [
            {"id": "tex", "type": "texture",
             "settings": {"file": ")" + file + R"(", "min_filter": ")" + minFilter + R"("}},
            {"id": "s", "type": "blinn_phong", "inputs": {"kd": {"link": "tex.color"}}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "s.color"}}}]})");
        EXPECT_TRUE(r.ok());
        editor::RenderJob job = previewJob(r.graph);
        const codegen::PassPlanResult planned = codegen::planPasses(r.graph, graph::NodeRegistry::builtin());
        EXPECT_TRUE(planned.ok()) << planned.fallback;
        job.evaluation = std::make_shared<const codegen::PassPlan>(planned.plan);
        return job;
    };
    auto drawn = [&](const editor::RenderJob& job) {
        worker->post(job);
        EXPECT_TRUE(waitIdle(*worker));
        std::vector<bool> evaluated;
        for (const editor::RenderResult& r : worker->take(editor::RenderKind::Preview)) {
            EXPECT_TRUE(r.ok) << r.error;
            evaluated.push_back(r.evaluated);
        }
        return evaluated;
    };
    const editor::RenderJob mipmapped = textured("linear_mipmap_linear"), nearest = textured("nearest");
    ASSERT_EQ(nearest.program.fragmentSource, mipmapped.program.fragmentSource) << "a filter is not in the source";
    const std::vector<bool> evaluatedThenCompiled = {true, false}, compiled = {false};
    EXPECT_EQ(drawn(mipmapped), evaluatedThenCompiled) << "a new shader";
    const size_t programs = worker->previewPrograms();
    EXPECT_EQ(drawn(nearest), evaluatedThenCompiled) << "the same shader, the texture filtered another way";
    EXPECT_EQ(worker->previewPrograms(), programs) << "no program was built for it";
    EXPECT_EQ(drawn(nearest), compiled) << "drawn that way before";
    EXPECT_EQ(drawn(mipmapped), compiled);
}

// The thumbnails waiting for the preview's program come from the evaluator before its compile:
// every one of them with the evaluated preview, none left for the compiled program.
TEST_F(RenderWorkerTest, ThumbnailsWaitingForANewProgramAreEvaluated) {
    std::unique_ptr<editor::RenderWorker> worker = makeWorker();
    const graph::Graph g = editor::starterGraph();
    codegen::Options options;
    options.roots = editor::thumbnailRoots(g, graph::NodeRegistry::builtin());
    editor::LiveProgram live;
    live.update(g, graph::NodeRegistry::builtin(), options);
    ASSERT_TRUE(live.ok());
    std::vector<std::string> shown;
    for (const graph::Link& root : options.roots) shown.push_back(root.node);
    const codegen::PassPlanResult planned = codegen::planPasses(g, graph::NodeRegistry::builtin(), shown);
    ASSERT_TRUE(planned.ok()) << planned.fallback;
    const auto evaluation = std::make_shared<const codegen::PassPlan>(planned.plan);

    editor::RenderJob batch;
    batch.kind = editor::RenderKind::Thumbnail;
    batch.preview = g.preview;
    batch.settings.width = batch.settings.height = 32;
    batch.settings.samples = editor::kPreviewSamples;
    batch.settings.detail = render::MeshDetail::Thumbnail;
    batch.sharedProgram = true;
    batch.programs.push_back(live.program());
    batch.evaluation = evaluation;
    for (size_t k = 0; k < shown.size(); ++k) batch.thumbnails.push_back({shown[k], "key " + shown[k], 0, static_cast<int>(k)});
    editor::RenderJob preview = previewJob(g);
    preview.program = live.program();
    preview.evaluation = evaluation;
    const unsigned long long batchTicket = worker->post(std::move(batch));
    worker->post(std::move(preview));
    ASSERT_TRUE(waitIdle(*worker));
    const std::vector<editor::RenderResult> thumbnails = worker->take(editor::RenderKind::Thumbnail);
    ASSERT_EQ(thumbnails.size(), shown.size()) << "one per node";
    for (const editor::RenderResult& r : thumbnails) {
        EXPECT_EQ(r.ticket, batchTicket);
        ASSERT_TRUE(r.ok) << r.error;
        EXPECT_EQ(r.width, 32);
        EXPECT_EQ(r.key, "key " + r.node);
    }
    // Drawn once each, by the evaluator: the compiled program drew only the preview.
    EXPECT_EQ(worker->rendered(), shown.size() + 2) << "the thumbnails, the evaluated and the compiled preview";
    EXPECT_EQ(worker->take(editor::RenderKind::Preview).size(), 2u) << "the evaluated and the compiled preview";
}

TEST_F(RenderWorkerTest, ACompileErrorComesBackWithItsNode) {
    std::unique_ptr<editor::RenderWorker> worker = makeWorker();
    graph::Graph g = editor::starterGraph();
    graph::Node custom;
    custom.id = "broken";
    custom.type = "custom";
    custom.setSetting("code",
                      graph::Json("void broken(vec3 a, out vec3 result) {\n    result = a;\n    result += undefined_thing;\n}\n"));
    custom.setInput("a", graph::Link{"base", "color"});
    g.nodes.push_back(custom);
    graph::connect("broken", "result", "shade", "kd")->apply(g);
    // As the editor posts it, with the live evaluator's passes: the broken node's pass does not
    // build either, so no picture comes from them, and the compiled program's error follows.
    editor::RenderJob job = previewJob(g);
    const codegen::PassPlanResult planned = codegen::planPasses(g, graph::NodeRegistry::builtin());
    ASSERT_TRUE(planned.ok()) << "the code generator does not compile GLSL: " << planned.fallback;
    job.evaluation = std::make_shared<const codegen::PassPlan>(planned.plan);
    worker->post(job);
    ASSERT_TRUE(waitIdle(*worker));
    const std::vector<editor::RenderResult> results = worker->take(editor::RenderKind::Preview);
    ASSERT_EQ(results.size(), 2u);
    for (const editor::RenderResult& r : results) {
        EXPECT_FALSE(r.ok);
        EXPECT_TRUE(r.rgba.empty());
    }
    EXPECT_TRUE(results[0].evaluated);
    EXPECT_NE(results[0].error.find("node \"broken\""), std::string::npos) << results[0].error;
    const editor::RenderResult& compiled = results.back();
    EXPECT_FALSE(compiled.evaluated);
    ASSERT_FALSE(compiled.compileError.messages.empty()) << compiled.error;
    EXPECT_EQ(compiled.compileError.messages[0].node, "broken") << compiled.compileError.messages[0].text;
}

TEST_F(RenderWorkerTest, AnExportIsWrittenOnTheWorker) {
    std::unique_ptr<editor::RenderWorker> worker = makeWorker();
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / ("shadegraph_export_" + std::to_string(::getpid()) + ".png");
    editor::RenderJob job = previewJob(editor::starterGraph());
    job.kind = editor::RenderKind::Export;
    job.exportPath = file.string();
    worker->post(std::move(job));
    ASSERT_TRUE(waitIdle(*worker));
    std::vector<editor::RenderResult> results = worker->take(editor::RenderKind::Export);
    ASSERT_EQ(results.size(), 1u);
    EXPECT_TRUE(results[0].ok) << results[0].error;
    EXPECT_EQ(results[0].exportPath, file.string());
    EXPECT_GT(std::filesystem::file_size(file), 100u);
    std::filesystem::remove(file);
}

TEST_F(RenderWorkerTest, WithoutAContextEveryJobSaysWhy) {
    editor::RenderWorker worker([](bool enter, std::string* error) {
        if (enter && error) *error = "no display here";
        return !enter;
    });
    worker.post(previewJob(editor::starterGraph()));
    ASSERT_TRUE(waitIdle(worker));
    std::vector<editor::RenderResult> results = worker.take(editor::RenderKind::Preview);
    ASSERT_EQ(results.size(), 1u);
    EXPECT_FALSE(results[0].ok);
    EXPECT_NE(results[0].error.find("no display here"), std::string::npos) << results[0].error;
}

TEST_F(RenderWorkerTest, ABatchGivesEachThumbnailWithItsNodeAndKey) {
    std::unique_ptr<editor::RenderWorker> worker = makeWorker();
    const size_t count = 20;  // two atlases
    const unsigned long long ticket = worker->post(thumbnailBatch(count, "n"));
    ASSERT_TRUE(waitIdle(*worker));
    std::vector<editor::RenderResult> results = worker->take(editor::RenderKind::Thumbnail);
    ASSERT_EQ(results.size(), count);
    std::map<std::string, const editor::RenderResult*> byNode;
    for (const editor::RenderResult& r : results) {
        EXPECT_TRUE(r.ok) << r.node << ": " << r.error;
        EXPECT_EQ(r.ticket, ticket);
        EXPECT_EQ(r.width, 32);
        EXPECT_EQ(r.rgba.size(), 32u * 32u * 4u);
        byNode[r.node] = &r;
    }
    ASSERT_EQ(byNode.size(), count);
    EXPECT_EQ(byNode["n7"]->key, "key 7");
    const size_t roots = editor::thumbnailRoots(editor::starterGraph(), graph::NodeRegistry::builtin()).size();
    ASSERT_GE(roots, 2u);
    EXPECT_EQ(byNode["n0"]->rgba, byNode["n" + std::to_string(roots)]->rgba) << "the same root, the same picture";
    EXPECT_NE(byNode["n0"]->rgba, byNode["n1"]->rgba) << "another root, another picture";
}

// Stale work is dropped: a newer batch replaces what is left of the one in hand.
TEST_F(RenderWorkerTest, ANewerBatchDropsTheRestOfTheOneInHand) {
    std::unique_ptr<editor::RenderWorker> worker = makeWorker();
    worker->post(thumbnailBatch(800, "old"));
    worker->post(thumbnailBatch(3, "new"));
    ASSERT_TRUE(waitIdle(*worker));
    size_t old = 0, fresh = 0;
    for (const editor::RenderResult& r : worker->take(editor::RenderKind::Thumbnail)) (r.node.rfind("old", 0) == 0 ? old : fresh) += 1;
    EXPECT_EQ(fresh, 3u);
    EXPECT_LE(old, 16u) << "at most the atlas in hand when the newer batch came";
}

// A preview posted while a batch is drawn waits for one atlas at most, not for the batch.
TEST_F(RenderWorkerTest, APreviewGoesBeforeTheRestOfABatch) {
    std::unique_ptr<editor::RenderWorker> worker = makeWorker();
    const size_t count = 800;  // 50 atlases
    worker->post(thumbnailBatch(count, "n"));
    size_t thumbnails = firstThumbnails(*worker);
    ASSERT_GT(thumbnails, 0u) << "the batch has begun";
    worker->post(previewJob(editor::starterGraph()));
    bool preview = false;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!preview && std::chrono::steady_clock::now() < deadline) {
        preview = !worker->take(editor::RenderKind::Preview).empty();
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ASSERT_TRUE(preview);
    thumbnails += worker->take(editor::RenderKind::Thumbnail).size();
    EXPECT_LT(thumbnails, count / 2) << "the preview came while the batch was far from done";
    ASSERT_TRUE(waitIdle(*worker));
    thumbnails += worker->take(editor::RenderKind::Thumbnail).size();
    EXPECT_EQ(thumbnails, count) << "and the batch resumed after it";
}

// A cancelled batch (a document closed) stops at its next atlas, even the one in hand.
TEST_F(RenderWorkerTest, CancellingABatchStopsTheOneInHand) {
    std::unique_ptr<editor::RenderWorker> worker = makeWorker();
    const size_t count = 800;
    worker->post(thumbnailBatch(count, "n"));
    size_t thumbnails = firstThumbnails(*worker);
    ASSERT_GT(thumbnails, 0u) << "the batch has begun";
    worker->cancel(editor::RenderKind::Thumbnail);
    ASSERT_TRUE(waitIdle(*worker));
    thumbnails += worker->take(editor::RenderKind::Thumbnail).size();
    EXPECT_LT(thumbnails, count / 2) << "the rest of the batch was dropped";
}

TEST_F(RenderWorkerTest, ShutsDownWithWorkPending) {
    std::unique_ptr<editor::RenderWorker> worker = makeWorker();
    editor::RenderJob job = previewJob(editor::starterGraph());
    job.kind = editor::RenderKind::Thumbnail;
    job.programs.push_back(job.program);
    for (int i = 0; i < 20; ++i) job.thumbnails.push_back({"n" + std::to_string(i), "key", 0, 0});
    worker->post(std::move(job));
    const auto start = std::chrono::steady_clock::now();
    worker.reset();  // finishes at most the job in hand
    EXPECT_TRUE(m_released) << "the worker releases its context on its thread before it ends";
    EXPECT_FALSE(m_context);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
}

}  // namespace
