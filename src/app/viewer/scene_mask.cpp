#include "phonglab/app/viewer/scene_mask.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "phonglab/core/model/camera.h"
#include "phonglab/core/model/egg.h"
#include "phonglab/core/model/lines.h"
#include "phonglab/core/render/frame.h"

namespace phonglab::app {
namespace {

constexpr int kPatches = 32;  // per side of the surface's (u, v) square

struct Projector {
    glm::dmat4 to_clip;
    glm::ivec2 size;

    // Window pixels (y down); none at or behind the eye's plane.
    std::optional<glm::dvec2> operator()(glm::dvec3 point) const {
        glm::dvec4 clip = to_clip * glm::dvec4(point, 1.0);
        if (clip.w <= 1e-9) return std::nullopt;
        glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
        return glm::dvec2((ndc.x + 1.0) / 2.0 * size.x, (1.0 - ndc.y) / 2.0 * size.y);
    }
};

// The object's point at (u, v) in [0, 1]²: the egg's own parameters, or the sphere's angles.
glm::dvec3 surface_point(const ObjectSettings& object, double u, double v) {
    if (object.shape == Shape::egg) return egg_point(u, v);
    double polar = M_PI * u, around = 2.0 * M_PI * v;
    return object.radius * glm::dvec3(std::sin(polar) * std::cos(around), std::sin(polar) * std::sin(around),
                                      std::cos(polar));
}

// Marks the box of the points' projections; false (marking nothing) where one is behind the eye.
bool mark_box(SceneMask& mask, const Projector& project, std::initializer_list<glm::dvec3> points) {
    glm::dvec2 low(1e300), high(-1e300);
    for (glm::dvec3 point : points) {
        std::optional<glm::dvec2> at = project(point);
        if (!at) return false;
        low = glm::min(low, *at);
        high = glm::max(high, *at);
    }
    mask.mark(low, high);
    return true;
}

bool mark_object(SceneMask& mask, const Projector& project, const ObjectSettings& object) {
    // The grid's corners projected once each, not once for each of the four patches they bound.
    constexpr int kSide = kPatches + 1;
    std::vector<glm::dvec2> corner(static_cast<std::size_t>(kSide) * kSide);
    for (int i = 0; i < kSide; ++i)
        for (int j = 0; j < kSide; ++j) {
            std::optional<glm::dvec2> at =
                project(surface_point(object, double(i) / kPatches, double(j) / kPatches));
            if (!at) return false;
            corner[static_cast<std::size_t>(i) * kSide + j] = *at;
        }
    for (int i = 0; i < kPatches; ++i)
        for (int j = 0; j < kPatches; ++j) {
            const glm::dvec2* row = &corner[static_cast<std::size_t>(i) * kSide + j];
            glm::dvec2 a = row[0], b = row[1], c = row[kSide], d = row[kSide + 1];
            mask.mark(glm::min(glm::min(a, b), glm::min(c, d)), glm::max(glm::max(a, b), glm::max(c, d)));
        }
    return true;
}

// The marker's cube, wide enough for the ring the selected one gets (any of them may be selected).
bool mark_marker(SceneMask& mask, const Projector& project, glm::dvec3 centre) {
    const double r = std::max(kMarkerRadius, kSelectedRingRadius);
    return mark_box(
        mask, project,
        {centre + glm::dvec3(-r, -r, -r), centre + glm::dvec3(r, -r, -r), centre + glm::dvec3(-r, r, -r),
         centre + glm::dvec3(r, r, -r), centre + glm::dvec3(-r, -r, r), centre + glm::dvec3(r, -r, r),
         centre + glm::dvec3(-r, r, r), centre + glm::dvec3(r, r, r)});
}

}  // namespace

SceneMask::SceneMask(glm::ivec2 size)
    : size_(glm::max(size, glm::ivec2(0))),
      cells_((size_ + kMaskCell - 1) / kMaskCell),
      marked_(static_cast<std::size_t>(cells_.x) * cells_.y, 0) {}

void SceneMask::mark(glm::dvec2 low, glm::dvec2 high) {
    if (cells_.x == 0 || cells_.y == 0) return;
    glm::ivec2 from = glm::clamp(glm::ivec2(glm::floor(low / double(kMaskCell))), glm::ivec2(0), cells_ - 1);
    glm::ivec2 to = glm::clamp(glm::ivec2(glm::floor(high / double(kMaskCell))), glm::ivec2(0), cells_ - 1);
    if (high.x < 0 || high.y < 0 || low.x >= size_.x || low.y >= size_.y) return;  // off screen
    for (int y = from.y; y <= to.y; ++y)
        std::fill_n(marked_.begin() + static_cast<std::ptrdiff_t>(y) * cells_.x + from.x, to.x - from.x + 1,
                    1);
    stale_ = true;
}

void SceneMask::summed() const {
    sums_.assign(static_cast<std::size_t>(cells_.x + 1) * (cells_.y + 1), 0);
    for (int y = 0; y < cells_.y; ++y)
        for (int x = 0; x < cells_.x; ++x)
            sums_[static_cast<std::size_t>(y + 1) * (cells_.x + 1) + x + 1] =
                marked_[static_cast<std::size_t>(y) * cells_.x + x] + at(x, y + 1) + at(x + 1, y) - at(x, y);
    stale_ = false;
}

bool SceneMask::clear(glm::vec2 low, glm::vec2 high) const {
    if (cells_.x == 0 || cells_.y == 0) return true;
    if (stale_) summed();
    glm::ivec2 from = glm::clamp(glm::ivec2(glm::floor(low / float(kMaskCell))), glm::ivec2(0), cells_);
    glm::ivec2 to = glm::clamp(glm::ivec2(glm::floor(high / float(kMaskCell))) + 1, glm::ivec2(0), cells_);
    if (to.x <= from.x || to.y <= from.y) return true;
    return at(to.x, to.y) - at(from.x, to.y) - at(to.x, from.y) + at(from.x, from.y) == 0;
}

SceneMask scene_on_screen(const Scene& scene, glm::ivec2 size) {
    SceneMask mask(size);
    FrameSetup frame = frame_setup(scene, size.x, size.y);
    Projector project{frame.projection * frame.view, size};
    bool in_front = mark_object(mask, project, scene.object);
    // A marker behind the eye is not on screen at all.
    if (scene.overlays.light_markers)
        for (glm::dvec3 centre : frame.marker_centres) mark_marker(mask, project, centre);
    if (!in_front) mask.mark_all();
    return mask;
}

}  // namespace phonglab::app
