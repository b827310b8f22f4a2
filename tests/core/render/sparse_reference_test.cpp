// render_reference_sparse, what `phonglab render` writes, holds the same layers as render_reference.
#include "catch_compat.h"

#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/scene/scene.h"

using namespace phonglab;

TEST_CASE("the sparse reference render has the dense one's image and layers, multisampled too", "[reference]") {
    Scene scene;
    scene.overlays.normals = true;  // line ties over the surface: every layer has pixels of its own
    for (int samples : {1, 4}) {
        CAPTURE(samples);
        scene.samples = samples;
        ReferenceRender dense = render_reference(scene, 97, 83, Conformance{4});
        SparseReferenceRender sparse = render_reference_sparse(scene, 97, 83, Conformance{4});
        REQUIRE(sparse.alternatives.size() == dense.alternatives.size());
        CHECK(sparse.image == dense.image);
        for (std::size_t k = 0; k < dense.alternatives.size(); ++k) {
            CAPTURE(k);
            CHECK_FALSE(sparse.alternatives[k].entries.empty());
            CHECK(dense_layer(sparse.alternatives[k], sparse.image) == dense.alternatives[k]);
        }
        SparseReferenceRender exact = render_reference_sparse(scene, 97, 83, std::nullopt);
        CHECK(dense_layer(exact.alternatives.front(), exact.image) == render_reference(scene, 97, 83).alternatives.front());
    }
}
