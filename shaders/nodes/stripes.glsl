// Stripes across s (the first uv component), box-filtered over the pixel's footprint like the checker.

// Integral from 0 to x of the period-1 pulse train that is 1 on [0, width) and 0 elsewhere.
float nd_stripes_integral(float x, float width) { return floor(x) * width + min(fract(x), width); }

void nd_stripes(vec2 uv, float scale, vec3 color_a, vec3 color_b, float width, float antialias, out vec3 color) {
    float p = uv.x * scale;
    float w = sg_fwidth(p) * max(antialias, 0.0);  // taken before any branch: derivatives need uniform flow
    float k = clamp(width, 0.0, 1.0);
    float stripe;
    if (w < 1e-4) stripe = fract(p) < k ? 1.0 : 0.0;
    else stripe = (nd_stripes_integral(p + 0.5 * w, k) - nd_stripes_integral(p - 0.5 * w, k)) / w;
    color = mix(color_b, color_a, stripe);
}
