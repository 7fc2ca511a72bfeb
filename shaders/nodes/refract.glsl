// Snell's law for the incident ray through the surface; GLSL's refract gives zero at total
// internal reflection. Both directions are normalised first.
void nd_refract(vec3 incident, vec3 normal, float eta, out vec3 value) {
    value = refract(normalize(incident), normalize(normal), eta);
}
