// Where the scene is on screen, for placing the help where it is not: the object's and the light
// markers' pixels, coarsely (cells of kMaskCell pixels, a cell marked where anything of them may be).
#pragma once

#include <vector>

#include <glm/vec2.hpp>

#include "phonglab/core/scene/scene.h"

namespace phonglab::app {

inline constexpr int kMaskCell = 8;  // pixels

class SceneMask {
public:
    SceneMask() = default;  // nothing anywhere
    explicit SceneMask(glm::ivec2 size);

    // Marks the cells that the rectangle from `low` to `high` (pixels, y down) touches.
    void mark(glm::dvec2 low, glm::dvec2 high);
    void mark_all() { mark({0.0, 0.0}, glm::dvec2(size_)); }

    // True where no marked cell touches the rectangle.
    bool clear(glm::vec2 low, glm::vec2 high) const;

    // The same size with the same cells marked.
    bool operator==(const SceneMask& other) const { return size_ == other.size_ && marked_ == other.marked_; }

private:
    int at(int x, int y) const { return sums_[static_cast<std::size_t>(y) * (cells_.x + 1) + x]; }
    void summed() const;

    glm::ivec2 size_{0}, cells_{0};
    std::vector<unsigned char> marked_;
    mutable std::vector<int> sums_;  // summed-area table of marked_, rebuilt after a mark
    mutable bool stale_ = true;
};

// The object (its surface in patches, each marked by the box of its corners' projections) and the
// light markers (their bounding cubes) where the scene's camera shows them in a window of `size`.
// An object reaching to or behind the eye's plane marks the whole window (it may be anywhere on
// screen); a marker behind the eye marks nothing.
SceneMask scene_on_screen(const Scene& scene, glm::ivec2 size);

}  // namespace phonglab::app
