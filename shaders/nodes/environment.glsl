// A lookup of the preview's environment map (shaders/lib/environment.glsl).
void nd_environment(sampler2D environment_map, vec3 direction, float blur, out vec3 color) {
    color = sg_environment(environment_map, direction, blur);
}
