// The evaluator's last draw: the output node's colour where the mesh covers the pixel (G-buffer
// alpha), the preview's background elsewhere, as the compiled program's draw leaves it.
uniform sampler2D sg_value;
uniform sampler2D sg_coverage;
uniform vec3 u_background;
out vec4 sg_frag_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    sg_frag_color = texelFetch(sg_coverage, pixel, 0).a > 0.5 ? texelFetch(sg_value, pixel, 0) : vec4(u_background, 1.0);
}
