# tests/property/: random valid graphs (random_graph.h) through validation, codegen, glslang and
# save/load; hostile ids; Mesa compiles and draws them (with the renderer). SHADEGRAPH_PROPERTY_COUNT
# sets how many graphs (default 20; docs/robustness.md has the long run).
add_library(shadegraph_random_graph STATIC random_graph.cpp)
target_include_directories(shadegraph_random_graph PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(shadegraph_random_graph PRIVATE SHADEGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(shadegraph_random_graph PUBLIC shadegraph_graph PRIVATE shadegraph_warnings)

shadegraph_test(property_tests property property_test.cpp hostile_ids_test.cpp undo_history_test.cpp)
target_link_libraries(property_tests PRIVATE shadegraph_random_graph)

if(TARGET render_test_support)
  add_executable(property_render_tests property_render_test.cpp)
  target_link_libraries(property_render_tests PRIVATE shadegraph_random_graph render_test_support GTest::gtest_main
    shadegraph_warnings)
  gtest_discover_tests(property_render_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS render ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
endif()
