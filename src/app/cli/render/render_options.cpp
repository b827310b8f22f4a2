// render's options: one line each, as --help lists them; --backend and --size parsed here, once.
#include "app/cli/render/render_options.h"

#include <iostream>
#include <memory>

#include "phonglab/core/exit_status.h"

namespace phonglab::cli {

const char* backend_name(Backend backend) {
    switch (backend) {
        case Backend::gl: return "gl";
        case Backend::reference: return "reference";
        case Backend::exact: return "exact";
        case Backend::ray_cast: return "ray-cast";
    }
    return "gl";
}

std::string default_output(const std::string& backend) {
    return "phonglab-" + backend + ".png";
}

Command add_render_command(CLI::App& top) {
    struct Parsed {
        RenderOptions options;
        std::string backend = "gl";
        std::string size = "800x800";
    };
    auto parsed = std::make_shared<Parsed>();
    RenderOptions& render = parsed->options;
    CLI::App* render_cli = top.add_subcommand("render", "render a scene to a PNG file without a window");
    render_cli->add_option("--scene", render.scene_file, "scene file (JSON)")
        ->default_str("the default scene");
    render_cli
        ->add_option("--backend", parsed->backend,
                     "gl (GL shaders, headless), reference (CPU rasterizer), exact (ray-cast analytic "
                     "surface, object only), ray-cast (gl with the object ray-cast on the GPU, no mesh)")
        ->check(CLI::IsMember({"gl", "reference", "exact", "ray-cast"}));
    render_cli->add_option("--context", render.context, "the gl backend's headless context: egl or osmesa")
        ->check(CLI::IsMember({"egl", "osmesa"}))
        ->default_str(default_context_text());
    render_cli->add_option("--size", parsed->size, "WxH, each in [1, 16384]");
    render_cli->add_option("-o,--output", render.output, "the PNG to write; alpha is coverage")
        ->default_str(default_output("BACKEND"));
    render_cli
        ->add_option("--samples", render.samples,
                     "samples per pixel, over the scene's: gl multisamples, exact averages rays")
        ->check(CLI::Range(1, 256))
        ->default_str("the scene's, 1 by default");
    render_cli
        ->add_option("--term", render.term,
                     "draw one term alone, scaled to be seen (the scale is printed): ambient, diffuse, "
                     "specular, attenuation, n-dot-l")
        ->check(CLI::IsMember({"ambient", "diffuse", "specular", "attenuation", "n-dot-l"}))
        ->default_str("none: the colour");
    render_cli
        ->add_option("--frames", render.frames,
                     "also print the median time of K frames after a warm-up (0: none)")
        ->check(CLI::Range(0, 100000));
    render_cli
        ->add_option("--subpixel-bits", render.subpixel_bits,
                     "reference: the GL_SUBPIXEL_BITS its conformant ties (OUT.conformant.png) allow for")
        ->check(CLI::Range(4, 16))
        ->default_str("4, the least GL allows");
    return {render_cli, [parsed] {
                auto size = parse_size(parsed->size);
                if (!size) {
                    std::cerr << "phonglab render: --size " << parsed->size << ": expected WxH, each in [1, 16384]\n";
                    return kExitBadInput;
                }
                RenderOptions options = parsed->options;
                std::tie(options.width, options.height) = *size;
                options.backend = parsed->backend == "reference" ? Backend::reference
                                  : parsed->backend == "exact"   ? Backend::exact
                                  : parsed->backend == "ray-cast" ? Backend::ray_cast
                                                                 : Backend::gl;
                return render_command(options);
            }};
}

}  // namespace phonglab::cli
