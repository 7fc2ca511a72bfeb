// The preview's backdrop behind the mesh: its flat colour, or the environment map seen along each
// pixel's view ray (preview.environment.background). Needs lib/environment.glsl before it.
uniform vec3 u_background;
uniform bool u_background_environment;
uniform mat4 u_eye_from_clip;  // the inverse projection
uniform sampler2D sg_background_map;

// The backdrop at normalized device coordinates `ndc` of the view.
vec3 sg_background(vec2 ndc) {
    if (!u_background_environment) return u_background;
    vec4 far = u_eye_from_clip * vec4(ndc, 1.0, 1.0);  // where the pixel's ray meets the far plane
    return sg_environment(sg_background_map, far.xyz / far.w, 0.0);
}
