# Vulkan through volk: the loader is opened at run time, so the binary links no libvulkan.
add_library(aperture_vk STATIC
  vk_check.cpp
  device_fault.cpp
  context.cpp
  buffer.cpp
  compute_pipeline.cpp
  gpu_timer.cpp
  spirv_file.cpp
  /usr/include/volk.c)
target_include_directories(aperture_vk PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(aperture_vk PUBLIC VK_NO_PROTOTYPES)
target_link_libraries(aperture_vk PUBLIC Vulkan::Headers ${CMAKE_DL_LIBS})
set_source_files_properties(/usr/include/volk.c PROPERTIES COMPILE_OPTIONS "-w")

# Run-time GLSL -> SPIR-V (static glslang) for kernels with the scene baked in.
add_library(aperture_glsl STATIC glsl_compiler.cpp)
target_include_directories(aperture_glsl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_glsl PRIVATE glslang::glslang glslang::SPIRV
                      glslang::glslang-default-resource-limits)
if(APERTURE_SANITIZE)
  # Debian's glslang is built without RTTI, so UBSan's vptr check has no typeinfo to link to.
  set_source_files_properties(glsl_compiler.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
