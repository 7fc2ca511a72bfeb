// The evaluator's G-buffer (render/evaluator.h): what an evaluator pass's shading context reads,
// per pixel of the preview mesh, eye space; alpha 1 where the mesh covers the pixel.
in vec3 v_position;
in vec3 v_normal;
in vec2 v_texcoord;
in vec3 v_tangent;
in vec3 v_bitangent;
layout(location = 0) out vec4 g_position;
layout(location = 1) out vec4 g_normal;
layout(location = 2) out vec4 g_texcoord;
layout(location = 3) out vec4 g_tangent;
layout(location = 4) out vec4 g_bitangent;

void main() {
    g_position = vec4(v_position, 1.0);
    // As the fragment stage's context has it (lib/fragment/context.glsl).
    g_normal = vec4(normalize(v_normal) * (gl_FrontFacing ? 1.0 : -1.0), 1.0);
    g_texcoord = vec4(v_texcoord, 0.0, 1.0);
    g_tangent = vec4(v_tangent, 1.0);
    g_bitangent = vec4(v_bitangent, 1.0);
}
