// What the bench measures: each setting's rows against the exact image, the parts of a frame, the
// frame through each headless context, and the mesh build against memset.
#include "app/cli/bench/bench_study.h"

#include <algorithm>
#include <cstdio>

#include "phonglab/app/cli/bench/mesh_build_timing.h"
#include "phonglab/app/cli/bench/timing.h"
#include "phonglab/core/render/auto_tessellation.h"
#include "phonglab/core/render/exact_renderer.h"
#include "phonglab/core/render/reference_renderer.h"
#include "printf_text.h"

namespace phonglab::bench {

const char* model_name(LightingModel model) {
    return model == LightingModel::phong ? "phong" : "fixed-function";
}

std::string setting_name(const Setting& s) {
    return std::to_string(s.size) + "x" + std::to_string(s.size) + " " + model_name(s.model) + " " +
           shading_rate_phrase(s.rate);
}

// The object alone: overlays are no part of the exact image, so they are neither drawn nor timed.
Scene study_scene(const Scene& base, const Setting& setting, int n) {
    Scene scene = base;
    scene.overlays.normals = false;
    scene.overlays.light_markers = false;
    scene.lighting.model.model = setting.model;
    scene.lighting.shading = setting.rate;
    scene.object.tessellation = n;
    return scene;
}

Row measure(HeadlessRenderer& gpu, const Scene& scene, const Setting& setting, const Image& exact,
            const Plan& plan) {
    Row row;
    row.setting = setting;
    row.n = scene.object.tessellation;
    row.build_ms = median_ms(plan.build_runs, [&] {
        Mesh mesh = build_object_mesh(scene.object);
        escape(mesh.vertices.data());
    });
    Mesh mesh = build_object_mesh(scene.object);
    row.triangles = mesh.triangle_count();
    row.error = render_error(gpu.render(scene, setting.size, setting.size), exact,  // this frame uploads
                             exact_outline_distance(scene, setting.size, setting.size));
    row.gpu_ms = gpu_frame_ms(gpu, scene, setting.size, setting.size, plan);
    row.reference_ms =
        time_ms([&] { escape(render_reference(scene, mesh, setting.size, setting.size).image.rgba.data()); });
    return row;
}

// The ray-cast object against the same exact image: no mesh to build, no CPU reference (the exact
// image is its truth).
Row measure_ray_cast(HeadlessRenderer& gpu, const Scene& scene, const Setting& setting, const Image& exact,
                     const Plan& plan) {
    gl::Renderer& renderer = gpu.renderer();
    renderer.set_object_drawing(gl::ObjectDrawing::ray_cast);
    Row row;
    row.setting = setting;
    row.ray_cast = true;
    row.error = render_error(gpu.render(scene, setting.size, setting.size), exact,
                             exact_outline_distance(scene, setting.size, setting.size));
    row.gpu_ms = gpu_frame_ms(gpu, scene, setting.size, setting.size, plan);
    renderer.set_object_drawing(gl::ObjectDrawing::mesh);
    return row;
}

// Every size, model and rate: the exact image, each N of the plan, then the auto N; a row each,
// printed as it is measured; after the surface rate's, the ray-cast's row.
void measure_settings(HeadlessRenderer& gpu, const Scene& base, const Plan& plan, Progress& progress,
                      Measured& measured) {
    for (int size : plan.sizes)
        for (LightingModel model : {LightingModel::phong, LightingModel::fixed_function})
            for (ShadingRate rate : {ShadingRate::fragment, ShadingRate::vertex, ShadingRate::surface}) {
                Setting setting{size, model, rate};
                std::string name = setting_name(setting);
                progress.show(name + ": exact image");
                Image exact;
                double exact_ms =
                    time_ms([&] { exact = render_exact(study_scene(base, setting, 0), size, size); });
                measured.exact_times.push_back({size, exact_ms});
                progress.step();
                print("\n%s (exact image %.0f ms)\n", name.c_str(), exact_ms);
                print_header();
                for (int n : plan.tessellations) {
                    progress.show(name + ": N = " + std::to_string(n));
                    measured.rows.push_back(measure(gpu, study_scene(base, setting, n), setting, exact, plan));
                    measured.rows.back().exact_ms = exact_ms;
                    print_row(measured.rows.back());
                    std::fflush(stdout);
                    progress.step();
                }
                progress.show(name + ": auto");
                Scene automatic = study_scene(base, setting, kAutoTessellation);
                automatic.object = resolved_object(automatic, size, size);
                measured.rows.push_back(measure(gpu, automatic, setting, exact, plan));
                measured.rows.back().is_auto = true;
                measured.rows.back().exact_ms = exact_ms;
                measured.auto_rows.push_back(measured.rows.back());
                print_row(measured.rows.back());
                progress.step();
                if (rate != ShadingRate::surface) continue;
                progress.show(name + ": ray-cast");
                measured.rows.push_back(measure_ray_cast(gpu, study_scene(base, setting, 0), setting, exact, plan));
                measured.rows.back().exact_ms = exact_ms;
                print_row(measured.rows.back());
                progress.step();
            }
}

std::vector<FramePart> frame_parts() {
    const DrawOptions plain = DrawOptions::plain();
    DrawOptions plain_flat = plain;
    plain_flat.flat_colour = true;
    return {
        {"phonglab's frame", {}},
        {"  - cluster culling (GL's back-face test alone)", {.cull_clusters = false}},
        {"  + back faces drawn (no culling)", {.cull_back_faces = false}},
        {"  + one program for every scene", {.one_program = true}},
        {"  + unindexed (one buffer of corners)", {.indexed = false}},
        {"  + the mesh uploaded every frame", {.upload_every_frame = true}},
        {"the plain renderer (all three of: no culling, one program, unindexed)", plain},
        {"phonglab's frame, flat colour", {.flat_colour = true}},
        {"the plain renderer, flat colour", plain_flat},
    };
}

FrameParts measure_frame_parts(Renderers gpu, const Scene& base, const Plan& plan, Progress& progress) {
    FrameParts result{{64, 256}, {}};
    for (int n : result.tessellations) {
        progress.show("frame parts at N = " + std::to_string(n));
        Scene scene = base;
        scene.object.tessellation = n;
        std::vector<Variant> variants;
        for (const FramePart& part : frame_parts()) variants.push_back({scene, part.options, kFramePartsSize});
        result.ms.push_back(frame_ms_in_turns(gpu, variants, plan));
        progress.step();
    }
    return result;
}

// The default scene's frame through each headless context this build has, in three rounds (one
// context at a time: each loads GL for itself), so that both see the same drift of the machine's load.
std::string report_contexts(const Scene& base, const Plan& plan, Progress& progress) {
    std::vector<HeadlessContext> built;
    for (HeadlessContext context : {HeadlessContext::egl, HeadlessContext::osmesa})
        if (context_built(context)) built.push_back(context);
    std::vector<std::vector<double>> rounds(built.size());
    std::vector<std::string> renderers(built.size());
    progress.show("the frame through each headless context");
    for (int round = 0; round < 3; ++round)
        for (std::size_t c = 0; c < built.size(); ++c) {
            HeadlessRenderer gpu(built[c]);
            renderers[c] = gpu.gl_renderer() + ", " + gpu.platform();
            rounds[c].push_back(gpu_frame_ms(gpu, base, kFramePartsSize, kFramePartsSize, plan));
        }
    progress.step();
    std::string report;
    for (std::size_t c = 0; c < built.size(); ++c) {
        std::sort(rounds[c].begin(), rounds[c].end());
        char line[400];
        std::snprintf(line, sizeof line, "  frame through %s, the default scene at %dx%d: %.2f ms (median of 3 rounds; %s)\n",
                      context_name(built[c]).c_str(), kFramePartsSize, kFramePartsSize, rounds[c][1],
                      renderers[c].c_str());
        report += line;
    }
    return report;
}

// The build at N = 1024 against a memset of its bytes (mesh_build_timing.h), on fresh pages
// and on reused memory.
std::string report_mesh_build(const Plan& plan, Progress& progress) {
    constexpr int kN = 1024;
    progress.show("mesh build N = 1024 against memset");
    const int runs = 3 * plan.build_runs;
    MeshBuildTiming fresh = time_mesh_build(kN, Memory::fresh, runs);
    MeshBuildTiming reused = time_mesh_build(kN, Memory::reused, runs);
    progress.step();
    char line[400];
    std::snprintf(
        line, sizeof line,
        "  mesh build, N = %d (%zu bytes): fresh memory %.1f ms vs memset %.1f ms = %.2fx; reused memory "
        "%.2f ms vs %.2f ms = %.2fx [target <= 2x: %s]\n",
        kN, fresh.bytes, fresh.build_ms, fresh.memset_ms, fresh.build_ms / fresh.memset_ms, reused.build_ms,
        reused.memset_ms, reused.build_ms / reused.memset_ms,
        verdict(fresh.build_ms <= 2.0 * fresh.memset_ms && reused.build_ms <= 2.0 * reused.memset_ms));
    return line;
}

}  // namespace phonglab::bench
