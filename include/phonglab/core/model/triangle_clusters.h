// Culling on the CPU, before the GPU sees a triangle: runs of consecutive triangles with a bound on
// their face normals and their extent, so that a frame can leave out every run that faces away
// from the eye instead of sending its vertices through the vertex stage and its triangles through
// clipping and setup only for GL's back-face test to drop them there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "phonglab/core/model/mesh.h"

namespace phonglab {

struct TriangleCluster {
    std::uint32_t first_index = 0, index_count = 0;  // a range of Mesh::indices
    glm::dvec3 centre{0.0};  // a sphere around the cluster's vertices
    double radius = 0.0;
    glm::dvec3 axis{0.0};   // every face normal (outward: counter-clockwise seen from outside)
    double spread = 0.0;    // is within `spread` radians of `axis`; π when no bound is known
};

// The mesh's triangles in order, cut into runs of triangles_per_cluster (the last run shorter).
// Triangles of zero area are left out of the bounds: GL draws nothing for them either.
std::vector<TriangleCluster> triangle_clusters(const Mesh& mesh, std::size_t triangles_per_cluster);

// Whether every triangle of the cluster is back-facing seen from `eye`, with a margin: true only
// where each one's plane is at least kClusterCullMargin radians from passing through the eye, so that
// GL, deciding on snapped window coordinates, culls each of them too.
inline constexpr double kClusterCullMargin = 0.02;
bool faces_away(const TriangleCluster& cluster, glm::dvec3 eye);

struct IndexRange {
    std::uint32_t first_index = 0, index_count = 0;
    bool operator==(const IndexRange&) const = default;
};

// The clusters that may have a front face seen from `eye`, adjacent ones merged into one range.
std::vector<IndexRange> front_ranges(const std::vector<TriangleCluster>& clusters, glm::dvec3 eye);

}  // namespace phonglab
