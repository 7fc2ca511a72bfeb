add_library(shadegraph_cli_commands STATIC compile_commands.cpp)
target_include_directories(shadegraph_cli_commands PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadegraph_cli_commands PUBLIC shadegraph_codegen PRIVATE shadegraph_warnings)

add_executable(shadegraph main.cpp)
target_link_libraries(shadegraph PRIVATE shadegraph_cli_commands CLI11::CLI11 shadegraph_warnings)

if(SHADEGRAPH_RENDER)
  add_library(shadegraph_cli_render STATIC render_command.cpp)
  target_link_libraries(shadegraph_cli_render PUBLIC shadegraph_render PRIVATE shadegraph_warnings)
  target_link_libraries(shadegraph PRIVATE shadegraph_cli_render)
  target_compile_definitions(shadegraph PRIVATE SHADEGRAPH_HAS_RENDER)
endif()
