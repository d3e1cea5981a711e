# The legs stage (issue 5): pendulum legs and breadth-first collision correction, on the shared
# collision world (FCL); reads trajectory.json, writes motion.json (both in sp_formats).
add_library(sp_stage_legs STATIC
  ${CMAKE_SOURCE_DIR}/stages/legs/foot_contact.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/ground_stance.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/ground_surface.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/leg_motion.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/leg_pendulum.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/leg_search.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/legs_stage.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/walk_metrics.cpp)
target_link_libraries(sp_stage_legs PUBLIC sp_pipeline sp_motion sp_formats)

# Unit and scene tests of the stage (GoogleTest, run by ctest).
file(GLOB LEGS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/legs/*.cpp)
add_executable(legs_tests ${LEGS_TEST_SOURCES})
target_link_libraries(legs_tests PRIVATE sp_stages GTest::gtest_main)
target_compile_definitions(legs_tests PRIVATE SHADOWPLAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(legs_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
