// `shadegraph render`: one GL context and one program cache for the whole batch; a graph that
// fails is reported and the batch goes on.
#include "cli/render_command.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <map>
#include <unistd.h>

#include "cli/commands.h"
#include "codegen/codegen.h"
#include "graph/json_io.h"
#include "graph/validate.h"
#include "render/egl_context.h"
#include "render/image_output.h"
#include "render/renderer.h"

namespace cli {

namespace fs = std::filesystem;

namespace {

bool isImagePath(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".exr";
}

// Renders one graph; returns an exit code and prints what went wrong.
int renderOne(const std::string& file, const fs::path& target, const RenderArgs& args, render::Renderer& renderer) {
    graph::LoadResult loaded = graph::loadGraphFile(file);
    std::vector<graph::Diagnostic> problems = loaded.diagnostics;
    if (loaded.ok()) problems = graph::validateGraph(loaded.graph, graph::NodeRegistry::builtin());
    if (loaded.ok() && args.confine) {
        const std::vector<graph::Diagnostic> outside = graph::checkConfinement(loaded.graph, graph::NodeRegistry::builtin());
        problems.insert(problems.end(), outside.begin(), outside.end());
    }
    if (args.mesh) {
        const auto& names = graph::meshNames();
        if (std::find(names.begin(), names.end(), *args.mesh) == names.end()) {
            std::fprintf(stderr, "error: unknown --mesh \"%s\" (expected one of: sphere, plane, cube, torus)\n", args.mesh->c_str());
            return kUsage;
        }
        loaded.graph.preview.mesh = *args.mesh;
    }
    codegen::Result generated;
    if (!graph::hasErrors(problems)) {
        generated = codegen::generate(loaded.graph, graph::NodeRegistry::builtin());
        problems.insert(problems.end(), generated.diagnostics.begin(), generated.diagnostics.end());
    }
    for (auto d : problems) {
        if (d.file.empty()) d.file = file;
        std::fprintf(stderr, "%s\n", d.format().c_str());
    }
    if (graph::hasErrors(problems)) return kInvalid;

    render::RenderSettings settings;
    settings.width = settings.height = args.size;
    settings.samples = args.samples;
    settings.detail = loaded.graph.preview.detail == "coarse" ? render::MeshDetail::Coarse : render::MeshDetail::Fine;
    std::string error;
    auto image = renderer.render(generated.program, loaded.graph.preview, settings, &error);
    if (!image) {
        std::fprintf(stderr, "%s: error: %s\n", file.c_str(), error.c_str());
        // Shaders that do not build (custom code the driver refuses) and textures are the graph's.
        return renderer.lastFailureIsTheGraphs() ? kInvalid : kSystem;
    }
    for (const codegen::SamplerInfo& sampler : generated.program.samplers) {
        const std::string note = renderer.textures().anisotropyNote(sampler.node, std::atoi(sampler.anisotropy.c_str()));
        if (!note.empty()) std::fprintf(stderr, "%s: warning: %s\n", file.c_str(), note.c_str());
    }
    if (!render::writeImage(target.string(), *image, &error)) {
        std::fprintf(stderr, "%s: error: %s\n", file.c_str(), error.c_str());
        return kSystem;
    }
    return kOk;
}

}  // namespace

int runRender(const RenderArgs& args) {
    const bool toFile = isImagePath(args.output);
    if (toFile && args.graphs.size() != 1) {
        std::fprintf(stderr, "error: -o %s names one image, but %zu graphs were given; give a folder\n", args.output.c_str(),
                     args.graphs.size());
        return kUsage;
    }
    if (args.size < 1 || args.size > 8192) {
        std::fprintf(stderr, "error: --size must be between 1 and 8192\n");
        return kUsage;
    }
    if (args.samples < 1 || (args.samples & (args.samples - 1)) != 0) {
        std::fprintf(stderr, "error: --samples must be a power of two (1 for none, 2, 4, 8, ...), got %d\n", args.samples);
        return kUsage;
    }
    // Two graphs with one file name would write one image: say so before rendering anything.
    if (!toFile) {
        std::map<fs::path, std::string> writers;
        for (const std::string& file : args.graphs) {
            const fs::path target = fs::path(args.output) / (fs::path(file).stem().string() + "." + args.format);
            auto [it, fresh] = writers.emplace(target, file);
            if (!fresh) {
                std::fprintf(stderr, "error: %s and %s would both be written to %s; render them into separate folders\n",
                             it->second.c_str(), file.c_str(), target.string().c_str());
                return kUsage;
            }
        }
    }
    if (!toFile) {
        std::error_code ec;
        fs::create_directories(args.output, ec);
        if (ec) {
            std::fprintf(stderr, "error: cannot create folder %s: %s\n", args.output.c_str(), ec.message().c_str());
            return kSystem;
        }
    }
    std::string error;
    auto context = render::EglContext::create(&error);
    if (!context) {
        std::fprintf(stderr, "error: no headless GL context: %s\n", error.c_str());
        return kSystem;
    }
    render::Renderer renderer;
    if (args.samples > render::Renderer::maxSamples())
        std::fprintf(stderr, "warning: --samples %d is clamped to %d, this GL's maximum\n", args.samples,
                     render::Renderer::maxSamples());
    const bool progress = !args.quiet && ::isatty(STDERR_FILENO);
    int worst = kOk, failed = 0;
    for (size_t i = 0; i < args.graphs.size(); ++i) {
        const std::string& file = args.graphs[i];
        const fs::path target = toFile ? fs::path(args.output)
                                       : fs::path(args.output) / (fs::path(file).stem().string() + "." + args.format);
        if (progress) std::fprintf(stderr, "\r\033[K[%zu/%zu] %s", i + 1, args.graphs.size(), file.c_str());
        int code = kSystem;
        // One graph's failure of the system kind (memory) fails that graph, not the batch.
        try {
            code = renderOne(file, target, args, renderer);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s%s: error: %s\n", progress ? "\r\033[K" : "", file.c_str(), e.what());
        }
        if (progress) std::fprintf(stderr, "\r\033[K");
        if (code != kOk) {
            ++failed;
            worst = std::max(worst, code);
        } else if (!args.quiet) {
            std::printf("%s -> %s\n", file.c_str(), target.string().c_str());
        }
    }
    if (failed) std::fprintf(stderr, "%d of %zu graphs failed\n", failed, args.graphs.size());
    return worst;
}

}  // namespace cli
