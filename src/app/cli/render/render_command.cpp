// render's work: the scene loaded and checked, drawn by the chosen backend (and timed with --frames),
// then saved and reported (render_output.h).
#include "app/cli/render/render_options.h"

#include <cstdio>
#include <iostream>
#include <new>
#include <stdexcept>
#include <vector>

#include "phonglab/app/cli/bench/timing.h"
#include "app/cli/render/render_memory.h"
#include "app/cli/render/render_output.h"
#include "phonglab/core/exit_status.h"
#include "phonglab/core/image/atomic_file.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/render/reference_renderer.h"
#include "phonglab/core/render/sample_counts.h"
#include "phonglab/core/raster/sample_pattern.h"
#include "phonglab/core/scene/scene_error.h"
#include "phonglab/core/scene/scene_input.h"
#include "phonglab/core/scene/term_view.h"
#include "phonglab/headless/headless_renderer.h"

#include <glm/geometric.hpp>

namespace phonglab::cli {
namespace {

// A sample count the chosen backend cannot draw: bad input, refused before anything is drawn or saved.
class SamplesRefused : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A render that would need more memory than the budget (render_memory.h): exit 1, refused before
// anything is drawn or saved.
class MemoryRefused : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

void check_memory(const RenderOptions& options, const Scene& scene) {
    if (std::string refusal = render_memory_refusal(options.backend, options.width, options.height, scene.samples);
        !refusal.empty())
        throw MemoryRefused(refusal);
}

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

// Why the ray-cast cannot draw this scene, or empty. It shades one ray per pixel: GL multisamples the
// proxy's coverage, so more samples would copy the pixel's one colour into each. And it casts its
// rays in float: beyond gl::kRayCastMaxEyeDistance float's step at the eye moves them off the target.
std::string ray_cast_refusal(const RenderOptions& options, const Scene& scene) {
    const std::string file = options.scene_file.value_or("the default scene");
    if (scene.samples > 1)
        return (options.samples ? "--samples " : file + ": /samples: ") + std::to_string(scene.samples) +
               ": the ray-cast shades one ray per pixel; 1 sample only (the gl backend multisamples the mesh)";
    double distance = glm::length(scene.camera.eye);  // the object sits at the origin
    if (distance > gl::kRayCastMaxEyeDistance) {
        char text[256];
        std::snprintf(text, sizeof text,
                      "%s: /camera/eye: %.6g from the object: the ray-cast keeps its error target in float "
                      "only to 1e5 (docs/accuracy.md); the gl backend draws the mesh",
                      file.c_str(), distance);
        return text;
    }
    return {};
}

// The image, and with frames > 0 the median time of that many more frames after kWarmupFrames.
template <class Frame, class Render>
Image render_and_time(const RenderOptions& options, Render render, Frame frame, double& frame_ms) {
    Image image = render();
    if (options.frames > 0) {
        for (int k = 0; k < kWarmupFrames; ++k) frame();
        frame_ms = bench::median_ms(options.frames, frame);
    }
    return image;
}

Image render_with_backend(const RenderOptions& options, const Scene& scene, double& frame_ms, Rendered& out) {
    std::string& gl_context = out.gl_context;
    out.drawn_by = {backend_name(options.backend), scene.samples, 0, ""};
    const int w = options.width, h = options.height;
    if (options.backend == Backend::reference) {
        check_samples(options, scene, reference_sample_counts(), "the reference has sample positions for");
        check_memory(options, scene);
        SparseReferenceRender reference;
        render_and_time(
            options,
            [&] {
                reference = render_reference_sparse(scene, w, h, std::nullopt);
                return Image{};
            },
            [&] { render_reference_sparse(scene, w, h, std::nullopt); }, frame_ms);
        out.ties = std::move(reference.alternatives.front());
        // The conformant render's image is the exact one's; its layers are bound to that one all the same.
        SparseReferenceRender conformant = render_reference_sparse(scene, w, h, Conformance{options.subpixel_bits});
        for (const SparseLayer& layer : conformant.alternatives)
            out.conformant.push_back(rebased(layer, conformant.image, reference.image));
        out.lines = std::move(conformant.lines);
        return std::move(reference.image);
    }
    check_memory(options, scene);
    if (options.backend == Backend::exact)
        return render_and_time(
            options, [&] { return render_exact(scene, w, h); }, [&] { render_exact(scene, w, h); }, frame_ms);
    HeadlessRenderer renderer(options.context ? *parse_context(*options.context)
                                              : context_from_environment());
    gl_context = renderer.gl_renderer() + " (" + renderer.gl_version() + "), " + renderer.platform();
    if (options.backend == Backend::ray_cast) renderer.renderer().set_object_drawing(gl::ObjectDrawing::ray_cast);
    check_samples(options, scene, renderer.offered_sample_counts(), "this GL context offers");
    out.drawn_by.subpixel_bits = renderer.subpixel_bits();
    out.drawn_by.renderer = renderer.gl_renderer();
    return render_and_time(
        options, [&] { return renderer.render(scene, w, h); }, [&] { renderer.draw(scene, w, h); }, frame_ms);
}

}  // namespace

int render_command(const RenderOptions& options) {
    const std::string output = options.output.value_or(default_output(backend_name(options.backend)));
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
    if (options.backend == Backend::exact && !offers_samples(exact_sample_counts(), scene.samples)) {
        std::cerr << "phonglab render: "
                  << (options.samples ? "--samples "
                                      : options.scene_file.value_or("the scene") + ": /samples: ")
                  << scene.samples << ": " << kExactSamplesRule << "\n";
        return kExitBadInput;
    }
    if (options.backend == Backend::ray_cast)
        if (std::string refusal = ray_cast_refusal(options, scene); !refusal.empty()) {
            std::cerr << "phonglab render: " << refusal << "\n";
            return kExitBadInput;
        }
    double frame_ms = 0.0;
    Rendered rendered;
    Image image;
    try {
        image = render_with_backend(options, scene, frame_ms, rendered);
    } catch (const SamplesRefused& error) {
        std::cerr << "phonglab render: " << error.what() << "\n";
        return kExitBadInput;
    } catch (const MemoryRefused& error) {
        std::cerr << "phonglab render: " << error.what() << "\n";
        return kExitFailure;
    } catch (const std::bad_alloc&) {
        std::cerr << "phonglab render: out of memory drawing " << options.width << "x" << options.height
                  << " (docs/memory.md says what each backend needs)\n";
        return kExitFailure;
    } catch (const std::exception& error) {
        std::cerr << "phonglab render: " << error.what() << "\n";
        return kExitFailure;
    }
    bool removed_stale = false;
    try {
        removed_stale = save_render(output, image, rendered, options.subpixel_bits);
    } catch (const FileError& error) {
        return report_not_saved(output, error.what(), !resource_ran_out(error.error));
    } catch (const std::bad_alloc&) {
        return report_not_saved(output, "out of memory encoding the PNGs (docs/memory.md)", false);
    } catch (const std::exception& error) {
        return report_not_saved(output, error.what(), false);
    }
    print_render_report(options, scene, output, rendered, removed_stale, frame_ms);
    return kExitOk;
}

}  // namespace phonglab::cli
