// shadegraph: compile, validate, render and list node graphs from the command line.
// Built twice: `shadegraph` starts fast (no GL, no OpenImageIO: their libraries take ~0.4 s to
// load) and hands `render` and `bake-normal` to `shadegraph-gl` beside it, which does everything.
#include <cstdio>
#include <filesystem>
#include <cerrno>
#include <cstring>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include "cli/bake_command.h"
#include "cli/commands.h"
#include "cli/libraries.h"
#include "cli/render_command.h"
#ifdef SHADEGRAPH_HAS_RENDER
#include "graph/preview.h"
#include "render/normal_bake.h"
#endif

#ifndef SHADEGRAPH_HAS_RENDER
// Runs the same command line in shadegraph-gl, which lives beside this executable.
static int delegateToGl(char** argv) {
    std::error_code ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    const auto gl = (ec ? std::filesystem::path(argv[0]) : self).parent_path() / "shadegraph-gl";
    ::execv(gl.c_str(), argv);
    std::fprintf(stderr, "error: cannot run %s, which renders: %s\n", gl.c_str(), std::strerror(errno));
    return cli::kSystem;
}
#endif

int main(int argc, char** argv) {
    CLI::App app{"shadegraph - node-graph procedural shading: JSON graphs to GLSL and images"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "shadegraph 0.1.0");

    // Node libraries: folders of groups and node definitions (before SHADEGRAPH_LIBRARY_PATH's).
    std::vector<std::string> libraryFolders;
    auto libraryOption = [&](CLI::App* command) {
        command->add_option("--library", libraryFolders,
                            "a node library folder (repeatable; searched first, then SHADEGRAPH_LIBRARY_PATH)")
            ->allow_extra_args(false);  // one folder per --library: the graphs after it stay graphs
    };

    cli::CompileArgs compile;
    auto* compileCmd = app.add_subcommand("compile", "Print (or write) the GLSL a graph compiles to");
    compileCmd->add_option("graph", compile.graph, "graph JSON file")->required();
    compileCmd->add_option("-o,--output", compile.output, "write the shader to this file instead of stdout");
    compileCmd->add_option("--node", compile.node, "compile the graph cut at a node (\"id\" or \"id.output\")");
    compileCmd->add_option("--stage", compile.stage, "which stage to print: auto (the one evaluating the graph), vertex, fragment")
        ->check(CLI::IsMember({"auto", "vertex", "fragment"}));
    libraryOption(compileCmd);

    std::vector<std::string> validateFiles;
    auto* validateCmd = app.add_subcommand("validate", "Check graphs; list every problem with node and field");
    validateCmd->add_option("graphs", validateFiles, "graph JSON files")->required();
    libraryOption(validateCmd);

    bool nodesJson = false;
    auto* nodesCmd = app.add_subcommand("nodes", "List the node catalogue: ports, types, defaults, settings, docs");
    nodesCmd->add_flag("--json", nodesJson, "machine-readable JSON");
    libraryOption(nodesCmd);

    std::vector<std::string> formatFiles;
    bool formatCheck = false;
    auto* formatCmd = app.add_subcommand("format", "Rewrite graphs in the canonical layout that saves produce");
    formatCmd->add_option("graphs", formatFiles, "graph JSON files")->required();
    formatCmd->add_flag("--check", formatCheck, "only report files that are not canonical (exit 1)");

    cli::RenderArgs render;
    std::string mesh;
    auto* renderCmd = app.add_subcommand("render", "Render graphs headlessly to PNG, JPEG or EXR images");
    renderCmd->add_option("graphs", render.graphs, "graph JSON files")->required();
    libraryOption(renderCmd);
    renderCmd->add_option("-o,--output", render.output, "output folder, or an image file (.png, .jpg, .exr) for one graph")
        ->required();
    renderCmd->add_option("--format", render.format, "image type written into a folder")
        ->check(CLI::IsMember({"png", "jpg", "exr"}));
    renderCmd->add_option("--size", render.size, "image width and height in pixels (default 512)");
    renderCmd->add_option("--mesh", mesh, "override the preview mesh: sphere, plane, cube, torus, or a mesh file (.obj, .gltf, .glb, .ply, .fbx)");
    renderCmd->add_option("--samples", render.samples, "MSAA samples (default 4; 1 for none)");
    renderCmd->add_flag("-q,--quiet", render.quiet, "print only errors");
    renderCmd->add_option("--set", render.overrides,
                          "override an input or setting of every graph: node.input=value (repeatable; e.g. shade.kd=1,0.5,0)")
        ->allow_extra_args(false);
    renderCmd->add_option("--timeout", render.timeout,
                          "seconds one graph may take before it fails and the batch goes on (default 600; 0: no limit)")
        ->check(CLI::NonNegativeNumber);
    // How a batch goes on in a new process past a graph that timed out (render_command.cpp).
    renderCmd->add_option("--resume-from", render.resume.from)->group("");
    renderCmd->add_option("--resume-failed", render.resume.failed)->group("");
    renderCmd->add_option("--resume-worst", render.resume.worst)->group("");
    renderCmd->add_option("--shard", render.shard,
                          "render one slice of the batch: i/N takes jobs i, i+N, i+2N, ... (0 <= i < N; N processes render each job once)");
    renderCmd->add_flag("--skip-existing", render.skipExisting,
                        "leave images that exist already (a killed batch resumes; images are only ever written whole)");
    renderCmd->add_option("--variations", render.variations,
                          "N images of each graph, its unconnected numeric inputs random within their UI ranges (name_v0000.png, ...)");
    renderCmd->add_option("--vary", render.vary,
                          "vary only this input, in its UI range or in min:max: node.input[=min:max] (repeatable; with --variations)")
        ->allow_extra_args(false);
    renderCmd->add_option("--seed", render.seed, "the variations' seed: the same seed gives the same values (default 0)");
    renderCmd->add_option("--sweep", render.sweep,
                          "a sweep file: lists or ranges per input, as a grid or zipped (an image per point: name_s0000.png, ...)");
    renderCmd->add_option("--frames", render.frames,
                          "an image sequence A:B (both included) of graphs that use time: name_0000.png, ... at time frame / fps");
    renderCmd->add_option("--fps", render.fps, "frames per second of --frames (default 24)");
    renderCmd->add_option("--manifest", render.manifest,
                          "where the manifest goes (default: manifest.jsonl beside the images; none: no manifest)");
    renderCmd->add_option("--encode-threads", render.encodeThreads,
                          "threads that encode images while the next one draws (default: one fewer than the cores; 0: encode between draws)")
        ->check(CLI::Range(0, 16));
    renderCmd->add_flag("--confine", render.confine,
                        "refuse files (textures) outside each graph's folder: for batches of graphs from elsewhere");

    std::string heightFile, normalFile;
    double bakeStrength = 1.0, bakeExtent = 2.0;
    auto* bakeCmd = app.add_subcommand("bake-normal", "Bake a height map into a tangent-space normal map (as bump would shade it)");
    bakeCmd->add_option("height", heightFile, "height map image (first channel, as stored)")->required();
    bakeCmd->add_option("-o,--output", normalFile, "normal map to write (.png 16-bit, .tif, .exr)")->required();
    bakeCmd->add_option("--strength", bakeStrength, "height scale, as bump's strength (default 1)");
    bakeCmd->add_option("--extent", bakeExtent, "surface length the image spans along s and t (the preview plane: 2)")
        ->check(CLI::PositiveNumber);

    cli::BakeArgs bake;
    auto* bakeNodeCmd = app.add_subcommand("bake", "Render a node's output over texture space (s, t in [0, 1]) to an image");
    bakeNodeCmd->add_option("graph", bake.graph, "graph JSON file")->required();
    bakeNodeCmd->add_option("--node", bake.node, "the node (its first output) or node.output to bake")->required();
    bakeNodeCmd->add_option("--size", bake.size, "width and height in texels (default 1024)");
    bakeNodeCmd->add_option("-o,--output", bake.output, "image file (.png 8-bit sRGB, .exr linear float), or a folder with --variations")
        ->required();
    bakeNodeCmd->add_option("--set", bake.overrides, "override an input or setting: node.input=value (repeatable)")
        ->allow_extra_args(false);
    bakeNodeCmd->add_option("--variations", bake.variations, "bake N images of random values, as render's --variations");
    bakeNodeCmd->add_option("--seed", bake.seed, "the variations' seed (default 0)");
    bakeNodeCmd->add_option("--encode-threads", bake.encodeThreads, "threads that encode images while the next one draws (default: one fewer than the cores; 0: encode between draws)")
        ->check(CLI::Range(0, 16));
    bakeNodeCmd->add_option("--manifest", bake.manifest,
                            "where the manifest goes (default: manifest.jsonl beside the images; none: no manifest)");
    libraryOption(bakeNodeCmd);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? cli::kOk : cli::kUsage;
    }
    // In the process that runs the command (render runs in shadegraph-gl): problems said once.
    if (*compileCmd || *validateCmd || *nodesCmd) cli::useLibraries(libraryFolders);
    if (*compileCmd) return cli::runCompile(compile);
    if (*validateCmd) return cli::runValidate(validateFiles);
    if (*nodesCmd) return cli::runNodes(nodesJson);
    if (*formatCmd) return cli::runFormat(formatFiles, formatCheck);
#ifndef SHADEGRAPH_HAS_RENDER
    if (*renderCmd || *bakeCmd || *bakeNodeCmd) return delegateToGl(argv);
#else
    if (*bakeNodeCmd) {
        cli::useLibraries(libraryFolders);
        return cli::runBake(bake);
    }
    if (*renderCmd) {
        cli::useLibraries(libraryFolders);
        if (!mesh.empty()) {
            if (graph::isMeshFile(mesh) && !graph::hasMeshFileExtension(mesh)) {
                std::fprintf(stderr, "error: unknown --mesh \"%s\" (expected one of: sphere, plane, cube, torus, or a mesh "
                                     "file: .obj, .gltf, .glb, .ply, .fbx)\n", mesh.c_str());
                return cli::kUsage;
            }
            // A file on the command line is relative to where the command runs, not to each graph.
            render.mesh = graph::isMeshFile(mesh) ? std::filesystem::absolute(mesh).lexically_normal().string() : mesh;
        }
        render.commandLine.assign(argv, argv + argc);
        return cli::runRender(render);
    }
    if (*bakeCmd) {
        std::string error;
        if (!render::bakeNormalMapFile(heightFile, normalFile, bakeStrength, bakeExtent, &error)) {
            std::fprintf(stderr, "error: %s\n", error.c_str());
            return std::filesystem::exists(heightFile) ? cli::kSystem : cli::kInvalid;
        }
        return cli::kOk;
    }
#endif
    return cli::kUsage;
}
