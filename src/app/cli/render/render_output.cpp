#include "app/cli/render/render_output.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "phonglab/core/exit_status.h"
#include "phonglab/core/image/atomic_file.h"
#include "phonglab/core/image/image_compare_ties.h"
#include "phonglab/core/image/png_text.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/scene/camera_clearance.h"
#include "phonglab/core/scene/term_view.h"

namespace phonglab::cli {

// out.png → out.ties.png (out.conformant.png): where the reference's ties, decided the other way, are
// written.
std::string ties_path(const std::string& output, const std::string& kind) {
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

void print_render_report(const RenderOptions& options, const Scene& scene, const std::string& output,
                         const Rendered& rendered, bool removed_stale, double frame_ms) {
    const std::string& gl_context = rendered.gl_context;
    const std::string ties_file = ties_path(output), conformant_file = ties_path(output, "conformant");
    const std::size_t tie_count = rendered.ties.entries.size(), conformant_count = count_marked(rendered.conformant);
    const bool has_ties = tie_count > 0, has_conformant = conformant_count > 0;
    std::cout << "rendered " << options.scene_file.value_or("the default scene") << " with the "
              << backend_name(options.backend) << " backend at " << options.width << "x" << options.height << " to "
              << output << "\n";
    if (!gl_context.empty()) std::cout << "GL renderer: " << gl_context << "\n";
    if (options.term) std::cout << "term view: " << term_description(scene) << "\n";
    if (scene.object.shape == Shape::egg && options.backend != Backend::exact && options.backend != Backend::ray_cast)
        std::cout << "egg tessellation: N = "
                  << resolved_object(scene, options.width, options.height).tessellation
                  << (scene.object.tessellation == kAutoTessellation ? " (auto)" : "") << "\n";
    if (scene.object.shape == Shape::egg && scene.object.tessellation == kAutoTessellation &&
        !estimate_tessellation(scene, options.width, options.height).target_met)
        std::cout << "auto tessellation: even N = " << kMaxTessellation
                  << " is predicted to miss the error target in this view\n";
    if (std::string why = near_plane_warning(scene, options.width, options.height); !why.empty())
        std::cout << why << "\n";
    if (options.backend == Backend::exact && scene.samples > 1)
        std::cout << "area-sampled: " << scene.samples << " jittered rays per pixel, averaged\n";
    if (options.backend == Backend::exact && (scene.overlays.light_markers || scene.overlays.normals))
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
}

}  // namespace phonglab::cli
