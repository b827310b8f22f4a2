// The ray-cast object against the mesh it replaces: the default scene's object at the auto N, per
// fragment and on the surface, beside the ray-cast, each frame timed in turns at 512², 800² and 1024²,
// with the GPU memory each holds for the object and its error against the exact image.
#include "app/cli/bench/bench_study.h"

#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/render/frame.h"
#include "printf_text.h"

namespace phonglab::bench {

std::string report_ray_cast(Renderers gpu, const Scene& base, const Plan& plan, Progress& progress) {
    std::string text =
        "\nthe ray-cast object (no mesh) against the auto mesh, the scene's object alone (frames timed in turns; "
        "errors against the exact image)\n";
    text += printf_text("%-10s %6s %13s %13s %13s %9s %9s %12s  %s\n", "size", "auto N", "per fragment",
                        "on the surface", "ray-cast", "ray/frag", "ray/surf", "mesh buffer",
                        "(the ray-cast's: none) | errors: mean/255, sil max px");
    for (int size : {512, 800, 1024}) {
        progress.show("ray-cast against the mesh at " + std::to_string(size));
        Scene fragment = study_scene(base, {size, base.lighting.model.model, ShadingRate::fragment}, kAutoTessellation);
        fragment.object = resolved_object(fragment, size, size);
        Scene surface = fragment;
        surface.lighting.shading = ShadingRate::surface;
        std::vector<double> ms = frame_ms_in_turns(
            gpu, {{fragment, {}, size}, {surface, {}, size}, {fragment, {.ray_cast = true}, size}}, plan);
        Image exact = render_exact(fragment, size, size);
        OutlineDistance outline = exact_outline_distance(fragment, size, size);
        RenderError mesh_error = render_error(gpu.phonglab.render(fragment, size, size), exact, outline);
        RenderError surface_error = render_error(gpu.phonglab.render(surface, size, size), exact, outline);
        gpu.phonglab.renderer().set_object_drawing(gl::ObjectDrawing::ray_cast);
        RenderError cast_error = render_error(gpu.phonglab.render(fragment, size, size), exact, outline);
        gpu.phonglab.renderer().set_object_drawing(gl::ObjectDrawing::mesh);
        std::size_t mesh_bytes = build_object_mesh(fragment.object).bytes();
        text += printf_text(
            "%4dx%-5d %6d %10.2f ms %10.2f ms %10.2f ms %8.2fx %8.2fx %9.0f KB  | frag %.3f %.3f, surf %.3f %.3f, "
            "ray %.3f %.3f\n",
            size, size, fragment.object.tessellation, ms[0], ms[1], ms[2], ms[2] / ms[0], ms[2] / ms[1],
            static_cast<double>(mesh_bytes) / 1024.0, mesh_error.mean, mesh_error.silhouette_max.value_or(-1.0),
            surface_error.mean, surface_error.silhouette_max.value_or(-1.0), cast_error.mean,
            cast_error.silhouette_max.value_or(-1.0));
    }
    return text;
}

}  // namespace phonglab::bench
