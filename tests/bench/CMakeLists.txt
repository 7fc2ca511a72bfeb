# tests/bench/: Google Benchmark programs. They report figures and never fail; not run by ctest.
find_package(benchmark REQUIRED)

add_executable(codegen_bench codegen_bench.cpp)
target_include_directories(codegen_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(codegen_bench PRIVATE shadegraph_codegen benchmark::benchmark shadegraph_warnings)

if(SHADEGRAPH_RENDER)
  add_executable(render_bench render_bench.cpp)
  target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(render_bench PRIVATE SHADEGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(render_bench PRIVATE shadegraph_render benchmark::benchmark shadegraph_warnings)

  add_executable(cache_bench cache_bench.cpp)
  target_include_directories(cache_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(cache_bench PRIVATE SHADEGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(cache_bench PRIVATE shadegraph_render benchmark::benchmark shadegraph_warnings)

  add_executable(evaluator_bench evaluator_bench.cpp)
  target_include_directories(evaluator_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(evaluator_bench PRIVATE SHADEGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(evaluator_bench PRIVATE shadegraph_render benchmark::benchmark shadegraph_warnings)
endif()

# Batch throughput through the real command line (a process per run).
if(SHADEGRAPH_RENDER)
  add_executable(batch_bench batch_bench.cpp)
  target_include_directories(batch_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(batch_bench PRIVATE SHADEGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHADEGRAPH_CLI="$<TARGET_FILE:shadegraph>")
  target_link_libraries(batch_bench PRIVATE shadegraph_random_graph benchmark::benchmark shadegraph_warnings)
  add_dependencies(batch_bench shadegraph)
endif()
