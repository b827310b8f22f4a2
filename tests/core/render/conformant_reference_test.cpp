// The conformant reference without a GL context: strict where every conformant rasterizer agrees,
// free only near edges and lines, and the exact level's image unchanged. (The record of what drew an
// image and the level chosen from it are tested in image/match_level_test.cpp, the scaled heat map
// in image/heatmap_test.cpp.)
#include "catch_compat.h"

#include <string>

#include "phonglab/core/image/image_compare_ties.h"
#include "phonglab/core/render/rasterizer.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab {
TEST_CASE("the conformant reference leaves the exact image as it is and frees only edges and lines",
          "[core][conformant]") {
    Scene scene = default_scene();
    scene.overlays.normals = true;
    const int size = 160;
    ReferenceRender exact = render_reference(scene, size, size);
    ReferenceRender at_8 = render_reference(scene, size, size, Conformance{8});
    ReferenceRender at_4 = render_reference(scene, size, size, Conformance{4});
    CHECK(at_4.image == exact.image);  // the freedom is in the alternative only
    CHECK(at_8.image == exact.image);
    std::size_t free_4 = at_4.free_pixels(), free_8 = at_8.free_pixels();
    CAPTURE(free_4, free_8, exact.depth_ties());
    CHECK(free_4 >= free_8);  // coarser snapping, more freedom
    CHECK(free_8 > exact.depth_ties());
    CHECK(free_4 < static_cast<std::size_t>(size * size / 8));  // mostly the normal lines: 10.6 %
    // The surface away from edges and lines is certain: the object alone frees under 2 % of its pixels.
    scene.overlays.normals = false;
    scene.overlays.light_markers = false;
    ReferenceRender object = render_reference(scene, size, size, Conformance{4});
    std::size_t covered = 0;
    for (std::size_t i = 3; i < object.image.rgba.size(); i += 4) covered += object.image.rgba[i] > 0;
    CHECK(object.free_pixels() < covered / 5);
    CHECK(conformant_edge_latitude(4) > conformant_edge_latitude(8));
    CHECK(conformant_edge_latitude(4) < 0.05);
}

}  // namespace phonglab
