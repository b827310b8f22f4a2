// EGL and OSMesa are two ways to reach the same llvmpipe: the same scenes drawn through each must give
// the same bytes (both draw into RGBA8 with a 24-bit depth buffer). Built where both contexts are.
#include "catch_compat.h"

#include "gpu_test_support.h"
#include "phonglab/core/image/image_compare.h"

namespace phonglab {
namespace {

struct Case {
    std::string name;
    Scene scene;
    int width, height;
};

std::vector<Case> cases() {
    Scene lines = default_scene();
    lines.overlays.normals = true;
    Scene sphere = default_scene();
    sphere.object.shape = Shape::sphere;
    Scene auto_egg = default_scene();
    auto_egg.object.tessellation = kAutoTessellation;
    Scene multisampled = lines;  // drawn into the renderer's own framebuffer object, then resolved
    multisampled.samples = 4;
    return {{"the default scene", default_scene(), 320, 320},
            {"normals and light markers, odd size", lines, 301, 199},
            {"the sphere", sphere, 256, 256},
            {"auto tessellation, wide", auto_egg, 640, 200},
            {"4 samples per pixel, normals and light markers", multisampled, 301, 199}};
}

std::vector<Image> render_all(HeadlessContext context, std::string& renderer) {
    HeadlessRenderer headless(context);  // one context at a time: gl::Renderer loads GL per context
    renderer = headless.gl_renderer();
    std::vector<Image> images;
    for (const Case& c : cases()) images.push_back(headless.render(c.scene, c.width, c.height));
    return images;
}

std::size_t differing_bytes(const Image& a, const Image& b) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) count += a.rgba[i] != b.rgba[i];
    return count;
}

}  // namespace

TEST_CASE("EGL and OSMesa draw byte-identical images on llvmpipe", "[gpu][contexts]") {
    PHONGLAB_SKIP_IF(test::needs_llvmpipe("EGL = OSMesa byte for byte"));
    std::string egl_renderer, osmesa_renderer;
    std::vector<Image> egl = render_all(HeadlessContext::egl, egl_renderer);
    std::vector<Image> osmesa = render_all(HeadlessContext::osmesa, osmesa_renderer);
    INFO("EGL: " << egl_renderer << "; OSMesa: " << osmesa_renderer);
    REQUIRE(osmesa_renderer.find("llvmpipe") != std::string::npos);
    if (egl_renderer.find("llvmpipe") == std::string::npos) {
        WARN(
            "EGL reached another GL renderer than llvmpipe: no byte identity is promised (docs/headless.md)");
        return;
    }
    const std::vector<Case> scenes = cases();
    for (std::size_t i = 0; i < egl.size(); ++i) {
        INFO(scenes[i].name);
        REQUIRE(egl[i].width == osmesa[i].width);
        REQUIRE(egl[i].height == osmesa[i].height);
        CHECK(differing_bytes(egl[i], osmesa[i]) == 0);
        if (egl[i] != osmesa[i])  // where they differ, for a look: both images and the heat map
            FAIL_CHECK(test::check_against("contexts-" + std::to_string(i), egl[i], osmesa[i]).report);
    }
}

TEST_CASE("the byte comparison of the two contexts sees a slightly different scene", "[gpu][contexts]") {
    PHONGLAB_SKIP_IF(test::needs_llvmpipe("EGL = OSMesa byte for byte"));
    Scene shinier = default_scene();
    shinier.material.shininess += 4.0;  // a highlight a little tighter: a few hundred pixels change
    Image egl = HeadlessRenderer(HeadlessContext::egl).render(default_scene(), 320, 320);
    Image osmesa = HeadlessRenderer(HeadlessContext::osmesa).render(shinier, 320, 320);
    CHECK(differing_bytes(egl, osmesa) > 0);
}

}  // namespace phonglab

namespace phonglab {

TEST_CASE("an EGL and an OSMesa renderer alive at once draw in turns: each in its own context",
          "[gpu][contexts]") {
    PHONGLAB_SKIP_IF(test::needs_llvmpipe("EGL = OSMesa byte for byte"));
    HeadlessRenderer egl(HeadlessContext::egl);
    HeadlessRenderer osmesa(HeadlessContext::osmesa);
    Scene lines = default_scene();
    lines.overlays.normals = true;
    Image first = egl.render(lines, 200, 120);
    Image second = osmesa.render(default_scene(), 64, 64);
    CHECK(egl.render(lines, 200, 120) == first);  // EGL current again, and its GL loaded again
    CHECK(osmesa.render(default_scene(), 64, 64) == second);
    CHECK(osmesa.render(lines, 200, 120) == first);
    CHECK(egl.gl_renderer() == osmesa.gl_renderer());
}

}  // namespace phonglab
