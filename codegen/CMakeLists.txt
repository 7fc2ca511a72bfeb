add_library(shadegraph_codegen STATIC
  codegen.cpp
  source_map.cpp
)
target_include_directories(shadegraph_codegen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadegraph_codegen PUBLIC shadegraph_graph PRIVATE shadegraph_warnings)
