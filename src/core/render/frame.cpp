#include "phonglab/core/render/frame.h"

#include <stdexcept>

#include <glm/vec4.hpp>

namespace phonglab {

FrameSetup frame_setup(const Scene& scene, int width, int height) {
    FrameSetup frame;
    frame.view = view_matrix(scene.camera);
    frame.projection = projection_matrix(scene.camera, width, height);
    for (const SceneLight& light : scene.lights) {
        glm::dvec3 world = light_position(light);
        frame.lights.push_back({glm::dvec3(frame.view * glm::dvec4(world, 1.0)), light.ambient, light.diffuse,
                                light.specular, light.attenuation});
        frame.marker_centres.push_back(world);
        frame.marker_colours.push_back(light.diffuse);
    }
    return frame;
}

Mesh build_object_mesh(const ObjectSettings& object) {
    if (object.shape == Shape::sphere) return build_sphere_mesh(object.radius, object.slices, object.stacks);
    if (object.tessellation == kAutoTessellation)
        throw std::invalid_argument("build_object_mesh: the tessellation is \"auto\"; resolve it for the target size first");
    return build_egg_mesh(object.tessellation, object.normals);
}

bool same_mesh(const ObjectSettings& a, const ObjectSettings& b) {
    if (a.shape != b.shape) return false;
    if (a.shape == Shape::sphere) return a.radius == b.radius && a.slices == b.slices && a.stacks == b.stacks;
    return a.tessellation == b.tessellation && a.normals == b.normals;
}

}  // namespace phonglab
