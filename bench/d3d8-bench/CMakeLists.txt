# d3d8-bench: the scenes of SCENES.md rendered through the public API, one
# JSON line per scene (options: the usage comment atop main.cpp).
include(${CMAKE_CURRENT_SOURCE_DIR}/scenes.cmake)
add_executable(d3d8-bench main.cpp)
target_link_libraries(d3d8-bench PRIVATE d3d8bench_scenes d3d8cpu_flags)
