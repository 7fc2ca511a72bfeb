// Saving a window capture as PNG (the back buffer is already display-encoded: no colour conversion).
#pragma once

#include <string>

#include "editor/window.h"

namespace editor {

bool writeScreenshotPng(const std::string& path, const Screenshot& shot, std::string* error);

}  // namespace editor
