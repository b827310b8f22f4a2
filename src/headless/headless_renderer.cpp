#include "phonglab/headless/headless_renderer.h"

#include <algorithm>
#include <cstdlib>

#include <glad/gl.h>

#include "headless_context.h"
#include "phonglab/core/image/match_level.h"

namespace phonglab {
namespace {

// Which contexts this build has: PHONGLAB_WITH_EGL and PHONGLAB_WITH_OSMESA at configure time.
#ifndef PHONGLAB_HAVE_EGL
#define PHONGLAB_HAVE_EGL 0
#endif
#ifndef PHONGLAB_HAVE_OSMESA
#define PHONGLAB_HAVE_OSMESA 0
#endif

std::unique_ptr<HeadlessContextBackend> make_context(HeadlessContext context) {
#if PHONGLAB_HAVE_EGL
    if (context == HeadlessContext::egl) return make_egl_context();
#endif
#if PHONGLAB_HAVE_OSMESA
    if (context == HeadlessContext::osmesa) return make_osmesa_context();
#endif
    throw gl::GlError(
        "this build has no " + context_name(context) + " context (configured with PHONGLAB_WITH_" +
        (context == HeadlessContext::egl ? "EGL" : "OSMESA") + "=OFF, or its library was not found)");
}

// The renderer whose context is current and whose entry points glad holds (glad's are global): a
// process may hold several, EGL and OSMesa ones among them.
const HeadlessRenderer* current_renderer = nullptr;

std::string gl_string(GLenum name) {
    const char* value = reinterpret_cast<const char*>(glGetString(name));
    return value ? value : "unknown";
}

}  // namespace

std::string context_name(HeadlessContext context) {
    return context == HeadlessContext::egl ? "egl" : "osmesa";
}

std::optional<HeadlessContext> parse_context(const std::string& name) {
    if (name == "egl") return HeadlessContext::egl;
    if (name == "osmesa") return HeadlessContext::osmesa;
    return std::nullopt;
}

bool context_built(HeadlessContext context) {
    return context == HeadlessContext::egl ? PHONGLAB_HAVE_EGL : PHONGLAB_HAVE_OSMESA;
}

std::optional<HeadlessContext> default_context() {
    if (context_built(HeadlessContext::egl)) return HeadlessContext::egl;
    if (context_built(HeadlessContext::osmesa)) return HeadlessContext::osmesa;
    return std::nullopt;
}

HeadlessContext context_from_environment() {
    const char* value = std::getenv("PHONGLAB_CONTEXT");
    if (value && *value) {
        std::optional<HeadlessContext> context = parse_context(value);
        if (!context)
            throw gl::GlError("PHONGLAB_CONTEXT=" + std::string(value) + ": expected egl or osmesa");
        return *context;
    }
    if (std::optional<HeadlessContext> context = default_context()) return *context;
    throw gl::GlError("this build has no headless context: it was configured without EGL and without OSMesa");
}

HeadlessRenderer::HeadlessRenderer() : HeadlessRenderer(context_from_environment()) {}

HeadlessRenderer::HeadlessRenderer(HeadlessContext context)
    : kind_(context), context_(make_context(context)) {
    renderer_ = std::make_unique<gl::Renderer>(context_->loader());
    max_size_ = std::min(context_->max_target_side(), renderer_->max_target_size());
    current_renderer = this;
}

HeadlessRenderer::~HeadlessRenderer() {
    make_current();
    renderer_.reset();  // its GL objects go while the context still exists
    current_renderer = nullptr;
}

void HeadlessRenderer::make_current() const {
    if (current_renderer == this) return;
    context_->make_current();
    if (gladLoadGL(reinterpret_cast<GLADloadfunc>(context_->loader())) == 0)
        throw gl::GlError("cannot load OpenGL again for the " + context_name(kind_) + " context");
    current_renderer = this;
}

int HeadlessRenderer::max_size() const {
    return max_size_;
}

void HeadlessRenderer::make_current(int width, int height) {
    if (width < 1 || height < 1 || width > max_size_ || height > max_size_)
        throw gl::GlError("cannot render " + std::to_string(width) + "x" + std::to_string(height) +
                          ": each side must be in [1, " + std::to_string(max_size_) + "]");
    make_current();
    context_->bind_target(width, height);
}

void HeadlessRenderer::draw(const Scene& scene, int width, int height) {
    make_current(width, height);
    renderer_->draw(scene, width, height);
    renderer_->finish();
}

Image HeadlessRenderer::render(const Scene& scene, int width, int height) {
    draw(scene, width, height);
    return renderer_->read_pixels(width, height);
}

gl::Renderer& HeadlessRenderer::renderer() {
    return *renderer_;
}

gl::GlLoader HeadlessRenderer::loader() const {
    return context_->loader();
}

std::vector<int> HeadlessRenderer::offered_sample_counts() const {
    make_current();
    return renderer_->offered_sample_counts();
}

std::vector<glm::vec2> HeadlessRenderer::sample_positions(int samples) const {
    make_current();
    return renderer_->sample_positions(samples);
}

HeadlessContext HeadlessRenderer::context() const {
    return kind_;
}

std::string HeadlessRenderer::gl_renderer() const {
    make_current();
    return gl_string(GL_RENDERER);
}

std::string HeadlessRenderer::gl_version() const {
    make_current();
    return gl_string(GL_VERSION);
}

int HeadlessRenderer::subpixel_bits() const {
    make_current();
    GLint bits = 0;
    glGetIntegerv(GL_SUBPIXEL_BITS, &bits);
    return bits;
}

std::string HeadlessRenderer::offers() const {
    std::string counts;
    for (int count : offered_sample_counts()) counts += (counts.empty() ? "" : ", ") + std::to_string(count);
    std::string why;
    MatchLevel level = level_for_renderer(gl_renderer(), &why);
    return gl_renderer() + ", " + platform() + ": GL_SUBPIXEL_BITS " + std::to_string(subpixel_bits()) +
           ", samples per pixel " + counts + "; " + level_name(level) + " level (" + why + ")";
}

std::string HeadlessRenderer::platform() const {
    return context_->platform();
}

}  // namespace phonglab
