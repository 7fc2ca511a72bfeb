shadegraph_embed(TARGET shadegraph_shaders DIR ${CMAKE_CURRENT_SOURCE_DIR})
target_sources(shadegraph_shaders PRIVATE embedded.cpp)
target_include_directories(shadegraph_shaders PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadegraph_shaders PRIVATE shadegraph_warnings)
