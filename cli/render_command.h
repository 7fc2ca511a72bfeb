// `shadegraph render`: batch-renders graphs headlessly (EGL) to PNG, JPEG or EXR.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace cli {

struct RenderArgs {
    std::vector<std::string> graphs;
    std::string output;            // a folder, or one image file when there is one graph
    std::string format = "png";    // image type written into a folder: png | jpg | exr
    int size = 512;
    std::optional<std::string> mesh;  // overrides each file's preview.mesh
    int samples = 4;
    bool quiet = false;
    bool confine = false;  // files a graph names must stay under its folder (graphs from elsewhere)
    std::vector<std::string> overrides;  // --set node.input=value, applied to every graph
    double timeout = 600.0;  // seconds one graph may take; 0 for no limit
    std::string shard;       // "i/N": render only jobs i, i + N, i + 2N, ... of the batch ("" for all)
    bool skipExisting = false;  // an image already there is a job done (images are written atomically)
    std::string manifest;       // the manifest file; "" beside the images (cli/manifest.h), "none" for none
    int variations = 0;         // > 0: that many images of each graph, its inputs sampled (graph/variations.h)
    std::vector<std::string> vary;  // --vary node.input[=min:max]: only these inputs vary (graph/variations.h)
    std::string sweep;          // a sweep file (graph/sweep.h): an image per point of it ("" for none)
    std::string frames;         // "A:B": frames A to B, both included, at time frame / fps ("" for one image)
    double fps = 24.0;
    unsigned long long seed = 0;
    int encodeThreads = -1;     // threads that encode images while the next draws; -1: one fewer than the cores

    // A batch that went on past a graph that timed out (a new process: see runRender). Not for users.
    struct Resume {
        size_t from = 0;  // the first graph still to render
        int failed = 0;
        int worst = 0;
    } resume;
    // The process's command line, to start it again past a graph that timed out.
    std::vector<std::string> commandLine;
};

int runRender(const RenderArgs& args);

}  // namespace cli
