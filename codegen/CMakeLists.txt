add_library(shadegraph_codegen STATIC
  code_cost.cpp
  codegen.cpp
  glsl_check.cpp
  source_map.cpp
  text.cpp
)
target_include_directories(shadegraph_codegen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadegraph_codegen PUBLIC shadegraph_graph
  PRIVATE glslang::glslang glslang::glslang-default-resource-limits Threads::Threads shadegraph_warnings)
