// The canvas frame drawn for real (issue 10): the editor's whole frame, ImGui's draw lists through
// the GL 3 backend on llvmpipe, thumbnails on, in a window under X (run it with xvfb-run), while the
// view pans so that no frame looks like the one before. 200, 1,000 and 10,000 nodes, framed as the
// editor frames a graph it opens. The render worker meanwhile draws the thumbnails that come on
// screen, on the other core, as it would for a user. Reports and never fails.
//
// EditFrames (issue 10's "no UI frame blocked"): the same editor on every example and on grids of
// 200 and 1,000 nodes, a topology edit (the node feeding the output muted, then unmuted by undo)
// and every frame until the preview and the thumbnails show it, timed: the worst frame is what a
// user feels as a stall.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <time.h>
#include <unistd.h>

#include <benchmark/benchmark.h>
#include <imgui.h>

#include "editor/app.h"
#include "editor/window.h"
#include "graph/commands.h"
#include "graph/json_io.h"
#include "tests/bench/graph_factory.h"
#include "tests/support/test_paths.h"
#include "window_driver.h"

namespace {

namespace fs = std::filesystem;

double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

// The last frame's ImGui draw commands: one glDrawElements each, llvmpipe's cost per call.
size_t drawCommands() {
    const ImDrawData* data = ImGui::GetDrawData();
    size_t count = 0;
    for (int i = 0; data && i < data->CmdListsCount; ++i) count += static_cast<size_t>(data->CmdLists[i]->CmdBuffer.Size);
    return count;
}

// The pixels the last frame's triangles cover (clipped to their scissor rectangles), in window areas:
// llvmpipe shades each of them, so this is the frame's fragment work.
double coveredAreas() {
    const ImDrawData* data = ImGui::GetDrawData();
    if (!data) return 0.0;
    double area = 0.0;
    for (int l = 0; l < data->CmdListsCount; ++l) {
        const ImDrawList* list = data->CmdLists[l];
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            if (cmd.UserCallback) continue;
            for (unsigned i = 0; i + 2 < cmd.ElemCount; i += 3) {
                const ImVec2 a = list->VtxBuffer[list->IdxBuffer[cmd.IdxOffset + i] + cmd.VtxOffset].pos;
                const ImVec2 b = list->VtxBuffer[list->IdxBuffer[cmd.IdxOffset + i + 1] + cmd.VtxOffset].pos;
                const ImVec2 c = list->VtxBuffer[list->IdxBuffer[cmd.IdxOffset + i + 2] + cmd.VtxOffset].pos;
                // A triangle's area, bounded by its clip rectangle's (enough for a rectangle's halves).
                const double tri = 0.5 * std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
                const double clip = std::max(0.0f, cmd.ClipRect.z - cmd.ClipRect.x) * std::max(0.0f, cmd.ClipRect.w - cmd.ClipRect.y);
                area += std::min(tri, clip);
            }
        }
    }
    return area / (static_cast<double>(data->DisplaySize.x) * data->DisplaySize.y);
}

void CanvasFrameGl(benchmark::State& state) {
    const fs::path dir = fs::temp_directory_path() / ("shadegraph_canvas_bench_" + std::to_string(::getpid()));
    fs::create_directories(dir / "config");
    std::string error;
    if (!graph::saveGraphFile(bench::gridGraph(static_cast<int>(state.range(0))), dir / "graph.json", &error)) {
        state.SkipWithError(error.c_str());
        return;
    }
    std::unique_ptr<editor::Window> window = editor::Window::create(1600, 1000, &error);
    if (!window) {
        state.SkipWithError(("no window (run under xvfb-run): " + error).c_str());
        return;
    }
    window->setVsync(false);
    {
        editor::AppOptions options;
        options.file = (dir / "graph.json").string();
        options.configDir = dir / "config";
        editor::App app(*window, options);
        editor_test::WindowDriver ui(app);
        ui.frames(3);          // opened and framed
        // The preview and the thumbnails on screen, so that the frames measured are the canvas's
        // own and not shared with the worker drawing thumbnails (a large graph's take minutes).
        ui.settle(state.range(0) >= 1000 ? 240.0 : 30.0);
        editor::SyntheticInput& input = ui.input();
        const ImVec2 centre(500, 500);
        input.mouse = centre;
        ui.frames(1);
        input.buttons[2] = true;  // the middle button pans
        ui.frames(1);
        int frame = 0;
        size_t commands = 0;
        const double cpuStart = processCpuMs();
        for (auto _ : state) {
            // Back and forth by 40 px: every frame a new picture, the same nodes on average.
            const float dx = static_cast<float>((frame++ % 20) < 10 ? 4 : -4);
            input.mouse = ImVec2(input.mouse.x + dx, input.mouse.y);
            app.frame(&input);
            commands = drawCommands();
        }
        state.counters["covered_areas"] = coveredAreas();
        input.buttons[2] = false;
        ui.frames(1);
        // Every thread's CPU (llvmpipe's rasterizer threads, the worker's while it still draws
        // thumbnails): a measure that a busy machine spoils less than time.
        state.counters["process_cpu_ms"] = (processCpuMs() - cpuStart) / static_cast<double>(state.iterations());
        state.counters["draw_cmds"] = static_cast<double>(commands);  // GL draw calls a frame
        state.counters["rendering"] = app.rendering() ? 1 : 0;  // the worker still had thumbnails to draw
    }
    window.reset();
    fs::remove_all(dir);
}
BENCHMARK(CanvasFrameGl)->Arg(3)->Arg(200)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(120)->UseRealTime();

// Opens `file` in the real editor, waits for its pictures, then `steps` times mutes the node feeding
// the output (or undoes that) and runs frames until the preview and the thumbnails are current.
void runEdits(benchmark::State& state, const fs::path& file, int steps) {
    const fs::path dir = fs::temp_directory_path() / ("shadegraph_edit_frames_" + std::to_string(::getpid()));
    fs::create_directories(dir / "config");
    std::string error;
    std::unique_ptr<editor::Window> window = editor::Window::create(1600, 1000, &error);
    if (!window) {
        state.SkipWithError(("no window (run under xvfb-run): " + error).c_str());
        return;
    }
    window->setVsync(false);
    std::vector<double> wall, cpu;
    double toPicture = 0.0;
    {
        editor::AppOptions options;
        options.file = file.string();
        options.configDir = dir / "config";
        editor::App app(*window, options);
        editor_test::WindowDriver ui(app);
        ui.frames(3);
        if (!ui.settle(120.0)) return state.SkipWithError("the first pictures took over 2 minutes");
        const graph::Node* feeding = bench::feedingTheOutput(app.document().graph());
        if (!feeding) return state.SkipWithError("no node feeds the output");
        const std::string fed = feeding->id;
        for (auto _ : state) {
            for (int step = 0; step < steps; ++step) {
                ui.frameSeconds().clear();
                ui.frameCpuSeconds().clear();
                if (step % 2 == 0) app.document().execute(graph::setMute({fed}, true));
                else app.document().undo();
                const auto start = std::chrono::steady_clock::now();
                if (!ui.settle(120.0)) return state.SkipWithError("an edit's pictures took over 2 minutes");
                toPicture += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                wall.insert(wall.end(), ui.frameSeconds().begin(), ui.frameSeconds().end());
                cpu.insert(cpu.end(), ui.frameCpuSeconds().begin(), ui.frameCpuSeconds().end());
            }
        }
    }
    window.reset();
    fs::remove_all(dir);
    if (wall.empty()) return;
    const double runs = static_cast<double>(state.iterations()) * steps;
    std::vector<double> sorted = wall;
    std::sort(sorted.begin(), sorted.end());
    state.counters["worst_frame_ms"] = sorted.back() * 1e3;
    state.counters["median_frame_ms"] = sorted[sorted.size() / 2] * 1e3;
    state.counters["worst_ui_cpu_ms"] = *std::max_element(cpu.begin(), cpu.end()) * 1e3;
    state.counters["frames_over_33ms"] =
        static_cast<double>(std::count_if(wall.begin(), wall.end(), [](double s) { return s > 0.033; }));
    state.counters["edit_to_pictures_ms"] = toPicture / runs * 1e3;
}

void EditFramesExample(benchmark::State& state, const std::string& file) {
    runEdits(state, testing_support::examplesDir() / file, 6);
}

void EditFramesGrid(benchmark::State& state) {
    const fs::path file = fs::temp_directory_path() / ("shadegraph_edit_grid_" + std::to_string(::getpid()) + ".json");
    std::string error;
    if (!graph::saveGraphFile(bench::gridGraph(static_cast<int>(state.range(0))), file, &error))
        return state.SkipWithError(error.c_str());
    runEdits(state, file, 2);
    fs::remove(file);
}
BENCHMARK(EditFramesGrid)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);  // as on CI: llvmpipe
    for (const std::string& file : testing_support::exampleFiles())
        benchmark::RegisterBenchmark(("EditFrames/" + testing_support::testName(file)).c_str(), EditFramesExample, file)
            ->Unit(benchmark::kMillisecond)
            ->Iterations(1)
            ->UseRealTime();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
