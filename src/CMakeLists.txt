# The layers of libd3d8, bottom to top (dependencies point one way: a layer
# uses only the layers listed before it). Each folder declares an object
# library with d3d8cpu_layer(); this file gathers them into
#   d3d8               the public library (libd3d8.so): only the SDK's entry
#                      points and IIDs are exported;
#   d3d8cpu_internal   a static library of the same objects, for unit tests
#                      that reach below the public API.
find_package(Threads REQUIRED)

add_subdirectory(format)
add_subdirectory(core)
add_subdirectory(shader)
add_subdirectory(pipeline)
add_subdirectory(present)
add_subdirectory(api)

get_property(layers GLOBAL PROPERTY D3D8CPU_LAYERS)
set(layer_objects "")
foreach(layer IN LISTS layers)
  list(APPEND layer_objects $<TARGET_OBJECTS:${layer}>)
endforeach()

add_library(d3d8 ${layer_objects})
add_library(d3d8cpu::d3d8 ALIAS d3d8)
target_include_directories(d3d8 PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(d3d8 PRIVATE d3d8cpu_flags PUBLIC Threads::Threads)
set_target_properties(d3d8 PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME d3d8
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/d3d8.exports.map)
target_link_options(d3d8 PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/d3d8.exports.map")

add_library(d3d8cpu_internal STATIC ${layer_objects})
target_include_directories(d3d8cpu_internal PUBLIC
  ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(d3d8cpu_internal INTERFACE D3D8CPU_STATIC)
target_link_libraries(d3d8cpu_internal PUBLIC d3d8cpu_flags Threads::Threads)

add_subdirectory(d3dx)
