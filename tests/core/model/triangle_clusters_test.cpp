// Cluster culling: a cluster said to face away holds only triangles that face away (with the
// margin), the bounds hold every triangle, and on the default view it leaves out a good share.
#include "catch_compat.h"

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "phonglab/core/model/mesh.h"
#include "phonglab/core/model/triangle_clusters.h"

using namespace phonglab;

namespace {

struct NamedMesh {
    std::string name;
    Mesh mesh;
};

std::vector<NamedMesh> meshes() {
    std::vector<NamedMesh> all;
    for (int n : {2, 3, 7, 16, 64, 256}) all.push_back({"egg " + std::to_string(n), build_egg_mesh(n, NormalMode::fixed)});
    all.push_back({"sphere 10x10", build_sphere_mesh(3.0, 10, 10)});
    all.push_back({"sphere 40x30", build_sphere_mesh(3.0, 40, 30)});
    return all;
}

glm::dvec3 corner(const Mesh& mesh, std::size_t t, int k) {
    return glm::dvec3(mesh.vertices[mesh.indices[3 * t + k]].position);
}

glm::dvec3 face_normal(const Mesh& mesh, std::size_t t) {
    return glm::cross(corner(mesh, t, 1) - corner(mesh, t, 0), corner(mesh, t, 2) - corner(mesh, t, 0));
}

double angle_between(glm::dvec3 a, glm::dvec3 b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// Eyes all around and inside the objects (whose extent is about 5), near and far.
std::vector<glm::dvec3> eyes() {
    std::vector<glm::dvec3> all = {{0, 0, 20}, {0, 0, 6}, {0, 30, 1e-3}, {0, -30, 0}, {12, 3, -7}, {0, 0, 0}};
    std::mt19937 random(20261212);
    std::normal_distribution<double> gaussian;
    std::uniform_real_distribution<double> log_distance(std::log(0.5), std::log(200.0));
    for (int k = 0; k < 150; ++k) {
        glm::dvec3 direction = glm::normalize(glm::dvec3(gaussian(random), gaussian(random), gaussian(random)));
        all.push_back(direction * std::exp(log_distance(random)));
    }
    return all;
}

std::size_t triangles_of(const TriangleCluster& cluster) { return cluster.index_count / 3; }

}  // namespace

TEST_CASE("triangle clusters: the bounds hold every triangle of their cluster", "[clusters]") {
    for (const NamedMesh& m : meshes()) {
        std::vector<TriangleCluster> clusters = triangle_clusters(m.mesh, 64);
        std::size_t covered = 0;
        for (const TriangleCluster& cluster : clusters) {
            REQUIRE(cluster.first_index == covered);
            covered += cluster.index_count;
            for (std::size_t t = cluster.first_index / 3; t < cluster.first_index / 3 + triangles_of(cluster); ++t) {
                for (int k = 0; k < 3; ++k) REQUIRE(glm::length(corner(m.mesh, t, k) - cluster.centre) <= cluster.radius + 1e-12);
                glm::dvec3 n = face_normal(m.mesh, t);
                if (glm::length(n) > 0.0) REQUIRE(angle_between(n, cluster.axis) <= cluster.spread + 1e-12);
            }
        }
        CAPTURE(m.name);
        CHECK(covered == m.mesh.indices.size());
    }
}

TEST_CASE("triangle clusters: a cluster that faces away holds only back faces, each by the margin", "[clusters]") {
    const std::vector<glm::dvec3> all_eyes = eyes();
    std::size_t culled_clusters = 0, checked_corners = 0, violations = 0;
    std::string first_violation;
    for (const NamedMesh& m : meshes())
        for (std::size_t size : {std::size_t{1}, std::size_t{16}, std::size_t{200}}) {
            if (size == 1 && m.mesh.triangle_count() > 10000) continue;  // N = 256 one by one: minutes
            for (const TriangleCluster& cluster : triangle_clusters(m.mesh, size))
                for (glm::dvec3 eye : all_eyes) {
                    if (!faces_away(cluster, eye)) continue;
                    ++culled_clusters;
                    for (std::size_t t = cluster.first_index / 3; t < (cluster.first_index + cluster.index_count) / 3; ++t) {
                        glm::dvec3 n = face_normal(m.mesh, t);
                        if (!(glm::length(n) > 0.0)) continue;
                        for (int k = 0; k < 3; ++k, ++checked_corners) {
                            // Back-facing: the outward normal points away from the eye, and the eye
                            // is at least the margin off the triangle's plane.
                            double angle = angle_between(n, corner(m.mesh, t, k) - eye);
                            if (angle <= std::numbers::pi / 2 - kClusterCullMargin + 1e-9) continue;
                            if (violations++ == 0)
                                first_violation = m.name + ", clusters of " + std::to_string(size) + ", triangle " +
                                                  std::to_string(t) + ": " + std::to_string(angle) + " rad";
                        }
                    }
                }
        }
    CAPTURE(culled_clusters, checked_corners, first_violation);
    CHECK(violations == 0);
    CHECK(culled_clusters > 10000);  // the test saw the culling at work
}

TEST_CASE("triangle clusters: degenerate clusters and an eye inside the bounds are never culled", "[clusters]") {
    Mesh flat;
    flat.vertices = MeshBuffer<Vertex>(3, Vertex{{1, 2, 3}, {0, 0, 1}});
    flat.indices = MeshBuffer<std::uint32_t>{0, 1, 2};
    std::vector<TriangleCluster> clusters = triangle_clusters(flat, 8);
    REQUIRE(clusters.size() == 1);
    CHECK(clusters[0].spread == std::numbers::pi);
    CHECK_FALSE(faces_away(clusters[0], {100, 0, 0}));

    TriangleCluster cluster;
    cluster.index_count = 3;
    cluster.radius = 1.0;
    cluster.axis = {0, 0, 1};
    cluster.spread = 0.0;
    CHECK(faces_away(cluster, {0, 0, -10}));  // behind it, along the axis
    CHECK_FALSE(faces_away(cluster, {0, 0, -0.5}));  // in the sphere
    CHECK_FALSE(faces_away(cluster, {0, 0, 10}));    // in front
    CHECK_FALSE(faces_away(cluster, {10, 0, -0.1}));  // nearly in the plane: within the margin
}

TEST_CASE("triangle clusters: the default view leaves out most back faces, in few ranges", "[clusters]") {
    const glm::dvec3 eye{0, 0, 20};  // the default camera
    for (int n : {64, 256}) {
        Mesh mesh = build_egg_mesh(n, NormalMode::fixed);
        std::vector<TriangleCluster> clusters = triangle_clusters(mesh, (mesh.triangle_count() + 255) / 256);
        std::vector<IndexRange> ranges = front_ranges(clusters, eye);
        std::size_t sent = 0, front = 0;
        for (std::size_t r = 0; r < ranges.size(); ++r) {
            sent += ranges[r].index_count;
            if (r > 0) REQUIRE(ranges[r].first_index > ranges[r - 1].first_index + ranges[r - 1].index_count);
        }
        for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
            if (glm::dot(face_normal(mesh, t), corner(mesh, t, 0) - eye) < 0.0) front += 3;
        CAPTURE(n, sent, front, mesh.indices.size(), ranges.size());
        CHECK(sent >= front);
        CHECK(sent <= 0.65 * static_cast<double>(mesh.indices.size()));
        CHECK(ranges.size() <= 2 * kEggColumnBlocks);
    }
}
