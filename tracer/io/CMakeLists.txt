add_library(aperture_io STATIC
  atomic_file.cpp
  exr_io.cpp
  png_io.cpp
  output_paths.cpp)
target_include_directories(aperture_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_io PUBLIC OpenEXR::OpenEXR PNG::PNG)

aperture_add_test(io_tests
  SOURCES atomic_file_test.cpp exr_io_test.cpp png_io_test.cpp output_paths_test.cpp
  LIBS aperture_io)
