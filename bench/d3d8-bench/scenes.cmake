# The scenes of SCENES.md as a library of their own (every .cpp here but the
# runner's main.cpp): d3d8-bench times them, and the test suite renders them
# too (the reference device against the fast paths). Included from this
# folder's CMakeLists.txt and from tests/; the first inclusion defines it.
if(NOT TARGET d3d8bench_scenes)
  file(GLOB d3d8bench_scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cpp)
  list(REMOVE_ITEM d3d8bench_scene_sources ${CMAKE_CURRENT_LIST_DIR}/main.cpp)
  add_library(d3d8bench_scenes STATIC ${d3d8bench_scene_sources})
  target_include_directories(d3d8bench_scenes PUBLIC ${CMAKE_CURRENT_LIST_DIR})
  target_link_libraries(d3d8bench_scenes PUBLIC d3d8 d3dx8 d3d8cpu_png PRIVATE d3d8cpu_flags)
endif()
