# aperture_compile_shaders(TARGET SOURCES...): compiles each GLSL compute shader at build time
# with glslangValidator (depfile, so edits to included headers rebuild it), validates the
# SPIR-V with spirv-val and embeds it as a uint32_t array in a generated header
# "shaders/<name>_spv.h" (variable k<Name>Spv), so no shader file travels with the binary.
function(aperture_compile_shaders target)
  set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/generated")
  file(MAKE_DIRECTORY "${gen_dir}/shaders")
  set(headers "")
  foreach(src ${ARGN})
    get_filename_component(abs "${src}" ABSOLUTE)
    get_filename_component(name "${src}" NAME_WE)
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
      COMMAND "${GLSLANG_VALIDATOR}" -V --target-env vulkan1.2 -S comp
              -I${PROJECT_SOURCE_DIR} -I${PROJECT_SOURCE_DIR}/shaders
              --depfile "${hdr}.d" -o "${spv}" "${abs}" --quiet
      COMMAND "${SPIRV_VAL}" --target-env vulkan1.2 "${spv}"
      COMMAND "${GLSLANG_VALIDATOR}" -V --target-env vulkan1.2 -S comp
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
