// The files under shaders/ (node definitions, GLSL), embedded into the binaries at build time.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace shaders {

struct EmbeddedFile {
    std::string_view path;  // relative to shaders/, e.g. "nodes/noise.json"
    std::string_view text;
};

// Every embedded file, sorted by path.
const std::vector<EmbeddedFile>& embeddedFiles();

// The text of one file, or nothing if no such file was embedded.
std::optional<std::string_view> findEmbedded(std::string_view path);

}  // namespace shaders
