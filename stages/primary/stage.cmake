# The primary stage (issue 3): the biased RRT-Connect planner on OMPL, collisions with FCL (behind an
# exact 2-D rejection test).
add_library(sp_stage_primary STATIC
  ${CMAKE_SOURCE_DIR}/stages/primary/biased_rrt_connect.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/experiments.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/keyframe_poses.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/periodicity.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/phase_planner.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/primary_stage.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/primary_run.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/puppet_validity.cpp)
target_link_libraries(sp_stage_primary PUBLIC sp_pipeline sp_motion sp_formats opencv_core opencv_imgproc)
target_include_directories(sp_stage_primary PUBLIC ${OpenCV_INCLUDE_DIRS})

# Unit tests of the stage (GoogleTest, run by ctest).
sp_add_gtest(primary_tests LIBS sp_stages
  SOURCES ${CMAKE_SOURCE_DIR}/tests/primary/experiments_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/primary/figure5_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/primary/periodicity_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/primary/primary_stage_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/primary/puppet_validity_test.cpp)

# Benchmark: biased vs plain on bridge and boiler (a plain program printing a table).
if(SHADOWPLAY_TOOLS)
  add_executable(primary_bench ${CMAKE_SOURCE_DIR}/tests/bench/primary_bench.cpp)
  target_link_libraries(primary_bench PRIVATE sp_stages)
endif()
