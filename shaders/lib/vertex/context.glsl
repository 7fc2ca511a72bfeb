// Shading context of a vertex (Gouraud shading), eye space; sg_init_context() fills it from the attributes.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord;
layout(location = 3) in vec3 a_tangent;    // dp/ds, object space
layout(location = 4) in vec3 a_bitangent;  // dp/dt, object space
out vec4 v_color;

vec3 sg_position;
vec3 sg_normal;
vec2 sg_texcoord;
vec3 sg_tangent;
vec3 sg_bitangent;
vec3 sg_view_dir;

void sg_init_context() {
    vec4 eye = u_model_view * vec4(a_position, 1.0);
    sg_position = eye.xyz;
    sg_normal = normalize(u_normal_matrix * a_normal);
    sg_texcoord = a_texcoord;
    sg_tangent = mat3(u_model_view) * a_tangent;  // tangents are surface directions: carried by M
    sg_bitangent = mat3(u_model_view) * a_bitangent;
    sg_view_dir = normalize(-eye.xyz);
    gl_Position = u_projection * eye;
}

void sg_emit(vec4 color) { v_color = color; }

// A vertex has no screen-space derivatives: sample the base level explicitly.
vec4 sg_sample(sampler2D s, vec2 uv) { return textureLod(s, uv, 0.0); }
vec4 sg_sample_bias(sampler2D s, vec2 uv, float bias) { return textureLod(s, uv, max(bias, 0.0)); }
