// Draws phonglab's frame with OpenGL 3.3 core through glad, and nothing else (the bench's comparison
// renderers are built from the same pieces: gpu_mesh.h, object_programs.h, line_program.h,
// overlays.h, culling.h, frame_target.h). Needs a context that is already current; never sees the
// window system (GLFW, OSMesa): whoever made the context hands over its loader.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <vector>

#include <glm/vec2.hpp>

#include "phonglab/core/image/image.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab::gl {

using GlProc = void (*)();
using GlLoader = GlProc (*)(const char* name);

// A GL failure a user can act on: a missing GL 3.3, a shader's info log, a size beyond the limits.
class GlError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// How the viewer draws the light markers (Renderer::set_marker_style; drawn by Overlays::draw in
// overlays.h). The default, plain markers, is what every rendered image uses and the CPU reference
// draws the same way.
struct MarkerStyle {
    bool for_viewer = false;  // true: a marker whose colour is close to the background gets an outline in
                              // black or white, whichever is farther from its colour, so that it is seen
                              // (a light with a black diffuse colour on the black background)
    int selected = -1;        // with for_viewer, this light's marker gets a ring around it (overlays.cpp)
};

// How the object is drawn: its mesh (the scene's tessellation and shading rate), or ray-cast with no
// mesh at all — the surface itself met by each pixel's view ray (shaders/ray_cast.frag).
enum class ObjectDrawing { mesh, ray_cast };

// The ray-cast meets its error target with the eye up to this far from the object's centre; beyond,
// float's step at the eye (0.06 at 1e6) moves its proxy and its rays by pixels (docs/accuracy.md).
inline constexpr double kRayCastMaxEyeDistance = 1e5;

class Renderer {
public:
    // Loads GL through `loader`, checks for 3.3 core, compiles and links the default scene's programs
    // (a failure throws GlError with the info log) and uploads the light marker once. The object's
    // program is built per shading rate, lighting model and number of lights; one the default scene
    // does not use is linked on the first frame that needs it (throwing the same errors).
    explicit Renderer(GlLoader loader);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Draws the scene into the bound framebuffer over (0, 0, width, height). "auto" tessellation is
    // resolved for width×height (auto_tessellation.h). Meshes are uploaded only when the resolved
    // object or the normal length changed since the last frame. Back faces are culled. With
    // scene.samples > 1 it draws into its own multisample framebuffer (multisample_target.h) and
    // resolves that into the bound one; a count offered_sample_counts() lacks throws GlError.
    void draw(const Scene& scene, int width, int height);

    // The samples per pixel this context offers, ascending, 1 first (multisample_target.h).
    std::vector<int> offered_sample_counts() const;

    // Where the context puts `samples` samples in a pixel, as many as it allocates for that count;
    // none in the web build (OpenGL ES 3.0 cannot tell them).
    std::vector<glm::vec2> sample_positions(int samples) const;

    // The markers of the frames drawn from now on (plain until set).
    void set_marker_style(const MarkerStyle& style);

    // How the object of the frames drawn from now on is drawn (its mesh until set). Ray-cast, no mesh
    // is built or uploaded unless the normal lines need one, and one sample per pixel is shaded.
    void set_object_drawing(ObjectDrawing drawing);

    // The egg's N in the last frame drawn (what "auto" resolved to); 0 before the first frame.
    int drawn_tessellation() const;

    // Waits until every command so far has finished (for timing frames).
    void finish() const;

    // The bound framebuffer's pixels, top row first.
    Image read_pixels(int width, int height) const;

    // How many times a mesh has been uploaded: a frame that changes nothing uploads nothing.
    std::size_t mesh_uploads() const;

    // How many of the object's indices the last frame sent to GL: runs of triangles that all face
    // away (triangle_clusters.h) are not sent, so fewer than the mesh has.
    std::size_t object_indices_sent() const;

    // GL_MAX_VIEWPORT_DIMS and GL_MAX_RENDERBUFFER_SIZE, the larger a target may be.
    int max_target_size() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace phonglab::gl
