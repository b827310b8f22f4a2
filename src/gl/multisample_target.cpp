#include "gl/multisample_target.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "gl_api.h"

#include "phonglab/gl/renderer.h"

namespace phonglab::gl {
namespace {

GLint integer(GLenum name) {
    GLint value = 0;
    glGetIntegerv(name, &value);
    return value;
}

// A renderbuffer of that format and count, bound; returns the count GL allocated.
GLint storage(GLuint renderbuffer, GLenum format, int samples, int width, int height) {
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
    GLint allocated = 0;
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &allocated);
    return allocated;
}

}  // namespace

MultisampleTarget::~MultisampleTarget() {
    release();
}

void MultisampleTarget::release() {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &colour_);
    glDeleteRenderbuffers(1, &depth_);
    fbo_ = colour_ = depth_ = 0;
    width_ = height_ = requested_ = allocated_ = 0;
}

void MultisampleTarget::allocate(int width, int height, int samples) {
    release();
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(1, &colour_);
    glGenRenderbuffers(1, &depth_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    GLint colour_samples = storage(colour_, GL_RGBA8, samples, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    storage(depth_, GL_DEPTH_COMPONENT24, samples, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        release();
        char hex[16];
        std::snprintf(hex, sizeof hex, "0x%04x", status);
        throw GlError("cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
                      " framebuffer of " + std::to_string(samples) +
                      " samples per pixel (glCheckFramebufferStatus " + hex + ")");
    }
    width_ = width;
    height_ = height;
    requested_ = samples;
    allocated_ = colour_samples;
}

void MultisampleTarget::bind(int width, int height, int samples) {
    resolve_into_ = integer(GL_DRAW_FRAMEBUFFER_BINDING);
    read_before_ = integer(GL_READ_FRAMEBUFFER_BINDING);
    if (fbo_ != 0 && width == width_ && height == height_ && samples == requested_) {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        return;
    }
    try {
        allocate(width, height, samples);  // binds it
    } catch (const GlError&) {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(resolve_into_));  // as it was
        glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_before_));
        throw;
    }
}

void MultisampleTarget::resolve() {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(resolve_into_));
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_before_));
}

std::vector<int> offered_sample_counts() {
    const int max_samples = integer(GL_MAX_SAMPLES);
    std::vector<int> counts;
    if (PHONGLAB_HAS_INTERNALFORMAT_QUERY) {
        GLint n = 0;
        glGetInternalformativ(GL_RENDERBUFFER, GL_RGBA8, GL_NUM_SAMPLE_COUNTS, 1, &n);
        counts.resize(static_cast<std::size_t>(std::max(n, 0)));
        if (n > 0) glGetInternalformativ(GL_RENDERBUFFER, GL_RGBA8, GL_SAMPLES, n, counts.data());
    } else {  // GL 3.3 alone: ask for each count and keep what the allocations give
        GLuint renderbuffer = 0;
        glGenRenderbuffers(1, &renderbuffer);
        for (int asked = 2; asked <= max_samples; ++asked)
            counts.push_back(storage(renderbuffer, GL_RGBA8, asked, 1, 1));
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glDeleteRenderbuffers(1, &renderbuffer);
    }
    counts.push_back(1);
    std::erase_if(counts, [&](int c) { return c < 1 || c > std::max(max_samples, 1); });
    std::sort(counts.begin(), counts.end());
    counts.erase(std::unique(counts.begin(), counts.end()), counts.end());
    return counts;
}

std::vector<glm::vec2> sample_positions(int samples) {
    const GLint draw_before = integer(GL_DRAW_FRAMEBUFFER_BINDING),
                read_before = integer(GL_READ_FRAMEBUFFER_BINDING);
    std::vector<glm::vec2> positions;
#if !PHONGLAB_GLES  // OpenGL ES 3.0 has no glGetMultisamplefv: there the positions are not known
    {
        MultisampleTarget target;
        target.bind(1, 1, samples);
        GLint allocated = integer(GL_SAMPLES);
        for (GLint i = 0; i < allocated; ++i) {
            GLfloat position[2] = {0.0f, 0.0f};
            glGetMultisamplefv(GL_SAMPLE_POSITION, static_cast<GLuint>(i), position);
            positions.emplace_back(position[0], position[1]);
        }
    }
#else
    (void)samples;
#endif
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_before));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_before));
    return positions;
}

}  // namespace phonglab::gl
