// The preview's environment (DESIGN.md, "Meshes and environment light"): an equirectangular map
// whose top row is straight up (+Y) and whose centre column looks along -Z, MIP levels in linear light.
uniform mat3 u_environment_from_eye;  // eye space to the map's frame: inverse view rotation, then the map's rotation
uniform float u_environment_intensity;  // 0 when the preview has no environment
uniform float u_environment_levels;     // MIP levels of the map, for blur in [0, 1]

// Radiance arriving along eye-space direction `dir`, blurred by `blur` (0 sharp, 1 the coarsest level).
// An explicit level: implicit derivatives would jump across the map's seam.
vec3 sg_environment(sampler2D map, vec3 dir, float blur) {
    vec3 d = normalize(u_environment_from_eye * dir);
    vec2 st = vec2(0.5 + atan(d.x, -d.z) / 6.28318530718, acos(clamp(d.y, -1.0, 1.0)) / 3.14159265359);
    float level = clamp(blur, 0.0, 1.0) * max(u_environment_levels - 1.0, 0.0);
    return textureLod(map, st, level).rgb * u_environment_intensity;
}
