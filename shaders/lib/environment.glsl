// The preview's environment (DESIGN.md, "Meshes and environment light"): an equirectangular map
// whose top row is straight up (+Y) and whose centre column looks along -Z, MIP levels in linear light.
uniform mat3 u_environment_from_eye;  // eye space to the map's frame: inverse view rotation, then the map's rotation
uniform float u_environment_intensity;  // 0 when the preview has no environment
uniform float u_environment_levels;     // MIP levels of the map, for blur in [0, 1]
// The map's radiance in spherical harmonics, bands 0 to 2, each band times A_l / pi (Ramamoorthi
// and Hanrahan 2001): dotted with the basis they give irradiance over pi (render/environment_map.h).
uniform vec3 u_environment_sh[9];

// Radiance arriving along eye-space direction `dir`, blurred by `blur` (0 sharp, 1 the coarsest level).
// An explicit level: implicit derivatives would jump across the map's seam.
vec3 sg_environment(sampler2D map, vec3 dir, float blur) {
    vec3 d = normalize(u_environment_from_eye * dir);
    vec2 st = vec2(0.5 + atan(d.x, -d.z) / 6.28318530718, acos(clamp(d.y, -1.0, 1.0)) / 3.14159265359);
    float level = clamp(blur, 0.0, 1.0) * max(u_environment_levels - 1.0, 0.0);
    return textureLod(map, st, level).rgb * u_environment_intensity;
}

// The nine basis functions at unit direction d of the map's frame (render::sphericalHarmonicsBasis).
void sg_sh_basis(vec3 d, out float b[9]) {
    b[0] = 0.282095;
    b[1] = 0.488603 * d.y;
    b[2] = 0.488603 * d.z;
    b[3] = 0.488603 * d.x;
    b[4] = 1.092548 * d.x * d.y;
    b[5] = 1.092548 * d.y * d.z;
    b[6] = 0.315392 * (3.0 * d.z * d.z - 1.0);
    b[7] = 1.092548 * d.x * d.z;
    b[8] = 0.546274 * (d.x * d.x - d.y * d.y);
}

// The environment's diffuse light at eye-space normal n: irradiance over pi, what a Lambert
// surface of albedo 1 reflects (1 under a uniform radiance of 1, times the intensity).
vec3 sg_environment_diffuse(vec3 n) {
    float b[9];
    sg_sh_basis(normalize(u_environment_from_eye * n), b);
    vec3 e = vec3(0.0);
    for (int k = 0; k < 9; ++k) e += u_environment_sh[k] * b[k];
    return max(e, vec3(0.0)) * u_environment_intensity;
}

// The environment as one more light of Gooch's blend: `weight` the luminance of its mean radiance
// over the sphere, `blend` the mean of (1 + N.w)/2 over the directions w it arrives from, weighted
// by their luminance (from bands 0 and 1: the integrals of L and of L w).
void sg_environment_gooch(vec3 n, out float weight, out float blend) {
    const vec3 luminance = vec3(0.2126, 0.7152, 0.0722);
    float l0 = dot(u_environment_sh[0], luminance);
    weight = max(l0 * 0.282095, 0.0) * u_environment_intensity;
    // Band 1 holds 2/3 of its projections; each is 0.488603 times the integral of L w's component,
    // and band 0 is the integral of L over 0.282095 (the basis' constant).
    vec3 lw = vec3(dot(u_environment_sh[3], luminance), dot(u_environment_sh[1], luminance),
                   dot(u_environment_sh[2], luminance)) * (1.5 / 0.488603);
    vec3 mean = l0 > 0.0 ? lw / (l0 / 0.282095) : vec3(0.0);
    blend = 0.5 * (1.0 + dot(normalize(u_environment_from_eye * n), mean));
}
