// Phong reflection with the mirrored light vector R = reflect(-L, N), summed over the scene's lights.
void nd_phong(vec3 kd, vec3 ks, float shininess, vec3 ambient, vec3 normal, float environment, out vec3 color) {
    vec3 n = normalize(normal);
    color = kd * (ambient + environment * sg_environment_diffuse(n));
    for (int i = 0; i < u_light_count; ++i) {
        vec3 l, radiance;
        sg_light(i, sg_position, l, radiance);
        float n_dot_l = dot(n, l);
        if (n_dot_l <= 0.0) continue;
        vec3 r = reflect(-l, n);
        color += radiance * (kd * n_dot_l + ks * pow(max(dot(r, sg_view_dir), 0.0), shininess));
    }
}
