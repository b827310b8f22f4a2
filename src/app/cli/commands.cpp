#include "commands.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/image/image_compare.h"
#include "phonglab/core/image/atomic_file.h"
#include "phonglab/core/image/image_compare_ties.h"
#include "phonglab/core/image/png_text.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/render/sample_pattern.h"
#include "phonglab/core/scene/scene_json.h"
#include "phonglab/core/scene/term_view.h"
#include "phonglab/headless/headless_renderer.h"
#include "phonglab/program/timing.h"

namespace phonglab::app {
namespace {

constexpr int kWarmupFrames = 3;

// A sample count the chosen backend cannot draw: bad input, refused before anything is drawn or saved.
class SamplesRefused : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Throws SamplesRefused unless `offered` has scene.samples, naming where the count came from: the
// --samples option, else the scene file's /samples.
void check_samples(const RenderOptions& options, const Scene& scene, const std::vector<int>& offered,
                   const std::string& backend_offers) {
    std::string origin = options.samples ? "--samples " + std::to_string(scene.samples)
                                         : options.scene_file.value_or("the default scene") +
                                               ": /samples: " + std::to_string(scene.samples);
    if (std::string refusal = samples_refusal(scene.samples, offered, origin, backend_offers);
        !refusal.empty())
        throw SamplesRefused(refusal);
}

// The image, and with frames > 0 the median time of that many more frames after kWarmupFrames.
template <class Frame, class Render>
Image render_and_time(const RenderOptions& options, Render render, Frame frame, double& frame_ms) {
    Image image = render();
    if (options.frames > 0) {
        for (int k = 0; k < kWarmupFrames; ++k) frame();
        frame_ms = median_ms(options.frames, frame);
    }
    return image;
}

// `ties`: the reference's image with its depth ties decided the other way (reference backend only);
// `gl_context`: the gl backend's GL renderer and how its context was made.
struct Rendered {
    Image image;
    Image ties;             // reference: each exact-level tie decided the other way
    std::vector<Image> conformant;  // reference: the conformant level's other outcomes, a layer each
    std::vector<LineRecord> lines;  // reference: the conformant level's lines, as its ties file records them
    std::string gl_context;  // gl: the GL renderer and how its context was made
    DrawnBy drawn_by;
};

Image render_with_backend(const RenderOptions& options, const Scene& scene, double& frame_ms, Rendered& out) {
    Image& ties = out.ties;
    std::string& gl_context = out.gl_context;
    out.drawn_by = {options.backend, scene.samples, 0, ""};
    const int w = options.width, h = options.height;
    if (options.backend == "reference") {
        check_samples(options, scene, reference_sample_counts(), "the reference has sample positions for");
        ReferenceRender reference;
        render_and_time(
            options,
            [&] {
                reference = render_reference(scene, w, h);
                return Image{};
            },
            [&] { render_reference(scene, w, h); }, frame_ms);
        ties = std::move(reference.alternatives.front());
        ReferenceRender conformant = render_reference(scene, w, h, Conformance{options.subpixel_bits});
        out.conformant = std::move(conformant.alternatives);
        out.lines = std::move(conformant.lines);
        return std::move(reference.image);
    }
    if (options.backend == "exact")
        return render_and_time(
            options, [&] { return render_exact(scene, w, h); }, [&] { render_exact(scene, w, h); }, frame_ms);
    HeadlessRenderer renderer(options.context ? *parse_context(*options.context)
                                              : context_from_environment());
    gl_context = renderer.gl_renderer() + " (" + renderer.gl_version() + "), " + renderer.platform();
    check_samples(options, scene, renderer.offered_sample_counts(), "this GL context offers");
    out.drawn_by.subpixel_bits = renderer.subpixel_bits();
    out.drawn_by.renderer = renderer.gl_renderer();
    return render_and_time(
        options, [&] { return renderer.render(scene, w, h); }, [&] { renderer.draw(scene, w, h); }, frame_ms);
}

// out.png → out.ties.png (out.conformant.png): where the reference's ties, decided the other way, are
// written.
std::string ties_path(const std::string& output, const std::string& kind = "ties") {
    std::filesystem::path path(output);
    return (path.parent_path() / (path.stem().string() + "." + kind + path.extension().string())).string();
}

// The image with its record of what drew it (match_level.h), atomically.
void save_drawn(const std::string& path, const Image& image, const DrawnBy& drawn_by) {
    write_file_atomically(path, add_png_text(encode_png(image), kDrawnByKeyword, encode_drawn_by(drawn_by)));
}

}  // namespace

std::optional<std::pair<int, int>> parse_size(const std::string& text) {
    auto x = text.find('x');
    if (x == std::string::npos) return std::nullopt;
    int width = 0, height = 0;
    const char* end = text.data() + text.size();
    auto [w_end, w_error] = std::from_chars(text.data(), text.data() + x, width);
    auto [h_end, h_error] = std::from_chars(text.data() + x + 1, end, height);
    if (w_error != std::errc() || h_error != std::errc() || w_end != text.data() + x || h_end != end)
        return std::nullopt;
    if (width < 1 || height < 1 || width > 16384 || height > 16384) return std::nullopt;
    return std::pair{width, height};
}

std::string default_output(const std::string& backend) {
    return "phonglab-" + backend + ".png";
}

int render_command(const RenderOptions& options) {
    const std::string output = options.output.value_or(default_output(options.backend));
    std::optional<SceneInput> input = load_scene_or_default(options.scene_file);
    if (!input) return kExitBadInput;
    Scene scene = input->scene;
    try {
        if (options.samples) scene.samples = *options.samples;
        if (options.term) scene = with_term_view(scene, *parse_term(*options.term));
    } catch (const SceneError& error) {
        std::cerr << error.what() << "\n";
        return kExitBadInput;
    }
    if (options.backend == "exact" && !exact_samples_valid(scene.samples)) {
        std::cerr << "phonglab render: "
                  << (options.samples ? "--samples "
                                      : options.scene_file.value_or("the scene") + ": /samples: ")
                  << scene.samples << ": " << kExactSamplesRule << "\n";
        return kExitBadInput;
    }
    double frame_ms = 0.0;
    Rendered rendered;
    Image image;
    const Image& ties = rendered.ties;
    const std::string& gl_context = rendered.gl_context;
    try {
        image = render_with_backend(options, scene, frame_ms, rendered);
    } catch (const SamplesRefused& error) {
        std::cerr << "phonglab render: " << error.what() << "\n";
        return kExitBadInput;
    } catch (const std::exception& error) {
        std::cerr << "phonglab render: " << error.what() << "\n";
        return kExitFailure;
    }
    // An output that cannot be written is bad input (the path is the user's), and the old file is intact.
    // The ties file beside it belonged to the old image: it goes first, and comes back only with
    // this image's own ties, bound to it by its fingerprint.
    const std::string ties_file = ties_path(output), conformant_file = ties_path(output, "conformant");
    const bool has_ties = ties.width > 0 && ties != image;
    const bool has_conformant = !rendered.conformant.empty() && count_ties(image, rendered.conformant) > 0;
    bool removed_stale = false;
    try {
        save_drawn(output, image, rendered.drawn_by);
        std::error_code ignored;
        removed_stale = std::filesystem::remove(ties_file, ignored) && !has_ties;
        std::filesystem::remove(conformant_file, ignored);
        if (has_ties) save_ties_png(ties_file, image, ties);
        if (has_conformant)  // its lines in a chunk of their own (line_record.h)
            write_file_atomically(conformant_file,
                                  with_line_records(encode_conformant_ties_png(image, rendered.conformant,
                                                                               options.subpixel_bits),
                                                    image, rendered.lines));
    } catch (const std::exception& error) {
        std::cerr << "phonglab render: not saved: " << error.what() << "\n";
        return kExitBadInput;
    }
    std::cout << "rendered " << options.scene_file.value_or("the default scene") << " with the "
              << options.backend << " backend at " << options.width << "x" << options.height << " to "
              << output << "\n";
    if (!gl_context.empty()) std::cout << "GL renderer: " << gl_context << "\n";
    if (options.term) std::cout << "term view: " << term_description(scene) << "\n";
    if (scene.object.shape == Shape::egg && options.backend != "exact")
        std::cout << "egg tessellation: N = "
                  << resolved_object(scene, options.width, options.height).tessellation
                  << (scene.object.tessellation == kAutoTessellation ? " (auto)" : "") << "\n";
    if (scene.object.shape == Shape::egg && scene.object.tessellation == kAutoTessellation &&
        !estimate_tessellation(scene, options.width, options.height).target_met)
        std::cout << "auto tessellation: even N = " << kMaxTessellation
                  << " is predicted to miss the error target in this view\n";
    if (std::string why = near_plane_warning(scene, options.width, options.height); !why.empty())
        std::cout << why << "\n";
    if (options.backend == "exact" && scene.samples > 1)
        std::cout << "area-sampled: " << scene.samples << " jittered rays per pixel, averaged\n";
    if (options.backend == "exact" && (scene.overlays.light_markers || scene.overlays.normals))
        std::cout << "the exact image is the object alone: light markers and normal lines are not drawn\n";
    if (has_ties)
        std::cout << "depth ties and line ties (GL may draw either): " << count_ties(image, ties)
                  << " pixels, their other outcome in " << ties_file << "; phonglab compare GPU.png "
                  << output << " --ties " << ties_file << "\n";
    else if (removed_stale)
        std::cout << "no ties: removed " << ties_file << ", the previous image's\n";
    if (has_conformant)
        std::cout << "conformant ties (any GL with at least " << options.subpixel_bits
                  << " subpixel bits may draw either): "
                  << count_ties(image, rendered.conformant)
                  << " pixels, in " << conformant_file << "; phonglab compare GPU.png " << output << " --ties "
                  << conformant_file << " for a GL other than llvmpipe\n";
    if (options.frames > 0)
        std::cout << "median frame time of " << options.frames << " frames after " << kWarmupFrames
                  << " warm-up: " << frame_ms << " ms\n";
    return kExitOk;
}

int scene_command(const SceneOptions& options) {
    std::optional<SceneInput> input = load_scene_or_default(options.scene_file);
    if (!input) return kExitBadInput;
    std::cout << scene_to_json(input->scene);
    return kExitOk;
}

}  // namespace phonglab::app
