add_library(aperture_util STATIC
  log.cpp
  json_writer.cpp
  progress.cpp
  did_you_mean.cpp)
target_include_directories(aperture_util PUBLIC ${PROJECT_SOURCE_DIR})

aperture_add_test(util_tests
  SOURCES log_test.cpp json_writer_test.cpp progress_test.cpp did_you_mean_test.cpp
  LIBS aperture_util)
