// The auto tessellation's two predictions, both judged on what the camera sees: the silhouette's
// chord sagitta in pixels (closed form per silhouette point, ∝ 1/N², wherever the mesh's outline
// could enter the image) and the mean shading error at pixel samples (rays through a jittered grid of
// the image meet the exact surface; the N-mesh's triangle on the same ray is interpolated as GL does),
// then the smallest even N meeting both targets.
#include "phonglab/core/render/auto_tessellation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "phonglab/core/model/egg.h"
#include "phonglab/core/model/ray_hit.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/core/model/lighting.h"

namespace phonglab {
namespace {

constexpr double kPi = std::numbers::pi;

// What a view needs to turn an eye-space point into window coordinates (pixels, y up).
struct View {
    glm::dmat4 view;
    glm::dmat4 projection;
    double near, far;
    int width, height;

    View(const Scene& scene, int w, int h)
        : near(scene.camera.near), far(scene.camera.far), width(w), height(h) {
        FrameSetup frame = frame_setup(scene, w, h);
        view = frame.view;
        projection = frame.projection;
    }

    glm::dvec3 eye_space(glm::dvec3 world) const { return glm::dvec3(view * glm::dvec4(world, 1.0)); }
    bool in_depth(glm::dvec3 eye) const { return -eye.z > near && -eye.z < far; }

    glm::dvec2 window(glm::dvec3 eye) const {
        glm::dvec4 clip = projection * glm::dvec4(eye, 1.0);
        return {(clip.x / clip.w + 1.0) * 0.5 * width, (clip.y / clip.w + 1.0) * 0.5 * height};
    }

    // How far, in pixels, the segment a–b stays from the image rectangle: 0 when it crosses it.
    double outside(glm::dvec2 a, glm::dvec2 b) const {
        if (crosses(a, b)) return 0.0;
        auto to_box = [&](glm::dvec2 p) {
            return glm::length(
                glm::dvec2(std::max({0.0, -p.x, p.x - width}), std::max({0.0, -p.y, p.y - height})));
        };
        auto to_segment = [&](glm::dvec2 p) {
            glm::dvec2 ab = b - a;
            double along =
                glm::dot(ab, ab) > 0.0 ? std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0) : 0.0;
            return glm::length(a + along * ab - p);
        };
        double distance = std::min(to_box(a), to_box(b));
        for (glm::dvec2 corner :
             {glm::dvec2(0, 0), glm::dvec2(width, 0), glm::dvec2(0, height), glm::dvec2(width, height)})
            distance = std::min(distance, to_segment(corner));
        return distance;
    }

private:
    bool crosses(glm::dvec2 a, glm::dvec2 b) const {  // Liang–Barsky against [0, w] × [0, h]
        double lo = 0.0, hi = 1.0;
        glm::dvec2 d = b - a;
        const double p[4] = {-d.x, d.x, -d.y, d.y}, q[4] = {a.x, width - a.x, a.y, height - a.y};
        for (int k = 0; k < 4; ++k) {
            if (p[k] == 0.0) {
                if (q[k] < 0.0) return false;
            } else if (double r = q[k] / p[k]; p[k] < 0.0) {
                lo = std::max(lo, r);
            } else {
                hi = std::min(hi, r);
            }
        }
        return lo <= hi;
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

// A piece of the silhouette between two neighbouring sample points: its sagitta at N = 1 in pixels
// (the larger of its ends) and how far it lies outside the image.
struct SilhouettePiece {
    double deviation_at_unit_n;
    double outside;

    // The smallest N at which this piece keeps the mesh's outline within `allowed` pixels of the true
    // one, or far enough outside the image (beyond a pixel) not to be seen: N² ≥ D / allowed, or
    // N² > D / (outside − 1).
    double required_n(double allowed) const {
        double within = std::sqrt(deviation_at_unit_n / allowed);
        return outside > 1.0 ? std::min(within, std::sqrt(deviation_at_unit_n / (outside - 1.0))) : within;
    }
    bool seen_at(int n) const { return outside <= deviation_at_unit_n / (static_cast<double>(n) * n) + 1.0; }
};

// The silhouette, sampled at 1024 circles of latitude over u ∈ (0, ½) (the rotation covers the whole
// egg with them), two points on each, joined into pieces along each branch.
std::vector<SilhouettePiece> silhouette_pieces(const Scene& scene, int width, int height) {
    const View view(scene, width, height);
    const glm::dvec3 eye = scene.camera.eye;
    const double azimuth = std::atan2(eye.z, eye.x);
    struct Point {
        glm::dvec2 window;
        double deviation;
    };
    // The point's window position and its sagitta per unit of II in pixels: the projection of a small
    // step along the inward normal (exact at any field of view, not only at the image centre).
    auto point_at = [&](const Meridian& m, double phi) -> std::optional<Point> {
        glm::dvec3 world(m.radius * std::cos(phi), m.height, m.radius * std::sin(phi));
        glm::dvec3 normal(m.normal_r * std::cos(phi), m.normal_y, m.normal_r * std::sin(phi));
        glm::dvec3 p = view.eye_space(world);
        if (!view.in_depth(p)) return std::nullopt;
        double step = 1e-6 * -p.z;
        glm::dvec2 here = view.window(p), inside = view.window(view.eye_space(world - step * normal));
        return Point{here, (m.ii_uu + m.ii_vv) / 8.0 * glm::length(inside - here) / step};
    };
    std::vector<SilhouettePiece> pieces;
    auto join = [&](const std::optional<Point>& a, const std::optional<Point>& b) {
        if (a && b)
            pieces.push_back({std::max(a->deviation, b->deviation), view.outside(a->window, b->window)});
        else if (a || b)
            pieces.push_back(
                {(a ? a : b)->deviation, view.outside((a ? a : b)->window, (a ? a : b)->window)});
    };
    constexpr int kRows = 1024, kAround = 64;
    std::vector<Meridian> rows;
    std::vector<bool> crossing;  // the row's circle of latitude holds silhouette points
    std::vector<double> cosines;
    for (int k = 0; k < kRows; ++k) {
        rows.push_back(meridian_at(0.5 * (k + 0.5) / kRows));
        cosines.push_back(silhouette_cosine(rows.back(), eye));
        crossing.push_back(std::abs(cosines.back()) <= 1.0);
    }
    std::optional<Point> previous[2];
    for (int k = 0; k < kRows; ++k) {
        const Meridian& m = rows[k];
        if (crossing[k]) {
            double spread = std::acos(cosines[k]);
            std::optional<Point> points[2];
            for (int branch = 0; branch < 2; ++branch) {
                points[branch] = point_at(m, azimuth + (branch ? spread : -spread));
                join(previous[branch], points[branch]);
                previous[branch] = points[branch];
            }
            // Where a run of rows begins or ends, the two branches close over the arc between them,
            // which coarse rows (the eye near the axis) leave wide: join them there.
            if (k == 0 || !crossing[k - 1] || k + 1 == kRows || !crossing[k + 1]) join(points[0], points[1]);
        } else {
            previous[0] = previous[1] = std::nullopt;
            if (k > 0 && !crossing[k - 1] && (cosines[k] > 0.0) != (cosines[k - 1] > 0.0)) {
                // Jumped over [−1, 1] between two rows (the eye on the axis, or nearly): the
                // silhouette is a whole circle of latitude there.
                std::optional<Point> last = point_at(m, 0.0);
                for (int a = 1; a <= kAround; ++a) {
                    std::optional<Point> point = point_at(m, 2.0 * kPi * a / kAround);
                    join(last, point);
                    last = point;
                }
            }
        }
    }
    return pieces;
}

double deviation_at(const std::vector<SilhouettePiece>& pieces, int n) {
    double largest = 0.0;
    for (const SilhouettePiece& piece : pieces)
        if (piece.seen_at(n))
            largest = std::max(largest, piece.deviation_at_unit_n / (static_cast<double>(n) * n));
    return largest;
}

// ---- the shading ----

// A pixel sample: the eye-space ray through a point of the image and what the exact image shows there.
struct PixelSample {
    glm::dvec3 direction;  // eye space, z = −1
    double u, v;           // the exact surface point the ray meets
    glm::dvec3 colour;     // shade() there, with the normal the mesh's vertices would carry
};

// Rays through a grid over the part of the image the egg can cover: at most kGrid × kGrid, jittered
// (R2 jitter: even in every cell, never on a lattice the mesh could alias with) or at the pixel
// centres themselves. Each sample stands for the same number of pixels, so their mean is the image's
// mean over what the camera sees, close-ups and narrow fields of view included.
constexpr int kGrid = 32;

class ShadingProbe {
public:
    ShadingProbe(const Scene& scene, int width, int height) : scene_(scene), view_(scene, width, height) {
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

    // Whether the egg's part of the image spans at most kGrid pixels each way, so that the samples
    // are its pixel centres themselves: few, where the egg is small.
    bool at_pixel_centres() const { return at_pixel_centres_; }

    // Mean |mesh − exact| per channel over the samples, in 1/255 units: on each sample's ray, the
    // N-mesh's triangle there interpolated as GL does (per fragment the position and the normal,
    // renormalised by shade(); per vertex the corners' colours).
    double mean_error(int n) const {
        if (samples_.empty()) return 0.0;
        double total = 0.0;
        for (const PixelSample& sample : samples_) total += error_at(sample, n);
        return total / static_cast<double>(samples_.size());
    }

private:
    // X(u, v) = o + t·d by Newton's method from `start`: accepted when it converges to a point inside
    // the parameter square, within [t_min, t_max], where the surface faces the ray — on the convex egg
    // that is the ray's entry point.
    static std::optional<glm::dvec2> newton_entry(const Ray& ray, glm::dvec2 start) {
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

    // Where along one axis of the image the samples go: over the egg's projected bounding box only,
    // at every pixel centre when it spans at most kGrid pixels (a small egg is then sampled where the
    // image is), else at kGrid jittered points.
    struct Span {
        double lo = 0.0, step = 1.0;
        int count = 0;
        bool centres = true;
        double at(int index, double jitter) const {
            return lo + step * (index + (centres ? 0.5 : std::fmod(0.5 + jitter, 1.0)));
        }
    };

    Span span_of(int axis, int pixels) const {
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

    struct Vertex {
        glm::dvec3 position, normal, colour;
    };

    Vertex vertex(int i, int j, int n) const {
        double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
        glm::dvec3 normal =
            scene_.object.normals == NormalMode::fixed ? egg_normal_fixed(u, v) : egg_normal_raw(u, v);
        Vertex corner{view_.eye_space(egg_point(u, v)), normal_matrix_ * normal, glm::dvec3(0.0)};
        if (per_vertex()) corner.colour = colour(corner.position, corner.normal);
        return corner;
    }

    // The cell (i, j)–(i + 1, j + 1) of the N-grid holding the sample, split along a–c as egg_mesh.cpp
    // does, or one triangle where a row is a pole (even N: rows 0, N/2 and N); of its triangles the
    // one the ray passes through (or comes closest to), interpolated at the ray's point.
    // The mesh's colour where the ray meets the cell's triangle that it passes through (or comes
    // closest to: `inside` is the smallest barycentric weight, ≥ 0 inside).
    struct MeshHit {
        double inside = -std::numeric_limits<double>::infinity();
        glm::dvec3 colour{0.0};
    };

    void try_cell(const PixelSample& sample, int i, int j, int n, MeshHit& best) const {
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

    // The cell (i, j)–(i + 1, j + 1) of the N-grid holding the sample's exact point, split along a–c
    // as egg_mesh.cpp does, or one triangle where a row is a pole (even N: rows 0, N/2 and N). Near
    // the cell's edges the ray may meet a neighbour instead (the mesh lies inside the surface): then
    // the 8 around it, across the seams too — X(u, v) for v beyond 1 is X(1 − u, v − 1). Where the
    // neighbour's colour differs sharply (raw normals flip across the seam) that is the error.
    double error_at(const PixelSample& sample, int n) const {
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

    glm::dvec3 colour(glm::dvec3 position, glm::dvec3 normal) const {
        return shade(scene_.material, lights_, scene_.lighting.model, position, normal);
    }
    bool per_vertex() const { return scene_.lighting.shading == ShadingRate::vertex; }

    const Scene& scene_;
    View view_;
    glm::dmat3 normal_matrix_;
    std::vector<PointLight> lights_;
    std::vector<PixelSample> samples_;
    bool at_pixel_centres_ = false;
};

// The sampled prediction lands within about 15 % of the measured mean: aim that far below the target
// so that the N it picks meets it when measured.
constexpr double kShadingMargin = 0.85;

int even_at_least(double n) {
    double clamped =
        std::clamp(n, static_cast<double>(kMinAutoTessellation), static_cast<double>(kMaxTessellation));
    int whole = static_cast<int>(std::ceil(clamped));
    return std::min(whole + whole % 2, kMaxTessellation);
}

// An even N in [start, kMaxTessellation] whose error(N) ≤ goal, within 6 % of the smallest (error
// taken to fall with N); nullopt when none. Most scenes meet it at the start (the silhouette's N): one
// evaluation. Otherwise the error's 1/N² fall gives the next guess, and a short bisection the rest.
template <class Error>
std::optional<int> smallest_even_from(int start, double goal, Error error) {
    double first = error(start);
    if (first <= goal) return start;
    int lo = start, hi = even_at_least(1.05 * start * std::sqrt(first / goal));
    while (error(hi) > goal) {
        if (hi == kMaxTessellation) return std::nullopt;
        lo = hi;
        hi = std::min(2 * hi, kMaxTessellation);
    }
    while (hi - lo > std::max(2, hi / 16)) {  // error(hi) ≤ goal < error(lo)
        int middle = (lo + hi) / 2;
        middle += middle % 2;
        (error(middle) <= goal ? hi : lo) = middle;
    }
    return hi;
}

}  // namespace

double predicted_silhouette_deviation(const Scene& scene, int n, int width, int height) {
    return deviation_at(silhouette_pieces(scene, width, height), n);
}

double predicted_shading_error(const Scene& scene, int n, int width, int height) {
    return ShadingProbe(scene, width, height).mean_error(n);
}

TessellationEstimate estimate_tessellation(const Scene& scene, int width, int height,
                                           const ErrorTarget& target) {
    TessellationEstimate estimate;
    double needed = 0.0;
    for (const SilhouettePiece& piece : silhouette_pieces(scene, width, height))
        needed = std::max(needed, piece.required_n(target.max_silhouette_deviation));
    estimate.silhouette_n = even_at_least(needed);
    bool silhouette_met = needed <= kMaxTessellation;
    ShadingProbe probe(scene, width, height);
    std::optional<int> shading_n = smallest_even_from(estimate.silhouette_n, kShadingMargin * target.max_mean,
                                                      [&](int n) { return probe.mean_error(n); });
    estimate.shading_n = shading_n.value_or(kMaxTessellation);
    estimate.n = std::max(estimate.silhouette_n, estimate.shading_n);
    if (probe.at_pixel_centres()) estimate.n = std::max(estimate.n, kSmallObjectTessellation);
    estimate.target_met = silhouette_met && shading_n.has_value();
    return estimate;
}

double outline_target(int samples) {
    if (samples <= 1) return ErrorTarget{}.max_silhouette_deviation;
    return 0.25 / samples;
}

ErrorTarget error_target(const Scene& scene) {
    ErrorTarget target;
    target.max_silhouette_deviation = outline_target(scene.samples);
    return target;
}

TessellationEstimate estimate_tessellation(const Scene& scene, int width, int height) {
    return estimate_tessellation(scene, width, height, error_target(scene));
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
