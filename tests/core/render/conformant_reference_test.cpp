// The conformant reference without a GL context: strict where every conformant rasterizer agrees,
// free only near edges and lines, and the exact level's image unchanged. (The record of what drew an
// image and the level chosen from it are tested in image/match_level_test.cpp, the scaled heat map
// in image/heatmap_test.cpp.)
#include "catch_compat.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "phonglab/core/image/image_compare.h"
#include "phonglab/core/image/image_compare_ties.h"
#include "core/raster/rasterizer.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/scene/scene.h"
#include "phonglab/core/scene/scene_json.h"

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

namespace {

// The match as the GPU tests and the web page make it: the ties decided as the GPU did, then the checks.
Comparison match(const Image& gpu, const ReferenceRender& reference) {
    return compare_images(gpu, resolve_ties(gpu, reference.image, reference.alternatives).image);
}

int largest_difference(const Image& a, const Image& b) {
    int largest = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) largest = std::max(largest, std::abs(a.rgba[i] - b.rgba[i]));
    return largest;
}

}  // namespace

// four-lights at 800x800, where light 3 grazes the outline: its specular term switches on or off
// within a 1/32-pixel shift of the attribute planes (docs/web.md), as it does in SwiftShader.
TEST_CASE("colours interpolated from vertices snapped to the subpixel grid match at the conformant level only",
          "[core][conformant]") {
    const Scene scene = load_scene(std::filesystem::path(PHONGLAB_SCENES_DIR) / "four-lights.json");
    const int size = 800;
    const Image snapped = render_with_snapped_interpolation(scene, size, size, kLeastSubpixelBits).image;
    const ReferenceRender exact = render_reference(scene, size, size);
    CHECK(exact.alternatives.size() == 1);  // the exact level keeps no snapped layer
    CHECK(largest_difference(snapped, exact.image) > 20);  // the specular term, on in one and off in the other
    Comparison at_exact = match(snapped, exact);
    CAPTURE(describe(at_exact));
    CHECK_FALSE(at_exact.matches());

    const ReferenceRender conformant = render_reference(scene, size, size, Conformance{kLeastSubpixelBits});
    CHECK(conformant.image == exact.image);
    Comparison at_conformant = match(snapped, conformant);
    CAPTURE(describe(at_conformant));
    CHECK(at_conformant.matches());

    // The freedom is the snapped planes', not any colour: red + 8/255 on every covered pixel fails.
    Image wrong = snapped;
    for (std::size_t i = 0; i < wrong.rgba.size(); i += 4)
        if (wrong.rgba[i + 3] > 0) wrong.rgba[i] = static_cast<std::uint8_t>(std::min(255, wrong.rgba[i] + 8));
    Comparison wrong_match = match(wrong, conformant);
    CAPTURE(describe(wrong_match));
    CHECK_FALSE(wrong_match.interior_ok);
    CHECK_FALSE(wrong_match.matches());
}

}  // namespace phonglab
