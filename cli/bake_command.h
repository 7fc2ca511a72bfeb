// `shadegraph bake`: a node's output over the unit square of texture coordinates, as an image.
#pragma once

#include <string>
#include <vector>

namespace cli {

struct BakeArgs {
    std::string graph;
    std::string node;                    // "id" (its first output) or "id.output"
    int size = 1024;                     // width and height in texels
    std::string output;                  // an image file (.png, .exr, ...), or a folder with --variations
    std::vector<std::string> overrides;  // --set node.input=value
    int variations = 0;                  // 0: one image; N: N images of random values (render's --variations)
    unsigned long long seed = 0;
    std::string manifest;                // "" for manifest.jsonl beside the images, "none" for none
    int encodeThreads = -1;              // as render's
};

// Exit codes as render's: 1 for a bad graph, node or value, 2 for usage, 3 for GL or files.
int runBake(const BakeArgs& args);

}  // namespace cli
