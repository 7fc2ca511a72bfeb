add_library(shadegraph_cli_commands STATIC compile_commands.cpp libraries.cpp)
target_include_directories(shadegraph_cli_commands PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadegraph_cli_commands PUBLIC shadegraph_codegen PRIVATE shadegraph_warnings)

# `shadegraph` loads no GL or image libraries, so compile/validate/nodes start in milliseconds;
# it runs `shadegraph-gl` (the same command line, with render and bake-normal) for those two.
add_executable(shadegraph main.cpp)
target_link_libraries(shadegraph PRIVATE shadegraph_cli_commands CLI11::CLI11 shadegraph_warnings)

if(SHADEGRAPH_RENDER)
  add_executable(shadegraph-gl main.cpp render_command.cpp bake_command.cpp manifest.cpp image_writer.cpp)
  target_link_libraries(shadegraph-gl PRIVATE shadegraph_cli_commands shadegraph_render CLI11::CLI11 shadegraph_warnings)
  target_compile_definitions(shadegraph-gl PRIVATE SHADEGRAPH_HAS_RENDER)
  add_dependencies(shadegraph shadegraph-gl)
endif()
