// An OpenGL 3.3 core context through EGL with no display server and no window: the device platform
// (EGL_EXT_platform_device: every GPU, and Mesa's software device) first, then Mesa's surfaceless
// platform. It draws into a pbuffer of the target's size, not a framebuffer object: Mesa draws
// window-system buffers (pbuffers, OSMesa's buffer) top row first and framebuffer objects bottom row
// first, and llvmpipe's line rule and interpolation follow that orientation (docs/headless.md).
#include <climits>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#define EGL_NO_X11  // no window system: keep X11's headers out
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "headless_context.h"

namespace phonglab {
namespace {

std::string egl_error_name(EGLint code) {
    switch (code) {
        case EGL_SUCCESS:
            return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED:
            return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS:
            return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC:
            return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE:
            return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG:
            return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT:
            return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY:
            return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH:
            return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER:
            return "EGL_BAD_PARAMETER";
        case EGL_BAD_SURFACE:
            return "EGL_BAD_SURFACE";
        case EGL_BAD_DEVICE_EXT:
            return "EGL_BAD_DEVICE_EXT";
        default:
            return "EGL error 0x" + std::to_string(code);
    }
}

std::string last_egl_error() {
    return egl_error_name(eglGetError());
}

bool has_extension(const char* extensions, std::string_view name) {
    std::string_view list = extensions ? extensions : "";
    for (std::size_t start = 0; start < list.size();) {
        std::size_t end = list.find(' ', start);
        if (end == std::string_view::npos) end = list.size();
        if (list.substr(start, end - start) == name) return true;
        start = end + 1;
    }
    return false;
}

template <class Function>
Function egl_function(const char* name) {
    return reinterpret_cast<Function>(eglGetProcAddress(name));
}

// Which platforms to try: PHONGLAB_EGL_PLATFORM=device|surfaceless picks one (to test each alone).
std::string requested_platform() {
    const char* value = std::getenv("PHONGLAB_EGL_PLATFORM");
    std::string platform = value ? value : "";
    if (!platform.empty() && platform != "device" && platform != "surfaceless")
        throw gl::GlError("PHONGLAB_EGL_PLATFORM=" + platform +
                          ": expected device or surfaceless (or unset: both)");
    return platform;
}

// A pbuffer config for desktop GL with exactly 8 bits per channel, 24 of depth and no stencil, as
// OSMesa's buffer has (eglChooseConfig only promises at least that many, sorted by other rules);
// where a driver has none so exact, its first with at least that many.
EGLConfig rgba8_depth24_config(EGLDisplay display) {
    // clang-format off
    const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                             EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                             EGL_DEPTH_SIZE, 24, EGL_NONE};
    // clang-format on
    EGLint count = 0;
    if (!eglChooseConfig(display, wanted, nullptr, 0, &count) || count == 0) return nullptr;
    std::vector<EGLConfig> configs(static_cast<std::size_t>(count));
    eglChooseConfig(display, wanted, configs.data(), count, &count);
    auto attribute = [&](EGLConfig config, EGLint name) {
        EGLint value = 0;
        eglGetConfigAttrib(display, config, name, &value);
        return value;
    };
    for (EGLConfig config : configs)
        if (attribute(config, EGL_RED_SIZE) == 8 && attribute(config, EGL_GREEN_SIZE) == 8 &&
            attribute(config, EGL_BLUE_SIZE) == 8 && attribute(config, EGL_ALPHA_SIZE) == 8 &&
            attribute(config, EGL_DEPTH_SIZE) == 24 && attribute(config, EGL_STENCIL_SIZE) == 0 &&
            attribute(config, EGL_SAMPLES) == 0)
            return config;
    return configs.front();
}

// Mesa's settings that make every platform fail (a bogus driver: eglInitialize; a GL or GLSL version
// below 3.3: eglCreateContext), else a missing driver.
std::string likely_cause() {
    std::string settings;
    for (const char* name : {"GALLIUM_DRIVER", "MESA_GL_VERSION_OVERRIDE", "MESA_GLSL_VERSION_OVERRIDE"})
        if (const char* value = std::getenv(name))
            settings += (settings.empty() ? "" : ", ") + std::string(name) + "=" + value;
    if (!settings.empty()) return "(" + settings + " is set: unset it)";
    return "(is libegl-mesa0, or a GPU driver's EGL, installed?)";
}

class EglContext : public HeadlessContextBackend {
public:
    EglContext() {
        const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (!client)
            throw gl::GlError("cannot create an EGL context: libEGL lists no client extensions (" +
                              last_egl_error() + "); EGL 1.5 with EGL_EXT_platform_base is needed");
        get_platform_display_ = egl_function<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
        std::string requested = requested_platform();
        std::vector<std::string> failures;
        if (!get_platform_display_)
            failures.push_back("libEGL has no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)");
        if (get_platform_display_ && requested != "surfaceless" && try_device_platform(client, failures))
            return;
        if (get_platform_display_ && requested != "device" && try_surfaceless_platform(client, failures))
            return;
        std::string message = "cannot create an EGL OpenGL 3.3 core context:";
        for (const std::string& failure : failures) message += "\n  " + failure;
        throw gl::GlError(message + "\n  " + likely_cause());
    }

    ~EglContext() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
        eglDestroyContext(display_, context_);
        eglTerminate(display_);
        eglReleaseThread();
    }

    gl::GlLoader loader() const override { return reinterpret_cast<gl::GlLoader>(&eglGetProcAddress); }

    // RGBA8 colour and 24-bit depth (the config), as OSMesa's buffer has: the same formats, the
    // same orientation, the same image.
    void bind_target(int width, int height) override {
        if (width == width_ && height == height_) return;
        const EGLint attributes[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
        EGLSurface surface = eglCreatePbufferSurface(display_, config_, attributes);
        std::string size = std::to_string(width) + "x" + std::to_string(height);
        if (surface == EGL_NO_SURFACE)
            throw gl::GlError("cannot create a " + size +
                              " EGL pbuffer (eglCreatePbufferSurface: " + last_egl_error() + ")");
        if (!eglMakeCurrent(display_, surface, surface, context_)) {
            std::string error = last_egl_error();
            eglDestroySurface(display_, surface);
            throw gl::GlError("cannot make the " + size + " EGL pbuffer current (eglMakeCurrent: " + error +
                              ")");
        }
        if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
        surface_ = surface;
        width_ = width;
        height_ = height;
    }

    // GL's own limits only: Mesa's configs advertise EGL_MAX_PBUFFER_WIDTH 4096, a constant of its EGL
    // layer, yet its pbuffers of 16384 (GL's limit on llvmpipe) work; a size the driver cannot
    // allocate fails in bind_target with EGL's error.
    int max_target_side() const override { return INT_MAX; }

    std::string platform() const override { return platform_; }

private:
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display_ = nullptr;
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    EGLConfig config_ = nullptr;
    EGLSurface surface_ = EGL_NO_SURFACE;  // the pbuffer of the last size drawn
    std::string platform_;
    int width_ = 0, height_ = 0;

    bool try_device_platform(const char* client, std::vector<std::string>& failures) {
        const std::string name = "device platform";
        if (!has_extension(client, "EGL_EXT_platform_device") ||
            !has_extension(client, "EGL_EXT_device_enumeration")) {
            failures.push_back(name + ": libEGL lacks EGL_EXT_platform_device or EGL_EXT_device_enumeration");
            return false;
        }
        auto query_devices = egl_function<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
        auto query_device_string = egl_function<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
        EGLint count = 0;
        if (!query_devices || !query_devices(0, nullptr, &count) || count == 0) {
            failures.push_back(name + ": eglQueryDevicesEXT found no device (" + last_egl_error() + ")");
            return false;
        }
        std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
        query_devices(count, devices.data(), &count);
        for (EGLint i = 0; i < count; ++i) {
            // A device is named by its DRM node where it has one, else by its extensions
            // (Mesa's software device: EGL_MESA_device_software).
            const char* extensions =
                query_device_string ? query_device_string(devices[i], EGL_EXTENSIONS) : nullptr;
            std::string device = "device " + std::to_string(i + 1) + " of " + std::to_string(count);
            if (has_extension(extensions, "EGL_EXT_device_drm"))
                if (const char* file = query_device_string(devices[i], EGL_DRM_DEVICE_FILE_EXT))
                    device += " " + std::string(file);
            if (has_extension(extensions, "EGL_MESA_device_software")) device += " (Mesa software)";
            EGLDisplay display = get_platform_display_(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
            if (try_display(display, "EGL " + name + ", " + device, failures)) return true;
        }
        return false;
    }

    bool try_surfaceless_platform(const char* client, std::vector<std::string>& failures) {
        const std::string name = "EGL surfaceless platform";
        if (!has_extension(client, "EGL_MESA_platform_surfaceless")) {
            failures.push_back(name + ": libEGL lacks EGL_MESA_platform_surfaceless");
            return false;
        }
        EGLDisplay display =
            get_platform_display_(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        return try_display(display, name, failures);
    }

    // Initialises `display` and makes a 3.3 core context current on it (no surface until the first
    // frame: EGL_KHR_surfaceless_context); on failure
    // records which step failed and EGL's error, and leaves nothing behind.
    bool try_display(EGLDisplay display, const std::string& name, std::vector<std::string>& failures) {
        auto fail = [&](const std::string& step) {
            failures.push_back(name + ": " + step);
            return false;
        };
        if (display == EGL_NO_DISPLAY)
            return fail("eglGetPlatformDisplayEXT failed (" + last_egl_error() + ")");
        EGLint major = 0, minor = 0;
        if (!eglInitialize(display, &major, &minor))
            return fail("eglInitialize failed (" + last_egl_error() + ")");
        auto fail_terminated = [&](const std::string& step) {
            eglTerminate(display);
            return fail(step);
        };
        if (!has_extension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
            return fail_terminated(
                "the display lacks EGL_KHR_surfaceless_context (a context with no surface)");
        if (!eglBindAPI(EGL_OPENGL_API))
            return fail_terminated("no desktop OpenGL (eglBindAPI: " + last_egl_error() + ")");
        EGLConfig config = rgba8_depth24_config(display);
        if (!config)
            return fail_terminated("no pbuffer config for desktop OpenGL with RGBA8 and depth 24 (" +
                                   last_egl_error() + ")");
        const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                             3,
                                             EGL_CONTEXT_MINOR_VERSION,
                                             3,
                                             EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                             EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                             EGL_NONE};
        EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
        if (context == EGL_NO_CONTEXT)
            return fail_terminated("no OpenGL 3.3 core context (eglCreateContext: " + last_egl_error() + ")");
        if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
            std::string error = last_egl_error();
            eglDestroyContext(display, context);
            return fail_terminated("cannot make the context current (eglMakeCurrent: " + error + ")");
        }
        display_ = display;
        context_ = context;
        config_ = config;
        platform_ = name + ", EGL " + std::to_string(major) + "." + std::to_string(minor);
        return true;
    }
};

}  // namespace

std::unique_ptr<HeadlessContextBackend> make_egl_context() {
    return std::make_unique<EglContext>();
}

}  // namespace phonglab
