// phonglab render: a scene to a PNG through the GPU, the CPU reference or the exact surface.
#pragma once

#include <optional>
#include <string>

#include "phonglab/app/cli/command_line.h"

namespace phonglab::cli {

// The renderer: parsed from --backend once, here, and a type from then on.
enum class Backend { gl, reference, exact, ray_cast };
const char* backend_name(Backend backend);  // "gl" | "reference" | "exact" | "ray-cast", as --backend spells it

struct RenderOptions {
    std::optional<std::string> scene_file;  // the default scene when empty
    Backend backend = Backend::gl;          // exact: the object only, no overlays
    int width = 800;
    int height = 800;
    std::optional<std::string> output;  // default_output(backend) when empty
    int frames = 0;                     // > 0: also print the median time of that many frames after a warm-up
    std::optional<std::string> context;  // gl: egl | osmesa; empty: PHONGLAB_CONTEXT, else egl
    std::optional<int> samples;          // samples per pixel, over the scene's "samples"
    int subpixel_bits = 4;               // reference: the precision its conformant ties allow for
    std::optional<std::string> term;     // one term alone (term_view.h's names); the colour when empty
};

// Adds `render` to `cli`, with one line per option.
Command add_render_command(CLI::App& top);

int render_command(const RenderOptions& options);

// What render writes without -o: phonglab-gl.png, phonglab-reference.png, phonglab-exact.png, so that
// renders of two backends do not overwrite each other.
std::string default_output(const std::string& backend);

}  // namespace phonglab::cli
