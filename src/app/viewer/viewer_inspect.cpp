#include "phonglab/app/viewer/viewer_inspect.h"

#include <cstdio>

#include "phonglab/core/render/inspection_report.h"
#include "phonglab/core/render/pixel_inspection.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/scene/term_view.h"

namespace phonglab::app {
namespace {

std::string rgb255(glm::dvec3 c) {
    char text[48];
    std::snprintf(text, sizeof text, "%.1f %.1f %.1f", c.r * 255.0, c.g * 255.0, c.b * 255.0);
    return text;
}

glm::dvec3 frame_colour(const Image& frame, int x, int row) {
    const std::uint8_t* p = frame.pixel(x, row);
    return glm::dvec3(p[0], p[1], p[2]) / 255.0;
}

}  // namespace

bool inspect_in_viewer(const Scene& scene, const Image& frame, int x, int row, int light, std::string& console,
                       std::vector<std::string>& screen, std::vector<Arrow>& arrows,
                       std::optional<PixelInspection>& inspection) {
    screen.clear();
    arrows.clear();
    inspection.reset();
    if (x < 0 || row < 0 || x >= frame.width || row >= frame.height) {
        console = "inspect: the cursor is outside the window\n";
        return false;
    }
    std::optional<PixelInspection>& in = inspection;
    in = inspect_pixel(scene, frame.width, frame.height, x, row);
    if (!in) {
        console = "inspect: pixel " + std::to_string(x) + "," + std::to_string(row) + " sees no object\n";
        return false;
    }
    Scene object_only = scene;
    object_only.overlays.light_markers = object_only.overlays.normals = false;
    object_only.samples = 1;
    DrawnColours drawn;
    drawn.reference = glm::dvec3(0.0);
    {
        Image reference = render_reference(object_only, frame.width, frame.height).image;
        const std::uint8_t* p = reference.pixel(x, row);
        drawn.reference = glm::dvec3(p[0], p[1], p[2]) / 255.0;
    }
    drawn.gpu = frame_colour(frame, x, row);
    drawn.gpu_note = "the window's frame, overlays included";
    console = inspection_text(scene, *in, drawn);
    screen.push_back("pixel " + std::to_string(x) + "," + std::to_string(row) + "  colour " +
                     rgb255(in->terms.colour) + " /255");
    for (std::size_t l = 0; l < in->terms.lights.size(); ++l)
        screen.push_back("light " + std::to_string(l) + " adds " + rgb255(in->terms.lights[l].contribution) + " /255");
    screen.push_back("GPU drew " + rgb255(*drawn.gpu) + ", reference " + rgb255(drawn.reference));
    arrows = inspection_arrows(scene, *in, light);
    std::string legend = "arrows";
    for (const Arrow& arrow : arrows) legend += "  " + arrow.name + " " + arrow.colour_name;
    screen.push_back(legend + (arrows.size() > 2 ? "  (light " + std::to_string(light) + ")" : ""));
    return true;
}

void ViewerInspector::select(glm::ivec2 pixel) {
    inspected_.press_i(pixel);
    if (inspected_.pixel()) return;
    screen_.clear();
    arrows_.clear();
}

void ViewerInspector::follow(bool scene_or_light_changed, bool dragging) {
    inspected_.follow(scene_or_light_changed, dragging);
}

bool ViewerInspector::after_scene(gl::Renderer& renderer, const Scene& scene, int light, glm::ivec2 size,
                                  std::ostream& console) {
    const std::optional<glm::ivec2> pixel = inspected_.pixel();
    const bool read = pixel && inspected_.due();
    if (read) {
        std::string report;
        std::vector<Arrow> arrows;
        std::optional<PixelInspection> inspection;
        inspect_in_viewer(scene, renderer.read_pixels(size.x, size.y), pixel->x, pixel->y, light, report, screen_,
                          arrows, inspection);
        arrows_.clear();
        for (const Arrow& arrow : arrows)
            arrows_.push_back({arrow_lines(arrow, arrow_length(scene, arrow.from)), arrow.colour});
        console << inspected_.take(scene, inspection, report) << std::flush;
    }
    arrow_lines_.draw(arrows_, scene, size.x, size.y);
    return read;
}

std::vector<std::string> view_lines(const Scene& scene, const ViewerInspector& inspector) {
    std::vector<std::string> lines;
    if (scene.lighting.model.term != LightingTerm::colour) lines.push_back("term view: " + term_description(scene));
    lines.insert(lines.end(), inspector.screen().begin(), inspector.screen().end());
    return lines;
}

}  // namespace phonglab::app
