// The ray-cast object against the mesh it replaces: the default scene's object at the auto N, per
// fragment and on the surface, beside the ray-cast, each frame timed in turns at 512², 800² and 1024²,
// with the GPU memory each holds for the object and its error against the exact image.
#include "app/cli/bench/bench_study.h"

#include <algorithm>

#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/render/frame.h"
#include "phonglab/core/sweep/verification_sweep.h"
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

// The same three drawings in the sweep's views where the auto N per fragment is highest, at one
// sample per pixel: where a mesh costs most, what the ray-cast saves.
std::string report_highest_n_views(Renderers gpu, const Plan& plan, bool quick, Progress& progress) {
    const int count = quick ? 40 : 200, max_side = quick ? 256 : 1024;
    std::vector<std::pair<int, SweepCase>> views;  // auto N, the view
    for (int k = 0; k < count; ++k) {
        SweepCase c = sweep_case(1, k, max_side);
        c.scene.samples = 1;
        c.scene.lighting.shading = ShadingRate::fragment;
        if (c.scene.object.shape != Shape::egg) continue;
        views.push_back({resolved_object(c.scene, c.width, c.height).tessellation, c});
    }
    std::sort(views.begin(), views.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    views.resize(std::min<std::size_t>(views.size(), 3));
    std::string text = printf_text(
        "\nthe sweep's views (seed 1, %d of them up to %d) where the auto N per fragment is highest, one sample "
        "per pixel (frames in turns; errors against the exact image: mean/255, sil max px)\n",
        count, max_side);
    for (auto& [n, c] : views) {
        progress.show("ray-cast in a view of N = " + std::to_string(n));
        Scene fragment = c.scene;
        fragment.object = resolved_object(fragment, c.width, c.height);
        Scene surface = fragment;
        surface.lighting.shading = ShadingRate::surface;
        std::vector<double> ms = frame_ms_in_turns(gpu,
                                                   {{fragment, {}, c.width, c.height},
                                                    {surface, {}, c.width, c.height},
                                                    {fragment, {.ray_cast = true}, c.width, c.height}},
                                                   plan);
        Image exact = render_exact(fragment, c.width, c.height);
        OutlineDistance outline = exact_outline_distance(fragment, c.width, c.height);
        auto error_of = [&](const Scene& scene, gl::ObjectDrawing drawing) {
            gpu.phonglab.renderer().set_object_drawing(drawing);
            RenderError e = render_error(gpu.phonglab.render(scene, c.width, c.height), exact, outline);
            gpu.phonglab.renderer().set_object_drawing(gl::ObjectDrawing::mesh);
            return printf_text("%.3f %.3f", e.mean, e.silhouette_max.value_or(-1.0));
        };
        text += printf_text("  %s\n    N = %d (%.0f KB of mesh): per fragment %.2f ms (%s), on the surface %.2f ms "
                            "(%s), ray-cast %.2f ms (%s): %.2fx per fragment's frame\n",
                            describe_case(c).c_str(), n, build_object_mesh(fragment.object).bytes() / 1024.0, ms[0],
                            error_of(fragment, gl::ObjectDrawing::mesh).c_str(), ms[1],
                            error_of(surface, gl::ObjectDrawing::mesh).c_str(), ms[2],
                            error_of(fragment, gl::ObjectDrawing::ray_cast).c_str(), ms[2] / ms[0]);
    }
    return text;
}

}  // namespace phonglab::bench
