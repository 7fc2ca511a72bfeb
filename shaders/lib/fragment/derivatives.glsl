// Screen-space footprint of a value in the fragment stage: |d/dx| + |d/dy| across one pixel.
float sg_fwidth(float x) { return fwidth(x); }
vec2 sg_fwidth(vec2 x) { return fwidth(x); }
