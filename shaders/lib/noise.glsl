// Hashes and 2D gradient (Perlin) noise shared by the procedural nodes; integer hashes, so no sin() precision tricks.

// A 32-bit integer mix (Chris Wellons' lowbias32): every input bit affects every output bit.
uint sg_hash(uint x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

// A hash of an integer lattice point (negative coordinates keep their bit pattern).
uint sg_hash(ivec2 cell) { return sg_hash(uint(cell.x) ^ sg_hash(uint(cell.y) + 0x9e3779b9u)); }

// The top 24 bits of a hash as a float in [0, 1).
float sg_unit(uint h) { return float(h >> 8) * (1.0 / 16777216.0); }

// A random value in [0, 1) per lattice cell, and a random point in the unit square.
float sg_random(ivec2 cell) { return sg_unit(sg_hash(cell)); }
vec2 sg_random2(ivec2 cell) {
    uint h = sg_hash(cell);
    return vec2(sg_unit(h), sg_unit(sg_hash(h)));
}

// A unit gradient per lattice point, its angle taken from the hash.
vec2 sg_gradient(ivec2 cell) {
    float a = 6.28318530718 * sg_random(cell);
    return vec2(cos(a), sin(a));
}

// Perlin's gradient noise with the quintic fade; 0 at every lattice point, in [-sqrt(1/2), sqrt(1/2)].
float sg_gradient_noise(vec2 p) {
    vec2 i = floor(p);
    vec2 f = p - i;
    ivec2 c = ivec2(i);
    vec2 u = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
    float n00 = dot(sg_gradient(c), f);
    float n10 = dot(sg_gradient(c + ivec2(1, 0)), f - vec2(1.0, 0.0));
    float n01 = dot(sg_gradient(c + ivec2(0, 1)), f - vec2(0.0, 1.0));
    float n11 = dot(sg_gradient(c + ivec2(1, 1)), f - vec2(1.0, 1.0));
    return mix(mix(n00, n10, u.x), mix(n01, n11, u.x), u.y);
}

// Gradient noise mapped to [0, 1], 0.5 at the lattice points.
float sg_noise01(vec2 p) { return clamp(0.5 + 0.70710678 * sg_gradient_noise(p), 0.0, 1.0); }
