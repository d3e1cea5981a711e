# The legs stage (issue 5): pendulum legs and breadth-first collision correction, on the shared
# collision world (FCL); reads trajectory.json, writes motion.json (both in sp_formats).
add_library(sp_stage_legs STATIC
  ${CMAKE_SOURCE_DIR}/stages/legs/avoidance.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/cast_order.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/dangling_parts.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/foot_contact.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/ground_stance.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/ground_surface.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/leg_motion.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/leg_pendulum.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/leg_search.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/moving_obstacles.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/retiming.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/swing_fairing.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/legs_stage.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/legs_run.cpp
  ${CMAKE_SOURCE_DIR}/stages/legs/walk_metrics.cpp)
target_link_libraries(sp_stage_legs PUBLIC sp_pipeline sp_motion sp_formats)

# Unit and scene tests of the stage (GoogleTest, run by ctest).
file(GLOB LEGS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/legs/*.cpp)
sp_add_gtest(legs_tests LIBS sp_stages
  SOURCES ${LEGS_TEST_SOURCES})
