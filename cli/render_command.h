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
};

int runRender(const RenderArgs& args);

}  // namespace cli
