#include "reference_check.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <GLES3/gl3.h>

#include "phonglab/core/image/heatmap.h"
#include "phonglab/core/image/image_compare.h"
#include "phonglab/core/image/match_level.h"
#include "phonglab/core/render/reference_renderer.h"

namespace phonglab::web {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// An RGBA8 colour and a 24-bit depth renderbuffer of its own, bound while it lives; the framebuffer
// bound before is bound again when it goes.
class OffscreenTarget {
public:
    OffscreenTarget(int width, int height) {
        glGetIntegerv(GL_FRAMEBUFFER_BINDING, &before_);
        glGenFramebuffers(1, &fbo_);
        glGenRenderbuffers(2, renderbuffers_);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        const GLenum formats[2] = {GL_RGBA8, GL_DEPTH_COMPONENT24};
        const GLenum attachments[2] = {GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT};
        for (int i = 0; i < 2; ++i) {
            glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[i]);
            glRenderbufferStorage(GL_RENDERBUFFER, formats[i], width, height);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachments[i], GL_RENDERBUFFER, renderbuffers_[i]);
        }
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            release();
            throw gl::GlError("cannot make the offscreen target of " + std::to_string(width) + "x" +
                              std::to_string(height) + " pixels for the reference check");
        }
    }
    ~OffscreenTarget() { release(); }
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

private:
    void release() {
        glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(before_));
        glDeleteRenderbuffers(2, renderbuffers_);
        glDeleteFramebuffers(1, &fbo_);
    }
    GLint before_ = 0;
    GLuint fbo_ = 0, renderbuffers_[2] = {0, 0};
};

void perturb(Image& image, Perturbation perturbation) {
    if (perturbation != Perturbation::brighter_red) return;
    for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4)
        if (image.rgba[i + 3] > 0)
            image.rgba[i] = static_cast<std::uint8_t>(std::min(255, image.rgba[i] + kPerturbedRed));
}

}  // namespace

ReferenceCheck check_against_reference(gl::Renderer& renderer, const Scene& scene, int width, int height,
                                       Perturbation perturbation) {
    ReferenceCheck check;
    auto start = std::chrono::steady_clock::now();
    Image gpu;
    {
        OffscreenTarget target(width, height);
        renderer.set_marker_style({});  // plain markers, as the reference draws them
        renderer.set_object_drawing(gl::ObjectDrawing::mesh);  // the reference draws the mesh
        renderer.draw(scene, width, height);
        gpu = renderer.read_pixels(width, height);
    }
    perturb(gpu, perturbation);
    check.gpu_ms = ms_since(start);

    const char* renderer_name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    std::string why;
    MatchLevel level = level_for_renderer(renderer_name ? renderer_name : "", &why);
    GLint subpixel_bits = kLeastSubpixelBits;
    glGetIntegerv(GL_SUBPIXEL_BITS, &subpixel_bits);
    start = std::chrono::steady_clock::now();
    ReferenceRender reference =
        level == MatchLevel::conformant
            ? render_reference(scene, width, height,
                               Conformance{std::max<int>(subpixel_bits, kLeastSubpixelBits)})
            : render_reference(scene, width, height);
    check.reference_ms = ms_since(start);

    start = std::chrono::steady_clock::now();
    TieResolution resolved =
        resolve_ties(gpu, reference.image, reference.alternatives);
    Comparison comparison = compare_images(gpu, resolved.image);
    add_line_check(comparison, gpu, reference.lines);  // the conformant level's lines, judged as lines
    check.matches = comparison.matches();
    HeatMap heat = difference_heatmap_scaled(gpu, resolved.image);
    check.match_ms = ms_since(start);
    check.heat_png = encode_png(heat.image);
    check.heat_legend = heat.legend;
    check.report = "level " + level_name(level) + " (" + why + "; GL_SUBPIXEL_BITS " +
                   std::to_string(subpixel_bits) + "), " + std::to_string(resolved.marked) + " ties, " +
                   std::to_string(resolved.used) + " decided the other way\n" + describe(comparison);
    return check;
}

}  // namespace phonglab::web
