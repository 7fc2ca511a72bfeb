# tests/editor/: the editor's parts without a display (canvas, clipboard, document, live program,
# render worker on EGL; ImGui runs headless), and the whole application in a real GLFW window under Xvfb.
shadegraph_test(editor_tests editor
  canvas_test.cpp
  arrange_test.cpp
  clipboard_test.cpp
  document_test.cpp
  preferences_test.cpp
  live_program_test.cpp
  texture_preview_test.cpp
  render_worker_test.cpp
  pass_warming_test.cpp
  thumbnail_plan_test.cpp)
target_link_libraries(editor_tests PRIVATE shadegraph_editor_lib)
# Mesa's shader cache goes to the build tree rather than the user's home.
target_compile_definitions(editor_tests PRIVATE EDITOR_TEST_SHADER_CACHE="${CMAKE_CURRENT_BINARY_DIR}/mesa_shader_cache")

add_executable(editor_window_test editor_window_test.cpp)
target_link_libraries(editor_window_test PRIVATE shadegraph_editor_lib shadegraph_test_support GTest::gtest_main
  shadegraph_warnings)
# The window test drops files on the editor through the X server with this XDND source.
find_package(X11 REQUIRED)
add_executable(xdnd_drop xdnd_drop.cpp)
target_link_libraries(xdnd_drop PRIVATE X11::X11 shadegraph_warnings)
target_compile_definitions(editor_window_test PRIVATE EDITOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  XDND_DROP="$<TARGET_FILE:xdnd_drop>")
add_dependencies(editor_window_test xdnd_drop)

# A real window needs an X server: Xvfb through xvfb-run. Without it the test fails and says so,
# rather than skipping: the window test is the editor's acceptance test.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME editor_window COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:editor_window_test>)
else()
  add_test(NAME editor_window COMMAND sh -c
    "echo 'editor_window needs xvfb-run (Debian packages xvfb and xauth; run scripts/setup.sh)' >&2; exit 1")
endif()
# RUN_SERIAL: it times UI frames while the render worker compiles; other tests' rendering would
# compete for the same cores.
set_tests_properties(editor_window PROPERTIES LABELS "editor;window" TIMEOUT 900 RUN_SERIAL TRUE
  ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;MESA_SHADER_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/mesa_shader_cache")

# Benchmarks report and never fail (tests/bench holds them; built here because they need the editor).
if(SHADEGRAPH_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(editor_bench ${PROJECT_SOURCE_DIR}/tests/bench/editor_bench.cpp)
  target_include_directories(editor_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
  target_link_libraries(editor_bench PRIVATE shadegraph_editor_lib benchmark::benchmark shadegraph_warnings)
  add_executable(canvas_gl_bench ${PROJECT_SOURCE_DIR}/tests/bench/canvas_gl_bench.cpp)
  target_include_directories(canvas_gl_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
  target_compile_definitions(canvas_gl_bench PRIVATE SHADEGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(canvas_gl_bench PRIVATE shadegraph_editor_lib benchmark::benchmark shadegraph_warnings)
  add_executable(edit_latency_bench ${PROJECT_SOURCE_DIR}/tests/bench/edit_latency_bench.cpp)
  target_include_directories(edit_latency_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(edit_latency_bench PRIVATE SHADEGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(edit_latency_bench PRIVATE shadegraph_editor_lib shadegraph_render benchmark::benchmark shadegraph_warnings)
endif()

# The soak: a minute of seeded random real X input to the real editor (tests/editor/soak.sh; a
# 30-minute run is in docs/robustness.md). Serial for the same reason as the window test.
if(XVFB_RUN)
  if(SHADEGRAPH_SANITIZE)
    set(soak_memory 4000)  # AddressSanitizer's shadow memory and quarantine
  else()
    set(soak_memory 1500)
  endif()
  add_test(NAME editor_soak COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak.sh $<TARGET_FILE:shadegraph-editor>
    ${PROJECT_SOURCE_DIR}/examples/textured_material.json 60)
  set_tests_properties(editor_soak PROPERTIES LABELS "editor;window;soak" TIMEOUT 240 RUN_SERIAL TRUE
    ENVIRONMENT "SOAK_MAX_RSS_MB=${soak_memory}")
endif()
