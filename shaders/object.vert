// The lit object. SHADE_PER_VERTEX 1: Gouraud, the lighting runs here; 0: Phong shading, this stage
// only hands eye-space position and normal to the fragment stage.
layout(location = POSITION_LOCATION) in vec3 position;
layout(location = NORMAL_LOCATION) in vec3 normal;

uniform mat4 model_view;
uniform mat3 normal_matrix;
uniform mat4 projection;

#if SHADE_PER_VERTEX
uniform Material material;
uniform PointLight lights[MAX_LIGHTS];
uniform int light_count;
uniform LightingModelSettings lighting;
out vec3 vertex_colour;
#else
out vec3 position_eye;
out vec3 normal_eye;
#endif
#if SHADE_ON_SURFACE
out vec3 position_object;  // the mesh's point where the model matrix (the identity) leaves it: float's best
#endif

void main() {
    vec4 eye = model_view * vec4(position, 1.0);
    gl_Position = projection * eye;
#if SHADE_PER_VERTEX
    vertex_colour = shade(material, lights, light_count, lighting, eye.xyz, normal_matrix * normal);
#else
    position_eye = eye.xyz;
    normal_eye = normal_matrix * normal;
#endif
#if SHADE_ON_SURFACE
    position_object = position;
#endif
}
