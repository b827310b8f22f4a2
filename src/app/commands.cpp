#include "commands.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "phonglab/core/auto_tessellation.h"
#include "phonglab/core/camera_clearance.h"
#include "phonglab/core/exact_renderer.h"
#include "phonglab/core/image_compare.h"
#include "phonglab/core/image_compare_ties.h"
#include "phonglab/core/reference_renderer.h"
#include "phonglab/core/sample_pattern.h"
#include "phonglab/core/scene_json.h"
#include "phonglab/headless/headless_renderer.h"
#include "timing.h"

namespace phonglab::app {
namespace {

Scene scene_of(const std::optional<std::string>& file) {
    return file ? load_scene(*file) : default_scene();
}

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
Image render_with_backend(const RenderOptions& options, const Scene& scene, double& frame_ms, Image& ties,
                          std::string& gl_context) {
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
        ties = std::move(reference.alternative);
        return std::move(reference.image);
    }
    if (options.backend == "exact")
        return render_and_time(
            options, [&] { return render_exact(scene, w, h); }, [&] { render_exact(scene, w, h); }, frame_ms);
    HeadlessRenderer renderer(options.context ? *parse_context(*options.context)
                                              : context_from_environment());
    gl_context = renderer.gl_renderer() + " (" + renderer.gl_version() + "), " + renderer.platform();
    check_samples(options, scene, renderer.offered_sample_counts(), "this GL context offers");
    return render_and_time(
        options, [&] { return renderer.render(scene, w, h); }, [&] { renderer.draw(scene, w, h); }, frame_ms);
}

// out.png → out.ties.png: where the reference's depth ties, decided the other way, are written.
std::string ties_path(const std::string& output) {
    std::filesystem::path path(output);
    return (path.parent_path() / (path.stem().string() + ".ties" + path.extension().string())).string();
}

}  // namespace

std::string samples_refusal(int samples, const std::vector<int>& offered, const std::string& origin,
                            const std::string& offers) {
    if (std::find(offered.begin(), offered.end(), samples) != offered.end()) return {};
    std::string counts;
    for (int count : offered) counts += (counts.empty() ? "" : ", ") + std::to_string(count);
    return origin + ": " + offers + " " + counts + " samples per pixel";
}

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
    Scene scene;
    try {
        scene = scene_of(options.scene_file);
        if (options.samples) scene.samples = *options.samples;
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
    Image image, ties;
    std::string gl_context;
    try {
        image = render_with_backend(options, scene, frame_ms, ties, gl_context);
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
    const std::string ties_file = ties_path(output);
    const bool has_ties = ties.width > 0 && ties != image;
    bool removed_stale = false;
    try {
        save_png(output, image);
        std::error_code ignored;
        removed_stale = std::filesystem::remove(ties_file, ignored) && !has_ties;
        if (has_ties) save_ties_png(ties_file, image, ties);
    } catch (const std::exception& error) {
        std::cerr << "phonglab render: not saved: " << error.what() << "\n";
        return kExitBadInput;
    }
    std::cout << "rendered " << options.scene_file.value_or("the default scene") << " with the "
              << options.backend << " backend at " << options.width << "x" << options.height << " to "
              << output << "\n";
    if (!gl_context.empty()) std::cout << "GL renderer: " << gl_context << "\n";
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
    if (options.frames > 0)
        std::cout << "median frame time of " << options.frames << " frames after " << kWarmupFrames
                  << " warm-up: " << frame_ms << " ms\n";
    return kExitOk;
}

int compare_command(const CompareOptions& options) {
    Image a, b;
    try {
        a = load_png(options.a);
        b = load_png(options.b);
    } catch (const std::exception& error) {
        std::cerr << "phonglab compare: " << error.what() << "\n";
        return kExitBadInput;
    }
    if (a.width != b.width || a.height != b.height) {
        std::cerr << "phonglab compare: " << options.a << " is " << a.width << "x" << a.height << " but "
                  << options.b << " is " << b.width << "x" << b.height << "\n";
        return kExitBadInput;
    }
    if (options.ties) {
        // The ties vouch only for the image they were written with, whichever side it is given on.
        try {
            TiesFile ties = load_ties_png(*options.ties);
            std::string why_not_b, why_not_a;
            bool for_b = ties_belong_to(ties, b, &why_not_b),
                 for_a = !for_b && ties_belong_to(ties, a, &why_not_a);
            if (!for_b && !for_a) {
                std::cerr << "phonglab compare: " << *options.ties << " belongs to neither image: to "
                          << options.b << ": " << why_not_b << "; to " << options.a << ": " << why_not_a
                          << "\n";
                return kExitBadInput;
            }
            Image& reference = for_b ? b : a;
            TieResolution resolved = resolve_ties(for_b ? a : b, reference, ties.other);
            reference = std::move(resolved.image);
            std::cout << "ties:       " << resolved.marked << " pixels of " << (for_b ? options.b : options.a)
                      << " marked in " << *options.ties << ", " << resolved.used
                      << " decided the other way\n";
        } catch (const std::exception& error) {
            std::cerr << "phonglab compare: " << error.what() << "\n";
            return kExitBadInput;
        }
    }
    Comparison comparison = compare_images(a, b);
    std::cout << describe(comparison);
    if (options.heatmap) {
        try {
            save_png(*options.heatmap, difference_heatmap(a, b));
        } catch (const std::exception& error) {
            std::cerr << "phonglab compare: " << error.what() << "\n";
            return kExitBadInput;
        }
        std::cout << "heat map: " << *options.heatmap << "\n";
    }
    std::cout << (comparison.matches() ? "match" : comparison.both_empty() ? "empty" : "differ") << "\n";
    return comparison.matches() ? kExitOk : kExitFailure;
}

int scene_command(const SceneOptions& options) {
    try {
        std::cout << scene_to_json(scene_of(options.scene_file));
    } catch (const SceneError& error) {
        std::cerr << error.what() << "\n";
        return kExitBadInput;
    }
    return kExitOk;
}

}  // namespace phonglab::app
