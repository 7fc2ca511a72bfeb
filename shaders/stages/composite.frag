// The evaluator's last draw: the output node's colour where the mesh covers the pixel (G-buffer
// alpha), the preview's backdrop elsewhere, as the compiled program's draw leaves it.
uniform sampler2D sg_value;
uniform sampler2D sg_coverage;
out vec4 sg_frag_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec2 ndc = gl_FragCoord.xy / vec2(textureSize(sg_coverage, 0)) * 2.0 - 1.0;
    sg_frag_color = texelFetch(sg_coverage, pixel, 0).a > 0.5 ? texelFetch(sg_value, pixel, 0) : vec4(sg_background(ndc), 1.0);
}
