// Scale, rotate (degrees, about the texture's centre) then offset texture coordinates.
void nd_uv_transform(vec2 uv, vec2 scale, vec2 offset, float rotation, out vec2 result_uv) {
    float a = radians(rotation);
    mat2 rotate = mat2(cos(a), sin(a), -sin(a), cos(a));
    result_uv = rotate * ((uv - 0.5) * scale) + 0.5 + offset;
}
