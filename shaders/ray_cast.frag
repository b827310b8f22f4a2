// The ray-cast object: the view ray through the fragment met with the true surface (surface.glsl's
// cast_onto_surface), shaded there with the exact normal, its depth written so that the markers and
// the normal lines test against the surface itself; a ray that misses is discarded.
in vec3 position_eye;
in vec3 position_object;
uniform Material material;
uniform PointLight lights[MAX_LIGHTS];
uniform int light_count;
uniform LightingModelSettings lighting;
uniform SurfaceSettings surface;
uniform mat4 projection;

out vec4 frag_colour;

void main() {
    SurfacePoint point = cast_onto_surface(surface, position_eye, position_object);
    if (!point.on_surface) discard;
    vec4 clip = projection * vec4(point.position, 1.0);
    if (clip.z < -clip.w || clip.z > clip.w) discard;  // beyond the near or far plane, which clip a mesh too
    gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
    frag_colour = vec4(shade(material, lights, light_count, lighting, point.position, point.normal), 1.0);
}
