// The surface rate against the exact image: the mesh decides only the outline, so a coarse mesh
// shades as the exact surface does, where per-fragment shading of the same mesh does not.
#include "catch_compat.h"

#include "phonglab/core/image/render_error.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/render/reference_renderer.h"

namespace phonglab {
namespace {

Scene plain_egg(ShadingRate rate, int n) {
    Scene scene = default_scene();
    scene.overlays.light_markers = false;
    scene.object.tessellation = n;
    scene.lighting.shading = rate;
    return scene;
}

double mean_error(ShadingRate rate, int n, const Image& exact) {
    return render_error(render_reference(plain_egg(rate, n), 512, 512).image, exact).mean;
}

}  // namespace

TEST_CASE("the surface rate: within 0.25/255 of the exact image at N = 16 and 32, where per fragment is not",
          "[surface]") {
    const Image exact = render_exact(plain_egg(ShadingRate::surface, 16), 512, 512);
    for (int n : {16, 32}) {
        double surface = mean_error(ShadingRate::surface, n, exact);
        double fragment = mean_error(ShadingRate::fragment, n, exact);
        CAPTURE(n, surface, fragment);
        CHECK(surface <= 0.25);
        CHECK(fragment > 0.25);  // the check tells a mesh's normals from the surface's
    }
}

}  // namespace phonglab
