// The exact ray-caster: each ray's first hit on the analytic surface (ray_hit.h) lit through shade()
// in eye space, as the shaders light a fragment; one ray through each pixel centre, or K stratified
// rays averaged over the pixel's area.
#include "phonglab/core/render/exact_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "phonglab/core/model/lighting.h"
#include "phonglab/core/scene/camera_clearance.h"

namespace phonglab {
namespace {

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

std::optional<SurfaceHit> intersect_object(const Ray& ray, const ObjectSettings& object) {
    return object.shape == Shape::sphere ? intersect_sphere(ray, object.radius)
                                         : intersect_egg(ray, object.normals);
}

Ray pixel_ray(const FrameSetup& frame, int width, int height, int x, int row) {
    return PixelRays(frame, width, height).through(x, row);
}

std::vector<int> exact_sample_counts() {
    std::vector<int> counts;
    for (int side = 1; side <= 16; ++side) counts.push_back(side * side);
    return counts;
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
