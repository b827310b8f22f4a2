// The one thing the EGL and OSMesa contexts differ in: how a current context with a target of a
// given size is made. Internal to phonglab_headless.
#pragma once

#include <memory>
#include <string>

#include "phonglab/gl/renderer.h"

namespace phonglab {

class HeadlessContextBackend {
public:
    virtual ~HeadlessContextBackend() = default;

    // GL's entry points for this context (the context is current from construction on).
    virtual gl::GlLoader loader() const = 0;

    // Makes a width×height target current and bound (after gl::Renderer has loaded GL).
    virtual void bind_target(int width, int height) = 0;

    // The largest side the target itself allows; GL's own limits are asked separately.
    virtual int max_target_side() const = 0;

    virtual std::string platform() const = 0;
};

// Each throws gl::GlError naming the platform and step that failed; both exist in every build, and
// one that was not built throws saying so.
std::unique_ptr<HeadlessContextBackend> make_egl_context();
std::unique_ptr<HeadlessContextBackend> make_osmesa_context();

}  // namespace phonglab
