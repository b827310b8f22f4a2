// The surface shading rate in GLSL: the twin of src/core/model/surface_step.cpp, name for name, in
// float. The mesh's point moves along the view ray onto the true surface; its exact normal is shaded.

const int SURFACE_SHAPE_EGG = 0;
const int SURFACE_SHAPE_SPHERE = 1;
const float SURFACE_STEP_TOLERANCE = 1.0 / 1048576.0;  // 2⁻²⁰ of t
const int MAX_SURFACE_STEPS = 16;
const float SQUARED_RADIUS_SLOPE_AT_BOTTOM = 2025.0 / 160.0;
const float SQUARED_RADIUS_SLOPE_AT_TOP = -2025.0 / 160.0 * 0.75 * 0.375;

struct SurfaceSettings {
    int shape; float sphere_radius; bool raw_normals; mat4 eye_to_object; mat3 object_to_eye;
};

struct SurfaceSample { float value; vec3 gradient; };

struct SurfacePoint { vec3 position; vec3 normal; float t; int steps; bool on_surface; };

// r²(y) and its slope (returned in .y), continued past the poles along its tangent.
vec2 egg_squared_radius(float y) {
    if (y <= -5.0) return vec2(SQUARED_RADIUS_SLOPE_AT_BOTTOM * (y + 5.0), SQUARED_RADIUS_SLOPE_AT_BOTTOM);
    if (y >= 5.0) return vec2(SQUARED_RADIUS_SLOPE_AT_TOP * (y - 5.0), SQUARED_RADIUS_SLOPE_AT_TOP);
    float w = sqrt((y + 5.0) / 160.0);
    float one_minus_4w = (5.0 - y) / (10.0 * (1.0 + 4.0 * w));
    float slope = 2025.0 / 160.0 * (1.0 - w) * (one_minus_4w * (1.0 - 2.0 * w) - 2.0 * w * (1.0 - w));
    return vec2(2025.0 * one_minus_4w * w * w * (1.0 - w) * (1.0 - w), slope);
}

SurfaceSample surface_sample(SurfaceSettings surface, vec3 p) {
    if (surface.shape == SURFACE_SHAPE_SPHERE)
        return SurfaceSample(dot(p, p) - surface.sphere_radius * surface.sphere_radius, 2.0 * p);
    vec2 squared_radius = egg_squared_radius(p.y);
    return SurfaceSample(p.x * p.x + p.z * p.z - squared_radius.x,
                         vec3(2.0 * p.x, -squared_radius.y, 2.0 * p.z));
}

SurfacePoint step_onto_surface(SurfaceSettings surface, vec3 mesh_point) {
    vec3 origin = (surface.eye_to_object * vec4(0.0, 0.0, 0.0, 1.0)).xyz;
    vec3 direction = mat3(surface.eye_to_object) * mesh_point;
    float t = 1.0;
    float outside = 0.0;  // a t in front of the surface (the eye at first)
    bool on_surface = true;
    int steps = 0;
    for (int i = 0; i < MAX_SURFACE_STEPS; ++i) {
        SurfaceSample at = surface_sample(surface, origin + t * direction);
        ++steps;
        float slope = dot(at.gradient, direction);
        float next = 0.0;
        if (slope < 0.0) {  // F falls towards the surface: from inside a step lands in front, by convexity
            if (at.value > 0.0) outside = t;
            next = max(t - at.value / slope, outside);
        } else if (at.value <= 0.0) {
            next = outside;  // inside, past the deepest point: a step would head for the back
        } else {
            on_surface = false;  // outside, past the nearest approach: this ray misses
            break;
        }
        bool converged = abs(next - t) <= SURFACE_STEP_TOLERANCE * t;
        t = next;
        if (converged) break;
    }
    vec3 object_point = origin + t * direction;
    vec3 normal = normalize(surface_sample(surface, object_point).gradient);
    // The seed's cross product points inward on the half u > ½, which is z > 0.
    if (surface.shape == SURFACE_SHAPE_EGG && surface.raw_normals && object_point.z > 0.0) normal = -normal;
    return SurfacePoint(t * mesh_point, surface.object_to_eye * normal, t, steps, on_surface);
}
