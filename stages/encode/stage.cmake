# The encode stage: frames (+ mix.wav, captions) -> <scene>.mp4 and preview.mp4 (OpenCV VideoWriter:
# GStreamer x264enc, else FFmpeg; then GStreamer mp4mux with avenc_aac and a mov_text track), <scene>.vtt.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SP_GST REQUIRED IMPORTED_TARGET gstreamer-1.0 gstreamer-app-1.0)
pkg_check_modules(SP_PANGO REQUIRED IMPORTED_TARGET pangocairo)
add_library(sp_stage_encode STATIC ${CMAKE_SOURCE_DIR}/stages/encode/video_writer.cpp
  ${CMAKE_SOURCE_DIR}/stages/encode/av_mux.cpp
  ${CMAKE_SOURCE_DIR}/stages/encode/caption_burn.cpp
  ${CMAKE_SOURCE_DIR}/stages/encode/mp4_times.cpp
  ${CMAKE_SOURCE_DIR}/stages/encode/webvtt.cpp
  ${CMAKE_SOURCE_DIR}/stages/encode/encode_stage.cpp
  ${CMAKE_SOURCE_DIR}/stages/encode/encode_run.cpp)
target_link_libraries(sp_stage_encode PUBLIC sp_pipeline sp_formats opencv_core opencv_imgproc
                      PkgConfig::SP_GST PkgConfig::SP_PANGO)
target_include_directories(sp_stage_encode PUBLIC ${OpenCV_INCLUDE_DIRS})

sp_add_gtest(encode_tests LIBS sp_stages
  SOURCES ${CMAKE_SOURCE_DIR}/tests/encode/video_writer_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/encode/mp4_times_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/encode/webvtt_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/encode/av_mux_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/encode/caption_burn_test.cpp)

# Checks a built film's sound and captions with ffprobe and FFmpeg (run by tests/golden/build_scenes.sh).
add_executable(sound_check ${CMAKE_SOURCE_DIR}/tests/encode/sound_check.cpp)
target_link_libraries(sound_check PRIVATE sp_stages)

# Prints the video writing beside FFmpeg's command line on a built scene's frames (issue 18).
if(SHADOWPLAY_TOOLS)
  add_executable(encode_bench ${CMAKE_SOURCE_DIR}/tests/bench/encode_bench.cpp)
  target_link_libraries(encode_bench PRIVATE sp_stages opencv_imgcodecs)
endif()
