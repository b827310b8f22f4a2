#include "phonglab/core/model/triangle_clusters.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace phonglab {
namespace {

// The angle between two vectors, accurate also near 0 and π (acos of a dot product is not).
double angle_between(glm::dvec3 a, glm::dvec3 b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

TriangleCluster bound(const Mesh& mesh, std::size_t first_triangle, std::size_t end_triangle) {
    TriangleCluster cluster;
    cluster.first_index = static_cast<std::uint32_t>(3 * first_triangle);
    cluster.index_count = static_cast<std::uint32_t>(3 * (end_triangle - first_triangle));
    auto corner = [&](std::size_t t, int k) { return glm::dvec3(mesh.vertices[mesh.indices[3 * t + k]].position); };
    auto unit_normal = [&](std::size_t t, glm::dvec3& n) {  // false for a triangle of zero area
        n = glm::cross(corner(t, 1) - corner(t, 0), corner(t, 2) - corner(t, 0));
        double length = glm::length(n);
        if (!(length > 0.0)) return false;
        n /= length;
        return true;
    };

    // Two passes. First the corners' bounding box (its centre is the sphere's) and the sum of the
    // unit face normals (its direction is the cone's axis); then the farthest corner from the centre
    // and the widest normal from the axis.
    glm::dvec3 low(INFINITY), high(-INFINITY), sum(0.0), n;
    for (std::size_t t = first_triangle; t < end_triangle; ++t) {
        for (int k = 0; k < 3; ++k) {
            low = glm::min(low, corner(t, k));
            high = glm::max(high, corner(t, k));
        }
        if (unit_normal(t, n)) sum += n;
    }
    cluster.centre = 0.5 * (low + high);
    bool has_axis = glm::length(sum) > 0.0;  // false: no triangle with an area, or normals that cancel
    if (has_axis) cluster.axis = glm::normalize(sum);
    double farthest = 0.0, smallest_cos = 1.0;  // farthest: squared
    for (std::size_t t = first_triangle; t < end_triangle; ++t) {
        for (int k = 0; k < 3; ++k) {
            glm::dvec3 d = corner(t, k) - cluster.centre;
            farthest = std::max(farthest, glm::dot(d, d));
        }
        if (has_axis && unit_normal(t, n)) smallest_cos = std::min(smallest_cos, glm::dot(cluster.axis, n));
    }
    cluster.radius = std::sqrt(farthest) * (1.0 + 1e-12);  // rounded up: the sphere must hold them all
    // acos is coarse near 0 (about 1e-8 rad here), far below kClusterCullMargin; widened by that much.
    cluster.spread = has_axis ? std::min(std::acos(std::clamp(smallest_cos, -1.0, 1.0)) + 1e-7, std::numbers::pi)
                              : std::numbers::pi;
    return cluster;
}

}  // namespace

std::vector<TriangleCluster> triangle_clusters(const Mesh& mesh, std::size_t triangles_per_cluster) {
    std::vector<TriangleCluster> clusters;
    const std::size_t triangles = mesh.triangle_count(), size = std::max<std::size_t>(triangles_per_cluster, 1);
    for (std::size_t first = 0; first < triangles; first += size)
        clusters.push_back(bound(mesh, first, std::min(first + size, triangles)));
    return clusters;
}

// A triangle with unit normal n and a point p is back-facing from the eye e when the angle between
// n and p − e is below π/2. With n within `spread` of the axis and p in the sphere, that angle is
// at most spread + angle(axis, centre − e) + asin(radius / |centre − e|).
bool faces_away(const TriangleCluster& cluster, glm::dvec3 eye) {
    if (!(cluster.spread < std::numbers::pi / 2)) return false;
    glm::dvec3 to_centre = cluster.centre - eye;
    double distance = glm::length(to_centre);
    if (!(distance > cluster.radius)) return false;  // the eye is in or on the sphere
    double widest = cluster.spread + angle_between(cluster.axis, to_centre) + std::asin(cluster.radius / distance);
    return widest <= std::numbers::pi / 2 - kClusterCullMargin;
}

std::vector<IndexRange> front_ranges(const std::vector<TriangleCluster>& clusters, glm::dvec3 eye) {
    std::vector<IndexRange> ranges;
    for (const TriangleCluster& cluster : clusters) {
        if (cluster.index_count == 0 || faces_away(cluster, eye)) continue;
        if (!ranges.empty() && ranges.back().first_index + ranges.back().index_count == cluster.first_index)
            ranges.back().index_count += cluster.index_count;
        else
            ranges.push_back({cluster.first_index, cluster.index_count});
    }
    return ranges;
}

}  // namespace phonglab
