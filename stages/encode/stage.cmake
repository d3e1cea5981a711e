# The encode stage: frames -> <scene>.mp4 and preview.mp4 (OpenCV VideoWriter: GStreamer x264enc, else FFmpeg).
find_package(OpenCV REQUIRED COMPONENTS videoio)
target_sources(sp_stages PRIVATE ${CMAKE_SOURCE_DIR}/stages/encode/video_writer.cpp
  ${CMAKE_SOURCE_DIR}/stages/encode/mp4_times.cpp
  ${CMAKE_SOURCE_DIR}/stages/encode/encode_stage.cpp)
target_link_libraries(sp_stages PUBLIC opencv_videoio)

add_executable(encode_tests ${CMAKE_SOURCE_DIR}/tests/encode/video_writer_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/encode/mp4_times_test.cpp)
target_link_libraries(encode_tests PRIVATE sp_stages GTest::gtest_main)
gtest_discover_tests(encode_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
