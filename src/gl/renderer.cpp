#include "phonglab/core/render/sample_counts.h"
#include "phonglab/gl/renderer.h"

#include <algorithm>
#include <string>

#include <glm/common.hpp>

#include "gl/gl_api.h"
#include "gl/gl_loading.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/core/model/triangle_clusters.h"
#include "phonglab/gl/culling.h"
#include "phonglab/gl/frame_target.h"
#include "phonglab/gl/gpu_mesh.h"
#include "phonglab/gl/line_program.h"
#include "gl/multisample_target.h"
#include "phonglab/gl/object_programs.h"
#include "phonglab/gl/overlays.h"

namespace phonglab::gl {

namespace {

// The default scene's programs, linked first: a broken shader fails before the first frame.
std::vector<ProgramKey> default_scene_programs() {
    const Scene defaults = default_scene();
    std::vector<ProgramKey> keys;
    for (ShadingRate rate : {ShadingRate::fragment, ShadingRate::vertex, ShadingRate::surface})
        keys.push_back({rate, defaults.lighting.model.model, static_cast<int>(defaults.lights.size())});
    return keys;
}

}  // namespace

struct Renderer::State {
    ObjectPrograms programs{
        default_scene_programs()};  // one per shading rate, lighting model and number of lights
    LineProgram lines;
    GpuMesh object;
    Overlays overlays;
    std::vector<TriangleCluster> clusters;  // of the uploaded object's index buffer
    bool has_mesh = false;
    TessellationResolver resolver;
    ObjectSettings uploaded_object;  // resolved: never "auto"
    MarkerStyle marker_style;
    ObjectDrawing drawing = ObjectDrawing::mesh;
    GLuint empty_vertex_array = 0;  // the ray-cast's box comes from gl_VertexID; core GL wants a VAO bound
    Mesh mesh;  // kept for rebuilding the normal lines when only their length changes
    std::size_t uploads = 0;
    std::size_t sent_indices = 0;   // the object's indices sent in the last frame
    MultisampleTarget multisample;  // drawn into when a scene has samples > 1
    std::vector<int> offered_samples = gl::offered_sample_counts();  // the context's: they do not change

    // Rebuilds and uploads only what the scene changed since the last frame.
    void update_meshes(const Scene& scene, int width, int height) {
        // Ray-cast, a mesh only for the normal lines: none at all while they are hidden.
        if (drawing == ObjectDrawing::ray_cast && !scene.overlays.normals) return;
        const ObjectSettings& resolved = resolver.resolve(scene, width, height);
        bool mesh_changed = !has_mesh || !same_mesh(uploaded_object, resolved);
        if (mesh_changed) {
            mesh = build_object_mesh(resolved);
            clusters = triangle_clusters(mesh, cluster_size(mesh));
            uploaded_object = resolved;
            has_mesh = true;
            object.upload(mesh);
            ++uploads;
        }
        if (overlays.update(scene, mesh, mesh_changed)) ++uploads;
    }

    // Back faces culled twice: runs of triangles that all face away are not sent at all, and GL's
    // own test takes the rest.
    // The box's near faces, each pixel's ray cast in the fragment shader; its far faces (front faces
    // culled) where the eye is inside the box or so close that the near plane would clip the near ones
    // (the far faces may lie beyond the far plane, but not then).
    void ray_cast_object(const Scene& scene, const FrameSetup& frame) {
        glm::dvec3 box = ray_cast_box_half_size(scene.object) + glm::dvec3(scene.camera.near);
        glm::dvec3 eye = glm::abs(scene.camera.eye);  // the model matrix is the identity
        bool far_faces = eye.x < box.x && eye.y < box.y && eye.z < box.z;
        programs.use({scene.lighting.shading, scene.lighting.model.model, static_cast<int>(frame.lights.size()),
                      false, true},
                     scene, frame);
        if (empty_vertex_array == 0) glGenVertexArrays(1, &empty_vertex_array);
        glBindVertexArray(empty_vertex_array);
        if (far_faces) glCullFace(GL_FRONT);
        cull_back_faces(true);
        glDrawArrays(GL_TRIANGLES, 0, 36);
        cull_back_faces(false);
        glCullFace(GL_BACK);
        glBindVertexArray(0);
    }

    void draw_object(const Scene& scene, const FrameSetup& frame) {
        if (drawing == ObjectDrawing::ray_cast) return ray_cast_object(scene, frame);
        programs.use(
            {scene.lighting.shading, scene.lighting.model.model, static_cast<int>(frame.lights.size())},
            scene, frame);
        std::vector<IndexRange> ranges =
            front_ranges(clusters, scene.camera.eye);  // the model matrix is the identity
        sent_indices = 0;
        for (const IndexRange& range : ranges) sent_indices += range.index_count;
        cull_back_faces(true);
        object.draw_ranges(ranges);
        cull_back_faces(false);
    }
};

Renderer::Renderer(GlLoader loader) {
    load_gl(loader);
    state_ = std::make_unique<State>();
}

Renderer::~Renderer() {
    if (state_->empty_vertex_array != 0) glDeleteVertexArrays(1, &state_->empty_vertex_array);
}

void Renderer::draw(const Scene& scene, int width, int height) {
    State& s = *state_;
    const bool multisampled = scene.samples > 1;
    if (multisampled) {
        if (!offers_samples(s.offered_samples, scene.samples))
            throw GlError(std::to_string(scene.samples) + " samples per pixel: this GL context offers " +
                          sample_counts_text(s.offered_samples));
        s.multisample.bind(width, height, scene.samples);
    }
    s.update_meshes(scene, width, height);
    FrameSetup frame = frame_setup(scene, width, height);
    begin_frame(scene, width, height);
    s.sent_indices = 0;
    if (!camera_inside_object(scene)) s.draw_object(scene, frame);  // camera_clearance.h
    s.overlays.draw(s.lines, scene, frame, width, height, s.marker_style);
    if (multisampled) s.multisample.resolve();
}

std::vector<int> Renderer::offered_sample_counts() const {
    return state_->offered_samples;
}

std::vector<glm::vec2> Renderer::sample_positions(int samples) const {
    return gl::sample_positions(samples);
}

Image Renderer::read_pixels(int width, int height) const {
    return gl::read_pixels(width, height);
}

void Renderer::finish() const {
    glFinish();
}

int Renderer::drawn_tessellation() const {
    return state_->has_mesh ? state_->uploaded_object.tessellation : 0;
}

void Renderer::set_marker_style(const MarkerStyle& style) {
    state_->marker_style = style;
}

void Renderer::set_object_drawing(ObjectDrawing drawing) {
    state_->drawing = drawing;
}

std::size_t Renderer::mesh_uploads() const {
    return state_->uploads;
}

std::size_t Renderer::object_indices_sent() const {
    return state_->sent_indices;
}

int Renderer::max_target_size() const {
    GLint viewport[2] = {0, 0}, renderbuffer = 0;
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
    return std::min({viewport[0], viewport[1], renderbuffer});
}

}  // namespace phonglab::gl
