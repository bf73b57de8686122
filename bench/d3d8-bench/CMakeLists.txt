# d3d8-bench: the scenes of SCENES.md rendered through the public API, one
# JSON line per scene (usage at the top of main.cpp). The scenes are a library
# of their own, which the thread-determinism test (tests/image) renders too;
# tests/CMakeLists.txt may add this folder first, so it is added once.
if(TARGET d3d8bench_scenes)
  return()
endif()
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(d3d8bench_scenes STATIC ${sources})
target_include_directories(d3d8bench_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(d3d8bench_scenes PUBLIC d3d8 d3dx8 d3d8cpu_png PRIVATE d3d8cpu_flags)
add_executable(d3d8-bench main.cpp)
target_link_libraries(d3d8-bench PRIVATE d3d8bench_scenes d3d8cpu_flags)
set_target_properties(d3d8-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench/d3d8-bench)
