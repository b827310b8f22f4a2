#include "phonglab/headless/headless_renderer.h"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include <GL/osmesa.h>

namespace phonglab {
namespace {

std::string environment_value(const char* name) {
    const char* value = std::getenv(name);
    return value ? value : "";
}

// Settings on which Debian's libOSMesa 22.3 crashes inside OSMesaCreateContextAttribs instead of
// failing (any other GALLIUM_DRIVER, a GLSL override of 1.30 or below): refused before it is called.
std::string environment_problem() {
    std::string driver = environment_value("GALLIUM_DRIVER");
    if (!driver.empty() && driver != "llvmpipe" && driver != "softpipe")
        return "GALLIUM_DRIVER=" + driver + ": OSMesa renders only with llvmpipe or softpipe; unset it";
    std::string glsl = environment_value("MESA_GLSL_VERSION_OVERRIDE");
    if (!glsl.empty() && std::atoi(glsl.c_str()) < 330)
        return "MESA_GLSL_VERSION_OVERRIDE=" + glsl + ": phonglab's shaders need GLSL 3.30; unset it";
    return {};
}

std::string context_failure() {
    std::string message = "cannot create an OSMesa OpenGL 3.3 core context";
    if (std::string version = environment_value("MESA_GL_VERSION_OVERRIDE"); !version.empty())
        return message + " (MESA_GL_VERSION_OVERRIDE=" + version + " is set; unset it)";
    return message + " (is libosmesa6 installed, and is its driver llvmpipe?)";
}

}  // namespace

struct HeadlessRenderer::Context {
    OSMesaContext context = nullptr;
    std::vector<std::uint8_t> buffer;  // OSMesa's colour buffer, RGBA
    int width = 0, height = 0;

    Context() {
        const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                                  OSMESA_DEPTH_BITS, 24,
                                  OSMESA_STENCIL_BITS, 0,
                                  OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION, 3,
                                  OSMESA_CONTEXT_MINOR_VERSION, 3,
                                  0};
        if (std::string problem = environment_problem(); !problem.empty())
            throw gl::GlError("cannot create an OSMesa context: " + problem);
        context = OSMesaCreateContextAttribs(attributes, nullptr);
        if (!context) throw gl::GlError(context_failure());
        make_current(1, 1);  // a context must be current before GL can be loaded
    }
    ~Context() { OSMesaDestroyContext(context); }

    void make_current(int w, int h) {
        if (w == width && h == height) return;
        buffer.assign(static_cast<std::size_t>(w) * h * 4, 0);
        if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, w, h))
            throw gl::GlError("cannot make the OSMesa context current at " + std::to_string(w) + "x" +
                              std::to_string(h));
        width = w;
        height = h;
    }

    static int max_size() {
        int max_width = 0, max_height = 0;
        OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_width);
        OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_height);
        return std::min(max_width, max_height);
    }
};

HeadlessRenderer::HeadlessRenderer() : context_(std::make_unique<Context>()) {
    renderer_ = std::make_unique<gl::Renderer>(reinterpret_cast<gl::GlLoader>(&OSMesaGetProcAddress));
    max_size_ = std::min(Context::max_size(), renderer_->max_target_size());
}

HeadlessRenderer::~HeadlessRenderer() {
    renderer_.reset();  // its GL objects go while the context still exists
}

int HeadlessRenderer::max_size() const { return max_size_; }

void HeadlessRenderer::make_current(int width, int height) {
    if (width < 1 || height < 1 || width > max_size_ || height > max_size_)
        throw gl::GlError("cannot render " + std::to_string(width) + "x" + std::to_string(height) +
                          ": each side must be in [1, " + std::to_string(max_size_) + "]");
    context_->make_current(width, height);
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

gl::Renderer& HeadlessRenderer::renderer() { return *renderer_; }

}  // namespace phonglab
