// Silhouette outline: where the normal is nearly perpendicular to the view direction, paint outline_color.
void nd_outline(vec3 color, float threshold, vec3 outline_color, vec3 normal, out vec3 result) {
    float facing = abs(dot(normalize(normal), sg_view_dir));
    result = facing < threshold ? outline_color : color;
}
