// Shading context of an evaluator pass (codegen Options::pass): the preview mesh was drawn once
// into a G-buffer, so each pixel reads what the fragment stage's varyings would have held there.
// The normal is stored facing the viewer already; the texture coordinate has its own texture, so
// that a function input's subgraph (bump's height) runs at offset coordinates.
uniform sampler2D sg_gbuffer_position;
uniform sampler2D sg_gbuffer_normal;
uniform sampler2D sg_gbuffer_tangent;
uniform sampler2D sg_gbuffer_bitangent;
uniform sampler2D sg_pass_texcoord;
// A node's linked inputs, one texture each (codegen/pass_plan.h numbers them).
uniform sampler2D sg_pass_in0;
uniform sampler2D sg_pass_in1;
uniform sampler2D sg_pass_in2;
uniform sampler2D sg_pass_in3;
uniform sampler2D sg_pass_in4;
uniform sampler2D sg_pass_in5;
uniform sampler2D sg_pass_in6;
uniform sampler2D sg_pass_in7;
uniform sampler2D sg_pass_in8;
uniform sampler2D sg_pass_in9;
uniform sampler2D sg_pass_in10;
uniform sampler2D sg_pass_in11;
uniform sampler2D sg_pass_in12;
uniform sampler2D sg_pass_in13;
uniform sampler2D sg_pass_in14;
uniform sampler2D sg_pass_in15;
// Bit k: input k's slot holds a linked value (else the node's own value is read); that value is a
// float, broadcast when read as a vector as the compiled program's coercion does. Uniforms, so
// that linking into a node needs no new program.
uniform int sg_pass_linked_inputs;
uniform int sg_pass_scalar_inputs;
out vec4 sg_frag_color;

ivec2 sg_pixel;
vec3 sg_position;
vec3 sg_normal;
vec2 sg_texcoord;
vec3 sg_tangent;
vec3 sg_bitangent;
vec3 sg_view_dir;

void sg_init_context() {
    sg_pixel = ivec2(gl_FragCoord.xy);
    sg_position = texelFetch(sg_gbuffer_position, sg_pixel, 0).xyz;
    sg_normal = texelFetch(sg_gbuffer_normal, sg_pixel, 0).xyz;
    sg_texcoord = texelFetch(sg_pass_texcoord, sg_pixel, 0).xy;
    sg_tangent = texelFetch(sg_gbuffer_tangent, sg_pixel, 0).xyz;
    sg_bitangent = texelFetch(sg_gbuffer_bitangent, sg_pixel, 0).xyz;
    sg_view_dir = normalize(-sg_position);
}

// Input `slot` of a node: the value in its texture if it is linked, else the node's own value
// `own` (widened to a vec4). A value texture holds a float as (x, 0, 0, 1), a vec2 as (x, y, 0, 1),
// a vec3 as (x, y, z, 1): a swizzle of that is graph::coercion's truncation or widening, except a
// float's broadcast. llvmpipe fetches on both sides of the branch (it masks lanes): an unlinked
// slot is bound to a tiny texture, so that the fetch stays in the cache.
vec4 sg_pass_input(sampler2D s, int slot, vec4 own) {
    if ((sg_pass_linked_inputs & (1 << slot)) == 0) return own;
    vec4 v = texelFetch(s, sg_pixel, 0);
    return (sg_pass_scalar_inputs & (1 << slot)) != 0 ? vec4(v.x) : v;
}

void sg_emit(vec4 color) { sg_frag_color = color; }

vec4 sg_sample(sampler2D s, vec2 uv) { return texture(s, uv); }
vec4 sg_sample_bias(sampler2D s, vec2 uv, float bias) { return texture(s, uv, bias); }
