// The editor in a real GLFW window (under Xvfb), driven through ImGui's input like a user: add a
// node from the search popup, link it by dragging, edit a parameter, undo, redo, save, reopen,
// and check that the preview shows a shaded mesh in a screenshot. Then the same through the X
// server with xdotool, and frame times while a new shader compiles on the render worker.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "editor/node_layout.h"
#include "editor/preferences.h"
#include "editor/recovery.h"
#include "editor/screenshot.h"
#include "editor/starter_graph.h"
#include "graph/commands.h"
#include "graph/json_io.h"
#include "graph/library.h"
#include "window_driver.h"

namespace {

namespace fs = std::filesystem;
using editor_test::WindowDriver;

std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

const graph::Link* linkOf(const graph::Graph& g, const std::string& node, const std::string& input) {
    const graph::Node* n = g.find(node);
    const graph::InputValue* v = n ? n->input(input) : nullptr;
    return v ? graph::asLink(*v) : nullptr;
}

double constantOf(const graph::Graph& g, const std::string& node, const std::string& input) {
    const graph::Node* n = g.find(node);
    const graph::InputValue* v = n ? n->input(input) : nullptr;
    const graph::Value* c = v ? graph::asConstant(*v) : nullptr;
    return c ? c->v[0] : -1.0;
}

ImVec2 centre(const std::string& probeName) {
    std::optional<editor::probe::Rect> rect = editor::probe::find(probeName);
    EXPECT_TRUE(rect) << "nothing named " << probeName << " was drawn";
    return rect ? rect->center() : ImVec2(0, 0);
}

// The RGB bytes of `shot` in the rectangle [x0, x1) x [y0, y1) (screen pixels, rows top-down).
std::vector<unsigned char> rgbIn(const editor::Screenshot& shot, int x0, int y0, int x1, int y1) {
    std::vector<unsigned char> rgb;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            for (int k = 0; k < 3; ++k)
                rgb.push_back(shot.rgba[(static_cast<size_t>(y) * static_cast<size_t>(shot.width) + static_cast<size_t>(x)) * 4 + static_cast<size_t>(k)]);
    return rgb;
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

// Real X input: xdotool sends events through the X server (XTEST) as a keyboard and a mouse
// would, while the editor runs frames from its own event loop (no synthetic input).
class RealInput {
public:
    RealInput(editor::App& app, const editor::Window& window) : m_app(app) { window.position(&m_x, &m_y); }

    static bool available() { return std::system("command -v xdotool > /dev/null 2>&1") == 0; }

    // Runs `xdotool args...`, drawing frames until it exits, then `after` frames more.
    bool run(const std::vector<std::string>& args, int after = 3) { return runProgram("xdotool", args, after); }
    // Drops `files` at window position `p` through the X server (tests/editor/xdnd_drop.cpp).
    bool drop(ImVec2 p, const std::vector<std::string>& files) {
        return runProgram(XDND_DROP,
                          std::vector<std::string>{std::to_string(m_x + static_cast<int>(p.x)), std::to_string(m_y + static_cast<int>(p.y))} + files);
    }
    bool runProgram(const std::string& program, const std::vector<std::string>& args, int after = 3) {
        std::vector<std::string> all{program};
        all.insert(all.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (std::string& a : all) argv.push_back(a.data());
        argv.push_back(nullptr);
        pid_t pid = 0;
        if (posix_spawnp(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return false;
        int status = 0;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (waitpid(pid, &status, WNOHANG) == 0) {
            if (std::chrono::steady_clock::now() > deadline) kill(pid, SIGKILL);
            m_app.frame();
        }
        for (int i = 0; i < after; ++i) m_app.frame();
        return WIFEXITED(status) && WEXITSTATUS(status) == 0;
    }
    // xdotool's arguments for moving the pointer to a window position.
    std::vector<std::string> moveTo(ImVec2 p) const {
        return {"mousemove", std::to_string(m_x + static_cast<int>(p.x)), std::to_string(m_y + static_cast<int>(p.y))};
    }
    bool settle() {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
        m_app.frame();
        while (m_app.rendering() && std::chrono::steady_clock::now() < deadline) m_app.frame();
        m_app.frame();
        return !m_app.rendering();
    }
    // The real loop until `done()` holds (what settle() does not wait for: the clock's thumbnails).
    bool framesUntil(const std::function<bool()>& done, double seconds = 20.0) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (!done() && std::chrono::steady_clock::now() < deadline) m_app.frame();
        return done();
    }

private:
    editor::App& m_app;
    int m_x = 0, m_y = 0;
};

class EditorWindow : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() / ("shadegraph_editor_test_" + std::to_string(::getpid()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir / "config");
        m_file = m_dir / "graph.json";
        std::string error;
        ASSERT_TRUE(graph::saveGraphFile(editor::starterGraph(), m_file, &error)) << error;
        m_window = editor::Window::create(1600, 1000, &error);
        ASSERT_TRUE(m_window) << error;
        m_window->setVsync(false);
    }
    void TearDown() override {
        m_window.reset();
        fs::remove_all(m_dir);
    }
    editor::AppOptions options() const {
        editor::AppOptions o;
        o.file = m_file.string();
        o.configDir = m_dir / "config";
        return o;
    }

    fs::path m_dir, m_file;
    std::unique_ptr<editor::Window> m_window;
};

TEST_F(EditorWindow, BuildEditUndoSaveReopen) {
    editor::App app(*m_window, options());
    WindowDriver ui(app);
    ui.frames(5);
    const graph::Graph& g = app.document().graph();
    ASSERT_EQ(g.nodes.size(), 3u);
    EXPECT_EQ(app.document().title(), "graph.json - shadegraph");

    // Add a checker from the Shift+A search at an empty spot of the canvas.
    const editor::probe::Rect canvas = *editor::probe::find("canvas");
    const ImVec2 emptySpot(canvas.min.x + 120, canvas.max.y - 160);
    ui.moveTo(emptySpot);
    ui.key(GLFW_KEY_A, {GLFW_KEY_LEFT_SHIFT});
    ui.frames(2);
    ui.type("checker");
    ui.key(GLFW_KEY_ENTER);
    ASSERT_TRUE(g.find("checker")) << "the search popup did not place a checker";
    ui.key(GLFW_KEY_ENTER);  // the new node is grabbed (as in Blender): Enter puts it down where it is
    EXPECT_EQ(g.nodes.size(), 4u);
    EXPECT_EQ(app.document().title(), "*graph.json - shadegraph");

    // Link checker.color into shade.kd by dragging from pin to pin.
    std::optional<ImVec2> from = app.canvas().pinScreenPos(app.canvasContext(), "checker", "color", true);
    std::optional<ImVec2> to = app.canvas().pinScreenPos(app.canvasContext(), "shade", "kd", false);
    ASSERT_TRUE(from && to);
    ui.drag(*from, *to);
    const graph::Link* kd = linkOf(g, "shade", "kd");
    ASSERT_TRUE(kd);
    EXPECT_EQ(kd->node, "checker");
    EXPECT_EQ(kd->output, "color");

    // Select the shader node and drag its shininess slider: one drag is one undo step.
    ui.click(*app.canvas().headerScreenPos(app.canvasContext(), "shade"));
    ASSERT_EQ(app.canvas().selection().count("shade"), 1u);
    ASSERT_TRUE(ui.settle());
    const size_t programsBefore = app.preview().compiledPrograms();
    const ImVec2 slider = centre("inspector/shininess");
    ui.drag(slider, ImVec2(slider.x + 60, slider.y), 10);
    const double dragged = constantOf(g, "shade", "shininess");
    EXPECT_GT(dragged, 40.0);
    EXPECT_TRUE(app.preview().draft()) << "during a drag the preview should render drafts";
    ASSERT_TRUE(ui.settle());
    EXPECT_FALSE(app.preview().draft()) << "once the drag is over the full picture should follow";
    EXPECT_EQ(app.preview().lastChange(), editor::LiveProgram::Change::Uniforms);
    EXPECT_EQ(app.preview().compiledPrograms(), programsBefore) << "a parameter edit must not recompile";
    ui.key(GLFW_KEY_Z, {GLFW_KEY_LEFT_CONTROL});
    EXPECT_DOUBLE_EQ(constantOf(g, "shade", "shininess"), 40.0) << "the whole drag should undo in one step";
    ui.key(GLFW_KEY_Z, {GLFW_KEY_LEFT_CONTROL, GLFW_KEY_LEFT_SHIFT});
    EXPECT_DOUBLE_EQ(constantOf(g, "shade", "shininess"), dragged);

    // Type an exact value: Ctrl+click turns the slider into a text field.
    ui.moveTo(centre("inspector/shininess"), 2);
    ui.input().keys.insert(GLFW_KEY_LEFT_CONTROL);
    ui.press();
    ui.release();
    ui.input().keys.erase(GLFW_KEY_LEFT_CONTROL);
    ui.frames(2);
    ui.key(GLFW_KEY_A, {GLFW_KEY_LEFT_CONTROL});
    ui.type("12");
    ui.key(GLFW_KEY_ENTER);
    EXPECT_DOUBLE_EQ(constantOf(g, "shade", "shininess"), 12.0);

    // Undo twice (value, then the link comes back to base.color), redo twice.
    ui.moveTo(emptySpot);
    ui.key(GLFW_KEY_Z, {GLFW_KEY_LEFT_CONTROL});
    EXPECT_DOUBLE_EQ(constantOf(g, "shade", "shininess"), dragged);
    ui.key(GLFW_KEY_Z, {GLFW_KEY_LEFT_CONTROL});
    ui.key(GLFW_KEY_Z, {GLFW_KEY_LEFT_CONTROL});
    ASSERT_TRUE(linkOf(g, "shade", "kd"));
    EXPECT_EQ(linkOf(g, "shade", "kd")->node, "base");
    ui.key(GLFW_KEY_Y, {GLFW_KEY_LEFT_CONTROL});
    ui.key(GLFW_KEY_Z, {GLFW_KEY_LEFT_CONTROL, GLFW_KEY_LEFT_SHIFT});
    ui.key(GLFW_KEY_Z, {GLFW_KEY_LEFT_CONTROL, GLFW_KEY_LEFT_SHIFT});
    EXPECT_EQ(linkOf(g, "shade", "kd")->node, "checker");
    EXPECT_DOUBLE_EQ(constantOf(g, "shade", "shininess"), 12.0);

    // Save with Ctrl+S: the file is the canonical text of the graph, and the title is clean.
    ui.key(GLFW_KEY_S, {GLFW_KEY_LEFT_CONTROL});
    EXPECT_FALSE(app.document().dirty());
    EXPECT_EQ(readFile(m_file), graph::serializeGraph(g));

    // A screenshot: the preview shows a lit mesh, not the background or the error checker.
    ui.moveTo(ImVec2(canvas.min.x + 5, canvas.min.y + 5));
    ASSERT_TRUE(ui.settle());
    editor::Screenshot shot;
    app.frame(&ui.input(), &shot);
    std::string error;
    ASSERT_TRUE(editor::writeScreenshotPng(std::string(EDITOR_TEST_OUTPUT_DIR) + "/editor.png", shot, &error)) << error;
    const editor::probe::Rect preview = *editor::probe::find("preview/image");
    auto luma = [&](int x, int y) {
        const unsigned char* p = &shot.rgba[(static_cast<size_t>(y) * static_cast<size_t>(shot.width) + static_cast<size_t>(x)) * 4];
        return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    };
    const int cx = static_cast<int>(preview.center().x), cy = static_cast<int>(preview.center().y);
    const double corner = luma(static_cast<int>(preview.min.x) + 3, static_cast<int>(preview.min.y) + 3);
    double lo = 1e9, hi = -1e9;
    const int radius = static_cast<int>((preview.max.x - preview.min.x) * 0.3f);
    for (int dy = -radius; dy <= radius; dy += 4)
        for (int dx = -radius; dx <= radius; dx += 4) {
            lo = std::min(lo, luma(cx + dx, cy + dy));
            hi = std::max(hi, luma(cx + dx, cy + dy));
        }
    EXPECT_NEAR(corner, 255.0 * 0.35, 12.0) << "the corner should show the background (0.1 linear = ~89 sRGB)";
    EXPECT_GT(hi - lo, 60.0) << "the sphere should be shaded: bright highlight to dark side";
    EXPECT_GT(std::abs(luma(cx, cy) - corner), 10.0) << "the mesh should cover the centre";

    // Reopen in a fresh editor: the same graph.
    const std::string saved = graph::serializeGraph(g);
    editor::App reopened(*m_window, options());
    WindowDriver ui2(reopened);
    ui2.frames(2);
    EXPECT_EQ(graph::serializeGraph(reopened.document().graph()), saved);
    EXPECT_FALSE(reopened.document().dirty());
}

// The editor started with a file used to delete the last session's recovery file while opening
// it, before the user had answered "Recover unsaved work?": a second crash lost the work.
TEST_F(EditorWindow, StartingWithAFileKeepsTheLastSessionsRecoveryUntilAnswered) {
    const fs::path config = m_dir / "config";
    {
        editor::Document lost(editor::starterGraph());
        ASSERT_TRUE(lost.saveAs(m_dir / "lost.json", nullptr));
        lost.execute(graph::moveNodes({"out"}, {40, 40}));
        editor::Recovery previous(config, 30.0);
        previous.tick(lost, 31.0);
        ASSERT_TRUE(previous.pending());
    }
    {
        editor::App app(*m_window, options());
        WindowDriver ui(app);
        ui.frames(5);
        EXPECT_EQ(app.document().path(), m_file) << "the file on the command line is open behind the prompt";
        EXPECT_TRUE(editor::Recovery(config).pending()) << "opening the file deleted the recovery file";
    }  // quit without answering
    ASSERT_TRUE(editor::Recovery(config).pending()) << "quitting before answering deleted the recovery file";
    editor::App app(*m_window, options());
    WindowDriver ui(app);
    ui.frames(5);
    ui.click(centre("recovery/recover"));
    ui.frames(2);
    EXPECT_EQ(app.document().path().filename(), "lost.json");
    EXPECT_TRUE(app.document().dirty());
    EXPECT_TRUE(editor::Recovery(config).pending()) << "recovered work is unsaved: its recovery file must stay";
}

// Saving a read-only graph asks first; Replace keeps it read-only, Cancel leaves it alone.
TEST_F(EditorWindow, SavingAReadOnlyFileAsksFirstAndKeepsItsMode) {
    const std::string before = readFile(m_file);
    fs::permissions(m_file, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    editor::App app(*m_window, options());
    WindowDriver ui(app);
    ui.frames(5);
    app.document().execute(graph::moveNodes({"out"}, {40, 40}));
    ui.frames(2);
    ui.key(GLFW_KEY_S, {GLFW_KEY_LEFT_CONTROL});
    ui.frames(2);
    EXPECT_EQ(readFile(m_file), before) << "a read-only file was replaced without asking";
    ui.click(centre("readonly/cancel"));
    EXPECT_EQ(readFile(m_file), before);
    EXPECT_TRUE(app.document().dirty());

    ui.key(GLFW_KEY_S, {GLFW_KEY_LEFT_CONTROL});
    ui.frames(2);
    ui.click(centre("readonly/replace"));
    EXPECT_EQ(readFile(m_file), graph::serializeGraph(app.document().graph()));
    EXPECT_FALSE(app.document().dirty());
    EXPECT_EQ(fs::status(m_file).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
}

// The editor used to redraw continuously, keeping 60% of a core busy with nothing to do. Idle, it
// now waits for events (about one frame a second for the file watch and autosave clocks).
TEST_F(EditorWindow, AnIdleEditorWaitsForEvents) {
    editor::App app(*m_window, options());
    WindowDriver ui(app);
    ASSERT_TRUE(ui.settle());
    const auto start = std::chrono::steady_clock::now();
    int frames = 0;
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(3)) {
        app.frame();  // the real loop: no synthetic input
        ++frames;
    }
    EXPECT_LE(frames, 10) << "an idle editor should sleep between events, not draw frame after frame";
    EXPECT_GE(frames, 2) << "the idle loop still ticks (file watch, autosave)";
}

// Opening a file with hundreds of problems: the message names them all and scrolls, and its OK
// button stays on screen (it ran off the bottom), where a real click closes it.
TEST_F(EditorWindow, AnErrorNamingHundredsOfProblemsKeepsItsOkButtonOnScreen) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    std::string nodes;
    for (int i = 0; i < 300; ++i)  // each a link written as a bare string: one error apiece
        nodes += std::string(i ? "," : "") + R"({"id": "n)" + std::to_string(i) + R"(", "type": "one_minus", "inputs": {"x": "nowhere.value"}})";
    std::ofstream(m_file) << R"({"format": "shadegraph", "version": 1, "nodes": [)" + nodes + "]}";
    editor::App app(*m_window, options());
    RealInput x(app, *m_window);
    for (int i = 0; i < 5; ++i) app.frame();
    const std::optional<editor::probe::Rect> ok = editor::probe::find("error/ok");
    ASSERT_TRUE(ok) << "the error was not shown";
    EXPECT_GE(ok->min.y, 0.0f);
    EXPECT_LE(ok->max.y, 1000.0f) << "the OK button is off the bottom of the window";
    EXPECT_LE(ok->max.x, 1600.0f);
    ASSERT_TRUE(x.run(x.moveTo(ok->center()) + std::vector<std::string>{"click", "1"}));
    EXPECT_FALSE(editor::probe::drawnThisFrame("error/ok")) << "OK did not close the error";
}

// A graph that reads `time` plays in the preview, as Godot's and Blender's previews do, its time
// beside a box to pause it: unticked (a real click), the picture holds and the editor sleeps again.
// The thumbnails of the nodes that read time show the same time (following it twice a second
// while it plays).
TEST_F(EditorWindow, AGraphThatReadsTimeAnimatesUntilPausedWithRealInput) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    {
        editor::App still(*m_window, options());  // the starter graph reads no time
        ASSERT_TRUE(WindowDriver(still).settle());
        EXPECT_FALSE(still.preview().usesTime());
        EXPECT_FALSE(editor::probe::drawnThisFrame("preview/animate"));
    }
    editor::AppOptions o = options();
    o.file = (fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / "waves.json").string();
    editor::App app(*m_window, o);
    RealInput x(app, *m_window);
    ASSERT_TRUE(x.settle()) << "an animation's frames must not count as a render on its way";
    ASSERT_TRUE(app.preview().usesTime());
    ASSERT_TRUE(app.preview().animating());
    ASSERT_TRUE(editor::probe::drawnThisFrame("preview/animate"));
    const editor::probe::Rect preview = *editor::probe::find("preview/image");
    const auto picture = [&] {
        editor::Screenshot shot;
        app.frame(nullptr, &shot);
        return rgbIn(shot, static_cast<int>(preview.min.x), static_cast<int>(preview.min.y), static_cast<int>(preview.max.x),
                     static_cast<int>(preview.max.y));
    };
    // The real loop (no synthetic input) for `seconds`: the frames it drew.
    const auto loop = [&](double seconds) {
        int frames = 0;
        const auto start = std::chrono::steady_clock::now();
        while (std::chrono::steady_clock::now() - start < std::chrono::duration<double>(seconds)) {
            app.frame();
            ++frames;
        }
        return frames;
    };
    const std::vector<unsigned char> first = picture();
    const double t0 = app.preview().time();
    EXPECT_GE(loop(1.5), 4) << "a playing animation draws frames without input";
    EXPECT_GT(app.preview().time(), t0 + 1.0);
    EXPECT_NE(picture(), first) << "the waves should have moved";

    ASSERT_TRUE(x.run(x.moveTo(centre("preview/animate")) + std::vector<std::string>{"click", "1"}));
    EXPECT_FALSE(app.preview().animating());
    for (int i = 0; i < 500 && app.preview().frameInFlight(); ++i) app.frame();  // the last frame lands
    const std::vector<unsigned char> held = picture();
    const double paused = app.preview().time();
    EXPECT_LE(loop(2.0), 10) << "paused, the editor should sleep between events";
    EXPECT_EQ(app.preview().time(), paused);
    EXPECT_EQ(picture(), held) << "paused, the picture should hold";
    // The middle of a node's thumbnail on screen.
    const auto thumbnail = [&](const std::string& id) {
        editor::Screenshot shot;
        app.frame(nullptr, &shot);
        const graph::Node* node = app.document().graph().find(id);
        const editor::CanvasView& view = app.canvas().view();
        const ImVec2 c = view.gridToScreen(ImVec2(static_cast<float>(node->pos[0]) + editor::kNodeWidth * 0.5f,
                                                  static_cast<float>(node->pos[1]) + editor::kHeaderHeight + 4.0f + editor::kThumbnailSize * 0.5f));
        const int r = static_cast<int>(editor::kThumbnailSize * 0.3f * view.zoom);
        const int x0 = static_cast<int>(c.x), y0 = static_cast<int>(c.y);
        return rgbIn(shot, x0 - r, y0 - r, x0 + r + 1, y0 + r + 1);
    };
    ASSERT_TRUE(x.settle());  // the thumbnails at the paused time (after 2 s paused, long since in)
    const std::vector<unsigned char> wavePaused = thumbnail("wave"), uvPaused = thumbnail("uv");

    ASSERT_TRUE(x.run(x.moveTo(centre("preview/restart")) + std::vector<std::string>{"click", "1"}));
    EXPECT_EQ(app.preview().time(), 0.0);
    for (int i = 0; i < 500 && app.preview().frameInFlight(); ++i) app.frame();
    EXPECT_NE(picture(), held) << "paused, a restart should still show the picture at time 0";
    ASSERT_TRUE(x.settle());
    // The time's own batches are not what settle() waits for (as the preview's frames are not).
    EXPECT_TRUE(x.framesUntil([&] { return thumbnail("wave") != wavePaused; }))
        << "the thumbnail of a node downstream of time shows the preview's time";
    EXPECT_EQ(thumbnail("uv"), uvPaused) << "a thumbnail that reads no time is not redrawn";
    ASSERT_TRUE(x.run(x.moveTo(centre("preview/animate")) + std::vector<std::string>{"click", "1"}));
    EXPECT_TRUE(app.preview().animating());
    loop(0.5);
    EXPECT_GT(app.preview().time(), 0.2);
    EXPECT_LT(app.preview().time(), 5.0) << "played on from the restart, not from before the pause";
}

// A texture node's inspector (with its picture) is taller than the side panel: the scrollbar it
// brings must not change the preview's size, which rendered the preview again every frame (90%
// of a core) while the scrollbar came and went.
TEST_F(EditorWindow, AnIdleEditorWithATextureNodeSelectedWaitsForEvents) {
    editor::AppOptions o = options();
    o.file = (fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / "textured_material.json").string();
    editor::App app(*m_window, o);
    WindowDriver ui(app);
    ASSERT_TRUE(ui.settle());
    ui.click(*app.canvas().headerScreenPos(app.canvasContext(), "kd"));
    ui.moveTo(ImVec2(5, 500));  // off the canvas: no hover to settle
    // The picture is read on a thread of its own (slow under AddressSanitizer): wait for it.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!editor::probe::find("inspector/texture_thumbnail") && std::chrono::steady_clock::now() < deadline) ui.frames(1);
    ASSERT_TRUE(editor::probe::find("inspector/texture_thumbnail")) << "the texture's picture is in the inspector";
    ASSERT_TRUE(ui.settle());
    const auto start = std::chrono::steady_clock::now();
    int frames = 0;
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(3)) {
        app.frame();
        ++frames;
    }
    EXPECT_LE(frames, 10) << "the preview's size changed frame after frame";
}

// The orbit was 0.5 degrees a pixel whatever the preview's size (30 px moved the view a lot): a
// drag across the whole preview now turns it 120 degrees, and with Shift a fifth of that.
TEST_F(EditorWindow, OrbitIsScaledToThePreviewAndShiftMakesItFine) {
    editor::App app(*m_window, options());
    WindowDriver ui(app);
    ui.frames(5);
    const editor::probe::Rect preview = *editor::probe::find("preview/image");
    const float width = preview.max.x - preview.min.x;
    const ImVec2 from(preview.min.x + width * 0.25f, preview.center().y);
    const double yaw0 = app.document().graph().preview.camera.yaw;
    ui.drag(from, ImVec2(from.x + width * 0.5f, from.y), 10);
    const double turned = yaw0 - app.document().graph().preview.camera.yaw;
    EXPECT_NEAR(std::fmod(turned + 360.0, 360.0), 60.0, 1.5) << "half the preview's width is 60 degrees";
    const double yaw1 = app.document().graph().preview.camera.yaw;
    ui.input().keys.insert(GLFW_KEY_LEFT_SHIFT);
    ui.drag(from, ImVec2(from.x + width * 0.5f, from.y), 10);
    ui.input().keys.erase(GLFW_KEY_LEFT_SHIFT);
    EXPECT_NEAR(std::fmod(yaw1 - app.document().graph().preview.camera.yaw + 360.0, 360.0), 12.0, 1.0) << "Shift: a fifth";
}

// A newly opened file briefly showed the previous graph's thumbnail on a node with the same id.
TEST_F(EditorWindow, ANewlyOpenedGraphNeverShowsThePreviousGraphsThumbnails) {
    graph::Graph other = editor::starterGraph();
    for (auto& [name, value] : other.find("base")->inputs)
        if (name == "value") value = graph::Value{3, {0.0, 1.0, 0.0, 0.0}};
    std::string error;
    ASSERT_TRUE(graph::saveGraphFile(other, m_dir / "other.json", &error)) << error;
    editor::App app(*m_window, options());
    WindowDriver ui(app);
    ASSERT_TRUE(ui.settle());
    ASSERT_TRUE(app.canvasContext().thumbnail("shade")) << "the first graph's thumbnail should be there";
    ASSERT_TRUE(app.document().open(m_dir / "other.json", &error)) << error;
    ui.frames(1);
    EXPECT_FALSE(app.canvasContext().thumbnail("shade")) << "the previous graph's picture of \"shade\" is shown";
    ASSERT_TRUE(ui.settle());
    EXPECT_TRUE(app.canvasContext().thumbnail("shade")) << "its own thumbnail follows";
}

// Thumbnails share one atlas texture: each node still shows its own picture, drawn in full and in
// the overview (whose plain rectangles come from the atlas's white texel, so they keep their colours).
TEST_F(EditorWindow, EachThumbnailShowsItsOwnNodesPictureFromTheAtlas) {
    const std::vector<std::pair<std::string, std::array<double, 3>>> colours{
        {"red", {0.9, 0.05, 0.05}}, {"green", {0.05, 0.9, 0.05}}, {"blue", {0.05, 0.05, 0.9}}, {"yellow", {0.9, 0.9, 0.05}}};
    graph::Graph g = editor::starterGraph();
    g.nodes.clear();
    for (size_t i = 0; i < colours.size(); ++i) {
        graph::Node node;
        node.id = colours[i].first;
        node.type = "color";
        node.pos = {static_cast<double>(i) * 240.0, 0.0};
        node.setInput("value", graph::Value{3, {colours[i].second[0], colours[i].second[1], colours[i].second[2], 0.0}});
        g.nodes.push_back(std::move(node));
    }
    graph::Node out;
    out.id = "out";
    out.type = "output";
    out.pos = {960.0, 0.0};
    out.setInput("color", graph::Link{"red", "color"});
    g.nodes.push_back(std::move(out));
    std::string error;
    ASSERT_TRUE(graph::saveGraphFile(g, m_file, &error)) << error;
    editor::App app(*m_window, options());
    WindowDriver ui(app);
    ASSERT_TRUE(ui.settle());

    const auto check = [&](const std::string& name) {
        editor::Screenshot shot;
        app.frame(&ui.input(), &shot);
        ASSERT_TRUE(editor::writeScreenshotPng(std::string(EDITOR_TEST_OUTPUT_DIR) + "/atlas_thumbnails_" + name + ".png", shot, &error)) << error;
        const auto pixel = [&](ImVec2 p) {
            return &shot.rgba[(static_cast<size_t>(p.y) * static_cast<size_t>(shot.width) + static_cast<size_t>(p.x)) * 4];
        };
        const editor::CanvasView& view = app.canvas().view();
        for (const auto& [id, rgb] : colours) {
            const graph::Node* node = app.document().graph().find(id);
            const ImVec2 at(static_cast<float>(node->pos[0]), static_cast<float>(node->pos[1]));
            const unsigned char* p =
                pixel(view.gridToScreen(ImVec2(at.x + editor::kNodeWidth * 0.5f, at.y + editor::kHeaderHeight + 4.0f + editor::kThumbnailSize * 0.5f)));
            for (int c = 0; c < 3; ++c)
                if (rgb[static_cast<size_t>(c)] > 0.5) EXPECT_GT(p[c], 120) << name << ": node \"" << id << "\" channel " << c;
                else EXPECT_LT(p[c], 90) << name << ": node \"" << id << "\" channel " << c;
            // Its body, below the thumbnail: the node's grey, not a picture's.
            const unsigned char* body = pixel(view.gridToScreen(ImVec2(at.x + 10.0f, at.y + editor::kHeaderHeight + editor::kThumbnailSize + 14.0f)));
            EXPECT_NEAR(body[0], 48, 6) << name << ": node \"" << id << "\"'s body";
            EXPECT_NEAR(body[2], 52, 6) << name << ": node \"" << id << "\"'s body";
        }
    };
    ASSERT_GE(app.canvas().view().zoom, 0.45f) << "framed: drawn in full";
    check("full");
    // Zoomed out past the overview's threshold, about the canvas's centre.
    ui.moveTo(centre("canvas"));
    ui.input().wheel = -8.0f;
    ui.frames(1);
    ASSERT_LT(app.canvas().view().zoom, 0.35f) << "zoomed out to the overview";
    ASSERT_TRUE(ui.settle());
    check("overview");
}

TEST_F(EditorWindow, LinkDroppedOnEmptyCanvasOffersNodesThatTakeIt) {
    editor::App app(*m_window, options());
    WindowDriver ui(app);
    ui.frames(3);
    std::optional<ImVec2> from = app.canvas().pinScreenPos(app.canvasContext(), "base", "color", true);
    ASSERT_TRUE(from);
    ui.drag(*from, ImVec2(from->x - 200, from->y + 150));  // below-left of every node
    ui.frames(2);
    ui.type("mix");
    ui.key(GLFW_KEY_ENTER);
    const graph::Graph& g = app.document().graph();
    ASSERT_TRUE(g.find("mix"));
    const graph::Link* a = linkOf(g, "mix", "a");
    ASSERT_TRUE(a);
    EXPECT_EQ(a->node, "base");

    // Dragging the link off mix.a and dropping it on empty canvas detaches it.
    std::optional<ImVec2> pin = app.canvas().pinScreenPos(app.canvasContext(), "mix", "a", false);
    ASSERT_TRUE(pin);
    ui.drag(*pin, ImVec2(pin->x - 120, pin->y + 60));
    EXPECT_FALSE(linkOf(g, "mix", "a"));
}

// The same editing through the X server with xdotool, against the real event loop. Its "key"
// presses and releases a key back to back, within one frame's events (and "shift+a" may release
// Shift in the poll where A goes down): ImGui 1.86 kept keys as state and never saw them down.
TEST_F(EditorWindow, RealXEventsAddLinkUndoAndSave) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    editor::App app(*m_window, options());
    RealInput x(app, *m_window);
    ASSERT_TRUE(x.settle());
    const graph::Graph& g = app.document().graph();
    const editor::probe::Rect canvas = *editor::probe::find("canvas");

    ASSERT_TRUE(x.run(x.moveTo(ImVec2(canvas.min.x + 120, canvas.max.y - 160)) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"key", "shift+a"}));
    ASSERT_TRUE(x.run({"type", "--delay", "20", "checker"}));
    ASSERT_TRUE(x.run({"key", "Return"}));
    ASSERT_TRUE(g.find("checker")) << "Shift+A, typing and Return should have placed a checker";
    ASSERT_TRUE(x.run({"click", "1"}));  // the new node is grabbed (as in Blender): a click puts it down

    // Tab opens the search too, and the keypad's Enter places.
    ASSERT_TRUE(x.run(x.moveTo(ImVec2(canvas.min.x + 420, canvas.max.y - 160))));
    ASSERT_TRUE(x.run({"key", "Tab"}));
    ASSERT_TRUE(x.run({"type", "--delay", "20", "noise"}));
    ASSERT_TRUE(x.run({"key", "KP_Enter"}));
    ASSERT_TRUE(g.find("noise")) << "Tab, typing and keypad Enter should have placed a noise";
    ASSERT_TRUE(x.run({"click", "1"}));

    // Drag checker.color onto shade.kd with the pointer: press, move in steps, release.
    std::optional<ImVec2> from = app.canvas().pinScreenPos(app.canvasContext(), "checker", "color", true);
    std::optional<ImVec2> to = app.canvas().pinScreenPos(app.canvasContext(), "shade", "kd", false);
    ASSERT_TRUE(from && to);
    ASSERT_TRUE(x.run(x.moveTo(*from) + std::vector<std::string>{"mousedown", "1"}));
    for (int i = 1; i <= 8; ++i) {
        const float t = static_cast<float>(i) / 8.0f;
        ASSERT_TRUE(x.run(x.moveTo(ImVec2(from->x + (to->x - from->x) * t, from->y + (to->y - from->y) * t)), 1));
    }
    ASSERT_TRUE(x.run({"mouseup", "1"}));
    ASSERT_TRUE(linkOf(g, "shade", "kd"));
    EXPECT_EQ(linkOf(g, "shade", "kd")->node, "checker") << "the dragged link should have reached shade.kd";

    // Undo and redo from the keyboard, then save.
    ASSERT_TRUE(x.run({"key", "ctrl+z"}));
    ASSERT_TRUE(linkOf(g, "shade", "kd"));
    EXPECT_EQ(linkOf(g, "shade", "kd")->node, "base");
    ASSERT_TRUE(x.run({"key", "ctrl+shift+z"}));
    EXPECT_EQ(linkOf(g, "shade", "kd")->node, "checker");
    ASSERT_TRUE(x.run({"key", "ctrl+s"}));
    EXPECT_FALSE(app.document().dirty());
    EXPECT_EQ(readFile(m_file), graph::serializeGraph(g));
}

// A topology edit recompiles on the render worker's thread: frames keep coming, each under 100 ms
// of UI time, the preview keeps its previous picture meanwhile, then shows the new shader.
TEST_F(EditorWindow, TopologyEditRecompilesWithoutFreezingTheCanvas) {
    editor::App app(*m_window, options());
    WindowDriver ui(app);
    ASSERT_TRUE(ui.settle());
    const graph::Graph& g = app.document().graph();

    // A custom node whose code has a constant no earlier run had, so that no shader cache helps:
    // each compile and JIT below is cold, as for a user's new shader.
    unsigned unique = static_cast<unsigned>(
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count() % 9000);
    auto freshCode = [&] {
        return "void tint(vec3 a, out vec3 result) {\n    result = vec3(0.8, 0.2, 0.6) * (1.0 + 1e-6 * " +
               std::to_string(++unique) + ".0) + a * 0.0;\n}\n";
    };
    const editor::probe::Rect canvas = *editor::probe::find("canvas");
    ui.moveTo(ImVec2(canvas.min.x + 120, canvas.max.y - 160));
    ui.key(GLFW_KEY_A, {GLFW_KEY_LEFT_SHIFT});
    ui.frames(2);
    ui.type("custom");
    ui.key(GLFW_KEY_ENTER);
    ASSERT_TRUE(g.find("custom"));
    ui.key(GLFW_KEY_ENTER);  // puts the grabbed node down
    app.document().execute(graph::setSetting("custom", "code", graph::Json(freshCode())));
    ASSERT_TRUE(ui.settle());  // the new node's thumbnail (another shader); the preview's is unchanged
    // Warming done first: until then the edit's evaluation may build a pass's generic program.
    ASSERT_TRUE(ui.framesUntil([&] { return !app.preview().warming(); }, 120.0));
    const size_t programs = app.preview().compiledPrograms();
    const ImVec2 centre = editor::probe::find("preview/image")->center();
    auto pixel = [&](const editor::Screenshot& shot) {
        const size_t i = static_cast<size_t>(centre.y) * static_cast<size_t>(shot.width) + static_cast<size_t>(centre.x);
        return std::array<int, 3>{shot.rgba[i * 4], shot.rgba[i * 4 + 1], shot.rgba[i * 4 + 2]};
    };

    // Frames at 60 Hz, as with vsync, from the edit until the worker has the new shader drawn. The
    // first one is captured (a read-back a user's frames do not have, so it is not timed).
    struct Measured {
        std::vector<double> wall, cpu;  // seconds per frame: elapsed, and the UI thread's own CPU
        double worstWall = 0.0, worstCpu = 0.0, worker = 0.0;
        std::array<int, 3> during{};
    };
    auto measure = [&]() {
        Measured m;
        ui.frames(1);  // regenerates the program and posts it to the worker
        EXPECT_TRUE(app.preview().rendering());
        const auto begin = std::chrono::steady_clock::now();
        bool captured = false;
        while (app.preview().rendering() && std::chrono::steady_clock::now() - begin < std::chrono::seconds(30)) {
            const auto start = std::chrono::steady_clock::now();
            if (!captured) {
                editor::Screenshot shot;
                app.frame(&ui.input(), &shot);
                m.during = pixel(shot);
                captured = true;
            } else {
                ui.frames(1);
            }
            std::this_thread::sleep_until(start + std::chrono::milliseconds(16));
        }
        EXPECT_FALSE(app.preview().rendering()) << "the new shader did not arrive within 30 s";
        m.wall = ui.frameSeconds();
        m.cpu = ui.frameCpuSeconds();
        m.worstWall = *std::max_element(m.wall.begin(), m.wall.end());
        m.worstCpu = *std::max_element(m.cpu.begin(), m.cpu.end());
        m.worker = app.preview().lastRenderSeconds();
        double sum = 0.0;
        for (double t : m.wall) sum += t;
        std::printf("shader change: compiled and drawn on the worker in %.0f ms; meanwhile %zu UI frames, "
                    "mean %.1f ms, worst %.1f ms (UI thread CPU: worst %.1f ms):",
                    m.worker * 1000.0, m.wall.size(), sum / double(m.wall.size()) * 1000.0, m.worstWall * 1000.0,
                    m.worstCpu * 1000.0);
        for (double t : m.wall) std::printf(" %.0f", t * 1000.0);
        std::printf("\n");
        return m;
    };

    editor::Screenshot beforeShot;
    app.frame(&ui.input(), &beforeShot);
    const std::array<int, 3> before = pixel(beforeShot);  // the orange sphere
    ASSERT_GT(before[0], before[2] + 60);

    // The edit: link custom.result into the shader's kd by dragging.
    std::optional<ImVec2> from = app.canvas().pinScreenPos(app.canvasContext(), "custom", "result", true);
    std::optional<ImVec2> to = app.canvas().pinScreenPos(app.canvasContext(), "shade", "kd", false);
    ASSERT_TRUE(from && to);
    ui.moveTo(*from, 2);
    ui.press();
    ui.moveTo(*to, 6);
    ui.frameSeconds().clear();  // from the frame that makes the edit on
    ui.frameCpuSeconds().clear();
    ui.input().buttons[0] = false;
    ui.frames(1);
    ASSERT_TRUE(linkOf(g, "shade", "kd"));
    ASSERT_EQ(linkOf(g, "shade", "kd")->node, "custom");
    Measured first = measure();
    EXPECT_GE(first.wall.size(), 5u) << "the frame loop should have kept running while the shader compiled";
    // While the shader compiles the preview shows its previous (orange) picture, or already the
    // evaluator's new (pink) one when every pass it needs is built: never anything else.
    const bool orange = first.during[0] > first.during[2] + 60, pink = first.during[2] > first.during[1] + 40;
    EXPECT_TRUE(orange || pink) << "the first frame after the edit: " << first.during[0] << ", " << first.during[1]
                                << ", " << first.during[2];
    EXPECT_EQ(app.preview().compiledPrograms(), programs + 1);
    EXPECT_TRUE(app.preview().compileMessages().empty());

    // The UI thread's own work stays far from the compile's: under 100 ms a frame in CPU time,
    // which other processes cannot inflate. In elapsed time a frame that waited for the compile
    // would take about as long as it: a frame must stay under 100 ms, or, when the machine is so
    // busy that the compile itself took seconds, under half of it. A burst of another process
    // rarely hits three edits in a row, so the best of up to three cold shader changes counts
    // (the later ones edit the custom code).
    auto fine = [](const Measured& m) { return m.worstCpu < 0.1 && m.worstWall < std::max(0.1, 0.5 * m.worker); };
    Measured best = first;
    for (int attempt = 1; attempt < 3 && !fine(best); ++attempt) {
        ui.frameSeconds().clear();
        ui.frameCpuSeconds().clear();
        app.document().execute(graph::setSetting("custom", "code", graph::Json(freshCode())));
        Measured m = measure();
        if (fine(m) || m.worstWall < best.worstWall) best = m;
    }
    EXPECT_LT(best.worstCpu, 0.1) << "the UI thread spent " << best.worstCpu * 1000.0 << " ms of CPU in one frame";
    EXPECT_LT(best.worstWall, std::max(0.1, 0.5 * best.worker))
        << "a frame took " << best.worstWall * 1000.0 << " ms while the worker took " << best.worker * 1000.0 << " ms";

    // The new shader on screen: the sphere lit in the custom node's pink (0.8, 0.2, 0.6), not orange.
    ASSERT_TRUE(ui.settle());
    editor::Screenshot shot;
    app.frame(&ui.input(), &shot);
    const std::array<int, 3> after = pixel(shot);
    EXPECT_GT(after[2], before[2] + 60) << "blue: " << before[2] << " before, " << after[2] << " after";
    EXPECT_GT(after[2], after[1] + 40);
}

graph::Node customNode(const std::string& id, std::array<double, 2> pos, const std::string& code) {
    graph::Node node;
    node.id = id;
    node.type = "custom";
    node.pos = pos;
    node.setSetting("code", graph::Json(code));
    return node;
}

// Issue 10's end-to-end check: a link dragged with the real mouse (xdotool) changes the preview's
// pixels within a second of the button's release, for a shader no cache has seen (the time covers
// the event, codegen, the worker's compile, JIT and draw, and the frame that shows it), even with
// the other tests' load beside it.
TEST_F(EditorWindow, ARealLinkDragReachesThePreviewWithinASecond) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    editor::App app(*m_window, options());
    RealInput x(app, *m_window);
    const unsigned unique = static_cast<unsigned>(
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count() % 1000000);
    app.document().execute(graph::addNode(customNode(
        "pink", {0, 200},
        "void pink(vec3 a, out vec3 result) {\n    result = vec3(0.8, 0.2, 0.6) * (1.0 + 1e-9 * " + std::to_string(unique) +
            ".0) + a * 0.0;\n}\n")));
    ASSERT_TRUE(x.settle());
    const graph::Graph& g = app.document().graph();
    const ImVec2 centre = editor::probe::find("preview/image")->center();
    auto blue = [&](const editor::Screenshot& shot) {
        const size_t i = static_cast<size_t>(centre.y) * static_cast<size_t>(shot.width) + static_cast<size_t>(centre.x);
        return static_cast<int>(shot.rgba[i * 4 + 2]);
    };
    editor::Screenshot shot;
    app.frame(nullptr, &shot);
    const int before = blue(shot);

    std::optional<ImVec2> from = app.canvas().pinScreenPos(app.canvasContext(), "pink", "result", true);
    std::optional<ImVec2> to = app.canvas().pinScreenPos(app.canvasContext(), "shade", "kd", false);
    ASSERT_TRUE(from && to);
    ASSERT_TRUE(x.run(x.moveTo(*from) + std::vector<std::string>{"mousedown", "1"}));
    for (int i = 1; i <= 6; ++i) {
        const float t = static_cast<float>(i) / 6.0f;
        ASSERT_TRUE(x.run(x.moveTo(ImVec2(from->x + (to->x - from->x) * t, from->y + (to->y - from->y) * t)), 1));
    }
    const auto released = std::chrono::steady_clock::now();
    ASSERT_TRUE(x.run({"mouseup", "1"}, 0));
    double seconds = 0.0;
    int now = before;
    while (seconds < 20.0) {
        app.frame(nullptr, &shot);
        now = blue(shot);
        seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - released).count();
        if (now > before + 60) break;
    }
    ASSERT_TRUE(linkOf(g, "shade", "kd"));
    EXPECT_EQ(linkOf(g, "shade", "kd")->node, "pink");
    std::printf("link drag -> new preview pixels: %.0f ms (blue %d -> %d)\n", seconds * 1000.0, before, now);
    EXPECT_GT(now, before + 60) << "the preview never showed the pink shader";
    EXPECT_LT(seconds, 1.0) << "mouse-up to the new picture on screen";
}

// A custom node whose code does not compile: glslang's error is on the node (a red badge, the
// message on hover) and in the Problems tab with the line in the node's code as soon as glslang's
// thread has checked the program (a few ms, ahead of the driver's compile on the worker, though
// that is not asserted: either may come first); then the driver agrees.
TEST_F(EditorWindow, BrokenCustomCodeGetsGlslangsBadgeAndProblemThenTheDriverAgrees) {
    editor::App app(*m_window, options());
    WindowDriver ui(app);
    ASSERT_TRUE(ui.settle());
    graph::Node custom = customNode("tint", {0, 220}, "void tint(vec3 a, out vec3 c) {\n    c = a;\n    c += undefined_thing;\n}\n");
    custom.setInput("a", graph::Link{"base", "color"});
    std::vector<graph::CommandPtr> steps;
    steps.push_back(graph::addNode(custom));
    steps.push_back(graph::connect("tint", "c", "shade", "kd"));
    app.document().execute(graph::group("add a broken tint", std::move(steps)));
    ui.frames(1);  // regenerates, posts the program to glslang's thread and to the worker
    ASSERT_TRUE(ui.framesUntil([&] { return !app.preview().checking(); })) << "glslang's verdict never came";

    const std::map<std::string, std::string>& errors = app.preview().nodeErrors();
    ASSERT_TRUE(errors.count("tint")) << "no badge text for the broken node";
    EXPECT_NE(errors.at("tint").find("code line 3"), std::string::npos) << errors.at("tint");
    EXPECT_NE(errors.at("tint").find("undefined_thing"), std::string::npos) << errors.at("tint");
    int entry = -1;
    for (size_t i = 0; i < app.problems().size(); ++i) {
        const editor::Problem& p = app.problems()[i];
        if (p.node == "tint" && p.text.find("node \"tint\"") != std::string::npos && p.text.find("code line 3") != std::string::npos)
            entry = static_cast<int>(i);
    }
    ASSERT_GE(entry, 0) << "no problem entry names the node and the line in its code";

    // The badge is drawn red on the node, and hovering it shows the message.
    const std::optional<editor::probe::Rect> badge = editor::probe::find("canvas/badge/tint");
    ASSERT_TRUE(badge) << "no badge drawn on the node";
    editor::Screenshot shot;
    app.frame(&ui.input(), &shot);
    int red = 0;
    for (float dx : {-0.6f, -0.4f, 0.4f, 0.6f}) {
        const ImVec2 c = badge->center();
        const float r = (badge->max.x - badge->min.x) * 0.5f;
        const size_t i = static_cast<size_t>(c.y) * static_cast<size_t>(shot.width) + static_cast<size_t>(c.x + dx * r);
        red += shot.rgba[i * 4] > 180 && shot.rgba[i * 4 + 1] < 90 && shot.rgba[i * 4 + 2] < 90;
    }
    EXPECT_GE(red, 3) << "the badge should be red";
    ui.moveTo(badge->center());
    ui.frames(2);
    EXPECT_TRUE(editor::probe::find("canvas/badge_tooltip/tint")) << "hovering the badge should show the message";
    ui.screenshot(std::string(EDITOR_TEST_OUTPUT_DIR) + "/broken_custom.png");  // docs/editor_errors.png

    // Clicking the entry selects its node.
    ui.click(centre("problems/" + std::to_string(entry)));
    EXPECT_EQ(app.canvas().selection(), std::set<std::string>{"tint"});

    // The driver's compile fails too (the preview shows the error look), but what it says about
    // the node glslang has already said: the node's entries stay glslang's, listed once.
    const size_t problems = app.problems().size();
    ASSERT_TRUE(ui.settle());
    EXPECT_FALSE(app.preview().compileMessages().empty());
    EXPECT_TRUE(app.preview().driverMessages().empty());
    EXPECT_EQ(app.problems().size(), problems);
    EXPECT_EQ(app.preview().nodeErrors().at("tint").find("error: `undefined_thing'"), std::string::npos)
        << "the driver's repetition is on the badge: " << app.preview().nodeErrors().at("tint");
}

// A custom node that does not feed the output yet is not in the program, but its code is still
// checked: broken, it gets its badge and its problem while the preview keeps rendering.
TEST_F(EditorWindow, BrokenCustomCodeThatFeedsNothingStillGetsItsBadge) {
    editor::App app(*m_window, options());
    WindowDriver ui(app);
    ASSERT_TRUE(ui.settle());
    const graph::Node custom = customNode("loose", {0, 260}, "void loose(float a, out float b) {\n    b = a * missing_value;\n}\n");
    app.document().execute(graph::addNode(custom));
    // The thumbnails' program (every node a root) brings the code in: glslang refuses it, and
    // the graph's own program, checked next, leaves the node out, whose code is checked alone.
    // The refused program's failed compile on the worker must never reach the screen.
    bool failureShown = false;
    auto watch = [&] { failureShown |= !app.preview().compileMessages().empty() || !app.preview().renderError().empty(); };
    ASSERT_TRUE(ui.framesUntil([&] {
        watch();
        return !app.preview().checking() && app.preview().nodeErrors().count("loose");
    })) << "no badge text for the unconnected broken node";
    const std::map<std::string, std::string>& errors = app.preview().nodeErrors();
    EXPECT_NE(errors.at("loose").find("code line 2"), std::string::npos) << errors.at("loose");
    EXPECT_NE(errors.at("loose").find("missing_value"), std::string::npos) << errors.at("loose");
    bool listed = false;
    for (const editor::Problem& p : app.problems()) listed |= p.node == "loose" && p.text.find("code line 2") != std::string::npos;
    EXPECT_TRUE(listed) << "no problem entry for the unconnected broken node";
    ASSERT_TRUE(ui.framesUntil([&] {
        watch();
        return !app.rendering();
    }, 30.0));
    EXPECT_FALSE(failureShown) << "a failed compile of the thumbnails' program was shown";
    ASSERT_TRUE(ui.settle());
    EXPECT_TRUE(app.preview().compileMessages().empty()) << "the program itself does not contain the node";
    EXPECT_TRUE(app.preview().renderError().empty()) << app.preview().renderError();
    EXPECT_EQ(app.preview().thumbnailProgram(), nullptr)
        << "the preview's program leaves out the thumbnails' roots, which would bring the broken code in";
    // A shader-changing edit meanwhile: the roots' program is tried again and refused again, and
    // the new node's thumbnail still comes, not planned with the program glslang refuses.
    graph::Node extra;
    extra.id = "extra";
    extra.type = "checker";
    extra.pos = {40, 300};  // beside "loose", on screen
    app.document().execute(graph::addNode(extra));
    ASSERT_TRUE(ui.settle());
    EXPECT_EQ(app.preview().thumbnailProgram(), nullptr);
    EXPECT_TRUE(app.canvasContext().thumbnail("extra")) << "the new node's thumbnail never came";
    app.document().execute(graph::setInput("shade", "shininess", graph::Value::scalar(12)));
    ui.frames(1);
    EXPECT_EQ(app.preview().lastChange(), editor::LiveProgram::Change::Uniforms)
        << "with the roots refused, a value edit is still only a value edit";

    // Fixed code: the badge goes, and the thumbnails are drawn with the preview's program again.
    app.document().execute(graph::setSetting("loose", "code", graph::Json("void loose(float a, out float b) {\n    b = a * 2.0;\n}\n")));
    ASSERT_TRUE(ui.framesUntil([&] { return !app.preview().checking(); }));
    EXPECT_FALSE(app.preview().nodeErrors().count("loose"));
    ASSERT_NE(app.preview().thumbnailProgram(), nullptr);
    const std::vector<std::string>& roots = app.preview().thumbnailProgram()->previewRoots;
    EXPECT_NE(std::find(roots.begin(), roots.end(), "loose"), roots.end());
}

// Edit > Arrange nodes on a pile of nodes: laid out without overlaps in one undo step.
TEST_F(EditorWindow, ArrangeNodesUnpilesTheGraphInOneUndoStep) {
    editor::App app(*m_window, options());
    WindowDriver ui(app);
    ASSERT_TRUE(ui.settle());
    std::vector<std::string> ids;
    for (const graph::Node& n : app.document().graph().nodes) ids.push_back(n.id);
    ASSERT_GE(ids.size(), 3u);
    for (const std::string& id : ids) {
        const graph::Node* n = app.document().graph().find(id);
        app.document().execute(graph::moveNodes({id}, {-n->pos[0], -n->pos[1]}));
    }
    const graph::Graph piled = app.document().graph();
    app.arrange();
    ui.frames(2);
    const graph::Graph& g = app.document().graph();
    for (size_t i = 0; i < g.nodes.size(); ++i)
        for (size_t j = i + 1; j < g.nodes.size(); ++j) {
            const auto a = app.canvas().nodeScreenRect(app.canvasContext(), g.nodes[i].id);
            const auto b = app.canvas().nodeScreenRect(app.canvasContext(), g.nodes[j].id);
            ASSERT_TRUE(a && b);
            EXPECT_FALSE(a->first.x < b->second.x && b->first.x < a->second.x && a->first.y < b->second.y && b->first.y < a->second.y)
                << g.nodes[i].id << " and " << g.nodes[j].id << " overlap on screen";
        }
    ASSERT_TRUE(app.document().undo());
    for (const graph::Node& n : app.document().graph().nodes) EXPECT_EQ(n.pos, piled.find(n.id)->pos) << n.id;
}

// The lecture's bumpy orange, opened from a file: the screenshot in the README comes from here.
TEST_F(EditorWindow, BumpyOrangeShowsInPreviewAndThumbnails) {
    // The example itself, so the README's screenshot shows the graph its recipe builds.
    std::filesystem::copy_file(std::filesystem::path(SHADEGRAPH_SOURCE_DIR) / "examples" / "bumpy_orange.json", m_file,
                               std::filesystem::copy_options::overwrite_existing);
    editor::App app(*m_window, options());
    WindowDriver ui(app);
    ASSERT_TRUE(ui.settle());
    ASSERT_EQ(app.document().graph().nodes.size(), 5u);
    ui.click(*app.canvas().headerScreenPos(app.canvasContext(), "shade"));
    ui.moveTo(ImVec2(5, 500));
    ASSERT_TRUE(ui.settle());
    editor::Screenshot shot;
    app.frame(&ui.input(), &shot);
    std::string error;
    ASSERT_TRUE(editor::writeScreenshotPng(std::string(EDITOR_TEST_OUTPUT_DIR) + "/bumpy_orange.png", shot, &error)) << error;
    EXPECT_TRUE(app.preview().compileMessages().empty());
    EXPECT_TRUE(app.preview().renderError().empty()) << app.preview().renderError();
    // Orange: at the centre of the preview red is well above blue.
    const ImVec2 c = editor::probe::find("preview/image")->center();
    const unsigned char* p = &shot.rgba[(static_cast<size_t>(c.y) * static_cast<size_t>(shot.width) + static_cast<size_t>(c.x)) * 4];
    EXPECT_GT(p[0], p[2] + 60) << "expected an orange sphere at the preview's centre";
}

// Version 2 on the canvas: frames under the nodes, a muted node drawn red, M mutes and unmutes
// the selection with real keys (one undo step each), and the preview keeps the same picture
// since muting the tint passes the shading on.
// The Open dialog's path field is focused with its text selected: a typed folder is entered, a
// typed file is opened, and a path to nothing says so and opens nothing.
TEST_F(EditorWindow, TheOpenDialogTakesATypedPath) {
    editor::App app(*m_window, options());
    WindowDriver ui(app);
    ASSERT_TRUE(ui.settle());
    const fs::path other = m_dir / "typed.json";
    fs::copy_file(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / "chrome_sphere.json", other);

    ui.key(GLFW_KEY_O, {GLFW_KEY_LEFT_CONTROL});
    ui.type((m_dir / "nothing_here.json").string());
    ui.key(GLFW_KEY_ENTER);
    EXPECT_EQ(app.document().path(), m_file) << "a path to nothing opens nothing";
    ui.key(GLFW_KEY_ESCAPE);
    ui.frames(3);

    ui.key(GLFW_KEY_O, {GLFW_KEY_LEFT_CONTROL});
    ui.type(other.string());
    ui.key(GLFW_KEY_ENTER);
    ui.frames(3);
    EXPECT_EQ(app.document().path(), other) << app.status();
    ASSERT_TRUE(ui.settle());
}

// Ctrl+X dissolves the selection with real keys: the multiply goes and the output reads the
// checker it passed on; one undo step brings it back.
TEST_F(EditorWindow, CtrlXDissolvesTheSelectionWithRealKeys) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    std::ofstream(m_file) << R"({"format": "shadegraph", "version": 1, "nodes": [
        {"id": "c", "type": "checker", "pos": [0, 0]},
        {"id": "m", "type": "multiply", "pos": [260, 0], "inputs": {"a": {"link": "c.color"}, "b": [0.5, 0.5, 0.5]}},
        {"id": "out", "type": "output", "pos": [520, 0], "inputs": {"color": {"link": "m.value"}}}]})";
    editor::App app(*m_window, options());
    RealInput x(app, *m_window);
    ASSERT_TRUE(x.settle());
    const graph::Graph& g = app.document().graph();
    ASSERT_TRUE(x.run(x.moveTo(*app.canvas().headerScreenPos(app.canvasContext(), "m")) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"key", "ctrl+x"}));
    EXPECT_FALSE(g.find("m"));
    ASSERT_TRUE(linkOf(g, "out", "color"));
    EXPECT_EQ(*linkOf(g, "out", "color"), (graph::Link{"c", "color"}));
    ASSERT_TRUE(x.run({"key", "ctrl+z"}));
    ASSERT_TRUE(g.find("m")) << "one undo step";
    EXPECT_EQ(*linkOf(g, "out", "color"), (graph::Link{"m", "value"}));
    ASSERT_TRUE(x.settle());
}

// G grabs the selection: it follows the mouse until a click places it; Shift+D duplicates the
// selection and grabs the copy, and Escape puts the grabbed copy back where it was made.
TEST_F(EditorWindow, GGrabsAndShiftDDuplicatesAndGrabsWithRealKeys) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    std::ofstream(m_file) << R"({"format": "shadegraph", "version": 1, "nodes": [
        {"id": "c", "type": "checker", "pos": [0, 0]},
        {"id": "out", "type": "output", "pos": [520, 0], "inputs": {"color": {"link": "c.color"}}}]})";
    editor::App app(*m_window, options());
    RealInput x(app, *m_window);
    ASSERT_TRUE(x.settle());
    const graph::Graph& g = app.document().graph();
    const ImVec2 header = *app.canvas().headerScreenPos(app.canvasContext(), "c");
    ASSERT_TRUE(x.run(x.moveTo(header) + std::vector<std::string>{"click", "1"}));
    const float zoom = app.canvas().view().zoom;
    ASSERT_TRUE(x.run({"key", "g"}));
    ASSERT_TRUE(x.run(x.moveTo(ImVec2(header.x + 100, header.y + 50))));
    ASSERT_TRUE(x.run({"click", "1"}));
    EXPECT_NEAR(g.find("c")->pos[0], 100 / zoom, 2 / zoom);
    EXPECT_NEAR(g.find("c")->pos[1], 50 / zoom, 2 / zoom);
    ASSERT_TRUE(x.run({"key", "ctrl+z"}));
    EXPECT_NEAR(g.find("c")->pos[0], 0, 1e-9) << "the grab is one undo step";

    const size_t nodes = g.nodes.size();
    ASSERT_TRUE(x.run(x.moveTo(header) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"key", "shift+d"}));
    ASSERT_EQ(g.nodes.size(), nodes + 1);
    const std::string copy = g.nodes.back().id;
    ASSERT_TRUE(x.run(x.moveTo(ImVec2(header.x + 60, header.y + 200))));
    EXPECT_GT(g.find(copy)->pos[1], 100) << "the copy follows the mouse";
    ASSERT_TRUE(x.run({"key", "Escape"}));
    EXPECT_NEAR(g.find(copy)->pos[0], 0, 1e-6) << "Escape puts it back on top of the original";
    EXPECT_NEAR(g.find(copy)->pos[1], 0, 1e-6);
    EXPECT_NEAR(g.find("c")->pos[0], 0, 1e-9) << "the original never moved";

    // Enter places a grab as a click does; a right click puts it back as Escape does. (The click
    // on the header picks the copy, which lies on top.)
    ASSERT_TRUE(x.run(x.moveTo(header) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"key", "g"}));
    ASSERT_TRUE(x.run(x.moveTo(ImVec2(header.x + 80, header.y))));
    ASSERT_TRUE(x.run({"key", "Return"}));
    ASSERT_TRUE(x.run(x.moveTo(ImVec2(header.x + 200, header.y))));
    EXPECT_NEAR(g.find(copy)->pos[0], 80 / zoom, 2 / zoom) << "Enter placed it";
    const double placed = g.find(copy)->pos[0];
    ASSERT_TRUE(x.run({"key", "g"}));
    ASSERT_TRUE(x.run(x.moveTo(ImVec2(header.x + 260, header.y + 40))));
    EXPECT_GT(g.find(copy)->pos[0], placed + 20 / zoom) << "it follows the mouse";
    ASSERT_TRUE(x.run({"click", "3"}));
    EXPECT_NEAR(g.find(copy)->pos[0], placed, 1e-6) << "a right click puts it back";
    EXPECT_FALSE(app.canvas().menuOpen()) << "and opens no menu";

    // Shift+D and the click that places the copy are one undo step, as in Blender.
    const size_t before = g.nodes.size();
    ASSERT_TRUE(x.run(x.moveTo(header) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"key", "shift+d"}));
    ASSERT_TRUE(x.run(x.moveTo(ImVec2(header.x + 120, header.y + 260))));
    ASSERT_TRUE(x.run({"click", "1"}));
    ASSERT_EQ(g.nodes.size(), before + 1);
    const std::string second = g.nodes.back().id;
    const std::array<double, 2> put = g.find(second)->pos;
    ASSERT_TRUE(x.run({"key", "ctrl+z"}));
    EXPECT_EQ(g.nodes.size(), before) << "one Ctrl+Z takes the placed copy away";
    ASSERT_TRUE(x.run({"key", "ctrl+shift+z"}));
    ASSERT_TRUE(g.find(second));
    EXPECT_EQ(g.find(second)->pos, put) << "redo brings it back where it was placed";
    ASSERT_TRUE(x.settle());
}

// Strokes across links with the right button, as in Blender: Shift+right-drag puts a reroute on
// each link it crosses, Ctrl+right-drag cuts them; each one undo step.
TEST_F(EditorWindow, ShiftRightDragReroutesAndCtrlRightDragCutsLinksWithRealInput) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    std::ofstream(m_file) << R"({"format": "shadegraph", "version": 1, "nodes": [
        {"id": "c", "type": "checker", "pos": [0, 0]},
        {"id": "n", "type": "noise", "pos": [0, 320]},
        {"id": "mix", "type": "mix", "pos": [420, 0], "inputs": {"a": {"link": "c.color"}, "t": {"link": "n.value"}}},
        {"id": "out", "type": "output", "pos": [700, 0], "inputs": {"color": {"link": "mix.value"}}}]})";
    editor::App app(*m_window, options());
    RealInput x(app, *m_window);
    ASSERT_TRUE(x.settle());
    const graph::Graph& g = app.document().graph();
    // A link's curve passes through the middle of its two pins.
    const auto middle = [&](const char* from, const char* output, const char* to, const char* input) {
        const ImVec2 a = *app.canvas().pinScreenPos(app.canvasContext(), from, output, true);
        const ImVec2 b = *app.canvas().pinScreenPos(app.canvasContext(), to, input, false);
        return ImVec2((a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f);
    };
    const auto stroke = [&](const char* modifier, ImVec2 from, ImVec2 to) {
        return x.run(x.moveTo(from)) && x.run({"keydown", modifier}) && x.run({"mousedown", "3"}) &&
               x.run(x.moveTo(ImVec2((from.x + to.x) * 0.5f, (from.y + to.y) * 0.5f))) && x.run(x.moveTo(to)) &&
               x.run({"mouseup", "3"}) && x.run({"keyup", modifier});
    };
    const ImVec2 a = middle("c", "color", "mix", "a");
    const size_t nodes = g.nodes.size();
    ASSERT_TRUE(stroke("shift", ImVec2(a.x - 10, a.y - 30), ImVec2(a.x + 10, a.y + 30)));
    ASSERT_EQ(g.nodes.size(), nodes + 1) << "one reroute, on the one link crossed";
    const graph::Node& reroute = g.nodes.back();
    EXPECT_EQ(reroute.type, "reroute");
    ASSERT_TRUE(linkOf(g, reroute.id, "in"));
    EXPECT_EQ(*linkOf(g, reroute.id, "in"), (graph::Link{"c", "color"}));
    EXPECT_EQ(*linkOf(g, "mix", "a"), (graph::Link{reroute.id, "out"}));
    EXPECT_EQ(*linkOf(g, "mix", "t"), (graph::Link{"n", "value"})) << "the link not crossed is as it was";
    EXPECT_TRUE(app.canvas().selection().count(reroute.id)) << "the new reroute is selected";
    ASSERT_TRUE(x.run({"key", "ctrl+z"}));
    EXPECT_EQ(g.nodes.size(), nodes) << "one undo step";
    EXPECT_EQ(*linkOf(g, "mix", "a"), (graph::Link{"c", "color"}));

    // The knife from above the first link to below the second crosses both.
    const ImVec2 t = middle("n", "value", "mix", "t");
    const float across = std::min(a.x, t.x);
    ASSERT_TRUE(stroke("ctrl", ImVec2(across, std::min(a.y, t.y) - 200), ImVec2(across, std::max(a.y, t.y) + 200)));
    EXPECT_FALSE(linkOf(g, "mix", "a"));
    EXPECT_FALSE(linkOf(g, "mix", "t"));
    EXPECT_EQ(*linkOf(g, "out", "color"), (graph::Link{"mix", "value"})) << "a link the knife did not cross stays";
    ASSERT_TRUE(x.run({"key", "ctrl+z"}));
    EXPECT_EQ(*linkOf(g, "mix", "a"), (graph::Link{"c", "color"})) << "one undo step gives both back";
    EXPECT_EQ(*linkOf(g, "mix", "t"), (graph::Link{"n", "value"}));
    ASSERT_TRUE(x.settle());
}

// A right click opens the canvas's context menu on what is under the mouse, with each action's
// shortcut; Escape closes it, and the menu bar's menus too. A double click on a link puts a
// reroute on it.
TEST_F(EditorWindow, TheContextMenuActsOnWhatWasClickedAndEscapeClosesMenus) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    std::ofstream(m_file) << R"({"format": "shadegraph", "version": 1, "nodes": [
        {"id": "c", "type": "checker", "pos": [0, 0]},
        {"id": "m", "type": "multiply", "pos": [300, 0], "inputs": {"a": {"link": "c.color"}, "b": [0.5, 0.5, 0.5]}},
        {"id": "out", "type": "output", "pos": [600, 0], "inputs": {"color": {"link": "m.value"}}}]})";
    editor::App app(*m_window, options());
    RealInput x(app, *m_window);
    ASSERT_TRUE(x.settle());
    const graph::Graph& g = app.document().graph();
    const auto anyMenuOpen = [] { return ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel); };
    // On a node: it is selected, and Mute mutes it.
    ASSERT_TRUE(x.run(x.moveTo(*app.canvas().headerScreenPos(app.canvasContext(), "m")) + std::vector<std::string>{"click", "3"}));
    ASSERT_TRUE(app.canvas().menuOpen());
    EXPECT_EQ(app.canvas().selection(), (std::set<std::string>{"m"}));
    const std::optional<editor::probe::Rect> mute = editor::probe::find("canvas/menu/Mute");
    ASSERT_TRUE(mute) << "the menu offers Mute";
    ASSERT_TRUE(x.run(x.moveTo(mute->center()) + std::vector<std::string>{"click", "1"}));
    EXPECT_TRUE(g.find("m")->mute);
    EXPECT_FALSE(app.canvas().menuOpen()) << "choosing closes the menu";
    // On empty canvas: Escape closes it, and nothing changed.
    const editor::probe::Rect canvas = *editor::probe::find("canvas");
    const std::string before = graph::serializeGraph(g);
    ASSERT_TRUE(x.run(x.moveTo(ImVec2(canvas.max.x - 40, canvas.max.y - 40)) + std::vector<std::string>{"click", "3"}));
    ASSERT_TRUE(app.canvas().menuOpen());
    ASSERT_TRUE(editor::probe::find("canvas/menu/Add node..."));
    ASSERT_TRUE(x.run({"key", "Escape"}));
    EXPECT_FALSE(app.canvas().menuOpen());
    EXPECT_FALSE(anyMenuOpen());
    EXPECT_EQ(graph::serializeGraph(g), before);
    // The menu bar's File menu closes on Escape too.
    ASSERT_TRUE(x.run(x.moveTo(editor::probe::find("menu/File")->center()) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(anyMenuOpen()) << "the File menu opened";
    ASSERT_TRUE(x.run({"key", "Escape"}));
    EXPECT_FALSE(anyMenuOpen()) << "Escape closes it";
    // A double click on the link from c to m puts a reroute on it.
    const ImVec2 p = *app.canvas().pinScreenPos(app.canvasContext(), "c", "color", true);
    const ImVec2 q = *app.canvas().pinScreenPos(app.canvasContext(), "m", "a", false);
    const size_t nodes = g.nodes.size();
    ASSERT_TRUE(x.run(x.moveTo(ImVec2((p.x + q.x) * 0.5f, (p.y + q.y) * 0.5f)) + std::vector<std::string>{"click", "--repeat", "2", "1"}));
    ASSERT_EQ(g.nodes.size(), nodes + 1);
    EXPECT_EQ(g.nodes.back().type, "reroute");
    EXPECT_EQ(*linkOf(g, "m", "a"), (graph::Link{g.nodes.back().id, "out"}));
    ASSERT_TRUE(x.settle());
}

// The palette: a click places the node in view clear of every other node (two clicks never stack
// two), a drag places it where it is dropped; Shift+A's node is grabbed once placed, as in Blender.
TEST_F(EditorWindow, ThePaletteClicksAndDragsNodesIntoPlaceAndShiftAGrabsTheNewNode) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    std::ofstream(m_file) << R"({"format": "shadegraph", "version": 1, "nodes": [
        {"id": "c", "type": "checker", "pos": [0, 0]},
        {"id": "out", "type": "output", "pos": [300, 0], "inputs": {"color": {"link": "c.color"}}}]})";
    editor::App app(*m_window, options());
    RealInput x(app, *m_window);
    ASSERT_TRUE(x.settle());
    const graph::Graph& g = app.document().graph();
    const editor::probe::Rect canvas = *editor::probe::find("canvas");
    const auto rectOf = [&](const std::string& id) { return *app.canvas().nodeScreenRect(app.canvasContext(), id); };
    const auto overlap = [](const std::pair<ImVec2, ImVec2>& a, const std::pair<ImVec2, ImVec2>& b) {
        return a.first.x < b.second.x && b.first.x < a.second.x && a.first.y < b.second.y && b.first.y < a.second.y;
    };
    // The palette filtered to the noise node (its entry is below the fold otherwise).
    ASSERT_TRUE(x.run(x.moveTo(editor::probe::find("palette/filter")->center()) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"type", "noise"}));
    const std::optional<editor::probe::Rect> noise = editor::probe::find("palette/noise");
    ASSERT_TRUE(noise) << "the palette lists noise";
    for (int click = 0; click < 2; ++click) ASSERT_TRUE(x.run(x.moveTo(noise->center()) + std::vector<std::string>{"click", "1"}));
    ASSERT_EQ(g.nodes.size(), 4u);
    const float zoom = app.canvas().view().zoom;
    for (size_t i = 0; i < g.nodes.size(); ++i) {
        const auto r = rectOf(g.nodes[i].id);
        EXPECT_GE(r.first.x, canvas.min.x - 1) << g.nodes[i].id << " in view";
        EXPECT_LE(r.second.x, canvas.max.x + 1) << g.nodes[i].id << " in view";
        EXPECT_LE(r.second.y, canvas.max.y + 1) << g.nodes[i].id << " in view";
        for (size_t j = 0; j < i; ++j) EXPECT_FALSE(overlap(r, rectOf(g.nodes[j].id))) << g.nodes[i].id << " on " << g.nodes[j].id;
    }
    EXPECT_EQ(app.canvas().view().zoom, zoom) << "a click leaves the view where it was";

    // A drag from the palette to a point of the canvas.
    ASSERT_TRUE(x.run(x.moveTo(editor::probe::find("palette/filter")->center()) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"key", "ctrl+a", "BackSpace"}));
    ASSERT_TRUE(x.run({"type", "mix"}));
    const editor::probe::Rect mixEntry = *editor::probe::find("palette/mix");
    const ImVec2 drop(canvas.min.x + 150, canvas.max.y - 120);
    ASSERT_TRUE(x.run(x.moveTo(mixEntry.center()) + std::vector<std::string>{"mousedown", "1"}));
    for (int step = 1; step <= 4; ++step) {
        const float t = static_cast<float>(step) / 4.0f;
        ASSERT_TRUE(x.run(x.moveTo(ImVec2(mixEntry.center().x + (drop.x - mixEntry.center().x) * t,
                                          mixEntry.center().y + (drop.y - mixEntry.center().y) * t))));
    }
    ASSERT_TRUE(x.run({"mouseup", "1"}));
    ASSERT_EQ(g.nodes.size(), 5u);
    EXPECT_EQ(g.nodes.back().type, "mix");
    const auto mixRect = rectOf(g.nodes.back().id);
    EXPECT_TRUE(drop.x > mixRect.first.x && drop.x < mixRect.second.x && drop.y > mixRect.first.y && drop.y < mixRect.second.y)
        << "the node lies under the point it was dropped on";

    // Shift+A, a type, Enter: the node follows the mouse until a click.
    const ImVec2 at(canvas.min.x + 500, canvas.min.y + 150);
    ASSERT_TRUE(x.run(x.moveTo(at)));
    ASSERT_TRUE(x.run({"key", "shift+a"}));
    ASSERT_TRUE(x.run({"type", "fbm"}));
    ASSERT_TRUE(x.run({"key", "Return"}));
    ASSERT_EQ(g.nodes.size(), 6u);
    const std::string placed = g.nodes.back().id;
    EXPECT_EQ(g.nodes.back().type, "fbm");
    const std::array<double, 2> start = g.find(placed)->pos;
    ASSERT_TRUE(x.run(x.moveTo(ImVec2(at.x + 100, at.y + 60))));
    ASSERT_TRUE(x.run({"click", "1"}));
    EXPECT_NEAR(g.find(placed)->pos[0] - start[0], 100 / zoom, 3 / zoom) << "grabbed: it followed the mouse";
    EXPECT_NEAR(g.find(placed)->pos[1] - start[1], 60 / zoom, 3 / zoom);
    ASSERT_TRUE(x.run(x.moveTo(ImVec2(at.x + 300, at.y + 60))));
    EXPECT_NEAR(g.find(placed)->pos[0] - start[0], 100 / zoom, 3 / zoom) << "the click placed it";
    ASSERT_TRUE(x.run({"key", "ctrl+z"}));
    EXPECT_FALSE(g.find(placed)) << "adding and placing it are one undo step";
    ASSERT_TRUE(x.run({"key", "ctrl+shift+z"}));
    ASSERT_TRUE(g.find(placed));
    EXPECT_NEAR(g.find(placed)->pos[0] - start[0], 100 / zoom, 3 / zoom) << "redo puts it where it was placed";
    ASSERT_TRUE(x.settle());
}

// H collapses the selection to its headers, the pins at its edges and the links still on them;
// H again expands it. A newly opened file starts with nothing collapsed.
TEST_F(EditorWindow, HCollapsesTheSelectionToItsHeaderWithRealKeys) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    std::ofstream(m_file) << R"({"format": "shadegraph", "version": 1, "nodes": [
        {"id": "c", "type": "checker", "pos": [0, 0]},
        {"id": "m", "type": "multiply", "pos": [260, 0], "inputs": {"a": {"link": "c.color"}, "b": [0.5, 0.5, 0.5]}},
        {"id": "out", "type": "output", "pos": [520, 0], "inputs": {"color": {"link": "m.value"}}}]})";
    editor::App app(*m_window, options());
    RealInput x(app, *m_window);
    ASSERT_TRUE(x.settle());
    const float zoom = app.canvas().view().zoom;
    const auto height = [&] {
        const auto r = *app.canvas().nodeScreenRect(app.canvasContext(), "m");
        return (r.second.y - r.first.y) / zoom;
    };
    const float expanded = height();
    ASSERT_TRUE(x.run(x.moveTo(*app.canvas().headerScreenPos(app.canvasContext(), "m")) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"key", "h"}));
    EXPECT_NEAR(height(), editor::kHeaderHeight, 0.5f) << "the header alone";
    const auto rect = *app.canvas().nodeScreenRect(app.canvasContext(), "m");
    const ImVec2 in = *app.canvas().pinScreenPos(app.canvasContext(), "m", "a", false);
    const ImVec2 out = *app.canvas().pinScreenPos(app.canvasContext(), "m", "value", true);
    EXPECT_NEAR(in.x, rect.first.x, 1.0f) << "inputs on the left edge";
    EXPECT_NEAR(out.x, rect.second.x, 1.0f) << "outputs on the right edge";
    EXPECT_TRUE(in.y > rect.first.y && in.y < rect.second.y);
    EXPECT_EQ(app.document().history().canUndo(), false) << "a view change, not an edit of the graph";
    ASSERT_TRUE(x.run({"key", "h"}));
    EXPECT_NEAR(height(), expanded, 0.5f) << "H again expands it";
    ASSERT_TRUE(x.run({"key", "h"}));
    EXPECT_TRUE(app.canvas().collapsed("m"));
    ASSERT_TRUE(x.drop(editor::probe::find("canvas")->center(), {m_file.string()}));  // opens it, as File > Open does
    x.settle();
    EXPECT_FALSE(app.canvas().collapsed("m")) << "a file opened afresh: its nodes are not collapsed for their ids";
    ASSERT_TRUE(x.settle());
}

// Ctrl+Shift+click shows a node's output in the main preview (as Node Wrangler does): the node and
// its pin ringed, the preview saying what it shows; again on the node its next output, on an output
// pin that output, on the output node the material again. A view, not an edit: no undo step.
TEST_F(EditorWindow, CtrlShiftClickShowsANodesOutputInThePreviewWithRealInput) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    std::ofstream(m_file) << R"({"format": "shadegraph", "version": 1, "nodes": [
        {"id": "c", "type": "checker", "pos": [0, 0], "inputs": {"color_a": [0.9, 0.9, 0.9], "color_b": [0.6, 0.6, 0.6]}},
        {"id": "s", "type": "split", "pos": [0, 260], "inputs": {"v": [0.2, 0.4, 0.8, 1.0]}},
        {"id": "m", "type": "multiply", "pos": [260, 0], "inputs": {"a": {"link": "c.color"}, "b": [0.25, 0.25, 0.25]}},
        {"id": "out", "type": "output", "pos": [520, 0], "inputs": {"color": {"link": "m.value"}}}]})";
    editor::App app(*m_window, options());
    RealInput x(app, *m_window);
    ASSERT_TRUE(x.settle());
    const editor::probe::Rect preview = *editor::probe::find("preview/image");
    // The mean of the preview's middle, where the mesh is: what it shows now.
    const auto shown = [&] {
        EXPECT_TRUE(x.settle());
        editor::Screenshot shot;
        app.frame(nullptr, &shot);
        const int r = static_cast<int>((preview.max.x - preview.min.x) * 0.15f);
        const int cx = static_cast<int>(preview.center().x), cy = static_cast<int>(preview.center().y);
        const std::vector<unsigned char> rgb = rgbIn(shot, cx - r, cy - r, cx + r + 1, cy + r + 1);
        double sum = 0.0;
        for (unsigned char c : rgb) sum += c;
        return sum / static_cast<double>(rgb.size());
    };
    const auto ctrlShiftClick = [&](ImVec2 at) {
        return x.run(x.moveTo(at) + std::vector<std::string>{"keydown", "ctrl", "keydown", "shift", "click", "1", "keyup", "shift", "keyup", "ctrl"});
    };
    const double material = shown();
    EXPECT_FALSE(editor::probe::drawnThisFrame("preview/viewed"));

    ASSERT_TRUE(ctrlShiftClick(*app.canvas().headerScreenPos(app.canvasContext(), "c")));
    ASSERT_TRUE(app.viewed());
    EXPECT_EQ(app.viewed()->node, "c");
    EXPECT_EQ(app.viewed()->output, "color");
    const double checker = shown();
    EXPECT_TRUE(editor::probe::drawnThisFrame("preview/viewed")) << "the preview says what it shows";
    EXPECT_TRUE(editor::probe::drawnThisFrame("canvas/viewed/c")) << "the viewed node is marked";
    EXPECT_GT(checker, material + 40.0) << "the checker itself, four times the material's light";
    EXPECT_FALSE(app.document().history().canUndo()) << "a view, not an edit";

    // The split's outputs in turn: x (0.2), then y (0.4) on the next click; z (0.8) by its pin.
    ASSERT_TRUE(ctrlShiftClick(*app.canvas().headerScreenPos(app.canvasContext(), "s")));
    EXPECT_EQ(app.viewed()->output, "x");
    const double sx = shown();
    ASSERT_TRUE(ctrlShiftClick(*app.canvas().headerScreenPos(app.canvasContext(), "s")));
    EXPECT_EQ(app.viewed()->output, "y");
    const double sy = shown();
    ASSERT_TRUE(ctrlShiftClick(*app.canvas().pinScreenPos(app.canvasContext(), "s", "z", true)));
    EXPECT_EQ(app.viewed()->output, "z");
    const double sz = shown();
    EXPECT_LT(sx + 20.0, sy);
    EXPECT_LT(sy + 20.0, sz) << "each output's own grey";

    // The output node: the material again, pixel for pixel as before.
    ASSERT_TRUE(ctrlShiftClick(*app.canvas().headerScreenPos(app.canvasContext(), "out")));
    EXPECT_FALSE(app.viewed());
    EXPECT_NEAR(shown(), material, 1.0);
    EXPECT_FALSE(editor::probe::drawnThisFrame("preview/viewed"));
    EXPECT_FALSE(editor::probe::drawnThisFrame("canvas/viewed/c"));

    // A viewed node deleted: the material again.
    ASSERT_TRUE(ctrlShiftClick(*app.canvas().headerScreenPos(app.canvasContext(), "c")));
    ASSERT_TRUE(app.viewed());
    ASSERT_TRUE(x.run(x.moveTo(*app.canvas().headerScreenPos(app.canvasContext(), "c")) + std::vector<std::string>{"click", "1", "key", "x"}));
    EXPECT_FALSE(app.viewed()) << "its node is gone";
    ASSERT_TRUE(x.settle());
}

// "Save group to library" from the inspector of a selected instance: a library folder added in the
// dialog (kept in the preferences), the group written there as a group file, the library reloaded
// (its copy and the file's are the same group: no warning). The next editor finds the folder in
// its preferences; Edit > Preferences removes it.
TEST_F(EditorWindow, SaveGroupToLibraryAddsAFolderToThePreferencesAndWritesTheGroupWithRealInput) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    fs::copy_file(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / "grouped_orange.json", m_file, fs::copy_options::overwrite_existing);
    const fs::path lib = m_dir / "lib";
    fs::create_directories(lib);
    {
        editor::App app(*m_window, options());
        RealInput x(app, *m_window);
        ASSERT_TRUE(x.settle());
        ASSERT_TRUE(x.run(x.moveTo(*app.canvas().headerScreenPos(app.canvasContext(), "coarse")) + std::vector<std::string>{"click", "1"}));
        ASSERT_TRUE(editor::probe::drawnThisFrame("inspector/save_group")) << "a selected instance offers it";
        ASSERT_TRUE(x.run(x.moveTo(centre("inspector/save_group")) + std::vector<std::string>{"click", "1"}));
        ASSERT_TRUE(editor::probe::drawnThisFrame("save_group/add_folder")) << "the dialog is open";
        ASSERT_TRUE(x.run(x.moveTo(centre("save_group/add_folder")) + std::vector<std::string>{"click", "1"}));
        ASSERT_TRUE(x.run({"type", lib.string()}));
        ASSERT_TRUE(x.run({"key", "Return"}));
        EXPECT_EQ(editor::Preferences(m_dir / "config").libraryFolders(), std::vector<std::string>{lib.string()})
            << "the folder is kept in the preferences";
        ASSERT_TRUE(x.run(x.moveTo(centre("save_group/save")) + std::vector<std::string>{"click", "1"}));
        ASSERT_TRUE(fs::exists(lib / "orange_skin.json")) << app.status();
        EXPECT_NE(app.status().find("the palette lists it"), std::string::npos) << app.status();
        const graph::Library read = graph::loadLibrary({lib});
        EXPECT_TRUE(read.problems.empty());
        ASSERT_EQ(read.groups.size(), 1u);
        EXPECT_EQ(read.groups[0].name, "orange_skin");
        EXPECT_FALSE(app.document().dirty()) << "saving to a library leaves the file's own copy alone";
        ASSERT_TRUE(x.settle());
    }
    // A new editor: the folder from its preferences, the group in a new graph's palette.
    editor::App app(*m_window, options());
    RealInput x(app, *m_window);
    ASSERT_TRUE(x.settle());
    ASSERT_TRUE(x.run({"key", "ctrl+n"}));
    ASSERT_TRUE(x.settle());
    EXPECT_TRUE(app.document().graph().findGroup("orange_skin")) << "the library's group, for the new graph";
    EXPECT_TRUE(editor::probe::drawnThisFrame("palette/orange_skin")) << "in the palette";
    // Edit > Preferences: the folder listed, and removed.
    ASSERT_TRUE(x.run(x.moveTo(editor::probe::find("menu/Edit")->center()) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run(x.moveTo(centre("menu/Edit/Preferences")) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(editor::probe::drawnThisFrame("preferences/remove/0")) << "the preferences list the folder";
    ASSERT_TRUE(x.run(x.moveTo(centre("preferences/remove/0")) + std::vector<std::string>{"click", "1"}));
    EXPECT_TRUE(editor::Preferences(m_dir / "config").libraryFolders().empty());
    EXPECT_FALSE(editor::probe::drawnThisFrame("preferences/remove/0"));
    ASSERT_TRUE(x.settle());
}

// Files dropped through the X server as a file manager drops them (XDND, not xdotool): a graph
// file is opened, a mesh file becomes the preview's mesh (one undo step), an image a texture node.
TEST_F(EditorWindow, DroppedFilesOpenAGraphUseAMeshAndAddATexture) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    editor::App app(*m_window, options());
    RealInput x(app, *m_window);
    ASSERT_TRUE(x.settle());
    const fs::path other = m_dir / "chrome.json", mesh = m_dir / "triangle.obj";
    fs::copy_file(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / "chrome_sphere.json", other);
    std::ofstream(mesh) << "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0.5 1\nf 1/1 2/2 3/3\n";
    const ImVec2 onCanvas(700, 450);

    ASSERT_TRUE(x.drop(onCanvas, {other.string()}));
    EXPECT_EQ(app.document().path(), other) << app.status();
    ASSERT_TRUE(x.drop(onCanvas, {mesh.string()}));
    EXPECT_EQ(app.document().graph().preview.mesh, "triangle.obj") << app.status();
    EXPECT_NE(app.status().find("triangle.obj"), std::string::npos) << app.status();
    ASSERT_TRUE(x.settle());
    ASSERT_TRUE(x.run({"key", "ctrl+z"}));
    EXPECT_EQ(app.document().graph().preview.mesh, "sphere") << "the mesh drop is one undo step";

    const fs::path image = fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / "textures" / "checker.png";
    const size_t before = app.document().graph().nodes.size();
    ASSERT_TRUE(x.drop(onCanvas, {image.string()}));
    ASSERT_EQ(app.document().graph().nodes.size(), before + 1) << app.status();
    const graph::Node& added = app.document().graph().nodes.back();
    EXPECT_EQ(added.type, "texture");
    const graph::Json* file = added.setting("file");
    ASSERT_TRUE(file && file->is_string());
    EXPECT_EQ(fs::path(file->get<std::string>()).filename(), "checker.png");
    ASSERT_TRUE(x.settle());
}

TEST_F(EditorWindow, FramesShowAndMTogglesMuteWithRealKeys) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    std::filesystem::copy_file(std::filesystem::path(SHADEGRAPH_SOURCE_DIR) / "examples" / "organised_orange.json", m_file,
                               std::filesystem::copy_options::overwrite_existing);
    editor::App app(*m_window, options());
    RealInput x(app, *m_window);
    ASSERT_TRUE(x.settle());
    const graph::Graph& g = app.document().graph();
    EXPECT_TRUE(editor::probe::find("canvas/frame/skin")) << "the frame is drawn";
    EXPECT_TRUE(editor::probe::find("canvas/muted/tint")) << "the muted node is drawn as muted";
    editor::Screenshot shot;
    app.frame(nullptr, &shot);
    std::string error;
    ASSERT_TRUE(editor::writeScreenshotPng(std::string(EDITOR_TEST_OUTPUT_DIR) + "/organised_orange.png", shot, &error)) << error;
    ASSERT_TRUE(x.run(x.moveTo(*app.canvas().headerScreenPos(app.canvasContext(), "tint")) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"key", "m"}));
    EXPECT_FALSE(g.find("tint")->mute) << "M on a muted selection unmutes it";
    ASSERT_TRUE(x.run({"key", "m"}));
    EXPECT_TRUE(g.find("tint")->mute) << "and M again mutes it";
    ASSERT_TRUE(x.run({"key", "ctrl+z"}));
    EXPECT_FALSE(g.find("tint")->mute) << "each is one undo step";
    ASSERT_TRUE(x.settle());
    ASSERT_TRUE(x.run({"key", "ctrl+s"}));
    EXPECT_EQ(readFile(m_file), graph::serializeGraph(g));
    EXPECT_NE(readFile(m_file).find("\"frames\""), std::string::npos) << "frames survive the save";
    EXPECT_EQ(readFile(m_file).find("\"mute\""), std::string::npos) << "no node is muted now";
}

// Ctrl+J frames the selection; dragging the frame moves it with its nodes (one undo step); a
// node dragged out of it leaves it. Real keys and a real mouse.
TEST_F(EditorWindow, CtrlJFramesTheSelectionAndAFrameMovesItsNodes) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    editor::App app(*m_window, options());
    RealInput x(app, *m_window);
    ASSERT_TRUE(x.settle());
    const graph::Graph& g = app.document().graph();
    ASSERT_TRUE(x.run(x.moveTo(*app.canvas().headerScreenPos(app.canvasContext(), "base")) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"keydown", "shift"}));
    ASSERT_TRUE(x.run(x.moveTo(*app.canvas().headerScreenPos(app.canvasContext(), "shade")) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"keyup", "shift"}));
    ASSERT_EQ(app.canvas().selection().size(), 2u);
    ASSERT_TRUE(x.run({"key", "ctrl+j"}));
    ASSERT_EQ(g.frames.size(), 1u) << "Ctrl+J made a frame";
    EXPECT_EQ(g.find("base")->frame, g.frames[0].id);
    EXPECT_EQ(g.find("shade")->frame, g.frames[0].id);
    EXPECT_EQ(g.find("out")->frame, "");
    EXPECT_EQ(app.canvas().selectedFrame(), g.frames[0].id);
    EXPECT_TRUE(editor::probe::find("inspector/frame/" + g.frames[0].id)) << "the inspector edits the selected frame";
    editor::Screenshot shot;
    app.frame(nullptr, &shot);
    std::string error;
    ASSERT_TRUE(editor::writeScreenshotPng(std::string(EDITOR_TEST_OUTPUT_DIR) + "/frame_selection.png", shot, &error)) << error;

    // Drag the frame by its label strip: it and its two nodes move, the output stays.
    ASSERT_TRUE(x.settle());
    const std::optional<editor::probe::Rect> frameRect = editor::probe::find("canvas/frame/" + g.frames[0].id);
    ASSERT_TRUE(frameRect);
    const ImVec2 grip(frameRect->min.x + 6, frameRect->min.y + 6);
    const auto base = g.find("base")->pos, out = g.find("out")->pos;
    ASSERT_TRUE(x.run(x.moveTo(grip) + std::vector<std::string>{"mousedown", "1"}));
    for (int i = 1; i <= 6; ++i) ASSERT_TRUE(x.run(x.moveTo(ImVec2(grip.x + 20.0f * static_cast<float>(i), grip.y + 10.0f * static_cast<float>(i))), 1));
    ASSERT_TRUE(x.run({"mouseup", "1"}));
    EXPECT_GT(g.find("base")->pos[0], base[0] + 50) << "the frame's nodes moved with it";
    EXPECT_EQ(g.find("out")->pos, out);
    ASSERT_TRUE(x.run({"key", "ctrl+z"}));
    EXPECT_EQ(g.find("base")->pos, base) << "the whole drag is one undo step";
    EXPECT_EQ(g.frames.size(), 1u);

    // A node dragged far out of the frame leaves it.
    ASSERT_TRUE(x.settle());
    const ImVec2 from = *app.canvas().headerScreenPos(app.canvasContext(), "shade");
    ASSERT_TRUE(x.run(x.moveTo(from) + std::vector<std::string>{"mousedown", "1"}));
    for (int i = 1; i <= 8; ++i) ASSERT_TRUE(x.run(x.moveTo(ImVec2(from.x, from.y + 40.0f * static_cast<float>(i))), 1));
    ASSERT_TRUE(x.run({"mouseup", "1"}));
    EXPECT_EQ(g.find("shade")->frame, "") << "dragged out, it is in no frame";
    EXPECT_EQ(g.find("base")->frame, g.frames[0].id);
}

}  // namespace

// Ctrl+G groups the selection, Tab enters the group (an edit there is the group's, one undo
// step), Tab leaves it, Alt+G ungroups; the save holds the group while it exists. Real keys.
TEST_F(EditorWindow, CtrlGGroupsTabEntersAndLeavesAltGUngroupsWithRealKeys) {
    ASSERT_TRUE(RealInput::available()) << "xdotool is not installed (Debian package xdotool; run scripts/setup.sh)";
    std::filesystem::copy_file(std::filesystem::path(SHADEGRAPH_SOURCE_DIR) / "examples" / "bumpy_orange.json", m_file,
                               std::filesystem::copy_options::overwrite_existing);
    editor::App app(*m_window, options());
    RealInput x(app, *m_window);
    ASSERT_TRUE(x.settle());
    const graph::Graph& g = app.document().graph();
    ASSERT_TRUE(x.run(x.moveTo(*app.canvas().headerScreenPos(app.canvasContext(), "bump")) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"keydown", "shift"}));
    ASSERT_TRUE(x.run(x.moveTo(*app.canvas().headerScreenPos(app.canvasContext(), "n")) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"keyup", "shift"}));
    ASSERT_TRUE(x.run({"key", "ctrl+g"}));
    ASSERT_EQ(g.groups.size(), 1u) << "Ctrl+G made a group";
    EXPECT_FALSE(g.find("n")) << "its nodes left the graph";
    EXPECT_TRUE(g.findGroup("group"));
    ASSERT_TRUE(g.find("group"));
    EXPECT_EQ(app.canvas().selection(), std::set<std::string>{"group"}) << "the instance is selected";
    ASSERT_TRUE(x.settle());
    ASSERT_TRUE(x.run(x.moveTo(*app.canvas().headerScreenPos(app.canvasContext(), "group")) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"key", "Tab"}));
    ASSERT_TRUE(x.settle());
    ASSERT_TRUE(app.canvasContext().inGroup) << "Tab on an instance enters its group";
    ASSERT_TRUE(app.canvasContext().graph.find("group_input")) << "the canvas shows the group's nodes";
    editor::Screenshot shot;
    app.frame(nullptr, &shot);
    std::string error;
    ASSERT_TRUE(editor::writeScreenshotPng(std::string(EDITOR_TEST_OUTPUT_DIR) + "/inside_group.png", shot, &error)) << error;
    // Inside, the group's nodes have thumbnails (of the instance entered through) and
    // Ctrl+Shift+click shows one's output in the preview; leaving the group shows the material.
    EXPECT_TRUE(app.canvasContext().thumbnails);
    EXPECT_TRUE(app.canvasContext().thumbnail("n")) << "the noise inside has its picture";
    EXPECT_TRUE(app.canvasContext().thumbnail("bump"));
    EXPECT_FALSE(app.canvasContext().thumbnail("group_input")) << "the boundary has none";
    ASSERT_TRUE(x.run(x.moveTo(*app.canvas().headerScreenPos(app.canvasContext(), "n")) +
                      std::vector<std::string>{"keydown", "ctrl", "keydown", "shift", "click", "1", "keyup", "shift", "keyup", "ctrl"}));
    ASSERT_TRUE(app.viewed()) << app.status();
    ASSERT_TRUE(x.settle());
    EXPECT_TRUE(editor::probe::drawnThisFrame("preview/viewed"));
    EXPECT_TRUE(editor::probe::drawnThisFrame("canvas/viewed/n")) << "ringed on the group's canvas";
    ASSERT_TRUE(x.run(x.moveTo(*app.canvas().headerScreenPos(app.canvasContext(), "group_output")) +
                      std::vector<std::string>{"keydown", "ctrl", "keydown", "shift", "click", "1", "keyup", "shift", "keyup", "ctrl"}));
    EXPECT_FALSE(app.viewed()) << "the group's output node: the material again";
    ASSERT_TRUE(x.run(x.moveTo(*app.canvas().headerScreenPos(app.canvasContext(), "n")) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"key", "m"}));
    auto inner = [&](const std::string& id) -> const graph::Node* {
        for (const graph::Node& n : g.findGroup("group")->nodes)
            if (n.id == id) return &n;
        return nullptr;
    };
    ASSERT_TRUE(inner("n"));
    EXPECT_TRUE(inner("n")->mute) << "M inside the group mutes the group's node";
    ASSERT_TRUE(x.run({"key", "ctrl+z"}));
    EXPECT_FALSE(inner("n")->mute) << "one undo step";
    // Ctrl+G inside the group: a group of some of its nodes, the instance among them (every
    // instance of the outer group has it); one undo step. Alt+G there ungroups it again.
    ASSERT_TRUE(x.run(x.moveTo(*app.canvas().headerScreenPos(app.canvasContext(), "n")) + std::vector<std::string>{"click", "1"}));
    ASSERT_TRUE(x.run({"key", "ctrl+g"}));
    ASSERT_EQ(g.groups.size(), 2u) << app.status();
    EXPECT_FALSE(inner("n")) << "n went into the new group";
    EXPECT_TRUE(inner("group_2")) << "its instance is among the group's nodes";
    EXPECT_TRUE(app.canvasContext().graph.find("group_2")) << "and on the canvas";
    EXPECT_EQ(app.canvas().selection(), std::set<std::string>{"group_2"});
    ASSERT_TRUE(x.run({"key", "alt+g"}));
    EXPECT_EQ(g.groups.size(), 1u) << app.status();
    EXPECT_TRUE(inner("n")) << "Alt+G inside put it back";
    ASSERT_TRUE(x.run({"key", "ctrl+z"}));
    ASSERT_TRUE(x.run({"key", "ctrl+z"}));
    EXPECT_EQ(g.groups.size(), 1u);
    EXPECT_TRUE(inner("n")) << "two undo steps, back to before Ctrl+G";
    EXPECT_FALSE(g.findGroup("group_2"));
    ASSERT_TRUE(x.settle());
    ASSERT_TRUE(x.run({"key", "Tab"}));
    ASSERT_TRUE(x.settle());
    EXPECT_FALSE(app.canvasContext().inGroup) << "Tab leaves the group";
    EXPECT_EQ(app.canvas().selection(), std::set<std::string>{"group"}) << "with the instance selected";
    // Ctrl+Alt+G, and the inspector's button: the group shown with nothing selected, where the
    // inspector edits its interface.
    const std::string firstOutput = g.findGroup("group")->outputs.front().name;
    ASSERT_TRUE(x.run({"key", "ctrl+alt+g"}));
    EXPECT_TRUE(app.canvasContext().inGroup) << "Ctrl+Alt+G entered the instance's group";
    EXPECT_TRUE(app.canvas().selection().empty());
    EXPECT_TRUE(editor::probe::find("group_interface/output/" + firstOutput)) << "the inspector shows the interface";
    ASSERT_TRUE(x.run({"key", "Tab"}));
    ASSERT_TRUE(editor::probe::find("inspector/edit_interface")) << "a selected instance offers its interface";
    ASSERT_TRUE(x.run(x.moveTo(centre("inspector/edit_interface")) + std::vector<std::string>{"click", "1"}));
    EXPECT_TRUE(app.canvasContext().inGroup) << "the button entered the group";
    EXPECT_TRUE(editor::probe::find("group_interface/output/" + firstOutput));
    ASSERT_TRUE(x.run(x.moveTo(editor::probe::find("canvas")->center()) + std::vector<std::string>{"key", "Tab"}));
    EXPECT_FALSE(app.canvasContext().inGroup);
    EXPECT_FALSE(ImGui::GetIO().WantTextInput) << "Tab after a click in the inspector put the keyboard in a text field";
    ASSERT_TRUE(x.run({"key", "ctrl+s"}));
    EXPECT_EQ(readFile(m_file), graph::serializeGraph(g));
    EXPECT_NE(readFile(m_file).find("\"groups\""), std::string::npos);
    ASSERT_TRUE(x.run({"key", "alt+g"}));
    EXPECT_TRUE(g.groups.empty()) << "Alt+G ungrouped the only instance";
    EXPECT_TRUE(g.find("n") && g.find("bump") && g.find("uv"));
    EXPECT_EQ(graph::formatVersionNeeded(g), 1);
}
