// The bench's comparison renderers: phonglab's frame with one thing it does not do put back (no
// culling, one program for every scene, unindexed, the mesh uploaded every frame) or in a flat
// colour, to measure what each part of the frame costs. Built from the gl library's pieces (gpu_mesh.h,
// object_programs.h, line_program.h, overlays.h, culling.h, frame_target.h), the same code
// gl::Renderer draws with; they draw in a HeadlessRenderer's context.
#pragma once

#include <cstddef>
#include <vector>

#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/image/image.h"
#include "phonglab/core/model/mesh.h"
#include "phonglab/core/scene/scene.h"
#include "phonglab/gl/gpu_mesh.h"
#include "phonglab/gl/line_program.h"
#include "phonglab/gl/object_programs.h"
#include "phonglab/gl/overlays.h"
#include "phonglab/headless/headless_renderer.h"

namespace phonglab::bench {

// How a comparison frame is drawn; the defaults draw what gl::Renderer draws. Every choice but
// flat_colour and ray_cast draws the same image.
struct DrawOptions {
    bool cull_back_faces = true;      // false: back faces rasterised too, as a renderer without culling does
    bool cull_clusters = true;        // with cull_back_faces: runs of triangles that all face away are not
                                      // sent at all (triangle_clusters.h); false: GL's culling alone
    bool flat_colour = false;         // true: the object in its material's diffuse colour, unlit (the floor
                                      // a lit frame is measured against)
    bool indexed = true;              // false: one vertex buffer of the triangles' corners, glDrawArrays
    bool one_program = false;         // true: one program for every scene, the lighting model chosen and
                                      // the lights looped over at run time
    bool upload_every_frame = false;  // true: the object's mesh sent again before every frame
    bool ray_cast = false;            // true: gl::Renderer's own frame with the object ray-cast, no mesh
                                      // (ObjectDrawing::ray_cast); the other choices are then the defaults
    bool operator==(const DrawOptions&) const = default;

    // A "plain VBO renderer": one unindexed buffer, one program, no culling.
    static DrawOptions plain() { return {.cull_back_faces = false, .indexed = false, .one_program = true}; }
};

// The mesh as its triangles' corners, three vertices per triangle, in the order of their first
// vertex: for the egg, row by row around the axis, as a plain loop over the grid (the lab's) emits
// them, not phonglab's patch order. Without culling the order decides how many back faces are
// shaded before the front faces hide them, so the plain renderer keeps the plain order.
std::vector<Vertex> corners_of(const Mesh& mesh);

class ComparisonRenderer {
public:
    // Draws in `context`'s context, which must outlive it.
    explicit ComparisonRenderer(HeadlessRenderer& context);
    ComparisonRenderer(const ComparisonRenderer&) = delete;
    ComparisonRenderer& operator=(const ComparisonRenderer&) = delete;

    void set_draw_options(const DrawOptions& options);

    // As HeadlessRenderer::draw and render: the scene drawn the way the options say.
    void draw(const Scene& scene, int width, int height);
    Image render(const Scene& scene, int width, int height);

    std::size_t mesh_uploads() const { return uploads_; }              // every upload, as gl::Renderer counts
    std::size_t object_indices_sent() const { return sent_indices_; }  // indices, or corners, last frame

private:
    void update_meshes(const Scene& scene, int width, int height);
    void draw_object(const Scene& scene, const FrameSetup& frame);

    HeadlessRenderer& context_;
    DrawOptions options_;
    gl::ObjectPrograms programs_;
    gl::LineProgram lines_;
    gl::GpuMesh object_, object_corners_;
    gl::Overlays overlays_;
    TessellationResolver resolver_;
    ObjectSettings uploaded_object_;
    Mesh mesh_;
    std::vector<TriangleCluster> clusters_;
    std::vector<Vertex> corners_;
    bool has_mesh_ = false, has_corners_ = false;
    std::size_t uploads_ = 0, sent_indices_ = 0;
};

}  // namespace phonglab::bench
