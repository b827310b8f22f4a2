# Benchmarks: plain executables, run by hand in release, never registered with ctest; and the mesh
# build timing that `phonglab bench` shares with them.

add_library(phonglab_mesh_timing STATIC mesh_build_timing.cpp)
target_include_directories(phonglab_mesh_timing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phonglab_mesh_timing PUBLIC phonglab_core)
phonglab_target_defaults(phonglab_mesh_timing)

add_executable(phonglab_mesh_bench mesh_build_bench.cpp)
target_link_libraries(phonglab_mesh_bench PRIVATE phonglab_mesh_timing)
phonglab_target_defaults(phonglab_mesh_bench)
