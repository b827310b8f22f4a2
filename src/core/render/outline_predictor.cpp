// The outline prediction (outline_predictor.h): the silhouette of the egg of revolution from the
// profile's second fundamental form, sampled along the circles of latitude and seen through the view.
#include "core/render/outline_predictor.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "phonglab/core/model/egg.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "core/render/tessellation_view.h"

namespace phonglab {
namespace tessellation {
namespace {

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

}  // namespace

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

}  // namespace tessellation

double predicted_silhouette_deviation(const Scene& scene, int n, int width, int height) {
    return tessellation::deviation_at(tessellation::silhouette_pieces(scene, width, height), n);
}

}  // namespace phonglab
