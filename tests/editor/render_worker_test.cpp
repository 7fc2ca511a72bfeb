// The render worker on a headless EGL context of its own thread: renders, coalescing, compile
// errors with their nodes, exports, a missing context, and shutting down with work pending.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>

#include <unistd.h>

#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "editor/live_program.h"
#include "editor/render_worker.h"
#include "editor/starter_graph.h"
#include "graph/commands.h"
#include "render/egl_context.h"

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
    worker->post(previewJob(g));
    ASSERT_TRUE(waitIdle(*worker));
    std::vector<editor::RenderResult> results = worker->take(editor::RenderKind::Preview);
    ASSERT_EQ(results.size(), 1u);
    EXPECT_FALSE(results[0].ok);
    EXPECT_TRUE(results[0].rgba.empty());
    ASSERT_FALSE(results[0].compileError.messages.empty()) << results[0].error;
    EXPECT_EQ(results[0].compileError.messages[0].node, "broken") << results[0].compileError.messages[0].text;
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

TEST_F(RenderWorkerTest, ShutsDownWithWorkPending) {
    std::unique_ptr<editor::RenderWorker> worker = makeWorker();
    graph::Graph g = editor::starterGraph();
    for (int i = 0; i < 20; ++i) {
        editor::RenderJob job = previewJob(g);
        job.kind = editor::RenderKind::Thumbnail;
        job.node = "n" + std::to_string(i);
        worker->post(std::move(job));
    }
    const auto start = std::chrono::steady_clock::now();
    worker.reset();  // finishes at most the job in hand
    EXPECT_TRUE(m_released) << "the worker releases its context on its thread before it ends";
    EXPECT_FALSE(m_context);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
}

}  // namespace
