// Shading context of a fragment, eye space; sg_init_context() fills it from the interpolated varyings.
in vec3 v_position;
in vec3 v_normal;
in vec2 v_texcoord;
in vec3 v_tangent;    // dp/ds
in vec3 v_bitangent;  // dp/dt
out vec4 sg_frag_color;

vec3 sg_position;
vec3 sg_normal;
vec2 sg_texcoord;
vec3 sg_tangent;
vec3 sg_bitangent;
vec3 sg_view_dir;

void sg_init_context() {
    sg_position = v_position;
    // Interpolation shortens the normal; back faces (a plane seen from behind) face the viewer.
    sg_normal = normalize(v_normal) * (gl_FrontFacing ? 1.0 : -1.0);
    sg_texcoord = v_texcoord;
    sg_tangent = v_tangent;
    sg_bitangent = v_bitangent;
    sg_view_dir = normalize(-v_position);
}

void sg_emit(vec4 color) { sg_frag_color = color; }

vec4 sg_sample(sampler2D s, vec2 uv) { return texture(s, uv); }
vec4 sg_sample_bias(sampler2D s, vec2 uv, float bias) { return texture(s, uv, bias); }
