// A node's thumbnail from the evaluator's value texture: the value as a colour where the mesh
// covers the pixel (as codegen's cut-at-node preview shows it: a float grey, a vec2 with blue 0,
// a vec4's rgb), the backdrop elsewhere, box-filtered down from the preview's resolution.
uniform sampler2D sg_value;
uniform sampler2D sg_coverage;
uniform int u_components;  // of the value's type
uniform vec2 u_scale;      // preview pixels per thumbnail pixel
out vec4 sg_frag_color;

vec3 shown(ivec2 p) {
    if (texelFetch(sg_coverage, p, 0).a <= 0.5) return sg_background((vec2(p) + 0.5) / vec2(textureSize(sg_coverage, 0)) * 2.0 - 1.0);
    vec4 v = texelFetch(sg_value, p, 0);
    return u_components == 1 ? vec3(v.x) : u_components == 2 ? vec3(v.xy, 0.0) : v.xyz;
}

void main() {
    ivec2 from = ivec2(floor((gl_FragCoord.xy - 0.5) * u_scale));
    ivec2 to = max(from + 1, ivec2(floor((gl_FragCoord.xy + 0.5) * u_scale)));
    vec3 sum = vec3(0.0);
    for (int y = from.y; y < to.y; ++y)
        for (int x = from.x; x < to.x; ++x) sum += shown(ivec2(x, y));
    sg_frag_color = vec4(sum / float((to.x - from.x) * (to.y - from.y)), 1.0);
}
