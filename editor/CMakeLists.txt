# editor/: the GUI application. Everything testable lives in shadegraph_editor_lib; main.cpp only
# parses the command line and runs the frame loop.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 REQUIRED)
find_package(Threads REQUIRED)  # the render worker's thread

add_library(shadegraph_editor_lib STATIC
  app.cpp
  arrange.cpp
  canvas.cpp
  canvas_style.cpp
  clipboard.cpp
  code_panel.cpp
  crash_recovery.cpp
  display_texture.cpp
  draw_callbacks.cpp
  document.cpp
  edit_tracker.cpp
  file_dialog.cpp
  file_watch.cpp
  inspector.cpp
  library_dialogs.cpp
  group_interface.cpp
  live_program.cpp
  node_layout.cpp
  node_search.cpp
  preferences.cpp
  preview_panel.cpp
  probe.cpp
  problems_panel.cpp
  recent_files.cpp
  recovery.cpp
  pass_warming.cpp
  render_worker.cpp
  shader_check.cpp
  screenshot.cpp
  splitter.cpp
  starter_graph.cpp
  synthetic_input.cpp
  texture_preview.cpp
  thumbnail_plan.cpp
  thumbnails.cpp
  wake.cpp
  window.cpp
  worker_context.cpp
)
target_include_directories(shadegraph_editor_lib PUBLIC ${PROJECT_SOURCE_DIR} /usr/include/imgui/backends)
# imgui.pc names libstb only under Requires; the font rasteriser and stb_image_write live there.
target_link_libraries(shadegraph_editor_lib
  PUBLIC shadegraph_render PkgConfig::IMGUI glfw stb Threads::Threads
  PRIVATE shadegraph_warnings)

add_executable(shadegraph-editor main.cpp)
target_link_libraries(shadegraph-editor PRIVATE shadegraph_editor_lib shadegraph_warnings)
