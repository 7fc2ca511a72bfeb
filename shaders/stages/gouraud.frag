// Fragment stage for per-vertex (Gouraud) shading: the rasteriser interpolated the colour; nothing is left to do.
in vec4 v_color;
out vec4 sg_frag_color;

void main() { sg_frag_color = v_color; }
