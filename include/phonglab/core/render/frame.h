// What one frame of a scene draws, worked out once for both the GPU renderer and the CPU reference,
// so that the two draw the same thing from the same numbers.
#pragma once

#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "phonglab/core/model/lighting.h"
#include "phonglab/core/model/mesh.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab {

// Normal lines are drawn unlit in this colour; light markers in their light's diffuse colour.
inline constexpr glm::dvec3 kNormalLineColour{0.2, 1.0, 0.4};

struct FrameSetup {
    glm::dmat4 view{1.0};        // world → eye; the object's model matrix is the identity
    glm::dmat4 projection{1.0};  // eye → clip
    std::vector<PointLight> lights;  // eye space: the world positions seen through the view
    std::vector<glm::dvec3> marker_centres;  // world space, one per light
    std::vector<glm::dvec3> marker_colours;
};

// Matrices for a width×height target and the lights in eye space (lights live in world space and
// are transformed by the view, never glued to the camera).
FrameSetup frame_setup(const Scene& scene, int width, int height);

// The mesh the scene's object needs: the egg at its tessellation and normals mode, or the sphere.
// An "auto" tessellation must be resolved first (resolved_object in auto_tessellation.h, which needs
// the target size); an unresolved one throws std::invalid_argument.
Mesh build_object_mesh(const ObjectSettings& object);

// True when one mesh serves both settings; false means a rebuild and a re-upload.
bool same_mesh(const ObjectSettings& a, const ObjectSettings& b);

}  // namespace phonglab
