// Lambert diffuse reflection, summed over the scene's lights.
void nd_lambert(vec3 kd, vec3 normal, out vec3 color) {
    vec3 n = normalize(normal);
    color = vec3(0.0);
    for (int i = 0; i < u_light_count; ++i) {
        vec3 l, radiance;
        sg_light(i, sg_position, l, radiance);
        color += kd * radiance * max(dot(n, l), 0.0);
    }
}
