# tests/: GoogleTest suites under CTest, labelled per module.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(shadegraph_test_support INTERFACE)
target_include_directories(shadegraph_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(shadegraph_test_support INTERFACE SHADEGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(shadegraph_test_support INTERFACE shadegraph_codegen GTest::gtest)

function(shadegraph_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE shadegraph_test_support GTest::gtest_main shadegraph_warnings)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

shadegraph_test(graph_tests graph
  graph/atomic_file_test.cpp
  graph/overrides_test.cpp
  graph/json_io_test.cpp
  graph/format_v2_test.cpp
  graph/groups_test.cpp
  graph/dissolve_test.cpp
  graph/reroute_test.cpp
  graph/view_output_test.cpp
  graph/group_edit_test.cpp
  graph/library_test.cpp
  graph/sweep_test.cpp
  graph/validate_test.cpp
  graph/commands_test.cpp
  graph/value_type_test.cpp
  graph/registry_test.cpp
  graph/string_table_test.cpp)

shadegraph_test(codegen_tests codegen
  codegen/codegen_test.cpp
  codegen/glslang_test.cpp
  codegen/pass_through_test.cpp
  codegen/preview_roots_test.cpp
  codegen/groups_test.cpp
  codegen/pass_plan_test.cpp)

if(SHADEGRAPH_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Suites that live in their own folders join when they exist.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/nodes/CMakeLists.txt)
  add_subdirectory(nodes)
endif()

shadegraph_test(cli_tests cli cli/cli_test.cpp)
target_compile_definitions(cli_tests PRIVATE SHADEGRAPH_CLI="$<TARGET_FILE:shadegraph>")
add_dependencies(cli_tests shadegraph)

if(SHADEGRAPH_RENDER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
if(SHADEGRAPH_RENDER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/editor/CMakeLists.txt)
  add_subdirectory(editor)
endif()

# Robustness (docs/robustness.md): fuzz target and its regressions, deep inputs, random-graph properties.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/property/CMakeLists.txt)
  add_subdirectory(property)
endif()
