// The exact ray-caster: the egg as the convex solid x² + z² ≤ r(y)², the sphere as |p| ≤ r, each ray's
// first hit lit through shade() in eye space, as the shaders light a fragment; one ray through each
// pixel centre, or K stratified rays averaged over the pixel's area.
#include "phonglab/core/render/exact_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/model/egg.h"
#include "phonglab/core/model/lighting.h"

namespace phonglab {
namespace {

// w = u(1 − u) at height y, and 1 − 4w = (2u − 1)², which cancels to noise near the top pole when
// computed as written: (1 − 4w)(1 + 4w) = 1 − 16w² = (5 − y) / 10, and 5 − y is exact there.
struct ProfileAtHeight {
    double w;
    double one_minus_4w;
};

ProfileAtHeight profile_at(double y) {
    y = std::clamp(y, -kEggHalfHeight, kEggHalfHeight);
    double w = std::sqrt((y + 5.0) / 160.0);
    return {w, (5.0 - y) / (10.0 * (1.0 + 4.0 * w))};
}

struct Interval {
    double lo, hi;
    bool empty() const { return !(lo <= hi); }
    Interval operator&(Interval other) const { return {std::max(lo, other.lo), std::min(hi, other.hi)}; }
};

constexpr Interval kEverything{-INFINITY, INFINITY};
constexpr Interval kNothing{INFINITY, -INFINITY};

// The t where the ray's y lies in [−5, 5].
Interval slab(const Ray& ray) {
    if (ray.direction.y == 0.0) return std::abs(ray.origin.y) <= kEggHalfHeight ? kEverything : kNothing;
    double t0 = (-kEggHalfHeight - ray.origin.y) / ray.direction.y;
    double t1 = (kEggHalfHeight - ray.origin.y) / ray.direction.y;
    return {std::min(t0, t1), std::max(t0, t1)};
}

// The t where the ray lies within distance `radius` of the y axis.
Interval cylinder(const Ray& ray, double radius) {
    double a = ray.direction.x * ray.direction.x + ray.direction.z * ray.direction.z;
    double b = ray.origin.x * ray.direction.x + ray.origin.z * ray.direction.z;
    double c = ray.origin.x * ray.origin.x + ray.origin.z * ray.origin.z - radius * radius;
    if (a == 0.0) return c <= 0.0 ? kEverything : kNothing;
    double discriminant = b * b - a * c;
    if (discriminant < 0.0) return kNothing;
    double root = std::sqrt(discriminant);
    return {(-b - root) / a, (-b + root) / a};  // the cylinder is only a bound: no care for cancellation
}

// Distance from the axis minus the radius at that height: negative inside. Along a ray it is convex
// in t on the slab (a convex function minus the concave r of a linear y), so {gap < 0} is one interval.
double radial_gap(const Ray& ray, double t) {
    glm::dvec3 p = ray.origin + t * ray.direction;
    return std::sqrt(p.x * p.x + p.z * p.z) - egg_radius_at(p.y);
}

// A t in [lo, hi] with a negative gap, by golden-section descent on the convex gap; none when the
// bracket has shrunk to a 1e-15 share of the chord (a miss, or a touch too fine for any pixel to see).
std::optional<double> point_inside(const Ray& ray, double lo, double hi) {
    constexpr double kShrink = 0.6180339887498949;  // 1 / φ, and 0.618⁷² < 1e-15
    constexpr int kSteps = 72;
    double a = lo, b = hi;
    double c = b - kShrink * (b - a), d = a + kShrink * (b - a);
    double gap_c = radial_gap(ray, c), gap_d = radial_gap(ray, d);
    for (int step = 0; step < kSteps; ++step) {
        if (gap_c < 0.0) return c;
        if (gap_d < 0.0) return d;
        if (gap_c < gap_d) {
            b = d;
            d = c;
            gap_d = gap_c;
            c = b - kShrink * (b - a);
            gap_c = radial_gap(ray, c);
        } else {
            a = c;
            c = d;
            gap_c = gap_d;
            d = a + kShrink * (b - a);
            gap_d = radial_gap(ray, d);
        }
    }
    return std::nullopt;
}

// The entry point between `outside` (gap ≥ 0) and `inside` (gap < 0), bisected down to adjacent
// doubles (at most 64 halvings of a chord shorter than 2¹⁰ units reach them).
double entry_point(const Ray& ray, double outside, double inside) {
    for (int step = 0; step < 128; ++step) {
        double middle = 0.5 * (outside + inside);
        if (middle == outside || middle == inside) break;
        (radial_gap(ray, middle) < 0.0 ? inside : outside) = middle;
    }
    return outside;
}

// (u, v) of a point on the egg: X(u, v) = (f·cos πv, g, f·sin πv) with f < 0 below u = ½, so the half
// z ≤ 0 is u ≤ ½ with (cos πv, sin πv) = (−x, −z) / |f|, and the half z > 0 is 1 − u with (x, z) / |f|.
SurfaceHit egg_hit(double t, glm::dvec3 p, NormalMode normals) {
    double u_low = egg_u_at(p.y);
    bool lower = p.z <= 0.0;
    double angle = lower ? std::atan2(0.0 - p.z, 0.0 - p.x) : std::atan2(p.z, p.x);  // 0.0 − z: never −0
    SurfaceHit hit;
    hit.t = t;
    hit.position = p;
    hit.u = lower ? u_low : 1.0 - u_low;
    hit.v = std::clamp(angle / std::numbers::pi, 0.0, 1.0);
    hit.normal = normals == NormalMode::fixed ? egg_normal_fixed(hit.u, hit.v) : egg_normal_raw(hit.u, hit.v);
    return hit;
}

std::uint8_t unorm8(double c) {  // GL's float → 8-bit UNORM: round to nearest
    return static_cast<std::uint8_t>(std::nearbyint(std::clamp(c, 0.0, 1.0) * 255.0));
}

void write_pixel(std::uint8_t* p, glm::dvec3 colour, std::uint8_t alpha) {
    p[0] = unorm8(colour.r);
    p[1] = unorm8(colour.g);
    p[2] = unorm8(colour.b);
    p[3] = alpha;
}

// Rays through pixel centres: the near-plane point of each pixel, unprojected once per frame's matrices.
class PixelRays {
public:
    PixelRays(const FrameSetup& frame, int width, int height)
        : inverse_projection_(glm::inverse(frame.projection)),
          inverse_view_(glm::inverse(frame.view)),
          width_(width),
          height_(height) {}

    Ray through(int x, int row) const { return through_window(x + 0.5, height_ - row - 0.5); }

    // Through the point (wx, wy) of GL's window coordinates: pixel (x, row)'s centre is
    // (x + ½, height − row − ½), y up.
    Ray through_window(double wx, double wy) const {
        double ndc_x = 2.0 * wx / width_ - 1.0, ndc_y = 2.0 * wy / height_ - 1.0;
        glm::dvec3 near_point = unproject(ndc_x, ndc_y, -1.0), far_point = unproject(ndc_x, ndc_y, 1.0);
        Ray ray;
        ray.origin = glm::dvec3(inverse_view_ * glm::dvec4(0.0, 0.0, 0.0, 1.0));
        ray.direction = glm::dmat3(inverse_view_) * near_point;  // eye at t = 0, near plane at t = 1
        ray.t_min = 1.0;
        ray.t_max = far_point.z / near_point.z;
        return ray;
    }

private:
    glm::dvec3 unproject(double x, double y, double z) const {
        glm::dvec4 p = inverse_projection_ * glm::dvec4(x, y, z, 1.0);
        return glm::dvec3(p) / p.w;
    }

    glm::dmat4 inverse_projection_, inverse_view_;
    int width_, height_;
};

// Whether the ring of radius r around window point (wx, wy) lies wholly on the side `inside` says.
bool ring_on_one_side(const PixelRays& rays, const ObjectSettings& object, double wx, double wy, double r,
                      bool inside) {
    constexpr int kRays = 32;
    for (int k = 0; k < kRays; ++k) {
        double angle = 2.0 * std::numbers::pi * k / kRays;
        bool hit =
            intersect_object(rays.through_window(wx + r * std::cos(angle), wy + r * std::sin(angle)), object)
                .has_value();
        if (hit != inside) return false;
    }
    return true;
}

// √samples, or 0 where samples is no square of 1 … 16.
int rays_per_side(int samples) {
    for (int side = 1; side <= 16; ++side)
        if (side * side == samples) return side;
    return 0;
}

// Where in its cell ray `k` of pixel (x, row) goes: a point in [0, 1)², from a hash of the three (splitmix64)
// with a fixed seed, so the image is the same on every run and in any order the pixels are visited.
glm::dvec2 cell_jitter(int x, int row, int k) {
    auto mix = [](std::uint64_t z) {
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    };
    std::uint64_t key = 0x5eed'0000'0000'0000ull ^ (std::uint64_t(std::uint32_t(x)) << 32) ^
                        (std::uint64_t(std::uint32_t(row)) << 8) ^ std::uint64_t(std::uint32_t(k));
    std::uint64_t a = mix(key + 0x9e3779b97f4a7c15ull), b = mix(a + 0x9e3779b97f4a7c15ull);
    constexpr double kUnit = 1.0 / 9007199254740992.0;  // 2⁻⁵³: the top 53 bits as a double in [0, 1)
    return {static_cast<double>(a >> 11) * kUnit, static_cast<double>(b >> 11) * kUnit};
}

}  // namespace

OutlineDistance exact_outline_distance(const Scene& scene, int width, int height) {
    constexpr double kFarthest = 8.0, kResolution = 1.0 / 64.0;
    return [rays = PixelRays(frame_setup(scene, width, height), width, height), object = scene.object,
            height](int x, int row, double floor) {
        double wx = x + 0.5, wy = height - row - 0.5;
        bool inside = intersect_object(rays.through_window(wx, wy), object).has_value();
        if (floor >= kFarthest || !ring_on_one_side(rays, object, wx, wy, floor, inside)) return floor;
        double near = floor, far = kFarthest;  // the ring at `near` is on one side; at `far` maybe not
        if (ring_on_one_side(rays, object, wx, wy, far, inside)) return far;
        while (far - near > kResolution) {
            double middle = 0.5 * (near + far);
            (ring_on_one_side(rays, object, wx, wy, middle, inside) ? near : far) = middle;
        }
        return near;
    };
}

double egg_radius_at(double y) {
    ProfileAtHeight p = profile_at(y);
    return 45.0 * p.w * (1.0 - p.w) * std::sqrt(p.one_minus_4w);
}

double egg_u_at(double y) {
    // u = (1 − sqrt(1 − 4w)) / 2, rewritten without the cancellation near the bottom pole.
    ProfileAtHeight p = profile_at(y);
    return 2.0 * p.w / (1.0 + std::sqrt(p.one_minus_4w));
}

glm::dvec3 egg_implicit_gradient(glm::dvec3 p) {
    // r² = 2025·(1 − 4w)·w²·(1 − w)² and dw/dy = 1 / (320w): the w of dr²/dw cancels, so
    // dr²/dy = (2025 / 160)·(1 − w)·((1 − 4w)(1 − 2w) − 2w(1 − w)) is finite at both poles.
    ProfileAtHeight h = profile_at(p.y);
    double dr2_dy =
        2025.0 / 160.0 * (1.0 - h.w) * (h.one_minus_4w * (1.0 - 2.0 * h.w) - 2.0 * h.w * (1.0 - h.w));
    return {2.0 * p.x, -dr2_dy, 2.0 * p.z};
}

std::optional<SurfaceHit> intersect_egg(const Ray& ray, NormalMode normals) {
    Interval span = slab(ray) & cylinder(ray, kEggBoundingRadius) & Interval{ray.t_min, ray.t_max};
    if (span.empty()) return std::nullopt;
    double start_gap = radial_gap(ray, span.lo);
    if (start_gap < 0.0) return std::nullopt;  // starts inside: only the clipped-away front was visible
    double t = span.lo;
    if (start_gap > 0.0) {
        std::optional<double> inside = point_inside(ray, span.lo, span.hi);
        if (!inside) return std::nullopt;
        t = entry_point(ray, span.lo, *inside);
    }
    return egg_hit(t, ray.origin + t * ray.direction, normals);
}

std::optional<SurfaceHit> intersect_sphere(const Ray& ray, double radius) {
    // |o + t·d|² = r²: a·t² + 2b·t + c = 0; roots q / a and c / q with q = −(b + sign(b)·√(b² − ac)),
    // which never subtracts nearly equal numbers.
    const glm::dvec3 &o = ray.origin, &d = ray.direction;
    double a = glm::dot(d, d), b = glm::dot(o, d), c = glm::dot(o, o) - radius * radius;
    double discriminant = b * b - a * c;
    if (discriminant < 0.0 || a == 0.0) return std::nullopt;
    double q = -(b + std::copysign(std::sqrt(discriminant), b));
    double t0 = q / a, t1 = q != 0.0 ? c / q : t0;
    double entry = std::min(t0, t1);
    if (entry < ray.t_min || entry > ray.t_max) return std::nullopt;  // behind, starting inside, or beyond
    SurfaceHit hit;
    hit.t = entry;
    hit.position = o + entry * d;
    hit.normal = hit.position / radius;
    return hit;
}

std::optional<SurfaceHit> intersect_object(const Ray& ray, const ObjectSettings& object) {
    return object.shape == Shape::sphere ? intersect_sphere(ray, object.radius)
                                         : intersect_egg(ray, object.normals);
}

Ray pixel_ray(const FrameSetup& frame, int width, int height, int x, int row) {
    return PixelRays(frame, width, height).through(x, row);
}

bool exact_samples_valid(int samples) {
    return rays_per_side(samples) > 0;
}

Image render_exact(const Scene& scene, int width, int height) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("render_exact: the size must be positive");
    const int side = rays_per_side(scene.samples);
    if (side == 0)
        throw std::invalid_argument("render_exact: " + std::to_string(scene.samples) +
                                    " rays per pixel: " + kExactSamplesRule);
    FrameSetup frame = frame_setup(scene, width, height);
    PixelRays rays(frame, width, height);
    glm::dmat3 normal_matrix(frame.view);  // a rotation: its own inverse transpose
    // The colour a ray brings back, clamped as a sample of the 8-bit framebuffer is; none on a miss.
    // Nothing of the object with the eye inside it, as the GPU and the reference draw it.
    const bool drawn = !camera_inside_object(scene);
    auto ray_colour = [&](const Ray& ray) -> std::optional<glm::dvec3> {
        std::optional<SurfaceHit> hit = drawn ? intersect_object(ray, scene.object) : std::nullopt;
        if (!hit) return std::nullopt;
        glm::dvec3 position(frame.view * glm::dvec4(hit->position, 1.0));
        glm::dvec3 colour =
            shade(scene.material, frame.lights, scene.lighting.model, position, normal_matrix * hit->normal);
        return glm::clamp(colour, 0.0, 1.0);
    };
    Image image(width, height);
    for (int row = 0; row < height; ++row) {
        for (int x = 0; x < width; ++x) {
            std::uint8_t* pixel = image.pixel(x, row);
            if (side == 1) {  // the pixel centre alone: the point-sampled image
                std::optional<glm::dvec3> colour = ray_colour(rays.through(x, row));
                write_pixel(pixel, colour.value_or(scene.background), colour ? 255 : 0);
                continue;
            }
            // A side × side grid of cells over the pixel (window y up: the row spans
            // [height − row − 1, height − row]), one ray through a jittered point of each.
            glm::dvec3 sum(0.0);
            int covered = 0;
            for (int j = 0; j < side; ++j)
                for (int i = 0; i < side; ++i) {
                    glm::dvec2 offset = cell_jitter(x, row, j * side + i);
                    double wx = x + (i + offset.x) / side, wy = height - row - 1 + (j + offset.y) / side;
                    std::optional<glm::dvec3> colour = ray_colour(rays.through_window(wx, wy));
                    sum += colour.value_or(scene.background);
                    covered += colour.has_value();
                }
            const double count = static_cast<double>(side * side);
            write_pixel(pixel, sum / count,
                        static_cast<std::uint8_t>(std::nearbyint(covered / count * 255.0)));
        }
    }
    return image;
}

}  // namespace phonglab
