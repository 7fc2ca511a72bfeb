// The compiled program's backdrop, drawn before the mesh: the environment along each pixel's ray.
uniform vec4 u_viewport;  // x, y, width, height in window pixels
out vec4 sg_frag_color;

void main() {
    vec2 ndc = (gl_FragCoord.xy - u_viewport.xy) / u_viewport.zw * 2.0 - 1.0;
    sg_frag_color = vec4(sg_background(ndc), 1.0);
}
