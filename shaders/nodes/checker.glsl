// A checkerboard box-filtered over the pixel's footprint: the exact average of the pattern over the filter.

// Integral from 0 to x of the period-2 square wave that is +1 on [0,1) and -1 on [1,2) (a triangle wave).
float nd_checker_integral(float x) { return 1.0 - abs(2.0 * fract(0.5 * x) - 1.0); }

// The square wave averaged over [x - w/2, x + w/2]; a zero-width filter samples it at x.
float nd_checker_wave(float x, float w) {
    if (w < 1e-4) return fract(0.5 * x) < 0.5 ? 1.0 : -1.0;
    return (nd_checker_integral(x + 0.5 * w) - nd_checker_integral(x - 0.5 * w)) / w;
}

void nd_checker(vec2 uv, float scale, vec3 color_a, vec3 color_b, float antialias, out vec3 color) {
    vec2 p = uv * scale;
    vec2 w = sg_fwidth(p) * max(antialias, 0.0);  // taken before any branch: derivatives need uniform flow
    // The checker is the product of two square waves, so the separable box filter is the product of the averages.
    float s = nd_checker_wave(p.x, w.x) * nd_checker_wave(p.y, w.y);
    color = mix(color_b, color_a, 0.5 + 0.5 * s);
}
