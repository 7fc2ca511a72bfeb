# tests/render/: render module tests — CPU geometry and camera maths, then headless GL on EGL (llvmpipe).
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_executable(render_tests
  camera_test.cpp
  gl_fixture.cpp
  image_output_test.cpp
  mesh_test.cpp
  program_cache_test.cpp
  renderer_test.cpp
  texture_test.cpp
)
target_link_libraries(render_tests PRIVATE shadegraph_render shadegraph_shaders PkgConfig::OpenImageIO
  GTest::gtest_main shadegraph_warnings)

# Mesa's shader cache goes to the build tree rather than the user's home; the fixture sets it
# (gtest_discover_tests cannot pass a second ENVIRONMENT entry in CMake 3.25).
target_compile_definitions(render_tests PRIVATE
  SHADEGRAPH_TEST_SHADER_CACHE="${CMAKE_CURRENT_BINARY_DIR}/mesa_shader_cache")

include(GoogleTest)
# Software GL so that a machine with a GPU renders the same pixels as CI.
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS render ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
