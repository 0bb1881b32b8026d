# aperture_compile_shaders(TARGET SOURCES...): compiles each GLSL compute shader at build time
# with glslangValidator (depfile, so edits to included headers rebuild it), validates the
# SPIR-V with spirv-val and embeds it as a uint32_t array in a generated header
# "shaders/<name>_spv.h" (variable k<Name>Spv), so no shader file travels with the binary.
# A source written "file.comp:MACRO" is a permutation: compiled with -DMACRO into
# "<name>_<macro>_spv.h" (k<Name><Macro>Spv, e.g. path_trace.comp:MESHES -> kPathTraceMeshesSpv).
function(aperture_compile_shaders target)
  set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/generated")
  file(MAKE_DIRECTORY "${gen_dir}/shaders")
  set(headers "")
  foreach(entry ${ARGN})
    string(REPLACE ":" ";" parts_of_entry "${entry}")
    list(GET parts_of_entry 0 src)
    set(defines "")
    get_filename_component(abs "${src}" ABSOLUTE)
    get_filename_component(name "${src}" NAME_WE)
    list(LENGTH parts_of_entry entry_length)
    if(entry_length GREATER 1)
      list(GET parts_of_entry 1 macro)
      set(defines "-DAPERTURE_${macro}")
      string(TOLOWER "${macro}" macro_lower)
      set(name "${name}_${macro_lower}")
    endif()
    # path_trace -> kPathTraceSpv
    string(REPLACE "_" ";" parts "${name}")
    set(var "k")
    foreach(part ${parts})
      string(SUBSTRING "${part}" 0 1 first)
      string(TOUPPER "${first}" first)
      string(SUBSTRING "${part}" 1 -1 rest)
      string(APPEND var "${first}${rest}")
    endforeach()
    string(APPEND var "Spv")
    set(spv "${gen_dir}/shaders/${name}.spv")
    set(hdr "${gen_dir}/shaders/${name}_spv.h")
    add_custom_command(
      OUTPUT "${hdr}"
      COMMAND "${GLSLANG_VALIDATOR}" -V --target-env vulkan1.2 -S comp ${defines}
              -I${PROJECT_SOURCE_DIR} -I${PROJECT_SOURCE_DIR}/shaders
              --depfile "${hdr}.d" -o "${spv}" "${abs}" --quiet
      COMMAND "${SPIRV_VAL}" --target-env vulkan1.2 "${spv}"
      COMMAND "${GLSLANG_VALIDATOR}" -V --target-env vulkan1.2 -S comp ${defines}
              -I${PROJECT_SOURCE_DIR} -I${PROJECT_SOURCE_DIR}/shaders
              --vn ${var} -o "${hdr}" "${abs}" --quiet
      DEPENDS "${abs}"
      DEPFILE "${hdr}.d"
      COMMENT "GLSL ${name} -> SPIR-V (validated)"
      VERBATIM)
    list(APPEND headers "${hdr}")
  endforeach()
  add_custom_target(${target}_spv DEPENDS ${headers})
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_spv)
  target_include_directories(${target} INTERFACE "${gen_dir}")
endfunction()
