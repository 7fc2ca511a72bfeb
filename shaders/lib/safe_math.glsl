// The math nodes' rules where GLSL leaves a result undefined (which llvmpipe gives a different
// value on each run where the compiler can see the operand: a vec2 widened to a vec3 pads z with
// 0.0), as Blender's math nodes have them: x / 0 is 0; a zero vector normalised is zero; a
// negative base to a whole power keeps its sign (-2^3 = -8), to a fractional power gives 0, and 0
// to a negative power gives 0.
float sg_divide(float a, float b) { return b == 0.0 ? 0.0 : a / b; }
vec2 sg_divide(vec2 a, vec2 b) { return mix(a / b, vec2(0.0), equal(b, vec2(0.0))); }
vec3 sg_divide(vec3 a, vec3 b) { return mix(a / b, vec3(0.0), equal(b, vec3(0.0))); }
vec4 sg_divide(vec4 a, vec4 b) { return mix(a / b, vec4(0.0), equal(b, vec4(0.0))); }

float sg_normalize(float x) { return x == 0.0 ? 0.0 : sign(x); }
vec2 sg_normalize(vec2 x) { return dot(x, x) == 0.0 ? vec2(0.0) : normalize(x); }
vec3 sg_normalize(vec3 x) { return dot(x, x) == 0.0 ? vec3(0.0) : normalize(x); }
vec4 sg_normalize(vec4 x) { return dot(x, x) == 0.0 ? vec4(0.0) : normalize(x); }

float sg_power(float a, float b) {
    if (a > 0.0) return pow(a, b);
    if (a == 0.0) return b == 0.0 ? 1.0 : 0.0;
    if (b != floor(b)) return 0.0;  // no real value
    float magnitude = pow(-a, b);
    return mod(b, 2.0) == 1.0 ? -magnitude : magnitude;
}
vec2 sg_power(vec2 a, vec2 b) { return vec2(sg_power(a.x, b.x), sg_power(a.y, b.y)); }
vec3 sg_power(vec3 a, vec3 b) { return vec3(sg_power(a.x, b.x), sg_power(a.y, b.y), sg_power(a.z, b.z)); }
vec4 sg_power(vec4 a, vec4 b) {
    return vec4(sg_power(a.x, b.x), sg_power(a.y, b.y), sg_power(a.z, b.z), sg_power(a.w, b.w));
}
