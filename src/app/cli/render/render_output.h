// What render writes and prints: the image with its record of what drew it, its ties files beside it,
// all saved together or none, and the lines that say what was drawn.
#pragma once

#include <string>
#include <vector>

#include "app/cli/render/render_options.h"
#include "phonglab/core/image/image.h"
#include "phonglab/core/image/line_record.h"
#include "phonglab/core/image/match_level.h"
#include "phonglab/core/image/sparse_layer.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab::cli {

inline constexpr int kWarmupFrames = 3;  // --frames: untimed frames before the timed ones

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

// out.png → out.ties.png (out.conformant.png): where the reference's ties, decided the other way, are
// written.
std::string ties_path(const std::string& output, const std::string& kind = "ties");

// The image and its ties files, replacing the old ones together or none. True where a stale ties
// file was removed.
bool save_render(const std::string& output, const Image& image, const Rendered& rendered, int subpixel_bits);

// Why the set was not saved, and that no file of it changed; the exit status.
int report_not_saved(const std::string& output, const std::string& what, bool bad_path);

// What was drawn, with what, and where its ties went.
void print_render_report(const RenderOptions& options, const Scene& scene, const std::string& output,
                         const Rendered& rendered, bool removed_stale, double frame_ms);

}  // namespace phonglab::cli
