# The mix stage (issue 16): the soundtrack, decoded by libsndfile (formats/audio_file.cpp),
# resampled by libsamplerate, mixed and limited.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SP_SAMPLERATE REQUIRED IMPORTED_TARGET samplerate)
add_library(sp_stage_mix STATIC
  ${CMAKE_SOURCE_DIR}/stages/mix/limiter.cpp
  ${CMAKE_SOURCE_DIR}/stages/mix/mixer.cpp
  ${CMAKE_SOURCE_DIR}/stages/mix/mix_stage.cpp
  ${CMAKE_SOURCE_DIR}/stages/mix/mix_run.cpp)
target_link_libraries(sp_stage_mix PUBLIC sp_pipeline sp_formats PkgConfig::SP_SAMPLERATE)

include(GoogleTest)
sp_add_gtest(mix_tests LIBS sp_stages
  SOURCES ${CMAKE_SOURCE_DIR}/tests/mix/limiter_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/mix/mixer_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/mix/audio_file_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/mix/mix_stage_test.cpp)
