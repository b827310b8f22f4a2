// How close the camera may come to the object: outside it, with its near plane clear of it, so that
// the object never vanishes into the near clip or around the eye without a word.
#pragma once

#include <string>

#include <glm/vec3.hpp>

#include "phonglab/core/scene.h"

namespace phonglab {

// The distance from a world point to the object's surface, negative inside (the egg's to within
// 1e-3 of its size: its profile as 512 chords).
double distance_to_object(const ObjectSettings& object, glm::dvec3 point);

// The eye inside the object or on its surface.
bool camera_inside_object(const Scene& scene);

// The radius of the near plane's corners around the eye: near · √(1 + tan²(fovy/2)·(1 + aspect²)).
double near_plane_reach(const Camera& camera, double aspect);

// What a scene shows, for the GPU, the reference and the exact renderer alike: the object only where
// the eye is outside it with its whole near plane clear of it (farther from the surface than the near
// plane's reach). Closer, the near plane would cut the surface, and the mesh (inside the surface by
// its chords' sagitta) and the exact surface would be clipped differently: all three draw the
// background alone there, and render and the viewer say so (near_plane_warning).
bool near_plane_clear(const Scene& scene, int width, int height);

// The line render and the viewer print where near_plane_clear is false, empty where it is true.
std::string near_plane_warning(const Scene& scene, int width, int height);

// The smallest distance from `target` along the unit `direction` beyond which the eye stays outside
// the object with its whole near plane clear of it (the near plane's reach plus 1 % of it): the
// closest a camera orbiting `target` may come from that side.
double closest_camera_distance(const Scene& scene, glm::dvec3 target, glm::dvec3 direction, double aspect);

// The smallest near plane the depth buffer has the precision for: 2^-16 of the distance from the eye
// to the object's far side (or to far, where that is nearer). The scene validator refuses less.
double lowest_near_plane(const Scene& scene);

}  // namespace phonglab
