// Scene uniforms shared by both stages: transforms, time and up to SG_MAX_LIGHTS lights, all in eye space.
uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;  // (model-view)^-T: carries normals, never the model-view itself
uniform float u_time;

#define SG_MAX_LIGHTS 4
#define SG_LIGHT_POINT 0
#define SG_LIGHT_DIRECTIONAL 1
#define SG_LIGHT_SPOT 2
uniform int u_light_count;
uniform int u_light_type[SG_MAX_LIGHTS];
uniform vec3 u_light_position[SG_MAX_LIGHTS];     // eye space (point, spot)
uniform vec3 u_light_direction[SG_MAX_LIGHTS];    // eye space, the way the light travels (directional, spot)
uniform vec3 u_light_color[SG_MAX_LIGHTS];        // colour times intensity
uniform vec3 u_light_attenuation[SG_MAX_LIGHTS];  // constant, linear, quadratic (OpenGL's model)
uniform vec2 u_light_spot[SG_MAX_LIGHTS];         // cos(outer half-angle), cos(inner half-angle)
