// The auto tessellation's two predictions: the silhouette's chord sagitta in pixels (closed form per
// silhouette point, ∝ 1/N²) and the mean shading error of the mesh's interpolation (sampled over the
// surface, no rasterising), then the smallest even N meeting both targets.
#include "phonglab/core/auto_tessellation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "phonglab/core/egg.h"
#include "phonglab/core/frame.h"
#include "phonglab/core/lighting.h"

namespace phonglab {
namespace {

constexpr double kPi = std::numbers::pi;

// What a view needs to turn a world point into pixels: eye-space depth and pixels per world unit.
struct View {
    glm::dmat4 view;
    glm::dmat4 projection;
    double near = 0.1;
    double pixels_at_unit_depth = 0.0;  // focal length in pixels: the larger of x and y

    View(const Scene& scene, int width, int height) {
        FrameSetup frame = frame_setup(scene, width, height);
        view = frame.view;
        projection = frame.projection;
        near = scene.camera.near;
        pixels_at_unit_depth = std::max(projection[0][0] * width, projection[1][1] * height) / 2.0;
    }

    glm::dvec3 eye_space(glm::dvec3 world) const { return glm::dvec3(view * glm::dvec4(world, 1.0)); }

    // In front of the near plane and inside the view (with a margin of a few pixels' worth).
    bool visible(glm::dvec3 eye) const {
        if (-eye.z <= near) return false;
        glm::dvec4 clip = projection * glm::dvec4(eye, 1.0);
        return std::abs(clip.x) <= 1.05 * clip.w && std::abs(clip.y) <= 1.05 * clip.w;
    }
};

// ---- the silhouette ----

// The profile at u ∈ (0, ½) in its meridian plane: radius ρ = −f, height g, the outward unit normal
// (n_r, n_y) = (g′, f′) / |(f′, g′)|, and |X_uu·n|, |X_vv·n| (the second fundamental form in u and v;
// X_uu = (−f″, g″) in the plane, X_vv = −π²ρ radially; II has no uv term on a surface of revolution).
struct Meridian {
    double radius, height, normal_r, normal_y, ii_uu, ii_vv;
};

Meridian meridian_at(double u) {
    EggProfile p = egg_profile(u);
    double t = u * (u - 1.0), s = 2.0 * u - 1.0;
    double d2f = -45.0 * (20.0 * t + 8.0) * s;  // f″
    double d2g = 320.0 * (2.0 * t + s * s);     // g″
    double length = std::hypot(p.df, p.dg);
    double normal_r = p.dg / length, normal_y = p.df / length;
    return {-p.f,
            p.g,
            normal_r,
            normal_y,
            std::abs(-d2f * normal_r + d2g * normal_y),
            kPi * kPi * -p.f * normal_r};
}

// cos(φ − α) at the silhouette points of the circle of latitude (n·(p − eye) = 0 there), with α the
// eye's azimuth: ±∞ or NaN when the eye is on the axis.
double silhouette_cosine(const Meridian& m, glm::dvec3 eye) {
    double eye_r = std::hypot(eye.x, eye.z);
    return (m.normal_r * m.radius + m.normal_y * (m.height - eye.y)) / (m.normal_r * eye_r);
}

// max over the silhouette of (|II_uu| + |II_vv|) / 8 · pixels per unit: the deviation at N = 1.
double silhouette_deviation_at_unit_n(const Scene& scene, int width, int height) {
    const View view(scene, width, height);
    const glm::dvec3 eye = scene.camera.eye;
    const double azimuth = std::atan2(eye.z, eye.x);
    constexpr int kSamples = 1024;  // over u ∈ (0, ½), which the rotation covers the whole egg with
    double largest = 0.0, previous_cosine = NAN;
    auto consider = [&](const Meridian& m, double phi) {
        glm::dvec3 eye_point = view.eye_space({m.radius * std::cos(phi), m.height, m.radius * std::sin(phi)});
        if (!view.visible(eye_point)) return;
        double pixels_per_unit = view.pixels_at_unit_depth / -eye_point.z;
        largest = std::max(largest, (m.ii_uu + m.ii_vv) / 8.0 * pixels_per_unit);
    };
    for (int k = 0; k < kSamples; ++k) {
        Meridian m = meridian_at(0.5 * (k + 0.5) / kSamples);
        double cosine = silhouette_cosine(m, eye);
        if (std::abs(cosine) <= 1.0) {
            double spread = std::acos(cosine);
            consider(m, azimuth + spread);
            consider(m, azimuth - spread);
        } else if (k > 0 && !(std::abs(previous_cosine) <= 1.0) &&
                   (cosine > 0.0) != (previous_cosine > 0.0)) {
            // Jumped over [−1, 1] between two rows (the eye near the axis): the silhouette is a whole
            // circle of latitude there; any four points stand for it.
            for (double phi : {0.0, 0.5 * kPi, kPi, 1.5 * kPi}) consider(m, phi);
        }
        previous_cosine = cosine;
    }
    return largest;
}

// ---- the shading ----

// A point of the egg in eye space: position and normal (the mesh's vertices carry exactly these).
struct SurfacePoint {
    glm::dvec3 position;
    glm::dvec3 normal;
};

class ShadingProbe {
public:
    ShadingProbe(const Scene& scene, int width, int height)
        : scene_(scene), view_(scene, width, height), normal_matrix_(view_.view) {
        lights_ = frame_setup(scene, width, height).lights;
    }

    SurfacePoint point(double u, double v) const {
        glm::dvec3 normal =
            scene_.object.normals == NormalMode::fixed ? egg_normal_fixed(u, v) : egg_normal_raw(u, v);
        return {view_.eye_space(egg_point(u, v)), normal_matrix_ * normal};
    }

    // The parameters of the surface point that the eye's ray through the mesh point `seen` meets,
    // near X(u, v): one Newton step on the tangent plane at X(u, v), moved at most `reach` in u and v
    // (a grazing ray's step is unreliable, and it covers almost no pixels anyway).
    glm::dvec2 seen_at(glm::dvec3 seen, double u, double v, double reach) const {
        glm::dvec3 origin = view_.eye_space(egg_point(u, v));
        glm::dvec3 du = normal_matrix_ * egg_du(u, v), dv = normal_matrix_ * egg_dv(u, v);
        glm::dvec3 normal = glm::cross(du, dv);
        double along = glm::dot(seen, normal);
        if (along == 0.0) return {u, v};
        glm::dvec3 offset = seen * (glm::dot(origin, normal) / along) - origin;  // in the tangent plane
        double uu = glm::dot(du, du), uv = glm::dot(du, dv), vv = glm::dot(dv, dv);
        double det = uu * vv - uv * uv;
        if (!(det > 0.0)) return {u, v};
        double ou = glm::dot(offset, du), ov = glm::dot(offset, dv);
        double step_u = std::clamp((vv * ou - uv * ov) / det, -reach, reach);
        double step_v = std::clamp((uu * ov - uv * ou) / det, -reach, reach);
        return {std::clamp(u + step_u, 0.0, 1.0), v + step_v};
    }

    glm::dvec3 colour(glm::dvec3 position, glm::dvec3 normal) const {
        return shade(scene_.material, lights_, scene_.lighting.model, position, normal);
    }

    // The pixels a patch of the surface du·dv around (u, v) covers, up to a constant: its area times
    // the perspective's n·p / z³; zero where it faces away or is out of view.
    double pixel_weight(double u, double v) const {
        SurfacePoint p = point(u, v);
        double area = glm::length(egg_normal_cross(u, v));
        double facing = -glm::dot(glm::normalize(p.normal), p.position);  // n·(eye − p), eye at the origin
        if (!(area > 0.0) || facing <= 0.0 || !view_.visible(p.position)) return 0.0;
        double depth = -p.position.z;
        return area * facing / (depth * depth * depth);
    }

    bool per_vertex() const { return scene_.lighting.shading == ShadingRate::vertex; }

private:
    const Scene& scene_;
    View view_;
    glm::dmat3 normal_matrix_;
    std::vector<PointLight> lights_;
};

// A grid cell of the N-mesh, (i, j) to (i + 1, j + 1), with its corners a = (i, j), b = (i+1, j),
// c = (i+1, j+1), d = (i, j+1) as egg_mesh.cpp names them: split along a–c, or a fan to the pole where
// a row is one (even N only: the poles are rows 0, N/2 and N).
class MeshCell {
public:
    MeshCell(const ShadingProbe& probe, int i, int j, int n) : probe_(probe), i_(i), j_(j), n_(n) {
        for (int k = 0; k < 4; ++k) {
            corner_[k] = probe.point(corner_u(k), corner_v(k));
            if (probe.per_vertex()) corner_colour_[k] = probe.colour(corner_[k].position, corner_[k].normal);
        }
        starts_on_pole_ = i == 0 || 2 * i == n;
        ends_on_pole_ = i + 1 == n || 2 * (i + 1) == n;
    }

    // Mean |mesh − exact| over the cell per channel, in 1/255 units: the edge midpoints of its two
    // triangles (exact for a quadratic error), the shared diagonal's midpoint counted for both.
    double error() const {
        constexpr double nodes[5][3] = {
            {0.5, 0.0, 1.0}, {1.0, 0.5, 1.0}, {0.5, 1.0, 1.0}, {0.0, 0.5, 1.0}, {0.5, 0.5, 2.0}};
        double total = 0.0;
        for (const auto& node : nodes) total += node[2] * error_at(node[0], node[1]);
        return total / 6.0;
    }

private:
    enum { a, b, c, d };
    double corner_u(int k) const { return static_cast<double>(i_ + (k == b || k == c)) / n_; }
    double corner_v(int k) const { return static_cast<double>(j_ + (k == c || k == d)) / n_; }

    // The interpolation weights of the corners at (s, t) ∈ [0, 1]² of the cell, s along u.
    void weights(double s, double t, double w[4]) const {
        if (starts_on_pole_) {  // a ≡ d: triangle (a, b, c), the pole to the far edge
            w[a] = 1.0 - s, w[b] = s * (1.0 - t), w[c] = s * t, w[d] = 0.0;
        } else if (ends_on_pole_) {  // b ≡ c: triangle (a, c, d)
            w[a] = (1.0 - s) * (1.0 - t), w[b] = 0.0, w[c] = s, w[d] = (1.0 - s) * t;
        } else if (s >= t) {
            w[a] = 1.0 - s, w[b] = s - t, w[c] = t, w[d] = 0.0;
        } else {
            w[a] = 1.0 - t, w[b] = 0.0, w[c] = s, w[d] = t - s;
        }
    }

    double error_at(double s, double t) const {
        double w[4];
        weights(s, t, w);
        glm::dvec3 position(0.0), normal(0.0), colour(0.0);
        for (int k = 0; k < 4; ++k) {
            position += w[k] * corner_[k].position;
            normal += w[k] * corner_[k].normal;
            colour += w[k] * corner_colour_[k];
        }
        if (!probe_.per_vertex()) colour = probe_.colour(position, normal);
        glm::dvec2 seen = probe_.seen_at(position, (i_ + s) / n_, (j_ + t) / n_, 1.0 / n_);
        SurfacePoint exact = probe_.point(seen.x, seen.y);
        glm::dvec3 difference = glm::abs(colour - probe_.colour(exact.position, exact.normal));
        return 255.0 * (difference.r + difference.g + difference.b) / 3.0;
    }

    const ShadingProbe& probe_;
    int i_, j_, n_;
    SurfacePoint corner_[4];
    glm::dvec3 corner_colour_[4]{};
    bool starts_on_pole_ = false, ends_on_pole_ = false;
};

constexpr int kShadingCells = 24;  // per side of the (u, v) square
// The sampled prediction lands within about 10 % of the measured mean (README): aim that far below
// the target so that the N it picks meets it when measured.
constexpr double kShadingMargin = 0.9;

int even_at_least(double n) {
    double clamped =
        std::clamp(n, static_cast<double>(kMinTessellation), static_cast<double>(kMaxTessellation));
    int whole = static_cast<int>(std::ceil(clamped));
    return std::min(whole + whole % 2, kMaxTessellation);
}

// The smallest even N in [kMinTessellation, kMaxTessellation] for which `fits` holds, taking `fits`
// to be monotone in N; kMaxTessellation when none does.
template <class Fits>
int smallest_even(Fits fits) {
    int lo = kMinTessellation, hi = 64;  // most scenes settle below 64: bracket from there
    while (!fits(hi)) {
        if (hi == kMaxTessellation) return hi;
        lo = hi;
        hi = std::min(2 * hi, kMaxTessellation);
    }
    if (fits(lo)) return lo;
    while (hi - lo > 2) {  // fits(hi), !fits(lo)
        int middle = (lo + hi) / 2;
        middle += middle % 2;
        (fits(middle) ? hi : lo) = middle;
    }
    return hi;
}

}  // namespace

double predicted_silhouette_deviation(const Scene& scene, int n, int width, int height) {
    return silhouette_deviation_at_unit_n(scene, width, height) / (static_cast<double>(n) * n);
}

double predicted_shading_error(const Scene& scene, int n, int width, int height) {
    ShadingProbe probe(scene, width, height);
    double weighted_error = 0.0, total_weight = 0.0;
    for (int ku = 0; ku < kShadingCells; ++ku) {
        for (int kv = 0; kv < kShadingCells; ++kv) {
            double u = (ku + 0.5) / kShadingCells, v = (kv + 0.5) / kShadingCells;
            double weight = probe.pixel_weight(u, v);
            if (weight == 0.0) continue;
            int i = std::min(static_cast<int>(u * n), n - 1), j = std::min(static_cast<int>(v * n), n - 1);
            weighted_error += weight * MeshCell(probe, i, j, n).error();
            total_weight += weight;
        }
    }
    return total_weight > 0.0 ? weighted_error / total_weight : 0.0;
}

TessellationEstimate estimate_tessellation(const Scene& scene, int width, int height,
                                           const ErrorTarget& target) {
    TessellationEstimate estimate;
    double deviation_at_one = silhouette_deviation_at_unit_n(scene, width, height);
    estimate.silhouette_n = even_at_least(std::sqrt(deviation_at_one / target.max_silhouette_deviation));
    estimate.shading_n = smallest_even([&](int n) {
        return predicted_shading_error(scene, n, width, height) <= kShadingMargin * target.max_mean;
    });
    estimate.n = std::max(estimate.silhouette_n, estimate.shading_n);
    return estimate;
}

ObjectSettings resolved_object(const Scene& scene, int width, int height) {
    ObjectSettings object = scene.object;
    if (object.shape == Shape::egg && object.tessellation == kAutoTessellation)
        object.tessellation = estimate_tessellation(scene, width, height).n;
    return object;
}

const ObjectSettings& TessellationResolver::resolve(const Scene& scene, int width, int height) {
    Scene key = scene;
    key.overlays = {};  // what the estimate does not read
    key.background = {};
    if (!valid_ || width != width_ || height != height_ || !(key == scene_)) {
        resolved_ = resolved_object(scene, width, height);
        scene_ = key;
        width_ = width;
        height_ = height;
        valid_ = true;
    }
    return resolved_;
}

}  // namespace phonglab
