# libd3dx8: the D3DX8 utility library. It is built on the public Direct3D 8
# API only (it links libd3d8 like any application would).
file(GLOB_RECURSE d3dx_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The SIMD kernels (math/simd/) are an object library of their own, so that
# unit tests and benchmarks can call each instruction-set variant directly.
# Only the AVX2 file gets -mavx2; the kernel is picked at run time.
file(GLOB d3dx_simd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/math/simd/*.cpp)
list(REMOVE_ITEM d3dx_sources ${d3dx_simd_sources})
add_library(d3dx8_simd OBJECT ${d3dx_simd_sources})
target_include_directories(d3dx8_simd PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(d3dx8_simd PRIVATE d3d8cpu_flags)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/math/simd/vector_array_avx2.cpp
                            PROPERTIES COMPILE_OPTIONS -mavx2)

add_library(d3dx8 ${d3dx_sources} $<TARGET_OBJECTS:d3dx8_simd>)
add_library(d3d8cpu::d3dx8 ALIAS d3dx8)
target_include_directories(d3dx8 PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(d3dx8 PRIVATE D3D8CPU_BUILDING_LIBRARY)
target_link_libraries(d3dx8 PUBLIC d3d8 PRIVATE d3d8cpu_flags)
set_target_properties(d3dx8 PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME d3dx8
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/d3dx8.exports.map)
target_link_options(d3dx8 PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/d3dx8.exports.map")
