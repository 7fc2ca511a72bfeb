// Vertex stage for per-fragment (Phong) shading: eye-space position, normal (by M^-T) and tangents (by M).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord;
layout(location = 3) in vec3 a_tangent;    // dp/ds, object space
layout(location = 4) in vec3 a_bitangent;  // dp/dt, object space

out vec3 v_position;
out vec3 v_normal;
out vec2 v_texcoord;
out vec3 v_tangent;
out vec3 v_bitangent;

void main() {
    vec4 eye = u_model_view * vec4(a_position, 1.0);
    v_position = eye.xyz;
    v_normal = u_normal_matrix * a_normal;
    v_texcoord = a_texcoord;
    v_tangent = mat3(u_model_view) * a_tangent;
    v_bitangent = mat3(u_model_view) * a_bitangent;
    gl_Position = u_projection * eye;
}
