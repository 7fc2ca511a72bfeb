# tests/bench/: Google Benchmark programs. They report figures and never fail; not run by ctest.
find_package(benchmark REQUIRED)

add_executable(codegen_bench codegen_bench.cpp)
target_include_directories(codegen_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(codegen_bench PRIVATE shadegraph_codegen benchmark::benchmark shadegraph_warnings)
