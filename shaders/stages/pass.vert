// Vertex stage of an evaluator pass: one triangle that covers the viewport (no vertex buffer;
// gl_VertexID 0, 1, 2 give (-1,-1), (3,-1), (-1,3)), on the far plane, so that a depth test
// against the G-buffer's depth shades only the pixels the mesh covers.
void main() {
    vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
    gl_Position = vec4(corner, 1.0, 1.0);
}
