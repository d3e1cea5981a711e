# The encode stage: frames -> <scene>.mp4 and preview.mp4 (OpenCV VideoWriter: GStreamer x264enc, else FFmpeg).
find_package(OpenCV REQUIRED COMPONENTS videoio)
add_library(sp_stage_encode STATIC ${CMAKE_SOURCE_DIR}/stages/encode/video_writer.cpp
  ${CMAKE_SOURCE_DIR}/stages/encode/mp4_times.cpp
  ${CMAKE_SOURCE_DIR}/stages/encode/encode_stage.cpp)
target_link_libraries(sp_stage_encode PUBLIC sp_pipeline sp_formats opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
target_include_directories(sp_stage_encode PUBLIC ${OpenCV_INCLUDE_DIRS})

add_executable(encode_tests ${CMAKE_SOURCE_DIR}/tests/encode/video_writer_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/encode/mp4_times_test.cpp)
target_link_libraries(encode_tests PRIVATE sp_stages GTest::gtest_main)
gtest_discover_tests(encode_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
