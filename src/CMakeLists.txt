# core <- gl <- headless <- viewer <- bench <- phonglab (main and the command rooms), with the
# controller (the viewer's GL-free input handling) on core; the bench's executables beside the
# program, on the bench library. Each library lists its files; no globbing (docs/house.md).

add_library(phonglab_core STATIC
  # model: the egg, the sphere, meshes, lines, orbits, the camera, the lighting equation
  core/model/egg.cpp
  core/model/ray_hit.cpp
  core/model/egg_mesh.cpp
  core/model/sphere.cpp
  core/model/lines.cpp
  core/model/triangle_clusters.cpp
  core/model/mesh_edges.cpp
  core/model/orbit.cpp
  core/model/camera.cpp
  core/model/lighting.cpp
  core/model/surface_step.cpp
  # image: RGBA images, PNG files, comparison, ties, render error
  core/image/atomic_file.cpp
  core/image/image.cpp
  core/image/png_text.cpp
  core/image/image_compare.cpp
  core/image/image_compare_ties.cpp
  core/image/line_check.cpp
  core/image/line_record.cpp
  core/image/sparse_layer.cpp
  core/image/match_level.cpp
  core/image/heatmap.cpp
  core/image/render_error.cpp
  core/image/stb_impl.cpp
  # scene: the scene, its file, its checks, camera clearance, term views
  core/scene/scene.cpp
  core/scene/json_document.cpp
  core/scene/json_pretty.cpp
  core/scene/scene_check.cpp
  core/scene/scene_json.cpp
  core/scene/scene_edit.cpp
  core/scene/camera_clearance.cpp
  core/scene/term_view.cpp
  core/scene/scene_input.cpp
  # raster: the GL-rules rasterizer, clip -> setup -> scan, and the sample patterns
  core/raster/raster_clip.cpp
  core/raster/setup_triangle.cpp
  core/raster/setup_line.cpp
  core/raster/rasterizer.cpp
  core/raster/raster_ties.cpp
  core/raster/sample_pattern.cpp
  # render: the reference and exact renderers, auto tessellation, the pixel inspection
  core/render/frame.cpp
  core/render/line_recorder.cpp
  core/render/framebuffer.cpp
  core/render/reference_renderer.cpp
  core/render/tie_layer.cpp
  core/render/exact_renderer.cpp
  core/render/area_truth.cpp
  core/render/outline_predictor.cpp
  core/render/shading_predictor.cpp
  core/render/auto_tessellation.cpp
  core/render/sample_counts.cpp
  core/render/pixel_inspection.cpp
  core/render/inspection_report.cpp
  core/render/inspection_arrows.cpp
  # sweep: the seeded sweep of scenes and views
  core/sweep/verification_sweep.cpp
  core/sweep/outline_band_check.cpp)
target_include_directories(phonglab_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_include_directories(phonglab_core SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(phonglab_core PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json)
phonglab_target_defaults(phonglab_core)
# stb_image hands memcpy a null buffer for 0 bytes when a PNG's first IDAT chunk is empty (a legal
# PNG; tests/fuzz/compare-corpus/finding-empty-first-idat.png): harmless, but UBSan's nonnull check
# halts on it. That one check is off for stb's code alone; every other check stays on there.
if(PHONGLAB_SANITIZE OR PHONGLAB_FUZZ)
  set_source_files_properties(core/image/stb_impl.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=nonnull-attribute)
endif()

# shaders/ embedded into the binary: one generated header per file, e.g. object_frag_source in shaders/object_frag.h.
set(SHADER_FILES lighting.glsl surface.glsl object.vert object.frag line.vert line.frag text.vert text_copy.frag ray_cast.vert ray_cast.frag)
set(EMBEDDED_DIR ${CMAKE_CURRENT_BINARY_DIR}/embedded)
set(EMBEDDED_HEADERS)
foreach(shader ${SHADER_FILES})
  string(REPLACE "." "_" stem ${shader})
  set(symbol ${stem}_source)
  set(header ${EMBEDDED_DIR}/shaders/${stem}.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/shaders/${shader} -DOUT=${header} -DNAME=${symbol}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake
    DEPENDS ${PROJECT_SOURCE_DIR}/shaders/${shader} ${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake
    COMMENT "Embedding shaders/${shader}"
    VERBATIM)
  list(APPEND EMBEDDED_HEADERS ${header})
endforeach()

add_library(phonglab_gl STATIC gl/renderer.cpp gl/gl_loading.cpp gl/gpu_mesh.cpp gl/object_programs.cpp gl/line_program.cpp
                            gl/overlays.cpp gl/culling.cpp gl/frame_target.cpp gl/annotation_lines.cpp
                            gl/multisample_target.cpp gl/shader_program.cpp gl/text_overlay.cpp gl/grey_ramp.cpp ${EMBEDDED_HEADERS})
target_include_directories(phonglab_gl PRIVATE ${EMBEDDED_DIR})
target_include_directories(phonglab_gl SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(phonglab_gl PUBLIC phonglab_core)
if(NOT EMSCRIPTEN)  # the web build's GL ES comes with emscripten
  target_link_libraries(phonglab_gl PRIVATE glad)
endif()
phonglab_target_defaults(phonglab_gl)

# The viewer's input handling, GL-free so that its tests need no window (src/app/viewer).
add_library(phonglab_controller STATIC app/viewer/controller.cpp app/viewer/pointer_events.cpp app/viewer/coefficient_keys.cpp
                                       app/viewer/help_text.cpp app/viewer/help_layout.cpp app/viewer/light_drag.cpp
                                       app/viewer/scene_saving.cpp app/viewer/drag_frame.cpp app/viewer/scene_mask.cpp
                                       app/viewer/inspection_change.cpp app/viewer/scene_settings.cpp
                                       app/viewer/panel_model.cpp app/viewer/term_scale_bar.cpp)
target_link_libraries(phonglab_controller PUBLIC phonglab_core)
phonglab_target_defaults(phonglab_controller)

# The viewer's frame, its inspector, its session and its GLFW window: what the desktop viewer, the
# page and the bench's viewer frames share (src/app/viewer).
add_library(phonglab_viewer STATIC app/viewer/viewer_frame.cpp app/viewer/viewer_inspect.cpp app/viewer/glfw_window.cpp
                            app/viewer/viewer_session.cpp)
target_link_libraries(phonglab_viewer PUBLIC phonglab_controller phonglab_gl)
if(EMSCRIPTEN)  # emscripten's GLFW (-sUSE_GLFW=3, web/): its header is 3.2's, which names no GLFW_NO_ERROR (3.3: 0)
  target_compile_definitions(phonglab_viewer PRIVATE GLFW_NO_ERROR=0)
else()
  target_sources(phonglab_viewer PRIVATE app/viewer/imgui_panel.cpp)  # the page has controls of its own
  target_link_libraries(phonglab_viewer PRIVATE glfw glad PkgConfig::IMGUI ${CMAKE_DL_LIBS})
endif()
phonglab_target_defaults(phonglab_viewer)

if(EMSCRIPTEN)  # the web build (web/) needs no more: no headless contexts, no command line
  return()
endif()

# Always built: with no context compiled in, creating a HeadlessRenderer throws saying so.
add_library(phonglab_headless STATIC headless/headless_renderer.cpp)
target_link_libraries(phonglab_headless PUBLIC phonglab_gl PRIVATE glad)
if(PHONGLAB_WITH_EGL)
  target_sources(phonglab_headless PRIVATE headless/egl_context.cpp)
  target_link_libraries(phonglab_headless PRIVATE PkgConfig::EGL)
  target_compile_definitions(phonglab_headless PRIVATE PHONGLAB_HAVE_EGL=1)
endif()
if(PHONGLAB_WITH_OSMESA)
  target_sources(phonglab_headless PRIVATE headless/osmesa_context.cpp)
  target_link_libraries(phonglab_headless PRIVATE PkgConfig::OSMesa)
  target_compile_definitions(phonglab_headless PRIVATE PHONGLAB_HAVE_OSMESA=1)
endif()
phonglab_target_defaults(phonglab_headless)

# The bench: `phonglab bench` (its tables, sweeps and samples study, with scripts/plot_bench.gp and
# plot_frontier.gp embedded like the shaders so that it plots from any directory), the comparison
# renderers built from the gl library's pieces, and the mesh build timing.
set(PLOT_SCRIPT_HEADERS)
foreach(plot bench frontier)
  set(header ${EMBEDDED_DIR}/scripts/plot_${plot}_gp.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/scripts/plot_${plot}.gp -DOUT=${header}
            -DNAME=plot_${plot}_gp_source -P ${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake
    DEPENDS ${PROJECT_SOURCE_DIR}/scripts/plot_${plot}.gp ${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake
    COMMENT "Embedding scripts/plot_${plot}.gp"
    VERBATIM)
  list(APPEND PLOT_SCRIPT_HEADERS ${header})
endforeach()
# What every command's room shares (src/app/cli/command_line.cpp): the bench's room is one of them.
add_library(phonglab_command_line STATIC app/cli/command_line.cpp)
target_link_libraries(phonglab_command_line PUBLIC CLI11::CLI11 PRIVATE phonglab_headless)
phonglab_target_defaults(phonglab_command_line)

add_library(phonglab_bench STATIC app/cli/bench/bench_command.cpp app/cli/bench/bench_measure.cpp
                                  app/cli/bench/bench_timing.cpp app/cli/bench/bench_report.cpp
                                  app/cli/bench/bench_samples.cpp app/cli/bench/bench_sweep.cpp
                                  app/cli/bench/ray_cast_bench.cpp
                                  app/cli/bench/comparison_renderer.cpp app/cli/bench/mesh_build_timing.cpp
                                  app/cli/bench/viewer_frames_bench.cpp ${PLOT_SCRIPT_HEADERS})
target_include_directories(phonglab_bench PRIVATE ${EMBEDDED_DIR})
target_link_libraries(phonglab_bench PUBLIC phonglab_headless phonglab_viewer phonglab_command_line)
phonglab_target_defaults(phonglab_bench)

# phonglab: main.cpp above the command rooms (src/app/cli/COMMAND/) and the desktop viewer.
add_executable(phonglab app/main.cpp
                        app/cli/render/render_options.cpp app/cli/render/render_command.cpp
                        app/cli/render/render_output.cpp app/cli/render/render_memory.cpp
                        app/cli/compare/compare_options.cpp app/cli/compare/compare_command.cpp
                        app/cli/inspect/inspect_options.cpp app/cli/inspect/inspect_command.cpp
                        app/cli/verify/verify_options.cpp app/cli/verify/verify_command.cpp app/cli/verify/verify_report.cpp
                        app/cli/scene/scene_command.cpp
                        app/viewer/viewer.cpp)
target_link_libraries(phonglab PRIVATE phonglab_bench glfw nlohmann_json::nlohmann_json)

phonglab_target_defaults(phonglab)

# Benchmarks: plain executables, run by hand in release, never registered with ctest. What they share
# with `phonglab bench` is the phonglab_bench library, below both.
add_executable(phonglab_mesh_bench app/cli/bench/mesh_build_bench.cpp)
target_link_libraries(phonglab_mesh_bench PRIVATE phonglab_bench)
phonglab_target_defaults(phonglab_mesh_bench)

add_executable(phonglab_outline_band_bench app/cli/bench/outline_band_bench.cpp)
target_link_libraries(phonglab_outline_band_bench PRIVATE phonglab_bench)
phonglab_target_defaults(phonglab_outline_band_bench)
