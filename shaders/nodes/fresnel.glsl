// Schlick's approximation of Fresnel reflectance, rising from f0 facing the viewer to 1 at grazing angles.
void nd_fresnel(float f0, vec3 normal, out float value) {
    float c = clamp(dot(normalize(normal), sg_view_dir), 0.0, 1.0);
    float m = 1.0 - c;
    value = f0 + (1.0 - f0) * (m * m) * (m * m) * m;
}
