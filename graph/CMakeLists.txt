add_library(shadegraph_graph STATIC
  atomic_file.cpp
  commands.cpp
  diagnostic.cpp
  graph.cpp
  groups.cpp
  dissolve.cpp
  reroute.cpp
  view_output.cpp
  group_edit.cpp
  json_io.cpp
  json_locate.cpp
  library.cpp
  node_definition.cpp
  node_registry.cpp
  overrides.cpp
  string_table.cpp
  validate.cpp
  value_type.cpp
  sweep.cpp
  variations.cpp
)
target_include_directories(shadegraph_graph PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadegraph_graph PUBLIC nlohmann_json::nlohmann_json shadegraph_shaders
  PRIVATE shadegraph_warnings)
