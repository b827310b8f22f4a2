# Benchmarks: plain executables, run by hand in release, never registered with ctest. What they share
# with `phonglab bench` is the phonglab_bench library (src/bench), below both.

add_executable(phonglab_mesh_bench mesh_build_bench.cpp)
target_link_libraries(phonglab_mesh_bench PRIVATE phonglab_bench)
phonglab_target_defaults(phonglab_mesh_bench)

add_executable(phonglab_outline_band_bench outline_band_bench.cpp)
target_link_libraries(phonglab_outline_band_bench PRIVATE phonglab_bench)
phonglab_target_defaults(phonglab_outline_band_bench)
