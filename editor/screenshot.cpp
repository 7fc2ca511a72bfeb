// PNG output of window captures through stb_image_write (libstb, which ImGui already needs).
#include "editor/screenshot.h"

#include <stb/stb_image_write.h>

namespace editor {

bool writeScreenshotPng(const std::string& path, const Screenshot& shot, std::string* error) {
    if (stbi_write_png(path.c_str(), shot.width, shot.height, 4, shot.rgba.data(), shot.width * 4)) return true;
    if (error) *error = "cannot write " + path;
    return false;
}

}  // namespace editor
