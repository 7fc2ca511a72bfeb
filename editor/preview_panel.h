// The live preview: the graph rendered on the preview mesh, orbit camera, mesh, shading and light
// controls, compile errors mapped to nodes, and PNG export.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "editor/display_texture.h"
#include "editor/document.h"
#include "editor/edit_tracker.h"
#include "editor/live_program.h"
#include "graph/node_registry.h"
#include "render/renderer.h"

namespace editor {

class PreviewPanel {
public:
    // Needs the window's GL context to be current for its whole life.
    PreviewPanel() = default;

    // Regenerates the program when the document changed; call once per frame before drawing.
    void update(const Document& document, const graph::NodeRegistry& registry);
    // Draws the image (dragging orbits, the wheel zooms) and the scene controls.
    void draw(Document& document);

    const LiveProgram& live() const { return m_live; }
    // Driver compile errors of the current program, and the same per node id (for badges).
    const std::vector<render::ShaderMessage>& compileMessages() const { return m_compileMessages; }
    const std::map<std::string, std::string>& nodeErrors() const { return m_nodeErrors; }
    // Why the last render failed ("" when it did not), e.g. a missing texture.
    const std::string& renderError() const { return m_renderError; }
    LiveProgram::Change lastChange() const { return m_lastChange; }
    // How many distinct programs were compiled so far: a parameter edit must not add one.
    size_t compiledPrograms() { return m_renderer.programs().size(); }

    // Renders the current program at size x size and writes it (PNG, EXR, JPEG by extension).
    bool exportImage(const Document& document, const std::string& path, int size, std::string* error);

private:
    void drawImage(Document& document, float size);
    void drawControls(Document& document);
    void render(const Document& document, int size);

    render::Renderer m_renderer;
    LiveProgram m_live;
    LiveProgram::Change m_lastChange = LiveProgram::Change::None;
    DisplayTexture m_display;
    DisplayTexture m_checker;
    EditTracker m_edits;
    unsigned long long m_programRevision = ~0ull;
    unsigned long long m_drawnRevision = ~0ull;
    int m_drawnSize = 0;
    bool m_drawnOk = false;
    std::string m_renderError;
    std::vector<render::ShaderMessage> m_compileMessages;
    std::map<std::string, std::string> m_nodeErrors;
};

}  // namespace editor
