# The secondary stage (issue 4): timed, smoothed upper-body trajectory with the arm swing.
# Uses the primary stage's collision world, validator and swing state machine, and OMPL's path
# simplification (both linked into sp_stages by stages/primary/stage.cmake).
target_sources(sp_stages PRIVATE
  ${CMAKE_SOURCE_DIR}/stages/secondary/corner_snapping.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/motion_check.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/path_smoothing.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/path_timing.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/pose_interpolation.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/secondary_motion.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/secondary_stage.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/swing_along_path.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/trajectory_file.cpp)

include(GoogleTest)
file(GLOB SP_SECONDARY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/secondary/*.cpp)
add_executable(secondary_tests ${SP_SECONDARY_TEST_SOURCES})
target_link_libraries(secondary_tests PRIVATE sp_stages GTest::gtest_main)
target_compile_definitions(secondary_tests PRIVATE SHADOWPLAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(secondary_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
