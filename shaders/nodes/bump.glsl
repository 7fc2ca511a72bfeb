// Blinn (1978) bump mapping. p_s = dp/ds and p_t = dp/dt are the mesh tangents (eye space); for
// the smooth surface p_s x p_t = |p_s x p_t| n, which is what the first term uses, so that the
// interpolated normal (not the facet's) is the unbumped result.
void nd_bump(float h_s_plus, float h_s_minus, float h_t_plus, float h_t_minus, float strength, float delta,
             vec3 normal, out vec3 bumped) {
    vec3 n = normalize(normal);
    // A step of 0 is no difference (sg_divide's 0), not GLSL's undefined x / 0.
    float b_s = strength * sg_divide(h_s_plus - h_s_minus, 2.0 * delta);
    float b_t = strength * sg_divide(h_t_plus - h_t_minus, 2.0 * delta);
    // A flat height field (or strength 0 or delta 0) passes the normal on untouched.
    if (b_s == 0.0 && b_t == 0.0) {
        bumped = normal;
        return;
    }
    vec3 p_s = sg_tangent;
    vec3 p_t = sg_bitangent;
    bumped = normalize(length(cross(p_s, p_t)) * n + b_t * cross(p_s, n) - b_s * cross(p_t, n));
}
