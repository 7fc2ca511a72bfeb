// Tangent-space normal map decode. T is dp/ds made orthogonal to n (Gram-Schmidt), B = n x T,
// flipped when dp/dt points the other way so mirrored UVs keep their handedness.
void nd_normal_map(vec3 color, float strength, vec3 normal, out vec3 mapped) {
    vec3 n = normalize(normal);
    vec3 local = color * 2.0 - 1.0;
    local.xy *= strength;
    if (local.x == 0.0 && local.y == 0.0) {  // a flat map passes the normal on untouched
        mapped = normal;
        return;
    }
    vec3 t = normalize(sg_tangent - n * dot(n, sg_tangent));
    vec3 b = cross(n, t);
    if (dot(b, sg_bitangent) < 0.0) b = -b;
    mapped = normalize(local.x * t + local.y * b + local.z * n);
}
