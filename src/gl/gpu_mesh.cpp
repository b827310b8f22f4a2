#include "phonglab/gl/gpu_mesh.h"

#include <cstddef>
#include <cstdint>
#include <string>

#include "gl/gl_api.h"
#include "gl/shader_program.h"

namespace phonglab::gl {
namespace {

#if PHONGLAB_GLES
// WEBGL_multi_draw, which emscripten enables where the browser has it: the hundreds of ranges of a
// frame in one call, where a call each costs WebGL's validation every time.
bool webgl_multi_draw() {
    static const bool offered = [] {
        const char* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
        return extensions && std::string(extensions).find("WEBGL_multi_draw") != std::string::npos;
    }();
    return offered;
}
#endif

void set_vertex_layout() {
    glEnableVertexAttribArray(kPositionLocation);
    glVertexAttribPointer(kPositionLocation, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(kNormalLocation);
    glVertexAttribPointer(kNormalLocation, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, normal)));
}

}  // namespace

GpuMesh::GpuMesh() {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glGenBuffers(1, &ebo_);
}

GpuMesh::~GpuMesh() {
    glDeleteBuffers(1, &ebo_);
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
}

void GpuMesh::upload(const Mesh& mesh) {
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)),
                 mesh.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(),
                 GL_STATIC_DRAW);
    set_vertex_layout();
    count_ = static_cast<GLsizei>(mesh.indices.size());
    indexed_ = true;
}

void GpuMesh::upload_corners(const std::vector<Vertex>& corners) {
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(corners.size() * sizeof(Vertex)), corners.data(),
                 GL_STATIC_DRAW);
    set_vertex_layout();
    count_ = static_cast<GLsizei>(corners.size());
    indexed_ = false;
}

void GpuMesh::upload_lines(const std::vector<glm::vec3>& points) {
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(points.size() * sizeof(glm::vec3)), points.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(kPositionLocation);
    glVertexAttribPointer(kPositionLocation, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    count_ = static_cast<GLsizei>(points.size());
    indexed_ = false;
}

void GpuMesh::draw_triangles() const {
    glBindVertexArray(vao_);
    if (indexed_)
        glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
    else
        glDrawArrays(GL_TRIANGLES, 0, count_);
}

void GpuMesh::draw_ranges(const std::vector<IndexRange>& ranges) const {
    std::vector<GLsizei> counts;
    std::vector<const void*> offsets;
    for (const IndexRange& range : ranges) {
        counts.push_back(static_cast<GLsizei>(range.index_count));
        offsets.push_back(
            reinterpret_cast<const void*>(std::uintptr_t{range.first_index} * sizeof(std::uint32_t)));
    }
    glBindVertexArray(vao_);
#if PHONGLAB_GLES  // OpenGL ES 3.0 has no glMultiDrawElements: WebGL's where offered, else a call a range
    if (webgl_multi_draw()) {
        glMultiDrawElementsWEBGL(GL_TRIANGLES, counts.data(), GL_UNSIGNED_INT, offsets.data(),
                                 static_cast<GLsizei>(ranges.size()));
        return;
    }
    for (std::size_t i = 0; i < ranges.size(); ++i)
        glDrawElements(GL_TRIANGLES, counts[i], GL_UNSIGNED_INT, offsets[i]);
#else
    glMultiDrawElements(GL_TRIANGLES, counts.data(), GL_UNSIGNED_INT, offsets.data(),
                        static_cast<GLsizei>(ranges.size()));
#endif
}

void GpuMesh::draw_lines() const {
    glBindVertexArray(vao_);
    glDrawArrays(GL_LINES, 0, count_);
}

}  // namespace phonglab::gl
