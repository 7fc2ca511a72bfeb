// Light i as seen from eye-space point p: unit direction towards the light and the radiance arriving.
void sg_light(int i, vec3 p, out vec3 to_light, out vec3 radiance) {
    radiance = u_light_color[i];
    if (u_light_type[i] == SG_LIGHT_DIRECTIONAL) {
        to_light = normalize(-u_light_direction[i]);
        return;
    }
    vec3 d = u_light_position[i] - p;
    float dist = length(d);
    to_light = d / max(dist, 1e-6);
    vec3 k = u_light_attenuation[i];
    radiance /= max(k.x + k.y * dist + k.z * dist * dist, 1e-6);
    if (u_light_type[i] == SG_LIGHT_SPOT) {
        float c = dot(-to_light, normalize(u_light_direction[i]));
        radiance *= smoothstep(u_light_spot[i].x, u_light_spot[i].y, c);
    }
}
