// A Mesh uploaded to GL: one VAO with the attribute locations of shaders/stages/standard.vert.
#pragma once

#include <epoxy/gl.h>

#include "render/mesh.h"

namespace render {

// Attribute locations shared with the vertex stages (layout(location = N) in the GLSL).
enum AttributeLocation : GLuint {
    kAttribPosition = 0,
    kAttribNormal = 1,
    kAttribTexcoord = 2,
    kAttribTangent = 3,    // dp/ds
    kAttribBitangent = 4,  // dp/dt
};

// Owns a VAO, a vertex buffer and an index buffer. Needs a current GL context to be created,
// drawn and destroyed; movable, not copyable.
class GpuMesh {
public:
    explicit GpuMesh(const Mesh& mesh);
    ~GpuMesh();
    GpuMesh(GpuMesh&& other) noexcept;
    GpuMesh& operator=(GpuMesh&& other) noexcept;
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    // glDrawElements of every triangle with the currently bound program.
    void draw() const;
    GLsizei indexCount() const { return m_indexCount; }

private:
    void release();
    GLuint m_vao = 0;
    GLuint m_vertexBuffer = 0;
    GLuint m_indexBuffer = 0;
    GLsizei m_indexCount = 0;
};

}  // namespace render
