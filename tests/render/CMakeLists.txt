# tests/render/: render module tests — CPU geometry and camera maths, then headless GL on EGL (llvmpipe);
# whole-pipeline analytic checks and the golden images of every example.
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
include(GoogleTest)

add_library(render_test_support STATIC gl_fixture.cpp graph_render.cpp reference_filter.cpp evaluator_parity.cpp)
target_link_libraries(render_test_support PUBLIC shadegraph_render shadegraph_shaders shadegraph_test_support
  PkgConfig::OpenImageIO GTest::gtest PRIVATE shadegraph_warnings)
# Mesa's shader cache goes to the build tree rather than the user's home; the fixture sets it
# (gtest_discover_tests cannot pass a second ENVIRONMENT entry in CMake 3.25).
target_compile_definitions(render_test_support PUBLIC
  SHADEGRAPH_TEST_SHADER_CACHE="${CMAKE_CURRENT_BINARY_DIR}/mesa_shader_cache"
  SHADEGRAPH_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# Software GL so that a machine with a GPU renders the same pixels as CI.
function(shadegraph_render_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE render_test_support GTest::gtest_main shadegraph_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label} ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
endfunction()

shadegraph_render_test(render_tests render
  camera_test.cpp
  image_output_test.cpp
  mesh_test.cpp
  mesh_file_test.cpp
  program_cache_test.cpp
  renderer_test.cpp
  texture_test.cpp)
# mesh_file_test writes an FBX with Assimp's exporter (the project has no FBX writer of its own).
find_package(assimp 5.2 REQUIRED CONFIG)
target_link_libraries(render_tests PRIVATE assimp::assimp)
shadegraph_render_test(pipeline_tests render pipeline_test.cpp nodes_render_test.cpp filter_reference_test.cpp
  preview_roots_test.cpp groups_render_test.cpp bake_test.cpp evaluator_test.cpp mesh_file_render_test.cpp
  environment_test.cpp)
shadegraph_render_test(golden_tests golden golden_test.cpp)
