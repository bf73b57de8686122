# Tests live beside the area they pin: one GoogleTest executable per folder,
# made of every .cpp in it (add a file, it is built). Folders that test through
# the public API link libd3d8 / libd3dx8 only; the others link the static
# d3d8cpu_internal library and may include headers from src/.
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(support)

# d3d8cpu_test_folder(<folder> LIBS <libraries>)
function(d3d8cpu_test_folder folder)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target test_${folder})
  add_executable(${target} ${sources})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    D3D8CPU_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    D3D8CPU_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} d3d8cpu_flags GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST
                       PROPERTIES TIMEOUT 600)
endfunction()

d3d8cpu_test_folder(headers  LIBS d3d8)
d3d8cpu_test_folder(format   LIBS d3d8cpu_internal)
d3d8cpu_test_folder(core     LIBS d3d8cpu_internal)
d3d8cpu_test_folder(pipeline LIBS d3d8cpu_internal)
d3d8cpu_test_folder(shader   LIBS d3d8cpu_internal)
d3d8cpu_test_folder(api      LIBS d3d8 d3d8cpu_testsupport)
d3d8cpu_test_folder(api_internal LIBS d3d8cpu_internal)
# The golden-image test renders the example scenes (examples/scenes/).
if(NOT TARGET d3d8cpu_example_scenes)
  add_subdirectory(${PROJECT_SOURCE_DIR}/examples/scenes ${CMAKE_BINARY_DIR}/example_scenes)
endif()
# ... and the benchmark scenes (bench/d3d8-bench/): on the reference device
# against the fast paths, and at several thread counts.
include(${PROJECT_SOURCE_DIR}/bench/d3d8-bench/scenes.cmake)
d3d8cpu_test_folder(image    LIBS d3d8 d3dx8 d3d8cpu_testsupport d3d8cpu_example_scenes d3d8bench_scenes)
# Every golden and probe test again with 1, 2 and 8 render threads: the same
# bits at any thread count (issue 6). The device option is read at CreateDevice.
foreach(threads 1 2 8)
  gtest_discover_tests(test_image DISCOVERY_MODE PRE_TEST TEST_PREFIX "threads${threads}."
                       PROPERTIES TIMEOUT 600 ENVIRONMENT D3D8CPU_THREADS=${threads})
endforeach()
d3d8cpu_test_folder(d3dx     LIBS d3dx8 d3dx8_simd)

add_subdirectory(c)

# The shared libraries export the SDK's names and nothing else.
if(BUILD_SHARED_LIBS)
  add_test(NAME exports.d3d8
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIB=$<TARGET_FILE:d3d8>
                   "-DALLOWED=^(Direct3DCreate8|ValidatePixelShader|ValidateVertexShader|IID_[A-Za-z0-9_]+)$"
                   "-DREQUIRED=Direct3DCreate8;IID_IDirect3DDevice8;IID_IUnknown"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_exports.cmake)
  add_test(NAME exports.d3dx8
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIB=$<TARGET_FILE:d3dx8>
                   "-DALLOWED=^(D3DX[A-Za-z0-9_]+|IID_[A-Za-z0-9_]+)$"
                   "-DREQUIRED=D3DXMatrixMultiply;D3DXCreateMatrixStack;IID_ID3DXMatrixStack"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_exports.cmake)
endif()
