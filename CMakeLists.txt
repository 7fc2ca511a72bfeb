# shadegraph: node-graph procedural shading editor. One build, one target per module.
cmake_minimum_required(VERSION 3.20)
project(shadegraph LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHADEGRAPH_WERROR "Treat warnings as errors" OFF)
option(SHADEGRAPH_RENDER "Build the GL renderer (EGL) and the render command" ON)
# scripts/sanitize.sh and scripts/fuzz.sh (docs/robustness.md) build with these in their own folders.
option(SHADEGRAPH_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHADEGRAPH_BENCHMARKS "Build the Google Benchmark programs in tests/bench" ON)
option(SHADEGRAPH_FUZZ "Build the libFuzzer targets (clang; implies SHADEGRAPH_SANITIZE)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

if(SHADEGRAPH_SANITIZE OR SHADEGRAPH_FUZZ)
  # Every UB report stops the program, so a test that triggers one fails whatever UBSAN_OPTIONS says.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SHADEGRAPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SHADEGRAPH_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage instrumentation; the fuzz targets link libFuzzer
endif()

add_library(shadegraph_warnings INTERFACE)
target_compile_options(shadegraph_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${SHADEGRAPH_WERROR}>:-Werror>)

find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(glslang REQUIRED)
find_package(PkgConfig REQUIRED)

include(cmake/embed.cmake)

add_subdirectory(shaders)
add_subdirectory(graph)
add_subdirectory(codegen)
if(SHADEGRAPH_SANITIZE OR SHADEGRAPH_FUZZ)
  # Debian's glslang is built without RTTI: UBSan's vptr check there would need its typeinfo.
  set_property(SOURCE codegen/glsl_check.cpp DIRECTORY codegen APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
if(SHADEGRAPH_RENDER)
  add_subdirectory(render)
  add_subdirectory(editor)
endif()
add_subdirectory(cli)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
