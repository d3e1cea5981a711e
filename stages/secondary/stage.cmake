# The secondary stage (issue 4): timed, smoothed upper-body trajectory with the arm swing.
# Uses the shared motion model (collision world, validator, swing state machine, seeded
# sampling) and OMPL's path simplification through sp_motion.
add_library(sp_stage_secondary STATIC
  ${CMAKE_SOURCE_DIR}/stages/secondary/corner_snapping.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/frame_retiming.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/motion_check.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/ompl_space.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/path_repair.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/path_smoothing.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/path_timing.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/pose_interpolation.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/secondary_motion.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/secondary_stage.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/secondary_run.cpp
  ${CMAKE_SOURCE_DIR}/stages/secondary/swing_along_path.cpp)
target_link_libraries(sp_stage_secondary PUBLIC sp_pipeline sp_motion sp_formats)

include(GoogleTest)
file(GLOB SP_SECONDARY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/secondary/*.cpp)
sp_add_gtest(secondary_tests LIBS sp_stages
  SOURCES ${SP_SECONDARY_TEST_SOURCES})
