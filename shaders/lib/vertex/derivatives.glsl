// A vertex has no screen-space derivatives: a footprint of 0, so filtered patterns are point-sampled.
float sg_fwidth(float x) { return 0.0; }
vec2 sg_fwidth(vec2 x) { return vec2(0.0); }
