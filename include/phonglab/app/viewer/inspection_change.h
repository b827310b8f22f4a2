// The viewer's inspector (I) without GL: where I puts it or takes it off, and what the console says
// when the scene changes under the inspected pixel. I prints the whole report (inspection_report.h);
// a change prints only what it did at the pixel, so that tuning a value with the inspector on reads
// a line or two a key, not the report's twenty again.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "phonglab/core/render/pixel_inspection.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab::app {

// The most lines inspection_change says: the colour, then the changed terms.
inline constexpr std::size_t kMaxInspectionChangeLines = 2;

// What a change of the scene did at pixel (x, row): its colour now and before, then the first term
// that changed with its value now and before, the others named (`scene`: the scene now, for the
// terms' names). None seen before or now: the pixel saw, or sees, no object. Empty where neither
// sees one.
std::vector<std::string> inspection_change(const Scene& scene, const std::optional<PixelInspection>& before,
                                           const std::optional<PixelInspection>& now, int x, int row);

// Which pixel the inspector is on, when it is to be read, and what the console says of each reading:
// the GL-free part of the viewers' inspector (viewer_inspect.h).
class InspectedPixel {
public:
    // I with the cursor on `under_cursor`: on the pixel already inspected I turns the inspector off;
    // anywhere else the inspection goes there, on or off before, so that I at A then I at B leaves
    // what I at B alone leaves.
    void press_i(glm::ivec2 under_cursor);
    // After the controller's events: a change is read again once no drag is going on (a drag's
    // release may come in a batch of its own, so a change during the drag is kept until it ends).
    void follow(bool scene_or_light_changed, bool dragging);
    std::optional<glm::ivec2> pixel() const { return pixel_; }
    bool due() const { return due_; }
    // The console's text for `now`, the reading that was due: `report`, the whole one, after I; what
    // changed since the last reading (inspection_change) after a change.
    std::string take(const Scene& scene, const std::optional<PixelInspection>& now, const std::string& report);

private:
    std::optional<glm::ivec2> pixel_;
    bool due_ = false;     // to be read in the next frame
    bool stale_ = false;   // the scene changed since, in a drag not yet ended
    bool whole_ = false;   // the reading due is I's, which prints the whole report
    std::optional<PixelInspection> last_;
};

}  // namespace phonglab::app
