// The mirror direction of the incident ray about the normal; both are normalised first.
void nd_reflect(vec3 incident, vec3 normal, out vec3 value) {
    value = reflect(normalize(incident), normalize(normal));
}
