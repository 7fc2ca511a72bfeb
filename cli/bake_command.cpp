// `shadegraph bake`: the graph cut at a node, drawn with the bake vertex stage (stages/bake.vert)
// so that each pixel is one texel of texture space, one sample per pixel at its centre.
#include "cli/bake_command.h"

#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "cli/libraries.h"
#include "codegen/codegen.h"
#include "graph/groups.h"
#include "graph/overrides.h"
#include "graph/variations.h"
#include "render/egl_context.h"
#include "render/image_output.h"
#include "render/renderer.h"

namespace cli {

namespace fs = std::filesystem;

namespace {

void print(const std::vector<graph::Diagnostic>& problems, const std::string& file) {
    for (graph::Diagnostic d : problems) {
        if (d.file.empty()) d.file = file;
        std::fprintf(stderr, "%s\n", d.format().c_str());
    }
}

}  // namespace

int runBake(const BakeArgs& args) {
    if (args.size < 1 || args.size > 16384) {
        std::fprintf(stderr, "error: --size %d: a bake is 1 to 16384 texels wide\n", args.size);
        return kUsage;
    }
    std::vector<graph::Override> overrides;
    for (const std::string& text : args.overrides) {
        std::string error;
        auto o = graph::parseOverride(text, &error);
        if (!o) {
            std::fprintf(stderr, "error: %s\n", error.c_str());
            return kUsage;
        }
        overrides.push_back(*o);
    }
    const bool many = args.variations > 0;
    std::error_code ec;
    if (many && fs::path(args.output).has_extension() && !fs::is_directory(args.output, ec)) {
        std::fprintf(stderr, "error: -o %s names one image, but --variations %d makes several; give a folder\n",
                     args.output.c_str(), args.variations);
        return kUsage;
    }
    const std::string extension = many ? ".png" : fs::path(args.output).extension().string();
    if (!many && extension.empty()) {
        std::fprintf(stderr, "error: -o %s: give an image file (.png, .exr, .tif, .jpg)\n", args.output.c_str());
        return kUsage;
    }

    graph::LoadResult loaded = loadGraph(args.graph);
    if (!loaded.ok()) {
        print(loaded.diagnostics, args.graph);
        return kInvalid;
    }
    // The node and output to bake.
    const graph::NodeRegistry& types = libraries().types();
    std::optional<graph::Link> root;
    if (const graph::Node* n = loaded.graph.find(args.node)) {
        const auto withGroups = graph::registryWithGroups(loaded.graph, types);
        const graph::NodeDefinition* def = withGroups->resolve(*n);
        if (def && !def->outputs.empty()) root = graph::Link{n->id, def->outputs[0].name};
    } else {
        root = graph::parseLinkText(args.node);
    }
    if (!root) {
        std::fprintf(stderr, "%s: error: --node %s: no node output of that name to bake\n", args.graph.c_str(), args.node.c_str());
        return kInvalid;
    }

    std::string error;
    auto context = render::EglContext::create(&error);
    if (!context) {
        std::fprintf(stderr, "error: no headless GL context: %s\n", error.c_str());
        return kSystem;
    }
    render::Renderer renderer;
    int status = kOk;
    for (int v = 0; v < (many ? args.variations : 1); ++v) {
        graph::Graph g = loaded.graph;
        std::vector<graph::Diagnostic> problems;
        if (many) graph::applySamples(g, graph::sampleVariation(g, types, args.seed, static_cast<unsigned long long>(v), {}, &problems));
        for (graph::Diagnostic& d : graph::applyOverrides(g, types, overrides)) problems.push_back(std::move(d));
        if (!graph::hasErrors(problems)) {
            codegen::Options options;
            options.root = root;
            options.bake = true;
            codegen::Result generated = codegen::generate(g, types, options);
            problems.insert(problems.end(), generated.diagnostics.begin(), generated.diagnostics.end());
            if (generated.ok()) {
                // The plane's texture coordinates span the unit square; one sample at each texel's centre.
                graph::Preview preview = g.preview;
                preview.mesh = "plane";
                render::RenderSettings settings;
                settings.width = settings.height = args.size;
                settings.samples = 1;
                settings.detail = render::MeshDetail::Coarse;
                const auto image = renderer.render(generated.program, preview, settings, &error);
                char name[32];
                std::snprintf(name, sizeof name, "_v%04d", v);
                const fs::path target =
                    many ? fs::path(args.output) / (fs::path(args.graph).stem().string() + name + extension) : fs::path(args.output);
                if (many) fs::create_directories(args.output, ec);
                if (!image) {
                    std::fprintf(stderr, "%s: error: %s\n", args.graph.c_str(), error.c_str());
                    status = renderer.lastFailureIsTheGraphs() ? kInvalid : kSystem;
                    continue;
                }
                if (!render::writeImage(target.string(), *image, &error)) {
                    std::fprintf(stderr, "%s: error: %s\n", args.graph.c_str(), error.c_str());
                    status = kSystem;
                    continue;
                }
                std::printf("%s -> %s\n", args.graph.c_str(), target.string().c_str());
            }
        }
        print(problems, args.graph);
        if (graph::hasErrors(problems)) status = kInvalid;
    }
    return status;
}

}  // namespace cli
