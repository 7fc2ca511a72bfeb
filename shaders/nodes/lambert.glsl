// Lambert diffuse reflection, summed over the scene's lights and the environment's diffuse light.
void nd_lambert(vec3 kd, vec3 normal, float environment, out vec3 color) {
    vec3 n = normalize(normal);
    color = kd * environment * sg_environment_diffuse(n);
    for (int i = 0; i < u_light_count; ++i) {
        vec3 l, radiance;
        sg_light(i, sg_position, l, radiance);
        color += kd * radiance * max(dot(n, l), 0.0);
    }
}
