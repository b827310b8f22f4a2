// Rendering without a window: a core-profile context made through EGL (device platform, else Mesa's
// surfaceless platform) or OSMesa, drawing into a framebuffer of the asked size, with the GL renderer on it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "phonglab/core/image/image.h"
#include "phonglab/core/scene/scene.h"
#include "phonglab/gl/renderer.h"

namespace phonglab {

// How the headless context is made. EGL works on any current Mesa and on hardware drivers; OSMesa
// (removed in Mesa 25.1) where it is installed. A build may have either, both or neither.
enum class HeadlessContext { egl, osmesa };

std::string context_name(HeadlessContext context);  // "egl" | "osmesa"
std::optional<HeadlessContext> parse_context(const std::string& name);
bool context_built(HeadlessContext context);       // compiled into this build
std::optional<HeadlessContext> default_context();  // egl where built, else osmesa, else none

// PHONGLAB_CONTEXT=egl|osmesa when set (the tests read it), else default_context(). Throws gl::GlError
// for another value or for a context this build lacks.
HeadlessContext context_from_environment();

class HeadlessContextBackend;  // src/headless/headless_context.h

class HeadlessRenderer {
public:
    // Creates an OpenGL 3.3 core context of that kind; throws gl::GlError saying which step of which
    // platform failed and why.
    explicit HeadlessRenderer(HeadlessContext context);
    HeadlessRenderer();  // context_from_environment()
    ~HeadlessRenderer();
    // Several may exist at once, of either kind: each call makes its own context current first.
    HeadlessRenderer(const HeadlessRenderer&) = delete;
    HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

    // Draws the scene into a width×height buffer and reads it back. Throws gl::GlError for a size
    // outside [1, max_size()].
    Image render(const Scene& scene, int width, int height);

    // Draws without reading back, for timing frames (glFinish included).
    void draw(const Scene& scene, int width, int height);

    // Makes the context current with a width×height target, EGL's pbuffer or OSMesa's buffer (throws
    // gl::GlError for a size outside [1, max_size()]): for another renderer built on the gl library's pieces
    // (the bench's comparison renderers), which draws in this context with its loaded GL.
    void make_current(int width, int height);

    int max_size() const;
    gl::Renderer& renderer();
    gl::GlLoader loader() const;  // the context's GetProcAddress, for what loads GL on its own (imgui_panel.h)

    // gl::Renderer's, in this context: the samples per pixel it offers, and where it puts them.
    std::vector<int> offered_sample_counts() const;
    std::vector<glm::vec2> sample_positions(int samples) const;

    HeadlessContext context() const;
    std::string gl_renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string gl_version() const;   // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
    std::string platform() const;     // how the context was made, e.g. "EGL device platform"
    int subpixel_bits() const;        // GL_SUBPIXEL_BITS: 8 on llvmpipe; GL requires at least 4

    // What the context offers the image match, said in one line: its renderer, subpixel bits, sample
    // counts, and the level of the match its images are held to (match_level.h).
    std::string offers() const;

private:
    // Makes this renderer's context current and loads its GL entry points where another renderer's
    // were (glad keeps one set per process); a no-op while this one is current.
    void make_current() const;

    HeadlessContext kind_;
    std::unique_ptr<HeadlessContextBackend> context_;
    std::unique_ptr<gl::Renderer> renderer_;
    int max_size_ = 0;  // the context's limits do not change: asked once, not every frame
};

}  // namespace phonglab
