// Vertex stage of a bake (`shadegraph bake`): the mesh's texture coordinates spread over the whole
// image, so that each pixel shades the texel centre it covers (row 0 at the top is t near 1). The
// shading context is the preview plane's seen head-on: position (2s - 1, 2t - 1) two units in
// front of the eye, normal towards it, dp/ds = (2, 0, 0), dp/dt = (0, 2, 0).
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec2 a_texcoord;

out vec3 v_position;
out vec3 v_normal;
out vec2 v_texcoord;
out vec3 v_tangent;
out vec3 v_bitangent;

void main() {
    v_position = vec3(2.0 * a_texcoord - 1.0, -2.0);
    v_normal = vec3(0.0, 0.0, 1.0);
    v_texcoord = a_texcoord;
    v_tangent = vec3(2.0, 0.0, 0.0);
    v_bitangent = vec3(0.0, 2.0, 0.0);
    gl_Position = vec4(2.0 * a_texcoord - 1.0, 0.0, 1.0);
}
