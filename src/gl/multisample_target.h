// The multisample framebuffer gl::Renderer draws into when a scene asks for more than one sample per
// pixel, resolved into whichever framebuffer was bound for drawing before (a window, a pbuffer), and
// what the context offers: its sample counts and where it puts the samples in a pixel.
#pragma once

#include <vector>

#include <glm/vec2.hpp>

namespace phonglab::gl {

class MultisampleTarget {
public:
    MultisampleTarget() = default;
    ~MultisampleTarget();
    MultisampleTarget(const MultisampleTarget&) = delete;
    MultisampleTarget& operator=(const MultisampleTarget&) = delete;

    // Remembers the framebuffer bound for drawing (and for reading), then binds a width×height FBO of
    // `samples` samples with an RGBA8 colour and a 24-bit depth renderbuffer, the formats of the
    // headless targets; allocated again only when the size or the count changed. Throws GlError where
    // GL cannot make it complete, the framebuffers bound before still bound.
    void bind(int width, int height, int samples);

    // Averages each pixel's samples into the remembered framebuffer (glBlitFramebuffer) and binds it
    // again, for drawing and for reading, as it was before bind().
    void resolve();

    // GL_SAMPLES of the allocated FBO: the count GL gave, which may exceed the count asked for.
    int allocated_samples() const { return allocated_; }

private:
    void allocate(int width, int height, int samples);
    void release();

    unsigned fbo_ = 0, colour_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0, requested_ = 0, allocated_ = 0;
    int resolve_into_ = 0, read_before_ = 0;  // the framebuffers bound before bind()
};

// 1 and the counts GL_RGBA8 renderbuffers offer (glGetInternalformativ where the context has
// ARB_internalformat_query, else the distinct counts allocations of 2 … GL_MAX_SAMPLES give),
// ascending, none above GL_MAX_SAMPLES.
std::vector<int> offered_sample_counts();

// The sample positions (in [0, 1]², from the pixel's lower left corner, y up) of a 1×1 FBO made with
// `samples` samples: as many as GL allocated, which may be more than asked for.
std::vector<glm::vec2> sample_positions(int samples);

}  // namespace phonglab::gl
