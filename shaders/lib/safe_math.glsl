// Arithmetic with the math nodes' rule for a zero divisor: the result is 0 there (as Blender's
// math nodes have it), never GLSL's undefined value. A divisor the compiler knows to be zero (a
// vec2 widened to a vec3 pads z with 0.0) gave llvmpipe's compiled program a different garbage
// value on each run, and the evaluator, which reads the same zero from a texture, inf.
float sg_divide(float a, float b) { return b == 0.0 ? 0.0 : a / b; }
vec2 sg_divide(vec2 a, vec2 b) { return mix(a / b, vec2(0.0), equal(b, vec2(0.0))); }
vec3 sg_divide(vec3 a, vec3 b) { return mix(a / b, vec3(0.0), equal(b, vec3(0.0))); }
vec4 sg_divide(vec4 a, vec4 b) { return mix(a / b, vec4(0.0), equal(b, vec4(0.0))); }
