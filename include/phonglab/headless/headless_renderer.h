// Rendering without a window: an OSMesa core-profile context (llvmpipe) with the GL renderer on it.
#pragma once

#include <memory>

#include "phonglab/core/image.h"
#include "phonglab/core/scene.h"
#include "phonglab/gl/renderer.h"

namespace phonglab {

class HeadlessRenderer {
public:
    // Creates an OSMesa OpenGL 3.3 core context; throws gl::GlError saying why where it cannot.
    HeadlessRenderer();
    ~HeadlessRenderer();
    HeadlessRenderer(const HeadlessRenderer&) = delete;
    HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

    // Draws the scene into a width×height buffer and reads it back. Throws gl::GlError for a size
    // outside [1, max_size()].
    Image render(const Scene& scene, int width, int height);

    // Draws without reading back, for timing frames (glFinish included).
    void draw(const Scene& scene, int width, int height);

    // Makes the context current with a width×height buffer (throws gl::GlError for a size outside
    // [1, max_size()]): for another renderer built on the gl library's pieces (the bench's comparison
    // renderers), which draws in this context with its loaded GL.
    void make_current(int width, int height);

    int max_size() const;
    gl::Renderer& renderer();

private:
    struct Context;
    std::unique_ptr<Context> context_;
    std::unique_ptr<gl::Renderer> renderer_;
    int max_size_ = 0;  // the context's limits do not change: asked once, not every frame
};

}  // namespace phonglab
