// The programs that light the object, one per shading rate (or the ray-cast), lighting model and number
// of lights.
// One of the pieces gl::Renderer draws its frame with, public so that another renderer (the bench's
// comparison renderers) is built from the same code instead of a copy. Like every piece, it needs a
// current GL 3.3 core context in which GL is loaded (a gl::Renderer made in it).
#pragma once

#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "phonglab/core/render/frame.h"
#include "phonglab/core/scene/scene.h"
#include "phonglab/gl/renderer.h"

namespace phonglab::gl {

// Which program lights the object. A program built for one model and a fixed number of lights (the
// loop unrolled, the array indexed by constants) leaves out what the scene does not need: llvmpipe
// runs both sides of a branch under a mask and gathers from an array indexed by a variable. phonglab
// draws with those; `generic` (the model and the light count read at run time, `model` and `lights`
// unused) is the one program a renderer with one shader for every scene pays for.
struct ProgramKey {
    ShadingRate rate;
    LightingModel model;
    int lights;  // 0 … kMaxLights
    bool generic = false;
    bool ray_cast = false;  // the object with no mesh (ray_cast.vert/.frag); `rate` unused
};

// The ray-cast's proxy box about the origin, a little larger than the object: the egg within
// |x|, |z| ≤ 3.64 and |y| ≤ 5, the sphere within its radius.
glm::dvec3 ray_cast_box_half_size(const ObjectSettings& object);

// The object's programs, each linked when first used.
class ObjectPrograms {
public:
    // Links `now`'s programs at once, so that a broken shader fails here and not mid-frame (a
    // failure throws GlError with the stage, the program and the info log).
    explicit ObjectPrograms(const std::vector<ProgramKey>& now = {});
    ~ObjectPrograms();
    ObjectPrograms(const ObjectPrograms&) = delete;
    ObjectPrograms& operator=(const ObjectPrograms&) = delete;

    // Links key's program where it is not yet (throwing the same errors), makes it current and sets the
    // frame's uniforms: the matrices, the material, the lights, the lighting model and the surface.
    void use(const ProgramKey& key, const Scene& scene, const FrameSetup& frame);

private:
    struct Programs;
    std::unique_ptr<Programs> programs_;
};

}  // namespace phonglab::gl
