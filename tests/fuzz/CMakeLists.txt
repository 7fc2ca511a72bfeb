# tests/fuzz/: the libFuzzer target (SHADEGRAPH_FUZZ, scripts/fuzz.sh), the regression test over
# tests/data/fuzz_regressions/ and the deep-input tests (no recursion whose depth follows the input).
add_library(shadegraph_fuzz_pipeline STATIC fuzz_pipeline.cpp)
target_include_directories(shadegraph_fuzz_pipeline PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(shadegraph_fuzz_pipeline PRIVATE SHADEGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(shadegraph_fuzz_pipeline PUBLIC shadegraph_codegen PRIVATE shadegraph_warnings)

if(SHADEGRAPH_FUZZ)
  add_executable(graph_fuzzer graph_fuzzer.cpp)
  target_link_libraries(graph_fuzzer PRIVATE shadegraph_fuzz_pipeline shadegraph_warnings)
  target_link_options(graph_fuzzer PRIVATE -fsanitize=fuzzer)
endif()

shadegraph_test(fuzz_tests fuzz fuzz_regression_test.cpp deep_input_test.cpp)
target_link_libraries(fuzz_tests PRIVATE shadegraph_fuzz_pipeline)
