# shadegraph_embed(TARGET target DIR dir): a static library holding every file under
# dir as a string, looked up by its path relative to dir (see shaders/embedded.h).
function(shadegraph_embed)
  cmake_parse_arguments(E "" "TARGET;DIR" "" ${ARGN})
  file(GLOB_RECURSE files CONFIGURE_DEPENDS RELATIVE ${E_DIR} ${E_DIR}/*.glsl ${E_DIR}/*.json
       ${E_DIR}/*.vert ${E_DIR}/*.frag)
  list(SORT files)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${E_TARGET}_data.cpp)
  set(abs_files)
  foreach(f ${files})
    list(APPEND abs_files ${E_DIR}/${f})
  endforeach()
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DDIR=${E_DIR} -DOUT=${out} "-DFILES=${files}"
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    DEPENDS ${abs_files} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    COMMENT "Embedding ${E_DIR}" VERBATIM)
  add_library(${E_TARGET} STATIC ${out})
endfunction()
