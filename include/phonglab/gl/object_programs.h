// The pieces gl::Renderer draws phonglab's frame with, public so that another renderer (the bench's
// comparison renderers) is built from the same code instead of a copy. All need a current GL 3.3
// core context in which GL is loaded (load_gl, or a gl::Renderer made in it).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "phonglab/core/render/frame.h"
#include "phonglab/core/image/image.h"
#include "phonglab/core/model/mesh.h"
#include "phonglab/core/scene/scene.h"
#include "phonglab/core/model/triangle_clusters.h"
#include "phonglab/gl/renderer.h"

namespace phonglab::gl {

// Loads GL through `loader` and checks for 3.3 core; throws GlError saying what the context offers.
void load_gl(GlLoader loader);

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

// Which program lights the object. A program built for one model and a fixed number of lights (the
// loop unrolled, the array indexed by constants) leaves out what the scene does not need: llvmpipe
// runs both sides of a branch under a mask and gathers from an array indexed by a variable. phonglab
// draws with those; `generic` (the model and the light count read at run time, `model` and `lights`
// unused) is the one program a renderer with one shader for every scene pays for.
struct ProgramKey {
    ShadingRate rate;
    LightingModel model;
    int lights;  // 0 … kMaxLights
    bool generic = false;
};

// The object's programs, each linked when first used.
class ObjectPrograms {
public:
    // Links `now`'s programs at once, so that a broken shader fails here and not mid-frame (a
    // failure throws GlError with the stage, the program and the info log).
    explicit ObjectPrograms(const std::vector<ProgramKey>& now = {});
    ~ObjectPrograms();
    ObjectPrograms(const ObjectPrograms&) = delete;
    ObjectPrograms& operator=(const ObjectPrograms&) = delete;

    // Links key's program where it is not yet (throwing the same errors), makes it current and sets the
    // frame's uniforms: the matrices, the material, the lights and the lighting model.
    void use(const ProgramKey& key, const Scene& scene, const FrameSetup& frame);

private:
    struct Programs;
    std::unique_ptr<Programs> programs_;
};

// The unlit program: lines in one colour (normals, markers), or the object in one colour.
class LineProgram {
public:
    LineProgram();
    ~LineProgram();
    LineProgram(const LineProgram&) = delete;
    LineProgram& operator=(const LineProgram&) = delete;
    void use(const glm::dmat4& model_view_projection, glm::dvec3 colour) const;

private:
    unsigned program_ = 0;
    int model_view_projection_ = -1, colour_ = -1;
};

// The normal lines and the light markers, drawn over the object.
class Overlays {
public:
    Overlays();  // uploads the light marker
    // Rebuilds the normal lines of `mesh` where they are shown and the mesh or their length changed
    // since the last update; true when it uploaded.
    bool update(const Scene& scene, const Mesh& mesh, bool mesh_changed);
    // Over a width×height target; `style` the viewer's markers (renderer.h), plain by default.
    void draw(const LineProgram& lines, const Scene& scene, const FrameSetup& frame, int width, int height,
              const MarkerStyle& style = {}) const;

private:
    void draw_hidden_markers(const LineProgram& lines, const glm::dmat4& view_projection, const Scene& scene,
                             const FrameSetup& frame) const;
    void draw_marker(const LineProgram& lines, const glm::dmat4& model_view_projection, glm::dvec3 colour,
                     glm::dvec3 background, const MarkerStyle& style, glm::ivec2 size) const;
    void draw_ring(const LineProgram& lines, const glm::dmat4& view_projection, const FrameSetup& frame,
                   std::size_t selected, glm::ivec2 size) const;

    GpuMesh normal_lines_, marker_, ring_;
    double uploaded_normal_length_ = -1.0;  // -1: none uploaded, or stale
};

// The viewport, the depth test, and the framebuffer cleared to the background with alpha 0 (nothing
// covered yet).
void begin_frame(const Scene& scene, int width, int height);

// GL's back-face test on or off; the meshes are wound counter-clockwise seen from outside.
void cull_back_faces(bool on);

// The runs of triangles gl::Renderer culls by for `mesh` (triangle_clusters.h).
std::size_t cluster_size(const Mesh& mesh);

// Waits until every command so far has finished (for timing frames).
void finish();

// The bound framebuffer's pixels, top row first (glFinish first).
Image read_pixels(int width, int height);

}  // namespace phonglab::gl
