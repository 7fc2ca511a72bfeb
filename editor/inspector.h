// The inspector: the selected node's inputs and settings, built from its definition (sliders with
// the definition's ranges, colour pickers, enum combos, texture file with a thumbnail).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "editor/display_texture.h"
#include "editor/document.h"
#include "editor/edit_tracker.h"
#include "editor/file_dialog.h"
#include "graph/node_registry.h"
#include "editor/texture_preview.h"

namespace editor {

// Where the inspector's edits go: the document's graph, or inside a group the group's nodes (the
// graph it reads, and commands wrapped to apply there).
struct EditScope {
    const graph::Graph& graph;
    std::function<void(graph::CommandPtr, bool merge)> execute;
};

class Inspector {
public:
    // Draws the inspector for node `id` ("" for none) of `scope`'s graph; every edit goes there.
    void draw(const EditScope& scope, const graph::NodeRegistry& registry, const std::string& id);
    // A frame's label and colour (one undo step per edit, a colour drag as one).
    void drawFrame(Document& document, const std::string& id);

private:
    void drawInput(const EditScope& scope, const graph::Node& node, const graph::NodeDefinition& def, const graph::InputDef& input);
    void drawSetting(const EditScope& scope, const graph::Node& node, const graph::SettingDef& setting);
    void drawTextureThumbnail(const std::string& path, const std::string& colorspace);

    EditTracker m_edits;
    FileDialog m_fileDialog;
    std::string m_fileDialogTarget;  // "node/setting" the open dialog will set
    // Texture thumbnails: the textures as the renderer would load them, read on threads of their own.
    TexturePreviews m_textures;
    DisplayTexture m_thumbnail;
    const TexturePreview* m_thumbnailOf = nullptr;  // what m_thumbnail holds
    std::string m_frameEdit;  // "<frame>/<widget>" while an edit of it goes on (merged into one step)
};

}  // namespace editor
