// Where the editor keeps its own files (recent list, crash recovery): $XDG_CONFIG_HOME/shadegraph,
// else ~/.config/shadegraph.
#pragma once

#include <cstdlib>
#include <filesystem>

namespace editor {

inline std::filesystem::path defaultConfigDir() {
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "shadegraph";
    if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".config" / "shadegraph";
    return std::filesystem::temp_directory_path() / "shadegraph";
}

}  // namespace editor
