// How close the camera may come to the object: outside it, with its near plane clear of it, so that
// the object never vanishes into the near clip or around the eye without a word.
#pragma once

#include <string>

#include <glm/vec3.hpp>

#include "phonglab/core/scene/scene.h"

namespace phonglab {

// The distance from a world point to the object's surface, negative inside (the egg's to within
// 1e-3 of its size: its profile as 512 chords).
double distance_to_object(const ObjectSettings& object, glm::dvec3 point);

// The eye inside the object or on its surface. What a scene shows, for the GPU, the reference and
// the exact renderer alike: nothing of the object there. From inside, the exact surface faces away
// everywhere; the mesh lies inside the surface by its chords' sagitta, so an eye just inside the
// surface may be outside the mesh and see its front faces: the GPU and the reference leave the
// object out instead, and render and the viewer say so (near_plane_warning).
bool camera_inside_object(const Scene& scene);

// The eye outside the object with its whole near plane clear of it (farther from the surface than
// the near plane's reach): nothing of the object is clipped by the near plane.
bool near_plane_clear(const Scene& scene, int width, int height);

// The line render and the viewer print where near_plane_clear is false: the eye inside the object
// (nothing of it is drawn), or the near plane reaching it (what lies nearer is clipped, by GL and
// by the exact renderer's rays, which start at the near plane); empty where it is clear.
std::string near_plane_warning(const Scene& scene, int width, int height);

// The radius of the near plane's corners around the eye: near · √(1 + tan²(fovy/2)·(1 + aspect²)).
double near_plane_reach(const Camera& camera, double aspect);

// The smallest distance from `target` along the unit `direction` beyond which the eye stays outside
// the object with its whole near plane clear of it (the near plane's reach plus 1 % of it): the
// closest a camera orbiting `target` may come from that side.
double closest_camera_distance(const Scene& scene, glm::dvec3 target, glm::dvec3 direction, double aspect);

// The smallest near plane the depth buffer has the precision for: 2^-16 of the distance from the eye
// to the object's far side (or to far, where that is nearer). The scene validator refuses less.
double lowest_near_plane(const Scene& scene);

}  // namespace phonglab
