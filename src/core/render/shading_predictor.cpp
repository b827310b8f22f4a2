// The shading prediction (shading_predictor.h): the samples' rays met on the exact surface by
// Newton's method (intersect_egg where it does not settle), and the N-mesh's cells on the same rays.
#include "core/render/shading_predictor.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "phonglab/core/model/egg.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/render/frame.h"

namespace phonglab {
namespace tessellation {

ShadingProbe::ShadingProbe(const Scene& scene, int width, int height)
    : scene_(scene), view_(scene, width, height) {
    normal_matrix_ = glm::dmat3(view_.view);
    lights_ = frame_setup(scene, width, height).lights;
    glm::dmat3 to_world = glm::transpose(normal_matrix_);  // a rotation
    Ray ray;
    ray.origin = scene.camera.eye;
    ray.t_min = scene.camera.near;
    ray.t_max = scene.camera.far;
    const Span columns = span_of(0, width), rows = span_of(1, height);
    at_pixel_centres_ = columns.centres && rows.centres;
    for (int k = 0; k < columns.count * rows.count; ++k) {
        double ndc_x = 2.0 * columns.at(k % columns.count, 0.7548776662466927 * k) / width - 1.0;
        double ndc_y = 2.0 * rows.at(k / columns.count, 0.5698402909980532 * k) / height - 1.0;
        glm::dvec3 direction(ndc_x / view_.projection[0][0], ndc_y / view_.projection[1][1], -1.0);
        ray.direction = to_world * direction;  // t is the eye-space depth
        // The previous sample's point is a good start for Newton's method (a few steps, against
        // intersect_egg's robust ~100); where it does not settle on a front-facing entry point
        // inside the parameter square, intersect_egg decides.
        std::optional<glm::dvec2> uv;
        if (k % columns.count > 0 && !samples_.empty())
            uv = newton_entry(ray, {samples_.back().u, samples_.back().v});
        if (!uv) {
            std::optional<SurfaceHit> hit = intersect_egg(ray, scene.object.normals);
            if (!hit) continue;
            uv = glm::dvec2(hit->u, hit->v);
        }
        glm::dvec3 normal = scene.object.normals == NormalMode::fixed ? egg_normal_fixed(uv->x, uv->y)
                                                                      : egg_normal_raw(uv->x, uv->y);
        samples_.push_back({direction, uv->x, uv->y,
                            colour(view_.eye_space(egg_point(uv->x, uv->y)), normal_matrix_ * normal)});
    }
}

double ShadingProbe::mean_error(int n) const {
    if (samples_.empty()) return 0.0;
    double total = 0.0;
    for (const PixelSample& sample : samples_) total += error_at(sample, n);
    return total / static_cast<double>(samples_.size());
}

std::optional<glm::dvec2> ShadingProbe::newton_entry(const Ray& ray, glm::dvec2 start) {
    double u = start.x, v = start.y, t = 0.0;
    glm::dvec3 p0 = egg_point(u, v);
    t = glm::dot(p0 - ray.origin, ray.direction) / glm::dot(ray.direction, ray.direction);
    for (int step = 0; step < 8; ++step) {
        glm::dvec3 residual = egg_point(u, v) - (ray.origin + t * ray.direction);
        glm::dvec3 du = egg_du(u, v), dv = egg_dv(u, v), dt = -ray.direction;
        double det = glm::dot(du, glm::cross(dv, dt));
        if (!(std::abs(det) > 1e-12)) return std::nullopt;
        // J·(Δu, Δv, Δt) = −residual, by Cramer's rule
        double delta_u = -glm::dot(residual, glm::cross(dv, dt)) / det;
        double delta_v = -glm::dot(du, glm::cross(residual, dt)) / det;
        double delta_t = -glm::dot(du, glm::cross(dv, residual)) / det;
        u += delta_u, v += delta_v, t += delta_t;
        if (!(u > 0.0 && u < 1.0 && v >= 0.0 && v <= 1.0)) return std::nullopt;
        if (std::abs(delta_u) + std::abs(delta_v) < 1e-12) {
            glm::dvec3 outward = egg_normal_cross(u, v) * (u < 0.5 ? 1.0 : -1.0);
            bool facing = glm::dot(outward, ray.direction) < 0.0;
            if (!facing || t < ray.t_min || t > ray.t_max) return std::nullopt;
            return glm::dvec2(u, v);
        }
    }
    return std::nullopt;
}

ShadingProbe::Span ShadingProbe::span_of(int axis, int pixels) const {
    double lo = 0.0, hi = pixels;
    bool all_in_front = true;
    double min = std::numeric_limits<double>::infinity(), max = -min;
    for (int corner = 0; corner < 8; ++corner) {
        glm::dvec3 world((corner & 1 ? 1 : -1) * kEggBoundingRadius,
                         (corner & 2 ? 1 : -1) * kEggHalfHeight,
                         (corner & 4 ? 1 : -1) * kEggBoundingRadius);
        glm::dvec3 eye = view_.eye_space(world);
        if (-eye.z <= view_.near) all_in_front = false;
        double w = view_.window(eye)[axis];
        min = std::min(min, w), max = std::max(max, w);
    }
    if (all_in_front) lo = std::clamp(std::floor(min), 0.0, hi), hi = std::clamp(std::ceil(max), lo, hi);
    Span span;
    span.lo = lo;
    int whole = static_cast<int>(hi - lo);
    if (whole <= kGrid) {
        span.count = whole;
    } else {
        span.count = kGrid, span.step = (hi - lo) / kGrid, span.centres = false;
    }
    return span;
}

ShadingProbe::Vertex ShadingProbe::vertex(int i, int j, int n) const {
    double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
    glm::dvec3 normal =
        scene_.object.normals == NormalMode::fixed ? egg_normal_fixed(u, v) : egg_normal_raw(u, v);
    Vertex corner{view_.eye_space(egg_point(u, v)), normal_matrix_ * normal, glm::dvec3(0.0)};
    if (per_vertex()) corner.colour = colour(corner.position, corner.normal);
    return corner;
}

void ShadingProbe::try_cell(const PixelSample& sample, int i, int j, int n, MeshHit& best) const {
    Vertex a = vertex(i, j, n), b = vertex(i + 1, j, n), c = vertex(i + 1, j + 1, n),
           d = vertex(i, j + 1, n);
    bool starts_on_pole = i == 0 || 2 * i == n, ends_on_pole = i + 1 == n || 2 * (i + 1) == n;
    const Vertex* triangles[2][3] = {{&a, &b, &c}, {&a, &c, &d}};
    int first = ends_on_pole ? 1 : 0, last = starts_on_pole ? 0 : 1;
    for (int t = first; t <= last; ++t) {
        const Vertex &p0 = *triangles[t][0], &p1 = *triangles[t][1], &p2 = *triangles[t][2];
        glm::dvec3 normal = glm::cross(p1.position - p0.position, p2.position - p0.position);
        double along = glm::dot(sample.direction, normal);
        if (along == 0.0) continue;
        glm::dvec3 x = sample.direction * (glm::dot(p0.position, normal) / along);
        double area = glm::dot(normal, normal);
        glm::dvec3 offset = x - p0.position;  // = w1·(p1 − p0) + w2·(p2 − p0)
        double w1 = glm::dot(glm::cross(offset, p2.position - p0.position), normal) / area;
        double w2 = glm::dot(glm::cross(p1.position - p0.position, offset), normal) / area;
        double w0 = 1.0 - w1 - w2;
        double inside = std::min({w0, w1, w2});
        if (!(inside > best.inside)) continue;
        best.inside = inside;
        best.colour = per_vertex() ? w0 * p0.colour + w1 * p1.colour + w2 * p2.colour
                                   : colour(x, w0 * p0.normal + w1 * p1.normal + w2 * p2.normal);
    }
}

double ShadingProbe::error_at(const PixelSample& sample, int n) const {
    int i = std::min(static_cast<int>(sample.u * n), n - 1),
        j = std::min(static_cast<int>(sample.v * n), n - 1);
    MeshHit best;
    try_cell(sample, i, j, n, best);
    if (best.inside < -1e-9) {
        for (int di = -1; di <= 1; ++di) {
            for (int dj = -1; dj <= 1; ++dj) {
                int ci = i + di, cj = j + dj;
                if (cj < 0 || cj >= n) ci = n - 1 - ci, cj = cj < 0 ? n - 1 : 0;
                if ((di == 0 && dj == 0) || ci < 0 || ci >= n) continue;
                try_cell(sample, ci, cj, n, best);
            }
        }
    }
    if (best.inside == -std::numeric_limits<double>::infinity()) return 0.0;  // a degenerate cell
    glm::dvec3 difference = glm::abs(glm::clamp(best.colour, 0.0, 1.0) - sample.colour);
    return 255.0 * (difference.r + difference.g + difference.b) / 3.0;
}

glm::dvec3 ShadingProbe::colour(glm::dvec3 position, glm::dvec3 normal) const {
    return shade(scene_.material, lights_, scene_.lighting.model, position, normal);
}

}  // namespace tessellation

double predicted_shading_error(const Scene& scene, int n, int width, int height) {
    return tessellation::ShadingProbe(scene, width, height).mean_error(n);
}

}  // namespace phonglab
