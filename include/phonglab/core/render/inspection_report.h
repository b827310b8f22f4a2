// The inspect command's two ways of telling one inspected pixel: text for a student, JSON for scripts.
#pragma once

#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "phonglab/core/render/pixel_inspection.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab {

// What was drawn at the pixel, 0..1, by each renderer; none where a renderer could not draw.
struct DrawnColours {
    glm::dvec3 reference{0.0};
    std::optional<glm::dvec3> gpu;
    std::string gpu_note;  // why there is no GPU colour, or the GL renderer that drew it
};

// The reports' spellings, for whatever reads as their continuation (the viewer's change lines): a
// vector "(x, y, z)" to 4 decimals, and a colour 0..1 as "(R, G, B)/255", each channel rounded to 8 bits.
std::string vector_text(glm::dvec3 v);
std::string colour_in_bytes(glm::dvec3 colour);

std::string inspection_text(const Scene& scene, const PixelInspection& inspection, const DrawnColours& drawn);
std::string inspection_json(const Scene& scene, const PixelInspection& inspection, const DrawnColours& drawn);

}  // namespace phonglab
