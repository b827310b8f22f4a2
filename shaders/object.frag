// The lit object: Phong shading lights each fragment with the interpolated normal (shade()
// renormalises it), the surface rate (SHADE_ON_SURFACE) the true surface's point on the fragment's view
// ray and its exact normal; Gouraud writes the interpolated vertex colour.
#if SHADE_PER_VERTEX
in vec3 vertex_colour;
#else
in vec3 position_eye;
in vec3 normal_eye;
uniform Material material;
uniform PointLight lights[MAX_LIGHTS];
uniform int light_count;
uniform LightingModelSettings lighting;
#if SHADE_ON_SURFACE
in vec3 position_object;
uniform SurfaceSettings surface;
#endif
#endif

out vec4 frag_colour;  // alpha 1 marks coverage; the clear colour has alpha 0

void main() {
#if SHADE_PER_VERTEX
    frag_colour = vec4(vertex_colour, 1.0);
#elif SHADE_ON_SURFACE
    SurfacePoint point = step_onto_surface(surface, position_eye, position_object);
    frag_colour = vec4(shade(material, lights, light_count, lighting, point.position, point.normal), 1.0);
#else
    frag_colour = vec4(shade(material, lights, light_count, lighting, position_eye, normal_eye), 1.0);
#endif
}
