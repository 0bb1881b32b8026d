# aperture_embed_glsl(TARGET HEADER VARIABLE FILE...): a header "shaders/HEADER" with the text of
# each GLSL file (paths relative to the calling folder, which is how an #include names them) in
# the table aperture::shaders::VARIABLE, so kernels can be compiled again at run time with the
# scene baked in (tracer/kernels/baked_kernel.h) without any shader file beside the binary. Each
# integrator embeds its own kernels; shaders/ embeds the shared lib/ and shared/.
function(aperture_embed_glsl target header variable)
  set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/generated")
  set(hdr "${gen_dir}/shaders/${header}")
  set(files ${ARGN})
  set(abs_files "")
  foreach(f ${files})
    list(APPEND abs_files "${CMAKE_CURRENT_SOURCE_DIR}/${f}")
  endforeach()
  add_custom_command(
    OUTPUT "${hdr}"
    COMMAND ${CMAKE_COMMAND} -DOUT=${hdr} -DBASE=${CMAKE_CURRENT_SOURCE_DIR} -DVAR=${variable}
            "-DFILES=${files}" -P "${PROJECT_SOURCE_DIR}/cmake/EmbedTextScript.cmake"
    DEPENDS ${abs_files} "${PROJECT_SOURCE_DIR}/cmake/EmbedTextScript.cmake"
    COMMENT "Embedding GLSL sources (${header})"
    VERBATIM)
  add_custom_target(${target}_gen DEPENDS "${hdr}")
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_gen)
  target_include_directories(${target} INTERFACE "${gen_dir}")
endfunction()
