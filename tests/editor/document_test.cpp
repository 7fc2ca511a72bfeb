// Document state (dirty marker, save, reopen), recent files and crash recovery.
#include <filesystem>
#include <csignal>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "editor/crash_recovery.h"
#include "editor/document.h"
#include "editor/recent_files.h"
#include "editor/recovery.h"
#include "editor/starter_graph.h"
#include "graph/json_io.h"

namespace {

namespace fs = std::filesystem;

class DocumentTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("shadegraph_document_test_" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

TEST_F(DocumentTest, DirtyUntilSavedAndTitleShowsIt) {
    editor::Document doc(editor::starterGraph());
    EXPECT_FALSE(doc.dirty());
    EXPECT_EQ(doc.title(), "untitled - shadegraph");
    doc.execute(graph::moveNodes({"base"}, {10, 0}));
    EXPECT_TRUE(doc.dirty());
    EXPECT_EQ(doc.title(), "*untitled - shadegraph");
    std::string error;
    EXPECT_FALSE(doc.save(&error)) << "no path yet";
    ASSERT_TRUE(doc.saveAs(dir / "a.json", &error)) << error;
    EXPECT_FALSE(doc.dirty());
    EXPECT_EQ(doc.title(), "a.json - shadegraph");

    editor::Document reopened(editor::starterGraph());
    ASSERT_TRUE(reopened.open(dir / "a.json", &error)) << error;
    EXPECT_EQ(graph::serializeGraph(reopened.graph()), graph::serializeGraph(doc.graph()));
    EXPECT_EQ(reopened.graph().find("base")->pos[0], 10.0);
}

TEST_F(DocumentTest, OpenFailureKeepsTheDocument) {
    editor::Document doc(editor::starterGraph());
    std::ofstream(dir / "bad.json") << "{ not json";
    std::string error;
    EXPECT_FALSE(doc.open(dir / "bad.json", &error));
    EXPECT_FALSE(error.empty());
    EXPECT_EQ(doc.graph().nodes.size(), 3u);
}

TEST_F(DocumentTest, SaveAsElsewhereRebasesTexturePaths) {
    editor::Document doc(editor::starterGraph());
    std::string error;
    fs::create_directories(dir / "a" / "tex");
    ASSERT_TRUE(doc.saveAs(dir / "a" / "g.json", &error)) << error;
    graph::Node tex;
    tex.id = "tex";
    tex.type = "texture";
    tex.setSetting("file", graph::Json("tex/brick.png"));
    doc.execute(graph::addNode(tex));
    fs::create_directories(dir / "b");
    ASSERT_TRUE(doc.saveAs(dir / "b" / "g.json", &error)) << error;
    EXPECT_EQ(doc.graph().find("tex")->setting("file")->get<std::string>(), "../a/tex/brick.png");
}

TEST_F(DocumentTest, SaveAsElsewhereRebasesThePreviewsMeshAndEnvironmentFiles) {
    editor::Document doc(editor::starterGraph());
    std::string error;
    fs::create_directories(dir / "a");
    ASSERT_TRUE(doc.saveAs(dir / "a" / "g.json", &error)) << error;
    graph::Preview preview = doc.graph().preview;
    preview.mesh = "models/pot.obj";
    preview.environment.enabled = true;
    preview.environment.file = "skies/noon.exr";
    doc.execute(graph::setPreview(preview));
    fs::create_directories(dir / "b");
    ASSERT_TRUE(doc.saveAs(dir / "b" / "g.json", &error)) << error;
    EXPECT_EQ(doc.graph().preview.mesh, "../a/models/pot.obj");
    EXPECT_EQ(doc.graph().preview.environment.file, "../a/skies/noon.exr");
    preview = doc.graph().preview;
    preview.mesh = "torus";
    doc.execute(graph::setPreview(preview));
    ASSERT_TRUE(doc.saveAs(dir / "a" / "g2.json", &error)) << error;
    EXPECT_EQ(doc.graph().preview.mesh, "torus") << "a built-in mesh is no file";
}

TEST_F(DocumentTest, RecentFilesMostRecentFirstWithoutDuplicates) {
    {
        editor::RecentFiles recent(dir);
        recent.add(dir / "one.json");
        recent.add(dir / "two.json");
        recent.add(dir / "one.json");
    }
    editor::RecentFiles again(dir);
    ASSERT_EQ(again.files().size(), 2u);
    EXPECT_EQ(fs::path(again.files()[0]).filename(), "one.json");
}

TEST_F(DocumentTest, RecoveryWritesAfterDirtyTimeAndRestores) {
    editor::Document doc(editor::starterGraph());
    ASSERT_TRUE(doc.saveAs(dir / "g.json", nullptr));
    editor::Recovery recovery(dir / "config", 30.0);
    recovery.tick(doc, 100.0);
    EXPECT_FALSE(recovery.pending()) << "a clean document is not autosaved";
    doc.execute(graph::moveNodes({"out"}, {5, 5}));
    recovery.tick(doc, 20.0);
    EXPECT_FALSE(recovery.pending());
    recovery.tick(doc, 11.0);
    std::optional<editor::RecoveredGraph> found = recovery.pending();
    ASSERT_TRUE(found);
    EXPECT_EQ(found->originalPath, doc.path());
    EXPECT_EQ(graph::serializeGraph(found->graph), graph::serializeGraph(doc.graph()));

    editor::Document restored(editor::starterGraph());
    restored.adoptUnsaved(std::move(found->graph), found->originalPath);
    EXPECT_TRUE(restored.dirty());
    recovery.discard();
    EXPECT_FALSE(recovery.pending());
}

// Autosave used to fail silently when its disk was full. Now the fallback folder takes the file
// (and the next start finds it there), and when neither can, error() says so for the editor to show.
TEST_F(DocumentTest, AutosaveThatCannotWriteFallsBackAndSaysSoWhenNothingWorks) {
    editor::Document doc(editor::starterGraph());
    ASSERT_TRUE(doc.saveAs(dir / "g.json", nullptr));
    doc.execute(graph::moveNodes({"out"}, {5, 5}));
    { std::ofstream(dir / "not_a_folder") << "a file where the config folder should be"; }
    const fs::path brokenConfig = dir / "not_a_folder" / "config";

    editor::Recovery withFallback(brokenConfig, 30.0, dir / "fallback");
    withFallback.tick(doc, 31.0);
    EXPECT_EQ(withFallback.error(), "");
    EXPECT_TRUE(fs::exists(dir / "fallback" / "recovery.json"));
    std::optional<editor::RecoveredGraph> found = editor::Recovery(brokenConfig, 30.0, dir / "fallback").pending();
    ASSERT_TRUE(found) << "the next start must find the fallback";
    EXPECT_EQ(graph::serializeGraph(found->graph), graph::serializeGraph(doc.graph()));

    editor::Recovery nowhere(brokenConfig, 30.0, dir / "not_a_folder" / "fallback");
    nowhere.tick(doc, 31.0);
    EXPECT_NE(nowhere.error().find("not_a_folder"), std::string::npos) << nowhere.error();
    // Tried again within seconds, not after another full interval.
    fs::remove(dir / "not_a_folder");
    nowhere.tick(doc, 6.0);
    EXPECT_EQ(nowhere.error(), "");
    EXPECT_TRUE(nowhere.pending());
    nowhere.discard();
    EXPECT_FALSE(nowhere.pending());
}

// A graph opened through a symbolic link is saved into the link's target; the link stays.
TEST_F(DocumentTest, SavingThroughASymbolicLinkWritesItsTarget) {
    editor::Document doc(editor::starterGraph());
    ASSERT_TRUE(doc.saveAs(dir / "real.json", nullptr));
    fs::create_symlink("real.json", dir / "link.json");
    std::string error;
    ASSERT_TRUE(doc.open(dir / "link.json", &error)) << error;
    doc.execute(graph::moveNodes({"out"}, {5, 5}));
    ASSERT_TRUE(doc.save(&error)) << error;
    EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
    EXPECT_EQ(graph::loadGraphFile(dir / "real.json").graph.find("out")->pos,
              doc.graph().find("out")->pos);
}

// Unsaved work died with the process when the editor crashed between two autosaves. A fatal
// signal or an uncaught exception now writes the text prepared in advance; the next start finds it.
TEST_F(DocumentTest, ACrashWritesTheRecoveryFileFromTheTextPreparedInAdvance) {
    for (const char* how : {"segfault", "uncaught exception", "abort"}) {
        const fs::path config = dir / how;
        editor::Document doc(editor::starterGraph());
        ASSERT_TRUE(doc.saveAs(dir / "g.json", nullptr));
        doc.execute(graph::moveNodes({"out"}, {7, 7}));
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            editor::installCrashRecovery(config / "recovery.json");
            editor::prepareCrashRecovery(doc, 10.0);
            if (std::string(how) == "segfault") std::raise(SIGSEGV);
            if (std::string(how) == "abort") std::abort();
            std::thread([] { throw std::runtime_error("nobody catches this"); }).join();
            ::_exit(0);
        }
        int status = 0;
        ::waitpid(child, &status, 0);
        EXPECT_TRUE(WIFSIGNALED(status)) << how << ": the process still dies of it";
        std::optional<editor::RecoveredGraph> found = editor::Recovery(config, 30.0, dir / "unused").pending();
        ASSERT_TRUE(found) << how << ": nothing to recover";
        EXPECT_EQ(found->originalPath, doc.path());
        EXPECT_EQ(graph::serializeGraph(found->graph), graph::serializeGraph(doc.graph()));
    }
    // A clean document leaves nothing for a crash to write.
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        editor::Document clean(editor::starterGraph());
        editor::installCrashRecovery(dir / "clean" / "recovery.json");
        editor::prepareCrashRecovery(clean, 10.0);
        std::raise(SIGSEGV);
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_FALSE(fs::exists(dir / "clean" / "recovery.json"));
}

}  // namespace
