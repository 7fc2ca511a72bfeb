# render/: GL runtime — EGL headless context, meshes with tangents, texture and program caches,
# the preview renderer and image output.
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
# Debian's find_package(OpenImageIO) is broken (STACK.md): pkg-config it is.
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(OpenGL REQUIRED COMPONENTS EGL)
# Mesh files (STACK.md): Assimp 5.2's CMake config.
find_package(assimp 5.2 REQUIRED CONFIG)

add_library(shadegraph_render STATIC
  camera.cpp
  egl_context.cpp
  environment_map.cpp
  gpu_mesh.cpp
  image_output.cpp
  mesh.cpp
  mesh_file.cpp
  normal_bake.cpp
  program_cache.cpp
  renderer.cpp
  evaluator.cpp
  mip_chain.cpp
  texture_cache.cpp
)
target_include_directories(shadegraph_render PUBLIC ${PROJECT_SOURCE_DIR})
# Headers expose GL names (epoxy) and GLM types; OpenImageIO stays an implementation detail.
target_link_libraries(shadegraph_render
  PUBLIC shadegraph_codegen PkgConfig::EPOXY glm::glm
  PRIVATE PkgConfig::OpenImageIO OpenGL::EGL assimp::assimp shadegraph_warnings)
