// Gooch et al. 1998 cool-to-warm tone shading, blended over the scene's lights by their brightness.
void nd_gooch(vec3 kd, vec3 cool, vec3 warm, float alpha, float beta, vec3 normal, float environment, out vec3 color) {
    vec3 n = normalize(normal);
    vec3 k_cool = cool + alpha * kd;
    vec3 k_warm = warm + beta * kd;
    // The blend factor (1 + N.L)/2 of each light, averaged with weights = the luminance of the light's
    // radiance here: one light gives Gooch's formula exactly, whatever its intensity, and the result
    // always stays between k_cool and k_warm. With no light reaching the point the blend is 1/2.
    float weighted = 0.0, total = 0.0;
    if (environment > 0.0) {
        float w, blend;
        sg_environment_gooch(n, w, blend);
        weighted += environment * w * blend;
        total += environment * w;
    }
    for (int i = 0; i < u_light_count; ++i) {
        vec3 l, radiance;
        sg_light(i, sg_position, l, radiance);
        float w = dot(radiance, vec3(0.2126, 0.7152, 0.0722));
        weighted += w * 0.5 * (1.0 + dot(n, l));
        total += w;
    }
    float t = total > 0.0 ? weighted / total : 0.5;
    color = mix(k_cool, k_warm, t);
}
