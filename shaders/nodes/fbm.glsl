// Fractal Brownian motion: a sum of gradient-noise octaves, each `lacunarity` times finer and `gain` times weaker.

#define ND_FBM_MAX_OCTAVES 12

void nd_fbm(vec2 uv, float scale, float octaves, float lacunarity, float gain, out float value) {
    // Each octave is rotated and shifted so that the lattices of successive octaves do not line up.
    const mat2 turn = mat2(0.8, 0.6, -0.6, 0.8);
    float count = clamp(octaves, 1.0, float(ND_FBM_MAX_OCTAVES));
    vec2 p = uv * scale;
    float amplitude = 1.0, sum = 0.0, total = 0.0;
    for (int i = 0; i < ND_FBM_MAX_OCTAVES; ++i) {
        float weight = clamp(count - float(i), 0.0, 1.0);  // a fractional count fades the last octave in
        if (weight <= 0.0) break;
        sum += weight * amplitude * sg_gradient_noise(p);
        total += weight * amplitude;
        amplitude *= gain;
        p = turn * p * lacunarity + vec2(17.31, 5.73);
    }
    // Normalised by the total amplitude, so the result stays in [0,1] for every gain.
    value = clamp(0.5 + 0.70710678 * sum / max(total, 1e-6), 0.0, 1.0);
}
