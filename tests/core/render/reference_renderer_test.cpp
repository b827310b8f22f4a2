// render_reference on a hand-made quad facing the camera: each pixel against the analytic ray,
// shade() at the point it hits, the culling, the depth, the row order and the overlays.
#include "catch_compat.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>

#include "phonglab/core/render/frame.h"
#include "phonglab/core/render/reference_renderer.h"

using namespace phonglab;

namespace {

constexpr int kWidth = 96, kHeight = 72;

// The square [−2, 2]² in the plane z = 0, facing +z (counter-clockwise seen from the camera).
Mesh quad(bool clockwise = false) {
    Mesh mesh;
    for (glm::vec3 p : {glm::vec3(-2, -2, 0), glm::vec3(2, -2, 0), glm::vec3(2, 2, 0), glm::vec3(-2, 2, 0)})
        mesh.vertices.push_back({p, glm::vec3(0, 0, 1)});
    if (clockwise)
        mesh.indices = {0, 2, 1, 0, 3, 2};
    else
        mesh.indices = {0, 1, 2, 0, 2, 3};
    return mesh;
}

SceneLight light_at(double theta_deg, double phi_deg, double radius, glm::dvec3 diffuse) {
    SceneLight light;
    light.ambient = {0.05, 0.05, 0.05};
    light.diffuse = diffuse;
    light.specular = {1, 1, 1};
    light.orbit = {radius, theta_deg, phi_deg};
    return light;
}

// The camera on the z axis 10 away, a reddish light up and to the right in front of the quad.
Scene quad_scene() {
    Scene scene = default_scene();
    scene.camera = Camera{};
    scene.background = {0.2, 0.4, 0.6};
    scene.lights = {light_at(60, 25, 4, {0.9, 0.3, 0.2})};
    scene.overlays.light_markers = false;
    scene.overlays.normals = false;
    return scene;
}

int alpha(const Image& image, int x, int row) {
    return image.pixel(x, row)[3];
}

// Where the ray through pixel (x, row) meets the plane z = 0, in eye space.
glm::dvec3 eye_hit(const FrameSetup& frame, int x, int row) {
    double ndc_x = (x + 0.5) / (kWidth / 2.0) - 1.0;
    double ndc_y = (kHeight - 1 - row + 0.5) / (kHeight / 2.0) - 1.0;
    glm::dvec3 direction{ndc_x / frame.projection[0][0], ndc_y / frame.projection[1][1], -1.0};
    glm::dvec3 plane_point(frame.view * glm::dvec4(0, 0, 0, 1));
    glm::dvec3 plane_normal = glm::dmat3(frame.view) * glm::dvec3(0, 0, 1);
    return direction * (glm::dot(plane_point, plane_normal) / glm::dot(direction, plane_normal));
}

}  // namespace

TEST_CASE("each covered pixel is shade() at the point its ray hits, quantised to 8 bits", "[reference]") {
    Scene scene = quad_scene();
    // On the axis, and from above and to the side, where the view rotates the normal.
    auto eye = GENERATE(glm::dvec3(0, 0, 10), glm::dvec3(4, 3, 8.5));
    CAPTURE(eye.x, eye.y, eye.z);
    scene.camera.eye = eye;
    FrameSetup frame = frame_setup(scene, kWidth, kHeight);
    ReferenceRender render = render_reference(scene, quad(), kWidth, kHeight);
    glm::dvec3 normal = glm::dmat3(frame.view) * glm::dvec3(0, 0, 1);
    int covered = 0, largest = 0;
    for (int row = 0; row < kHeight; ++row) {
        for (int x = 0; x < kWidth; ++x) {
            if (alpha(render.image, x, row) == 0) continue;
            ++covered;
            glm::dvec3 expected =
                shade(scene.material, frame.lights, scene.lighting.model, eye_hit(frame, x, row), normal);
            for (int c = 0; c < 3; ++c) {
                CAPTURE(x, row, c, expected[c]);
                int difference = std::abs(render.image.pixel(x, row)[c] -
                                          static_cast<int>(std::lround(expected[c] * 255.0)));
                largest = std::max(largest, difference);
                CHECK(difference <= 1);  // 1: only where the value sits at a rounding boundary
            }
        }
    }
    CHECK(largest <= 1);
    // Head on, the quad spans ±2 at distance 10 under fovy 70°: 4 / (2·10·tan 35°) of 72 rows, 20.6
    // a side; seen at a slant it covers less.
    CHECK(covered >= 250);
    CHECK(covered <= 21 * 21);
}

TEST_CASE("Gouraud shading interpolates the vertex colours", "[reference]") {
    Scene scene = quad_scene();
    scene.lighting.shading = ShadingRate::vertex;
    FrameSetup frame = frame_setup(scene, kWidth, kHeight);
    ReferenceRender gouraud = render_reference(scene, quad(), kWidth, kHeight);
    glm::dvec3 normal = glm::dmat3(frame.view) * glm::dvec3(0, 0, 1);
    Mesh mesh = quad();
    std::vector<glm::dvec3> colours;
    for (const Vertex& v : mesh.vertices)
        colours.push_back(shade(scene.material, frame.lights, scene.lighting.model,
                                glm::dvec3(frame.view * glm::dvec4(glm::dvec3(v.position), 1.0)), normal));
    // All four vertices share w = 10, so perspective-correct interpolation is affine on the quad: on
    // the triangle (0, 1, 2), below the diagonal y = x, the colour is affine in the hit point.
    int checked = 0;
    for (int row = 0; row < kHeight; ++row) {
        for (int x = 0; x < kWidth; ++x) {
            if (alpha(gouraud.image, x, row) == 0) continue;
            glm::dvec3 eye = eye_hit(frame, x, row);
            glm::dvec2 p{eye.x, eye.y};       // world x, y: the view only moves along z here
            if (p.y >= p.x - 0.05) continue;  // keep clear of the diagonal
            double b1 = (p.x + 2.0) / 4.0 - (p.y + 2.0) / 4.0, b2 = (p.y + 2.0) / 4.0, b0 = 1.0 - b1 - b2;
            glm::dvec3 expected = b0 * colours[0] + b1 * colours[1] + b2 * colours[2];
            for (int c = 0; c < 3; ++c) {
                CAPTURE(x, row, c);
                CHECK(std::abs(gouraud.image.pixel(x, row)[c] -
                               static_cast<int>(std::lround(expected[c] * 255.0))) <= 1);
            }
            ++checked;
        }
    }
    CHECK(checked > 150);
    // And it is not Phong shading: the highlight inside the quad is lost between the vertices.
    scene.lighting.shading = ShadingRate::fragment;
    CHECK(render_reference(scene, quad(), kWidth, kHeight).image != gouraud.image);
}

TEST_CASE("back faces are culled: the quad wound clockwise draws nothing", "[reference]") {
    Scene scene = quad_scene();
    ReferenceRender render = render_reference(scene, quad(true), kWidth, kHeight);
    for (int row = 0; row < kHeight; ++row)
        for (int x = 0; x < kWidth; ++x) REQUIRE(alpha(render.image, x, row) == 0);
}

TEST_CASE("the background is the clear colour with alpha 0 and depth 1", "[reference]") {
    Scene scene = quad_scene();
    ReferenceRender render = render_reference(scene, quad(), kWidth, kHeight);
    const std::uint8_t* corner = render.image.pixel(0, 0);
    CHECK(int{corner[0]} == 51);  // 0.2·255
    CHECK(int{corner[1]} == 102);
    CHECK(int{corner[2]} == 153);
    CHECK(int{corner[3]} == 0);
    CHECK(render.depth.front() == 1.0f);
    CHECK(render.depth.size() == static_cast<std::size_t>(kWidth) * kHeight);
}

TEST_CASE("depth is the window-space depth of the plane, rows run top first", "[reference]") {
    Scene scene = quad_scene();
    scene.camera.eye = {0, -3, 10};  // the quad now sits above the centre of the view
    scene.camera.target = {0, -3, 0};
    FrameSetup frame = frame_setup(scene, kWidth, kHeight);
    ReferenceRender render = render_reference(scene, quad(), kWidth, kHeight);
    double z_ndc = (frame.projection[2][2] * -10.0 + frame.projection[3][2]) / 10.0;
    int top_half = 0, bottom_half = 0;
    for (int row = 0; row < kHeight; ++row) {
        for (int x = 0; x < kWidth; ++x) {
            if (alpha(render.image, x, row) == 0) continue;
            (row < kHeight / 2 ? top_half : bottom_half)++;
            CHECK(render.depth[static_cast<std::size_t>(row) * kWidth + x] ==
                  Approx((z_ndc + 1.0) / 2.0).epsilon(1e-6));
        }
    }
    CHECK(top_half >= 20 * 20);  // y from 1 to 5 above the eye: the upper rows
    CHECK(bottom_half == 0);
}

TEST_CASE("normal lines and light markers are drawn unlit and depth-tested", "[reference]") {
    auto count_colour = [](const Image& image, glm::dvec3 colour) {
        int n = 0;
        for (int row = 0; row < image.height; ++row)
            for (int x = 0; x < image.width; ++x) {
                const std::uint8_t* p = image.pixel(x, row);
                bool same = p[3] == 255;
                for (int c = 0; c < 3; ++c)
                    same = same && p[c] == static_cast<int>(std::lround(colour[c] * 255.0));
                n += same;
            }
        return n;
    };
    Scene scene = quad_scene();
    scene.lights = {light_at(90, 0, 5, {0.1, 0.2, 1.0})};  // on the axis, between the quad and the camera
    scene.overlays.light_markers = true;
    scene.overlays.normals = true;
    ReferenceRender front = render_reference(scene, quad(), kWidth, kHeight);
    CHECK(count_colour(front.image, kNormalLineColour) > 0);
    CHECK(count_colour(front.image, scene.lights[0].diffuse) > 20);
    // The same light behind the quad: its marker (radius 0.5, within the quad's ±2) is hidden.
    scene.lights = {light_at(-90, 0, 5, {0.1, 0.2, 1.0})};
    ReferenceRender behind = render_reference(scene, quad(), kWidth, kHeight);
    CHECK(count_colour(behind.image, scene.lights[0].diffuse) == 0);
    // Without overlays neither colour appears.
    scene.overlays = {false, 1.0, false};
    ReferenceRender plain = render_reference(scene, quad(), kWidth, kHeight);
    CHECK(count_colour(plain.image, kNormalLineColour) == 0);
}

TEST_CASE("render_reference refuses an empty target", "[reference]") {
    CHECK_THROWS_AS(render_reference(quad_scene(), quad(), 0, 10), std::invalid_argument);
    CHECK_THROWS_AS(render_reference(quad_scene(), quad(), 10, -1), std::invalid_argument);
}

TEST_CASE("reference: depth ties are where a normal line leaves the surface, and few", "[reference]") {
    Scene scene = default_scene();
    scene.object.tessellation = 64;
    scene.overlays.light_markers = false;
    CHECK(render_reference(scene, 256, 256).depth_ties() == 0);  // no lines, no ties: the egg is convex

    scene.overlays.normals = true;
    ReferenceRender render = render_reference(scene, 256, 256);
    const glm::dvec3 line = kNormalLineColour;
    std::size_t line_pixels = 0, ties = 0;
    for (int row = 0; row < 256; ++row)
        for (int x = 0; x < 256; ++x) {
            const std::uint8_t *p = render.image.pixel(x, row), *q = render.alternatives.front().pixel(x, row);
            auto is_line = [&](const std::uint8_t* pixel) {
                for (int c = 0; c < 3; ++c)
                    if (pixel[c] != static_cast<int>(std::lround(line[c] * 255.0))) return false;
                return true;
            };
            if (is_line(p)) ++line_pixels;
            if (std::equal(p, p + 4, q)) continue;
            ++ties;
            CAPTURE(x, row);
            CHECK(is_line(p) != is_line(q));  // a tie is always line against surface
        }
    CAPTURE(line_pixels);
    CHECK(ties == render.depth_ties());
    CHECK(ties > 0);
    CHECK(ties * 50 < line_pixels);  // a handful, not a loophole: under 2 % of the line's pixels
}
