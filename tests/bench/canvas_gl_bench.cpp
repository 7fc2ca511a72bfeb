// The canvas frame drawn for real (issue 10): the editor's whole frame, ImGui's draw lists through
// the GL 3 backend on llvmpipe, thumbnails on, in a window under X (run it with xvfb-run), while the
// view pans so that no frame looks like the one before. 200, 1,000 and 10,000 nodes, framed as the
// editor frames a graph it opens. The render worker meanwhile draws the thumbnails that come on
// screen, on the other core, as it would for a user. Reports and never fails.
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include <time.h>
#include <unistd.h>

#include <benchmark/benchmark.h>
#include <imgui.h>

#include "editor/app.h"
#include "editor/window.h"
#include "graph/json_io.h"
#include "tests/bench/graph_factory.h"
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

}  // namespace

int main(int argc, char** argv) {
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);  // as on CI: llvmpipe
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
