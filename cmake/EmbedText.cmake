# aperture_embed_glsl(TARGET FILE...): a header "shaders/glsl_sources.h" with the text of each
# GLSL file (paths relative to shaders/), so kernels can be compiled again at run time with the
# scene baked in (tracer/render/baked_kernel.h) without any shader file beside the binary.
function(aperture_embed_glsl target)
  set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/generated")
  set(hdr "${gen_dir}/shaders/glsl_sources.h")
  set(abs_files "")
  foreach(f ${ARGN})
    list(APPEND abs_files "${CMAKE_CURRENT_SOURCE_DIR}/${f}")
  endforeach()
  add_custom_command(
    OUTPUT "${hdr}"
    COMMAND ${CMAKE_COMMAND} -DOUT=${hdr} -DBASE=${CMAKE_CURRENT_SOURCE_DIR}
            "-DFILES=${ARGN}" -P "${PROJECT_SOURCE_DIR}/cmake/EmbedTextScript.cmake"
    DEPENDS ${abs_files} "${PROJECT_SOURCE_DIR}/cmake/EmbedTextScript.cmake"
    COMMENT "Embedding GLSL sources"
    VERBATIM)
  add_custom_target(${target}_gen DEPENDS "${hdr}")
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_gen)
  target_include_directories(${target} INTERFACE "${gen_dir}")
endfunction()
