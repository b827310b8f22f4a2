// phonglab's command-line subcommands; each returns the process exit status (0 ok, 1 failure, 2 bad input).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "phonglab/core/image/match_level.h"
#include "phonglab/program/exit_status.h"
#include "phonglab/program/scene_input.h"

namespace phonglab::app {

struct RenderOptions {
    std::optional<std::string> scene_file;  // the default scene when empty
    std::string backend = "gl";             // gl | reference | exact (the object only: no overlays)
    int width = 800;
    int height = 800;
    std::optional<std::string> output;  // default_output(backend) when empty
    int frames = 0;                     // > 0: also print the median time of that many frames after a warm-up
    std::optional<std::string> context;  // gl: egl | osmesa; empty: PHONGLAB_CONTEXT, else egl
    std::optional<int> samples;          // samples per pixel, over the scene's "samples"
    int subpixel_bits = 4;               // reference: the precision its conformant ties allow for
    std::optional<std::string> term;     // one term alone (term_view.h's names); the colour when empty
};
int render_command(const RenderOptions& options);

// What render writes without -o: phonglab-gl.png, phonglab-reference.png, phonglab-exact.png, so that
// renders of two backends do not overwrite each other.
std::string default_output(const std::string& backend);

struct CompareOptions {
    std::string a, b;
    std::optional<std::string> heatmap;
    std::optional<std::string> ties;  // B's depth ties decided the other way (render --backend reference)
    std::optional<MatchLevel> level;  // --level; empty: from the images' records (match_level.h)
};
int compare_command(const CompareOptions& options);

struct SceneOptions {
    std::optional<std::string>
        scene_file;              // printed with every default filled in; the default scene when empty
    bool default_scene = false;  // --default: the default scene (the same as no --scene)
};
int scene_command(const SceneOptions& options);

// "WxH" → width, height in [1, 16384]; nullopt for anything else.
std::optional<std::pair<int, int>> parse_size(const std::string& text);

}  // namespace phonglab::app
