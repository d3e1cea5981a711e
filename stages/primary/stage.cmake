# The primary stage (issue 3): the biased RRT-Connect planner on OMPL, collisions with FCL (behind an
# exact 2-D rejection test).
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)

target_sources(sp_stages PRIVATE
  ${CMAKE_SOURCE_DIR}/stages/primary/biased_rrt_connect.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/collision_world.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/configuration_validator.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/experiments.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/keyframe_poses.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/periodicity.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/phase_file.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/phase_planner.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/primary_stage.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/puppet_validity.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/seeded_sampler.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/swing_pattern.cpp
  ${CMAKE_SOURCE_DIR}/stages/primary/triangulate.cpp)
target_include_directories(sp_stages SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(sp_stages PUBLIC ${OMPL_LIBRARIES} fcl)

# Unit tests of the stage (GoogleTest, run by ctest).
add_executable(primary_tests
  ${CMAKE_SOURCE_DIR}/tests/primary/collision_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/primary/experiments_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/primary/figure5_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/primary/primary_stage_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/primary/puppet_validity_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/primary/swing_pattern_test.cpp)
target_link_libraries(primary_tests PRIVATE sp_stages GTest::gtest_main)
target_compile_definitions(primary_tests PRIVATE SHADOWPLAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(primary_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# Benchmark: biased vs plain on bridge and boiler (a plain program printing a table).
add_executable(primary_bench ${CMAKE_SOURCE_DIR}/tests/bench/primary_bench.cpp)
target_link_libraries(primary_bench PRIVATE sp_stages)
