// The graph's root: hands the colour to the stage (fragment colour, or the Gouraud varying).
void nd_output(vec3 color, float alpha) { sg_emit(vec4(color, alpha)); }
