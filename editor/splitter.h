// A draggable bar between two panes (ImGui 1.86 has no docking): adjusts one pane's size.
#pragma once

namespace editor {

// Draws a bar `thickness` by `length` at the cursor, vertical when `vertical` (between left and
// right panes); dragging it changes *size by the mouse movement (sign +1 grows with the drag, -1
// shrinks), clamped to [minSize, maxSize].
void splitter(const char* id, bool vertical, float thickness, float length, float* size, float sign, float minSize,
              float maxSize);

}  // namespace editor
