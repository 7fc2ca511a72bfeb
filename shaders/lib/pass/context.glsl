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
// float, broadcast when read as a vector as the compiled program's coercion does; an input with
// a context default (the normal, the texture coordinate) reads its constant, not the context.
// Uniforms, so that linking into a node or typing a constant into it needs no new program.
uniform int sg_pass_linked_inputs;
uniform int sg_pass_scalar_inputs;
uniform int sg_pass_constant_inputs;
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

// Whether input `slot`'s own value is the constant typed into it rather than its context default.
bool sg_pass_constant(int slot) { return (sg_pass_constant_inputs & (1 << slot)) != 0; }

void sg_emit(vec4 color) { sg_frag_color = color; }

// Whether this pixel's 2x2 quad spans a break in the surface, where differences across it are no
// derivative: the background, or another part of the mesh (the texture coordinate jumps by a
// tenth, as the parity tests' comparable pixels have it, or the position by a tenth of the
// distance to the eye). The pixel itself on the background counts too: with coarse derivatives
// (llvmpipe's) the quad's other pixels do not see it.
bool sg_quad_breaks() {
    vec2 st = max(abs(dFdx(sg_texcoord)), abs(dFdy(sg_texcoord)));
    vec3 p = max(abs(dFdx(sg_position)), abs(dFdy(sg_position)));
    return sg_covered == 0.0 || dFdx(sg_covered) != 0.0 || dFdy(sg_covered) != 0.0 || max(st.x, st.y) > 0.1 ||
           p.x + p.y + p.z > 0.1 * length(sg_position);
}

// The texture's base level at uv, bilinear, repeating: a lookup that no sampler state touches (so
// it ignores the texture's own wrap and filters: it stands in at silhouette and crease pixels only).
vec4 sg_fetch_bilinear(sampler2D s, vec2 uv) {
    vec2 size = vec2(textureSize(s, 0));
    vec2 texel = uv * size - 0.5;
    vec2 f = fract(texel);
    vec2 i = floor(texel);
    // mod() of floats wraps negatives too (% of negative ints is undefined in GLSL).
    vec4 t00 = texelFetch(s, ivec2(mod(i, size)), 0);
    vec4 t10 = texelFetch(s, ivec2(mod(i + vec2(1.0, 0.0), size)), 0);
    vec4 t01 = texelFetch(s, ivec2(mod(i + vec2(0.0, 1.0), size)), 0);
    vec4 t11 = texelFetch(s, ivec2(mod(i + vec2(1.0, 1.0), size)), 0);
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
    bool breaks = sg_quad_breaks();
    vec4 filtered = texture(s, breaks ? gl_FragCoord.xy / vec2(textureSize(s, 0)) : uv, bias);
    return breaks ? sg_fetch_bilinear(s, uv) : filtered;
}
vec4 sg_sample(sampler2D s, vec2 uv) { return sg_sample_bias(s, uv, 0.0); }
