add_library(shadegraph_codegen STATIC
  code_cost.cpp
  codegen.cpp
  glsl_check.cpp
  pass_plan.cpp
  program.cpp
  source_map.cpp
  text.cpp
)
target_include_directories(shadegraph_codegen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadegraph_codegen PUBLIC shadegraph_graph
  PRIVATE glslang::glslang glslang::glslang-default-resource-limits Threads::Threads shadegraph_warnings)
# Debian builds glslang without RTTI, and code_cost.cpp calls virtual members of its AST classes:
# UndefinedBehaviorSanitizer's vptr check would need their typeinfo, which is not there.
set_source_files_properties(code_cost.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr")
