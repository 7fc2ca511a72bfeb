// GL work placed in ImGui's command stream, where a frame's llvmpipe cost is decided.
//
// Every ImGui triangle is shaded with a filtered texture lookup and blending; on llvmpipe that
// is most of a frame (about 18 ms per window area on this 2-core machine: docs/performance.md).
// So large opaque areas are cleared instead of shaded, and the overview's rectangles and
// thumbnails are drawn without blending and with nearest sampling.
#pragma once

#include <imgui.h>

namespace editor {

// Fills [min, max] (within the draw list's current clip rectangle) with the opaque `colour` by a
// scissored clear, in draw order with the list's other commands. Its alpha is ignored.
void addClearedRect(ImDrawList* draw, ImVec2 min, ImVec2 max, ImU32 colour);

// Between the two, the list's commands are drawn with blending off and nearest sampling: for
// opaque rectangles (a white texel's colour: the same pixels) and images drawn much smaller than
// they are (bilinear filtering without mipmaps is little better there). Anti-aliased lines and
// text are not for in between.
void beginOpaqueNearest(ImDrawList* draw);
void endOpaqueNearest(ImDrawList* draw);

// Frees the GL objects the callbacks made, in the context current now (the window's, before it
// goes): a later window's context gets new ones.
void releaseDrawCallbackObjects();

}  // namespace editor
