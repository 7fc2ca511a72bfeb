// Toon (cel) shading: diffuse light quantised into flat bands, plus a hard-edged highlight.
void nd_toon(vec3 color, float bands, float spec_threshold, vec3 normal, float environment, out vec3 result) {
    vec3 n = normalize(normal);
    float count = max(floor(bands + 0.5), 1.0);
    float diffuse = environment * dot(sg_environment_diffuse(n), vec3(0.2126, 0.7152, 0.0722));
    vec3 highlight = vec3(0.0);
    bool specular = false;
    for (int i = 0; i < u_light_count; ++i) {
        vec3 l, radiance;
        sg_light(i, sg_position, l, radiance);
        float n_dot_l = dot(n, l);
        if (n_dot_l <= 0.0) continue;
        diffuse += n_dot_l * dot(radiance, vec3(0.2126, 0.7152, 0.0722));
        // Thresholding N.H^e at t^e is thresholding N.H at t: no exponent is needed for a hard edge.
        if (dot(n, normalize(l + sg_view_dir)) > spec_threshold) {
            specular = true;
            highlight = max(highlight, min(radiance, vec3(1.0)));
        }
    }
    // Band k of `count` (k = 0 unlit ... count-1 fully lit) shows (k + 1)/count of the colour.
    float band = min(floor(clamp(diffuse, 0.0, 1.0) * count), count - 1.0);
    result = specular ? highlight : color * ((band + 1.0) / count);
}
