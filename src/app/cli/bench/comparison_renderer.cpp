#include "app/cli/bench/comparison_renderer.h"

#include <algorithm>

#include "phonglab/core/render/frame.h"
#include "phonglab/gl/culling.h"
#include "phonglab/gl/frame_target.h"

namespace phonglab::bench {

std::vector<Vertex> corners_of(const Mesh& mesh) {
    std::vector<std::size_t> triangles(mesh.triangle_count());
    for (std::size_t t = 0; t < triangles.size(); ++t) triangles[t] = t;
    auto first_vertex = [&](std::size_t t) {
        return std::min({mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]});
    };
    std::stable_sort(triangles.begin(), triangles.end(),
                     [&](std::size_t a, std::size_t b) { return first_vertex(a) < first_vertex(b); });
    std::vector<Vertex> corners;
    corners.reserve(mesh.indices.size());
    for (std::size_t t : triangles)
        for (int k = 0; k < 3; ++k) corners.push_back(mesh.vertices[mesh.indices[3 * t + k]]);
    return corners;
}

ComparisonRenderer::ComparisonRenderer(HeadlessRenderer& context) : context_(context) {}

void ComparisonRenderer::set_draw_options(const DrawOptions& options) {
    options_ = options;
}

void ComparisonRenderer::draw(const Scene& scene, int width, int height) {
    context_.make_current(width, height);
    update_meshes(scene, width, height);
    FrameSetup frame = frame_setup(scene, width, height);
    gl::begin_frame(scene, width, height);
    draw_object(scene, frame);
    overlays_.draw(lines_, scene, frame, width, height);  // plain markers, as every rendered image
    gl::finish();
}

Image ComparisonRenderer::render(const Scene& scene, int width, int height) {
    draw(scene, width, height);
    return gl::read_pixels(width, height);
}

// As gl::Renderer: only what the scene changed, except that with upload_every_frame the object's
// mesh is sent again every frame, as a renderer without buffers on the GPU does.
void ComparisonRenderer::update_meshes(const Scene& scene, int width, int height) {
    const ObjectSettings& resolved = resolver_.resolve(scene, width, height);
    bool mesh_changed = !has_mesh_ || !same_mesh(uploaded_object_, resolved);
    if (mesh_changed) {
        mesh_ = build_object_mesh(resolved);
        clusters_ = triangle_clusters(mesh_, gl::cluster_size(mesh_));
        uploaded_object_ = resolved;
        has_mesh_ = true;
        has_corners_ = false;
    }
    if (mesh_changed || (options_.upload_every_frame && options_.indexed)) {
        object_.upload(mesh_);
        ++uploads_;
    }
    if (!options_.indexed && (!has_corners_ || options_.upload_every_frame)) {
        if (!has_corners_) corners_ = corners_of(mesh_);
        object_corners_.upload_corners(corners_);
        has_corners_ = true;
        ++uploads_;
    }
    if (overlays_.update(scene, mesh_, mesh_changed)) ++uploads_;
}

void ComparisonRenderer::draw_object(const Scene& scene, const FrameSetup& frame) {
    if (options_.flat_colour)
        lines_.use(frame.projection * frame.view, scene.material.diffuse);
    else
        programs_.use({scene.lighting.shading, scene.lighting.model.model,
                       static_cast<int>(frame.lights.size()), options_.one_program},
                      scene, frame);
    gl::cull_back_faces(options_.cull_back_faces);
    const gl::GpuMesh& mesh = options_.indexed ? object_ : object_corners_;
    if (options_.indexed && options_.cull_back_faces && options_.cull_clusters) {
        std::vector<IndexRange> ranges =
            front_ranges(clusters_, scene.camera.eye);  // the model matrix is the identity
        sent_indices_ = 0;
        for (const IndexRange& range : ranges) sent_indices_ += range.index_count;
        mesh.draw_ranges(ranges);
    } else {
        sent_indices_ = mesh.count();
        mesh.draw_triangles();
    }
    gl::cull_back_faces(false);
}

}  // namespace phonglab::bench
