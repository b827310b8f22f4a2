// phonglab inspect: the pixel checked, the scene loaded, the pixel taken apart in core, the GPU's and
// the reference's images of the object alone (no overlays) read at that pixel, then printed.
#include "app/cli/inspect/inspect_options.h"

#include <charconv>
#include <exception>
#include <iostream>

#include "phonglab/core/exit_status.h"
#include "phonglab/core/render/inspection_report.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/scene/scene_input.h"
#include "phonglab/headless/headless_renderer.h"

namespace phonglab::cli {
namespace {

glm::dvec3 pixel_colour(const Image& image, int x, int row) {
    const std::uint8_t* p = image.pixel(x, row);
    return glm::dvec3(p[0], p[1], p[2]) / 255.0;
}

// The GPU's colour at the pixel, or why there is none (no headless context in this build or here).
DrawnColours drawn_colours(const InspectOptions& options, const Scene& object_only, int w, int h, int x, int row) {
    DrawnColours drawn;
    // The sparse render: its image alone is needed, without the depth and the layers made whole.
    drawn.reference = pixel_colour(render_reference_sparse(object_only, w, h, std::nullopt).image, x, row);
    try {
        HeadlessRenderer renderer(options.context ? *parse_context(*options.context) : context_from_environment());
        drawn.gpu = pixel_colour(renderer.render(object_only, w, h), x, row);
        drawn.gpu_note = renderer.gl_renderer();
    } catch (const std::exception& error) {
        drawn.gpu_note = std::string("not drawn: ") + error.what();
    }
    return drawn;
}

int bad_input(const std::string& message) {
    std::cerr << "phonglab inspect: " << message << "\n";
    return kExitBadInput;
}

}  // namespace

std::optional<std::pair<int, int>> parse_pixel(const std::string& text) {
    auto comma = text.find(',');
    if (comma == std::string::npos) return std::nullopt;
    int x = -1, y = -1;
    const char* end = text.data() + text.size();
    auto [x_end, x_error] = std::from_chars(text.data(), text.data() + comma, x);
    auto [y_end, y_error] = std::from_chars(text.data() + comma + 1, end, y);
    if (x_error != std::errc() || y_error != std::errc() || x_end != text.data() + comma || y_end != end)
        return std::nullopt;
    if (x < 0 || y < 0) return std::nullopt;
    return std::pair{x, y};
}

int inspect_command(const InspectOptions& options) {
    auto pixel = parse_pixel(options.pixel);
    if (!pixel) return bad_input("--pixel " + options.pixel + ": expected X,Y, two non-negative integers");
    auto size = parse_size(options.size);
    if (!size) return bad_input("--size " + options.size + ": expected WxH, each in [1, 16384]");
    auto [x, row] = *pixel;
    auto [w, h] = *size;
    if (x >= w || row >= h)
        return bad_input("--pixel " + options.pixel + ": outside the " + options.size +
                         " image (x in [0, " + std::to_string(w - 1) + "], y in [0, " + std::to_string(h - 1) + "])");
    std::optional<SceneInput> input = load_scene_or_default(options.scene_file);
    if (!input) return kExitBadInput;
    const Scene& scene = input->scene;
    std::optional<PixelInspection> inspection = inspect_pixel(scene, w, h, x, row);
    if (!inspection)
        return bad_input("--pixel " + options.pixel + ": sees no object there, only the background");
    Scene object_only = scene;
    object_only.overlays.light_markers = object_only.overlays.normals = false;
    object_only.samples = 1;
    DrawnColours drawn = drawn_colours(options, object_only, w, h, x, row);
    std::cout << (options.json ? inspection_json(scene, *inspection, drawn)
                               : inspection_text(scene, *inspection, drawn));
    return kExitOk;
}

}  // namespace phonglab::cli
