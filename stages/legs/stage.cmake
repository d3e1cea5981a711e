# The legs stage (issue 5): pendulum legs and breadth-first collision correction. It reuses the
# primary stage's collision world (FCL) and reads the secondary stage's trajectory.json, so
# the primary and secondary folders must be built too.
target_sources(sp_stages PRIVATE
  ${CMAKE_SOURCE_DIR}/stages/legs/foot_contact.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/ground_stance.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/ground_surface.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/leg_motion.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/leg_pendulum.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/leg_search.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/legs_stage.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/motion_file.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/timed_path.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/walk_metrics.cpp)

# Unit and scene tests of the stage (GoogleTest, run by ctest).
file(GLOB LEGS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/legs/*.cpp)
add_executable(legs_tests ${LEGS_TEST_SOURCES})
target_link_libraries(legs_tests PRIVATE sp_stages GTest::gtest_main)
target_compile_definitions(legs_tests PRIVATE SHADOWPLAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(legs_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
