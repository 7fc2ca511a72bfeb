// Blinn-Phong reflection with the half vector H = normalize(L + V), summed over the scene's lights.
void nd_blinn_phong(vec3 kd, vec3 ks, float shininess, vec3 ambient, vec3 normal, float environment, out vec3 color) {
    vec3 n = normalize(normal);
    color = kd * (ambient + environment * sg_environment_diffuse(n));
    for (int i = 0; i < u_light_count; ++i) {
        vec3 l, radiance;
        sg_light(i, sg_position, l, radiance);
        float n_dot_l = dot(n, l);
        if (n_dot_l <= 0.0) continue;  // no highlight on the side facing away from the light
        vec3 h = normalize(l + sg_view_dir);
        color += radiance * (kd * n_dot_l + ks * pow(max(dot(n, h), 0.0), shininess));
    }
}
