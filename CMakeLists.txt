# shadegraph: node-graph procedural shading editor. One build, one target per module.
cmake_minimum_required(VERSION 3.20)
project(shadegraph LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHADEGRAPH_WERROR "Treat warnings as errors" OFF)
option(SHADEGRAPH_RENDER "Build the GL renderer (EGL) and the render command" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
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
if(SHADEGRAPH_RENDER)
  add_subdirectory(render)
  add_subdirectory(editor)
endif()
add_subdirectory(cli)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
