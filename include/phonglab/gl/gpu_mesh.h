// A mesh or a set of lines on the GPU: its vertex array and buffers. One of the pieces gl::Renderer
// draws its frame with, public so that the bench's comparison renderers are built from the same
// code; needs a current GL 3.3 core context in which GL is loaded (a gl::Renderer made in it).
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "phonglab/core/model/mesh.h"
#include "phonglab/core/model/triangle_clusters.h"

namespace phonglab::gl {

// A vertex array with its buffers: a mesh (indexed, or as its triangles' corners) or lines.
class GpuMesh {
public:
    GpuMesh();
    ~GpuMesh();
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    void upload(const Mesh& mesh);                                  // vertices and an index buffer
    void upload_corners(const std::vector<Vertex>& corners);        // three vertices per triangle, no indices
    void upload_lines(const std::vector<glm::vec3>& points);        // two points per line
    void draw_triangles() const;                                    // every triangle uploaded
    void draw_ranges(const std::vector<IndexRange>& ranges) const;  // runs of the index buffer
    void draw_lines() const;
    std::size_t count() const { return static_cast<std::size_t>(count_); }  // indices, else vertices

private:
    unsigned vao_ = 0, vbo_ = 0, ebo_ = 0;
    int count_ = 0;
    bool indexed_ = false;
};

}  // namespace phonglab::gl
