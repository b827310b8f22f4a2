// An OpenGL 3.3 core context through OSMesa (llvmpipe), drawing into a buffer of phonglab's own.
// Mesa 25.1 removed OSMesa; it stays for the systems that still ship it (Debian 12: Mesa 22.3).
#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include <GL/osmesa.h>

#include "headless_context.h"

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

class OsmesaContext : public HeadlessContextBackend {
public:
    OsmesaContext() {
        const int attributes[] = {OSMESA_FORMAT,
                                  OSMESA_RGBA,
                                  OSMESA_DEPTH_BITS,
                                  24,
                                  OSMESA_STENCIL_BITS,
                                  0,
                                  OSMESA_PROFILE,
                                  OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION,
                                  3,
                                  OSMESA_CONTEXT_MINOR_VERSION,
                                  3,
                                  0};
        if (std::string problem = environment_problem(); !problem.empty())
            throw gl::GlError("cannot create an OSMesa context: " + problem);
        context_ = OSMesaCreateContextAttribs(attributes, nullptr);
        if (!context_) throw gl::GlError(context_failure());
        bind_target(1, 1);  // a context must be current before GL can be loaded
    }
    ~OsmesaContext() override { OSMesaDestroyContext(context_); }

    gl::GlLoader loader() const override { return reinterpret_cast<gl::GlLoader>(&OSMesaGetProcAddress); }

    void bind_target(int width, int height) override {
        if (width == width_ && height == height_) return;
        buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
        if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
            throw gl::GlError("cannot make the OSMesa context current at " + std::to_string(width) + "x" +
                              std::to_string(height));
        width_ = width;
        height_ = height;
    }

    int max_target_side() const override {
        int max_width = 0, max_height = 0;
        OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_width);
        OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_height);
        return std::min(max_width, max_height);
    }

    std::string platform() const override { return "OSMesa"; }

private:
    OSMesaContext context_ = nullptr;
    std::vector<std::uint8_t> buffer_;  // OSMesa's colour buffer, RGBA
    int width_ = 0, height_ = 0;
};

}  // namespace

std::unique_ptr<HeadlessContextBackend> make_osmesa_context() {
    return std::make_unique<OsmesaContext>();
}

}  // namespace phonglab
