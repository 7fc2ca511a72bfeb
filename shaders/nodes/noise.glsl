// Gradient (Perlin) noise of the scaled coordinates, in [0, 1].
void nd_noise(vec2 uv, float scale, out float value) { value = sg_noise01(uv * scale); }
