// `shadegraph bake`: the graph cut at a node, drawn with the bake vertex stage (stages/bake.vert)
// so that each pixel is one texel of texture space, one sample per pixel at its centre.
#include "cli/bake_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <variant>

#include "cli/commands.h"
#include "cli/image_writer.h"
#include "cli/manifest.h"
#include "cli/libraries.h"
#include "codegen/codegen.h"
#include "graph/groups.h"
#include "graph/overrides.h"
#include "graph/variations.h"
#include "render/egl_context.h"
#include "render/renderer.h"

namespace cli {

namespace fs = std::filesystem;

namespace {

// What the manifest says of one baked image (render's lines, with the node in place of the camera).
nlohmann::ordered_json bakeLine(const BakeArgs& args, const fs::path& target, int variation,
                                const std::vector<graph::SampledValue>& sampled, const Timings& timings) {
    nlohmann::ordered_json line;
    line["image"] = target.string();
    line["graph"] = args.graph;
    line["graph_hash"] = fileHash(args.graph);
    line["node"] = args.node;
    line["size"] = args.size;
    if (!args.overrides.empty()) line["set"] = overrideValues(args.overrides);
    if (variation >= 0) {
        line["variation"] = variation;
        line["seed"] = args.seed;
        line["values"] = sampledValues(sampled);
    }
    addTimings(line, timings);
    return line;
}

// The ids of `root` and every node it reads, through links (a group instance counts as one node).
std::set<std::string> nodesReadBy(const graph::Graph& g, const std::string& root) {
    std::set<std::string> seen{root};
    std::vector<std::string> todo{root};
    while (!todo.empty()) {
        const graph::Node* n = g.find(todo.back());
        todo.pop_back();
        if (!n) continue;
        for (const auto& [name, value] : n->inputs)
            if (const auto* link = std::get_if<graph::Link>(&value))
                if (seen.insert(link->node).second) todo.push_back(link->node);
    }
    return seen;
}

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
    if (many) fs::create_directories(args.output, ec);  // the variations' folder, and the manifest's
    Manifest manifest;
    if (args.manifest != "none") {
        const fs::path folder = many ? fs::path(args.output) : fs::absolute(args.output).parent_path();
        const fs::path path = args.manifest.empty() ? manifestPath(folder, 0, 1) : fs::path(args.manifest);
        if (!manifest.open(path, &error)) {
            std::fprintf(stderr, "error: %s\n", error.c_str());
            return kSystem;
        }
    }
    render::Renderer renderer;
    int status = kOk;
    const std::set<std::string> baked = nodesReadBy(loaded.graph, root->node);
    ImageWriter writer(args.encodeThreads >= 0 ? static_cast<unsigned>(args.encodeThreads) : ImageWriter::defaultThreads());
    for (int v = 0; v < (many ? args.variations : 1); ++v) {
        const auto started = std::chrono::steady_clock::now();
        graph::Graph g = loaded.graph;
        std::vector<graph::Diagnostic> problems;
        std::vector<graph::SampledValue> sampled;
        if (many) {
            // Each value is keyed by its input, so leaving out those the bake cannot see changes no other.
            sampled = graph::sampleVariation(g, types, args.seed, static_cast<unsigned long long>(v), {}, &problems);
            sampled.erase(std::remove_if(sampled.begin(), sampled.end(),
                                         [&](const graph::SampledValue& s) {
                                             return !baked.count(s.node.substr(0, s.node.find('/')));
                                         }),
                          sampled.end());
            graph::applySamples(g, sampled);
        }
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
                const double prepare = secondsSince(started);
                const auto drawStarted = std::chrono::steady_clock::now();
                auto image = renderer.render(generated.program, preview, settings, &error);
                const double draw = secondsSince(drawStarted);
                char name[32];
                std::snprintf(name, sizeof name, "_v%04d", v);
                const fs::path target =
                    many ? fs::path(args.output) / (fs::path(args.graph).stem().string() + name + extension) : fs::path(args.output);
                if (!image) {
                    std::fprintf(stderr, "%s: error: %s\n", args.graph.c_str(), error.c_str());
                    status = std::max(status, static_cast<int>(renderer.lastFailureIsTheGraphs() ? kInvalid : kSystem));
                    continue;
                }
                // Encoded while the next variation draws; its manifest line follows the image into place.
                const auto encodeStarted = std::chrono::steady_clock::now();
                writer.write(target.string(), std::move(*image),
                             [&, target, v, sampled = std::move(sampled), prepare, draw, encodeStarted](bool written,
                                                                                                     const std::string& writeError) {
                                 if (!written) {
                                     std::fprintf(stderr, "%s: error: %s\n", args.graph.c_str(), writeError.c_str());
                                     return static_cast<int>(kSystem);
                                 }
                                 const double encode = secondsSince(encodeStarted);
                                 std::string manifestError;
                                 if (manifest.isOpen() &&
                                     !manifest.add(bakeLine(args, target, many ? v : -1, sampled, Timings{prepare, draw, encode}), &manifestError)) {
                                     std::fprintf(stderr, "%s: error: %s\n", args.graph.c_str(), manifestError.c_str());
                                     return static_cast<int>(kSystem);
                                 }
                                 std::printf("%s -> %s\n", args.graph.c_str(), target.string().c_str());
                                 return static_cast<int>(kOk);
                             });
            }
        }
        print(problems, args.graph);
        if (graph::hasErrors(problems)) status = std::max(status, static_cast<int>(kInvalid));
    }
    writer.drain();
    status = std::max(status, writer.worst());
    return status;
}

}  // namespace cli
