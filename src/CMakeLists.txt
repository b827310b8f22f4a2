# core <- gl <- headless <- bench <- app; bench/'s executables beside the app, on the bench library.
# Each library lists its files; no globbing.

add_library(phonglab_core STATIC
  core/egg.cpp
  core/egg_mesh.cpp
  core/triangle_clusters.cpp
  core/sphere.cpp
  core/lines.cpp
  core/orbit.cpp
  core/camera.cpp
  core/frame.cpp
  core/lighting.cpp
  core/pixel_inspection.cpp
  core/inspection_arrows.cpp
  core/term_view.cpp
  core/scene.cpp
  core/scene_json.cpp
  core/scene_check.cpp
  core/json_document.cpp
  core/json_pretty.cpp
  core/scene_edit.cpp
  core/atomic_file.cpp
  core/image.cpp
  core/image_compare.cpp
  core/image_compare_ties.cpp
  core/png_text.cpp
  core/match_level.cpp
  core/heatmap.cpp
  core/rasterizer.cpp
  core/sample_pattern.cpp
  core/reference_renderer.cpp
  core/mesh_edges.cpp
  core/exact_renderer.cpp
  core/render_error.cpp
  core/area_truth.cpp
  core/outline_band_check.cpp
  core/auto_tessellation.cpp
  core/camera_clearance.cpp
  core/verification_sweep.cpp
  core/stb_impl.cpp)
target_include_directories(phonglab_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_include_directories(phonglab_core SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(phonglab_core PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json)
phonglab_target_defaults(phonglab_core)

# shaders/ embedded into the binary: one generated header per file, e.g. object_frag_source in shaders/object_frag.h.
set(SHADER_FILES lighting.glsl object.vert object.frag line.vert line.frag text.vert text.frag text_copy.frag)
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

add_library(phonglab_gl STATIC gl/renderer.cpp gl/draw_pieces.cpp gl/annotation_lines.cpp gl/multisample_target.cpp gl/shader_program.cpp
                            gl/text_overlay.cpp ${EMBEDDED_HEADERS})
target_include_directories(phonglab_gl PRIVATE ${EMBEDDED_DIR})
target_include_directories(phonglab_gl SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(phonglab_gl PUBLIC phonglab_core)
if(NOT EMSCRIPTEN)  # the web build's GL ES comes with emscripten
  target_link_libraries(phonglab_gl PRIVATE glad)
endif()
phonglab_target_defaults(phonglab_gl)

# The viewer's input handling, GL-free so that its tests need no window.
add_library(phonglab_controller STATIC app/controller.cpp app/coefficient_keys.cpp app/help_text.cpp app/help_layout.cpp app/light_drag.cpp app/scene_saving.cpp
                                       app/drag_frame.cpp app/scene_mask.cpp)
target_link_libraries(phonglab_controller PUBLIC phonglab_core)
phonglab_target_defaults(phonglab_controller)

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

# What `phonglab bench` and bench/'s executables share: the comparison renderers, built from the gl
# library's pieces, and the mesh build timing.
add_library(phonglab_bench STATIC bench/comparison_renderer.cpp bench/mesh_build_timing.cpp)
target_link_libraries(phonglab_bench PUBLIC phonglab_headless)
phonglab_target_defaults(phonglab_bench)

add_executable(phonglab app/main.cpp app/command_line.cpp app/commands.cpp app/compare_command.cpp app/inspect_command.cpp
                        app/inspect_report.cpp app/verify.cpp app/viewer.cpp app/viewer_frame.cpp app/viewer_inspect.cpp
                        app/glfw_window.cpp)
target_link_libraries(phonglab PRIVATE phonglab_controller phonglab_bench glfw CLI11::CLI11 nlohmann_json::nlohmann_json)

# `phonglab bench`, with scripts/plot_bench.gp and plot_frontier.gp embedded like the shaders so that it
# plots from any directory.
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
target_sources(phonglab PRIVATE app/bench.cpp app/bench_samples.cpp app/bench_sweep.cpp app/bench_viewer.cpp ${PLOT_SCRIPT_HEADERS})
target_include_directories(phonglab PRIVATE ${EMBEDDED_DIR})
phonglab_target_defaults(phonglab)
