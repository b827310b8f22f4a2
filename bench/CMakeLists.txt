# Benchmarks: plain executables, run by hand in release, never registered with ctest.

add_executable(phonglab_mesh_bench mesh_build_bench.cpp)
target_link_libraries(phonglab_mesh_bench PRIVATE phonglab_core)
phonglab_target_defaults(phonglab_mesh_bench)
