#include "commands.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <new>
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
#include "phonglab/core/raster/sample_pattern.h"
#include "phonglab/core/scene/scene_json.h"
#include "phonglab/core/scene/term_view.h"
#include "phonglab/headless/headless_renderer.h"
#include "phonglab/program/timing.h"
#include "render_memory.h"

namespace phonglab::app {
namespace {

constexpr int kWarmupFrames = 3;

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
// `gl_context`: the gl backend's GL renderer and how its context was made. The layers are kept as
// their differences from the image (sparse_layer.h).
struct Rendered {
    Image image;
    SparseLayer ties;                     // reference: each exact-level tie decided the other way
    std::vector<SparseLayer> conformant;  // reference: the conformant level's other outcomes, a layer each
    std::vector<LineRecord> lines;        // reference: the conformant level's lines, as its ties file records them
    std::string gl_context;  // gl: the GL renderer and how its context was made
    DrawnBy drawn_by;
};

Image render_with_backend(const RenderOptions& options, const Scene& scene, double& frame_ms, Rendered& out) {
    std::string& gl_context = out.gl_context;
    out.drawn_by = {options.backend, scene.samples, 0, ""};
    const int w = options.width, h = options.height;
    if (options.backend == "reference") {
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

// The image with its record of what drew it (match_level.h), its ties and its conformant ties, all
// replacing the old ones together or none (atomic_file.h's AtomicFileSet): a ties file without its
// image, or beside another image, would vouch for nothing. The stale ties of the old image go with
// it. True where a stale ties file was removed.
bool save_render(const std::string& output, const Image& image, const Rendered& rendered, int subpixel_bits) {
    const std::string ties_file = ties_path(output), conformant_file = ties_path(output, "conformant");
    AtomicFileSet files;
    files.stage(output, add_png_text(encode_png(image), kDrawnByKeyword, encode_drawn_by(rendered.drawn_by)));
    if (!rendered.ties.entries.empty()) files.stage(ties_file, encode_ties_png(image, rendered.ties));
    else files.remove_on_commit(ties_file);
    if (count_marked(rendered.conformant) > 0)
        files.stage(conformant_file,  // its lines in a chunk of their own (line_record.h)
                    with_line_records(encode_sparse_conformant_ties_png(image, rendered.conformant, subpixel_bits),
                                      image, rendered.lines));
    else files.remove_on_commit(conformant_file);
    std::vector<std::filesystem::path> removed = files.commit();
    return std::find(removed.begin(), removed.end(), std::filesystem::path(ties_file)) != removed.end();
}

// Why the set was not saved, and that no file of it changed; a path that cannot be written is the
// user's (exit 2), a resource that ran out or an image that cannot be encoded is not (exit 1).
int report_not_saved(const std::string& output, const std::string& what, bool bad_path) {
    std::cerr << "phonglab render: not saved: " << what << "\n"
              << "phonglab render: nothing written: " << output << ", " << ties_path(output) << " and "
              << ties_path(output, "conformant") << " are as they were\n";
    return bad_path ? kExitBadInput : kExitFailure;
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
    const SparseLayer& ties = rendered.ties;
    const std::string& gl_context = rendered.gl_context;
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
    const std::string ties_file = ties_path(output), conformant_file = ties_path(output, "conformant");
    const std::size_t tie_count = ties.entries.size(), conformant_count = count_marked(rendered.conformant);
    const bool has_ties = tie_count > 0, has_conformant = conformant_count > 0;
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
        std::cout << "depth ties and line ties (GL may draw either): " << tie_count
                  << " pixels, their other outcome in " << ties_file << "; phonglab compare GPU.png "
                  << output << " --ties " << ties_file << "\n";
    else if (removed_stale)
        std::cout << "no ties: removed " << ties_file << ", the previous image's\n";
    if (has_conformant)
        std::cout << "conformant ties (any GL with at least " << options.subpixel_bits
                  << " subpixel bits may draw either): "
                  << conformant_count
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
