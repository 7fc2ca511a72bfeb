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
float sg_covered;  // 1 where the mesh covers the pixel, 0 on the background

void sg_init_context() {
    sg_pixel = ivec2(gl_FragCoord.xy);
    vec4 position = texelFetch(sg_gbuffer_position, sg_pixel, 0);
    sg_position = position.xyz;
    sg_covered = position.w;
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

// Whether this pixel's 2x2 quad spans a break in the surface, where differences across it are no
// derivative: a pixel of the background, or one on another part of the mesh (its texture
// coordinate or position jumps, by the thresholds of the parity tests' comparable pixels).
bool sg_quad_breaks() {
    vec2 st = max(abs(dFdx(sg_texcoord)), abs(dFdy(sg_texcoord)));
    vec3 p = max(abs(dFdx(sg_position)), abs(dFdy(sg_position)));
    return dFdx(sg_covered) != 0.0 || dFdy(sg_covered) != 0.0 || max(st.x, st.y) > 0.1 || p.x + p.y + p.z > 0.2;
}

// The texture's base level at uv, bilinear, repeating: a lookup that no sampler state touches.
vec4 sg_fetch_bilinear(sampler2D s, vec2 uv) {
    ivec2 size = textureSize(s, 0);
    vec2 texel = uv * vec2(size) - 0.5;
    ivec2 i = ivec2(floor(texel));
    vec2 f = texel - floor(texel);
    vec4 t00 = texelFetch(s, (i % size + size) % size, 0);
    vec4 t10 = texelFetch(s, ((i + ivec2(1, 0)) % size + size) % size, 0);
    vec4 t01 = texelFetch(s, ((i + ivec2(0, 1)) % size + size) % size, 0);
    vec4 t11 = texelFetch(s, ((i + ivec2(1, 1)) % size + size) % size, 0);
    return mix(mix(t00, t10, f.x), mix(t01, t11, f.x), f.y);
}

// A lookup's footprint is its coordinate's differences across the 2x2 quad, as in the compiled
// program. Where the quad spans a break those are not a footprint, and Mesa 22.3's anisotropic
// filter scans every texel of a footprint's box, whatever level of detail is asked for (textureGrad,
// textureLod) and whatever the maximum anisotropy, at one level shared by the lanes of a SIMD vector:
// the thin-tubed knot's texture pass took 470 ms, against 14 ms compiled. So there the sampler reads
// coordinates one texel apart (their lookup is not used: a branch would not keep the lanes out of
// it), and the pixel takes the base level at uv instead: a silhouette or crease pixel, which the
// compiled picture soon replaces. docs/performance.md has the measurements.
vec4 sg_sample_bias(sampler2D s, vec2 uv, float bias) {
    vec2 size = vec2(textureSize(s, 0));
    vec2 dx = dFdx(uv) * size, dy = dFdy(uv) * size;
    // An ellipse flatter than 1:100 (its axes nearly parallel) is as bad: its box has no bound.
    bool thin = abs(dx.x * dy.y - dx.y * dy.x) < 0.01 * (dot(dx, dx) + dot(dy, dy));
    bool breaks = sg_covered == 0.0 || sg_quad_breaks() || thin;
    vec4 filtered = texture(s, breaks ? gl_FragCoord.xy / size : uv, bias);
    return breaks ? sg_fetch_bilinear(s, uv) : filtered;
}
vec4 sg_sample(sampler2D s, vec2 uv) { return sg_sample_bias(s, uv, 0.0); }
