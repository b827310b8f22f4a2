// The surface shading rate in GLSL: the twin of src/core/model/surface_step.cpp, name for name, in
// float. The mesh's point moves along the view ray onto the true surface; its exact normal is shaded.

const int SURFACE_SHAPE_EGG = 0;
const int SURFACE_SHAPE_SPHERE = 1;
const float SURFACE_STEP_TOLERANCE = 1.0 / 1048576.0;  // 2⁻²⁰ of t
const int MAX_SURFACE_STEPS = 16;
const int MAX_RAY_CAST_STEPS = 32;  // from the bounding sphere: a grazing ray halves its distance a step
const float SQUARED_RADIUS_SLOPE_AT_BOTTOM = 2025.0 / 160.0;
const float SQUARED_RADIUS_SLOPE_AT_TOP = -2025.0 / 160.0 * 0.75 * 0.375;

struct SurfaceSettings {
    int shape; float sphere_radius; bool raw_normals; mat4 eye_to_object; mat3 object_to_eye;
};

struct SurfaceSample { float value; vec3 gradient; };

struct SurfacePoint { vec3 position; vec3 normal; int steps; bool on_surface; };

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

// The normal shaded at an object-space point: ∇F's direction, or for raw egg normals the seed's sign
// (the seed's cross product points inward on the half u > ½, which is z > 0).
vec3 shaded_normal(SurfaceSettings surface, vec3 object_point) {
    vec3 normal = normalize(surface_sample(surface, object_point).gradient);
    if (surface.shape == SURFACE_SHAPE_EGG && surface.raw_normals && object_point.z > 0.0) normal = -normal;
    return normal;
}

// The ray from the eye through the mesh's point, p(s) = mesh point + s·(mesh point − eye): s = 0 at the
// mesh, −1 at the eye. Measured from the mesh's point, which the steps barely leave, float keeps the
// point to the mesh point's own precision (from the eye it would be the eye's distance's).
SurfacePoint step_onto_surface(SurfaceSettings surface, vec3 mesh_point_eye, vec3 mesh_point) {
    vec3 eye = (surface.eye_to_object * vec4(0.0, 0.0, 0.0, 1.0)).xyz;
    vec3 direction = mesh_point - eye;
    float s = 0.0;
    float outside = -1.0;  // an s in front of the surface (the eye at first)
    bool on_surface = true;
    int steps = 0;
    for (int i = 0; i < MAX_SURFACE_STEPS; ++i) {
        SurfaceSample at = surface_sample(surface, mesh_point + s * direction);
        ++steps;
        float slope = dot(at.gradient, direction);
        float next = 0.0;
        if (slope < 0.0) {  // F falls towards the surface: from inside a step lands in front, by convexity
            if (at.value > 0.0) outside = s;
            next = max(s - at.value / slope, outside);
        } else if (at.value <= 0.0) {
            next = outside;  // inside, past the deepest point: a step would head for the back
        } else {
            on_surface = false;  // outside, past the nearest approach: this ray misses
            break;
        }
        bool converged = abs(next - s) <= SURFACE_STEP_TOLERANCE * (1.0 + s);
        s = next;
        if (converged) break;
    }
    vec3 normal = shaded_normal(surface, mesh_point + s * direction);
    return SurfacePoint((1.0 + s) * mesh_point_eye, surface.object_to_eye * normal, steps, on_surface);
}

// ---- the ray-cast object: no mesh, the view ray met with the surface itself ----

// Whether a ray meets the sphere |p| = radius about the origin, and where it enters: the egg lies
// within 5.01 of its centre (egg.h's kEggBoundingSphereRadius: it bulges past 5 near its bottom
// pole), the sphere within its radius.
bool enters_bounding_sphere(vec3 origin, vec3 direction, float radius, out float entry) {
    float a = dot(direction, direction), b = dot(origin, direction), c = dot(origin, origin) - radius * radius;
    float discriminant = b * b - a * c;
    entry = discriminant < 0.0 ? 0.0 : (-b - sqrt(discriminant)) / a;
    return discriminant >= 0.0;
}

// The ray through the proxy's point, p(s) = box point + s·(box point − eye), s = −1 at the eye, met
// with F by Newton from where it enters the bounding sphere (or from the eye, inside it): F is convex
// along the ray, so each step lands short of the first root and the steps climb to it; a step that
// meets F rising while still outside has passed the ray's nearest approach: a miss. Measured from the
// box's point, float keeps the hit to that point's precision, whatever the eye's distance.
SurfacePoint cast_onto_surface(SurfaceSettings surface, vec3 box_point_eye, vec3 box_point) {
    vec3 eye = (surface.eye_to_object * vec4(0.0, 0.0, 0.0, 1.0)).xyz;
    vec3 direction = box_point - eye;
    float bound = (surface.shape == SURFACE_SHAPE_SPHERE ? surface.sphere_radius : 5.01) * 1.0001;
    float entry;
    bool on_surface = enters_bounding_sphere(box_point, direction, bound, entry);
    float s = max(entry, -1.0);
    int steps = 0;
    for (int i = 0; i < MAX_RAY_CAST_STEPS && on_surface; ++i) {
        SurfaceSample at = surface_sample(surface, box_point + s * direction);
        ++steps;
        float slope = dot(at.gradient, direction);
        if (at.value <= 0.0) break;  // inside by rounding at the root: the root itself, to float
        if (!(slope < 0.0)) {
            on_surface = false;
            break;
        }
        float next = s - at.value / slope;
        bool converged = abs(next - s) <= SURFACE_STEP_TOLERANCE * (1.0 + s);
        s = next;
        if (converged) break;
    }
    vec3 normal = shaded_normal(surface, box_point + s * direction);
    return SurfacePoint((1.0 + s) * box_point_eye, surface.object_to_eye * normal, steps, on_surface);
}
