// Voronoi (Worley) cells: one random feature point per cell of the scaled lattice; the nearest one wins.
void nd_voronoi(vec2 uv, float scale, out float dist, out float cell_value) {
    vec2 p = uv * scale;
    ivec2 home = ivec2(floor(p));
    float best = 1e9;
    ivec2 nearest = home;
    // The nearest point is at most sqrt(2) away (the one in p's own cell), so it lies in this 5x5 block.
    for (int j = -2; j <= 2; ++j) {
        for (int i = -2; i <= 2; ++i) {
            ivec2 c = home + ivec2(i, j);
            vec2 d = vec2(c) + sg_random2(c) - p;
            float d2 = dot(d, d);
            if (d2 < best) {
                best = d2;
                nearest = c;
            }
        }
    }
    dist = sqrt(best);
    cell_value = sg_random(nearest + ivec2(7919, 104729));  // a hash independent of the point's position
}
